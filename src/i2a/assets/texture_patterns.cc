#include "i2a/assets/texture_patterns.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

#include "i2a/assets/texture.h"
#include "i2a/core/rng.h"

namespace i2a::assets::patterns {
namespace {

constexpr int kSize = kTextureSize;
constexpr double kPi = std::numbers::pi;
// subsamples per pixel side: smooths the edges of geometric shapes
constexpr int kSmooth = 4;
// every noisy pattern draws from a stream forked from this seed by the pattern's name
constexpr uint64_t kPatternSeed = 20230601;

// colours are computed in doubles (RGB 0-255) and rounded once, when a pixel is written
using Colour = cv::Vec3d;

const Colour kWhite(255, 255, 255);

Colour ToColour(Rgb c) { return {double(c[0]), double(c[1]), double(c[2])}; }

Rgb Round(const Colour& c) {
  Rgb out;
  for (int k = 0; k < 3; ++k) {
    out[k] = static_cast<uchar>(std::lround(std::clamp(c[k], 0.0, 255.0)));
  }
  return out;
}

Colour Mix(const Colour& a, const Colour& b, double t) { return a + (b - a) * t; }

double Fract(double x) { return x - std::floor(x); }

double Smoothstep(double edge0, double edge1, double x) {
  double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// the index i wrapped into [0, n)
int Wrap(int i, int n) { return ((i % n) + n) % n; }

Rng PatternRng(std::string_view pattern) { return Rng(kPatternSeed).Fork(pattern); }

// an image of a smooth colour field, sampled once at each pixel centre
template <typename ColourAt>
Image RenderSmooth(ColourAt colour_at) {
  Image out(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) out.at<Rgb>(y, x) = Round(colour_at(x + 0.5, y + 0.5));
  }
  return out;
}

// an image of flat-coloured shapes with smoothed edges: a pixel whose four corners have one
// colour takes it, a pixel on an edge averages kSmooth x kSmooth samples
template <typename ColourAt>
Image RenderShapes(ColourAt colour_at) {
  constexpr int kCorners = kSize + 1;
  std::vector<Colour> corners(kCorners * kCorners);
  for (int y = 0; y < kCorners; ++y) {
    for (int x = 0; x < kCorners; ++x) corners[y * kCorners + x] = colour_at(x, y);
  }
  Image out(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Colour& c = corners[y * kCorners + x];
      if (c == corners[y * kCorners + x + 1] && c == corners[(y + 1) * kCorners + x] &&
          c == corners[(y + 1) * kCorners + x + 1]) {
        out.at<Rgb>(y, x) = Round(c);
        continue;
      }
      Colour sum(0, 0, 0);
      for (int j = 0; j < kSmooth; ++j) {
        for (int i = 0; i < kSmooth; ++i) {
          sum += colour_at(x + (i + 0.5) / kSmooth, y + (j + 0.5) / kSmooth);
        }
      }
      out.at<Rgb>(y, x) = Round(sum * (1.0 / (kSmooth * kSmooth)));
    }
  }
  return out;
}

// the image with each pixel's colour scaled by factor(pixel centre): shading over shapes
template <typename Factor>
Image Shade(const Image& image, Factor factor) {
  Image out(image.size(), CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      out.at<Rgb>(y, x) = Round(ToColour(image.at<Rgb>(y, x)) * factor(x + 0.5, y + 0.5));
    }
  }
  return out;
}

// piecewise-linear colour ramp over [0, 1]; stops sorted by position
struct Stop {
  double at;
  Colour colour;
};

Colour Ramp(const std::vector<Stop>& stops, double t) {
  if (t <= stops.front().at) return stops.front().colour;
  for (size_t i = 1; i < stops.size(); ++i) {
    if (t <= stops[i].at) {
      const Stop& a = stops[i - 1];
      const Stop& b = stops[i];
      return Mix(a.colour, b.colour, (t - a.at) / (b.at - a.at));
    }
  }
  return stops.back().colour;
}

// value noise in [0, 1]: random values on a cells_x x cells_y lattice over the image, blended
// with a quintic fade so no grid shows; it repeats across the image edges
class LatticeNoise {
 public:
  LatticeNoise(Rng& rng, int cells_x, int cells_y)
      : cells_x_(cells_x), cells_y_(cells_y), values_(cells_x * cells_y) {
    for (double& v : values_) v = rng.Uniform(0.0, 1.0);
  }

