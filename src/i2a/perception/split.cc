// How a piece of foreground is split. An object's top face shows one texture: a flat colour,
// or a pattern of a few colours repeated over the whole face. So the piece's pixels are first
// grouped into colour classes (regions of near-equal colour, then regions of similar mean
// colour). A class that is found everywhere in the piece (its pixels are within a few pixels of
// most of the piece) is the base's; so are its shades (the shadow an object casts on it, a
// bowl's inner wall) and the thin blends between two base colours where a pattern's edges were
// filtered. What is left is foreign: an object resting inside. Its pixels, closed over a few
// pixels (so that its own stripes or dots of a colour the base shares are taken in) and filled,
// are its mask; the base keeps the rest.
#include "i2a/perception/split.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1; the sizes below are at scale 1
constexpr double kBaseRows = 128;
// only pieces this large can hold an object inside another (the smallest base, a container,
// covers ~1600 px; the largest dragged object ~700 px)
constexpr int kMinHolderArea = 1000;
// neighbouring pixels whose channels differ by at most this belong to one colour region
// (smooth textures such as wood grow into one region; a pattern's hard edges stop it)
constexpr int kRegionStep = 14;
// regions whose mean colours differ by at most this (RGB distance) are one colour class
constexpr double kClassDistance = 24;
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
// of a colour the base shares) before they make its mask
constexpr double kCloseRadius = 3;
// an object inside covers at least this many pixels, at most this share of the piece, and at
// least this share of its mask is foreign (scattered odd pixels of the base are not one)
constexpr int kMinInnerArea = 80;
constexpr double kMaxInnerShare = 0.6, kMinForeignDensity = 0.35;
// a foreign class is the object's own when this share of its pixels lie on the object's body
constexpr double kOwnShare = 0.6;
// holes up to this many pixels in an object's foreign pixels are gaps in its pattern, filled
constexpr double kMaxFilledHole = 40;
// ... and its foreign pixels keep at least this many pixels when eroded (a solid face, not
// the thin lines of a print)
constexpr int kMinSolidArea = 20;
// ... and at least this share of the band up to kShadowReach pixels below and right of it is
// the base in shadow (an object casts one; a print on the base does not), more than above-left
constexpr double kShadowReach = 3, kMinShadowShare = 0.2;
// a base pixel is in shadow when it is a base colour (or blend) times a factor in this range
constexpr double kShadowMin = 0.7, kShadowMax = 0.88;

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

bool Near(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::abs(a[0] - b[0]) <= kRegionStep && std::abs(a[1] - b[1]) <= kRegionStep &&
         std::abs(a[2] - b[2]) <= kRegionStep;
}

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
};

// labels 4-connected regions of near-equal colour; returns their count
int LabelRegions(const Piece& p, cv::Mat1i& region) {
  int w = p.box.width, h = p.box.height;
  UnionFind sets(w * h);
  for (int r = 0; r < h; ++r) {
    const cv::Vec3b* row = p.rgb.ptr<cv::Vec3b>(r);
    const uint8_t* in = p.inside.ptr<uint8_t>(r);
    const cv::Vec3b* up = r ? p.rgb.ptr<cv::Vec3b>(r - 1) : nullptr;
    const uint8_t* in_up = r ? p.inside.ptr<uint8_t>(r - 1) : nullptr;
    for (int c = 0; c < w; ++c) {
      if (!in[c]) continue;
      if (c && in[c - 1] && Near(row[c], row[c - 1])) sets.Unite(r * w + c, r * w + c - 1);
      if (r && in_up[c] && Near(row[c], up[c])) sets.Unite(r * w + c, (r - 1) * w + c);
    }
  }
  region.create(h, w);
  std::vector<int> id(w * h, -1);
  int n = 0;
  for (int r = 0; r < h; ++r) {
    const uint8_t* in = p.inside.ptr<uint8_t>(r);
    for (int c = 0; c < w; ++c) {
      if (!in[c]) {
        region(r, c) = -1;
        continue;
      }
      int root = sets.Find(r * w + c);
      if (id[root] < 0) id[root] = n++;
      region(r, c) = id[root];
    }
  }
  return n;
}

// mean colour and pixel count of each label
std::vector<ColourClass> Measure(const Piece& p, const cv::Mat1i& label, int n) {
  std::vector<ColourClass> s(n);
  for (int r = 0; r < label.rows; ++r) {
    const cv::Vec3b* row = p.rgb.ptr<cv::Vec3b>(r);
    for (int c = 0; c < label.cols; ++c) {
      int l = label(r, c);
      if (l < 0) continue;
      s[l].mean += cv::Vec3d(row[c][0], row[c][1], row[c][2]);
      s[l].count++;
    }
  }
  for (ColourClass& k : s) {
    if (k.count) k.mean /= k.count;
  }
  return s;
}

// regions of similar mean colour become one class, the largest regions leading; returns the
// number of classes
int GroupRegions(cv::Mat1i& label, const std::vector<ColourClass>& regions) {
  std::vector<int> order(regions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return regions[a].count > regions[b].count; });
  std::vector<int> into(regions.size(), -1);
  std::vector<cv::Vec3d> leaders;
  for (int i : order) {
    for (size_t k = 0; k < leaders.size() && into[i] < 0; ++k) {
      if (cv::norm(regions[i].mean - leaders[k]) <= kClassDistance) into[i] = static_cast<int>(k);
    }
    if (into[i] < 0) {
      into[i] = static_cast<int>(leaders.size());
      leaders.push_back(regions[i].mean);
    }
  }
  label.forEach([&](int& l, const int*) {
    if (l >= 0) l = into[l];
  });
  return static_cast<int>(leaders.size());
}

