// How a piece of foreground is split into objects.
//
// An object's top face shows one texture: a flat colour, or a few colours repeated over the
// whole face. The piece's colours are grouped into classes (coarse colour bins; the commonest
// lead, each bin joins its nearest leader).
//
// An object resting inside a base: the base's core classes are those found all along the
// piece's rim or within a few pixels of most of the piece; its shades (the shadow an object
// casts on it, a bowl's inner wall) and the filtered edges between two of them are the base's
// too. What is left is foreign. Solid foreign pixels (a print's thin outlines dropped), closed
// over the object's own pattern, are candidates; a candidate's mask is redrawn from the classes
// lying mostly on it (a print's colours, though foreign, lie mostly elsewhere), and it is an
// object when it is large, solid, mostly foreign, not a ring round most of itself, and either
// its outline is a hard step most of the way round (the renderer draws a shape's outline
// aliased, with no blended pixels, and filters a texture's bands, dots and motifs into each
// other) or it casts a shadow on the base below and right of it. A candidate that fails is cut
// to the regions enclosed by hard steps lying mostly on it (a print it swallowed runs on into
// the base with no hard step between) and tested again. Patches of base colours inside an
// accepted object that hard steps outline (a letter's hole, a V's notch, closed over with the
// object's pattern) are cut out of it again. The base keeps the rest of the piece.
//
// Objects side by side: classes that mix (dots on a ground) or whose edges face each other
// along much of their length (stripes, bands) or that shade one another belong to one object.
// Groups of large classes that do not mix are separate objects when they meet along a hard edge
// (the renderer blends a texture's bands into each other, never two objects' outlines), look
// unlike, and are each one solid blob.
#include "i2a/perception/split.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "i2a/perception/bit_mask.h"
#include "i2a/perception/descriptors.h"
#include "i2a/perception/height_split.h"

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1; the sizes below are at scale 1
constexpr double kBaseRows = 128;

// colours within this RGB distance of a class's leading colour are in that class
constexpr double kClassDistance = 24;

// -- an object inside a base --
// only pieces this large can hold an object inside another (the smallest base, a container,
// covers ~1600 px; the largest dragged object ~700 px)
constexpr int kMinHolderArea = 1000;
// a class is the base's when the pixels within kSpreadRadius of it cover this share of the
// piece (a pattern repeats everywhere, an object inside covers a part only), and it holds at
// least kBaseShare of the piece's pixels; or when it covers kRimShare of the piece's rim, the
// band kRimWidth wide along its outer edge (an object inside does not reach the rim)
constexpr double kSpreadRadius = 4, kBaseSpread = 0.8, kBaseShare = 0.03;
constexpr double kRimWidth = 3, kRimShare = 0.05;
// a colour is a shade or blend of base colours when it is a * A + b * B for base colours A, B
// with a, b >= 0 and a + b in this range, to within kExplainResidual (RGB distance)
constexpr double kShadeMin = 0.4, kShadeMax = 1.05, kExplainResidual = 14;
// a blend of two different colours is the filtered edge between them only when this share of
// its pixels touch both (8-neighbours)
constexpr double kBlendBetween = 0.6;
// the foreign pixels of an object inside are closed over this radius (its own stripes or dots
// of a colour the base shares), and holes up to kMaxFilledHole pixels left in them filled
constexpr double kCloseRadius = 3, kMaxFilledHole = 40;
// a foreign class is the object's own when this share of its pixels lie on the object's body
constexpr double kOwnShare = 0.6;
// an object inside covers at least kMinInnerArea pixels and at most kMaxInnerShare of the
// piece; at least kMinForeignDensity of its mask is foreign (scattered odd pixels of the base
// are not an object), its foreign pixels keep kMinSolidArea pixels when eroded (a solid face,
// not the thin lines of a print), and its holes cover at most kMaxInnerHole of its outline
constexpr int kMinInnerArea = 80, kMinSolidArea = 20;
constexpr double kMaxInnerShare = 0.6, kMinForeignDensity = 0.35, kMaxInnerHole = 0.45;
// ... and at least kMinShadowShare of the band up to kShadowReach pixels below and right of it
// is the base in shadow (an object casts one; a print on the base does not), more than
// above-left; a base pixel is in shadow when it is a base colour (or blend) times a factor in
// [kShadowMin, kShadowMax]
constexpr double kShadowReach = 3, kMinShadowShare = 0.2;
constexpr double kShadowMin = 0.7, kShadowMax = 0.88;
// a hard step: 4-neighbours at least kHardStep apart (RGB distance), neither a blend (kBlendMin
// to 1 - kBlendMin of the way) between its neighbours across the step
constexpr double kHardStep = 40, kBlendMin = 0.15;
// ... an object inside is one whose outline is a hard step along kMinHardOutline of its length
// (a print's outline is filtered), or that casts a shadow
constexpr double kMinHardOutline = 0.6;
// base colours showing through an object inside (a letter's hole, the notch between its
// strokes) are cut out of its mask from this many pixels
constexpr double kMinBaseGap = 6;
// a candidate that fails is cut to the regions enclosed by hard steps with kEnclosedShare of
// their pixels on it
constexpr double kEnclosedShare = 0.8;

