// How height tells an object from its base.
//
// The piece's pixels are grouped into surfaces: 4-neighbours whose heights differ by less than
// kStep lie on one surface (a bowl's wall slopes gently from pixel to pixel; an object's top
// stands a few centimetres above what it rests on, a sheer step). A surface is an object on the
// base when it is object-sized; lies mostly within the piece or over a wide hole of it (a
// pallet's boards, split by gaps that show the table, lie along the piece's outline; an object
// over a frame's hole borders the table the frame encloses, a hole wider than a pallet's gaps);
// stands above its neighbours in the piece (or the table in that hole) along most of its outline
// (a container's floor lies below its walls; a bowl's wall, cut into rings where it is steep,
// rises on one side and falls on the other); is not a ring round most of its own area (a
// container's rim, above the floor it encloses); and does not draw most of the piece's outer
// outline (a bowl's wall, cut from its floor where the two meet at a step). The base keeps the
// rest.
#include "i2a/perception/height_split.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace i2a::perception {
namespace {

// areas below are at scale 1 (a view of 128 rows)
// neighbours nearer in height than this (metres) lie on one surface: a bowl's wall rises a few
// millimetres from one pixel to the next at scale 1, and the flattest object stands 10 mm tall
constexpr float kStep = 0.006f;
// an object covers at least kMinArea pixels and at most kMaxShare of the piece
constexpr double kMinArea = 60, kMaxShare = 0.6;
// at least kMinInside of its outline lies within the piece or borders a wide hole of it (the
// rest borders the table round the piece), and along kMinRaised of that it stands above its
// neighbour
constexpr double kMinInside = 0.3, kMinRaised = 0.6;
// the holes it encloses cover at most kMaxHole of its outline's area (a letter's hole is a
// quarter of it; a rim's hole, the floor, most)
constexpr double kMaxHole = 0.45;
// an object resting in or on a base draws at most kMaxRimShare of the piece's outer outline
// (one leaning out over a bowl's rim a little); the base's own outermost surface draws most of
// it (a bowl's wall, cut from its floor where the two meet at a step)
constexpr double kMaxRimShare = 0.5;
// a hole of the piece this far (pixels at scale 1) from its edge somewhere is a frame's hole
constexpr double kMinHoleInset = 2.5;

const cv::Point kFour[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

bool Within(const cv::Mat& m, cv::Point q) {
  return q.x >= 0 && q.y >= 0 && q.x < m.cols && q.y < m.rows;
}

// 4-connected surfaces of the piece, labelled from 1 (0 off the piece): neighbours nearer than
// kStep in height; returns their count
int LabelSurfaces(const cv::Mat1b& piece, const cv::Mat1f& depth, cv::Mat1i& label) {
  label = cv::Mat1i::zeros(piece.size());
  int count = 0;
  std::vector<cv::Point> stack;
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      if (!piece(r, c) || label(r, c)) continue;
      label(r, c) = ++count;
      stack.push_back({c, r});
      while (!stack.empty()) {
        cv::Point p = stack.back();
        stack.pop_back();
        for (cv::Point d : kFour) {
          cv::Point q = p + d;
          if (!Within(piece, q) || !piece(q) || label(q)) continue;
          if (std::abs(depth(q) - depth(p)) >= kStep) continue;
          label(q) = count;
          stack.push_back(q);
        }
      }
    }
  }
  return count;
}

// The table the piece encloses where it is wide enough to be a frame's hole (a pallet's gaps,
// closed at their ends by its blocks, are a slit too narrow): an object lying over a frame's
// hole borders it along most of its outline, and stands above it as above the frame.
cv::Mat1b WideHoles(const cv::Mat1b& piece, double scale) {
  cv::Mat1i labels;
  int n = cv::connectedComponents(piece == 0, labels, 4, CV_32S);
  cv::Mat1f inset;
  cv::distanceTransform(piece == 0, inset, cv::DIST_L2, 3);
  // regions touching the box's border are the table round the piece; the rest are its holes
  std::vector<bool> open(n, false), wide(n, false);
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = labels(r, c);
      if (r == 0 || c == 0 || r == piece.rows - 1 || c == piece.cols - 1) open[l] = true;
      if (inset(r, c) >= kMinHoleInset * scale) wide[l] = true;
    }
  }
  cv::Mat1b holes = cv::Mat1b::zeros(piece.size());
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = labels(r, c);
      if (!piece(r, c) && !open[l] && wide[l]) holes(r, c) = 255;
    }
  }
  return holes;
}