  double At(double x, double y) const {
    double gx = x / kSize * cells_x_;
    double gy = y / kSize * cells_y_;
    int x0 = static_cast<int>(std::floor(gx));
    int y0 = static_cast<int>(std::floor(gy));
    double fx = Fade(gx - x0);
    double fy = Fade(gy - y0);
    double top = Lerp(Value(x0, y0), Value(x0 + 1, y0), fx);
    double bottom = Lerp(Value(x0, y0 + 1), Value(x0 + 1, y0 + 1), fx);
    return Lerp(top, bottom, fy);
  }

 private:
  static double Fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  static double Lerp(double a, double b, double t) { return a + (b - a) * t; }
  double Value(int i, int j) const {
    return values_[Wrap(j, cells_y_) * cells_x_ + Wrap(i, cells_x_)];
  }

  int cells_x_;
  int cells_y_;
  std::vector<double> values_;
};

// fractal noise in [0, 1]: octaves of lattice noise, each twice as fine and half as strong
class Fbm {
 public:
  Fbm(Rng& rng, int cells_x, int cells_y, int octaves) {
    for (int k = 0; k < octaves; ++k) layers_.emplace_back(rng, cells_x << k, cells_y << k);
  }

  double At(double x, double y) const {
    double sum = 0, weight = 0, amplitude = 1;
    for (const LatticeNoise& layer : layers_) {
      sum += amplitude * layer.At(x, y);
      weight += amplitude;
      amplitude *= 0.5;
    }
    return sum / weight;
  }

 private:
  std::vector<LatticeNoise> layers_;
};

// stripes and dots: motif counts across the image, so motifs stay several scene pixels wide
constexpr double kStripeBands = 5;
constexpr double kDotsAcross = 4;
constexpr double kDotRadius = 0.37;  // of the dot pitch: dots cover about 43% of the image

// distance from (x, y) to the nearest dot centre: dots sit at the centres of a pitch-sized grid
// whose odd rows are shifted by half a pitch; the grid repeats across the image edges
double DistanceToDot(double x, double y, double pitch) {
  int row = static_cast<int>(std::floor(y / pitch));
  double best = kSize;
  for (int r = row - 1; r <= row + 1; ++r) {
    double shift = Wrap(r, 2) == 1 ? pitch / 2 : 0;
    double dx = std::remainder(x - shift - pitch / 2, pitch);
    double dy = y - (r + 0.5) * pitch;
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

// a paisley motif: a circle swept along a curling spine, shrinking from the round head (radius
// `size`, centred at `head`) to the tip of the tail; `angle` turns the whole motif
struct Motif {
  cv::Point2d head;
  double angle;
  double size;
};

constexpr int kSpinePoints = 20;
constexpr double kSpineRadius = 1.5;  // curl of the tail, in head radii
constexpr double kSpineTurn = 1.7;    // radians of curl from head to tip

// the middle of a motif's bounding box in its own frame (head radius 1)
const cv::Point2d kMotifMiddle(0.35, -0.35);

// the swept circles of a motif in its own frame (head radius 1): centre and radius
struct SpinePoint {
  double x, y, radius;
};

const std::vector<SpinePoint>& Spine() {
  static const std::vector<SpinePoint> spine = [] {
    std::vector<SpinePoint> points;
    for (int i = 0; i < kSpinePoints; ++i) {
      double t = static_cast<double>(i) / (kSpinePoints - 1);
      double phi = t * kSpineTurn;
      points.push_back({kSpineRadius * std::sin(phi), -kSpineRadius * (1 - std::cos(phi)), 1 - t});
    }
    return points;
  }();
  return spine;
}

// signed distance in pixels from (x, y) to the motif's outline; negative inside
double MotifDistance(const Motif& m, double x, double y) {
  double c = std::cos(m.angle), s = std::sin(m.angle);
  double qx = ((x - m.head.x) * c + (y - m.head.y) * s) / m.size;
  double qy = (-(x - m.head.x) * s + (y - m.head.y) * c) / m.size;
  double best = 1e9;
  for (const SpinePoint& p : Spine()) {
    best = std::min(best, std::hypot(qx - p.x, qy - p.y) - p.radius);
  }
  return best * m.size;
}

}  // namespace

Rgb Darken(Rgb colour) {
  double value = std::max({colour[0], colour[1], colour[2]}) / 255.0;
  // with hue and saturation fixed, RGB scales with the value
  double scale = value > 0.3 ? (value - 0.3) / value : 0.0;
  return Round(ToColour(colour) * scale);
}

Image Darken(const Image& image) {
  Image out(image.size(), CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) out.at<Rgb>(y, x) = Darken(image.at<Rgb>(y, x));
  }
  return out;
}

