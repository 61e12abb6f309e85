// How each object kind of the catalogue is built (internal to assets/; use catalogue.h).
//
// A builder takes the kind's declared size (footprint x and y, height z, in metres) and returns
// the shape as a union of convex parts, with the origin at the footprint centre: the centre of
// rotational symmetry for symmetric kinds, the body's centre for the pan, else the bounding
// box's centre. Letters read upright with +y up and +x to the right.
//
//   Shape a = BuildLetterA({0.10, 0.10, 0.033});
#pragma once

#include "i2a/assets/geometry.h"

namespace i2a::assets {

// shapes_letters.cc: block letters, strokes as convex quads and arcs as annulus sectors
Shape BuildLetterA(const Vec3& size);
Shape BuildLetterE(const Vec3& size);
Shape BuildLetterG(const Vec3& size);
Shape BuildLetterM(const Vec3& size);
Shape BuildLetterR(const Vec3& size);
Shape BuildLetterT(const Vec3& size);
Shape BuildLetterV(const Vec3& size);

// shapes_flat.cc: blocks and the flat kitting shapes
Shape BuildBlock(const Vec3& size);
Shape BuildCross(const Vec3& size);
Shape BuildDiamond(const Vec3& size);
Shape BuildTriangle(const Vec3& size);
Shape BuildFlower(const Vec3& size);
Shape BuildHeart(const Vec3& size);
Shape BuildHexagon(const Vec3& size);
Shape BuildPentagon(const Vec3& size);
Shape BuildStar(const Vec3& size);
Shape BuildLBlock(const Vec3& size);
Shape BuildRing(const Vec3& size);
Shape BuildRound(const Vec3& size);

// shapes_bases.cc: base objects and the sweeping props
Shape BuildBowl(const Vec3& size);
Shape BuildFrame(const Vec3& size);
Shape BuildSquare(const Vec3& size);
Shape BuildContainer(const Vec3& size);
Shape BuildPallet(const Vec3& size);
Shape BuildPan(const Vec3& size);
Shape BuildThreeSidedRectangle(const Vec3& size);
Shape BuildLine(const Vec3& size);

}  // namespace i2a::assets
