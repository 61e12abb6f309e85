#include "i2a/perception/postprocess.h"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1
constexpr double kBaseRows = 128;

struct Sized {
  Mask mask;
  cv::Rect box;
  int area = 0;
};

// the mask with its box and area; its pixels lie within `within`
Sized Measure(Mask mask, const cv::Rect& within) {
  Sized s{std::move(mask), {}, 0};
  s.box = MaskBox(s.mask(within)) + within.tl();
  s.area = s.box.area() > 0 ? cv::countNonZero(s.mask(s.box)) : 0;
  return s;
}

Sized Measure(Mask mask) {
  cv::Rect whole(0, 0, mask.cols, mask.rows);
  return Measure(std::move(mask), whole);
}

// IoU of two masks, counted inside the union of their boxes only
double BoxedIoU(const Sized& a, const Sized& b) {
  cv::Rect overlap = a.box & b.box;
  if (overlap.area() == 0) return 0;
  Mask both;
  cv::bitwise_and(a.mask(overlap), b.mask(overlap), both);
  double inter = cv::countNonZero(both);
  return inter / (a.area + b.area - inter);
}

std::vector<Mask> Largest(std::vector<Sized> sized, double iou) {
  std::stable_sort(sized.begin(), sized.end(),
                   [](const Sized& a, const Sized& b) { return a.area > b.area; });
  std::vector<Sized> kept;
  for (Sized& s : sized) {
    bool overlaps =
        std::any_of(kept.begin(), kept.end(), [&](const Sized& k) { return BoxedIoU(s, k) > iou; });
    if (!overlaps) kept.push_back(std::move(s));
  }
  std::vector<Mask> out;
  for (Sized& k : kept) out.push_back(std::move(k.mask));
  return out;
}

}  // namespace

std::vector<Mask> SuppressOverlaps(std::vector<Mask> masks, double iou) {
  std::vector<Sized> sized;
  for (Mask& m : masks) sized.push_back(Measure(std::move(m)));
  return Largest(std::move(sized), iou);
}

std::vector<Mask> Postprocess(std::vector<Mask> masks, const PostprocessParams& p) {
  std::vector<Sized> kept;
  for (Mask& m : masks) {
    double scale = m.rows / kBaseRows;
    Sized s = Measure(std::move(m));
    int side_lo = static_cast<int>(p.min_box_side * scale);
    int side_hi = static_cast<int>(p.max_box_side * scale);
    if (std::max(s.box.width, s.box.height) < side_lo ||
        std::max(s.box.width, s.box.height) > side_hi || s.area < p.min_area * scale * scale) {
      continue;
    }
    // opening cuts slivers off; only the box (plus the kernel's reach) can change
    int k = std::max(1, static_cast<int>(p.open_kernel * scale));
    cv::Rect roi = (s.box + cv::Size(2 * k, 2 * k) - cv::Point(k, k)) &
                   cv::Rect(0, 0, s.mask.cols, s.mask.rows);
    Mask part = s.mask(roi), opened;
    Mask kernel = cv::getStructuringElement(cv::MORPH_RECT, {k, k});
    cv::morphologyEx(part, opened, cv::MORPH_OPEN, kernel);
    // the mask's own pixels next to what the opening kept come back: slivers and specks go,
    // an object's corners stay
    cv::dilate(opened, opened, kernel);
    part &= opened;
    s = Measure(std::move(s.mask), s.box);  // the opening only took pixels away
    if (s.area < p.min_area_after_open * scale * scale) continue;
    kept.push_back(std::move(s));
  }
  return Largest(std::move(kept), p.nms_iou);
}

}  // namespace i2a::perception
