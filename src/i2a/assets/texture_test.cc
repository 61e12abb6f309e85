#include "i2a/assets/texture.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

// every VIMA texture name, written out so that a missing or misspelt one fails here
const std::vector<std::string> kImageLike = {"brick",   "tiles",     "wooden",       "granite",
                                             "plastic", "polka dot", "checkerboard", "tiger",
                                             "magma",   "rainbow"};
const std::vector<std::string> kStripes = {"red and yellow stripe",    "red and green stripe",
                                           "red and blue stripe",      "red and purple stripe",
                                           "yellow and green stripe",  "yellow and blue stripe",
                                           "yellow and purple stripe", "green and blue stripe",
                                           "green and purple stripe",  "blue and purple stripe"};
const std::vector<std::string> kPolkaDots = {
    "red and yellow polka dot",    "red and green polka dot",    "red and blue polka dot",
    "red and purple polka dot",    "yellow and green polka dot", "yellow and blue polka dot",
    "yellow and purple polka dot", "green and blue polka dot",   "green and purple polka dot",
    "blue and purple polka dot"};
const std::vector<std::string> kSwirls = {"red swirl", "yellow swirl", "green swirl", "blue swirl",
                                          "purple swirl"};
const std::vector<std::string> kPaisleys = {"red paisley", "yellow paisley", "green paisley",
                                            "blue paisley", "purple paisley"};
const std::map<std::string, cv::Vec3b> kVimaColours = {
    {"blue", {78, 121, 167}},   {"red", {255, 87, 89}},     {"green", {89, 169, 79}},
    {"orange", {242, 142, 43}}, {"yellow", {237, 201, 72}}, {"purple", {176, 122, 161}},
    {"pink", {255, 157, 167}},  {"cyan", {118, 183, 178}},  {"olive", {128, 128, 0}}};

std::vector<std::string> Prefixed(const std::string& prefix, const std::vector<std::string>& v) {
  std::vector<std::string> out;
  for (const std::string& s : v) out.push_back(prefix + s);
  return out;
}

std::vector<std::string> ColourList() {
  std::vector<std::string> out;
  for (const auto& [name, rgb] : kVimaColours) out.push_back(name);
  return out;
}

// the names with a dark variant, and those variants
std::vector<std::string> DarkBases() {
  std::vector<std::string> out = ColourList();
  for (const auto* group : {&kStripes, &kPolkaDots, &kSwirls}) {
    out.insert(out.end(), group->begin(), group->end());
  }
  return out;
}

std::vector<std::string> AllVimaNames() {
  std::vector<std::string> out;
  for (const auto* group : {&kImageLike, &kStripes, &kPolkaDots, &kSwirls, &kPaisleys}) {
    out.insert(out.end(), group->begin(), group->end());
  }
  std::vector<std::string> colours = ColourList();
  std::vector<std::string> dark = Prefixed("dark ", DarkBases());
  out.insert(out.end(), colours.begin(), colours.end());
  out.insert(out.end(), dark.begin(), dark.end());
  return out;
}

// HSV of one RGB colour, H in degrees, S and V in [0, 1]
cv::Vec3f Hsv(cv::Vec3b rgb) {
  cv::Mat3f pixel(1, 1, cv::Vec3f(rgb[0] / 255.f, rgb[1] / 255.f, rgb[2] / 255.f));
  cv::Mat3f hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_RGB2HSV);
  return hsv(0, 0);
}

// --- the scene-scale descriptor ---
//
// Objects cover about 25 x 25 scene pixels, so textures are compared as 25 x 25 images by two
// measures in CIELAB units: how far their colours are apart (the earth mover's distance between
// their pixel colours, i.e. the mean Delta E by which the pixels of one must change to become the
// other) and how their edges differ (mean colour gradient per pixel, in four orientations).
// Where an object sits moves its pattern against the pixel grid and changes which pixels are
// blends of two colours, so each descriptor pools four sampling phases half a scene pixel apart:
// the same texture compares as the same wherever it lands.

constexpr int kScenePixels = 25;
constexpr float kLabBin = 5;  // Delta E: colours closer than this share one signature entry
constexpr int kOrientations = 4;
const std::vector<cv::Point2d> kPhases = {{0, 0}, {0.5, 0}, {0, 0.5}, {0.5, 0.5}};

struct Descriptor {
  cv::Mat signature;          // rows of (weight, L, a, b) for cv::EMD
  std::vector<double> edges;  // mean colour gradient (Delta E per pixel) in each orientation
};

