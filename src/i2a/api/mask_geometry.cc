#include "i2a/api/mask_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "i2a/script/error.h"

namespace i2a::api {
namespace {

// how many pixels of depth one pixel of distance from the centroid is worth: grasps stay near
// the middle of the object unless the middle is off the material
constexpr double kCentreWeight = 0.25;

// how far (pixels) the pixel centre (r, c) lies from the nearest point of `points`; far for none
double NearestDistance(const std::vector<PixelXY>& points, double r, double c) {
  double nearest = 1e9;
  for (const PixelXY& p : points) nearest = std::min(nearest, std::hypot(r - p.row, c - p.col));
  return nearest;
}

// the indices [begin, end) where a predicate holds
struct Span {
  int begin = 0, end = 0;

  // for a predicate over [0, n) that holds on a prefix or on a suffix (or everywhere, or
  // nowhere): its ends and one binary search for where it changes
  template <typename Holds>
  static Span Of(int n, Holds holds) {
    if (n == 0) return {};
    bool first = holds(0), last = holds(n - 1);
    if (first == last) return first ? Span{0, n} : Span{};
    // holds(lo) == first and holds(hi) == last
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      int mid = lo + (hi - lo) / 2;
      (holds(mid) == first ? lo : hi) = mid;
    }
    return first ? Span{0, hi} : Span{hi, n};
  }

  Span& operator&=(const Span& other) {
    begin = std::max(begin, other.begin);
    end = std::max(begin, std::min(end, other.end));
    return *this;
  }
};

struct Largest {
  int label = 0;      // 0: no blob
  bool tied = false;  // another blob has its area
};

// the largest 8-connected blob of `mask` in `labels`: the first, in the labels' order, of those
// of the largest area
Largest LargestBlob(const Mask& mask, cv::Mat& labels, cv::Mat& stats) {
  cv::Mat centroids;
  int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  Largest largest;
  for (int i = 1; i < n; ++i) {
    int area = stats.at<int>(i, cv::CC_STAT_AREA);
    int best = largest.label ? stats.at<int>(largest.label, cv::CC_STAT_AREA) : -1;
    if (area > best) {
      largest = {i, false};
    } else if (area == best) {
      largest.tied = true;
    }
  }
  return largest;
}

}  // namespace

PixelXY MaskCentre(const Mask& mask) {
  // the moments m00, m10 and m01 counted over the mask's box only, as integers: cv::moments
  // sums the same integers (exactly, in doubles), so the centre is the same to the last bit at a
  // fraction of the cost of its pass over the whole image
  cv::Rect box = MaskBox(mask);
  int64_t area = 0, col_sum = 0, row_sum = 0;
  for (int r = box.y; r < box.y + box.height; ++r) {
    const uchar* p = mask.ptr<uchar>(r);
    int64_t in_row = 0;
    for (int c = box.x; c < box.x + box.width; ++c) {
      if (!p[c]) continue;
      ++in_row;
      col_sum += c;
    }
    area += in_row;
    row_sum += in_row * r;
  }
  if (area == 0) throw script::HostError("ValueError", "the mask is empty");
  double m00 = static_cast<double>(area);
  return {static_cast<double>(row_sum) / m00 + 0.5, static_cast<double>(col_sum) / m00 + 0.5};
}

