#include "i2a/perception/descriptors.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1
constexpr double kBaseRows = 128;
constexpr double kLightStep = 100.0 / kLightBins;
constexpr double kChromaLow = -80, kChromaStep = 160.0 / kChromaBins;
// a pattern is read from at least this many pixels (with four neighbours on the object)
constexpr int kMinPatternPixels = 20;
// edge densities compare relative to the larger, with a floor (Lab units per pixel)
constexpr double kDensitySpread = 0.3, kDensityFloor = 2;
// edge directions count for half when the sparser pattern has this edge density; their
// harmonics differ by this much between unlike patterns
constexpr double kDirectionTrust = 5, kDirectionSpread = 0.35;
// holes smaller than this (pixels at scale 1) are speckles, not holes
constexpr double kMinHole = 3;
// shape distance: a hole more or less costs this; the others are differences over their usual
// spread between two views of one object, summed and scaled
constexpr double kHoleCost = 0.7, kSoliditySpread = 0.08, kElongationSpread = 0.15,
                 kCompactnessSpread = 0.08, kAngularSpread = 0.04, kAreaSpread = 0.2,
                 kShapeScale = 4;
// outline distance: the mean gap between two aligned outlines (in units of the square root of
// the hull's area) that costs a factor e, and the difference in how much of the hull the mask
// covers that does (wide: a texture's holes or a piece cut out change it a little, a ring's hole
// a lot); the size term is the shape distance's
constexpr double kOutlineSpread = 0.05, kCoverSpread = 0.25;

// the position of `v` among `bins` bins of width `step` from `low`, as the lower bin and the
// weight of the upper one (linear interpolation between bin centres)
std::pair<int, double> SoftBin(double v, double low, double step, int bins) {
  double u = std::clamp((v - low) / step - 0.5, 0.0, bins - 1.0);
  int lo = std::min(static_cast<int>(u), bins - 2);
  return {lo, u - lo};
}

Image ToLab(const Image& rgb) {
  cv::Mat f, lab;
  rgb.convertTo(f, CV_32FC3, 1.0 / 255);
  cv::cvtColor(f, lab, cv::COLOR_RGB2Lab);
  return lab;
}

// how strongly the mask's pixels repeat every 360/k degrees around its centroid, k = 2..6: the
// magnitudes of sum(r e^(i k theta)) over sum(r), which turning the mask leaves alone (an
// elongated shape scores at k = 2, a triangle at 3, a square or cross at 4, a pentagon or
// star at 5, a hexagon at 6)
std::array<double, 5> AngularHarmonics(const Mask& mask, cv::Point2d centre) {
  std::array<std::complex<double>, 5> sum{};
  double total = 0;
  for (int r = 0; r < mask.rows; ++r) {
    const uint8_t* m = mask.ptr<uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (!m[c]) continue;
      double dx = c - centre.x, dy = r - centre.y, radius = std::sqrt(dx * dx + dy * dy);
      if (radius <= 0) continue;
      std::complex<double> turn(dx / radius, dy / radius), power = turn;
      for (int k = 2; k <= 6; ++k) {
        power *= turn;
        sum[k - 2] += radius * power;
      }
      total += radius;
    }
  }
  std::array<double, 5> h{};
  for (int k = 0; k < 5; ++k) h[k] = total > 0 ? std::abs(sum[k]) / total : 0;
  return h;
}

// how far the mask reaches from `centre` in each of kOutlineRays directions, over `unit`; a
// direction no pixel lies in (a thin shape, a centre off the mask) takes the mean of its nearest
// filled neighbours
std::array<float, kOutlineRays> Outline(const Mask& mask, cv::Point2d centre, double unit) {
  std::array<float, kOutlineRays> reach{};
  std::array<bool, kOutlineRays> seen{};
  for (int r = 0; r < mask.rows; ++r) {
    const uint8_t* m = mask.ptr<uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (!m[c]) continue;
      double dx = c - centre.x, dy = r - centre.y;
      double turn = std::atan2(dy, dx) / (2 * M_PI) + 1;
      int ray = static_cast<int>(std::lround(turn * kOutlineRays)) % kOutlineRays;
      float radius = static_cast<float>(std::sqrt(dx * dx + dy * dy) + 0.5);
      reach[ray] = std::max(reach[ray], radius);
      seen[ray] = true;
    }
  }
  std::array<float, kOutlineRays> filled = reach;
  for (int i = 0; i < kOutlineRays; ++i) {
    if (seen[i]) continue;
    int before = 1, after = 1;
    while (before < kOutlineRays && !seen[(i - before + kOutlineRays) % kOutlineRays]) ++before;
    while (after < kOutlineRays && !seen[(i + after) % kOutlineRays]) ++after;
    if (before == kOutlineRays) break;  // no pixel at all
    float a = reach[(i - before + kOutlineRays) % kOutlineRays],
          b = reach[(i + after) % kOutlineRays];
    filled[i] = (a * after + b * before) / (before + after);
  }
  for (float& f : filled) f = static_cast<float>(f / unit);
  return filled;
}

