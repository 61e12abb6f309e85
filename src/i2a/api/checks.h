// The checks a program makes on a fresh view after acting: whether an object lies inside a
// base, whether an object turned by the angle asked, which objects lie in a zone and which
// touch a line. Plain functions of masks (and, for places on the table, of the top camera):
// they read only what a camera sees, never the ground truth behind a frame, so they can be
// tested on masks drawn by hand and give the same verdicts whatever the scene's ids and labels.
//
//   api::Inside in = api::InsideOf(heart_now, bowl_then);   // in.fraction, in.inside
//   api::Turn t = api::TurnAgainst(before, after, 90, 10);   // angles in the image's sense
//   std::vector<int> hit = api::TouchingLine(masks_now, line_then, {zone_index});
#pragma once

#include <array>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::api {

// an object is inside a base when at least this fraction of its mask lies in the base's
// outline (its convex hull: a frame's or a container's inside, a pallet's whole top)
inline constexpr double kInsideShare = 0.5;
// a turn matches the one asked when the overlap it gives is at least this fraction of the best
// overlap of any turn (an object with a symmetry matches at each of its equivalent turns)
inline constexpr double kTurnOverlapShare = 0.9;
// a mask of the current view overlapping the line's this much (IoU) is the line itself, unless
// more than this fraction of the line's area of it lies off the line: the line seen as one mask
// with an object against it
inline constexpr double kSameMaskIoU = 0.5;
inline constexpr double kMergedShare = 0.1;
// pixels of an object on the line's box that make a touch (a pixel is 3.9 mm at 128 x 256)
inline constexpr int kTouchPixels = 3;

struct Inside {
  double fraction = 0;  // of the object's pixels inside the base's outline
  bool inside = false;
};
// where `object` lies against `base` (masks of one camera, the same size); throws HostError
// ValueError for an empty mask or masks of different sizes
Inside InsideOf(const Mask& object, const Mask& base);

struct Turn {
  double asked_overlap = 0;  // the best overlap over union within the tolerance of the asked turn
  double best_overlap = 0;   // the best over every whole-degree turn
  bool matches = false;
};
// whether `from` turned by `image_degrees` (counter-clockwise in the image, within `tolerance`
// degrees either way) lies as `to` does, compared with the best of any turn
Turn TurnAgainst(const Mask& from, const Mask& to, double image_degrees, double tolerance);

// the indices of `masks` that touch `line`'s box (grown by a pixel): at least kTouchPixels of
// theirs on it; masks that are the line itself (IoU at least kSameMaskIoU with little off it)
// and those of `ignore` are left out
std::vector<int> TouchingLine(const std::vector<Mask>& masks, const Mask& line,
                              const std::vector<int>& ignore);

// the overlap over union of two masks of one size
double MaskIou(const Mask& a, const Mask& b);

// a place on the table and a box there: whether the point lies in [[x_min, x_max], [y_min,
// y_max]]
bool InBox(const std::array<double, 2>& point, const std::array<std::array<double, 2>, 2>& box);

}  // namespace i2a::api
