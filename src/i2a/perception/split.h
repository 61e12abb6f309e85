// Splitting a connected piece of foreground into the objects it holds: an object resting
// inside a bowl, a container or a pan (the base's mask then holds the base's own pixels only),
// or objects of unlike looks that touch. Pieces of one look stay whole (a striped or dotted
// object, a frame, a letter). With a depth image, an object standing in or on a base is told
// from it by height first (height_split.h), whatever its colours. See split.cc for how.
//
//   perception::Component piece{.mask = mask, .box = cv::boundingRect(mask)};
//   std::vector<Mask> objects = perception::SplitComponent(rgb, piece, shadows, depth);
#pragma once

#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

// a connected piece of foreground: its pixels (a CV_8UC1 mask of the image's size) and their
// bounding box, where all the work on it is done
struct Component {
  Mask mask;
  cv::Rect box;
};

// one mask per object in `component` (each of the image's size); `table_shadow` marks the
// shadows on the table that pre-processing painted over (empty when it did not run); `depth` is
// the view's depth image (CV_32FC1, metres from the camera; empty when unknown)
std::vector<Mask> SplitComponent(const Image& rgb, const Component& component,
                                 const Mask& table_shadow, const cv::Mat& depth = {});

}  // namespace i2a::perception
