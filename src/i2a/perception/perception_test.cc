#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "i2a/core/error.h"
#include "i2a/core/rng.h"
#include "i2a/perception/hungarian.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"

namespace i2a::perception {
namespace {

// two squares and a disc on grey, with their ground truth
Frame ThreeObjects() {
  Frame f;
  f.rgb = Image(128, 256, CV_8UC3, cv::Scalar(51, 51, 51));
  f.truth = cv::Mat::zeros(128, 256, CV_8UC1);
  auto paint = [&](int id, const cv::Scalar& colour, auto draw) {
    Mask m = cv::Mat::zeros(128, 256, CV_8UC1);
    draw(m);
    f.rgb.setTo(colour, m);
    f.truth.setTo(id, m);
  };
  paint(1, {255, 87, 89}, [](Mask& m) { cv::rectangle(m, {20, 20, 20, 20}, 255, -1); });
  paint(2, {89, 169, 79}, [](Mask& m) { cv::rectangle(m, {100, 60, 30, 30}, 255, -1); });
  paint(3, {237, 201, 72}, [](Mask& m) { cv::circle(m, {200, 64}, 12, 255, -1); });
  f.labels = {"", "red block", "green block", "yellow round"};
  return f;
}

TEST(Crops, MaskedPixelsOnBlackCutToTheBox) {
  Frame f = ThreeObjects();
  std::vector<Crop> crops = MakeCrops(f, TruthMasks(f));
  ASSERT_EQ(crops.size(), 3u);
  EXPECT_EQ(crops[0].box, cv::Rect(20, 20, 20, 20));
  EXPECT_EQ(crops[0].truth_label, "red block");
  EXPECT_EQ(crops[2].image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));  // disc corner is outside
  EXPECT_EQ(crops[2].image.at<cv::Vec3b>(12, 12), cv::Vec3b(237, 201, 72));
}

TEST(OracleSegmenter, MasksLargestFirstAndPointPrompts) {
  Frame f = ThreeObjects();
  auto seg = MakeSegmenter("oracle");
  std::vector<Mask> masks = seg->Segment(f, {});
  ASSERT_EQ(masks.size(), 3u);
  EXPECT_EQ(cv::countNonZero(masks[0]), 900);
  std::vector<Mask> at = seg->SegmentAt(f, {{64, 200}, {5, 5}, {30, 30}}, {});
  ASSERT_EQ(at.size(), 3u);
  EXPECT_EQ(MajorityTruth(f, at[0]), 3);
  EXPECT_EQ(cv::countNonZero(at[1]), 0);
  EXPECT_EQ(MajorityTruth(f, at[2]), 1);
  EXPECT_THROW(MakeSegmenter("watershed"), InputError);
}

TEST(OracleRetriever, TextAndImageQueriesAndExclusions) {
  Frame f = ThreeObjects();
  std::vector<Crop> crops = MakeCrops(f, TruthMasks(f));
  auto r = MakeRetriever("oracle");
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the green block")), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("Put the yellow round in")), 2);
  // a partial description picks the object it fits best
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the green object")), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the block"), {0}), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(crops[0])), 0);
  // the best match is taken: nothing else fits
  EXPECT_THROW(Retrieve(*r, crops, Query::Image(crops[0]), {0}), NoMatch);
  EXPECT_THROW(Retrieve(*r, crops, Query::Text("a purple star")), NoMatch);
  EXPECT_THROW(Retrieve(*r, {}, Query::Text("x")), NoMatch);
  try {
    Retrieve(*r, crops, Query::Text("x"), {0, 1, 2});
    FAIL();
  } catch (const NoMatch& e) {
    EXPECT_STREQ(e.what(), "every object is already taken");
  }
}

// a texture named is that texture: "red" is not "red swirl", though both labels say "red"
TEST(OracleRetriever, ATextureOrKindNamedMeansExactlyThatOne) {
  Frame f = ThreeObjects();
  f.labels = {"", "red swirl pentagon", "red letter M", "red and yellow stripe pentagon"};
  std::vector<Crop> crops = MakeCrops(f, TruthMasks(f));
  auto r = MakeRetriever("oracle");
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the red object")), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the red swirl object")), 0);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the red and yellow stripe pentagon")), 2);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the letter M")), 1);
}

TEST(Hungarian, MaximisesTotalScoreOnRectangularInputs) {
  auto [r, c] = MatchMaxScore({{0.9, 0.8}, {0.85, 0.1}});
  EXPECT_EQ(r, (std::vector<int>{0, 1}));
  EXPECT_EQ(c, (std::vector<int>{1, 0}));  // 0.8 + 0.85 beats 0.9 + 0.1
  auto [r2, c2] = MatchMaxScore({{0.1, 0.9, 0.2}});
  EXPECT_EQ(r2, (std::vector<int>{0}));
  EXPECT_EQ(c2, (std::vector<int>{1}));
  auto [r3, c3] = MatchMaxScore({{0.2}, {0.7}, {0.1}});
  EXPECT_EQ(r3, (std::vector<int>{1}));
  EXPECT_EQ(c3, (std::vector<int>{0}));
  EXPECT_TRUE(MatchMaxScore({}).first.empty());
  EXPECT_THROW(MatchMaxScore({{1, 2}, {3}}), InputError);
}

TEST(Hungarian, MatchesABruteForceOptimum) {
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    int n = 4;
    std::vector<std::vector<double>> s(n, std::vector<double>(n));
    for (auto& row : s) {
      for (double& x : row) x = rng.Uniform(0, 1);
    }
    auto [r, c] = MatchMaxScore(s);
    double got = 0;
    for (size_t k = 0; k < r.size(); ++k) got += s[r[k]][c[k]];
    std::vector<int> perm{0, 1, 2, 3};
    double best = 0;
    do {
      double t = 0;
      for (int i = 0; i < n; ++i) t += s[i][perm[i]];
      best = std::max(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(got, best, 1e-9);
  }
}

}  // namespace
}  // namespace i2a::perception