// the texture as a scene camera samples it, in Lab: each scene pixel the mean of the pattern
// over its footprint, the grid offset by `phase` scene pixels
cv::Mat3f SceneSample(const Texture& t, cv::Point2d phase) {
  Image small(kScenePixels, kScenePixels, CV_8UC3, cv::Scalar(t.rgb[0], t.rgb[1], t.rgb[2]));
  if (!t.is_flat) {
    double scale = static_cast<double>(kTextureSize) / kScenePixels;
    Image box;
    cv::blur(t.image, box, cv::Size(5, 5), cv::Point(-1, -1), cv::BORDER_REFLECT);
    // scene pixel (u, v) looks at pattern point ((u + 0.5 + phase) * scale - 0.5, ...)
    cv::Matx23d to_pattern(scale, 0, (0.5 + phase.x) * scale - 0.5, 0, scale,
                           (0.5 + phase.y) * scale - 0.5);
    cv::warpAffine(box, small, to_pattern, small.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REFLECT);
  }
  cv::Mat3f lab;
  small.convertTo(lab, CV_32FC3, 1.0 / 255);
  cv::cvtColor(lab, lab, cv::COLOR_RGB2Lab);
  return lab;
}

// adds the colour gradient of every inner pixel (the largest rate of change of Lab over all
// directions, by central differences) to soft orientation bins; returns the pixels counted
int AddEdges(const cv::Mat3f& lab, std::vector<double>& edges) {
  int n = 0;
  for (int y = 1; y + 1 < lab.rows; ++y) {
    for (int x = 1; x + 1 < lab.cols; ++x, ++n) {
      cv::Vec3f gx = (lab(y, x + 1) - lab(y, x - 1)) * 0.5f;
      cv::Vec3f gy = (lab(y + 1, x) - lab(y - 1, x)) * 0.5f;
      double jxx = gx.dot(gx), jyy = gy.dot(gy), jxy = gx.dot(gy);
      double strength = std::sqrt((jxx + jyy) / 2 + std::hypot((jxx - jyy) / 2, jxy));
      double angle = 0.5 * std::atan2(2 * jxy, jxx - jyy);  // in [-pi/2, pi/2]
      double bin = std::fmod(angle + M_PI, M_PI) / (M_PI / kOrientations);
      int lo = static_cast<int>(bin) % kOrientations;
      double frac = bin - std::floor(bin);
      edges[lo] += strength * (1 - frac);
      edges[(lo + 1) % kOrientations] += strength * frac;
    }
  }
  return n;
}

Descriptor Describe(const Texture& t) {
  // colour signature: pixels binned in Lab, each bin at the mean colour of its pixels
  std::map<std::tuple<int, int, int>, cv::Vec4d> bins;
  Descriptor d;
  d.edges.assign(kOrientations, 0.0);
  int edge_pixels = 0;
  for (const cv::Point2d& phase : kPhases) {
    cv::Mat3f lab = SceneSample(t, phase);
    for (const cv::Vec3f& p : lab) {
      auto key = std::make_tuple(int(std::floor(p[0] / kLabBin)), int(std::floor(p[1] / kLabBin)),
                                 int(std::floor(p[2] / kLabBin)));
      bins[key] += cv::Vec4d(1, p[0], p[1], p[2]);
    }
    edge_pixels += AddEdges(lab, d.edges);
  }
  for (double& e : d.edges) e /= edge_pixels;
  d.signature = cv::Mat(static_cast<int>(bins.size()), 4, CV_32F);
  int row = 0;
  for (const auto& [key, sum] : bins) {
    d.signature.at<float>(row, 0) = float(sum[0]);
    for (int k = 1; k < 4; ++k) d.signature.at<float>(row, k) = float(sum[k] / sum[0]);
    ++row;
  }
  return d;
}

double Distance(const Descriptor& a, const Descriptor& b) {
  double colour = cv::EMD(a.signature, b.signature, cv::DIST_L2);
  double edges = 0;
  for (int k = 0; k < kOrientations; ++k) edges += std::abs(a.edges[k] - b.edges[k]);
  return colour + edges;
}