// -- objects side by side --
// only pieces this large can be two objects side by side (the smallest object covers ~220 px)
constexpr int kMinPairArea = 300;
// a class counts in telling objects side by side apart when it holds kMajorShare of the piece
// and kMinMajorArea pixels; two classes mix when kMixShare of the smaller one's pixels lie
// within kMixRadius pixels of the other, or when kMinFacing of one's edge zone (its pixels
// within kEdgeReach of another colour) faces the other (objects side by side share a short
// stretch of their outlines)
constexpr double kMajorShare = 0.05, kMinMajorArea = 12, kMixRadius = 3, kMixShare = 0.5;
constexpr double kEdgeReach = 2, kMinFacing = 0.35;
// objects side by side meet along a hard edge (at least kMinHardEdge of the pixel pairs across
// it are both of large classes: no filtered blend between them), are each one blob
// (kMinBlobShare of its pixels) and look alike no more than kMaxPairLikeness (colour
// similarity)
constexpr double kMinHardEdge = 0.6, kMinBlobShare = 0.85, kMaxPairLikeness = 0.5;
// an object's top is one face: its heights spread over at most this (metres) between its 10th
// and 90th percentiles (a bowl's rim stands 7 cm above its floor, a container's 5 cm)
constexpr double kMaxFaceSpread = 0.015;

// disjoint sets over indices
class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Unite(int a, int b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<int> parent_;
};

Mask Disc(double radius) {
  int d = 2 * static_cast<int>(std::round(radius)) + 1;
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, {d, d});
}

// one colour class of a piece
struct ColourClass {
  cv::Vec3d mean{0, 0, 0};
  int count = 0;
  double spread = 0;
  double rim = 0;  // share of the piece's rim (the band along its outer edge) in this class
};

// The piece cut to its box: colours, the piece's pixels, a colour class per pixel.
struct Piece {
  cv::Rect box;
  Image rgb;          // the box of the image (a view, not a copy)
  Mask inside;        // the piece's pixels in the box (a view)
  Mask table_shadow;  // shadows on the table in the box (a view; empty when unknown)
  Mask rim;           // the band along the piece's outer edge
  cv::Mat1i label;    // class of each pixel inside, -1 outside
  std::vector<ColourClass> classes;
  std::vector<BitMask> pixels;  // each class's pixels
};

// Colour classes: the piece's colours binned coarsely; the most common bins lead, each bin
// farther than kClassDistance from every leader so far leading a class of its own; every bin
// then joins its nearest leader. Sets each pixel's class and each class's mean colour and count
// (from its bins' sums, which are whole numbers: the same as summing its pixels).
void LabelClasses(Piece& p) {
  constexpr int kShift = 4, kLevels = 256 >> kShift;
  auto bin_of = [](const cv::Vec3b& v) {
    return ((v[0] >> kShift) * kLevels + (v[1] >> kShift)) * kLevels + (v[2] >> kShift);
  };
  // the bins in use, in the order first seen, each with its pixels' count and colour sum
  std::vector<int> slot(kLevels * kLevels * kLevels, -1), bins, count;
  std::vector<cv::Vec3d> sum;
  for (int r = 0; r < p.inside.rows; ++r) {
    const cv::Vec3b* row = p.rgb.ptr<cv::Vec3b>(r);
    const uint8_t* in = p.inside.ptr<uint8_t>(r);
    for (int c = 0; c < p.inside.cols; ++c) {
      if (!in[c]) continue;
      int b = bin_of(row[c]);
      if (slot[b] < 0) {
        slot[b] = static_cast<int>(bins.size());
        bins.push_back(b);
        count.push_back(0);
        sum.emplace_back(0, 0, 0);
      }
      count[slot[b]]++;
      sum[slot[b]] += cv::Vec3d(row[c][0], row[c][1], row[c][2]);
    }
  }
  // the commonest bins first, ties in bin order
  std::vector<int> used(bins.size());
  std::iota(used.begin(), used.end(), 0);
  std::sort(used.begin(), used.end(), [&](int a, int b) {
    return count[a] != count[b] ? count[a] > count[b] : bins[a] < bins[b];
  });
  std::vector<cv::Vec3d> leaders;
  for (int b : used) {
    cv::Vec3d mean = sum[b] / count[b];
    bool near = std::any_of(leaders.begin(), leaders.end(), [&](const cv::Vec3d& l) {
      return cv::norm(mean - l) <= kClassDistance;
    });
    if (!near) leaders.push_back(mean);
  }
  std::vector<int> class_of(bins.size(), -1);
  p.classes.assign(leaders.size(), ColourClass());
  for (int b : used) {
    cv::Vec3d mean = sum[b] / count[b];
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < leaders.size(); ++k) {
      double d = cv::norm(mean - leaders[k]);
      if (d < best) best = d, class_of[b] = static_cast<int>(k);
    }
    p.classes[class_of[b]].mean += sum[b];
    p.classes[class_of[b]].count += count[b];
  }
  for (ColourClass& k : p.classes) {
    if (k.count) k.mean /= k.count;
  }
  p.label.create(p.inside.size());
  for (int r = 0; r < p.inside.rows; ++r) {
    const cv::Vec3b* row = p.rgb.ptr<cv::Vec3b>(r);
    const uint8_t* in = p.inside.ptr<uint8_t>(r);
    for (int c = 0; c < p.inside.cols; ++c) {
      p.label(r, c) = in[c] ? class_of[slot[bin_of(row[c])]] : -1;
    }
  }
}

