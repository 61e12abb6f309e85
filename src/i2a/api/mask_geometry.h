// Geometry of masks that actions need: an object's centre, a point on its material where a
// suction cup holds (not in a ring's hole, not between a letter's strokes), its outline filled,
// free table space, and how far an object turned between two views.
#pragma once

#include <optional>
#include <vector>

#include "i2a/core/image.h"
#include "i2a/perception/frame.h"

namespace i2a::api {

struct PixelXY {
  double row = 0, col = 0;
};

// the mask's area centroid in continuous pixel coordinates (pixel centres at +0.5); throws
// HostError ValueError for an empty mask
PixelXY MaskCentre(const Mask& mask);
// the pixel on the mask deepest inside its material, preferring ones near the centroid; none
// within `radius` pixels of a point of `avoid` (where picks held nothing) while the mask has
// others, else the one farthest from those points:
//   PixelXY again = GraspPixel(letter, {first}, 4);   // elsewhere on the letter than `first`
PixelXY GraspPixel(const Mask& mask, const std::vector<PixelXY>& avoid = {}, double radius = 0);
// the mask with its holes filled (a frame's inside, a ring's hole)
Mask FilledMask(const Mask& mask);
// the largest blob inside `region` where `before` and `after` (RGB, same size) differ by more
// than `level` in some channel, opened by 3 x 3 to drop speckle; empty when nothing changed
Mask ChangedBlob(const Image& before, const Image& after, const Mask& region, int level);
// the turn, whole degrees counter-clockwise in the image's (col, row) plane, in [-180, 180),
// that best lays mask `from` onto mask `to` about their centroids (the largest overlap over
// union): how one object turned between two views by the same camera. An object with a
// symmetry gives one of its equivalent turns. Throws HostError ValueError for an empty mask.
double MaskTurnDegrees(const Mask& from, const Mask& to);
// the overlap over union of mask `from` turned by `degrees` (counter-clockwise in the image)
// about its centroid and moved onto `to`'s centroid, with `to`
double TurnOverlap(const Mask& from, const Mask& to, double degrees);

// TurnOverlap for many turns of the same two masks: the centroids, from's box and to's area
// once, and each turn visits only the pixels where from's box lands. Its pixels are exactly
// those cv::warpAffine (INTER_NEAREST) of OpenCV 4.6, Debian 12's, turns the whole image into
// (its fixed-point sampling, which later versions' float kernels may not keep), at a few per
// cent of the cost:
//   TurnScorer scorer(before, after);
//   for (int d = -180; d < 180; ++d) best = std::max(best, scorer.Overlap(d));
// The masks are held by reference and must outlive the scorer. Throws HostError ValueError for
// an empty mask.
class TurnScorer {
 public:
  TurnScorer(const Mask& from, const Mask& to);
  double Overlap(double degrees) const;

 private:
  // the destination pixels that can take material from from's box under the turn `m`
  cv::Rect LandingBox(const double* m) const;

  const Mask& from_;
  const Mask& to_;
  PixelXY from_centre_, to_centre_;
  cv::Rect from_box_;
  int to_area_;
};
// the pixel farthest from every obstacle pixel and from the image border, if it is at least
// `clearance` pixels from them
std::optional<PixelXY> FreestPixel(const Mask& obstacles, double clearance);

}  // namespace i2a::api
