// The geometry of masks drawn here as the top view shows objects (about 25 pixels across in a
// 128-row view, at any turn): holes, corners, and which catalogue shapes an outline rules out.
#include "i2a/perception/mask_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace i2a::perception {
namespace {

constexpr int kSize = 40;

// a regular n-gon of circumradius `radius` pixels turned by `turn` radians, centred in the mask
Mask Polygon(int n, double radius, double turn, int scale = 1) {
  Mask m = Mask::zeros(kSize * scale, kSize * scale, CV_8UC1);
  std::vector<cv::Point> points;
  for (int i = 0; i < n; ++i) {
    double a = turn + 2 * M_PI * i / n;
    points.push_back({static_cast<int>(std::lround((kSize / 2.0 + radius * std::cos(a)) * scale)),
                      static_cast<int>(std::lround((kSize / 2.0 + radius * std::sin(a)) * scale))});
  }
  cv::fillConvexPoly(m, points, 255);
  return m;
}

Mask Disc(double radius, int scale = 1) {
  Mask m = Mask::zeros(kSize * scale, kSize * scale, CV_8UC1);
  cv::circle(m, {kSize / 2 * scale, kSize / 2 * scale}, static_cast<int>(radius * scale), 255,
             cv::FILLED);
  return m;
}

Mask Ring(double outer, double inner, int scale = 1) {
  Mask m = Disc(outer, scale);
  cv::circle(m, {kSize / 2 * scale, kSize / 2 * scale}, static_cast<int>(inner * scale), 0,
             cv::FILLED);
  return m;
}

const MaskGeometry& Kind(const char* name) { return KindGeometry(assets::FindKind(name)); }

TEST(MaskGeometry, ReadsHolesAndSizeOfDrawnMasks) {
  MaskGeometry disc = ReadGeometry(Disc(12), 1), ring = ReadGeometry(Ring(12, 6), 1);
  EXPECT_EQ(disc.holes, 0);
  EXPECT_EQ(ring.holes, 1);
  EXPECT_NEAR(disc.pixels, M_PI * 144, 40);
  // a larger view gives the same 128-row sizes
  EXPECT_NEAR(ReadGeometry(Disc(12, 2), 2).pixels, disc.pixels, 0.05 * disc.pixels);
  // specks the segmenter left out of a texture are no hole (5 by 5 pixels: 6% of the disc)
  Mask speckled = Disc(12);
  speckled(cv::Rect(14, 20, 5, 5)).setTo(0);
  speckled.at<uint8_t>(26, 22) = 0;
  EXPECT_EQ(ReadGeometry(speckled, 1).holes, 0);
  MaskGeometry none = ReadGeometry(Mask::zeros(10, 10, CV_8UC1), 1);
  EXPECT_EQ(none.pixels, 0);
  EXPECT_EQ(none.holes, 0);
}

TEST(MaskGeometry, ReadsCornersOfDrawnPolygonsAtAnyTurn) {
  for (double turn : {0.0, 0.2, 0.45, 0.8}) {
    for (int scale : {1, 2}) {
      MaskGeometry hexagon = ReadGeometry(Polygon(6, 13, turn, scale), scale),
                   pentagon = ReadGeometry(Polygon(5, 13, turn, scale), scale);
      EXPECT_GT(hexagon.Harmonic(6), 0.02) << turn;
      EXPECT_LT(hexagon.Harmonic(5), 0.01) << turn;
      EXPECT_GT(pentagon.Harmonic(5), 0.03) << turn;
      EXPECT_LT(pentagon.Harmonic(6), 0.01) << turn;
    }
  }
  EXPECT_LT(ReadGeometry(Disc(13), 1).Harmonic(6), 0.01);
}

TEST(MaskGeometry, CatalogueShapesShowTheirCorners) {
  EXPECT_EQ(StrongestHarmonic(Kind("hexagon")), 6);
  EXPECT_EQ(StrongestHarmonic(Kind("pentagon")), 5);
  EXPECT_EQ(StrongestHarmonic(Kind("star")), 5);
  EXPECT_EQ(StrongestHarmonic(Kind("block")), 4);
  EXPECT_EQ(StrongestHarmonic(Kind("triangle")), 3);
  EXPECT_EQ(StrongestHarmonic(Kind("round")), 0);
  EXPECT_EQ(StrongestHarmonic(Kind("ring")), 0);
  EXPECT_EQ(Kind("ring").holes, 1);
  EXPECT_EQ(Kind("round").holes, 0);
  EXPECT_EQ(Kind("letter G").holes, 1);  // its gap closes at 3.9 mm a pixel
  EXPECT_EQ(Kind("letter T").holes, 0);
}

TEST(MaskGeometry, AnOutlineRulesOutShapesItCannotBe) {
  for (double turn : {0.0, 0.3, 0.7}) {
    MaskGeometry hexagon = ReadGeometry(Polygon(6, 13, turn), 1),
                 pentagon = ReadGeometry(Polygon(5, 13, turn), 1),
                 triangle = ReadGeometry(Polygon(3, 11, turn), 1);
    EXPECT_FALSE(Contradicts(hexagon, Kind("hexagon"))) << turn;
    EXPECT_TRUE(Contradicts(pentagon, Kind("hexagon"))) << turn;
    EXPECT_FALSE(Contradicts(pentagon, Kind("pentagon"))) << turn;
    EXPECT_TRUE(Contradicts(hexagon, Kind("pentagon"))) << turn;
    EXPECT_FALSE(Contradicts(triangle, Kind("triangle"))) << turn;
    EXPECT_TRUE(Contradicts(hexagon, Kind("triangle"))) << turn;
  }
  MaskGeometry disc = ReadGeometry(Disc(12), 1), ring = ReadGeometry(Ring(12, 6), 1);
  EXPECT_TRUE(Contradicts(disc, Kind("hexagon")));
  EXPECT_TRUE(Contradicts(ring, Kind("hexagon")));
  EXPECT_FALSE(Contradicts(disc, Kind("round")));
  EXPECT_TRUE(Contradicts(ring, Kind("round")));  // a hole the round has not
  EXPECT_FALSE(Contradicts(ring, Kind("ring")));
  // a ring shows no letter's strokes, nor a star's points
  for (const char* letter : {"letter A", "letter E", "letter G", "letter M", "letter R", "letter T",
                             "letter V", "star"}) {
    EXPECT_TRUE(Contradicts(ring, Kind(letter))) << letter;
  }
  // every catalogue object's own footprint is its shape
  for (const assets::ObjectKind& k : assets::Kinds()) {
    EXPECT_FALSE(Contradicts(KindGeometry(k), KindGeometry(k))) << k.name;
  }
}

}  // namespace
}  // namespace i2a::perception