Image Stripes(Rgb first, Rgb second) {
  Colour a = ToColour(first), b = ToColour(second);
  double band = kSize / kStripeBands;
  return RenderShapes([&](double x, double y) {
    return static_cast<int>(std::floor((x + y) / band)) % 2 == 0 ? a : b;
  });
}

Image PolkaDots(Rgb ground, Rgb dot) {
  Colour g = ToColour(ground), d = ToColour(dot);
  double pitch = kSize / kDotsAcross;
  return RenderShapes(
      [&](double x, double y) { return DistanceToDot(x, y, pitch) < kDotRadius * pitch ? d : g; });
}

Image ClassicPolkaDots() { return PolkaDots({22, 22, 24}, {245, 245, 245}); }

Image Swirl(Rgb colour) {
  constexpr double kArms = 2;
  constexpr double kPitch = 34;  // pixels between neighbouring arms along a radius
  Colour base = ToColour(colour);
  Colour light = Mix(base, kWhite, 0.55);
  Colour dark = base * 0.7;
  Rng rng = PatternRng("swirl");
  Fbm warp(rng, 2, 2, 2);
  return RenderShapes([&](double x, double y) {
    double dx = x - kSize / 2.0, dy = y - kSize / 2.0;
    double phase = Fract(kArms * std::atan2(dy, dx) / (2 * kPi) + std::hypot(dx, dy) / kPitch +
                         0.35 * warp.At(x, y));
    if (phase < 0.38) return light;
    if (phase < 0.48) return dark;
    return base;
  });
}

Image Paisley(Rgb colour) {
  constexpr double kCell = kSize / 2.0;  // one motif per quarter of the image
  constexpr double kHead = 16;           // head radius in pixels
  constexpr double kOutline = 3.2;       // width of the outline and of the gap inside it
  Colour ink = ToColour(colour);
  Colour ground = Mix(ink, kWhite, 0.72);
  // neighbouring motifs point opposite ways, as paisley prints nest them
  std::vector<Motif> motifs;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      double angle = (i + j) % 2 == 0 ? -kPi / 4 : 3 * kPi / 4;
      cv::Point2d centre((i + 0.5) * kCell, (j + 0.5) * kCell);
      // the head sits off the cell centre so that head and tail together are centred
      cv::Point2d turned(kMotifMiddle.x * std::cos(angle) - kMotifMiddle.y * std::sin(angle),
                         kMotifMiddle.x * std::sin(angle) + kMotifMiddle.y * std::cos(angle));
      motifs.push_back({centre - kHead * turned, angle, kHead});
    }
  }
  return RenderShapes([&](double x, double y) {
    int i = std::clamp(static_cast<int>(x / kCell), 0, 1);
    int j = std::clamp(static_cast<int>(y / kCell), 0, 1);
    const Motif& m = motifs[j * 2 + i];
    double d = MotifDistance(m, x, y);
    if (d > 0) {
      // small filler dots at the cell corners, between the motifs
      double fx = std::remainder(x, kCell), fy = std::remainder(y, kCell);
      return std::hypot(fx, fy) < 4.5 ? ink : ground;
    }
    if (std::hypot(x - m.head.x, y - m.head.y) < 0.38 * kHead) return ground;  // the eye
    return -d < kOutline || -d > 2 * kOutline ? ink : ground;
  });
}

