// The texture catalogue: every VIMA texture name as an image this project generates.
//
// A texture is either a flat colour (rendered as a material colour, no image) or a pattern image
// (RGB, square, tileable once over an object's footprint). Names are VIMA's:
// "red", "dark red", "red and yellow stripe", "green and blue polka dot", "red swirl",
// "blue paisley", "brick", "tiles", "wooden", "granite", "plastic", "polka dot",
// "checkerboard", "tiger", "magma", "rainbow", and the dark variants ("dark red and yellow stripe").
// Generation is deterministic and cached: the first call builds every image once.
//
//   const assets::Texture& t = assets::FindTexture("red and yellow stripe");
//   if (t.is_flat) use(t.rgb); else use(t.image);
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::assets {

struct Texture {
  std::string name;
  bool is_flat = false;
  cv::Vec3b rgb;  // the flat colour, or the pattern's mean colour
  Image image;    // pattern image (RGB); empty for a flat colour
};

// the texture of that name; throws InputError naming the unknown name and listing the known ones
const Texture& FindTexture(std::string_view name);
// every known texture name, in catalogue order
const std::vector<std::string>& TextureNames();
// the nine VIMA flat colours (blue, red, green, orange, yellow, purple, pink, cyan, olive)
const std::vector<std::string>& ColourNames();

}  // namespace i2a::assets
