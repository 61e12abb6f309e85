#include "i2a/perception/segmenter.h"

namespace i2a::perception {

std::vector<Mask> Segmenter::SegmentAt(const Frame& frame, const std::vector<Point>& points,
                                       const SegmentOptions& options) const {
  // the mask under each point among all the masks; the smallest wins where masks overlap
  std::vector<Mask> all = Segment(frame, options);
  std::vector<Mask> out;
  for (const Point& p : points) {
    const Mask* hit = nullptr;
    bool inside = p.row >= 0 && p.col >= 0 && p.row < frame.rgb.rows && p.col < frame.rgb.cols;
    for (const Mask& m : all) {
      if (inside && m.at<uint8_t>(p.row, p.col) &&
          (!hit || cv::countNonZero(m) < cv::countNonZero(*hit))) {
        hit = &m;
      }
    }
    out.push_back(hit ? hit->clone() : Mask::zeros(frame.rgb.size(), CV_8UC1));
  }
  return out;
}

}  // namespace i2a::perception