Image Brick() {
  constexpr int kRows = 6;
  constexpr int kPerRow = 3;
  constexpr double kMortar = 4;
  constexpr double kHeight = static_cast<double>(kSize) / kRows;
  constexpr double kWidth = static_cast<double>(kSize) / kPerRow;
  const Colour brick(168, 68, 44), mortar(208, 200, 188);
  Rng rng = PatternRng("brick");
  std::vector<double> tone(kRows * kPerRow);
  for (double& t : tone) t = rng.Uniform(-1.0, 1.0);
  Fbm grain(rng, 16, 16, 2);
  Image bricks = RenderShapes([&](double x, double y) {
    int row = static_cast<int>(y / kHeight);
    // running bond: every other row is shifted by half a brick
    double u = std::fmod(x + (row % 2) * kWidth / 2, kSize);
    int col = static_cast<int>(u / kWidth);
    double ly = y - row * kHeight, lx = u - col * kWidth;
    if (std::min(ly, kHeight - ly) < kMortar / 2 || std::min(lx, kWidth - lx) < kMortar / 2) {
      return mortar;
    }
    return brick * (1 + 0.13 * tone[row * kPerRow + col]);
  });
  // fired clay and mortar are both grainy
  return Shade(bricks, [&](double x, double y) { return 1 + 0.3 * (grain.At(x, y) - 0.5); });
}

Image Tiles() {
  constexpr int kAcross = 4;
  constexpr double kGrout = 4.5;
  constexpr double kPitch = static_cast<double>(kSize) / kAcross;
  const Colour tile(234, 226, 204), grout(92, 88, 84);
  Rng rng = PatternRng("tiles");
  std::vector<double> tone(kAcross * kAcross);
  for (double& t : tone) t = rng.Uniform(-1.0, 1.0);
  Image tiles = RenderShapes([&](double x, double y) {
    int col = static_cast<int>(x / kPitch), row = static_cast<int>(y / kPitch);
    double lx = x - col * kPitch, ly = y - row * kPitch;
    if (std::min({lx, ly, kPitch - lx, kPitch - ly}) < kGrout / 2) return grout;
    return tile * (0.97 + 0.03 * tone[row * kAcross + col]);
  });
  // glazed: each tile a little lighter towards its top-left corner
  return Shade(tiles, [&](double x, double y) {
    return 1 + 0.06 * (1 - (std::fmod(x, kPitch) + std::fmod(y, kPitch)) / (2 * kPitch));
  });
}

Image Wooden() {
  constexpr double kRingSpacing = 13;  // pixels between growth rings
  const Colour early(214, 166, 110), late(140, 88, 46);
  Rng rng = PatternRng("wooden");
  Fbm warp(rng, 3, 3, 3);
  LatticeNoise fibre(rng, 48, 3);  // fine streaks along the grain
  return RenderSmooth([&](double x, double y) {
    // flat-sawn board: the rings of a log lying along v, cut off-centre, show as long arcs
    double ring = std::hypot(x - 30, (y - 210) * 0.22) / kRingSpacing + 1.1 * warp.At(x, y);
    double latewood = Smoothstep(0.5, 0.92, Fract(ring));
    return Mix(early, late, 0.78 * latewood + 0.3 * (fibre.At(x, y) - 0.3));
  });
}

Image Granite() {
  constexpr int kGrains = 22;  // crystals across the image
  constexpr double kCell = static_cast<double>(kSize) / kGrains;
  // the minerals of a grey granite and how common each is
  const std::vector<Colour> minerals = {
      {192, 190, 186}, {158, 156, 153}, {122, 120, 118}, {38, 37, 40}, {198, 152, 142}};
  const std::vector<double> share = {0.28, 0.3, 0.17, 0.18, 0.07};
  // one crystal per cell of a grid, at a random point in the cell, of a random mineral
  Rng rng = PatternRng("granite");
  std::vector<cv::Point2d> seeds;
  std::vector<Colour> colours;
  for (int k = 0; k < kGrains * kGrains; ++k) {
    seeds.push_back({rng.Uniform(0.0, 1.0), rng.Uniform(0.0, 1.0)});
    colours.push_back(minerals[rng.Weighted(share)] * rng.Uniform(0.93, 1.07));
  }
  return RenderShapes([&](double x, double y) {
    // the nearest crystal seed, searched in the 3 x 3 cells around the point (wrapping)
    int cx = static_cast<int>(x / kCell), cy = static_cast<int>(y / kCell);
    double best = 1e9;
    int nearest = 0;
    for (int j = cy - 1; j <= cy + 1; ++j) {
      for (int i = cx - 1; i <= cx + 1; ++i) {
        int k = Wrap(j, kGrains) * kGrains + Wrap(i, kGrains);
        double d = std::hypot(x - (i + seeds[k].x) * kCell, y - (j + seeds[k].y) * kCell);
        if (d < best) best = d, nearest = k;
      }
    }
    return colours[nearest];
  });
}

