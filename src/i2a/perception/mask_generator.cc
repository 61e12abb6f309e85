#include "i2a/perception/mask_generator.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace i2a::perception {
namespace {

// SAM's batched_mask_to_box
cv::Vec4i Box(const Mask& m) {
  cv::Rect r = cv::boundingRect(m);
  if (r.empty()) return {0, 0, 0, 0};
  return {r.x, r.y, r.x + r.width - 1, r.y + r.height - 1};
}

// torchvision's box IoU (areas as (x1 - x0) * (y1 - y0)); NaN for two empty boxes
float BoxIou(const cv::Vec4i& a, const cv::Vec4i& b) {
  auto area = [](const cv::Vec4i& x) { return static_cast<float>((x[2] - x[0]) * (x[3] - x[1])); };
  float w = static_cast<float>(std::max(0, std::min(a[2], b[2]) - std::max(a[0], b[0])));
  float h = static_cast<float>(std::max(0, std::min(a[3], b[3]) - std::max(a[1], b[1])));
  float inter = w * h;
  return inter / (area(a) + area(b) - inter);
}

// torchvision's nms: the kept indices, best score first
std::vector<int> BoxNms(const std::vector<cv::Vec4i>& boxes, const std::vector<float>& scores,
                        float threshold) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a] > scores[b]; });
  std::vector<int> kept;
  std::vector<bool> suppressed(boxes.size(), false);
  for (int i : order) {
    if (suppressed[i]) continue;
    kept.push_back(i);
    for (int j : order) {
      if (!suppressed[j] && j != i && BoxIou(boxes[i], boxes[j]) > threshold) suppressed[j] = true;
    }
  }
  return kept;
}

// SAM's remove_small_regions: holes (background regions) or islands (foreground regions) under
// `area` filled or dropped; whether anything changed
bool RemoveSmallRegions(Mask& mask, int area, bool holes) {
  Mask working = holes ? (mask == 0) : (mask != 0);
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(working, labels, stats, centroids, 8, CV_32S);
  std::vector<bool> small(n, false);
  bool any = false;
  int largest = 1;
  for (int i = 1; i < n; ++i) {
    small[i] = stats.at<int>(i, cv::CC_STAT_AREA) < area;
    any = any || small[i];
    if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = i;
  }
  if (!any) return false;
  // holes: the mask (label 0 of the background) plus the small holes; islands: the regions that
  // are not small, or the largest when all are
  std::vector<bool> fill(n, false);
  bool kept_any = false;
  for (int i = 0; i < n; ++i) {
    fill[i] = holes ? (i == 0 || small[i]) : (i != 0 && !small[i]);
    kept_any = kept_any || fill[i];
  }
  if (!holes && !kept_any) fill[largest] = true;
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    uint8_t* m = mask.ptr<uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) m[c] = fill[l[c]] ? 255 : 0;
  }
  return true;
}

std::vector<cv::Vec4i> Boxes(const std::vector<MaskCandidate>& c) {
  std::vector<cv::Vec4i> boxes;
  for (const MaskCandidate& m : c) boxes.push_back(m.box);
  return boxes;
}

}  // namespace

std::vector<std::array<double, 2>> PointGrid(int per_side) {
  double offset = 1.0 / (2 * per_side);
  std::vector<double> side(per_side);
  for (int i = 0; i < per_side; ++i) {
    side[i] = per_side == 1 ? offset : offset + i * ((1 - 2 * offset) / (per_side - 1));
  }
  side.back() = per_side == 1 ? offset : 1 - offset;  // numpy's linspace ends on its stop
  std::vector<std::array<double, 2>> points;
  for (int r = 0; r < per_side; ++r) {
    for (int c = 0; c < per_side; ++c) points.push_back({side[c], side[r]});
  }
  return points;
}

float StabilityScore(const cv::Mat1f& logits, float threshold, float offset) {
  int intersections = cv::countNonZero(logits > threshold + offset);
  int unions = cv::countNonZero(logits > threshold - offset);
  return static_cast<float>(intersections) / static_cast<float>(unions);
}

std::vector<MaskCandidate> FilterCandidates(const std::vector<cv::Mat1f>& logits,
                                            const std::vector<float>& iou, float mask_threshold,
                                            const MaskGeneratorParams& params) {
  std::vector<MaskCandidate> out;
  for (size_t i = 0; i < logits.size(); ++i) {
    if (params.pred_iou_thresh > 0 && !(iou[i] > params.pred_iou_thresh)) continue;
    float stability = StabilityScore(logits[i], mask_threshold, params.stability_score_offset);
    if (params.stability_score_thresh > 0 && !(stability >= params.stability_score_thresh)) {
      continue;
    }
    Mask mask = logits[i] > mask_threshold;
    cv::Vec4i box = Box(mask);
    out.push_back({.mask = mask, .iou = iou[i], .stability = stability, .box = box});
  }
  return out;
}

std::vector<Mask> SelectMasks(std::vector<MaskCandidate> candidates,
                              const MaskGeneratorParams& params) {
  std::vector<float> scores;
  for (const MaskCandidate& c : candidates) scores.push_back(c.iou);
  std::vector<MaskCandidate> kept;
  for (int i : BoxNms(Boxes(candidates), scores, params.box_nms_thresh)) {
    kept.push_back(std::move(candidates[i]));
  }
  if (params.min_mask_region_area > 0) {
    // masks that needed no change score 1, the others 0, so that suppression prefers them
    std::vector<float> unchanged;
    for (MaskCandidate& c : kept) {
      bool changed = RemoveSmallRegions(c.mask, params.min_mask_region_area, true);
      changed = RemoveSmallRegions(c.mask, params.min_mask_region_area, false) || changed;
      unchanged.push_back(changed ? 0.f : 1.f);
      c.box = Box(c.mask);
    }
    std::vector<MaskCandidate> again;
    for (int i : BoxNms(Boxes(kept), unchanged, params.box_nms_thresh)) {
      again.push_back(std::move(kept[i]));
    }
    kept = std::move(again);
  }
  std::vector<Mask> out;
  for (MaskCandidate& c : kept) out.push_back(std::move(c.mask));
  return out;
}

}  // namespace i2a::perception
