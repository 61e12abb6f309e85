#include "i2a/world/world.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <thread>

#include "i2a/core/error.h"

namespace i2a::world {
namespace {

ObjectSpec Box(const std::string& name, double x, double y, double yaw = 0,
               const std::string& texture = "red", double side = 0.07) {
  return {.name = name,
          .kind = "block",
          .shape = assets::MakeBox({side, side, side}),
          .texture = texture,
          .position = {x, y, 0},
          .yaw = yaw};
}

ObjectSpec Container(double x, double y) {
  return {.name = "container",
          .kind = "container",
          .shape = assets::MakeContainer({0.16, 0.16, 0.05}, 0.004),
          .texture = "blue",
          .position = {x, y, 0},
          .fixed = true};
}

SceneSpec Scene(std::vector<ObjectSpec> objects) {
  SceneSpec s;
  s.objects = std::move(objects);
  return s;
}

double DistXY(const Vec3& a, double x, double y) { return std::hypot(a.x - x, a.y - y); }

SceneSpec SpatulaScene(std::vector<ObjectSpec> objects) {
  SceneSpec s = Scene(std::move(objects));
  s.end_effector = EndEffector::kSpatula;
  return s;
}

// two 3 cm blocks in a row along -x and one off to the side; the push goes along -x
SceneSpec BlocksInARow() {
  return SpatulaScene({Box("pushed", 0.62, 0, 0, "red", 0.03),
                       Box("ahead", 0.56, 0.005, 0, "green", 0.03),
                       Box("aside", 0.55, 0.2, 0, "blue", 0.03)});
}

TEST(Push, TheBladeDrivesObjectsByPhysics) {
  World w(BlocksInARow());
  ActionResult r = w.Execute(Action::Simple({0.62, 0}, 0, {0.42, 0}, 0));
  EXPECT_EQ(r.tool, EndEffector::kSpatula);
  EXPECT_TRUE(r.pushed);
  EXPECT_TRUE(r.settled);
  EXPECT_EQ(r.picked, 0);
  // the blade went down 2 cm behind pose0, near the table, and stopped 5 cm short of pose1
  EXPECT_NEAR(r.pick_point.x, 0.64, 1e-9);
  EXPECT_NEAR(r.pick_point.z, kBladeLow, 1e-9);
  EXPECT_NEAR(r.place_point.x, 0.47, 1e-9);
  Vec3 pushed = w.Object(1).pose.position, ahead = w.Object(2).pose.position;
  // the pushed block ends in front of where the blade stopped, far beyond where it started
  EXPECT_LT(pushed.x, 0.47);
  EXPECT_GT(pushed.x, 0.47 - 0.05);
  // the block ahead was moved by the pushed one and stays ahead of it, on the table
  EXPECT_LT(ahead.x, pushed.x - 0.025);
  EXPECT_LT(ahead.x, 0.50);
  EXPECT_NEAR(ahead.z, 0, 2e-3);
  // the block aside did not move
  EXPECT_LT(DistXY(w.Object(3).pose.position, 0.55, 0.2), 1e-4);
}

TEST(Push, AWatchSeesTheWayNotOnlyTheEnd) {
  World w(BlocksInARow());
  // a strip the pushed block crosses on its way and leaves behind
  bool crossed = false;
  w.set_step_watch([&](const World& world) {
    double x = world.Object(1).pose.position.x;
    crossed = crossed || (x > 0.53 && x < 0.55);
  });
  w.Execute(Action::Simple({0.62, 0}, 0, {0.42, 0}, 0));
  w.set_step_watch({});
  EXPECT_TRUE(crossed);
  EXPECT_LT(w.Object(1).pose.position.x, 0.5);
}

TEST(Push, TheBladeStopsOnWhatItMeetsGoingDown) {
  World w(BlocksInARow());
  // pose0 2 cm in front of the block: the blade comes down onto it
  ActionResult r = w.Execute(Action::Simple({0.60, 0}, 0, {0.40, 0}, 0));
  EXPECT_GT(r.pick_point.z, 0.025);
}

TEST(Push, ANullPushMovesNothingAndSuctionScenesHaveNoBlade) {
  World w(BlocksInARow());
  ActionResult r = w.Execute(Action::Simple({0.62, 0}, 0, {0.62, 0}, 0));
  EXPECT_FALSE(r.pushed);
  EXPECT_LT(DistXY(w.Object(1).pose.position, 0.62, 0), 1e-4);
  // the same action with the suction cup picks the block up instead
  World cup(Scene({Box("a", 0.62, 0, 0, "red", 0.03)}));
  EXPECT_EQ(cup.Execute(Action::Simple({0.62, 0}, 0, {0.42, 0}, 0)).picked, 1);
}

TEST(World, ObjectsRestOnTheTableAfterBuilding) {
  World w(Scene({Box("a", 0.4, -0.2), Box("b", 0.6, 0.3)}));
  for (int id : {1, 2}) {
    ObjectState s = w.Object(id);
    EXPECT_NEAR(s.pose.position.z, 0, 2e-3);
    EXPECT_LT(s.speed, kRestSpeed);
  }
}

TEST(World, PickAtCentreAndPlaceLandsWithinOneCentimetre) {
  World w(Scene({Box("a", 0.4, -0.2), Box("b", 0.6, 0.3, 0, "green")}));
  ActionResult r = w.Execute(Action::Simple({0.4, -0.2}, 0, {0.65, 0.1}, 0));
  EXPECT_EQ(r.picked, 1);
  EXPECT_TRUE(r.settled);
  ObjectState s = w.Object(1);
  EXPECT_LT(DistXY(s.pose.position, 0.65, 0.1), 0.01);
  EXPECT_NEAR(s.pose.position.z, 0, 2e-3);
  // the other box did not move
  EXPECT_LT(DistXY(w.Object(2).pose.position, 0.6, 0.3), 1e-3);
}

// the lowering collides only the held object's pairs for a while: afterwards every pair collides
// again, so a box set on another rests on it and both stay up through more settling
TEST(World, AfterAPlaceEveryPairCollidesAgain) {
  World w(Scene({Box("a", 0.4, -0.2), Box("b", 0.6, 0.3, 0, "green")}));
  ActionResult r = w.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.3}, 0));
  EXPECT_EQ(r.picked, 1);
  for (int i = 0; i < 5; ++i) w.Settle();
  EXPECT_NEAR(w.Object(1).pose.position.z, 0.07, 2e-3);
  EXPECT_NEAR(w.Object(2).pose.position.z, 0, 2e-3);
  EXPECT_LT(DistXY(w.Object(1).pose.position, 0.6, 0.3), 0.01);
}