Image Plastic() {
  const Colour shadow(120, 160, 198), body(180, 210, 236);
  Rng rng = PatternRng("plastic");
  Fbm undulation(rng, 2, 2, 2);
  return RenderSmooth([&](double x, double y) {
    Colour c = Mix(shadow, body, 0.45 + 0.55 * undulation.At(x, y));
    // a broad soft highlight and a narrow glint, as a glossy surface reflects a lamp
    double broad = std::exp(-(std::pow(x - 42, 2) + std::pow(y - 40, 2)) / (2 * 24.0 * 24.0));
    double along = (x + y) / std::sqrt(2.0), across = (x - y) / std::sqrt(2.0);
    double glint = std::exp(-std::pow((across + 24) / 4.0, 2)) * Smoothstep(30, 70, along) *
                   Smoothstep(150, 110, along);
    return Mix(c, kWhite, std::min(1.0, 0.7 * broad + 0.8 * glint));
  });
}

Image Checkerboard() {
  constexpr double kSquare = kSize / 4.0;
  const Colour black(20, 20, 20), white(236, 236, 236);
  return RenderShapes([&](double x, double y) {
    int parity = static_cast<int>(x / kSquare) + static_cast<int>(y / kSquare);
    return parity % 2 == 0 ? white : black;
  });
}

Image Tiger() {
  constexpr double kPitch = 30;  // pixels between stripes
  const Colour orange(228, 112, 16), pale(248, 180, 92), black(26, 20, 16);
  Rng rng = PatternRng("tiger");
  Fbm bend(rng, 2, 3, 3), width(rng, 2, 6, 2), fur(rng, 4, 4, 2);
  return RenderSmooth([&](double x, double y) {
    // stripes run along v, bent by noise; where `width` is high they thin out and break
    double phase = (x + 44 * (bend.At(x, y) - 0.5)) / kPitch;
    double v = 0.5 + 0.5 * std::cos(2 * kPi * phase);
    double threshold = 0.45 + 0.5 * width.At(x, y);
    double stripe = Smoothstep(threshold - 0.06, threshold + 0.06, v);
    Colour ground = Mix(orange, pale, Smoothstep(0.45, 0.85, fur.At(x, y)));
    return Mix(ground, black, stripe);
  });
}

Image Magma() {
  Rng rng = PatternRng("magma");
  Fbm flow(rng, 3, 3, 4), crust(rng, 6, 6, 2);
  // from a dull red seam to a white-hot core
  const std::vector<Stop> glow = {
      {0.0, {120, 16, 6}}, {0.4, {232, 68, 10}}, {0.75, {255, 150, 28}}, {1.0, {255, 232, 140}}};
  return RenderSmooth([&](double x, double y) {
    // veins follow the mid-level contour of the flow noise
    double ridge = 1 - std::abs(2 * flow.At(x, y) - 1);
    double heat = Smoothstep(0.7, 1.0, ridge);
    Colour rock = Mix(Colour(16, 8, 8), Colour(58, 24, 16), crust.At(x, y));
    return Mix(rock, Ramp(glow, heat), Smoothstep(0.0, 0.3, heat));
  });
}

Image Rainbow() {
  const std::vector<Colour> bands = {{228, 32, 36},  {246, 132, 30}, {250, 222, 44}, {62, 176, 74},
                                     {40, 112, 204}, {78, 52, 156},  {150, 62, 176}};
  double height = static_cast<double>(kSize) / bands.size();
  return RenderShapes([&](double x, double y) {
    return bands[std::min(bands.size() - 1, static_cast<size_t>(y / height))];
  });
}

}  // namespace i2a::assets::patterns
