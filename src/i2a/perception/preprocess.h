// Image pre-processing for the classic segmenter: what the background looks like (the table's
// grey, or black around a prompt asset), where shadows fall on it, and shadow removal (the
// paper's grey-threshold filter, adapted to this world's renders).
//
// The renders are clean: the lit table is one grey (50, 50, 50), its shadows one darker grey
// (41, 41, 41), a prompt asset's surround pure black. So the background is the image's most
// common neutral grey, and shadows are the most common neutral grey a little darker than it,
// in regions that touch the table (a dark speckle inside a granite object is not a shadow).
//
//   perception::Background bg = perception::EstimateBackground(frame.rgb);
//   Image clean = perception::RemoveShadows(frame.rgb, bg);   // shadows painted table grey
//   Mask fg = perception::ForegroundMask(clean, bg);
#pragma once

#include "i2a/core/image.h"

namespace i2a::perception {

struct Background {
  cv::Vec3b colour{0, 0, 0};  // the table grey, or black for an object alone
  bool has_shadow = false;    // whether a shadow grey was found
  uint8_t shadow = 0;         // the grey of shadows on the table
};

// the background and shadow greys of an RGB image
Background EstimateBackground(const Image& rgb);

// whether a pixel is background: within a few levels of the background colour in every channel
bool IsBackground(const cv::Vec3b& pixel, const Background& background);

// shadow pixels: near the shadow grey, neutral, in a region that touches the table
Mask ShadowMask(const Image& rgb, const Background& background);

// a copy of the image with shadows painted in the background colour (the image itself when
// there is no shadow grey)
Image RemoveShadows(const Image& rgb, const Background& background);
// the same with the shadow mask already at hand
Image PaintShadows(const Image& rgb, const Background& background, const Mask& shadows);

// pixels that are not background
Mask ForegroundMask(const Image& rgb, const Background& background);

// pixels of the table's grey or of its shadows' grey wherever they lie, also inside an object's
// outline (where the table shows through a hole, lit or in shadow)
Mask TableGreyMask(const Image& rgb, const Background& background);

}  // namespace i2a::perception