TEST(World, PickWithYawNinetyTurnsTheObjectNinetyDegrees) {
  // an elongated box, so a turn is a real change of pose
  ObjectSpec bar = Box("bar", 0.5, 0.0, 0.2);
  bar.shape = assets::MakeBox({0.1, 0.04, 0.03});
  World w(Scene({bar}));
  double before = w.Object(1).yaw;
  w.Execute(Action::Simple({0.5, 0.0}, 0, {0.5, 0.0}, DegToRad(90)));
  double turned = RadToDeg(AngleDiff(w.Object(1).yaw, before));
  EXPECT_NEAR(turned, 90, 3);
  EXPECT_LT(DistXY(w.Object(1).pose.position, 0.5, 0.0), 0.01);
}

TEST(World, OffCentrePickKeepsTheGraspOffset) {
  // picking 2 cm off centre and placing at p puts the grasp point, not the centre, at p
  World w(Scene({Box("a", 0.5, 0.0)}));
  w.Execute(Action::Simple({0.52, 0.0}, 0, {0.4, 0.2}, 0));
  EXPECT_LT(DistXY(w.Object(1).pose.position, 0.38, 0.2), 0.01);
}

TEST(World, BoxDroppedIntoContainerRestsInside) {
  World w(Scene({Box("a", 0.35, -0.3, 0, "red", 0.05), Container(0.6, 0.2)}));
  w.Execute(Action::Simple({0.35, -0.3}, 0, {0.6, 0.2}, 0));
  ObjectState s = w.Object(1);
  EXPECT_LT(std::abs(s.pose.position.x - 0.6), 0.08 - 0.004);
  EXPECT_LT(std::abs(s.pose.position.y - 0.2), 0.08 - 0.004);
  // resting on the container's floor, below its rim
  EXPECT_GT(s.pose.position.z, 0.003);
  EXPECT_LT(s.pose.position.z, 0.01);
  EXPECT_LT(s.speed, kRestSpeed);
}