// what each surface's outline borders: pixels off the piece, pixels of the piece (or of a wide
// hole in it), and those of them it stands above
struct Outline {
  int area = 0, outside = 0, inside = 0, raised = 0;
};

std::vector<Outline> MeasureOutlines(const cv::Mat1b& piece, const cv::Mat1b& holes,
                                     const cv::Mat1f& depth, const cv::Mat1i& label, int count) {
  std::vector<Outline> out(count + 1);
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = label(r, c);
      if (!l) continue;
      Outline& o = out[l];
      o.area++;
      for (cv::Point d : kFour) {
        cv::Point q(c + d.x, r + d.y);
        bool off = !Within(piece, q) || !piece(q);
        if (off && Within(piece, q) && holes(q)) {
          o.inside++;
          o.raised += depth(q) - depth(r, c) >= kStep;
        } else if (off) {
          o.outside++;
        } else if (label(q) != l) {
          o.inside++;
          // nearer the camera is higher
          o.raised += depth(q) - depth(r, c) >= kStep;
        }
      }
    }
  }
  return out;
}

}  // namespace

bool IsRing(const Mask& surface, int area) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(surface.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Mask filled = Mask::zeros(surface.size(), CV_8UC1);
  cv::drawContours(filled, contours, -1, 255, cv::FILLED);
  double whole = cv::countNonZero(filled);
  return whole - area > kMaxHole * whole;
}

namespace {

// The base's regular profile: a frame's top is flat, the same everywhere, and a bowl's wall and
// floor, seen from above, are the same at every turn round its centre; an object leaning on the
// base where the two meet without a step is what breaks that regularity. Each pixel's height is
// compared with the median height of the piece (flat) or of the piece's pixels at its distance
// from the centre (round: most of every ring is the base); the largest patch kStep off it is the
// object when it is object-sized, the rest of the piece follows the profile (a container's walls
// and floor follow neither), and it is not the base's own rim (a ring, or most of the piece's
// outer outline). Empty otherwise.
constexpr double kMinRegular = 0.9;
// an object leaning inside the base borders the table round the piece along at most this share
// of its outer outline (a pan's rim, higher than its flat floor, along much more)
constexpr double kMaxLeaningRimShare = 0.15;

}  // namespace

cv::Mat1f ProfileDepth(const cv::Mat1b& piece, const cv::Mat1f& depth, Profile profile) {
  cv::Point2d centre;  // a flat profile has none
  if (profile == Profile::kRound) {
    cv::Moments m = cv::moments(piece, true);
    centre = {m.m10 / m.m00, m.m01 / m.m00};
  }
  cv::Mat1i ring = cv::Mat1i::zeros(piece.size());
  std::vector<std::vector<float>> rings;
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      if (!piece(r, c)) continue;
      // the root of the squares: std::hypot's overflow-safe, correctly rounded arithmetic, per
      // pixel, was about 1% of a bench's samples, for distances of a few hundred pixels
      double dx = c - centre.x, dy = r - centre.y;
      int k = profile == Profile::kFlat ? 0 : static_cast<int>(std::sqrt(dx * dx + dy * dy));
      ring(r, c) = k;
      if (k >= static_cast<int>(rings.size())) rings.resize(k + 1);
      rings[k].push_back(depth(r, c));
    }
  }
  std::vector<float> median(rings.size(), 0);
  for (size_t k = 0; k < rings.size(); ++k) {
    if (rings[k].empty()) continue;
    auto mid = rings[k].begin() + rings[k].size() / 2;
    std::nth_element(rings[k].begin(), mid, rings[k].end());
    median[k] = *mid;
  }
  cv::Mat1f expected = cv::Mat1f::zeros(piece.size());
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      if (piece(r, c)) expected(r, c) = median[ring(r, c)];
    }
  }
  return expected;
}

