// Contact sheets of the catalogue as the world renders it: every object kind and every texture,
// each in its own world, seen by the real top and front cameras, labelled, in a grid.
//
// Each object is shown as prompt images show it (alone on black, at (0.5, 0) with yaw pi/2, so
// letters read upright in the top view), cropped around it. The sheets are for people checking
// that every shape is recognisable and every texture distinct.
//
//   WritePng("objects.png", apps::ObjectSheet());
//   WritePng("textures.png", apps::TextureBlockSheet());
#pragma once

#include "i2a/core/image.h"

namespace i2a::apps {

// every kind of assets::Kinds(), textures cycling through a flat colour, a stripe, a polka dot
// and an image texture, top and front views side by side, captioned with the kind's name and
// the width the tiles span
Image ObjectSheet();
// every name of assets::TextureNames() on a block, top and front views side by side, captioned
Image TextureBlockSheet();

}  // namespace i2a::apps
