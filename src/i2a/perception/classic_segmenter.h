// The classic segmenter: every object in an RGB image from colour and geometry alone, no model
// weights and no ground truth (the default behind perception::MakeSegmenter("classic")).
//
// Pipeline: (pre-processing) estimate the background grey and paint its shadows over; the
// foreground is what differs from the background; its connected components are split into
// objects (split.h: an object inside a bowl, two objects that touch); (post-processing) size
// filter, opening, non-maximum suppression. A base with an object inside gives two masks, and
// the base's mask holds only the base's own pixels (what the camera sees of it).
//
//   std::unique_ptr<perception::Segmenter> seg = perception::MakeClassicSegmenter();
//   std::vector<Mask> masks = seg->Segment(frame, {.preprocess = true, .postprocess = true});
#pragma once

#include <memory>

#include "i2a/perception/segmenter.h"

namespace i2a::perception {

std::unique_ptr<Segmenter> MakeClassicSegmenter();

}  // namespace i2a::perception
