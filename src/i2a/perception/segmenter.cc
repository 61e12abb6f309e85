#include "i2a/perception/segmenter.h"

#include <algorithm>
#include <opencv2/core.hpp>

namespace i2a::perception {

namespace {

// a click this close to a mask's edge (pixels at 128 x 256) still means that object: a person
// clicking an object's rim, or a rim pixel the segmenter gave to the shadow
constexpr int kClickReachPx = 3;

// the squared distance from `p` to the nearest pixel of `m` within `reach`, or -1
int SquaredDistanceWithin(const Mask& m, const Point& p, int reach) {
  int best = -1;
  for (int r = std::max(0, p.row - reach); r <= std::min(m.rows - 1, p.row + reach); ++r) {
    for (int c = std::max(0, p.col - reach); c <= std::min(m.cols - 1, p.col + reach); ++c) {
      if (!m.at<uint8_t>(r, c)) continue;
      int d = (r - p.row) * (r - p.row) + (c - p.col) * (c - p.col);
      if (d <= reach * reach && (best < 0 || d < best)) best = d;
    }
  }
  return best;
}

}  // namespace

std::vector<Mask> Segmenter::SegmentAt(const Frame& frame, const std::vector<Point>& points,
                                       const SegmentOptions& options) const {
  // the mask under each point among all the masks (the smallest where masks overlap), else the
  // nearest one within reach
  std::vector<Mask> all = Segment(frame, options);
  int reach = std::max(1, kClickReachPx * frame.rgb.rows / 128);
  std::vector<Mask> out;
  for (const Point& p : points) {
    const Mask* hit = nullptr;
    int hit_distance = 0, hit_area = 0;
    for (const Mask& m : all) {
      int d = SquaredDistanceWithin(m, p, reach);
      if (d < 0) continue;
      int area = cv::countNonZero(m);
      if (!hit || d < hit_distance || (d == hit_distance && area < hit_area)) {
        hit = &m;
        hit_distance = d;
        hit_area = area;
      }
    }
    out.push_back(hit ? hit->clone() : Mask::zeros(frame.rgb.size(), CV_8UC1));
  }
  return out;
}

}  // namespace i2a::perception
