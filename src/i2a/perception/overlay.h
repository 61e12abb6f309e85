// Pictures of masks, for people: each mask painted in its own colour over a dimmed image, with
// its outline and its index, so a failure report shows what was found where.
//
//   WritePng("masks.png", perception::PaintMasks(frame.rgb, masks, 3));
#pragma once

#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

// the image enlarged `zoom` times (nearest pixel, so that numbers are legible on a 128-row view)
// and dimmed, each mask tinted in a colour of its own with a white outline and its index (0-based,
// in the vector's order) at its centre; the image is not changed
Image PaintMasks(const Image& rgb, const std::vector<Mask>& masks, int zoom = 1);

}  // namespace i2a::perception
