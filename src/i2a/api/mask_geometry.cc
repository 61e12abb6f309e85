#include "i2a/api/mask_geometry.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "i2a/script/error.h"

namespace i2a::api {
namespace {

// how many pixels of depth one pixel of distance from the centroid is worth: grasps stay near
// the middle of the object unless the middle is off the material
constexpr double kCentreWeight = 0.25;

}  // namespace

PixelXY MaskCentre(const Mask& mask) {
  cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) throw script::HostError("ValueError", "the mask is empty");
  return {m.m01 / m.m00 + 0.5, m.m10 / m.m00 + 0.5};
}

PixelXY GraspPixel(const Mask& mask) {
  PixelXY centre = MaskCentre(mask);
  cv::Mat depth;
  // a border of zeros so that material touching the image edge is not taken as deep
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double best = -1e9;
  PixelXY at = centre;
  for (int r = 0; r < mask.rows; ++r) {
    const float* d = depth.ptr<float>(r + 1) + 1;
    for (int c = 0; c < mask.cols; ++c) {
      if (d[c] <= 0) continue;
      double score = d[c] - kCentreWeight * std::hypot(r + 0.5 - centre.row, c + 0.5 - centre.col);
      if (score > best) {
        best = score;
        at = {r + 0.5, c + 0.5};
      }
    }
  }
  return at;
}

Mask FilledMask(const Mask& mask) {
  // flood the outside from a border of zeros; what it does not reach is the mask or its holes
  Mask padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  Mask outside = padded.clone();
  cv::floodFill(outside, cv::Point(0, 0), 255);
  Mask holes = ~outside;
  Mask filled = padded | holes;
  return filled(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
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
  cv::Mat diff;
  cv::absdiff(before, after, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::Mat most = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  Mask changed = (most > level) & region;
  cv::morphologyEx(changed, changed, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8UC1));
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(changed, labels, stats, centroids, 8);
  int largest = 0;
  for (int i = 1; i < n; ++i) {
    if (!largest || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) {
      largest = i;
    }
  }
  if (!largest) return Mask::zeros(region.size(), CV_8UC1);
  Mask blob = labels == largest;
  return blob;
}

double TurnOverlap(const Mask& from, const Mask& to, double degrees) {
  PixelXY a = MaskCentre(from), b = MaskCentre(to);
  // OpenCV's positive angle turns counter-clockwise as the image is shown (rows down)
  cv::Mat m = cv::getRotationMatrix2D(
      cv::Point2f(static_cast<float>(a.col - 0.5), static_cast<float>(a.row - 0.5)), degrees, 1.0);
  m.at<double>(0, 2) += b.col - a.col;
  m.at<double>(1, 2) += b.row - a.row;
  Mask turned;
  cv::warpAffine(from, turned, m, to.size(), cv::INTER_NEAREST);
  int overlap = cv::countNonZero(turned & to);
  int total = cv::countNonZero(turned) + cv::countNonZero(to) - overlap;
  return total > 0 ? static_cast<double>(overlap) / total : 0.0;
}

double MaskTurnDegrees(const Mask& from, const Mask& to) {
  double best_iou = -1;
  int best = 0;
  for (int degrees = -180; degrees < 180; ++degrees) {
    double iou = TurnOverlap(from, to, degrees);
    if (iou > best_iou) {
      best_iou = iou;
      best = degrees;
    }
  }
  return best;
}

}  // namespace i2a::api