// the share of the piece within `radius` of each class large enough to be a base's core
void MeasureSpread(Piece& p, double radius) {
  double area = cv::countNonZero(p.inside);
  Mask disc = Disc(radius);
  BitMask inside = BitMask::Of(p.inside);
  for (size_t k = 0; k < p.classes.size(); ++k) {
    if (p.classes[k].count < kBaseShare * area) continue;
    p.classes[k].spread = (p.pixels[k].Dilated(disc) &= inside).Count() / area;
  }
}

// the share of the piece's rim in each class: the rim is the band kRimWidth wide along the
// outer edge of the piece with its holes and slits filled
void MeasureRim(Piece& p, double scale) {
  Mask whole;
  cv::morphologyEx(p.inside, whole, cv::MORPH_CLOSE, Disc(1.5 * scale));
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(whole, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  Mask rim = Mask::zeros(p.inside.size(), CV_8UC1);
  int width = std::max(1, static_cast<int>(std::lround(2 * kRimWidth * scale)));
  cv::drawContours(rim, outline, -1, 255, width);  // kRimWidth each side of the outline
  rim &= p.inside;
  double total = std::max(1, cv::countNonZero(rim));
  std::vector<int> count(p.classes.size(), 0);
  for (int r = 0; r < rim.rows; ++r) {
    const uint8_t* m = rim.ptr<uint8_t>(r);
    for (int c = 0; c < rim.cols; ++c) {
      if (m[c]) count[p.label(r, c)]++;
    }
  }
  for (size_t k = 0; k < p.classes.size(); ++k) p.classes[k].rim = count[k] / total;
  p.rim = rim;
}

Piece Cut(const Image& rgb, const Component& component, const Mask& table_shadow, double scale) {
  Piece p;
  // the box leaves room for the shadow test's band around the piece
  int pad = static_cast<int>(std::ceil(kShadowReach * scale)) + 1;
  p.box = (component.box + cv::Size(2 * pad, 2 * pad) - cv::Point(pad, pad)) &
          cv::Rect(0, 0, rgb.cols, rgb.rows);
  p.rgb = rgb(p.box);
  p.inside = component.mask(p.box);
  if (!table_shadow.empty()) p.table_shadow = table_shadow(p.box);
  LabelClasses(p);
  p.pixels = BitMask::OfClasses(p.label, static_cast<int>(p.classes.size()));
  return p;
}

// the residual of `c` as a * A + b * B with a, b >= 0 and a + b in [lo, hi]; infinity when no
// such a, b exist. With `blend` both a and b must be positive (a mix of two colours), else one
// of them is zero (a shade of one colour).
double Residual(const cv::Vec3d& c, const cv::Vec3d& a, const cv::Vec3d& b, bool blend, double lo,
                double hi) {
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](double x, double y) {
    if (x < 0 || y < 0 || x + y < lo || x + y > hi) return;
    best = std::min(best, cv::norm(c - x * a - y * b));
  };
  double aa = a.dot(a), bb = b.dot(b), ab = a.dot(b), ca = c.dot(a), cb = c.dot(b);
  if (blend) {
    double det = aa * bb - ab * ab;
    if (det > 1e-6 * aa * bb) consider((ca * bb - cb * ab) / det, (cb * aa - ca * ab) / det);
  } else {
    if (aa > 0) consider(ca / aa, 0);
    if (bb > 0) consider(0, cb / bb);
  }
  return best;
}

// whether most of class k's pixels lie within a couple of pixels of both classes a and b (a
// filtered edge between them, not a face of its own)
bool LiesBetween(const std::vector<BitMask>& near, const BitMask& k, int a, int b) {
  return (k & near[a] &= near[b]).Count() >= kBlendBetween * k.Count();
}

// which classes are the base's: the core ones (found everywhere, or along the rim), their shades
// and the filtered edges between two of them
struct BaseColours {
  std::vector<int> core;
  std::vector<bool> base;  // per class
  bool any() const { return !core.empty(); }
};

