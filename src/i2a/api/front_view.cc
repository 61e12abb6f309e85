#include "i2a/api/front_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>
#include <vector>

#include "i2a/api/mask_geometry.h"

namespace i2a::api {
namespace {

// how much a colour's brightness may change between the views (a side face is darker, a top
// face seen at 45 degrees a little darker) and its hue may differ, in chromaticity (r, g, b over
// their sum), for two pixels to show one material
constexpr double kDarkest = 0.4, kLightest = 1.25, kHueTolerance = 0.08;
// below this sum of channels hue is noise: dark pixels match dark colours by brightness alone
constexpr int kDarkSum = 90;
// rows of other colours the walk up an object's column may cross (an edge's blend)
constexpr int kGapRows = 1;

using Colour = cv::Vec3b;

// the colours of the pixels under `mask`, one per 8 levels of each channel
std::vector<Colour> Palette(const Image& rgb, const Mask& mask) {
  std::set<std::array<int, 3>> seen;
  std::vector<Colour> out;
  for (int r = 0; r < rgb.rows; ++r) {
    for (int c = 0; c < rgb.cols; ++c) {
      if (!mask.at<uchar>(r, c)) continue;
      const Colour& p = rgb.at<Colour>(r, c);
      if (seen.insert({p[0] / 8, p[1] / 8, p[2] / 8}).second) out.push_back(p);
    }
  }
  return out;
}

bool SameMaterial(const Colour& seen, const Colour& known) {
  int sum_seen = seen[0] + seen[1] + seen[2], sum_known = known[0] + known[1] + known[2];
  if (sum_known == 0) return sum_seen == 0;
  double ratio = static_cast<double>(sum_seen) / sum_known;
  if (ratio < kDarkest || ratio > kLightest) return false;
  if (sum_seen < kDarkSum && sum_known < kDarkSum) return true;
  if (sum_seen == 0) return false;
  double hue = 0;
  for (int i = 0; i < 3; ++i) {
    hue += std::abs(static_cast<double>(seen[i]) / sum_seen -
                    static_cast<double>(known[i]) / sum_known);
  }
  return hue < kHueTolerance;
}

// a front-view pixel that a segmenter took for an object and that shows one of `palette`
bool OfTheObject(MaskedImage front, int row, int col, const std::vector<Colour>& palette) {
  if (row < 0 || row >= front.rgb.rows || col < 0 || col >= front.rgb.cols) return false;
  if (!front.mask.at<uchar>(row, col)) return false;
  const Colour& p = front.rgb.at<Colour>(row, col);
  return std::any_of(palette.begin(), palette.end(),
                     [&](const Colour& q) { return SameMaterial(p, q); });
}

// the table points of the footprint's two edges in top-view column `col`, rows `first` to
// `last`, the one the front camera sees higher first
std::pair<Vec3, Vec3> FarAndNear(const world::CameraModel& top, const world::CameraModel& front,
                                 int col, int first, int last) {
  std::array<double, 2> a = top.TablePoint({static_cast<double>(first), col + 0.5});
  std::array<double, 2> b = top.TablePoint({static_cast<double>(last + 1), col + 0.5});
  Vec3 pa{a[0], a[1], 0}, pb{b[0], b[1], 0};
  if (front.Project(pa).row < front.Project(pb).row) return {pa, pb};
  return {pb, pa};
}

// the object's highest front-view row in one column: up from its footprint's near edge through
// its own colours; between the footprint's edges the table may show between parts (a letter's
// strokes), above them only an edge's blend. Nothing when the column does not show it.
std::optional<int> TopRow(MaskedImage front, int col, double near_row, double far_row,
                          const std::vector<Colour>& palette) {
  std::optional<int> top;
  int gap = 0;
  for (int r = static_cast<int>(std::floor(near_row - 0.5)); r >= 0; --r) {
    if (OfTheObject(front, r, col, palette)) {
      top = r;
      gap = 0;
    } else if (r < far_row && (!top || ++gap > kGapRows)) {
      break;
    }
  }
  return top;
}

}  // namespace

std::optional<double> HeightAboveTable(MaskedImage top, MaskedImage front,
                                       const world::CameraModel& top_camera,
                                       const world::CameraModel& front_camera) {
  std::vector<Colour> palette = Palette(top.rgb, top.mask);
  cv::Rect box = MaskBox(top.mask);
  std::vector<double> heights;
  for (int c = box.x; c < box.x + box.width; ++c) {
    int first = -1, last = -1;
    for (int r = box.y; r < box.y + box.height; ++r) {
      if (!top.mask.at<uchar>(r, c)) continue;
      if (first < 0) first = r;
      last = r;
    }
    if (first < 0) continue;
    auto [far, near] = FarAndNear(top_camera, front_camera, c, first, last);
    world::PixelPoint far_px = front_camera.Project(far);
    double rows_per_metre = front_camera.Project(far + Vec3{0, 0, 1}).row - far_px.row;
    // a camera looking straight down sees no height
    if (std::abs(rows_per_metre) < 1e-9) return std::nullopt;
    int col = static_cast<int>(std::floor(far_px.col));
    std::optional<int> row =
        TopRow(front, col, front_camera.Project(near).row, far_px.row, palette);
    if (row) heights.push_back((*row - far_px.row) / rows_per_metre);
  }
  if (heights.empty()) return std::nullopt;
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return heights[heights.size() / 2];
}

}  // namespace i2a::api