ColourHistogram ColourOfLab(const Image& lab, const Mask& mask) {
  ColourHistogram h{};
  double total = 0;
  for (int r = 0; r < lab.rows; ++r) {
    const cv::Vec3f* row = lab.ptr<cv::Vec3f>(r);
    const uint8_t* m = mask.ptr<uint8_t>(r);
    for (int c = 0; c < lab.cols; ++c) {
      if (!m[c]) continue;
      auto [l, wl] = SoftBin(row[c][0], 0, kLightStep, kLightBins);
      auto [a, wa] = SoftBin(row[c][1], kChromaLow, kChromaStep, kChromaBins);
      auto [b, wb] = SoftBin(row[c][2], kChromaLow, kChromaStep, kChromaBins);
      for (int dl = 0; dl < 2; ++dl) {
        for (int da = 0; da < 2; ++da) {
          for (int db = 0; db < 2; ++db) {
            double w = (dl ? wl : 1 - wl) * (da ? wa : 1 - wa) * (db ? wb : 1 - wb);
            h[((l + dl) * kChromaBins + a + da) * kChromaBins + b + db] += static_cast<float>(w);
          }
        }
      }
      total += 1;
    }
  }
  if (total > 0) {
    for (float& v : h) v = static_cast<float>(std::sqrt(v / total));
  }
  return h;
}

PatternStats PatternOfLab(const Image& lab, const Mask& mask, double scale) {
  PatternStats p;
  // central differences between pixels that are both on the object (its outline, against the
  // black around a crop, is no part of its pattern); the structure tensor of the three channels
  // gives each pixel's edge direction (as the doubled angle) and strength
  std::complex<double> second = 0, fourth = 0;
  double weight = 0, strength = 0;
  int n = 0;
  for (int r = 1; r + 1 < lab.rows; ++r) {
    const cv::Vec3f* up = lab.ptr<cv::Vec3f>(r - 1);
    const cv::Vec3f* row = lab.ptr<cv::Vec3f>(r);
    const cv::Vec3f* down = lab.ptr<cv::Vec3f>(r + 1);
    const uint8_t* m_up = mask.ptr<uint8_t>(r - 1);
    const uint8_t* m = mask.ptr<uint8_t>(r);
    const uint8_t* m_down = mask.ptr<uint8_t>(r + 1);
    for (int c = 1; c + 1 < lab.cols; ++c) {
      if (!m[c] || !m[c - 1] || !m[c + 1] || !m_up[c] || !m_down[c]) continue;
      cv::Vec3f x = (row[c + 1] - row[c - 1]) * 0.5f, y = (down[c] - up[c]) * 0.5f;
      double jxx = x.dot(x), jyy = y.dot(y), jxy = x.dot(y);
      double w = jxx + jyy;
      n++;
      strength += std::sqrt(w);
      if (w <= 0) continue;
      std::complex<double> doubled(jxx - jyy, 2 * jxy);  // w * e^(2i theta)
      second += doubled;
      fourth += doubled * doubled / w;
      weight += w;
    }
  }
  p.pixels = n;
  if (n) p.edge_density = strength / n * scale;
  if (weight > 0) {
    p.stripes = std::abs(second) / weight;
    p.grid = std::abs(fourth) / weight;
  }
  return p;
}

}  // namespace

ColourHistogram ColourOf(const Image& rgb, const Mask& mask) {
  return rgb.empty() ? ColourHistogram{} : ColourOfLab(ToLab(rgb), mask);
}

PatternStats PatternOf(const Image& rgb, const Mask& mask, double scale) {
  return rgb.empty() ? PatternStats{} : PatternOfLab(ToLab(rgb), mask, scale);
}

ShapeStats ShapeOf(const Mask& mask, double scale) {
  ShapeStats s;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> tree;
  cv::findContours(mask.clone(), contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return s;
  double area = cv::countNonZero(mask);
  s.area = area / (scale * scale);
  std::vector<cv::Point> all;  // every outer outline point
  for (size_t i = 0; i < contours.size(); ++i) {
    if (tree[i][3] >= 0) {
      s.holes += cv::contourArea(contours[i]) >= kMinHole * scale * scale;
    } else {
      all.insert(all.end(), contours[i].begin(), contours[i].end());
    }
  }
  std::vector<cv::Point> hull;
  cv::convexHull(all, hull);
  double hull_area = cv::contourArea(hull);
  s.solidity = hull_area > 0 ? std::min(1.0, area / hull_area) : 1;
  cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) return s;
  double a = m.mu20 / m.m00, b = m.mu02 / m.m00, c = m.mu11 / m.m00;
  double spread = std::sqrt(std::max(0.0, (a - b) * (a - b) + 4 * c * c));
  double major = (a + b + spread) / 2, minor = (a + b - spread) / 2;
  s.elongation = minor > 1e-9 ? std::sqrt(major / minor) : 10;
  double hu[7];
  cv::HuMoments(m, hu);
  s.hu[0] = std::log10(std::max(hu[0], 1e-12));
  cv::Point2d centre(m.m10 / m.m00, m.m01 / m.m00);
  s.angular = AngularHarmonics(mask, centre);
  // the outline is read from the convex hull's centroid, in units of the square root of its
  // area: a piece the segmenter cut out of the object (a pan's inner pattern) moves the mask's
  // centroid and shrinks its area, but not its hull
  cv::Moments hm = cv::moments(hull);
  bool hull_ok = hm.m00 > 1;
  cv::Point2d hull_centre = hull_ok ? cv::Point2d(hm.m10 / hm.m00, hm.m01 / hm.m00) : centre;
  s.hull_area = (hull_ok ? hm.m00 : area) / (scale * scale);
  s.outline = Outline(mask, hull_centre, std::sqrt(hull_ok ? hm.m00 : std::max(area, 1.0)));
  return s;
}