// the texture moved by (dx, dy) pattern pixels, the uncovered edge filled by reflection
Texture Moved(const Texture& t, double dx, double dy) {
  Texture out = t;
  if (t.is_flat) return out;
  out.image = Image();  // a copy shares the cached pixels: never write into them
  cv::warpAffine(t.image, out.image, cv::Matx23d(1, 0, dx, 0, 1, dy), t.image.size(),
                 cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

// how far a texture is from itself placed a little differently (up to about half a scene
// pixel): the metric's own noise for that texture
double Spread(const Texture& t) {
  Descriptor base = Describe(t);
  double spread = 0;
  for (cv::Point2d move : {cv::Point2d(1.3, 0), cv::Point2d(0, 2.6), cv::Point2d(2.6, 1.3)}) {
    spread = std::max(spread, Distance(base, Describe(Moved(t, move.x, move.y))));
  }
  return spread;
}

// Delta E 10 is a difference anyone sees at a glance (a just-noticeable one is about 2)
constexpr double kMinSceneDistance = 10;
// and two names differ at least this many times more than one texture does from itself
constexpr double kMinSpreadRatio = 2;

TEST(TextureCatalogue, HasEveryVimaNameAndNothingElse) {
  std::vector<std::string> expected = AllVimaNames();
  ASSERT_EQ(expected.size(), 10u + 10 + 10 + 5 + 5 + 9 + 9 + 10 + 10 + 5);
  for (const std::string& name : expected) {
    EXPECT_NO_THROW(FindTexture(name)) << name;
    EXPECT_EQ(FindTexture(name).name, name);
  }
  EXPECT_THAT(TextureNames(), ::testing::UnorderedElementsAreArray(expected));
}

TEST(TextureCatalogue, FlatColoursHaveVimaRgb) {
  EXPECT_THAT(ColourNames(), ::testing::UnorderedElementsAreArray(ColourList()));
  for (const auto& [name, rgb] : kVimaColours) {
    const Texture& t = FindTexture(name);
    EXPECT_TRUE(t.is_flat) << name;
    EXPECT_TRUE(t.image.empty()) << name;
    EXPECT_EQ(t.rgb, rgb) << name;
  }
}

// the neutral grey of prompt images is found by name but is no name of the vocabulary
TEST(TextureCatalogue, NeutralGreyIsKnownButNotListed) {
  const Texture& t = FindTexture(kNeutralTexture);
  EXPECT_EQ(t.name, kNeutralTexture);
  EXPECT_TRUE(t.is_flat);
  EXPECT_EQ(t.rgb, cv::Vec3b(186, 176, 172));
  EXPECT_EQ(GenerateTexture(kNeutralTexture).rgb, t.rgb);
  EXPECT_EQ(std::count(TextureNames().begin(), TextureNames().end(), kNeutralTexture), 0);
}

TEST(TextureCatalogue, DarkColoursHaveValueLoweredByPointThree) {
  for (const auto& [name, rgb] : kVimaColours) {
    const Texture& dark = FindTexture("dark " + name);
    ASSERT_TRUE(dark.is_flat);
    cv::Vec3f base_hsv = Hsv(rgb), dark_hsv = Hsv(dark.rgb);
    EXPECT_NEAR(dark_hsv[2], base_hsv[2] - 0.3, 1.0 / 255) << name;
    EXPECT_NEAR(dark_hsv[0], base_hsv[0], 2.0) << name;
    EXPECT_NEAR(dark_hsv[1], base_hsv[1], 0.02) << name;
  }
}

TEST(TextureCatalogue, PatternsAreSquareRgbImagesWithTheirMeanColour) {
  for (const std::string& name : TextureNames()) {
    const Texture& t = FindTexture(name);
    if (t.is_flat) continue;
    ASSERT_EQ(t.image.type(), CV_8UC3) << name;
    ASSERT_EQ(t.image.size(), cv::Size(kTextureSize, kTextureSize)) << name;
    cv::Scalar mean = cv::mean(t.image);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.rgb[k], mean[k], 0.5) << name;
  }
}

TEST(TextureCatalogue, TwoColourPatternsUseTheExactFlatColours) {
  for (const auto* group : {&kStripes, &kPolkaDots}) {
    for (const std::string& name : *group) {
      std::string first = name.substr(0, name.find(' '));
      size_t second_at = name.find(" and ") + 5;
      std::string second = name.substr(second_at, name.find(' ', second_at) - second_at);
      const Image& image = FindTexture(name).image;
      int exact = 0;
      for (const cv::Vec3b& p : cv::Mat_<cv::Vec3b>(image)) {
        exact += p == kVimaColours.at(first) || p == kVimaColours.at(second);
      }
      // everything but the smoothed edges is one of the two colours
      EXPECT_GT(exact, image.total() * 3 / 4) << name;
    }
  }
}

TEST(TextureCatalogue, UnknownNameIsAnInputErrorNamingIt) {
  try {
    FindTexture("mauve and teal stripe");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'mauve and teal stripe'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("red and yellow stripe"));
  }
  EXPECT_THROW(GenerateTexture("Red"), InputError);
}

