// The classic segmenter and features retriever on scenes rendered by the world: the hard cases
// one by one (an object inside a bowl, a container, a pan; objects that touch; patterned
// objects; outlines; a letter; the image border), point prompts, and the perceive report with
// its pictures of failures.
#include "i2a/bench/perceive.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/core/error.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"
#include "i2a/tasks/sampling.h"
#include "i2a/world/camera.h"
#include "i2a/world/world.h"

namespace i2a::bench {
namespace {

using perception::Frame;

struct Placed {
  std::string kind, texture;
  double x, y, yaw = 0;
  std::string on = {};  // the kind of base it rests in, "" for the table
};

// the scene rendered from the top, with its ground truth (and the depth camera's image when
// `with_depth`)
Frame Render(const std::vector<Placed>& objects, bool with_depth = false) {
  world::SceneSpec scene;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Placed& o = objects[i];
    // on the table where the base has a hole (a frame)
    double z =
        o.on.empty() ? 0 : assets::TopSurfaceHeight(assets::FindKind(o.on), 1, 0, 0).value_or(0);
    scene.objects.push_back(tasks::MakeObject("object" + std::to_string(i), o.kind, o.texture,
                                              {o.x, o.y, z}, o.yaw, true));
  }
  world::World w(scene);
  Frame f{.rgb = w.Observe().top.rgb, .truth = w.Observe().top.segmentation, .labels = {""}};
  for (const world::ObjectSpec& o : scene.objects) f.labels.push_back(tasks::Describe(o));
  if (with_depth) f.depth = w.ObserveTopDepth();
  return f;
}

// the best IoU of any mask with each ground-truth object, in id order
std::vector<double> BestIoUs(const Frame& f, const std::vector<Mask>& masks) {
  std::vector<double> best;
  for (const Mask& t : perception::TruthMasks(f)) {
    double b = 0;
    for (const Mask& m : masks) b = std::max(b, MaskIoU(t, m));
    best.push_back(b);
  }
  return best;
}

// the classic segmenter finds exactly one mask per object, each close to the truth
void ExpectObjects(const std::vector<Placed>& objects, double min_iou = 0.85,
                   bool with_depth = false) {
  Frame f = Render(objects, with_depth);
  std::vector<Mask> masks = perception::MakeSegmenter("classic")->Segment(f, {});
  EXPECT_EQ(masks.size(), objects.size());
  std::vector<double> best = BestIoUs(f, masks);
  ASSERT_EQ(best.size(), objects.size());
  for (size_t i = 0; i < best.size(); ++i) {
    EXPECT_GE(best[i], min_iou) << f.labels[i + 1];
  }
}

TEST(ClassicSegmenter, ObjectInsideABowl) {
  ExpectObjects(
      {{"bowl", "cyan", 0.5, 0.0}, {"heart", "red and yellow stripe", 0.5, 0.0, 0.5, "bowl"}});
}

TEST(ClassicSegmenter, ObjectInsideAContainer) {
  ExpectObjects(
      {{"container", "purple", 0.5, 0.0}, {"letter A", "red", 0.5, 0.0, 1.0, "container"}});
}

TEST(ClassicSegmenter, ObjectAgainstAContainersShadowedWall) {
  // pushed towards the top-left wall, whose own shadow darkens the floor above and left of it
  ExpectObjects({{"container", "yellow and blue stripe", 0.5, 0.0},
                 {"block", "red", 0.46, -0.04, 0, "container"}});
}

TEST(ClassicSegmenter, EpisodesWithTheDraggedObjectInsideAContainer) {
  // task 17 scenes where the object inside once merged into its container: a ring on a paisley
  // print, a striped L-block and a wooden one against a wall, an olive block on a rainbow
  // container (olive is a shade of its yellow band)
  auto segmenter = perception::MakeSegmenter("classic");
  auto retriever = perception::MakeRetriever("oracle");
  PerceiveOptions o;
  for (auto [level, seed] :
       {std::pair{"L1", 2}, std::pair{"L2", 10}, std::pair{"L2", 35}, std::pair{"L2", 93}}) {
    PerceiveEpisode e =
        EvaluateEpisode(o, *segmenter, *retriever, "pick_in_order_then_restore", level, seed);
    EXPECT_EQ(e.counts.matched, e.counts.objects) << level << " seed " << seed;
    EXPECT_GE(e.counts.iou_sum / e.counts.objects, 0.9) << level << " seed " << seed;
  }
}

TEST(ClassicSegmenter, EpisodesWithALetterLeaningOnItsBasesWallWithoutAStep) {
  // task 17 scenes where the letter leans on a square's inner edge or a bowl's wall and meets
  // it at the same height, so that no step parts the two: the base's regular profile (a flat
  // top, a wall the same all round) tells the letter from it
  auto segmenter = perception::MakeSegmenter("classic");
  auto retriever = perception::MakeRetriever("oracle");
  PerceiveOptions o;
  for (int seed : {2929, 3262, 3358}) {
    PerceiveEpisode e =
        EvaluateEpisode(o, *segmenter, *retriever, "pick_in_order_then_restore", "L1", seed);
    EXPECT_EQ(e.counts.matched, e.counts.objects) << "seed " << seed;
    EXPECT_GE(e.counts.iou_sum / e.counts.objects, 0.85) << "seed " << seed;
  }
}

TEST(ClassicSegmenter, HeightTellsAnObjectOfItsBasesOwnLookFromIt) {
  // an object in or on each kind of base, of the base's own texture and of a look-alike one (the
  // same colours, or dots on the same ground), where colours cannot tell them apart; the depth
  // camera can. The ground truth is read here only, to score the masks.
  struct Case {
    std::string base, base_texture, object, object_texture;
    double yaw, dx = 0;  // dx: off the base's centre (over a frame's edge)
  };
  const std::vector<Case> cases = {
      {"bowl", "green and purple polka dot", "letter E", "green", 0.4},
      {"bowl", "granite", "heart", "granite", 1.0},
      {"container", "yellow and purple polka dot", "letter E", "yellow", 0.2},
      {"container", "red swirl", "triangle", "red swirl", 0.0},
      {"pan", "blue", "star", "blue", 0.3},
      {"pan", "polka dot", "letter M", "polka dot", 0.6},
      {"pallet", "wooden", "block", "wooden", 0.5},
      {"pallet", "red", "letter V", "red and purple stripe", 0.1},
      {"frame", "tiger", "heart", "tiger", 0.0, 0.06},
      {"frame", "granite", "pentagon", "granite", 0.7, 0.06},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.object_texture + " " + c.object + " in a " + c.base_texture + " " + c.base);
    ExpectObjects(
        {{c.base, c.base_texture, 0.5, 0.0}, {c.object, c.object_texture, 0.5, 0.0, c.yaw, c.base}},
        0.85, true);
  }
}