BaseColours FindBase(const Piece& p) {
  int n = static_cast<int>(p.classes.size());
  double area = cv::countNonZero(p.inside);
  std::vector<int> core;
  for (int k = 0; k < n; ++k) {
    const ColourClass& c = p.classes[k];
    if ((c.spread >= kBaseSpread && c.count >= kBaseShare * area) || c.rim >= kRimShare) {
      core.push_back(k);
    }
  }
  std::vector<bool> base(n, false);
  for (int k : core) base[k] = true;
  std::vector<BitMask> near(n, BitMask(0, 0));
  Mask square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  for (int k : core) near[k] = p.pixels[k].Dilated(square);
  for (int k = 0; k < n; ++k) {
    const ColourClass& c = p.classes[k];
    for (size_t i = 0; i < core.size() && !base[k]; ++i) {
      const cv::Vec3d& a = p.classes[core[i]].mean;
      base[k] = Residual(c.mean, a, a, false, kShadeMin, kShadeMax) <= kExplainResidual;
      for (size_t j = i + 1; j < core.size() && !base[k]; ++j) {
        const cv::Vec3d& b = p.classes[core[j]].mean;
        base[k] = Residual(c.mean, a, b, true, kShadeMin, kShadeMax) <= kExplainResidual &&
                  LiesBetween(near, p.pixels[k], core[i], core[j]);
      }
    }
  }
  return {core, base};
}

// the share of the band beside `blob` towards (dr, dc) (up to `reach` pixels away) whose
// pixels look like the base in shadow
double ShadowShare(const Piece& p, const Mask& blob, const std::vector<int>& core, int dr, int dc,
                   int reach) {
  Mask band = Mask::zeros(blob.size(), CV_8UC1);
  for (int k = 1; k <= reach; ++k) {
    cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dc * k, 0, 1, dr * k);
    Mask moved;
    cv::warpAffine(blob, moved, shift, blob.size(), cv::INTER_NEAREST);
    band |= moved;
  }
  band &= ~blob;
  int n = 0, dark = 0;
  for (int r = 0; r < band.rows; ++r) {
    for (int c = 0; c < band.cols; ++c) {
      if (!band.at<uint8_t>(r, c)) continue;
      n++;
      if (!p.inside.at<uint8_t>(r, c)) {
        // off the base: the table, in shadow or not
        dark += !p.table_shadow.empty() && p.table_shadow.at<uint8_t>(r, c);
        continue;
      }
      cv::Vec3b v = p.rgb.at<cv::Vec3b>(r, c);
      cv::Vec3d x(v[0], v[1], v[2]);
      bool shadow = false;
      for (size_t i = 0; i < core.size() && !shadow; ++i) {
        for (size_t j = i; j < core.size() && !shadow; ++j) {
          shadow = Residual(x, p.classes[core[i]].mean, p.classes[core[j]].mean, i != j, kShadowMin,
                            kShadowMax) <= kExplainResidual;
        }
      }
      dark += shadow;
    }
  }
  return n ? static_cast<double>(dark) / n : 0;
}

// the pixels of the chosen classes
Mask ClassPixels(const Piece& p, const std::vector<bool>& chosen) {
  Mask out = Mask::zeros(p.inside.size(), CV_8UC1);
  for (int r = 0; r < p.label.rows; ++r) {
    uint8_t* o = out.ptr<uint8_t>(r);
    for (int c = 0; c < p.label.cols; ++c) {
      int l = p.label(r, c);
      o[c] = l >= 0 && chosen[l] ? 255 : 0;
    }
  }
  return out;
}

// each 8-connected blob of the mask with its holes up to `max_hole` pixels filled (the gaps of
// an object's own pattern; a ring's hole stays open)
std::vector<Mask> Blobs(const Mask& mask, double max_hole) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> tree;
  cv::findContours(mask, contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  std::vector<Mask> blobs;
  for (int i = 0; i >= 0 && i < static_cast<int>(contours.size()); i = tree[i][0]) {
    Mask outer = Mask::zeros(mask.size(), CV_8UC1);
    cv::drawContours(outer, contours, i, 255, cv::FILLED);
    Mask blob = outer.clone();
    for (int h = tree[i][2]; h >= 0; h = tree[h][0]) {
      if (cv::contourArea(contours[h]) > max_hole)
        cv::drawContours(blob, contours, h, 0, cv::FILLED);
    }
    blob |= mask & outer;  // clearing a hole also cleared the pixels around it
    blobs.push_back(blob);
  }
  return blobs;
}

Mask Closed(const Mask& mask, double radius) {
  Mask out;
  cv::morphologyEx(mask, out, cv::MORPH_CLOSE, Disc(radius));
  return out;
}

