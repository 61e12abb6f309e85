// The geometry of an object's mask seen from above, finer than the zero-shot classifier's
// reading of its shape: its holes and how strongly its outline repeats k times round its centre
// (a hexagon's six corners, a pentagon's five; a round and a ring none). Presence (presence.h)
// compares a crop's geometry with the catalogue footprint of the shape named, to refuse words whose
// shape the crop's own outline contradicts.
//
//   double scale = crop.frame_size.height / 128.0;
//   perception::MaskGeometry g = perception::ReadGeometry(crop.mask, scale);
//   // g.holes == 1 for a ring; g.Harmonic(6) about 0.027 for a hexagon, under 0.01 for a round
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
  double pixels = 0;  // the mask's pixels, in a 128-row view
  int holes = 0;      // holes of at least kMinHoleShare of the outer outline's area
  // the outline's distance from its centroid as a function of the angle, its k-th Fourier
  // coefficient's magnitude over its mean (k = 2 .. kTopHarmonic): 0 for a circle
  std::array<double, kTopHarmonic - 1> harmonics{};
  double Harmonic(int k) const { return harmonics[k - 2]; }
};

// A hole this share of the outer outline's area or more is the shape's own (a ring's is 0.30 to
// 0.36 of it as the top view shows it, a letter G's closed 0.40), not a speck of its texture the
// segmenter left out (up to 0.06 of a polka dot triangle on the scenes the tasks generate).
inline constexpr double kMinHoleShare = 0.15;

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
// a pentagon shows no hexagon's six corners; a ring none of a letter's). On seeds 200-299 the
// objects seen whole show 0.65 or more of their own kind's, rings under 0.5 of every letter's,
// rounds and pentagons under 0.3 of a hexagon's.
inline constexpr double kCornerShare = 0.5;
bool Contradicts(const MaskGeometry& seen, const MaskGeometry& kind);

}  // namespace i2a::perception
