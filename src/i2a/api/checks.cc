#include "i2a/api/checks.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "i2a/api/mask_geometry.h"
#include "i2a/script/error.h"

namespace i2a::api {
namespace {

void CheckSameSize(const Mask& a, const Mask& b) {
  if (a.size() != b.size()) {
    throw script::HostError("ValueError", "the masks come from images of different sizes");
  }
}

// the mask's convex hull filled: the region a base holds things in, whatever its outline
Mask HullOf(const Mask& mask) {
  std::vector<cv::Point> points, hull;
  cv::findNonZero(mask, points);
  Mask out = Mask::zeros(mask.size(), CV_8UC1);
  if (points.empty()) return out;
  cv::convexHull(points, hull);
  cv::fillConvexPoly(out, hull, 255);
  return out;
}

int Area(const Mask& m) { return cv::countNonZero(m); }

}  // namespace

double MaskIou(const Mask& a, const Mask& b) {
  CheckSameSize(a, b);
  int overlap = Area(a & b);
  int total = Area(a) + Area(b) - overlap;
  return total > 0 ? static_cast<double>(overlap) / total : 0.0;
}

Inside InsideOf(const Mask& object, const Mask& base) {
  CheckSameSize(object, base);
  int area = Area(object);
  if (area == 0) throw script::HostError("ValueError", "the object's mask is empty");
  if (Area(base) == 0) throw script::HostError("ValueError", "the base's mask is empty");
  Inside in;
  in.fraction = static_cast<double>(Area(object & HullOf(base))) / area;
  in.inside = in.fraction >= kInsideShare;
  return in;
}

Turn TurnAgainst(const Mask& from, const Mask& to, double image_degrees, double tolerance) {
  CheckSameSize(from, to);
  if (Area(from) == 0 || Area(to) == 0) throw script::HostError("ValueError", "the mask is empty");
  TurnScorer scorer(from, to);
  Turn t;
  for (int degrees = -180; degrees < 180; ++degrees) {
    double iou = scorer.Overlap(degrees);
    t.best_overlap = std::max(t.best_overlap, iou);
    // the distance between the two angles, the short way round
    double apart = std::abs(std::remainder(degrees - image_degrees, 360.0));
    if (apart <= tolerance) t.asked_overlap = std::max(t.asked_overlap, iou);
  }
  t.matches = t.best_overlap > 0 && t.asked_overlap >= kTurnOverlapShare * t.best_overlap;
  return t;
}

std::vector<int> TouchingLine(const std::vector<Mask>& masks, const Mask& line,
                              const std::vector<int>& ignore) {
  cv::Rect box = MaskBox(line);
  if (box.empty()) throw script::HostError("ValueError", "the line's mask is empty");
  // a pixel of margin: an object resting against the line's edge touches it
  box = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) &
        cv::Rect(0, 0, line.cols, line.rows);
  std::vector<int> out;
  for (size_t i = 0; i < masks.size(); ++i) {
    if (std::find(ignore.begin(), ignore.end(), static_cast<int>(i)) != ignore.end()) continue;
    CheckSameSize(masks[i], line);
    bool merged = Area(masks[i] & ~line) > kMergedShare * Area(line);
    if (MaskIou(masks[i], line) >= kSameMaskIoU && !merged) continue;
    if (Area(masks[i](box)) >= kTouchPixels) out.push_back(static_cast<int>(i));
  }
  return out;
}

bool InBox(const std::array<double, 2>& p, const std::array<std::array<double, 2>, 2>& box) {
  return p[0] >= box[0][0] && p[0] <= box[0][1] && p[1] >= box[1][0] && p[1] <= box[1][1];
}

}  // namespace i2a::api
