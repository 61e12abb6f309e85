// Descriptors of a crop for the features retriever: what colours the object shows, what pattern
// they make, and what shape its mask has, each unchanged when the object turns in the image
// plane (objects lie at any yaw; prompt images show them at another).
//
// Colour: a soft histogram of the masked pixels in CIE Lab. Pattern: how much the colour
// changes inside the object (edge density) and how the edge directions line up (stripes run one
// way, a checkerboard two ways at right angles, dots and swirls every way), from the 2nd and
// 4th circular harmonics of the gradient directions. Shape: area, holes, solidity, elongation,
// the first Hu moment, how strongly the mask repeats every 360/k degrees (k = 2..6), and its
// outline: how far the mask reaches from its hull's centroid in each of 72 directions. It is
// what an object without its texture is matched by (OutlineSimilarity): it needs no model of any
// shape, so it serves shapes never seen before, and it ignores what a texture does to the mask
// inside the outline (speckle holes, the gaps between a pallet's slats, a pan's inner piece).
//
//   perception::Descriptor a = perception::Describe(crop), b = perception::Describe(other);
//   double s = perception::ColourSimilarity(a.colour, b.colour) * ShapeSimilarity(a.shape, ...);
#pragma once

#include <array>

#include "i2a/core/image.h"
#include "i2a/perception/frame.h"

namespace i2a::perception {

// Lab bins: 8 of lightness (0..100) by 8 of a and 8 of b (-80..80)
inline constexpr int kLightBins = 8, kChromaBins = 8;
inline constexpr int kColourBins = kLightBins * kChromaBins * kChromaBins;

// the square roots of the bins' shares of the pixels (their squares sum to 1, or all are 0
// when there are no pixels), so that the Bhattacharyya coefficient is a dot product
using ColourHistogram = std::array<float, kColourBins>;

struct PatternStats {
  int pixels = 0;           // how many pixels it was read from
  double edge_density = 0;  // mean colour gradient (Lab units per pixel) inside the object
  double stripes = 0;       // 2nd harmonic of gradient directions: 1 when all run one way
  double grid = 0;          // 4th harmonic: 1 for edges at right angles only (and stripes)
};

// directions the outline is read in
inline constexpr int kOutlineRays = 72;

struct ShapeStats {
  double area = 0;             // pixels, in a 128-row view (areas of larger views are scaled down)
  int holes = 0;               // holes larger than a few pixels
  double solidity = 0;         // area / convex hull area
  double elongation = 1;       // sqrt of the ratio of the inertia axes, >= 1
  std::array<double, 4> hu{};  // log10 |Hu moment| 1..4, sign-free
  std::array<double, 5> angular{};  // k-fold symmetry around the centroid, k = 2..6 (0..1)
  double hull_area = 0;             // pixels in a 128-row view, of the convex hull of the outline
  // the farthest mask pixel from the convex hull's centroid in each direction (ray i at i * 5
  // degrees), over the square root of the hull's area: unchanged by the object's size
  std::array<float, kOutlineRays> outline{};
};

struct Descriptor {
  ColourHistogram colour{};
  PatternStats pattern;
  ShapeStats shape;
  bool empty = true;  // the crop had no pixels
};

Descriptor Describe(const Crop& crop);

// the colour histogram and pattern of RGB pixels under a mask (for crops and for texture
// images); `scale` is the view's scale (rows / 128)
ColourHistogram ColourOf(const Image& rgb, const Mask& mask);
PatternStats PatternOf(const Image& rgb, const Mask& mask, double scale);
ShapeStats ShapeOf(const Mask& mask, double scale);

// similarities in [0, 1], 1 for the same
double ColourSimilarity(const ColourHistogram& a, const ColourHistogram& b);
// the same over hue and saturation alone (lightness summed out): one colour under light and
// shade is still one colour
double ChromaSimilarity(const ColourHistogram& a, const ColourHistogram& b);
double PatternSimilarity(const PatternStats& a, const PatternStats& b);
// `with_size` compares areas too (two images at the same scale)
double ShapeSimilarity(const ShapeStats& a, const ShapeStats& b, bool with_size);
// how alike two outlines are at the turn that aligns them best (objects lie at any yaw), times
// how alike the shares of their hulls the masks cover are (a ring is no round) and the sizes of
// their hulls (two images from the same cameras)
double OutlineSimilarity(const ShapeStats& a, const ShapeStats& b);

}  // namespace i2a::perception