TEST(ClassicSegmenter, HeightTellsAnObjectInASquaresHoleFromTheSquare) {
  // a letter lying in a square's hole against its inner edge borders the table the square
  // encloses along most of its outline and the square along a few pixels only; it stands above
  // both. The ground truth is read here only, to score the masks.
  struct Case {
    std::string base_texture, object, object_texture;
    double yaw, dx, dy;
  };
  const std::vector<Case> cases = {
      {"yellow and purple stripe", "letter T", "red and blue stripe", 0.3, 0.02, 0.0},
      {"green and purple polka dot", "letter M", "granite", 0.5, -0.02, 0.01},
      {"red and blue stripe", "letter E", "red and blue stripe", 2.0, 0.0, 0.025},
      {"tiger", "letter V", "tiger", 1.2, 0.025, -0.015},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.object_texture + " " + c.object + " in a " + c.base_texture + " square");
    ExpectObjects({{"square", c.base_texture, 0.5, 0.0},
                   {c.object, c.object_texture, 0.5 + c.dy, c.dx, c.yaw, "square"}},
                  0.85, true);
  }
}

TEST(ClassicSegmenter, HeightLeavesObjectsOnTheTableAndEmptyBasesWhole) {
  // nothing stands on an empty bowl, container, pan, pallet, square or frame: each base is one
  // mask, and objects side by side on the table keep their own masks
  ExpectObjects({{"bowl", "cyan", 0.4, -0.25},
                 {"container", "purple", 0.4, 0.25},
                 {"pallet", "wooden", 0.65, -0.25},
                 {"pan", "red swirl", 0.62, 0.2}},
                0.85, true);
  ExpectObjects({{"square", "tiger", 0.4, -0.2},
                 {"frame", "granite", 0.4, 0.2},
                 {"bowl", "rainbow", 0.65, 0.0, 0.7}},
                0.85, true);
  ExpectObjects({{"block", "red", 0.5, -0.2}, {"block", "blue", 0.5, -0.13}}, 0.85, true);
}