TEST(TextureCatalogue, GenerationIsDeterministic) {
  for (const std::string& name : TextureNames()) {
    Texture a = GenerateTexture(name), b = GenerateTexture(name);
    const Texture& cached = FindTexture(name);
    EXPECT_EQ(a.rgb, b.rgb) << name;
    EXPECT_EQ(a.rgb, cached.rgb) << name;
    if (a.is_flat) continue;
    EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0) << name;
    EXPECT_EQ(cv::norm(a.image, cached.image, cv::NORM_INF), 0) << name;
  }
}

TEST(TextureCatalogue, DarkVariantsAreDarkerThanTheirBase) {
  for (const std::string& base : DarkBases()) {
    cv::Vec3b light = FindTexture(base).rgb, dark = FindTexture("dark " + base).rgb;
    EXPECT_LT(Hsv(dark)[2], Hsv(light)[2] - 0.2) << base;
  }
}

TEST(TextureCatalogue, EveryPairIsDistinctAtSceneScale) {
  const std::vector<std::string>& names = TextureNames();
  std::vector<Descriptor> descriptors;
  std::vector<double> spreads;
  for (const std::string& name : names) {
    descriptors.push_back(Describe(FindTexture(name)));
    spreads.push_back(Spread(FindTexture(name)));
  }
  // two names must be further apart than a glance needs, and clearly further than either
  // texture is from itself when it lands on the pixel grid differently
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  double lowest_ratio = 1e9;
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = i + 1; j < names.size(); ++j) {
      double d = Distance(descriptors[i], descriptors[j]);
      double noise = std::max(spreads[i], spreads[j]);
      lowest_ratio = std::min(lowest_ratio, d / noise);
      EXPECT_GT(d, kMinSceneDistance) << "'" << names[i] << "' and '" << names[j] << "'";
      EXPECT_GT(d, kMinSpreadRatio * noise) << "'" << names[i] << "' and '" << names[j] << "'";
      pairs.emplace_back(d, i, j);
    }
  }
  // the closest pairs, for whoever tunes the patterns
  std::sort(pairs.begin(), pairs.end());
  for (size_t k = 0; k < 5 && k < pairs.size(); ++k) {
    auto [d, i, j] = pairs[k];
    std::cout << "close at scene scale: '" << names[i] << "' and '" << names[j] << "' " << d
              << " (spreads " << spreads[i] << ", " << spreads[j] << ")\n";
  }
  std::cout << "largest spread: " << *std::max_element(spreads.begin(), spreads.end())
            << "; lowest distance / spread: " << lowest_ratio << "\n";
}

TEST(TextureCatalogue, SceneDistanceIsSmallForLookAlikes) {
  // what the metric must not count as a difference: where the pattern lands on the pixel grid,
  // or a colour shifted by less than anyone would notice at a glance
  const Texture& stripes = FindTexture("red and yellow stripe");
  EXPECT_LT(Distance(Describe(stripes), Describe(Moved(stripes, 1.7, 0.9))), kMinSceneDistance / 2);
  Texture reddish = FindTexture("red");
  reddish.rgb = {250, 90, 90};
  EXPECT_LT(Distance(Describe(FindTexture("red")), Describe(reddish)), kMinSceneDistance / 2);
}

TEST(TextureSheet, ShowsEveryTextureAndRejectsABadSampleSize) {
  Image sheet = TextureSheet();
  EXPECT_EQ(sheet.type(), CV_8UC3);
  // ten tiles a row, at least one row per ten textures
  EXPECT_GE(sheet.cols, 10 * kTextureSize);
  EXPECT_GE(sheet.rows, static_cast<int>((TextureNames().size() + 9) / 10) * kTextureSize);
  EXPECT_EQ(TextureSheet(25).size(), sheet.size());
  EXPECT_THROW(TextureSheet(0), InputError);
  EXPECT_THROW(TextureSheet(kTextureSize + 1), InputError);
}

}  // namespace
}  // namespace i2a::assets
