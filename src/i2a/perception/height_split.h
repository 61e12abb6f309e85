// Telling an object from the base it rests in by height: the depth camera beside the top camera
// sees an object inside a bowl, a container or a pan, or lying on a pallet or a frame, as a patch
// standing clear above what is round it, whatever its colours (an object of the base's own
// colour, or dotted like it, is the case colours cannot settle). See height_split.cc for how.
//
//   cv::Rect box = cv::boundingRect(component);
//   std::vector<Mask> parts = perception::SplitByHeight(component(box), depth(box), scale);
//   // empty: nothing stands on the piece; else parts[0] is the base, then each object on it
//   if (parts.empty()) parts = perception::SplitByRegularProfile(component(box), depth(box),
//   scale);
#pragma once

#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

// the base and the objects standing in or on it within `piece` (a CV_8UC1 mask cut to the
// piece's bounding box), from `depth` (CV_32FC1, metres from a camera looking straight down, the
// same box of the depth image), as masks of the box; `scale` is the image's rows over 128; empty
// when no object stands on the piece
std::vector<Mask> SplitByHeight(const Mask& piece, const cv::Mat& depth, double scale);

// the base and an object leaning on it where the two meet with no step (so that SplitByHeight
// and colours found nothing), from how the object breaks the base's regular profile: a flat
// top, or heights the same at every turn round the piece's centre; masks of the box as above,
// empty when nothing does
std::vector<Mask> SplitByRegularProfile(const Mask& piece, const cv::Mat& depth, double scale);

// a base's regular profile: flat (a zone, a frame, a pallet, a container's floor: the same
// height everywhere) or round (a bowl, a pan: the same at every turn round the piece's centre)
enum class Profile { kFlat, kRound };

// the depth each pixel of `piece` would have on `profile`: the median depth of the piece (flat)
// or of its pixels at the same distance from its centre (round); 0 off the piece
cv::Mat1f ProfileDepth(const cv::Mat1b& piece, const cv::Mat1f& depth, Profile profile);

// whether the holes `surface` (of `area` pixels) encloses cover more than 0.45 of its outline's
// area: a container's rim or walls round its floor, not a letter with its hole
bool IsRing(const Mask& surface, int area);

}  // namespace i2a::perception