// the pixels on either side of a hard step: two 4-neighbours of very different colours, neither
// of which is a blend of its neighbours across the step (the renderer's aliased outlines of a
// shape; a texture's bands are filtered into each other over a pixel or two)
Mask HardEdges(const Piece& p) {
  Mask hard = Mask::zeros(p.inside.size(), CV_8UC1);
  auto colour = [&](int r, int c) {
    cv::Vec3b v = p.rgb.at<cv::Vec3b>(r, c);
    return cv::Vec3d(v[0], v[1], v[2]);
  };
  // whether x lies between a and b, well inside the segment from one to the other
  auto blend = [](const cv::Vec3d& x, const cv::Vec3d& a, const cv::Vec3d& b) {
    cv::Vec3d ab = b - a;
    double t = (x - a).dot(ab) / std::max(ab.dot(ab), 1.0);
    return t >= kBlendMin && t <= 1 - kBlendMin && cv::norm(x - a - t * ab) <= kExplainResidual;
  };
  for (int r = 0; r < p.inside.rows; ++r) {
    for (int c = 0; c < p.inside.cols; ++c) {
      if (!p.inside.at<uint8_t>(r, c)) continue;
      for (auto [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
        int r2 = r + dr, c2 = c + dc;
        if (r2 >= p.inside.rows || c2 >= p.inside.cols || !p.inside.at<uint8_t>(r2, c2)) continue;
        cv::Vec3d a = colour(r, c), b = colour(r2, c2);
        if (cv::norm(a - b) < kHardStep) continue;
        bool soft = false;
        if (r - dr >= 0 && c - dc >= 0 && p.inside.at<uint8_t>(r - dr, c - dc))
          soft = blend(a, colour(r - dr, c - dc), b);
        if (r2 + dr < p.inside.rows && c2 + dc < p.inside.cols &&
            p.inside.at<uint8_t>(r2 + dr, c2 + dc))
          soft = soft || blend(b, a, colour(r2 + dr, c2 + dc));
        if (soft) continue;
        hard.at<uint8_t>(r, c) = hard.at<uint8_t>(r2, c2) = 255;
      }
    }
  }
  return hard;
}

// the share of the blob's outline inside the piece that lies on a hard step
double HardOutlineShare(const Piece& p, const Mask& blob, const Mask& hard) {
  Mask grown, outline;
  cv::dilate(blob, grown, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
  outline = grown & ~blob & p.inside;
  double n = cv::countNonZero(outline);
  return n ? cv::countNonZero(outline & hard) / n : 0;
}

// whether a blob of foreign pixels is an object resting on the base: large, mostly foreign,
// solid, and outlined by a hard step or casting a shadow down and to the right
bool IsInnerObject(const Piece& p, const BaseColours& colours, const Mask& blob,
                   const Mask& foreign, const Mask& solid, const Mask& hard, double scale) {
  double area = cv::countNonZero(blob);
  double density = cv::countNonZero(blob & foreign) / std::max(area, 1.0);
  Mask core;
  cv::erode(blob & solid, core, cv::Mat());
  int reach = std::max(1, static_cast<int>(std::lround(kShadowReach * scale)));
  double below = ShadowShare(p, blob, colours.core, 1, 1, reach);
  double above = ShadowShare(p, blob, colours.core, -1, -1, reach);
  if (area < kMinInnerArea * scale * scale) return false;
  if (area > kMaxInnerShare * cv::countNonZero(p.inside)) return false;
  // a ring round most of its own area is a bowl's steep inner wall (which the renderer draws in
  // the texture's mean colour), not an object (a ring-shaped object's hole is a quarter of it)
  double outline = 0;
  for (const Mask& whole : Blobs(blob, area)) outline += cv::countNonZero(whole);
  if (outline - area > kMaxInnerHole * outline) return false;
  if (density < kMinForeignDensity) return false;
  if (cv::countNonZero(core) < kMinSolidArea * scale * scale) return false;
  // an object's outline is a hard step most of the way round, whatever the shadows nearby (a
  // wall's own shadow can darken the band above-left of it); a print's is filtered
  if (HardOutlineShare(p, blob, hard) >= kMinHardOutline) return true;
  return below >= kMinShadowShare && below >= above;
}

// the regions of the piece enclosed by hard steps: 4-connected pixels off them, labelled from 1
struct HardRegions {
  cv::Mat1i label;
  int count = 0;
};

HardRegions EnclosedRegions(const Piece& p, const Mask& hard) {
  HardRegions regions;
  regions.count = cv::connectedComponents(p.inside & ~hard, regions.label, 4, CV_32S);
  return regions;
}

// the candidate cut to the regions enclosed by hard steps that lie mostly on it, with the hard
// steps along them: a print the candidate swallowed runs on into the base beyond it with no hard
// step between, an object's face ends at its outline
Mask WithinHardOutline(const Mask& object, const HardRegions& regions, const Mask& hard,
                       double max_hole) {
  std::vector<int> all(regions.count, 0), on(regions.count, 0);
  for (int r = 0; r < object.rows; ++r) {
    const int* l = regions.label[r];
    const uint8_t* o = object.ptr<uint8_t>(r);
    for (int c = 0; c < object.cols; ++c) {
      all[l[c]]++;
      on[l[c]] += o[c] != 0;
    }
  }
  Mask kept = Mask::zeros(object.size(), CV_8UC1);
  for (int r = 0; r < object.rows; ++r) {
    const int* l = regions.label[r];
    uint8_t* k = kept.ptr<uint8_t>(r);
    for (int c = 0; c < object.cols; ++c) {
      k[c] = l[c] > 0 && on[l[c]] >= kEnclosedShare * all[l[c]] ? 255 : 0;
    }
  }
  Mask steps;
  cv::dilate(kept, steps, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
  kept |= steps & hard & object;
  Mask cut = Mask::zeros(object.size(), CV_8UC1);
  for (const Mask& blob : Blobs(kept, max_hole)) cut |= blob;
  return cut & object;
}

// The object's mask without the base where it shows through: its holes and notches were closed
// over to join the object's own pattern, but a patch of base colours inside the mask that is
// outlined by hard steps most of the way round is the base seen through a letter's hole or
// between its strokes (a dot of the object's pattern in a base colour is filtered into the
// object around it). A suction cup aimed there would touch the base.
Mask WithoutBaseShowingThrough(const Mask& object, const Mask& foreign, const Mask& hard,
                               double scale) {
  Mask gaps = object & ~foreign;
  cv::Mat1i label;
  int n = cv::connectedComponents(gaps, label, 4, CV_32S);
  Mask out = object.clone();
  for (int k = 1; k < n; ++k) {
    Mask gap = label == k;
    if (cv::countNonZero(gap) < kMinBaseGap * scale * scale) continue;
    Mask inner, border;
    cv::erode(gap, inner, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
    border = gap & ~inner;
    double share = cv::countNonZero(border & hard) / std::max(1.0, 1.0 * cv::countNonZero(border));
    if (share >= kMinHardOutline) out.setTo(0, gap);
  }
  return out;
}

// the pixels an object inside is made of: the foreign pixels of the classes whose foreign
// pixels lie mostly on its body (a print's colours on the base, though foreign, lie mostly
// elsewhere)
Mask OwnPixels(const Piece& p, const Mask& foreign, const Mask& body) {
  std::vector<int> all(p.classes.size(), 0), on(p.classes.size(), 0);
  for (int r = 0; r < p.label.rows; ++r) {
    const uint8_t* f = foreign.ptr<uint8_t>(r);
    const uint8_t* b = body.ptr<uint8_t>(r);
    for (int c = 0; c < p.label.cols; ++c) {
      if (!f[c]) continue;
      all[p.label(r, c)]++;
      on[p.label(r, c)] += b[c] != 0;
    }
  }
  std::vector<bool> own(p.classes.size());
  for (size_t k = 0; k < own.size(); ++k) own[k] = all[k] && on[k] >= kOwnShare * all[k];
  return ClassPixels(p, own) & foreign;
}

// the objects resting inside the base. Seeds are the solid foreign pixels (a print's thin
// outlines dropped) closed over the object's own pattern; an accepted seed's mask is then
// redrawn from the pixels of the object's own classes near it, closed and filled.
std::vector<Mask> InnerObjects(const Piece& p, const BaseColours& colours, double scale) {
  std::vector<bool> is_foreign(colours.base.size());
  for (size_t k = 0; k < is_foreign.size(); ++k) is_foreign[k] = !colours.base[k];
  Mask foreign = ClassPixels(p, is_foreign), solid;
  cv::morphologyEx(foreign, solid, cv::MORPH_OPEN, cv::Mat());
  double radius = kCloseRadius * scale;
  std::vector<Mask> objects;
  double max_hole = kMaxFilledHole * scale * scale;
  Mask hard = HardEdges(p);
  HardRegions regions = EnclosedRegions(p, hard);
  for (Mask& seed : Blobs(Closed(solid, radius) & p.inside, max_hole)) {
    seed &= p.inside;
    if (cv::countNonZero(seed) < kMinInnerArea * scale * scale) continue;
    // the object's own classes lie mostly on its solid body, a print's mostly off it
    Mask body, near;
    cv::erode(seed & solid, body, cv::Mat());
    cv::dilate(body, body, Disc(2 * scale));
    cv::dilate(seed, near, Disc(radius + 1));
    Mask own = OwnPixels(p, foreign, body) & near;
    Mask object = Mask::zeros(seed.size(), CV_8UC1);
    for (const Mask& blob : Blobs(Closed(own, radius) & p.inside, max_hole)) {
      if (cv::countNonZero(blob & seed) > 0) object |= blob;
    }
    object &= p.inside;
    if (IsInnerObject(p, colours, object, foreign, solid, hard, scale)) {
      objects.push_back(WithoutBaseShowingThrough(object, foreign, hard, scale));
      continue;
    }
    // a mask swallowing a print on the base (its colours counted foreign) fails the tests
    // above; cut to the object's hard outline it may pass them
    Mask cut = WithinHardOutline(object, regions, hard, max_hole);
    if (cv::countNonZero(cut) < cv::countNonZero(object) &&
        IsInnerObject(p, colours, cut, foreign, solid, hard, scale)) {
      objects.push_back(WithoutBaseShowingThrough(cut, foreign, hard, scale));
    }
  }
  return objects;
}

// the base (its own pixels) and the objects resting inside it, or nothing
std::vector<Mask> BaseAndInnerObjects(Piece& p, double scale) {
  MeasureSpread(p, kSpreadRadius * scale);
  MeasureRim(p, scale);
  BaseColours colours = FindBase(p);
  if (!colours.any()) return {};
  std::vector<Mask> inner = InnerObjects(p, colours, scale);
  if (inner.empty()) return {};
  Mask base = p.inside.clone();
  for (const Mask& o : inner) base.setTo(0, o);
  inner.insert(inner.begin(), base);
  return inner;
}

// Objects side by side. Classes that mix (most pixels of the smaller one lie within a few
// pixels of the other: a pattern's colours) or shade one another belong to one object; when
// the large classes fall into groups that do not mix, each group's pixels and the pixels nearest
// to them are one object, provided the groups look unlike and each is one solid blob.
// the spread of heights (metres) over a part: the 90th percentile less the 10th of the depth
// image's pixels on it
double HeightSpread(const cv::Mat& depth, const Mask& part) {
  std::vector<float> h;
  for (int r = 0; r < part.rows; ++r) {
    const uint8_t* m = part.ptr<uint8_t>(r);
    const float* d = depth.ptr<float>(r);
    for (int c = 0; c < part.cols; ++c) {
      if (m[c]) h.push_back(d[c]);
    }
  }
  if (h.size() < 10) return 0;
  auto at = [&](double q) {
    auto it = h.begin() + static_cast<ptrdiff_t>(q * (h.size() - 1));
    std::nth_element(h.begin(), it, h.end());
    return *it;
  };
  return at(0.9) - at(0.1);
}

// whether a part reaches the piece's outer edge: some of its pixels border the background
bool ReachesTheEdge(const Piece& p, const Mask& part) {
  Mask grown;
  cv::dilate(part, grown, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
  return cv::countNonZero(grown & ~p.inside) > 0;
}

// whether the objects found inside a base by colour are objects: a band of a rainbow bowl, taken
// for one, runs out to the bowl's rim and spans its wall and floor (an object leaning on a wall
// may span as much, but lies within the rim)
bool InnerObjectsHold(const Piece& p, const cv::Mat& depth,
                      const std::vector<Mask>& base_and_inner) {
  for (size_t i = 1; i < base_and_inner.size(); ++i) {
    const Mask& o = base_and_inner[i];
    if (ReachesTheEdge(p, o) && HeightSpread(depth, o) > kMaxFaceSpread) return false;
  }
  return true;
}

// whether every part spans a base's walls and floor (heights spread over more than
// kMaxFaceSpread): cuts across one base's bands, where any object has a flat face on top
bool EveryPartSpansWalls(const cv::Mat& depth, const std::vector<Mask>& parts) {
  for (const Mask& part : parts) {
    if (HeightSpread(depth, part) <= kMaxFaceSpread) return false;
  }
  return true;
}

// `depth`: the piece's box of the depth image, empty when unknown; when the depth camera saw
// nothing standing on the piece, parts that all span walls and floor are one base's bands
// (a rainbow bowl's rim and inner wall meet along a hard edge), not objects side by side
std::vector<Mask> ObjectsSideBySide(const Piece& p, double scale, const cv::Mat& depth) {
  int n = static_cast<int>(p.classes.size());
  double area = cv::countNonZero(p.inside);
  std::vector<int> major;
  for (int k = 0; k < n; ++k) {
    if (p.classes[k].count >= std::max(kMajorShare * area, kMinMajorArea * scale * scale)) {
      major.push_back(k);
    }
  }
  if (major.size() < 2) return {};
  const std::vector<BitMask>& masks = p.pixels;
  std::vector<BitMask> near(n, BitMask(0, 0)), touched(n, BitMask(0, 0)), edge(n, BitMask(0, 0));
  Mask touch = Disc(kEdgeReach * scale), mix = Disc(kMixRadius * scale);
  for (int k : major) {
    near[k] = masks[k].Dilated(mix);
    touched[k] = masks[k].Dilated(touch);
    // the class's pixels near anything else: its edge zone
    edge[k] = masks[k] & (~masks[k]).Dilated(touch);
  }
  // the share of a's edge zone that faces b
  auto facing = [&](int a, int b) {
    return (edge[a] & touched[b]).Count() / std::max(1.0, 1.0 * edge[a].Count());
  };
  UnionFind groups(n);
  for (size_t i = 0; i < major.size(); ++i) {
    for (size_t j = i + 1; j < major.size(); ++j) {
      int a = major[i], b = major[j];
      int small = p.classes[a].count < p.classes[b].count ? a : b, large = a + b - small;
      // the pixels of the smaller one lie near the other (dots on a ground), or their edges
      // face each other along much of their length (stripes, bands)
      bool mix = (masks[small] & near[large]).Count() >= kMixShare * p.classes[small].count ||
                 std::max(facing(a, b), facing(b, a)) >= kMinFacing;
      const cv::Vec3d& ca = p.classes[a].mean;
      const cv::Vec3d& cb = p.classes[b].mean;
      bool shade = Residual(ca, cb, cb, false, kShadeMin, kShadeMax) <= kExplainResidual ||
                   Residual(cb, ca, ca, false, kShadeMin, kShadeMax) <= kExplainResidual;
      if (mix || (shade && (masks[a] & near[b]).Any())) groups.Unite(a, b);
    }
  }
  // each group's seed pixels, then every pixel of the piece to the nearest seed
  std::vector<int> roots;
  for (int k : major) {
    if (std::find(roots.begin(), roots.end(), groups.Find(k)) == roots.end()) {
      roots.push_back(groups.Find(k));
    }
  }
  if (roots.size() < 2) return {};
  std::vector<cv::Mat1f> distance(roots.size());
  for (size_t g = 0; g < roots.size(); ++g) {
    BitMask seed(p.inside.rows, p.inside.cols);
    for (int k : major) {
      if (groups.Find(k) == roots[g]) seed |= masks[k];
    }
    cv::distanceTransform((~seed).ToMask(), distance[g], cv::DIST_L2, 3);
  }
  std::vector<Mask> objects(roots.size());
  for (Mask& o : objects) o = Mask::zeros(p.inside.size(), CV_8UC1);
  for (int r = 0; r < p.inside.rows; ++r) {
    for (int c = 0; c < p.inside.cols; ++c) {
      if (!p.inside.at<uint8_t>(r, c)) continue;
      size_t best = 0;
      for (size_t g = 1; g < roots.size(); ++g) {
        if (distance[g](r, c) < distance[best](r, c)) best = g;
      }
      objects[best].at<uint8_t>(r, c) = 255;
    }
  }
  // the parts must meet along a hard edge: two objects' outlines are not blended into each
  // other, while the bands of one texture are, by the renderer's texture filtering
  std::vector<int> part(p.inside.total(), -1);
  for (size_t g = 0; g < objects.size(); ++g) {
    for (int r = 0; r < p.inside.rows; ++r) {
      for (int c = 0; c < p.inside.cols; ++c) {
        if (objects[g].at<uint8_t>(r, c)) part[r * p.inside.cols + c] = static_cast<int>(g);
      }
    }
  }
  std::vector<bool> is_major(n, false);
  for (int k : major) is_major[k] = true;
  int meeting = 0, hard = 0;
  for (int r = 0; r < p.inside.rows; ++r) {
    for (int c = 0; c < p.inside.cols; ++c) {
      int here = part[r * p.inside.cols + c];
      if (here < 0) continue;
      for (auto [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
        if (r + dr >= p.inside.rows || c + dc >= p.inside.cols) continue;
        int there = part[(r + dr) * p.inside.cols + c + dc];
        if (there < 0 || there == here) continue;
        meeting++;
        hard += is_major[p.label(r, c)] && is_major[p.label(r + dr, c + dc)];
      }
    }
  }
  if (hard < kMinHardEdge * meeting) return {};
  // every part must be one solid blob, and no two alike
  std::vector<ColourHistogram> looks;
  for (const Mask& o : objects) {
    double part = cv::countNonZero(o);
    if (part < kMinInnerArea * scale * scale) return {};
    std::vector<Mask> blobs = Blobs(o, 0);
    double largest = 0;
    for (const Mask& b : blobs) largest = std::max<double>(largest, cv::countNonZero(b & o));
    if (largest < kMinBlobShare * part) return {};
    looks.push_back(ColourOf(p.rgb, o));
  }
  for (size_t i = 0; i < looks.size(); ++i) {
    for (size_t j = i + 1; j < looks.size(); ++j) {
      if (ColourSimilarity(looks[i], looks[j]) > kMaxPairLikeness) return {};
    }
  }
  if (!depth.empty() && EveryPartSpansWalls(depth, objects)) return {};
  return objects;
}

// a mask of the full image from a mask of the piece's box
Mask Place(const Mask& part, const cv::Rect& box, cv::Size size) {
  Mask full = Mask::zeros(size, CV_8UC1);
  part.copyTo(full(box));
  return full;
}

}  // namespace

std::vector<Mask> SplitComponent(const Image& rgb, const Component& component,
                                 const Mask& table_shadow, const cv::Mat& depth) {
  double scale = rgb.rows / kBaseRows;
  Mask piece = component.mask(component.box);
  double area = cv::countNonZero(piece);
  if (area < kMinPairArea * scale * scale) return {component.mask};
  bool holder = area >= kMinHolderArea * scale * scale;
  cv::Mat piece_depth = depth.empty() ? cv::Mat() : depth(component.box);
  auto placed = [&](std::vector<Mask> parts, const cv::Rect& box) {
    for (Mask& part : parts) part = Place(part, box, rgb.size());
    return parts;
  };
  if (holder && !depth.empty()) {
    // height sees an object of its base's own colours
    std::vector<Mask> by_height = SplitByHeight(piece, piece_depth, scale);
    if (!by_height.empty()) return placed(std::move(by_height), component.box);
  }
  Piece p = Cut(rgb, component, table_shadow, scale);
  std::vector<Mask> objects;
  if (holder) objects = BaseAndInnerObjects(p, scale);
  if (!depth.empty() && !InnerObjectsHold(p, depth(p.box), objects)) objects.clear();
  if (objects.empty()) {
    objects = ObjectsSideBySide(p, scale, holder && !depth.empty() ? depth(p.box) : cv::Mat());
  }
  if (objects.empty() && holder && !depth.empty()) {
    // an object leaning on its base with no step and none of its own colours' edges
    std::vector<Mask> by_profile = SplitByRegularProfile(piece, piece_depth, scale);
    if (!by_profile.empty()) return placed(std::move(by_profile), component.box);
  }
  if (objects.empty()) return {component.mask};
  return placed(std::move(objects), p.box);
}

}  // namespace i2a::perception
