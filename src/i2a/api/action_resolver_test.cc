#include "i2a/api/action_resolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "i2a/api/mask_geometry.h"
#include "i2a/core/pose.h"
#include "i2a/script/error.h"
#include "i2a/world/model_builder.h"
#include "i2a/world/workspace.h"

namespace i2a::api {
namespace {

const world::CameraModel& Camera() {
  static const world::CameraModel cam = world::TopCamera(1);
  return cam;
}

Mask Empty() { return Mask::zeros(world::kImageHeight, world::kImageWidth, CV_8UC1); }

// a filled box of h x w pixels with its top left corner at (row, col)
Mask Box(int row, int col, int h, int w) {
  Mask m = Empty();
  m(cv::Rect(col, row, w, h)).setTo(255);
  return m;
}

// the outline of a box, `thickness` pixels wide: a frame, a container seen from above
Mask Outline(int row, int col, int h, int w, int thickness) {
  Mask m = Box(row, col, h, w);
  m(cv::Rect(col + thickness, row + thickness, w - 2 * thickness, h - 2 * thickness)).setTo(0);
  return m;
}

// a view of one colour, with the pixels of `paint` (if any) in another
Image View(const Mask& paint = Mask()) {
  Image v(world::kImageHeight, world::kImageWidth, CV_8UC3, cv::Scalar(200, 190, 60));
  if (!paint.empty()) v.setTo(cv::Scalar(40, 60, 220), paint);
  return v;
}

bool Same(const Mask& a, const Mask& b) { return cv::countNonZero(a != b) == 0; }

std::array<double, 2> Table(PixelXY p) { return Camera().TablePoint({p.row, p.col}); }

const ActionObject::Bounds kWide{-10, 10, -10, 10};

// ---- mask geometry counted over the mask's box: the whole image's answers ----

// masks of random blobs, rings and specks, some touching the image's edges, and an empty one
std::vector<Mask> RandomMasks(int count) {
  cv::RNG rng(7);
  std::vector<Mask> masks = {Empty()};
  for (int i = 0; i < count; ++i) {
    Mask m = Empty();
    int shapes = rng.uniform(1, 4);
    for (int k = 0; k < shapes; ++k) {
      cv::Point c(rng.uniform(-5, world::kImageWidth + 5),
                  rng.uniform(-5, world::kImageHeight + 5));
      int r = rng.uniform(1, 30);
      cv::circle(m, c, r, 255, rng.uniform(0, 2) ? -1 : rng.uniform(1, 6));
    }
    if (rng.uniform(0, 3) == 0) m.at<uchar>(rng.uniform(0, m.rows), rng.uniform(0, m.cols)) = 255;
    masks.push_back(m);
  }
  return masks;
}

// the whole image flooded from a border of zeros round it: what the holes of a mask are
Mask WholeImageFilled(const Mask& mask) {
  Mask padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  Mask outside = padded.clone();
  cv::floodFill(outside, cv::Point(0, 0), 255);
  Mask filled = padded | ~outside;
  return filled(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

TEST(MaskGeometry, BoxAndCentreAreOpenCvsToTheLastBit) {
  for (const Mask& m : RandomMasks(300)) {
    EXPECT_EQ(MaskBox(m), cv::boundingRect(m));
    cv::Moments mo = cv::moments(m, true);
    if (mo.m00 == 0) {
      EXPECT_THROW(MaskCentre(m), script::HostError);
      continue;
    }
    PixelXY c = MaskCentre(m);
    EXPECT_EQ(c.row, mo.m01 / mo.m00 + 0.5);
    EXPECT_EQ(c.col, mo.m10 / mo.m00 + 0.5);
  }
}

TEST(MaskGeometry, FilledMaskFillsTheHolesOfTheWholeImage) {
  for (const Mask& m : RandomMasks(300)) EXPECT_TRUE(Same(FilledMask(m), WholeImageFilled(m)));
}

TEST(MaskGeometry, ChangedBlobIsTheWholeImagesLargestOpenedChange) {
  cv::RNG rng(11);
  std::vector<Mask> masks = RandomMasks(200);
  // blobs of one area, side by side and one above the other: the whole image's first is taken
  Mask wide = Box(20, 20, 60, 200);
  masks.insert(masks.begin(), {wide, Box(30, 150, 6, 6) | Box(50, 40, 6, 6), wide,
                               Box(30, 40, 6, 6) | Box(31, 150, 6, 6), wide});
  int found = 0;
  for (size_t i = 1; i < masks.size(); ++i) {
    const Mask& region = masks[i];
    const Mask& painted = masks[i - 1];
    Image before = View(), after = View(painted);
    // speckle the opening must drop, and changes off the region
    for (int k = 0; k < 20; ++k) {
      after.at<cv::Vec3b>(rng.uniform(0, after.rows), rng.uniform(0, after.cols)) = {0, 0, 0};
    }
    cv::Mat diff;
    cv::absdiff(before, after, diff);
    std::vector<cv::Mat> ch;
    cv::split(diff, ch);
    Mask changed = (cv::max(cv::max(ch[0], ch[1]), ch[2]) > 30) & region;
    cv::morphologyEx(changed, changed, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8UC1));
    cv::Mat labels, stats, centroids;
    int n = cv::connectedComponentsWithStats(changed, labels, stats, centroids, 8);
    int largest = 0;
    for (int l = 1; l < n; ++l) {
      if (!largest || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
        largest = l;
    }
    Mask expected = largest ? Mask(labels == largest) : Empty();
    EXPECT_TRUE(Same(ChangedBlob(before, after, region, 30), expected)) << "mask " << i;
    found += largest > 0;
  }
  EXPECT_GT(found, 20);  // blobs were found, not only empty answers compared
}

// ---- PickMaskNow ----

TEST(PickMaskNow, TakesTheLargestObjectLyingInsideThePickedBase) {
  Mask base = Outline(30, 100, 40, 40, 3);
  Mask small = Box(45, 110, 8, 8), large = Box(40, 120, 12, 12), outside = Box(90, 30, 12, 12);
  Image view = View();
  EXPECT_TRUE(Same(PickMaskNow(base, &view, {base, small, large, outside}, view), large));
  EXPECT_TRUE(Same(PickMaskNow(base, &view, {outside, small, base}, view), small));
}

TEST(PickMaskNow, TheBaseItselfIsNotItsOwnContent) {
  // the outline covers less than kSmallerFraction of its filled region and lies wholly in it,
  // yet it is the picked object (IoU 1), so the pick stays on it
  Mask base = Outline(30, 100, 40, 40, 3);
  Image view = View();
  EXPECT_TRUE(Same(PickMaskNow(base, &view, {base}, view), base));
}

TEST(PickMaskNow, WhatIsMostlyOutsideOrTooLargeIsNotContent) {
  Mask base = Box(30, 100, 40, 40);
  // a third of it inside the base: below kInsideFraction
  Mask straddling = Box(40, 130, 10, 30);
  Image view = View();
  EXPECT_TRUE(Same(PickMaskNow(base, &view, {straddling, base}, view), base));
  // inside a container's outline, but 70% of its filled area: not smaller than
  // kSmallerFraction of it (the container's floor seen apart from its rim, not content)
  Mask container = Outline(30, 100, 40, 40, 3);
  Mask floor = Box(32, 102, 34, 33);
  ASSERT_LT(MaskIoU(floor, container), kSameObjectIoU);
  EXPECT_TRUE(Same(PickMaskNow(container, &view, {container, floor}, view), container));
  EXPECT_TRUE(Same(PickMaskNow(container, &view, {container, Box(40, 110, 20, 20)}, view),
                   Box(40, 110, 20, 20)));
}

TEST(PickMaskNow, TakesWhatWasPutIntoTheBaseWhenSegmentationMissesIt) {
  Mask base = Box(30, 100, 40, 40);
  Mask heart = Box(40, 110, 12, 12);  // 144 pixels: more than kMinObjectPixels
  Image before = View(), after = View(heart);
  // the segmenter sees only the base, as before
  EXPECT_TRUE(Same(PickMaskNow(base, &before, {base}, after), heart));
  // a mask of a goal scene has no view of the workspace to compare with
  EXPECT_TRUE(Same(PickMaskNow(base, nullptr, {base}, after), base));
  // nothing changed: the base itself
  EXPECT_TRUE(Same(PickMaskNow(base, &before, {base}, before), base));
}

TEST(PickMaskNow, AMovedObjectsOldPlaceIsNeverTakenForContent) {
  Mask then = Box(30, 100, 20, 20);
  // moved by 8 pixels: IoU 0.43, the same object yet no longer where it was
  Mask moved = Box(30, 108, 20, 20);
  ASSERT_LT(MaskIoU(then, moved), kSameObjectIoU);
  ASSERT_GT(MaskIoU(then, moved), kCloseIoU);
  Image before = View(), after = View(moved);
  EXPECT_TRUE(Same(PickMaskNow(then, &before, {Box(90, 20, 10, 10), moved}, after), moved));
}

TEST(PickMaskNow, KeepsThePickedMaskWhenNothingNowOverlapsIt) {
  Mask then = Box(30, 100, 20, 20);
  Mask far = Box(80, 10, 20, 20), barely = Box(30, 114, 20, 20);  // IoU 0.18
  Image view = View();
  EXPECT_TRUE(Same(PickMaskNow(then, &view, {far, barely}, view), then));
  EXPECT_TRUE(Same(PickMaskNow(then, &view, {}, view), then));
}

// ---- ContentPutSince ----

TEST(ContentPutSince, IsTheChangedBlobOfAnObjectsSize) {
  Mask region = Box(30, 100, 30, 30);
  Mask put = Box(40, 110, 10, 10);
  std::optional<Mask> found = ContentPutSince(region, View(), View(put));
  ASSERT_TRUE(found);
  EXPECT_TRUE(Same(*found, put));
}

TEST(ContentPutSince, IgnoresSpeckleChangesOfMostOfTheBaseAndOtherSizes) {
  Mask region = Box(30, 100, 30, 30);  // 900 pixels
  // 49 pixels: less than kMinObjectPixels
  EXPECT_FALSE(ContentPutSince(region, View(), View(Box(40, 110, 7, 7))));
  // 625 pixels: at least kSmallerFraction of the base, the base itself changed
  EXPECT_FALSE(ContentPutSince(region, View(), View(Box(32, 102, 25, 25))));
  // a change outside the region is not in the base
  EXPECT_FALSE(ContentPutSince(region, View(), View(Box(80, 10, 12, 12))));
  // views of another size cannot be compared
  Image big(world::kImageHeight * 2, world::kImageWidth * 2, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_FALSE(ContentPutSince(region, View(), big));
}

TEST(ContentPutSince, ScalesTheSmallestObjectWithTheImage) {
  // 64 pixels make an object at 128 x 256, not at twice that size (its 240 pixels threshold)
  Mask region = Box(30, 100, 30, 30);
  Mask put = Box(40, 110, 8, 8);
  EXPECT_TRUE(ContentPutSince(region, View(), View(put)));
  cv::Mat r2, p2, before2, after2;
  cv::resize(region, r2, {}, 2, 2, cv::INTER_NEAREST);
  cv::resize(View(), before2, {}, 2, 2, cv::INTER_NEAREST);
  cv::resize(View(Box(40, 110, 4, 16)), after2, {}, 2, 2, cv::INTER_NEAREST);  // 256 px: enough
  EXPECT_TRUE(ContentPutSince(r2, before2, after2));
  cv::resize(View(Box(40, 110, 4, 14)), after2, {}, 2, 2, cv::INTER_NEAREST);  // 224 px: not
  EXPECT_FALSE(ContentPutSince(r2, before2, after2));
}

// ---- FreeSpot ----

TEST(FreeSpot, StaysClearOfObjectsAndOfThePlacesToKeepClear) {
  Mask object = Box(60, 120, 10, 10);
  Mask left = Box(0, 0, 128, 100);  // an object over the left part of the table
  std::array<double, 2> target = Table({64, 190});
  std::array<double, 2> spot = FreeSpot(object, {object, left}, {target}, Camera());
  world::PixelPoint p = Camera().WorldToPixel(spot[0], spot[1]);
  double radius = 5 * std::sqrt(2.0);
  EXPECT_GE(p.col, 100 + radius);
  EXPECT_GE(std::hypot(spot[0] - target[0], spot[1] - target[1]), kTargetClearance);
}

TEST(FreeSpot, TheObjectItselfIsNoObstacle) {
  // the table is full but for a window of 48 x 56 pixels, where the object stands in the middle
  std::vector<Mask> now = {Box(0, 0, 128, 100), Box(0, 156, 128, 100), Box(0, 100, 40, 56),
                           Box(88, 100, 40, 56)};
  Mask object = Box(60, 124, 8, 8);
  now.push_back(object);
  std::array<double, 2> spot = FreeSpot(object, now, {}, Camera());
  world::PixelPoint p = Camera().WorldToPixel(spot[0], spot[1]);
  // the middle of the window, where the object stands: were it in its own way, the spot would
  // be at least its room (a radius of 7.7 pixels) beyond its box, 11.7 pixels from its centre
  EXPECT_LT(std::hypot(p.row - 64, p.col - 128), 8) << p.row << ", " << p.col;
}

TEST(FreeSpot, AFullTableIsARuntimeError) {
  Mask object = Box(60, 120, 10, 10);
  Mask full = Empty();
  full.setTo(255);
  try {
    FreeSpot(object, {object, full}, {}, Camera());
    FAIL() << "no error";
  } catch (const script::HostError& e) {
    EXPECT_EQ(e.type(), "RuntimeError");
    EXPECT_NE(std::string(e.what()).find("no free table space"), std::string::npos);
  }
}

// ---- ResolvePickPlace ----

TEST(ResolvePickPlace, HoldsARingOnItsBandAndPutsItsCentreOnTheTarget) {
  Mask ring = Empty();
  cv::circle(ring, {128, 64}, 12, 255, 4);
  std::array<double, 2> target = {0.45, -0.1};
  world::Action a = ResolvePickPlace(ring, ring, target, 0, kWide, Camera());
  PixelXY grasp = GraspPixel(ring);
  EXPECT_NE(ring.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  std::array<double, 2> g = Table(grasp), c = Table(MaskCentre(ring));
  EXPECT_DOUBLE_EQ(a.pose0_position[0], g[0]);
  EXPECT_DOUBLE_EQ(a.pose0_position[1], g[1]);
  // the cup lets go where the grasp point lies when the centre is on the target
  EXPECT_NEAR(a.pose1_position[0] - target[0], g[0] - c[0], 1e-12);
  EXPECT_NEAR(a.pose1_position[1] - target[1], g[1] - c[1], 1e-12);
}

// the grasp scores each pixel by its distance to the nearest pixel off the mask (beyond the image
// edge counting as off), less a pull to the centroid; checked against that score counted pixel by
// pixel over the whole image, for an L-shape in the open and one cut by the image's corner
PixelXY BruteForceGrasp(const Mask& mask) {
  PixelXY centre = MaskCentre(mask);
  auto off = [&](int r, int c) {
    return r < 0 || c < 0 || r >= mask.rows || c >= mask.cols || mask.at<uint8_t>(r, c) == 0;
  };
  double best = -1e9;
  PixelXY at = centre;
  for (int r = 0; r < mask.rows; ++r) {
    for (int c = 0; c < mask.cols; ++c) {
      if (off(r, c)) continue;
      double nearest = 1e9;
      for (int rr = -1; rr <= mask.rows; ++rr) {
        for (int cc = -1; cc <= mask.cols; ++cc) {
          if (off(rr, cc)) nearest = std::min(nearest, std::hypot(rr - r, cc - c));
        }
      }
      double score = nearest - 0.25 * std::hypot(r + 0.5 - centre.row, c + 0.5 - centre.col);
      if (score > best + 1e-5) {
        best = score;
        at = {r + 0.5, c + 0.5};
      }
    }
  }
  return at;
}

TEST(GraspPixel, IsTheDeepestPixelNearTheCentreCountedOverTheWholeImage) {
  Mask open = Box(30, 60, 24, 8) | Box(46, 60, 8, 30);
  Mask cornered = Box(0, 0, 20, 9) | Box(0, 0, 6, 40);
  for (const Mask& m : {open, cornered}) {
    PixelXY fast = GraspPixel(m), slow = BruteForceGrasp(m);
    EXPECT_DOUBLE_EQ(fast.row, slow.row);
    EXPECT_DOUBLE_EQ(fast.col, slow.col);
  }
}

// a pick that held nothing: the next comes down on the mask more than the radius away from it;
// a mask lying wholly in the disc gets its pixel farthest from the miss; a miss elsewhere changes
// nothing
TEST(GraspPixel, LeavesTheDiscRoundAMissForTheNextDeepestPixel) {
  Mask ell = Box(30, 60, 24, 10) | Box(46, 60, 8, 40);
  PixelXY first = GraspPixel(ell);
  PixelXY again = GraspPixel(ell, {first}, 6);
  EXPECT_GT(std::hypot(again.row - first.row, again.col - first.col), 6);
  EXPECT_NE(ell.at<uint8_t>(static_cast<int>(again.row), static_cast<int>(again.col)), 0);
  Mask small = Box(70, 100, 4, 4);
  PixelXY far = GraspPixel(small, {{70.5, 100.5}}, 20);
  EXPECT_DOUBLE_EQ(far.row, 73.5);
  EXPECT_DOUBLE_EQ(far.col, 103.5);
  PixelXY unmoved = GraspPixel(ell, {{110, 200}}, 6);
  EXPECT_DOUBLE_EQ(unmoved.row, first.row);
  EXPECT_DOUBLE_EQ(unmoved.col, first.col);
}

// ResolvePickPlace keeps kMissClearance from the table points where picks held nothing
TEST(ResolvePickPlace, ComesDownElsewhereAfterAPickThatHeldNothing) {
  Mask block = Box(40, 100, 30, 30);
  world::Action first = ResolvePickPlace(block, block, {0.45, -0.1}, 0, kWide, Camera());
  world::Action again =
      ResolvePickPlace(block, block, {0.45, -0.1}, 0, kWide, Camera(), {first.pose0_position});
  double moved = std::hypot(again.pose0_position[0] - first.pose0_position[0],
                            again.pose0_position[1] - first.pose0_position[1]);
  EXPECT_GE(moved, kMissClearance);
  EXPECT_LT(moved, kMissClearance + 2 * Camera().metres_per_pixel);
}

// a block whose mask holds a hole where the view shows the table grey (stacked letters whose
// holes line up): the grasp leaves the hole for the block's own pixels; a block without grey, or
// with a grey speckle of its texture, keeps its whole mask
TEST(ResolvePickPlace, HoldsTheObjectWhereTheTableDoesNotShowThrough) {
  Mask block = Box(40, 100, 30, 30), hole = Box(49, 109, 12, 12);
  Image view(world::kImageHeight, world::kImageWidth, CV_8UC3, cv::Scalar(47, 47, 47));
  view.setTo(cv::Scalar(220, 60, 40), block & ~hole);
  PixelXY in_hole = GraspPixel(block);
  ASSERT_NE(hole.at<uint8_t>(static_cast<int>(in_hole.row), static_cast<int>(in_hole.col)), 0);
  Mask material = MaterialSeen(block, view);
  EXPECT_TRUE(Same(material, block & ~hole));
  world::Action a = ResolvePickPlace(block, material, {0.45, -0.1}, 0, kWide, Camera());
  PixelXY grasp = GraspPixel(material);
  EXPECT_EQ(hole.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  EXPECT_NE(block.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  EXPECT_DOUBLE_EQ(a.pose0_position[0], Table(grasp)[0]);
  EXPECT_DOUBLE_EQ(a.pose0_position[1], Table(grasp)[1]);
  // the pick still puts the block's centre (of its whole mask) on the target
  std::array<double, 2> c = Table(MaskCentre(block));
  EXPECT_NEAR(a.pose1_position[0] - 0.45, Table(grasp)[0] - c[0], 1e-12);
  EXPECT_TRUE(Same(MaterialSeen(block, View(block)), block));
  // a dark pixel of the block's texture at its centre is no hole: the grasp stays where it was
  Image textured(world::kImageHeight, world::kImageWidth, CV_8UC3, cv::Scalar(47, 47, 47));
  textured.setTo(cv::Scalar(220, 60, 40), block);
  textured(cv::Rect(114, 54, 2, 2)).setTo(cv::Scalar(47, 47, 47));
  EXPECT_TRUE(Same(MaterialSeen(block, textured), block));
}

TEST(ResolvePickPlace, TurnsTheGraspOffsetWithTheObject) {
  Mask ring = Empty();
  cv::circle(ring, {128, 64}, 12, 255, 4);
  std::array<double, 2> target = {0.45, -0.1};
  double turn = M_PI / 2;
  world::Action a = ResolvePickPlace(ring, ring, target, turn, kWide, Camera());
  std::array<double, 2> g = Table(GraspPixel(ring)), c = Table(MaskCentre(ring));
  // a quarter turn counter-clockwise takes (dx, dy) to (-dy, dx)
  EXPECT_NEAR(a.pose1_position[0] - target[0], -(g[1] - c[1]), 1e-9);
  EXPECT_NEAR(a.pose1_position[1] - target[1], g[0] - c[0], 1e-9);
  EXPECT_EQ(a.pose1_rotation, world::Action::Simple({0, 0}, 0, {0, 0}, turn).pose1_rotation);
}

// a tall letter seen from above: its mask holds its bowl, where the table shows in the shade of
// its walls (the shadow grey, 41, against the lit table's 50); the grasp goes to the strokes
TEST(ResolvePickPlace, HoldsAnObjectOnItsMaterialNotWhereTheTableShowsThroughIt) {
  Image view(world::kImageHeight, world::kImageWidth, CV_8UC3, cv::Scalar(50, 50, 50));
  view(cv::Rect(0, 0, 40, 10)).setTo(cv::Scalar(41, 41, 41));  // a shadow on the table
  Mask object = Box(50, 110, 30, 30);
  Mask bowl = Box(54, 114, 18, 22);
  view.setTo(cv::Scalar(200, 120, 170), object);
  view.setTo(cv::Scalar(41, 41, 41), bowl);
  Mask material = MaterialSeen(object, view);
  EXPECT_EQ(cv::countNonZero(material), cv::countNonZero(object) - cv::countNonZero(bowl));
  world::Action a = ResolvePickPlace(object, material, {0.45, -0.1}, 0, kWide, Camera());
  world::PixelPoint grasp = Camera().WorldToPixel(a.pose0_position[0], a.pose0_position[1]);
  EXPECT_EQ(bowl.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  EXPECT_NE(object.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  // with the mask as its material the deepest point is in the bowl, where the cup holds nothing
  world::Action blind = ResolvePickPlace(object, object, {0.45, -0.1}, 0, kWide, Camera());
  grasp = Camera().WorldToPixel(blind.pose0_position[0], blind.pose0_position[1]);
  EXPECT_NE(bowl.at<uint8_t>(static_cast<int>(grasp.row), static_cast<int>(grasp.col)), 0);
  // an object mostly of the table's own grey keeps its whole mask
  Image grey(world::kImageHeight, world::kImageWidth, CV_8UC3, cv::Scalar(50, 50, 50));
  EXPECT_EQ(cv::countNonZero(MaterialSeen(object, grey)), cv::countNonZero(object));
}

TEST(ResolvePickPlace, ClampsBothPosesToTheBounds) {
  Mask object = Box(60, 120, 10, 10);
  std::array<double, 2> c = Table(MaskCentre(object));
  ActionObject::Bounds tight{c[0] + 0.01, c[0] + 0.2, c[1] - 0.2, c[1] + 0.2};
  world::Action a = ResolvePickPlace(object, object, {5, -5}, 0, tight, Camera());
  EXPECT_DOUBLE_EQ(a.pose0_position[0], tight.x_min);
  EXPECT_DOUBLE_EQ(a.pose1_position[0], tight.x_max);
  EXPECT_DOUBLE_EQ(a.pose1_position[1], tight.y_min);
}

// ---- ResolvePush ----

// where the blade comes down and where it stops, along the push (the world's rule)
struct Blade {
  std::array<double, 2> down, stop;
};
Blade BladeOf(const world::Action& a, std::array<double, 2> dir) {
  return {{a.pose0_position[0] - dir[0] * world::kPushLead,
           a.pose0_position[1] - dir[1] * world::kPushLead},
          {a.pose1_position[0] - dir[0] * world::kPushShort,
           a.pose1_position[1] - dir[1] * world::kPushShort}};
}

TEST(ResolvePush, ComesDownBehindTheObjectAndStopsWithItsCentreOnThePlace) {
  Mask block = Box(60, 100, 10, 10);
  std::array<double, 2> c = Table(MaskCentre(block));
  std::array<double, 2> place = {c[0], c[1] + 0.15};
  world::Action a = ResolvePush(block, place, kWide, Camera());
  // the push runs along +y; the block reaches half its width from its centre
  double reach = 5 * Camera().metres_per_pixel;
  double dy = world::kBladeThickness / 2 + reach;
  Blade blade = BladeOf(a, {0, 1});
  EXPECT_NEAR(blade.down[0], c[0], 1e-9);
  EXPECT_NEAR(blade.down[1], c[1] - dy - kBladeGap, 1e-6);
  EXPECT_NEAR(blade.stop[0], place[0], 1e-9);
  EXPECT_NEAR(blade.stop[1] + dy, place[1], 1e-6);
}

TEST(ResolvePush, ReachesAsFarAsTheObjectAlongAnyDirection) {
  // a long bar pushed along its length reaches farther behind than across it
  Mask bar = Box(60, 100, 4, 30);
  std::array<double, 2> c = Table(MaskCentre(bar));
  world::Action along = ResolvePush(bar, {c[0], c[1] + 0.1}, kWide, Camera());
  world::Action across = ResolvePush(bar, {c[0] + 0.1, c[1]}, kWide, Camera());
  double behind_along = c[1] - BladeOf(along, {0, 1}).down[1];
  double behind_across = c[0] - BladeOf(across, {1, 0}).down[0];
  double gap = world::kBladeThickness / 2 + kBladeGap;
  EXPECT_NEAR(behind_along, 15 * Camera().metres_per_pixel + gap, 1e-6);
  EXPECT_NEAR(behind_across, 2 * Camera().metres_per_pixel + gap, 1e-6);
}

TEST(ResolvePush, APushOfNoLengthIsAValueError) {
  Mask block = Box(60, 100, 10, 10);
  std::array<double, 2> c = Table(MaskCentre(block));
  try {
    ResolvePush(block, {c[0] + kMinPush / 2, c[1]}, kWide, Camera());
    FAIL() << "no error";
  } catch (const script::HostError& e) {
    EXPECT_EQ(e.type(), "ValueError");
    EXPECT_NE(std::string(e.what()).find("nothing to push"), std::string::npos);
  }
  EXPECT_NO_THROW(ResolvePush(block, {c[0] + kMinPush * 2, c[1]}, kWide, Camera()));
}

TEST(ResolvePush, ClampsBothPosesToTheBounds) {
  Mask block = Box(60, 100, 10, 10);
  std::array<double, 2> c = Table(MaskCentre(block));
  ActionObject::Bounds b{c[0] - 0.3, c[0] + 0.3, c[1] - 0.001, c[1] + 0.1};
  world::Action a = ResolvePush(block, {c[0], c[1] + 0.5}, b, Camera());
  EXPECT_DOUBLE_EQ(a.pose0_position[1], b.y_min);
  EXPECT_DOUBLE_EQ(a.pose1_position[1], b.y_max);
}

// ---- PlanPushWay ----

const ActionObject::Bounds kWorkspace{0.25, 0.75, -0.5, 0.5};

// the table area a box of pixels covers (its pixels' corners), [[x0, x1], [y0, y1]]
std::array<std::array<double, 2>, 2> Area(int row, int col, int h, int w) {
  std::array<double, 2> a =
      Camera().TablePoint({static_cast<double>(row), static_cast<double>(col)});
  std::array<double, 2> b =
      Camera().TablePoint({static_cast<double>(row + h), static_cast<double>(col + w)});
  return {{{a[0], b[0]}, {a[1], b[1]}}};
}

double AreaDistance(std::array<double, 2> p, const std::array<std::array<double, 2>, 2>& area) {
  double dx = std::max({area[0][0] - p[0], 0.0, p[0] - area[0][1]});
  double dy = std::max({area[1][0] - p[1], 0.0, p[1] - area[1][1]});
  return std::hypot(dx, dy);
}

// the nearest the centre comes to `area` along the pushes from `start` through `way`
double NearestOnTheWay(std::array<double, 2> start, const std::vector<std::array<double, 2>>& way,
                       const std::array<std::array<double, 2>, 2>& area) {
  double nearest = 1e9;
  for (const auto& to : way) {
    for (int k = 0; k <= 200; ++k) {
      std::array<double, 2> p = {start[0] + (to[0] - start[0]) * k / 200,
                                 start[1] + (to[1] - start[1]) * k / 200};
      nearest = std::min(nearest, AreaDistance(p, area));
    }
    start = to;
  }
  return nearest;
}

// a block of 8 x 8 pixels below a line 10 pixels wide and 60 long, and a place beyond the line:
// the straight push would cross it
const Mask kBlock = Box(100, 124, 8, 8);
const Mask kLine = Box(60, 98, 10, 60);
const std::array<double, 2> kBeyond = Table({30, 128});
// the block reaches its half-diagonal from its centre
const double kReach = 4 * std::sqrt(2.0) * Camera().metres_per_pixel;

TEST(PlanPushWay, GoesRoundALinesMaskWithTheClearanceAndEndsOnThePlace) {
  std::array<double, 2> start = Table(MaskCentre(kBlock));
  std::vector<std::array<double, 2>> way =
      PlanPushWay(kBlock, kBeyond, kLine, Empty(), kWorkspace, Camera());
  ASSERT_GE(way.size(), 2u);
  ASSERT_LE(way.size(), static_cast<size_t>(kMaxStrokes));
  EXPECT_DOUBLE_EQ(way.back()[0], kBeyond[0]);
  EXPECT_DOUBLE_EQ(way.back()[1], kBeyond[1]);
  // the object's centre keeps its reach and the clearance from the line (less a pixel for where
  // in its pixels the mask's edge lies)
  EXPECT_GE(NearestOnTheWay(start, way, Area(60, 98, 10, 60)),
            kReach + kLineClearance - Camera().metres_per_pixel);
  // with nothing in the way, one straight push
  EXPECT_EQ(PlanPushWay(kBlock, kBeyond, Empty(), Empty(), kWorkspace, Camera()).size(), 1u);
}

TEST(PlanPushWay, KeepsTheObjectAndTheBladeOffAnObjectToAvoid) {
  // an object to avoid stands on the straight way to the place
  Mask other = Box(70, 124, 8, 8);
  std::array<double, 2> start = Table(MaskCentre(kBlock));
  std::vector<std::array<double, 2>> way =
      PlanPushWay(kBlock, kBeyond, Empty(), other, kWorkspace, Camera());
  ASSERT_GE(way.size(), 2u);
  // the blade, wider than the block, passes it by at least half its width and the clearance
  EXPECT_GE(NearestOnTheWay(start, way, Area(70, 124, 8, 8)),
            world::kBladeWidth / 2 + kAvoidClearance - Camera().metres_per_pixel);
  // round the line and past the object together
  way = PlanPushWay(kBlock, kBeyond, kLine, other, kWorkspace, Camera());
  EXPECT_GE(NearestOnTheWay(start, way, Area(60, 98, 10, 60)),
            kReach + kLineClearance - Camera().metres_per_pixel);
  EXPECT_GE(NearestOnTheWay(start, way, Area(70, 124, 8, 8)),
            world::kBladeWidth / 2 + kAvoidClearance - Camera().metres_per_pixel);
}

// the error a plan throws, "Type: message"
std::string PlanError(const Mask& line, const Mask& avoid, std::array<double, 2> place) {
  try {
    PlanPushWay(kBlock, place, line, avoid, kWorkspace, Camera());
  } catch (const script::HostError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PlanPushWay, RefusesAPlaceTooNearTheLineOrAnObjectToAvoid) {
  // the place is on the line
  std::string e = PlanError(kLine, Empty(), Table({65, 128}));
  EXPECT_EQ(e.rfind("ValueError: PlanPush() place (", 0), 0u) << e;
  EXPECT_NE(e.find("is 0.0 cm from the line's mask; the object reaches 2.1 cm from its centre and "
                   "keeps 1.2 cm from it"),
            std::string::npos)
      << e;
  e = PlanError(Empty(), Box(28, 124, 8, 8), kBeyond);
  EXPECT_NE(e.find("ValueError: PlanPush() place (0.367, 0.000) is 0.0 cm from an object to avoid; "
                   "the object reaches 2.1 cm from its centre and keeps 0.4 cm from them"),
            std::string::npos)
      << e;
}

TEST(PlanPushWay, SaysSoWhenNoWayExists) {
  // a line right across the table between the block and the place
  std::string e = PlanError(Box(60, 0, 10, 256), Empty(), kBeyond);
  EXPECT_EQ(e.rfind("RuntimeError: PlanPush() found no way from (0.656, 0.000) to (0.367, 0.000) "
                    "that keeps the object 1.2 cm from the line's mask",
                    0),
            0u)
      << e;
  // a place where the object already is
  e = PlanError(Empty(), Empty(), Table(MaskCentre(kBlock)));
  EXPECT_NE(e.find("ValueError: PlanPush() place is where the object already is"),
            std::string::npos)
      << e;
}

TEST(MaskMovedTo, PutsTheMasksCentreOnThePoint) {
  std::array<double, 2> to = Table({40.5, 60.5});
  Mask moved = MaskMovedTo(kBlock, to, Camera());
  EXPECT_EQ(cv::countNonZero(moved), cv::countNonZero(kBlock));
  std::array<double, 2> c = Table(MaskCentre(moved));
  EXPECT_NEAR(c[0], to[0], Camera().metres_per_pixel);
  EXPECT_NEAR(c[1], to[1], Camera().metres_per_pixel);
}

}  // namespace
}  // namespace i2a::api