TEST(World, PickOnBareTableAttachesNothing) {
  World w(Scene({Box("a", 0.4, -0.2)}));
  Snapshot before = w.Save();
  ActionResult r = w.Execute(Action::Simple({0.6, 0.3}, 0, {0.4, 0.3}, 0));
  EXPECT_EQ(r.picked, 0);
  EXPECT_EQ(w.Save().qpos, before.qpos);
}

TEST(World, FixedObjectsCannotBePicked) {
  World w(Scene({Container(0.5, 0.0)}));
  // the container wall is under the cup, but bases are fixed
  ActionResult r = w.Execute(Action::Simple({0.5 + 0.078, 0.0}, 0, {0.4, 0.3}, 0));
  EXPECT_EQ(r.picked, 0);
  EXPECT_EQ(w.ObjectBelow(0.5 + 0.078, 0.0), 1);
}

TEST(World, ActionsAreClampedToTheWorkspace) {
  World w(Scene({Box("a", 0.3, 0.45)}));
  w.Execute(Action::Simple({0.3, 0.45}, 0, {2.0, -3.0}, 0));
  ObjectState s = w.Object(1);
  EXPECT_LT(DistXY(s.pose.position, kBounds.x_max, kBounds.y_min), 0.02);
}

TEST(Camera, KnownWorldPointsLandOnTheMappedPixel) {
  for (int scale : {1, 2}) {
    for (auto [x, y] : std::vector<std::pair<double, double>>{
             {0.3, -0.4}, {0.5, 0.0}, {0.7, 0.35}, {0.42, 0.17}}) {
      World w(Scene({Box("a", x, y, 0, "red", 0.02)}), {.scale = scale});
      const View& top = w.Observe().top;
      cv::Moments m = cv::moments(top.segmentation == 1, true);
      ASSERT_GT(m.m00, 0);
      PixelPoint p = w.camera(ViewName::kTop).WorldToPixel(x, y);
      // the centroid of a pixel set sits at pixel centres, which are at +0.5
      EXPECT_NEAR(m.m01 / m.m00 + 0.5, p.row, 1.0) << x << "," << y << " scale " << scale;
      EXPECT_NEAR(m.m10 / m.m00 + 0.5, p.col, 1.0) << x << "," << y << " scale " << scale;
      auto back =
          w.camera(ViewName::kTop).PixelToWorld(static_cast<int>(p.row), static_cast<int>(p.col));
      EXPECT_NEAR(back[0], x, w.camera(ViewName::kTop).metres_per_pixel);
      EXPECT_NEAR(back[1], y, w.camera(ViewName::kTop).metres_per_pixel);
    }
  }
}

