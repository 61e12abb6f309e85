// BitMask against OpenCV on generated masks: its dilation is cv::dilate's, pixel for pixel, for
// the structuring elements the classic segmenter uses, on masks one word wide and several.
#include "i2a/perception/bit_mask.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace i2a::perception {
namespace {

Mask RandomMask(std::mt19937& rng, int rows, int cols, int density_percent) {
  Mask m(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c)
      m.at<uint8_t>(r, c) = static_cast<int>(rng() % 100) < density_percent ? 255 : 0;
  }
  return m;
}

TEST(BitMask, DilatesAsOpenCvDoesWithDiscsCrossesAndSquares) {
  std::mt19937 rng(7);
  const int kShapes[] = {cv::MORPH_ELLIPSE, cv::MORPH_CROSS, cv::MORPH_RECT};
  for (int t = 0; t < 300; ++t) {
    int rows = 1 + static_cast<int>(rng() % 70), cols = 1 + static_cast<int>(rng() % 200);
    Mask m = RandomMask(rng, rows, cols, static_cast<int>(rng() % 30));
    int side = 2 * static_cast<int>(rng() % 9) + 1;
    Mask kernel = cv::getStructuringElement(kShapes[t % 3], {side, side});
    Mask want;
    cv::dilate(m, want, kernel);
    Mask got = BitMask::Of(m).Dilated(kernel).ToMask();
    ASSERT_EQ(cv::countNonZero(want != got), 0) << rows << " x " << cols << ", side " << side;
  }
}

TEST(BitMask, CountsComplementsAndLabels) {
  std::mt19937 rng(11);
  Mask m = RandomMask(rng, 40, 130, 40);  // three words a row, the last one part used
  BitMask bits = BitMask::Of(m);
  EXPECT_EQ(bits.Count(), cv::countNonZero(m));
  EXPECT_EQ(cv::countNonZero((~bits).ToMask() != ~m), 0);
  EXPECT_EQ((bits & ~bits).Count(), 0);
  EXPECT_FALSE((bits & ~bits).Any());
  cv::Mat1i label(m.size(), -1);
  label.setTo(1, m);
  std::vector<BitMask> classes = BitMask::OfClasses(label, 2);
  EXPECT_EQ(classes[0].Count(), 0);
  EXPECT_EQ(cv::countNonZero(classes[1].ToMask() != m), 0);
}

}  // namespace
}  // namespace i2a::perception