TEST(ClassicSegmenter, ObjectInsideAPan) {
  ExpectObjects(
      {{"pan", "green and purple polka dot", 0.5, 0.0}, {"star", "yellow", 0.5, 0.0, 0.3, "pan"}});
}

TEST(ClassicSegmenter, BaseMaskHoldsTheBasesOwnPixels) {
  Frame f =
      Render({{"container", "blue", 0.5, 0.0}, {"block", "yellow", 0.5, 0.0, 0, "container"}});
  std::vector<Mask> masks = perception::MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 2u);
  // largest first: the container, without the block on its floor
  EXPECT_EQ(perception::MajorityTruth(f, masks[0]), 1);
  EXPECT_EQ(cv::countNonZero(masks[0] & masks[1]), 0);
  EXPECT_GE(MaskIoU(masks[0], f.truth == 1), 0.9);
}

TEST(ClassicSegmenter, TouchingObjectsOfUnlikeColours) {
  // two blocks side by side (0.07 m apart: their faces meet), a heart against a disc
  ExpectObjects({{"block", "red", 0.5, -0.2},
                 {"block", "blue", 0.5, -0.13},
                 {"heart", "green", 0.4, 0.1, 0.3},
                 {"round", "yellow", 0.475, 0.17}});
}

TEST(ClassicSegmenter, PatternedObjectsAreOneMaskEach) {
  ExpectObjects({{"block", "red and yellow stripe", 0.4, -0.3, 0.4},
                 {"heart", "green and purple polka dot", 0.6, -0.1, 1.1},
                 {"round", "rainbow", 0.4, 0.15},
                 {"flower", "tiger", 0.6, 0.3, 0.2}});
}

TEST(ClassicSegmenter, OutlinesAreOneMaskWithTableInside) {
  Frame f =
      Render({{"frame", "red and blue stripe", 0.5, -0.25, 0.2}, {"square", "wooden", 0.5, 0.25}});
  std::vector<Mask> masks = perception::MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 2u);
  for (double iou : BestIoUs(f, masks)) EXPECT_GE(iou, 0.9);
  for (const Mask& m : masks) {
    // the centre of each outline is table
    cv::Moments mo = cv::moments(m, true);
    EXPECT_EQ(m.at<uint8_t>(static_cast<int>(mo.m01 / mo.m00), static_cast<int>(mo.m10 / mo.m00)),
              0);
  }
}

TEST(ClassicSegmenter, LetterIsOneMaskWithItsStrokes) {
  ExpectObjects(
      {{"letter M", "yellow and blue stripe", 0.5, -0.1, 0.7}, {"letter R", "red", 0.5, 0.2, 2.0}});
}

TEST(ClassicSegmenter, ObjectAtTheImageBorder) {
  // half a block's width from the workspace's near edge: its top face reaches row 0
  ExpectObjects({{"block", "green", 0.26, 0.0, 0.3}, {"triangle", "red", 0.6, 0.47}}, 0.9);
}

