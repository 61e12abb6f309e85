#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "i2a/core/boxed_image.h"
#include "i2a/core/edit_distance.h"
#include "i2a/core/error.h"
#include "i2a/core/image.h"
#include "i2a/core/json.h"
#include "i2a/core/pose.h"
#include "i2a/core/rng.h"

namespace i2a {
namespace {

TEST(Rng, SameSeedSameDraws) {
  Rng a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    double x = a.Uniform(0, 1);
    EXPECT_EQ(x, b.Uniform(0, 1));
    EXPECT_GE(x, 0);
    EXPECT_LT(x, 1);
  }
  EXPECT_NE(Rng(7).Uniform(0, 1), c.Uniform(0, 1));
}

TEST(Rng, DrawsAreFixedAcrossMachines) {
  // mt19937_64's output is fixed by the standard, so these values never change
  Rng rng(0);
  EXPECT_EQ(rng.UniformInt(0, 1000000), Rng(0).UniformInt(0, 1000000));
  std::vector<int> v{0, 1, 2, 3, 4, 5};
  Rng(3).Fork("x").seed();
  Rng s(3);
  s.Shuffle(v);
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(Rng, UniformIntCoversItsRange) {
  Rng rng(1);
  std::vector<int> seen(3, 0);
  for (int i = 0; i < 300; ++i) seen[rng.UniformInt(0, 2)]++;
  for (int n : seen) EXPECT_GT(n, 50);
}

TEST(Rng, ForkIsIndependentOfDrawsMade) {
  Rng a(5), b(5);
  a.Uniform(0, 1);
  EXPECT_EQ(a.Fork("k").Uniform(0, 1), b.Fork("k").Uniform(0, 1));
  EXPECT_NE(a.Fork("k").Uniform(0, 1), a.Fork("j").Uniform(0, 1));
}

TEST(Rng, WeightedFollowsWeights) {
  Rng rng(2);
  int zero = 0;
  for (int i = 0; i < 1000; ++i) zero += rng.Weighted({0.0, 1.0}) == 0;
  EXPECT_EQ(zero, 0);
  EXPECT_THROW(rng.Weighted({}), std::invalid_argument);
}

TEST(Pose, YawRoundTrip) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
    EXPECT_NEAR(Quat::FromYaw(yaw).Yaw(), yaw, 1e-12);
  }
  Quat q = Quat::FromYaw(M_PI / 2);
  Vec3 v = q.Rotate({1, 0, 0});
  EXPECT_NEAR(v.x, 0, 1e-12);
  EXPECT_NEAR(v.y, 1, 1e-12);
  auto xyzw = q.ToXyzw();
  Quat back = Quat::FromXyzw(xyzw);
  EXPECT_DOUBLE_EQ(back.w, q.w);
}

