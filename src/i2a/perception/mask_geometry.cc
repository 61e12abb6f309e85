#include "i2a/perception/mask_geometry.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace i2a::perception {
namespace {

// VIMA's top view shows 0.5 m of table over its 128 rows (3.9 mm per pixel)
constexpr double kMetresPerPixel = 0.5 / 128;

// the k-th Fourier coefficients of the outline's distance from `centre` as a function of the
// angle, over the mean distance: the contour walked in order, each step weighing the angle it
// spans at its middle angle (whose powers give every harmonic's turn: one sine, not one per k)
std::array<double, kTopHarmonic - 1> Harmonics(const std::vector<cv::Point>& contour,
                                               cv::Point2d centre) {
  std::array<std::complex<double>, kTopHarmonic - 1> sums{};
  double mean = 0;
  size_t n = contour.size();
  for (size_t i = 0; i < n; ++i) {
    cv::Point2d a = cv::Point2d(contour[i]) - centre,
                b = cv::Point2d(contour[(i + 1) % n]) - centre;
    double ta = std::atan2(a.y, a.x), tb = std::atan2(b.y, b.x);
    double span = std::remainder(tb - ta, 2 * M_PI);
    double r = (std::hypot(a.x, a.y) + std::hypot(b.x, b.y)) / 2;
    std::complex<double> turn = std::polar(1.0, -(ta + span / 2)), power = turn * turn;
    mean += r * span;
    for (int k = 2; k <= kTopHarmonic; ++k, power *= turn) sums[k - 2] += r * span * power;
  }
  std::array<double, kTopHarmonic - 1> out{};
  if (std::abs(mean) < 1e-9) return out;
  for (size_t k = 0; k < out.size(); ++k) out[k] = std::abs(sums[k]) / std::abs(mean);
  return out;
}

}  // namespace

MaskGeometry ReadGeometry(const Mask& mask, double scale) {
  MaskGeometry g;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> tree;
  cv::findContours(mask.clone(), contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int outer = -1;
  double area = 0;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (tree[i][3] >= 0) continue;
    double a = cv::contourArea(contours[i]);
    if (outer < 0 || a > area) outer = static_cast<int>(i), area = a;
  }
  if (outer < 0 || area <= 0) return g;
  g.pixels = cv::countNonZero(mask) / (scale * scale);
  const std::vector<cv::Point>& outline = contours[outer];
  // the holes inside the outer outline: its children in the two-level tree
  for (int h = tree[outer][2]; h >= 0; h = tree[h][0]) {
    double a = cv::contourArea(contours[h]);
    g.holes += a >= kMinHoleShare * area;
  }
  cv::Moments m = cv::moments(outline);
  g.harmonics = Harmonics(outline, {m.m10 / m.m00, m.m01 / m.m00});
  return g;
}

Mask KindFootprint(const assets::ObjectKind& kind) {
  std::vector<assets::Polygon> outline = assets::KindOutline(kind, 1.0);
  const assets::Vec2 lo = kind.footprint_min, hi = kind.footprint_max;
  constexpr int kMargin = 3;
  int rows = static_cast<int>(std::ceil((hi.x - lo.x) / kMetresPerPixel)) + 2 * kMargin;
  int cols = static_cast<int>(std::ceil((hi.y - lo.y) / kMetresPerPixel)) + 2 * kMargin;
  Mask mask = Mask::zeros(rows, cols, CV_8UC1);
  for (const assets::Polygon& part : outline) {
    std::vector<cv::Point> points;
    for (const assets::Vec2& v : part) {
      // rows run along +x and columns along +y, as in the top view
      points.push_back({static_cast<int>(std::lround((v.y - lo.y) / kMetresPerPixel)) + kMargin,
                        static_cast<int>(std::lround((v.x - lo.x) / kMetresPerPixel)) + kMargin});
    }
    cv::fillConvexPoly(mask, points, 255);
  }
  return mask;
}

const MaskGeometry& KindGeometry(const assets::ObjectKind& kind) {
  static const std::map<std::string, MaskGeometry, std::less<>> kAll = [] {
    std::map<std::string, MaskGeometry, std::less<>> all;
    for (const assets::ObjectKind& k : assets::Kinds()) {
      all[k.name] = ReadGeometry(KindFootprint(k), 1);
    }
    return all;
  }();
  return kAll.at(kind.name);
}

int StrongestHarmonic(const MaskGeometry& g) {
  auto top = std::max_element(g.harmonics.begin(), g.harmonics.end());
  return *top >= kCornerHarmonic ? static_cast<int>(top - g.harmonics.begin()) + 2 : 0;
}

bool Contradicts(const MaskGeometry& seen, const MaskGeometry& kind) {
  if (seen.holes > 0 && kind.holes == 0) return true;
  int k = StrongestHarmonic(kind);
  return k > 0 && seen.Harmonic(k) < kCornerShare * kind.Harmonic(k);
}

}  // namespace i2a::perception
