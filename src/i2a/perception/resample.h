// Image resizing exactly as Pillow does it (Image.resize with the bilinear or bicubic filter):
// the resampling CLIP's and SAM's own preprocessing applies, so that the models see the pixels
// they saw in Python. Pillow's filters are wider than OpenCV's when shrinking (they average every
// source pixel under the output one) and its bicubic uses a = -0.5; it resamples horizontally
// then vertically in 8-bit fixed point, rounding between the passes, and so does this.
//
//   Image small = perception::ResizeLikePillow(rgb, cv::Size(224, 180), PillowFilter::kBicubic);
#pragma once

#include "i2a/core/image.h"

namespace i2a::perception {

enum class PillowFilter { kBilinear, kBicubic };

// `rgb` (CV_8UC3) resized to `size`
Image ResizeLikePillow(const Image& rgb, cv::Size size, PillowFilter filter);

}  // namespace i2a::perception