TEST(ClassicSegmenter, PromptAssetOnBlack) {
  world::SceneSpec asset = tasks::ObjectAssetScene(
      tasks::MakeObject("dragged_obj", "letter G", "polka dot", {0.5, 0, 0}, 0, true));
  world::World w(asset);
  Frame f{.rgb = w.Observe().top.rgb, .truth = w.Observe().top.segmentation};
  std::vector<Mask> masks = perception::MakeSegmenter("classic")->Segment(f, {});
  ASSERT_EQ(masks.size(), 1u);
  EXPECT_GE(MaskIoU(masks[0], f.truth == 1), 0.9);
}

TEST(ClassicSegmenter, PointPromptsReturnTheClickedObjectsInClickOrder) {
  Frame f = Render({{"bowl", "olive", 0.5, -0.25},
                    {"cross", "red", 0.5, -0.25, 0, "bowl"},
                    {"pentagon", "blue", 0.4, 0.2}});
  world::CameraModel top = world::TopCamera(1);
  auto pixel = [&](double x, double y) {
    world::PixelPoint p = top.WorldToPixel(x, y);
    return perception::Point{static_cast<int>(p.row), static_cast<int>(p.col)};
  };
  // the pentagon, the cross in the bowl, the bowl's rim, the bare table
  std::vector<perception::Point> clicks = {pixel(0.4, 0.2), pixel(0.5, -0.25),
                                           pixel(0.5, -0.25 + 0.09), pixel(0.7, 0.4)};
  std::vector<Mask> at = perception::MakeSegmenter("classic")->SegmentAt(f, clicks, {});
  ASSERT_EQ(at.size(), 4u);
  EXPECT_EQ(perception::MajorityTruth(f, at[0]), 3);
  EXPECT_EQ(perception::MajorityTruth(f, at[1]), 2);
  EXPECT_EQ(perception::MajorityTruth(f, at[2]), 1);
  EXPECT_EQ(cv::countNonZero(at[3]), 0);
}

TEST(FeaturesRetriever, FindsTheTemplateAndTheDescriptionInAScene) {
  Frame f = Render({{"heart", "red and yellow stripe", 0.4, -0.2, 0.3},
                    {"heart", "red and yellow polka dot", 0.6, 0.0, 2.0},
                    {"letter A", "red and yellow stripe", 0.4, 0.25, 1.0}});
  auto seg = perception::MakeSegmenter("classic");
  auto r = perception::MakeRetriever("features");
  std::vector<perception::Crop> crops = perception::MakeCrops(f, seg->Segment(f, {}));
  ASSERT_EQ(crops.size(), 3u);
  world::World asset(tasks::ObjectAssetScene(
      tasks::MakeObject("q", "heart", "red and yellow stripe", {0.5, 0, 0}, 0, true)));
  Frame a{.rgb = asset.Observe().top.rgb};
  perception::Crop query = perception::MakeCrops(a, seg->Segment(a, {}))[0];
  int i = perception::Retrieve(*r, crops, perception::Query::Image(query));
  EXPECT_EQ(crops[i].truth_id, 1);
  int j = perception::Retrieve(*r, crops,
                               perception::Query::Text("the red and yellow polka dot heart"));
  EXPECT_EQ(crops[j].truth_id, 2);
  int k = perception::Retrieve(*r, crops, perception::Query::Text("the striped letter A"));
  EXPECT_EQ(crops[k].truth_id, 3);
}

PerceiveOptions Small(int jobs) {
  PerceiveOptions o;
  o.tasks = {"visual_manipulation", "rearrange"};
  o.levels = {"L1"};
  o.seeds = {0, 1};
  o.jobs = jobs;
  return o;
}