PixelXY GraspPixel(const Mask& mask, const std::vector<PixelXY>& avoid, double radius) {
  PixelXY centre = MaskCentre(mask);
  // the depth is measured in the mask's box with a border of zeros round it: the pixel off the
  // mask nearest to any of its pixels lies in the box or on that border (a pixel farther out is
  // farther away), and the border keeps material touching the image edge from being taken as
  // deep, so the depths are those of the whole image at a fraction of its pixels
  cv::Rect box = MaskBox(mask);
  cv::Mat padded, depth;
  cv::copyMakeBorder(mask(box), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double best = 0, farthest = -1;
  std::optional<PixelXY> at;
  PixelXY away = centre;
  for (int r = box.y; r < box.y + box.height; ++r) {
    const float* d = depth.ptr<float>(r - box.y + 1) + 1;
    for (int c = box.x; c < box.x + box.width; ++c) {
      float deep = d[c - box.x];
      if (deep <= 0) continue;
      double off = NearestDistance(avoid, r + 0.5, c + 0.5);
      if (off > farthest) {
        farthest = off;
        away = {r + 0.5, c + 0.5};
      }
      if (off <= radius) continue;
      double score = deep - kCentreWeight * std::hypot(r + 0.5 - centre.row, c + 0.5 - centre.col);
      if (!at || score > best) {
        best = score;
        at = PixelXY{r + 0.5, c + 0.5};
      }
    }
  }
  // every pixel lies near a point to avoid: the one farthest from them
  return at.value_or(away);
}

Mask FilledMask(const Mask& mask) {
  // flood the outside from a border of zeros round the mask's box; what it does not reach is the
  // mask or its holes. Every pixel beyond the box reaches the image's edge in a straight line of
  // zeros, so a hole of the box is a hole of the whole image
  Mask filled = Mask::zeros(mask.size(), CV_8UC1);
  cv::Rect box = MaskBox(mask);
  if (box.empty()) return filled;
  Mask padded;
  cv::copyMakeBorder(mask(box), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  Mask outside = padded.clone();
  cv::floodFill(outside, cv::Point(0, 0), 255);
  Mask holes = ~outside;
  Mask in_box = padded | holes;
  in_box(cv::Rect(1, 1, box.width, box.height)).copyTo(filled(box));
  return filled;
}

std::optional<PixelXY> FreestPixel(const Mask& obstacles, double clearance) {
  Mask free = obstacles == 0;
  // the image border counts as an obstacle
  free.row(0).setTo(0);
  free.row(free.rows - 1).setTo(0);
  free.col(0).setTo(0);
  free.col(free.cols - 1).setTo(0);
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double max_dist = 0;
  cv::Point at;
  cv::minMaxLoc(dist, nullptr, &max_dist, nullptr, &at);
  if (max_dist < clearance) return std::nullopt;
  return PixelXY{at.y + 0.5, at.x + 0.5};
}

Mask ChangedBlob(const Image& before, const Image& after, const Mask& region, int level) {
  // the change is looked for in the region's box and two pixels round it: the opening reads a
  // pixel's neighbours, and beyond the box every pixel is off the region, so the opened pixels,
  // and so the blobs, are those of the whole image
  Mask changed = Mask::zeros(region.size(), CV_8UC1);
  cv::Rect box = MaskBox(region);
  if (box.empty()) return changed;
  cv::Rect near = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) &
                  cv::Rect(0, 0, region.cols, region.rows);
  cv::Mat diff;
  cv::absdiff(before(near), after(near), diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::Mat most = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  Mask near_changed = (most > level) & region(near);
  cv::morphologyEx(near_changed, near_changed, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8UC1));
  cv::Mat labels, stats;
  Largest largest = LargestBlob(near_changed, labels, stats);
  if (!largest.label) return changed;
  if (!largest.tied) {
    Mask(labels == largest.label).copyTo(changed(near));
    return changed;
  }
  // blobs of the same largest area: the one taken is the first in the whole image's labels,
  // whose order a smaller image's labels need not keep
  near_changed.copyTo(changed(near));
  return labels == LargestBlob(changed, labels, stats).label;
}

TurnScorer::TurnScorer(const Mask& from, const Mask& to)
    : from_(from),
      to_(to),
      from_centre_(MaskCentre(from)),
      to_centre_(MaskCentre(to)),
      from_box_(MaskBox(from)),
      to_area_(cv::countNonZero(to)) {}

double TurnScorer::Overlap(double degrees) const {
  // the turn about from's centroid moved onto to's, as cv::warpAffine is given it
  const PixelXY& a = from_centre_;
  const PixelXY& b = to_centre_;
  cv::Mat turn = cv::getRotationMatrix2D(
      cv::Point2f(static_cast<float>(a.col - 0.5), static_cast<float>(a.row - 0.5)), degrees, 1.0);
  turn.at<double>(0, 2) += b.col - a.col;
  turn.at<double>(1, 2) += b.row - a.row;
  const double* m = turn.ptr<double>();
  // cv::warpAffine's own inverse, term for term, so that every pixel lands where it lands there
  double d = m[0] * m[4] - m[1] * m[3];
  d = d != 0 ? 1. / d : 0;
  double inv[6] = {m[4] * d, m[1] * -d, 0, m[3] * -d, m[0] * d, 0};
  inv[2] = -inv[0] * m[2] - inv[1] * m[5];
  inv[5] = -inv[3] * m[2] - inv[4] * m[5];
  // only pixels near where from's box lands can take its material
  cv::Rect reach = LandingBox(m) & cv::Rect(0, 0, to_.cols, to_.rows);
  // cv::warpAffine's nearest sampling: source coordinates in fixed point with 10 bits of
  // fraction, the column term per column and the row term per row, rounded to nearest even
  constexpr int kBits = 10;
  constexpr double kScale = 1 << kBits;
  std::vector<int> col_x(reach.width), col_y(reach.width);
  for (int i = 0; i < reach.width; ++i) {
    int x = reach.x + i;
    col_x[i] = static_cast<int>(std::lrint(inv[0] * x * kScale));
    col_y[i] = static_cast<int>(std::lrint(inv[3] * x * kScale));
  }
  constexpr int kHalf = 1 << (kBits - 1);
  int turned = 0, overlap = 0;
  const int x0 = from_box_.x, x1 = from_box_.x + from_box_.width;
  const int y0 = from_box_.y, y1 = from_box_.y + from_box_.height;
  for (int y = reach.y; y < reach.y + reach.height; ++y) {
    int row_x = static_cast<int>(std::lrint((inv[1] * y + inv[2]) * kScale)) + kHalf;
    int row_y = static_cast<int>(std::lrint((inv[4] * y + inv[5]) * kScale)) + kHalf;
    auto sx = [&](int i) { return (row_x + col_x[i]) >> kBits; };
    auto sy = [&](int i) { return (row_y + col_y[i]) >> kBits; };
    // the columns whose source lies in from's box: each bound holds on a prefix or a suffix of
    // the row, as the source coordinates rise or fall monotonically along it
    Span in = Span::Of(reach.width, [&](int i) { return sx(i) >= x0; });
    in &= Span::Of(reach.width, [&](int i) { return sx(i) < x1; });
    in &= Span::Of(reach.width, [&](int i) { return sy(i) >= y0; });
    in &= Span::Of(reach.width, [&](int i) { return sy(i) < y1; });
    const uchar* target = to_.ptr<uchar>(y) + reach.x;
    for (int i = in.begin; i < in.end; ++i) {
      uchar material = from_.at<uchar>(sy(i), sx(i));
      if (!material) continue;
      ++turned;
      if (material & target[i]) ++overlap;
    }
  }
  int total = turned + to_area_ - overlap;
  return total > 0 ? static_cast<double>(overlap) / total : 0.0;
}

cv::Rect TurnScorer::LandingBox(const double* m) const {
  // from's box a pixel wider each way, its corners turned, and two pixels of margin for rounding
  double x0 = from_box_.x - 1, y0 = from_box_.y - 1;
  double x1 = from_box_.x + from_box_.width + 1, y1 = from_box_.y + from_box_.height + 1;
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (double x : {x0, x1}) {
    for (double y : {y0, y1}) {
      double tx = m[0] * x + m[1] * y + m[2], ty = m[3] * x + m[4] * y + m[5];
      lo_x = std::min(lo_x, tx);
      hi_x = std::max(hi_x, tx);
      lo_y = std::min(lo_y, ty);
      hi_y = std::max(hi_y, ty);
    }
  }
  int left = static_cast<int>(std::floor(lo_x)) - 2, top = static_cast<int>(std::floor(lo_y)) - 2;
  int right = static_cast<int>(std::ceil(hi_x)) + 2, bottom = static_cast<int>(std::ceil(hi_y)) + 2;
  return cv::Rect(left, top, right - left + 1, bottom - top + 1);
}

double TurnOverlap(const Mask& from, const Mask& to, double degrees) {
  return TurnScorer(from, to).Overlap(degrees);
}

double MaskTurnDegrees(const Mask& from, const Mask& to) {
  TurnScorer scorer(from, to);
  double best_iou = -1;
  int best = 0;
  for (int degrees = -180; degrees < 180; ++degrees) {
    double iou = scorer.Overlap(degrees);
    if (iou > best_iou) {
      best_iou = iou;
      best = degrees;
    }
  }
  return best;
}

}  // namespace i2a::api