Descriptor Describe(const Crop& crop) {
  Descriptor d;
  if (crop.mask.empty() || cv::countNonZero(crop.mask) == 0) return d;
  double scale = crop.frame_size.height > 0 ? crop.frame_size.height / kBaseRows : 1;
  Image lab = ToLab(crop.image);
  d.colour = ColourOfLab(lab, crop.mask);
  d.pattern = PatternOfLab(lab, crop.mask, scale);
  d.shape = ShapeOf(crop.mask, scale);
  d.empty = false;
  return d;
}

double ColourSimilarity(const ColourHistogram& a, const ColourHistogram& b) {
  // the Bhattacharyya coefficient: the bins hold square roots of the shares
  float bc = 0;
  for (int i = 0; i < kColourBins; ++i) bc += a[i] * b[i];
  return std::min(1.0, static_cast<double>(bc));
}

double ChromaSimilarity(const ColourHistogram& a, const ColourHistogram& b) {
  // the shares of each (a, b) bin over every lightness, then Bhattacharyya on their roots
  std::array<double, kChromaBins * kChromaBins> sa{}, sb{};
  for (int i = 0; i < kColourBins; ++i) {
    sa[i % sa.size()] += a[i] * a[i];
    sb[i % sb.size()] += b[i] * b[i];
  }
  double bc = 0;
  for (size_t i = 0; i < sa.size(); ++i) bc += std::sqrt(sa[i] * sb[i]);
  return std::min(1.0, bc);
}

double PatternSimilarity(const PatternStats& a, const PatternStats& b) {
  // too few pixels to tell (a thin strip): no evidence either way
  if (a.pixels < kMinPatternPixels || b.pixels < kMinPatternPixels) return 1;
  double density = std::abs(a.edge_density - b.edge_density) /
                   (kDensitySpread * std::max(a.edge_density, b.edge_density) + kDensityFloor);
  // edge directions mean something only where there are edges (not on a flat colour)
  double low = std::min(a.edge_density, b.edge_density);
  double trust = low / (low + kDirectionTrust);
  double direction =
      (std::abs(a.stripes - b.stripes) + std::abs(a.grid - b.grid)) / kDirectionSpread;
  return std::exp(-density - trust * direction);
}

double ShapeSimilarity(const ShapeStats& a, const ShapeStats& b, bool with_size) {
  double d = kHoleCost * std::abs(a.holes - b.holes);
  d += std::abs(a.solidity - b.solidity) / kSoliditySpread;
  d += std::abs(std::log(a.elongation / b.elongation)) / kElongationSpread;
  d += std::abs(a.hu[0] - b.hu[0]) / kCompactnessSpread;
  for (size_t i = 0; i < a.angular.size(); ++i) {
    d += std::abs(a.angular[i] - b.angular[i]) / kAngularSpread;
  }
  if (with_size && a.area > 0 && b.area > 0) d += std::abs(std::log(a.area / b.area)) / kAreaSpread;
  return std::exp(-d / kShapeScale);
}

double OutlineSimilarity(const ShapeStats& a, const ShapeStats& b) {
  double best = std::numeric_limits<double>::infinity();
  for (int turn = 0; turn < kOutlineRays; ++turn) {
    double gap = 0;
    for (int i = 0; i < kOutlineRays; ++i) {
      gap += std::abs(a.outline[i] - b.outline[(i + turn) % kOutlineRays]);
    }
    best = std::min(best, gap / kOutlineRays);
  }
  double size = a.hull_area > 0 && b.hull_area > 0
                    ? std::abs(std::log(a.hull_area / b.hull_area)) / kAreaSpread
                    : 0;
  double cover = std::abs(a.solidity - b.solidity) / kCoverSpread;
  return std::exp(-best / kOutlineSpread - cover - size / kShapeScale);
}

}  // namespace i2a::perception