namespace {

// the table round a piece whose box has a border of table round it (not the piece's holes)
cv::Mat1b OuterTable(const cv::Mat1b& padded) {
  cv::Mat1b table = padded == 0;
  cv::floodFill(table, cv::Point(0, 0), 128, nullptr, 0, 0, 4);
  return table == 128;
}

// the largest patch of the piece kStep off `profile`, when it may be an object on a regular base
Mask OffProfile(const cv::Mat1b& piece, const cv::Mat1f& depth, Profile profile, double scale) {
  cv::Mat1f expected = ProfileDepth(piece, depth, profile);
  cv::Mat1b off = cv::Mat1b::zeros(piece.size());
  int area = 0, regular = 0;
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      if (!piece(r, c)) continue;
      area++;
      // nearer the camera is higher; a round base's own pixels lie below the profile where the
      // centre is a pixel off, an object above it
      float above = expected(r, c) - depth(r, c);
      float away = profile == Profile::kFlat ? std::abs(above) : above;
      if (away >= kStep) off(r, c) = 255;
      regular += std::abs(above) < kStep;
    }
  }
  cv::Mat1i labels;
  cv::Mat stats, centroids;
  int n = cv::connectedComponentsWithStats(off, labels, stats, centroids, 4, CV_32S);
  int best = 0;
  for (int l = 1; l < n; ++l) {
    if (!best || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) {
      best = l;
    }
  }
  if (!best) return {};
  int patch = stats.at<int>(best, cv::CC_STAT_AREA);
  if (patch < kMinArea * scale * scale || patch > kMaxShare * area) return {};
  if (regular < kMinRegular * (area - patch)) return {};
  Mask object = labels == best;
  // the base's rim: a ring, or a patch bordering the table round the piece along more than a
  // leaning object does
  if (IsRing(object, patch)) return {};
  cv::Mat1b padded_piece, padded_object, grown, edge;
  cv::copyMakeBorder(piece, padded_piece, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::copyMakeBorder(object, padded_object, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat1b table = OuterTable(padded_piece);
  cv::dilate(padded_object, grown, cv::Mat());
  cv::dilate(padded_piece, edge, cv::Mat());
  int rim = 0, touching = 0;
  for (int r = 0; r < table.rows; ++r) {
    for (int c = 0; c < table.cols; ++c) {
      if (!table(r, c) || !edge(r, c)) continue;
      rim++;
      touching += grown(r, c) > 0;
    }
  }
  if (touching > kMaxLeaningRimShare * rim) return {};
  return object;
}

Mask RidgeOffRegularProfile(const cv::Mat1b& piece, const cv::Mat1f& depth, double scale) {
  if (cv::countNonZero(piece) == 0) return {};
  Mask flat = OffProfile(piece, depth, Profile::kFlat, scale);
  return flat.empty() ? OffProfile(piece, depth, Profile::kRound, scale) : flat;
}

}  // namespace

std::vector<Mask> SplitByHeight(const Mask& piece, const cv::Mat& depth, double scale) {
  cv::Mat1i label;
  int count = LabelSurfaces(piece, depth, label);
  if (count < 2) return {};
  std::vector<Outline> outlines =
      MeasureOutlines(piece, WideHoles(piece, scale), depth, label, count);
  double area = cv::countNonZero(piece);
  int rim = 0;  // the piece's outer outline: every surface's border with the table round it
  for (const Outline& o : outlines) rim += o.outside;
  Mask base = piece.clone();
  std::vector<Mask> parts;
  for (int l = 1; l <= count; ++l) {
    const Outline& o = outlines[l];
    if (o.area < kMinArea * scale * scale || o.area > kMaxShare * area) continue;
    if (o.outside > kMaxRimShare * rim) continue;
    if (o.inside < kMinInside * (o.inside + o.outside)) continue;
    if (o.raised < kMinRaised * o.inside) continue;
    Mask surface = label == l;
    if (IsRing(surface, o.area)) continue;
    base.setTo(0, surface);
    parts.push_back(surface);
  }
  if (parts.empty()) return {};
  parts.insert(parts.begin(), base);
  return parts;
}

std::vector<Mask> SplitByRegularProfile(const Mask& piece, const cv::Mat& depth, double scale) {
  Mask ridge = RidgeOffRegularProfile(piece, depth, scale);
  if (ridge.empty()) return {};
  Mask base = piece.clone();
  base.setTo(0, ridge);
  return {base, ridge};
}

}  // namespace i2a::perception
