// The selection half of SAM's automatic mask generator (segment_anything's
// SamAutomaticMaskGenerator with one crop, the whole image): a grid of point prompts, then, of
// the masks the decoder gives for them, those whose predicted IoU is above a threshold and whose
// stability score (the IoU of the mask thresholded a little above and a little below) is at
// least another, box non-maximum suppression on predicted IoU, and small-region removal (holes
// filled and islands dropped under an area, a second suppression preferring masks that needed
// neither). The decoding itself is the sam segmenter's (sam_segmenter.h); this part works on
// logits, so it is tested on fixed ones against a Python transcription of SAM's code.
// Sorting by score is stable here (SAM's torch sort leaves ties in any order).
//
//   std::vector<perception::MaskCandidate> c = perception::FilterCandidates(logits, iou, 0, p);
//   std::vector<Mask> masks = perception::SelectMasks(std::move(c), p);
#pragma once

#include <array>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

// SAM's defaults, small-region removal at the area of its README's example
struct MaskGeneratorParams {
  int points_per_side = 32;
  int points_per_batch = 64;
  float pred_iou_thresh = 0.88f;
  float stability_score_thresh = 0.95f;
  float stability_score_offset = 1.0f;
  float box_nms_thresh = 0.7f;
  int min_mask_region_area = 100;  // 0 keeps masks as decoded
};

// the grid's points as fractions of the image's width and height (x, y), row by row
std::vector<std::array<double, 2>> PointGrid(int per_side);

struct MaskCandidate {
  Mask mask;            // CV_8UC1, 0 or 255
  float iou = 0;        // the decoder's predicted IoU
  float stability = 0;  // SAM's stability score
  cv::Vec4i box;        // x0, y0, x1, y1, inclusive (all 0 for an empty mask)
};

// SAM's stability score of mask logits: pixels above threshold + offset over pixels above
// threshold - offset
float StabilityScore(const cv::Mat1f& logits, float threshold, float offset);

// the decoded masks (logits, each with its predicted IoU) that pass both thresholds, binarised
// at `mask_threshold`
std::vector<MaskCandidate> FilterCandidates(const std::vector<cv::Mat1f>& logits,
                                            const std::vector<float>& iou, float mask_threshold,
                                            const MaskGeneratorParams& params);

// suppression, then small-region removal (when min_mask_region_area > 0): the kept masks, best
// first
std::vector<Mask> SelectMasks(std::vector<MaskCandidate> candidates,
                              const MaskGeneratorParams& params);

}  // namespace i2a::perception