TEST(Perceive, ReportsEveryRateAndTheSameForAnyJobs) {
  Json one = RunPerceive(Small(1));
  Json two = RunPerceive(Small(2));
  for (const char* key : {"segmentation", "retrieval", "per_task", "timings_ms"}) {
    EXPECT_TRUE(one.contains(key)) << key;
  }
  EXPECT_EQ(one["segmentation"], two["segmentation"]);
  EXPECT_EQ(one["retrieval"], two["retrieval"]);
  EXPECT_EQ(one["per_task"], two["per_task"]);
  const Json& seg = one["segmentation"];
  EXPECT_GE(seg["recall"].get<double>(), 90);
  EXPECT_LE(seg["recall"].get<double>(), 100);
  EXPECT_GE(seg["mean_iou"].get<double>(), 0.9);
  EXPECT_LE(seg["mean_iou"].get<double>(), 1);
  // visual_manipulation has object placeholders only, rearrange a scene only
  const Json& vm = one["per_task"]["visual_manipulation"]["L1"]["retrieval"];
  EXPECT_TRUE(vm["scene_match"].is_null());
  EXPECT_EQ(vm["image_queries"], 4);
  const Json& ra = one["per_task"]["rearrange"]["L1"]["retrieval"];
  EXPECT_TRUE(ra["text_top1"].is_null());
  EXPECT_GT(ra["scene_objects"].get<int>(), 0);
}

TEST(Perceive, OracleBackendsAreExact) {
  PerceiveOptions o = Small(1);
  o.segmenter = "oracle";
  o.retriever = "oracle";
  Json r = RunPerceive(o);
  EXPECT_EQ(r["segmentation"]["recall"], 100.0);
  EXPECT_EQ(r["segmentation"]["precision"], 100.0);
  EXPECT_EQ(r["segmentation"]["mean_iou"], 1.0);
  EXPECT_EQ(r["retrieval"]["image_top1"], 100.0);
  EXPECT_EQ(r["retrieval"]["scene_match"], 100.0);
}

TEST(Perceive, AfterActionsScoresTheViewsOfTheOraclesRun) {
  PerceiveOptions o = Small(1);
  o.segmenter = "oracle";
  o.retriever = "oracle";
  Json first = RunPerceive(o);
  o.after_actions = true;
  Json all = RunPerceive(o);
  // every action adds a view of the same objects; retrieval is scored on the first view only
  EXPECT_GT(all["segmentation"]["objects"].get<int>(), first["segmentation"]["objects"].get<int>());
  EXPECT_EQ(all["segmentation"]["recall"], 100.0);
  EXPECT_EQ(all["retrieval"], first["retrieval"]);
  EXPECT_EQ(all["settings"]["after_actions"], true);
}

// a segmenter that finds nothing, so that every object is missed
class BlindSegmenter : public perception::Segmenter {
 public:
  std::string name() const override { return "blind"; }
  std::vector<Mask> Segment(const Frame&, const perception::SegmentOptions&) const override {
    return {};
  }
};

TEST(Perceive, PicturesShowEachViewWithAFailure) {
  std::string dir = testing::TempDir() + "/perceive_pictures";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  PerceiveOptions o = Small(1);
  o.pictures_dir = dir;
  o.after_actions = true;
  BlindSegmenter blind;
  auto retriever = perception::MakeRetriever("oracle");
  PerceiveEpisode e = EvaluateEpisode(o, blind, *retriever, "visual_manipulation", "L1", 0);
  EXPECT_EQ(e.counts.matched, 0);
  ASSERT_FALSE(e.failures.empty());
  EXPECT_NE(e.failures[0].find("segmentation: missed"), std::string::npos) << e.failures[0];
  // the first view and the view after the oracle's one action, each: view | truth | masks
  for (const char* name :
       {"visual_manipulation_L1_0.png", "visual_manipulation_L1_0_action1.png"}) {
    Image picture = ReadImage(dir + "/" + name);
    EXPECT_EQ(picture.rows, 3 * 128) << name;
    EXPECT_EQ(picture.cols, 3 * 3 * 256 + 2 * 4) << name;
  }
}

TEST(Perceive, RejectsBadOptions) {
  PerceiveOptions o = Small(1);
  o.segmenter = "watershed";
  EXPECT_THROW(RunPerceive(o), InputError);
  o = Small(0);
  EXPECT_THROW(RunPerceive(o), InputError);
  o = Small(1);
  o.seeds.clear();
  EXPECT_THROW(RunPerceive(o), InputError);
  o = Small(1);
  o.pictures_dir = testing::TempDir() + "/no_such_folder/pictures";
  EXPECT_THROW(RunPerceive(o), InputError);
}

}  // namespace
}  // namespace i2a::bench
