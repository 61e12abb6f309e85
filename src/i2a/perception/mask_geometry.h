// The geometry of an object's mask seen from above, finer than the zero-shot classifier's
// reading of its shape: how convex its outline is, its holes, its corners and how strongly its
// outline repeats k times round its centre (a hexagon's six corners, a pentagon's five; a round
// and a ring none). Presence (presence.h) compares a crop's geometry with the catalogue
// footprint of the shape named, to refuse words whose shape the crop's own outline contradicts.
//
//   perception::MaskGeometry g = perception::ReadGeometry(crop.mask, crop.frame_size.height / 128.0);
//   // g.holes == 1 and g.solidity > 0.95 for a ring; g.Harmonic(6) about 0.027 for a hexagon
//   bool not_hexagon = perception::Contradicts(g, perception::KindGeometry(
//       assets::FindKind("hexagon")));   // true for a round's or a pentagon's mask
#pragma once

#include <array>
#include <string>

#include "i2a/assets/catalogue.h"
#include "i2a/core/image.h"

namespace i2a::perception {

// the harmonics of the outline read (k = 2 .. kTopHarmonic)
inline constexpr int kTopHarmonic = 8;

struct MaskGeometry {
  double pixels = 0;    // the mask's pixels, in a 128-row view
  double solidity = 0;  // the outer outline's area (holes filled) over its convex hull's
  int holes = 0;        // holes of at least kMinHoleShare of the outer outline's area
  double hole_share = 0;  // the area of those holes over the outer outline's
  int corners = 0;        // vertices of the outer outline as a polygon (within 2% of its length)
  // the outline's distance from its centroid as a function of the angle, its k-th Fourier
  // coefficient's magnitude over its mean (k = 2 .. kTopHarmonic): 0 for a circle
  std::array<double, kTopHarmonic - 1> harmonics{};
  double Harmonic(int k) const { return harmonics[k - 2]; }
};

// a hole this share of the outer outline's area or more is the shape's own (a ring's, a letter
// A's), not a speck of its texture the segmenter left out
inline constexpr double kMinHoleShare = 0.03;

// the geometry of the mask's largest outline (`scale`: the view's rows / 128); all zero for an
// empty mask
MaskGeometry ReadGeometry(const Mask& mask, double scale);

// the kind's footprint as the top camera sees it at scale 1 (a 128-row view, 3.9 mm a pixel)
Mask KindFootprint(const assets::ObjectKind& kind);
// the geometry of that footprint; read once per kind, safe from many threads
const MaskGeometry& KindGeometry(const assets::ObjectKind& kind);

// The harmonic a kind's outline repeats most, when it is at least kCornerHarmonic: the number
// of its corners for a regular polygon (a hexagon 6, a pentagon 5, a block 4, a triangle 3), its
// strongest departure from a circle for other shapes (a letter T's 3); 0 for none (a round, a
// ring).
inline constexpr double kCornerHarmonic = 0.02;
int StrongestHarmonic(const MaskGeometry& g);

// Whether an outline seen whole cannot be the kind's: it has a hole where the kind has none (a
// ring is no round), or it shows under kCornerShare of the kind's strongest harmonic (a round or
// a pentagon shows no hexagon's six corners; a ring none of a letter's). Objects seen whole show
// 0.7 or more of their kind's (the catalogue's scenes), other kinds under 0.5.
inline constexpr double kCornerShare = 0.5;
bool Contradicts(const MaskGeometry& seen, const MaskGeometry& kind);

}  // namespace i2a::perception