// the front camera sees a block's top far edge and its bottom near edge where Project puts them:
// the extremes of its mask's rows
TEST(Camera, TheFrontViewShowsABlocksEdgesWhereProjectPutsThem) {
  for (int scale : {1, 2}) {
    for (double side : {0.03, 0.07}) {
      World w(Scene({Box("a", 0.5, 0.1, 0, "red", side)}), {.scale = scale});
      cv::Rect box = cv::boundingRect(w.Observe().front.segmentation == 1);
      const CameraModel& front = w.camera(ViewName::kFront);
      double h = w.scene().objects[0].shape.size.z;
      PixelPoint top = front.Project({0.5 - side / 2, 0.1, h});
      PixelPoint bottom = front.Project({0.5 + side / 2, 0.1, 0});
      PixelPoint left = front.Project({0.5, 0.1 - side / 2, 0});
      EXPECT_NEAR(box.y, top.row, 1.0) << "side " << side << " scale " << scale;
      EXPECT_NEAR(box.y + box.height, bottom.row, 1.0) << "side " << side << " scale " << scale;
      EXPECT_NEAR(box.x, left.col, 1.0) << "side " << side << " scale " << scale;
      // the top view's projection is its WorldToPixel
      PixelPoint p = w.camera(ViewName::kTop).Project({0.42, 0.17, 0});
      PixelPoint q = w.camera(ViewName::kTop).WorldToPixel(0.42, 0.17);
      EXPECT_NEAR(p.row, q.row, 1e-6);
      EXPECT_NEAR(p.col, q.col, 1e-6);
    }
  }
}

TEST(Camera, ImagesHaveTheVimaSizeTimesScale) {
  World w(Scene({Box("a", 0.5, 0.0)}), {.scale = 2});
  const Observation& obs = w.Observe();
  EXPECT_EQ(obs.top.rgb.size(), cv::Size(512, 256));
  EXPECT_EQ(obs.front.rgb.size(), cv::Size(512, 256));
  EXPECT_EQ(obs.top.segmentation.type(), CV_8UC1);
  EXPECT_THROW(World(Scene({Box("a", 0.5, 0.0)}), {.scale = 0}), InputError);
}

TEST(Segmentation, IdsMatchTheSceneObjects) {
  World w(Scene({Box("a", 0.35, -0.3), Box("b", 0.6, 0.3, 0.5, "green"), Container(0.5, 0.0)}));
  for (ViewName view : {ViewName::kTop, ViewName::kFront}) {
    cv::Mat seg = w.Render(view).segmentation;
    double max_id = 0;
    cv::minMaxLoc(seg, nullptr, &max_id);
    EXPECT_EQ(max_id, 3) << ViewLabel(view);
    for (int id = 1; id <= 3; ++id) EXPECT_GT(cv::countNonZero(seg == id), 50) << id;
  }
  // in the top view each object's pixels surround its own position
  const View& top = w.Observe().top;
  for (int id = 1; id <= 3; ++id) {
    Vec3 p = w.Object(id).pose.position;
    PixelPoint px = w.camera(ViewName::kTop).WorldToPixel(p.x, p.y);
    EXPECT_EQ(top.segmentation.at<uint8_t>(static_cast<int>(px.row), static_cast<int>(px.col)), id);
  }
  // the red box's pixels are red
  cv::Scalar mean = cv::mean(top.rgb, top.segmentation == 1);
  EXPECT_GT(mean[0], 200);
  EXPECT_LT(mean[1], 120);
}

TEST(Segmentation, PromptScenesHaveNoTable) {
  SceneSpec s = Scene({Box("a", 0.5, 0.0)});
  s.table = false;
  World w(s);
  const View& top = w.Observe().top;
  EXPECT_EQ(top.rgb.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(top.segmentation.at<uint8_t>(64, 128), 1);
}

TEST(Segmentation, OneViewIsTheSameAsInTheFullObservation) {
  World w(Scene({Box("a", 0.4, -0.2), Container(0.6, 0.2)}));
  View top = w.Observe(ViewName::kTop);
  View front = w.Observe(ViewName::kFront);
  const Observation& both = w.Observe();
  EXPECT_EQ(cv::norm(top.rgb, both.top.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(top.segmentation, both.top.segmentation, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(front.rgb, both.front.rgb, cv::NORM_L1), 0);
  // a change of state shows in the next view asked for
  w.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.2}, 0));
  EXPECT_GT(cv::norm(top.segmentation, w.Observe(ViewName::kTop).segmentation, cv::NORM_L1), 0);
}

