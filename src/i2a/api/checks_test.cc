// The checks' geometry on masks drawn by hand: inside a base's outline, a turn against the one
// asked (with symmetry), touching a line's box.
#include "i2a/api/checks.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "i2a/script/error.h"

namespace i2a::api {
namespace {

Mask Blank() { return Mask::zeros(128, 256, CV_8UC1); }

Mask Box(int row, int col, int rows, int cols, double degrees = 0) {
  Mask m = Blank();
  cv::RotatedRect r(cv::Point2f(col, row), cv::Size2f(cols, rows), static_cast<float>(degrees));
  cv::Point2f corners[4];
  r.points(corners);
  std::vector<cv::Point> poly;
  for (const cv::Point2f& p : corners) poly.push_back(cv::Point(cvRound(p.x), cvRound(p.y)));
  cv::fillConvexPoly(m, poly, 255);
  return m;
}

// a frame: a square outline, its inside empty
Mask Frame(int row, int col, int side, int band) {
  Mask m = Box(row, col, side, side);
  m.setTo(0, Box(row, col, side - 2 * band, side - 2 * band));
  return m;
}

TEST(Checks, InsideMeansMostOfTheObjectWithinTheBasesOutline) {
  Mask frame = Frame(60, 100, 40, 4);
  EXPECT_TRUE(InsideOf(Box(60, 100, 10, 10), frame).inside);
  // half over the band: the outline still holds it
  EXPECT_TRUE(InsideOf(Box(60, 120, 10, 10), frame).inside);
  Inside off = InsideOf(Box(60, 128, 10, 10), frame);
  EXPECT_FALSE(off.inside);
  EXPECT_LT(off.fraction, 0.5);
  EXPECT_FALSE(InsideOf(Box(20, 200, 10, 10), frame).inside);
  EXPECT_THROW(InsideOf(Blank(), frame), script::HostError);
  EXPECT_THROW(InsideOf(Box(60, 100, 10, 10), Mask::zeros(64, 128, CV_8UC1)), script::HostError);
}

TEST(Checks, ATurnMatchesTheOneAskedOrOneItsSymmetryMakesEqual) {
  Mask bar = Box(64, 100, 8, 40);
  Mask turned = Box(64, 150, 8, 40, -90);  // turned and moved
  EXPECT_TRUE(TurnAgainst(bar, turned, 90, 5).matches);
  EXPECT_TRUE(TurnAgainst(bar, turned, -90, 5).matches);  // a bar's half-turn symmetry
  EXPECT_FALSE(TurnAgainst(bar, turned, 0, 10).matches);
  EXPECT_FALSE(TurnAgainst(bar, turned, 45, 10).matches);
  // within the tolerance
  EXPECT_TRUE(TurnAgainst(bar, Box(64, 150, 8, 40, -80), 90, 12).matches);
  EXPECT_FALSE(TurnAgainst(bar, Box(64, 150, 8, 40, -60), 90, 12).matches);
}

TEST(Checks, TouchingALineIsAnyPixelOnItsBoxButTheLinesOwn) {
  Mask line = Box(64, 128, 6, 80);
  Mask on = Box(64, 128, 12, 12), beside = Box(50, 128, 10, 10), away = Box(20, 30, 10, 10);
  // the line seen again (a little shorter where an object covers it) is the line, not a touch
  Mask line_now = line.clone();
  line_now.setTo(0, on);
  std::vector<int> hit = TouchingLine({away, on, line_now, beside}, line, {});
  EXPECT_EQ(hit, (std::vector<int>{1}));
  // an object against the line seen as one mask with it touches it
  EXPECT_EQ(TouchingLine({away, line | Box(52, 128, 12, 12)}, line, {}), (std::vector<int>{1}));
  // resting against its edge touches it; what the program leaves out does not count
  EXPECT_EQ(TouchingLine({Box(56, 128, 8, 8)}, line, {}), (std::vector<int>{0}));
  EXPECT_TRUE(TouchingLine({Box(56, 128, 8, 8)}, line, {0}).empty());
  EXPECT_THROW(TouchingLine({on}, Blank(), {}), script::HostError);
}

}  // namespace
}  // namespace i2a::api
