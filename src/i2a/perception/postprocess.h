// Mask post-processing (the paper's, with sizes tuned for this world): drop masks whose box is
// too small or too large to be an object, open each mask (3 x 3) to cut off slivers and specks
// (the mask's own pixels next to what the opening kept come back, so corners stay), drop what
// is left too small, and suppress masks that overlap a larger one (non-maximum suppression).
//
// Sizes are in pixels of a 128-row view and grow with the image: a 256-row view doubles every
// side and quadruples every area.
//
//   std::vector<Mask> kept = perception::Postprocess(masks, {});
#pragma once

#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

struct PostprocessParams {
  // a mask's box must be at least this wide or tall (the smallest object, a letter's stroke
  // seen end-on, is ~6 px; the paper's 10 would drop letters)
  int min_box_side = 5;
  // ... and at most this (the pan, the longest object, is ~75 px; the paper's 100 also works)
  int max_box_side = 120;
  // ... and cover at least this many pixels before opening (the smallest object, the sweeping
  // tasks' small block, covers ~60 px; the paper's 100 would drop it)
  int min_area = 40;
  // side of the square opening kernel (the paper's 3)
  int open_kernel = 3;
  // what is left after opening must cover at least this many pixels (the paper's 50; a small
  // block keeps ~45)
  int min_area_after_open = 30;
  // a mask overlapping a larger kept one by more than this IoU is dropped (the paper's 0.3)
  double nms_iou = 0.3;
};

// the post-processed masks (each the size of its frame, whose height sets the scale), largest
// first
std::vector<Mask> Postprocess(std::vector<Mask> masks, const PostprocessParams& params = {});

// the masks that survive non-maximum suppression at `iou`, largest first
std::vector<Mask> SuppressOverlaps(std::vector<Mask> masks, double iou);

}  // namespace i2a::perception
