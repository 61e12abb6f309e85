// The texture catalogue: every VIMA texture name as an image this project generates.
//
// A texture is either a flat colour (rendered as a material colour, no image) or a pattern image
// (RGB, kTextureSize square, mapped once over an object's footprint: u along x, v along y).
// Names are VIMA's: the nine colours ("red"), two-colour stripes and polka dots
// ("red and yellow stripe", "green and blue polka dot"), swirls and paisleys ("red swirl",
// "blue paisley"), the image-like textures ("brick", "tiles", "wooden", "granite", "plastic",
// "polka dot", "checkerboard", "tiger", "magma", "rainbow") and the dark variants of colours,
// stripes, polka dots and swirls ("dark red", "dark red and yellow stripe"; value - 0.3 in HSV).
// Every image is drawn by code from geometry and fixed-seed noise, the same on every machine.
// One more name, kNeutralTexture, is VIMA's neutral grey for prompt images that show an object's
// shape without its texture (the novel-word tasks); FindTexture knows it, but TextureNames, the
// vocabulary perception and program writers read, does not list it: no scene object wears it.
// The catalogue is built once, on first use, and is safe to read from many threads. A copied
// Texture shares its pixels with the catalogue (cv::Mat): clone the image before writing to it.
//
//   const assets::Texture& t = assets::FindTexture("red and yellow stripe");
//   if (t.is_flat) use(t.rgb); else use(t.image);
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::assets {

// side of every pattern image in pixels
inline constexpr int kTextureSize = 128;
// the flat grey (186, 176, 172) of VIMA's neutral prompt images
inline constexpr std::string_view kNeutralTexture = "neutral grey";

struct Texture {
  std::string name;
  bool is_flat = false;
  cv::Vec3b rgb;  // the flat colour, or the pattern's mean colour
  Image image;    // pattern image (RGB, kTextureSize square); empty for a flat colour
};

// the texture of that name; throws InputError naming the unknown name and listing the known ones
const Texture& FindTexture(std::string_view name);
// the same texture generated afresh rather than taken from the cache (for tests and tools)
Texture GenerateTexture(std::string_view name);
// every texture name of the catalogue, in catalogue order (kNeutralTexture is not one of them)
const std::vector<std::string>& TextureNames();
// the nine VIMA flat colours (blue, red, green, orange, yellow, purple, pink, cyan, olive)
const std::vector<std::string>& ColourNames();

// a labelled contact sheet: every texture as a tile with its name under it, in catalogue order.
// Each pattern is shown as it looks when sampled `sample_px` pixels across (25 is about an
// object in a scene image), scaled back up to kTextureSize with visible pixels; the default
// shows the full-resolution images. Throws InputError unless 1 <= sample_px <= kTextureSize.
Image TextureSheet(int sample_px = kTextureSize);

}  // namespace i2a::assets