TEST(Segmentation, AColourLookDrawsTheSamePixelsAndTheSegmentationComesWhenAskedFor) {
  SceneSpec scene = Scene({Box("a", 0.4, -0.2), Container(0.6, 0.2)});
  World w(scene);
  World fresh(scene);
  for (ViewName view : {ViewName::kTop, ViewName::kFront}) {
    Image rgb = w.ObserveRgb(view);
    View drawn = fresh.Render(view);
    EXPECT_EQ(cv::norm(rgb, drawn.rgb, cv::NORM_L1), 0);
    // the segmentation drawn afterwards, for the same state, is the one drawn with the colour
    const View& observed = w.Observe(view);
    EXPECT_EQ(cv::norm(observed.segmentation, drawn.segmentation, cv::NORM_L1), 0);
    EXPECT_EQ(observed.rgb.data, rgb.data);  // the colour image was not drawn again
  }
  cv::Mat depth = w.ObserveTopDepth().clone();
  EXPECT_EQ(cv::norm(depth, fresh.RenderDepth(ViewName::kTop), cv::NORM_L1), 0);
  // after an action, a colour look shows the new state and a segmentation asked for matches it
  w.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.2}, 0));
  fresh.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.2}, 0));
  Image after = w.ObserveRgb(ViewName::kTop);
  EXPECT_EQ(cv::norm(after, fresh.Render(ViewName::kTop).rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(w.Observe(ViewName::kTop).segmentation,
                     fresh.Render(ViewName::kTop).segmentation, cv::NORM_L1),
            0);
}

TEST(Depth, TheTopViewMeasuresHeightsFromTheCamera) {
  World w(Scene({Box("a", 0.5, 0.2)}));
  cv::Mat depth = w.RenderDepth(ViewName::kTop);
  ASSERT_EQ(depth.type(), CV_32FC1);
  ASSERT_EQ(depth.size(), w.Observe(ViewName::kTop).rgb.size());
  const CameraModel& top = w.camera(ViewName::kTop);
  auto at = [&](double x, double y) {
    PixelPoint p = top.WorldToPixel(x, y);
    return depth.at<float>(static_cast<int>(p.row), static_cast<int>(p.col));
  };
  // the camera is 1 km above the table; the 7 cm box's top is 7 cm nearer
  EXPECT_NEAR(at(0.5, -0.2), kCameraDistance, 1e-3);
  EXPECT_NEAR(at(0.5, 0.2), kCameraDistance - 0.07, 2e-3);
  cv::Mat front = w.RenderDepth(ViewName::kFront);
  double lo = 0, hi = 0;
  cv::minMaxLoc(front, &lo, &hi);
  EXPECT_GE(lo, kDepthNear - 1e-3);
  EXPECT_LE(hi, kDepthFar + 1e-3);
}

TEST(Depth, TheObservedDepthFollowsTheState) {
  World w(Scene({Box("a", 0.5, 0.2)}));
  cv::Mat before = w.ObserveTopDepth().clone();
  EXPECT_EQ(cv::norm(before, w.RenderDepth(ViewName::kTop), cv::NORM_INF), 0);
  // the box moved: the depth seen now is the new state's, not the remembered one
  w.Execute(Action::Simple({0.5, 0.2}, 0, {0.5, -0.2}, 0));
  const CameraModel& top = w.camera(ViewName::kTop);
  PixelPoint p = top.WorldToPixel(0.5, -0.2);
  float now = w.ObserveTopDepth().at<float>(static_cast<int>(p.row), static_cast<int>(p.col));
  float then = before.at<float>(static_cast<int>(p.row), static_cast<int>(p.col));
  EXPECT_NEAR(then - now, 0.07, 2e-3);
}

SceneSpec TexturedScene();

