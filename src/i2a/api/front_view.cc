#include "i2a/api/front_view.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "i2a/perception/hungarian.h"
#include "i2a/script/error.h"

namespace i2a::api {
namespace {

// a stretch of front-view columns, [lo, hi)
struct Columns {
  double lo = 0, hi = 0;
};

cv::Rect BoxOf(const Mask& mask) {
  cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) throw script::HostError("ValueError", "the mask is empty");
  return box;
}

// the table point under continuous top-view pixel (row, col)
std::array<double, 2> Table(const world::CameraModel& top, double row, double col) {
  return top.TablePoint({row, col});
}

// the front-view columns the footprint of top-view mask `box` covers
Columns FrontColumnsOf(const cv::Rect& box, const world::CameraModel& top,
                       const world::CameraModel& front) {
  double mid_row = box.y + box.height / 2.0;
  std::array<double, 2> a = Table(top, mid_row, box.x);
  std::array<double, 2> b = Table(top, mid_row, box.x + box.width);
  double ca = front.Project({a[0], a[1], 0}).col, cb = front.Project({b[0], b[1], 0}).col;
  return {std::min(ca, cb), std::max(ca, cb)};
}

double OverlapOverUnion(const Columns& a, const Columns& b) {
  double overlap = std::min(a.hi, b.hi) - std::max(a.lo, b.lo);
  double with = std::max(a.hi, b.hi) - std::min(a.lo, b.lo);
  return overlap > 0 && with > 0 ? overlap / with : 0;
}

// the highest row (smallest index) of `mask` within columns [lo, hi), or nothing
std::optional<int> TopRowWithin(const Mask& mask, int lo, int hi) {
  lo = std::max(lo, 0);
  hi = std::min(hi, mask.cols);
  for (int r = 0; r < mask.rows; ++r) {
    const uchar* row = mask.ptr<uchar>(r);
    for (int c = lo; c < hi; ++c) {
      if (row[c]) return r;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<int> MatchFrontToTop(const std::vector<Mask>& top, const std::vector<Mask>& front,
                                 const world::CameraModel& top_camera,
                                 const world::CameraModel& front_camera) {
  std::vector<int> out(top.size(), -1);
  if (top.empty() || front.empty()) return out;
  std::vector<std::vector<double>> score(top.size(), std::vector<double>(front.size(), 0));
  for (size_t i = 0; i < top.size(); ++i) {
    Columns t = FrontColumnsOf(BoxOf(top[i]), top_camera, front_camera);
    for (size_t j = 0; j < front.size(); ++j) {
      cv::Rect f = BoxOf(front[j]);
      score[i][j] =
          OverlapOverUnion(t, {static_cast<double>(f.x), static_cast<double>(f.x + f.width)});
    }
  }
  auto [rows, cols] = perception::MatchMaxScore(score);
  for (size_t k = 0; k < rows.size(); ++k) {
    if (score[rows[k]][cols[k]] > 0) out[rows[k]] = cols[k];
  }
  return out;
}

double HeightAboveTable(const Mask& top, const Mask& front, const world::CameraModel& top_camera,
                        const world::CameraModel& front_camera) {
  cv::Rect box = BoxOf(top);
  BoxOf(front);
  Columns columns = FrontColumnsOf(box, top_camera, front_camera);
  std::optional<int> top_row = TopRowWithin(front, static_cast<int>(std::floor(columns.lo)),
                                            static_cast<int>(std::ceil(columns.hi)));
  if (!top_row) {
    throw script::HostError("ValueError", "the front-view mask shares no column with the object");
  }
  // the footprint's edge that the front camera sees highest: its far side
  double mid_col = box.x + box.width / 2.0;
  std::array<double, 2> edge_a = Table(top_camera, box.y, mid_col);
  std::array<double, 2> edge_b = Table(top_camera, box.y + box.height, mid_col);
  Vec3 a{edge_a[0], edge_a[1], 0}, b{edge_b[0], edge_b[1], 0};
  Vec3 far = front_camera.Project(a).row < front_camera.Project(b).row ? a : b;
  // rows fall linearly with height; a camera looking straight down sees no height at all
  double row_at_0 = front_camera.Project(far).row;
  double rows_per_metre = front_camera.Project(far + Vec3{0, 0, 1}).row - row_at_0;
  if (std::abs(rows_per_metre) < 1e-9) {
    throw script::HostError("ValueError", "this camera looks straight down: it sees no heights");
  }
  return (*top_row - row_at_0) / rows_per_metre;
}

}  // namespace i2a::api
