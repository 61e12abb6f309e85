// The classic segmenter's stages on drawn images: background and shadow estimation, shadow
// removal, post-processing, and the whole segmenter (which never reads the ground truth).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "i2a/perception/postprocess.h"
#include "i2a/perception/preprocess.h"
#include "i2a/perception/segmenter.h"

namespace i2a::perception {
namespace {

const cv::Scalar kTable(50, 50, 50), kShadow(41, 41, 41);

Image Table() { return Image(128, 256, CV_8UC3, kTable); }

// a filled rectangle with its shadow two pixels down and right
void Block(Image& rgb, cv::Rect r, const cv::Scalar& colour) {
  cv::rectangle(rgb, r + cv::Point(2, 2), kShadow, cv::FILLED);
  cv::rectangle(rgb, r, colour, cv::FILLED);
}

Mask RectMask(cv::Rect r) {
  Mask m = Mask::zeros(128, 256, CV_8UC1);
  cv::rectangle(m, r, 255, cv::FILLED);
  return m;
}

TEST(Preprocess, FindsTheTableAndItsShadowGrey) {
  Image rgb = Table();
  Block(rgb, {20, 20, 30, 30}, {255, 87, 89});
  Background bg = EstimateBackground(rgb);
  EXPECT_EQ(bg.colour, cv::Vec3b(50, 50, 50));
  EXPECT_TRUE(bg.has_shadow);
  EXPECT_EQ(bg.shadow, 41);
  Image clean = RemoveShadows(rgb, bg);
  EXPECT_EQ(clean.at<cv::Vec3b>(51, 51), cv::Vec3b(50, 50, 50));  // shadow corner
  EXPECT_EQ(cv::countNonZero(ForegroundMask(clean, bg)), 900);
}

TEST(Preprocess, BlackBackgroundHasNoShadow) {
  Image rgb(128, 256, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::circle(rgb, {128, 64}, 12, {89, 169, 79}, cv::FILLED);
  Background bg = EstimateBackground(rgb);
  EXPECT_EQ(bg.colour, cv::Vec3b(0, 0, 0));
  EXPECT_FALSE(bg.has_shadow);
  EXPECT_EQ(RemoveShadows(rgb, bg).data, rgb.data);  // nothing to paint: no copy
}

TEST(Preprocess, ShadowGreyInsideAnObjectIsNotAShadow) {
  Image rgb = Table();
  Block(rgb, {100, 40, 30, 30}, {150, 150, 150});
  cv::rectangle(rgb, {110, 50, 4, 4}, kShadow, cv::FILLED);  // a dark grain of granite
  Background bg = EstimateBackground(rgb);
  Mask shadow = ShadowMask(rgb, bg);
  EXPECT_EQ(shadow.at<uint8_t>(51, 111), 0);
  EXPECT_EQ(shadow.at<uint8_t>(71, 131), 255);
}

TEST(Preprocess, TableGreyMaskFindsTheTableAndShadowGreyEvenInsideAnObject) {
  Image rgb = Table();
  Block(rgb, {100, 40, 30, 30}, {255, 87, 89});
  cv::rectangle(rgb, {110, 50, 4, 4}, kShadow, cv::FILLED);       // the shadowed table in a hole
  cv::rectangle(rgb, {120, 60, 3, 3}, {50, 50, 50}, cv::FILLED);  // the lit table in another
  Background bg = EstimateBackground(rgb);
  Mask grey = TableGreyMask(rgb, bg);
  EXPECT_EQ(grey.at<uint8_t>(51, 111), 255);
  EXPECT_EQ(grey.at<uint8_t>(61, 121), 255);
  EXPECT_EQ(grey.at<uint8_t>(45, 105), 0);    // the block's own colour
  EXPECT_EQ(grey.at<uint8_t>(71, 131), 255);  // its shadow on the table
  EXPECT_EQ(grey.at<uint8_t>(5, 5), 255);
  EXPECT_EQ(cv::countNonZero(grey), 128 * 256 - 900 + 16 + 9);
}

TEST(Postprocess, DropsWhatCannotBeAnObjectAndKeepsCorners) {
  std::vector<Mask> masks = {RectMask({10, 10, 20, 20}), RectMask({60, 10, 2, 2}),
                             RectMask({0, 0, 256, 128})};
  // a one-pixel sliver off the square goes (but for its root), the square's corners stay
  cv::line(masks[0], {30, 20}, {45, 20}, 255);
  std::vector<Mask> kept = Postprocess(masks);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_LE(cv::countNonZero(kept[0]), 401);
  EXPECT_EQ(kept[0].at<uint8_t>(20, 45), 0);
  EXPECT_EQ(kept[0].at<uint8_t>(10, 10), 255);
  EXPECT_EQ(kept[0].at<uint8_t>(29, 29), 255);
}

TEST(Postprocess, SuppressesTheSmallerOfOverlappingMasks) {
  std::vector<Mask> kept = SuppressOverlaps(
      {RectMask({10, 10, 20, 20}), RectMask({12, 12, 20, 20}), RectMask({100, 50, 10, 10})}, 0.3);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(cv::countNonZero(kept[1]), 100);
}

TEST(ClassicSegmenter, OneMaskPerObjectLargestFirstWithoutShadows) {
  Frame f{.rgb = Table()};
  Block(f.rgb, {20, 20, 20, 20}, {255, 87, 89});
  Block(f.rgb, {100, 60, 30, 30}, {78, 121, 167});
  // stripes: one object of two colours
  Block(f.rgb, {180, 30, 24, 24}, {237, 201, 72});
  for (int x = 180; x < 204; x += 6)
    cv::rectangle(f.rgb, {x, 30, 3, 24}, {89, 169, 79}, cv::FILLED);
  std::vector<Mask> masks = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 3u);
  EXPECT_EQ(cv::countNonZero(masks[0]), 900);
  EXPECT_EQ(cv::countNonZero(masks[1]), 576);
  EXPECT_EQ(cv::countNonZero(masks[2]), 400);
}

TEST(ClassicSegmenter, WithoutPreprocessingShadowsJoinTheirObjects) {
  Frame f{.rgb = Table()};
  Block(f.rgb, {20, 20, 20, 20}, {255, 87, 89});
  std::vector<Mask> masks = MakeSegmenter("classic")->Segment(f, {.preprocess = false});
  ASSERT_EQ(masks.size(), 1u);
  EXPECT_GT(cv::countNonZero(masks[0]), 400);
}

TEST(ClassicSegmenter, NeverReadsTheGroundTruth) {
  Frame f{.rgb = Table()};
  Block(f.rgb, {40, 40, 25, 25}, {176, 122, 161});
  std::vector<Mask> plain = MakeSegmenter("classic")->Segment(f, {});
  f.truth = cv::Mat(128, 256, CV_8UC1, cv::Scalar(7));
  f.labels.assign(8, "a wrong label");
  std::vector<Mask> with_truth = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(plain.size(), with_truth.size());
  EXPECT_EQ(cv::countNonZero(plain[0] != with_truth[0]), 0);
}

// a segmenter remembers its last segmentations; what it hands out again must be the same answer,
// whatever a caller did to the masks it got before, and a changed image must not hit
TEST(ClassicSegmenter, SegmentingAgainGivesTheSameMasksWhateverTheCallerDidToThem) {
  Frame f{.rgb = Table()};
  Block(f.rgb, {20, 20, 20, 20}, {255, 87, 89});
  Block(f.rgb, {100, 60, 30, 30}, {78, 121, 167});
  std::unique_ptr<Segmenter> seg = MakeSegmenter("classic");
  std::vector<Mask> first = seg->Segment(f, {});
  std::vector<Mask> fresh = MakeSegmenter("classic")->Segment(f, {});
  for (Mask& m : first) m.setTo(0);
  std::vector<Mask> again = seg->Segment(f, {});
  ASSERT_EQ(again.size(), fresh.size());
  for (size_t i = 0; i < again.size(); ++i) EXPECT_EQ(cv::countNonZero(again[i] != fresh[i]), 0);
  // other options, then one more object in an image of the same size
  EXPECT_GT(cv::countNonZero(seg->Segment(f, {.preprocess = false})[0]), 900);
  Block(f.rgb, {180, 30, 24, 24}, {237, 201, 72});
  EXPECT_EQ(seg->Segment(f, {}).size(), 3u);
}

// prompt assets (objects on black) are remembered for the whole process: a segmenter made later
// gives the same masks, whatever a caller did to them, and a picture one pixel apart gets its own
TEST(ClassicSegmenter, PicturesOnBlackAreRememberedAcrossSegmenters) {
  Frame f{.rgb = Image::zeros(128, 256, CV_8UC3)};
  cv::circle(f.rgb, {128, 64}, 23, {201, 37, 113}, cv::FILLED);
  cv::rectangle(f.rgb, {120, 50, 9, 30}, {12, 190, 77}, cv::FILLED);
  std::vector<Mask> first = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_FALSE(first.empty());
  std::vector<Mask> kept;
  for (Mask& m : first) kept.push_back(m.clone());
  for (Mask& m : first) m.setTo(0);
  std::vector<Mask> again = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(again.size(), kept.size());
  for (size_t i = 0; i < again.size(); ++i) EXPECT_EQ(cv::countNonZero(again[i] != kept[i]), 0);
  Frame moved{.rgb = Image::zeros(128, 256, CV_8UC3)};
  f.rgb(cv::Rect(0, 0, 255, 128)).copyTo(moved.rgb(cv::Rect(1, 0, 255, 128)));
  std::vector<Mask> shifted = MakeSegmenter("classic")->Segment(moved, {});
  ASSERT_EQ(shifted.size(), kept.size());
  cv::Mat expected = cv::Mat::zeros(128, 256, CV_8UC1);
  kept[0](cv::Rect(0, 0, 255, 128)).copyTo(expected(cv::Rect(1, 0, 255, 128)));
  EXPECT_EQ(cv::countNonZero(shifted[0] != expected), 0);
}

TEST(ClassicSegmenter, PointPromptsInClickOrder) {
  Frame f{.rgb = Table()};
  Block(f.rgb, {20, 20, 20, 20}, {255, 87, 89});
  Block(f.rgb, {100, 60, 30, 30}, {78, 121, 167});
  // (row, col): in the blue block, on the table, in the red one, outside the image, two pixels
  // off the red block's edge (a click on its rim means it), six pixels off (the table)
  std::vector<Mask> at = MakeSegmenter("classic")->SegmentAt(
      f, {{70, 110}, {5, 200}, {25, 25}, {-3, 900}, {30, 41}, {30, 45}}, {});
  ASSERT_EQ(at.size(), 6u);
  EXPECT_EQ(at[0].at<uint8_t>(75, 115), 255);
  EXPECT_EQ(cv::countNonZero(at[0]), 900);
  EXPECT_EQ(cv::countNonZero(at[1]), 0);
  EXPECT_EQ(cv::countNonZero(at[2]), 400);
  EXPECT_EQ(cv::countNonZero(at[3]), 0);
  EXPECT_EQ(cv::countNonZero(at[4]), 400);
  EXPECT_EQ(cv::countNonZero(at[5]), 0);
}

// a striped container seen from above (light from the top left): its wall, the floor inset by
// `wall` pixels with the texture's stripes filtered into the ground, the wall's shadow along the
// floor's top and left, and its own shadow on the table
void StripedContainer(Image& rgb, cv::Rect r, int wall, const cv::Scalar& ground,
                      const cv::Scalar& stripe) {
  Block(rgb, r, ground);
  cv::Rect floor(r.x + wall, r.y + wall, r.width - 2 * wall, r.height - 2 * wall);
  for (int x = floor.x + 4; x + 4 < floor.br().x; x += 10) {
    cv::rectangle(rgb, {x - 1, floor.y, 5, floor.height}, (ground + stripe) / 2, cv::FILLED);
    cv::rectangle(rgb, {x, floor.y, 3, floor.height}, stripe, cv::FILLED);
  }
  rgb({floor.x, floor.y, floor.width, 3}) *= 0.8;
  rgb({floor.x, floor.y + 3, 3, floor.height - 3}) *= 0.8;
}

TEST(ClassicSegmenter, ObjectPlacedAgainstTheWallOfAStripedContainer) {
  Frame f{.rgb = Table()};
  cv::Rect container(60, 24, 64, 64), object(67, 31, 16, 16);
  StripedContainer(f.rgb, container, 4, {78, 121, 167}, {237, 201, 72});
  // placed into the corner: the band above and left of it is the wall's shadow, darker than the
  // object's own shadow below and right of it
  f.rgb(object + cv::Point(2, 2)) *= 0.8;
  cv::rectangle(f.rgb, object, {255, 87, 89}, cv::FILLED);
  std::vector<Mask> masks = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 2u);
  Mask floor = RectMask(container) & ~RectMask(object);
  EXPECT_GE(MaskIoU(masks[0], floor), 0.9);
  EXPECT_GE(MaskIoU(masks[1], RectMask(object)), 0.9);
}

TEST(ClassicSegmenter, ScalesWithTheImage) {
  Frame f{.rgb = Image(256, 512, CV_8UC3, kTable)};
  cv::rectangle(f.rgb, {44, 44, 40, 40}, kShadow, cv::FILLED);
  cv::rectangle(f.rgb, {40, 40, 40, 40}, {89, 169, 79}, cv::FILLED);
  std::vector<Mask> masks = MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 1u);
  EXPECT_EQ(cv::countNonZero(masks[0]), 1600);
}

}  // namespace
}  // namespace i2a::perception