// a colour look reads the depth buffer's own bits and converts them as GL would: every pixel
// equals the depth pass read back as GL's floats (RenderDepth), boxes, a container's walls and
// floor, and the table alike
TEST(Depth, TheObservedDepthIsGlsOwnFloatDepth) {
  World w(TexturedScene());
  const cv::Mat& seen = w.ObserveTopDepth();
  cv::Mat drawn = w.RenderDepth(ViewName::kTop);
  ASSERT_EQ(seen.size(), drawn.size());
  EXPECT_EQ(cv::norm(seen, drawn, cv::NORM_INF), 0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(seen, &lo, &hi);
  EXPECT_GT(hi - lo, 0.04);  // the scene has heights to tell apart
}

SceneSpec TexturedScene() {
  return Scene({Box("a", 0.4, -0.2, 0.3, "red and yellow stripe"), Container(0.6, 0.2),
                Box("b", 0.5, 0.3, 0, "tiger", 0.05)});
}

SceneSpec OtherTexturedScene() {
  ObjectSpec bar = Box("bar", 0.45, 0.1, 1.0, "green and blue polka dot");
  bar.shape = assets::MakeBox({0.12, 0.03, 0.04});
  return Scene({bar, Box("c", 0.7, -0.3, 0.2, "brick"), Container(0.35, 0.3)});
}

void ExpectSameImages(const Observation& a, const Observation& b) {
  EXPECT_EQ(cv::norm(a.top.rgb, b.top.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(a.front.rgb, b.front.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(a.top.segmentation, b.top.segmentation, cv::NORM_L1), 0);
}

// renderers share the process's GL context, framebuffer, shadow map and textures: a world must
// draw the same whether it comes first or after worlds of other meshes and textures
TEST(Rendering, AWorldDrawsTheSameAfterOtherWorlds) {
  Observation first = World(TexturedScene()).Observe();
  World other(OtherTexturedScene());
  other.Observe();
  SceneSpec prompt = OtherTexturedScene();
  prompt.table = false;
  World(prompt).Observe();
  ExpectSameImages(first, World(TexturedScene()).Observe());
}

// and worlds on several threads take turns in it without disturbing each other's images
TEST(Rendering, WorldsOnSeveralThreadsDrawTheSameAsAlone) {
  Observation alone = World(TexturedScene()).Observe();
  Observation other_alone = World(OtherTexturedScene()).Observe();
  std::vector<Observation> seen(4), other_seen(4);
  auto draw = [](SceneSpec scene, std::vector<Observation>* out) {
    for (Observation& o : *out) o = World(scene).Observe();
  };
  std::thread one(draw, TexturedScene(), &seen);
  std::thread two(draw, OtherTexturedScene(), &other_seen);
  one.join();
  two.join();
  for (const Observation& o : seen) ExpectSameImages(alone, o);
  for (const Observation& o : other_seen) ExpectSameImages(other_alone, o);
}

TEST(Physics, NothingMovableNeedsNoContactsAndNoSettling) {
  World fixed(Scene({Container(0.5, 0.0)}));
  EXPECT_EQ(fixed.contact_capacity(), 0);
  EXPECT_EQ(fixed.Settle(), 0);
  EXPECT_EQ(fixed.physics_steps(), 0);
  World movable(Scene({Box("a", 0.4, -0.2), Container(0.5, 0.0)}));
  EXPECT_GT(movable.contact_capacity(), 0);
  // it starts a hair above the table: it falls, lands, and is then quiet for 5 steps
  EXPECT_GT(movable.physics_steps(), 5);
}

// settling stops on a run of quiet steps, never while a body falls: a box let go 3 cm above the
// table falls for 78 ms (39 steps) and is at rest on the table when the world is built
TEST(Physics, SettlingWaitsForAFallingBodyToLand) {
  ObjectSpec high = Box("a", 0.5, 0.1);
  high.position.z = 0.03;
  World w(Scene({high}));
  EXPECT_GT(w.physics_steps(), 39 + 5);
  ObjectState s = w.Object(1);
  EXPECT_NEAR(s.pose.position.z, 0, 2e-3);
  EXPECT_LT(s.speed, kRestSpeed);
}

// a scene with the spatula keeps the older rule (at least 20 steps): the same blocks on the table
// settle sooner in a suction scene
TEST(Physics, SpatulaScenesSettleAtLeastTwentySteps) {
  World pushed(BlocksInARow());
  EXPECT_GE(pushed.physics_steps(), 20);
  SceneSpec suction = BlocksInARow();
  suction.end_effector = EndEffector::kSuction;
  World picked(suction);
  EXPECT_LT(picked.physics_steps(), 20);
}

// four blocks side by side, each pressed a little into its neighbours: each makes 4 contacts with
// the table and more with each neighbour, past the room of 4 contacts per geom a scene starts
// with; the room grows, nothing is dropped and the blocks rest on the table
TEST(Physics, TheContactRoomGrowsWhenAStepNeedsMore) {
  std::vector<ObjectSpec> blocks;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      blocks.push_back(Box("b" + std::to_string(2 * i + j), 0.4 + 0.0698 * i, -0.07 + 0.0698 * j));
    }
  }
  World w(Scene(blocks));
  int first_room = 4 * (2 + 4);
  int most = 0;
  w.set_step_watch([&](const World& world) { most = std::max(most, world.num_contacts()); });
  w.Execute(Action::Simple({0.4, -0.07}, 0, {0.6, 0.2}, 0));
  EXPECT_GT(most, first_room);
  EXPECT_GE(w.contact_capacity(), most);
  for (int id = 1; id <= 4; ++id) EXPECT_NEAR(w.Object(id).pose.position.z, 0, 2e-3);
}

TEST(Snapshot, RestoreReproducesTheSameImages) {
  World w(Scene({Box("a", 0.4, -0.2), Box("b", 0.6, 0.3, 0, "green")}));
  Snapshot s = w.Save();
  Observation before = w.Observe();
  w.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.1}, 1.0));
  Observation moved = w.Observe();
  EXPECT_GT(cv::norm(before.top.rgb, moved.top.rgb, cv::NORM_L1), 0);
  w.Restore(s);
  const Observation& again = w.Observe();
  EXPECT_EQ(cv::norm(before.top.rgb, again.top.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(before.front.rgb, again.front.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(before.top.segmentation, again.top.segmentation, cv::NORM_L1), 0);
  // and the physics continues identically from the restored state
  w.Execute(Action::Simple({0.4, -0.2}, 0, {0.6, 0.1}, 1.0));
  EXPECT_EQ(cv::norm(moved.top.rgb, w.Observe().top.rgb, cv::NORM_L1), 0);
}

TEST(Snapshot, ForeignSnapshotIsRefused) {
  World a(Scene({Box("a", 0.4, -0.2)}));
  World b(Scene({Box("a", 0.4, -0.2), Box("b", 0.6, 0.3)}));
  EXPECT_THROW(a.Restore(b.Save()), InputError);
}

TEST(Determinism, SameSceneAndActionsGiveTheSameImagesBitForBit) {
  auto run = [] {
    World w(Scene({Box("a", 0.4, -0.2, 0.3), Box("b", 0.6, 0.3, 0, "green"), Container(0.5, 0)}));
    w.Execute(Action::Simple({0.4, -0.2}, 0.3, {0.5, 0.0}, 1.2));
    w.Execute(Action::Simple({0.6, 0.3}, 0, {0.35, 0.3}, -0.4));
    return std::make_pair(w.Observe(), w.Save());
  };
  auto [obs1, state1] = run();
  auto [obs2, state2] = run();
  EXPECT_EQ(state1.qpos, state2.qpos);
  EXPECT_EQ(cv::norm(obs1.top.rgb, obs2.top.rgb, cv::NORM_L1), 0);
  EXPECT_EQ(cv::norm(obs1.front.rgb, obs2.front.rgb, cv::NORM_L1), 0);
}

TEST(Scene, BadSpecsGetPreciseErrors) {
  ObjectSpec bad = Box("a", 0.5, 0);
  bad.texture = "no such texture";
  try {
    World w(Scene({bad}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such texture"), std::string::npos);
  }
  ObjectSpec empty = Box("empty", 0.5, 0);
  empty.shape.parts.clear();
  EXPECT_THROW(World(Scene({empty})), InputError);
  World w(Scene({Box("a", 0.5, 0)}));
  EXPECT_THROW(w.Object(2), InputError);
}

}  // namespace
}  // namespace i2a::world