// the share of the piece within `radius` of each class
void MeasureSpread(Piece& p, double radius) {
  double area = cv::countNonZero(p.inside);
  Mask disc = Disc(radius), near;
  for (size_t k = 0; k < p.classes.size(); ++k) {
    cv::dilate(p.label == static_cast<int>(k), near, disc);
    near &= p.inside;
    p.classes[k].spread = cv::countNonZero(near) / area;
  }
}

// the share of the piece's rim in each class: the rim is the band along the outer edge of the
// piece with its holes and slits filled
void MeasureRim(Piece& p, double scale) {
  Mask whole;
  cv::morphologyEx(p.inside, whole, cv::MORPH_CLOSE, Disc(1.5 * scale));
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(whole, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Mask rim = Mask::zeros(p.inside.size(), CV_8UC1);
  int width = std::max(1, static_cast<int>(std::lround(2 * kRimWidth * scale)));
  cv::drawContours(rim, outline, -1, 255, width);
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

Piece Cut(const Image& rgb, const Mask& component, const Mask& table_shadow, double scale) {
  Piece p;
  // the box leaves room for the shadow test's band around the piece
  int pad = static_cast<int>(std::ceil(kShadowReach * scale)) + 1;
  p.box = (cv::boundingRect(component) + cv::Size(2 * pad, 2 * pad) - cv::Point(pad, pad)) &
          cv::Rect(0, 0, rgb.cols, rgb.rows);
  p.rgb = rgb(p.box);
  p.inside = component(p.box);
  if (!table_shadow.empty()) p.table_shadow = table_shadow(p.box);
  int n = LabelRegions(p, p.label);
  n = GroupRegions(p.label, Measure(p, p.label, n));
  p.classes = Measure(p, p.label, n);
  MeasureSpread(p, kSpreadRadius * scale);
  MeasureRim(p, scale);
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

// each class's pixels
std::vector<Mask> ClassMasks(const Piece& p) {
  std::vector<Mask> masks;
  for (size_t k = 0; k < p.classes.size(); ++k) masks.push_back(p.label == static_cast<int>(k));
  return masks;
}

// whether most of class k's pixels lie within a couple of pixels of both classes a and b (a
// filtered edge between them, not a face of its own)
bool LiesBetween(const std::vector<Mask>& near, const Mask& k, int a, int b) {
  Mask both = k & near[a] & near[b];
  return cv::countNonZero(both) >= kBlendBetween * cv::countNonZero(k);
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
  std::vector<Mask> masks = ClassMasks(p), near(n);
  for (int k : core) cv::dilate(masks[k], near[k], cv::Mat());
  for (int k = 0; k < n; ++k) {
    const ColourClass& c = p.classes[k];
    for (size_t i = 0; i < core.size() && !base[k]; ++i) {
      const cv::Vec3d& a = p.classes[core[i]].mean;
      base[k] = Residual(c.mean, a, a, false, kShadeMin, kShadeMax) <= kExplainResidual;
      for (size_t j = i + 1; j < core.size() && !base[k]; ++j) {
        const cv::Vec3d& b = p.classes[core[j]].mean;
        base[k] = Residual(c.mean, a, b, true, kShadeMin, kShadeMax) <= kExplainResidual &&
                  LiesBetween(near, masks[k], core[i], core[j]);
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

// whether a blob of foreign pixels is an object resting on the base: large, mostly foreign,
// solid, and casting a shadow down and to the right
bool IsInnerObject(const Piece& p, const BaseColours& colours, const Mask& blob,
                   const Mask& foreign, const Mask& solid, double scale) {
  double area = cv::countNonZero(blob);
  double density = cv::countNonZero(blob & foreign) / std::max(area, 1.0);
  Mask core;
  cv::erode(blob & solid, core, cv::Mat());
  int reach = std::max(1, static_cast<int>(std::lround(kShadowReach * scale)));
  double below = ShadowShare(p, blob, colours.core, 1, 1, reach);
  double above = ShadowShare(p, blob, colours.core, -1, -1, reach);
  if (area < kMinInnerArea * scale * scale) return false;
  if (area > kMaxInnerShare * cv::countNonZero(p.inside)) return false;
  if (density < kMinForeignDensity) return false;
  if (cv::countNonZero(core) < kMinSolidArea * scale * scale) return false;
  return below >= kMinShadowShare && below >= above;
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
    if (IsInnerObject(p, colours, object, foreign, solid, scale)) objects.push_back(object);
  }
  return objects;
}

// a mask of the full image from a mask of the piece's box
Mask Place(const Mask& part, const cv::Rect& box, cv::Size size) {
  Mask full = Mask::zeros(size, CV_8UC1);
  part.copyTo(full(box));
  return full;
}

}  // namespace

std::vector<Mask> SplitComponent(const Image& rgb, const Mask& component,
                                 const Mask& table_shadow) {
  double scale = rgb.rows / kBaseRows;
  if (cv::countNonZero(component) < kMinHolderArea * scale * scale) return {component};
  Piece p = Cut(rgb, component, table_shadow, scale);
  BaseColours colours = FindBase(p);
  if (!colours.any()) return {component};
  std::vector<Mask> inner = InnerObjects(p, colours, scale);
  if (inner.empty()) return {component};
  Mask rest = p.inside.clone();
  std::vector<Mask> objects;
  for (const Mask& o : inner) {
    rest.setTo(0, o);
    objects.push_back(Place(o, p.box, rgb.size()));
  }
  objects.insert(objects.begin(), Place(rest, p.box, rgb.size()));
  return objects;
}

}  // namespace i2a::perception
