// Splitting a connected piece of foreground into the objects it holds: an object resting
// inside a bowl, a container or a pan (the base's mask then holds the base's own pixels only),
// or objects of unlike looks that touch. Pieces of one look stay whole (a striped or dotted
// object, a frame, a letter). See split.cc for how.
//
//   std::vector<Mask> objects = perception::SplitComponent(rgb, component, shadows);
#pragma once

#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

// one mask per object in `component` (a CV_8UC1 mask of the image's size); `table_shadow`
// marks the shadows on the table that pre-processing painted over (empty when it did not run)
std::vector<Mask> SplitComponent(const Image& rgb, const Mask& component, const Mask& table_shadow);

}  // namespace i2a::perception