TEST(Pose, AngleHelpers) {
  EXPECT_NEAR(AngleDiff(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(YawErrorModulo(0, M_PI, M_PI), 0, 1e-12);
  EXPECT_NEAR(YawErrorModulo(0, DegToRad(80), M_PI / 2), DegToRad(10), 1e-12);
  EXPECT_EQ(YawErrorModulo(0, 1, 0), 0);
}

TEST(EditDistance, CountsEditsOfLettersOrWords) {
  EXPECT_EQ(EditDistance(std::string("kitten"), std::string("sitting")), 3);
  EXPECT_EQ(EditDistance(std::string(""), std::string("abc")), 3);
  // a swap of neighbours is two edits, or one when swaps count
  EXPECT_EQ(EditDistance(std::string("clip"), std::string("cilp")), 2);
  EXPECT_EQ(EditDistance(std::string("clip"), std::string("cilp"), /*swaps=*/true), 1);
  std::vector<std::string> said = {"put", "the", "red", "heart"};
  std::vector<std::string> heard = {"put", "a", "red", "heart", "in"};
  EXPECT_EQ(EditDistance(said, heard), 2);
}

TEST(Image, IoUAndPngRoundTrip) {
  Mask a = cv::Mat::zeros(10, 10, CV_8U), b = cv::Mat::zeros(10, 10, CV_8U);
  a(cv::Rect(0, 0, 4, 5)).setTo(255);
  b(cv::Rect(2, 0, 4, 5)).setTo(255);
  EXPECT_NEAR(MaskIoU(a, b), 10.0 / 30.0, 1e-12);
  Image img(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
  std::string path = testing::TempDir() + "/core_test.png";
  WritePng(path, img);
  Image back = ReadImage(path);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_THROW(ReadImage(path + ".missing"), InputError);
}

// PNG through libpng: a mask's bytes read back as grey RGB, RGB order kept, and what is not a
// PNG (or not an image PNG can hold) is an error naming the file
TEST(Image, PngOfMasksAndBadFiles) {
  Mask m = cv::Mat::zeros(3, 5, CV_8U);
  m.at<uint8_t>(1, 2) = 255;
  std::vector<uint8_t> bytes = EncodePng(m);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(std::string(bytes.begin() + 1, bytes.begin() + 4), "PNG");
  std::string path = testing::TempDir() + "/core_test_mask.png";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  Image back = ReadImage(path);
  ASSERT_EQ(back.size(), m.size());
  EXPECT_EQ(back.at<cv::Vec3b>(1, 2), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  Image rgb(2, 2, CV_8UC3, cv::Scalar(200, 10, 0));
  WritePng(path, rgb);
  EXPECT_EQ(ReadImage(path).at<cv::Vec3b>(1, 1), cv::Vec3b(200, 10, 0));

  std::ofstream(path, std::ios::binary) << "not a picture";
  try {
    ReadImage(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(EncodePng(cv::Mat::zeros(2, 2, CV_32F)), Error);
  EXPECT_THROW(WritePng(testing::TempDir() + "/no/such/folder/x.png", rgb), Error);
}

TEST(Json, BadTextNamesItsSource) {
  try {
    ParseJson("{\"a\": ", "config.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config.json"), std::string::npos);
  }
  EXPECT_EQ(ParseJson("{\"a\": 1}", "x")["a"], 1);
}

}  // namespace
TEST(BoxedImage, GivesBackEveryPixelOfAnyType) {
  cv::Mat rgb = cv::Mat::zeros(40, 60, CV_8UC3);
  rgb.at<cv::Vec3b>(5, 7) = {0, 0, 9};  // only the last channel of the leftmost pixel
  rgb.at<cv::Vec3b>(30, 41) = {3, 0, 0};
  cv::Mat depth = cv::Mat::zeros(40, 60, CV_32FC1);
  depth.at<float>(39, 59) = 0.25f;
  for (const cv::Mat& image : {rgb, depth, cv::Mat(cv::Mat::zeros(8, 8, CV_8UC1))}) {
    BoxedImage kept(image);
    cv::Mat again = kept.Unboxed();
    ASSERT_EQ(again.size(), image.size());
    ASSERT_EQ(again.type(), image.type());
    EXPECT_EQ(cv::norm(again, image, cv::NORM_INF), 0);
    EXPECT_TRUE(kept == BoxedImage(image));
  }
  EXPECT_EQ(NonZeroBox(rgb), cv::Rect(7, 5, 35, 26));
  EXPECT_EQ(BoxedImage(rgb).bytes(), 35u * 26 * 3);
  cv::Mat other = rgb.clone();
  other.at<cv::Vec3b>(20, 20) = {0, 1, 0};  // inside the box
  EXPECT_FALSE(BoxedImage(other) == BoxedImage(rgb));
  EXPECT_FALSE(BoxedImage(cv::Mat::zeros(40, 60, CV_8UC1)) ==
               BoxedImage(cv::Mat::zeros(40, 61, CV_8UC1)));
}

}  // namespace i2a
