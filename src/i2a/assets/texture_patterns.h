// Pattern generators behind the texture catalogue (texture.h); use FindTexture rather than these.
//
// Each returns a kTextureSize square RGB image drawn from geometry and fixed-seed noise, so the
// same call gives the same pixels on every machine. Sizes are chosen for the scene scale: an
// object covers about 25 x 25 scene pixels, so every motif stays several scene pixels wide.
//
//   Image img = patterns::Stripes({255, 87, 89}, {237, 201, 72});
#pragma once

#include "i2a/core/image.h"

namespace i2a::assets::patterns {

using Rgb = cv::Vec3b;

// diagonal bands alternating between the two colours, five bands across the image
Image Stripes(Rgb first, Rgb second);
// round dots of `dot` on `ground` in a staggered grid, four dots across
Image PolkaDots(Rgb ground, Rgb dot);
// the colour with two spiral arms in a lighter shade edged by a darker one
Image Swirl(Rgb colour);
// teardrop paisley motifs in the colour, with concentric outlines, on a light tint of it
Image Paisley(Rgb colour);

// red-brown bricks in running bond with light mortar joints
Image Brick();
// cream square ceramic tiles with dark grout
Image Tiles();
// blond wood with darker wavy grain
Image Wooden();
// grey stone speckled with black, white and pink grains
Image Granite();
// glossy pale ice-blue plastic with soft highlights
Image Plastic();
// white dots on black in the polka-dot grid
Image ClassicPolkaDots();
// black and white squares, four across
Image Checkerboard();
// orange fur with wavy tapering black stripes
Image Tiger();
// dark crust with glowing red, orange and yellow veins
Image Magma();
// seven spectrum bands, red to violet, one after another along v
Image Rainbow();

// the colour with its HSV value lowered by 0.3 (hue and saturation kept; black below 0.3)
Rgb Darken(Rgb colour);
// every pixel darkened the same way
Image Darken(const Image& image);

}  // namespace i2a::assets::patterns
