#include "i2a/api/api.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "i2a/api/mask_geometry.h"
#include "i2a/assets/catalogue.h"
#include "i2a/core/rng.h"
#include "i2a/world/world.h"

namespace i2a::api {
namespace {

world::ObjectSpec Catalogue(const std::string& name, const std::string& kind,
                            const std::string& texture, Vec3 at, double yaw, bool fixed) {
  const assets::ObjectKind& k = assets::FindKind(kind);
  return {.name = name,
          .kind = kind,
          .shape = k.shape,
          .texture = texture,
          .position = at,
          .yaw = yaw,
          .fixed = fixed};
}

// the API's robot over a bare world: every object labelled "texture kind", no task
class WorldRobot : public Robot {
 public:
  explicit WorldRobot(world::SceneSpec scene) : world_(std::move(scene)) {
    labels_.push_back("");
    for (const auto& o : world_.scene().objects) labels_.push_back(o.texture + " " + o.kind);
  }
  perception::Frame Observe() override {
    const world::View& top = world_.Observe().top;
    return {top.rgb, top.segmentation, labels_};
  }
  perception::Frame ObserveFront() override {
    const world::View& front = world_.Observe().front;
    return {front.rgb, front.segmentation, labels_};
  }
  const world::CameraModel& top_camera() const override {
    return world_.camera(world::ViewName::kTop);
  }
  world::EndEffector tool() const override { return world_.scene().end_effector; }
  bool accepting() const override { return steps_ < budget_; }
  ExecutionReport Execute(const world::Action& a) override {
    last_ = world_.Execute(a);
    ++steps_;
    return {last_.picked != 0 || last_.pushed, steps_};
  }
  int steps() const override { return steps_; }
  void set_budget(int budget) { budget_ = budget; }
  std::string SaveFailureImage() override { return "not saved"; }
  world::World& world() { return world_; }
  const world::ActionResult& last() const { return last_; }

 private:
  world::World world_;
  std::vector<std::string> labels_;
  int steps_ = 0;
  int budget_ = 100;
  world::ActionResult last_;
};

// the ground truth, except that an object lying inside a base is missed: the failure of a
// segmenter on an object that looks like its base
class MissingSegmenter : public perception::Segmenter {
 public:
  std::string name() const override { return "missing"; }
  std::vector<Mask> Segment(const perception::Frame& frame,
                            const perception::SegmentOptions& options) const override {
    std::vector<Mask> masks = oracle_->Segment(frame, options), out;
    for (const Mask& m : masks) {
      bool inside_another = false;
      for (const Mask& other : masks) {
        inside_another |= &other != &m && cv::countNonZero(m) < cv::countNonZero(other) &&
                          cv::countNonZero(m & FilledMask(other)) > 0.7 * cv::countNonZero(m);
      }
      if (!inside_another) out.push_back(m);
    }
    return out;
  }

 private:
  std::unique_ptr<perception::Segmenter> oracle_ = perception::MakeSegmenter("oracle");
};

// a robot whose frames carry scrambled ground truth: segmentation ids permuted and every label
// another object's, so that anything reading them would decide otherwise
class ScrambledRobot : public WorldRobot {
 public:
  using WorldRobot::WorldRobot;
  perception::Frame Observe() override {
    perception::Frame f = WorldRobot::Observe();
    int n = static_cast<int>(f.labels.size());
    cv::Mat ids = f.truth.clone();
    for (int r = 0; r < ids.rows; ++r) {
      for (int c = 0; c < ids.cols; ++c) {
        int id = f.truth.at<uint8_t>(r, c);
        if (id > 0 && id < n) ids.at<uint8_t>(r, c) = static_cast<uint8_t>(id % (n - 1) + 1);
      }
    }
    f.truth = ids;
    std::rotate(f.labels.begin() + 1, f.labels.begin() + 2, f.labels.end());
    return f;
  }
};

template <typename R = WorldRobot>
struct RobotHarness {
  explicit RobotHarness(
      world::SceneSpec scene,
      std::unique_ptr<perception::Segmenter> seg = perception::MakeSegmenter("oracle"),
      std::unique_ptr<perception::Retriever> ret = perception::MakeRetriever("oracle"))
      : robot(std::move(scene)),
        segmenter(std::move(seg)),
        retriever(std::move(ret)),
        api(robot, *segmenter, *retriever, {}) {
    api.Bind(interp, {});
  }
  script::RunResult Run(const std::string& program) { return interp.RunMain(program); }
  R robot;
  std::unique_ptr<perception::Segmenter> segmenter;
  std::unique_ptr<perception::Retriever> retriever;
  Api api;
  script::Interpreter interp;
};
using Harness = RobotHarness<>;

world::SceneSpec Scene(std::vector<world::ObjectSpec> objects) {
  world::SceneSpec s;
  s.objects = std::move(objects);
  return s;
}

const char* kMoveByText = R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
what = CLIPRetrieval(objs, QUERY_WHAT)
where = CLIPRetrieval(objs, QUERY_WHERE, pre_obj1=what)
info = RobotExecution(PickPlace(Pixel2Loc(what, masks), Pixel2Loc(where, masks), BOUNDS))
)";

std::string MoveByText(const std::string& what, const std::string& where) {
  std::string p = kMoveByText;
  p.replace(p.find("QUERY_WHAT"), 10, "'" + what + "'");
  p.replace(p.find("QUERY_WHERE"), 11, "'" + where + "'");
  return p;
}

TEST(Api, RingIsPickedOnItsBandNotInItsHole) {
  Harness h(Scene({Catalogue("ring", "ring", "red", {0.4, -0.2, 0}, 0.3, false),
                   Catalogue("bowl", "bowl", "blue", {0.6, 0.25, 0}, 0, true)}));
  script::RunResult r = h.Run(MoveByText("red ring", "blue bowl"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(h.robot.last().picked, 1);
  Vec3 p = h.robot.world().Object(1).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.6, p.y - 0.25), 0.05);
}

TEST(Api, LetterIsPickedOnAStroke) {
  Harness h(Scene({Catalogue("A", "letter A", "green", {0.45, 0.1, 0}, 1.0, false),
                   Catalogue("frame", "frame", "purple", {0.55, -0.3, 0}, 0, true)}));
  script::RunResult r = h.Run(MoveByText("green letter A", "purple frame"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(h.robot.last().picked, 1);
  Vec3 p = h.robot.world().Object(1).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.55, p.y + 0.3), 0.05);
}

TEST(Api, PickingAtABasePicksWhatLiesInIt) {
  // a container holds the heart on its floor; a frame and a square (thin outlines) hold it on
  // the table inside them, where the outline covers a small part of its own filled region
  for (const char* base : {"container", "frame", "square"}) {
    SCOPED_TRACE(base);
    Harness h(Scene({Catalogue("base", base, "blue", {0.4, -0.25, 0}, 0, true),
                     Catalogue("bowl", "bowl", "purple", {0.6, 0.25, 0}, 0, true),
                     Catalogue("heart", "heart", "red", {0.4, 0.1, 0}, 0, false)}));
    std::string program = R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
heart = CLIPRetrieval(objs, 'red heart')
base = CLIPRetrieval(objs, 'blue BASE')
bowl = CLIPRetrieval(objs, 'purple bowl')
first = RobotExecution(PickPlace(Pixel2Loc(heart, masks), Pixel2Loc(base, masks), BOUNDS))
# the heart now lies in the base: picking at the base's location takes it
second = RobotExecution(PickPlace(Pixel2Loc(base, masks), Pixel2Loc(bowl, masks), BOUNDS))
)";
    program.replace(program.find("BASE"), 4, base);
    script::RunResult r = h.Run(program);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(h.robot.last().picked, 3);
    Vec3 p = h.robot.world().Object(3).pose.position;
    EXPECT_LT(std::hypot(p.x - 0.6, p.y - 0.25), 0.05);
  }
}

TEST(Api, PickingAtABaseTakesWhatWasPutThereEvenWhenSegmentationMissesIt) {
  // the segmenter misses the heart once it lies in the frame's hole; what changed inside the
  // frame since its mask was seen is the heart, and the pick takes it (not the fixed frame)
  Harness h(Scene({Catalogue("base", "frame", "blue", {0.4, -0.25, 0}, 0, true),
                   Catalogue("bowl", "bowl", "purple", {0.6, 0.25, 0}, 0, true),
                   Catalogue("heart", "heart", "red", {0.4, 0.1, 0}, 0, false)}),
            std::make_unique<MissingSegmenter>());
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
heart = CLIPRetrieval(objs, 'red heart')
base = CLIPRetrieval(objs, 'blue frame')
bowl = CLIPRetrieval(objs, 'purple bowl')
first = RobotExecution(PickPlace(Pixel2Loc(heart, masks), Pixel2Loc(base, masks), BOUNDS))
now = GetObsImage(obs)
print(len(SAM(now)))
second = RobotExecution(PickPlace(Pixel2Loc(base, masks), Pixel2Loc(bowl, masks), BOUNDS))
print(second['success'])
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "2\nTrue\n");  // the heart is not seen in the frame, yet picked
  EXPECT_EQ(h.robot.last().picked, 3);
  Vec3 p = h.robot.world().Object(3).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.6, p.y - 0.25), 0.05);
}

TEST(Api, RotationIsClockwiseAndKeepsThePlace) {
  Harness h(Scene({Catalogue("L", "L-shaped block", "yellow", {0.5, 0.0, 0}, 0.2, false)}));
  double before = h.robot.world().Object(1).yaw;
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
loc = Pixel2Loc(0, masks)
RobotExecution(PickPlace(loc, loc, BOUNDS, yaw_angle_degree=60))
)");
  ASSERT_TRUE(r.ok) << r.error;
  world::ObjectState s = h.robot.world().Object(1);
  EXPECT_NEAR(RadToDeg(AngleDiff(s.yaw, before)), -60, 3);
  EXPECT_LT(std::hypot(s.pose.position.x - 0.5, s.pose.position.y), 0.02);
}

TEST(Api, MaskRotationMeasuresATurnClockwiseAsPickPlaceTurns) {
  Harness h(Scene({Catalogue("L", "L-shaped block", "yellow", {0.5, 0.1, 0}, 0.4, false)}));
  script::RunResult r = h.Run(R"(
def main():
    before = SAM(GetObsImage(obs))
    loc = Pixel2Loc(0, before)
    RobotExecution(PickPlace(loc, loc, BOUNDS, yaw_angle_degree=120))
    after = SAM(GetObsImage(obs))
    return [MaskRotation(before[0], after[0]), MaskRotation(after[0], before[0])]
)");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.value.is_list());
  EXPECT_NEAR(r.value.items()[0].AsFloat(), 120, 3);
  EXPECT_NEAR(r.value.items()[1].AsFloat(), -120, 3);
}

TEST(Api, MaskColorTellsALighterObjectFromADarkerOne) {
  Harness h(Scene({Catalogue("a", "heart", "red", {0.4, -0.2, 0}, 0, false),
                   Catalogue("b", "heart", "dark red", {0.6, 0.2, 0}, 0, false)}));
  script::RunResult r = h.Run(R"(
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    # the light heart stands at negative y, the dark one at positive y
    west = 0 if Pixel2Loc(0, masks).y < Pixel2Loc(1, masks).y else 1
    return [MaskColor(masks[west]), MaskColor(mask=masks[1 - west])]
)");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.value.is_list());
  ASSERT_EQ(r.value.items().size(), 2u);
  auto lightness = [&](int k) {
    double sum = 0;
    for (const script::Value& c : r.value.items()[k].items()) sum += c.AsFloat();
    return sum / 3;
  };
  EXPECT_GT(lightness(0), lightness(1) + 20);
  // red: the first channel leads
  const auto& light = r.value.items()[0].items();
  EXPECT_GT(light[0].AsFloat(), light[1].AsFloat());
  EXPECT_FALSE(h.Run("MaskColor(GetObsImage(obs))").ok);
}

// a plain and a striped block of about one mean colour: their masks' colours vary by how far
// apart their textures' colours lie, and a picture scaled to a smaller mask's size varies less
// (its pixels mix the stripes) but stays textured
TEST(Api, MaskTextureTellsAStripedBlockFromAPlainOne) {
  Harness h(Scene(
      {Catalogue("plain", "small block", "orange", {0.45, -0.2, 0}, 0.3, false),
       Catalogue("striped", "small block", "red and yellow stripe", {0.55, 0.2, 0}, 0.5, false),
       Catalogue("big", "block", "red and yellow stripe", {0.5, 0, 0}, 0, false)}));
  script::RunResult r = h.Run(R"(
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    def at(y):
        return [i for i in range(len(masks)) if abs(Pixel2Loc(i, masks).y - y) < 0.05][0]
    plain, striped, big = masks[at(-0.2)], masks[at(0.2)], masks[at(0)]
    return [sum(MaskTexture(plain)), sum(MaskTexture(mask=striped)), sum(MaskTexture(big)),
            sum(MaskTexture(big, seen_as=striped))]
)");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.value.is_list());
  const auto& v = r.value.items();
  EXPECT_LT(v[0].AsFloat(), 5);
  EXPECT_GT(v[1].AsFloat(), 15);
  EXPECT_GT(v[2].AsFloat(), v[3].AsFloat());
  EXPECT_GT(v[3].AsFloat(), 10);
  EXPECT_FALSE(h.Run("MaskTexture(GetObsImage(obs))").ok);
}

// generated scenes: three dragged objects of random kinds, yaws and places, at VIMA's short,
// normal and tall heights in a random order, across the table; the heights the front view gives
// are the true ones (which the test reads from the scene, the API never) within 6 mm, so they
// order the objects as their sizes do
TEST(Api, MaskHeightMeasuresObjectsInTheFrontView) {
  std::vector<std::string> kinds;
  for (const assets::ObjectKind& k : assets::Kinds()) {
    if (k.role == assets::Role::kDragged) kinds.push_back(k.name);
  }
  for (uint64_t seed = 0; seed < 12; ++seed) {
    Rng rng(seed);
    std::vector<double> scales = {rng.Uniform(0.3, 0.4), 1, rng.Uniform(2.3, 2.4)};
    rng.Shuffle(scales);
    std::vector<world::ObjectSpec> objects;
    for (int i = 0; i < 3; ++i) {
      world::ObjectSpec o =
          Catalogue("o" + std::to_string(i), rng.Choice(kinds), "red",
                    {rng.Uniform(0.35, 0.65), -0.3 + 0.3 * i, 0}, rng.Uniform(-M_PI, M_PI), false);
      o.shape = assets::ScaledHeight(o.shape, scales[i]);
      objects.push_back(o);
    }
    Harness h(Scene(objects), perception::MakeSegmenter("classic"));
    script::RunResult r = h.Run(R"(
def main():
    masks = SAM(image=GetObsImage(obs))
    # west to east, as the objects stand
    order = sorted(range(len(masks)), key=lambda i: Pixel2Loc(obj=i, masks=masks).y)
    return [MaskHeight(obj=i, masks=masks) for i in order]
)");
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.value.items().size(), 3u) << "seed " << seed;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.value.items()[i].AsFloat(), objects[i].shape.size.z, 0.006)
          << "seed " << seed << " object " << i << " (" << objects[i].kind << ")";
    }
  }
}

// a template's front view is drawn when a program asks for it; the front view is for looking,
// not for places, and has no front view of its own
TEST(Api, TemplatesHaveFrontViewsOnRequest) {
  auto render = [](double scale) {
    world::ObjectSpec o = Catalogue("o", "pentagon", "red", {0.5, 0, 0}, M_PI / 2, true);
    o.shape = assets::ScaledHeight(o.shape, scale);
    world::World w(Scene({o}));
    world::View top = w.Observe(world::ViewName::kTop);
    Template t{"demo", {top.rgb, top.segmentation, {"", "red pentagon"}}};
    t.front = [o] {
      world::World again(Scene({o}));
      world::View front = again.Observe(world::ViewName::kFront);
      return perception::Frame{front.rgb, front.segmentation, {"", "red pentagon"}};
    };
    return std::pair{t, o.shape.size.z};
  };
  auto [tall, tall_z] = render(2.35);
  auto [short_one, short_z] = render(0.35);
  tall.name = "tall";
  short_one.name = "short";
  WorldRobot robot(Scene({Catalogue("a", "block", "red", {0.4, -0.3, 0}, 0, false)}));
  auto segmenter = perception::MakeSegmenter("classic");
  auto retriever = perception::MakeRetriever("oracle");
  Api api(robot, *segmenter, *retriever, {});
  script::Interpreter interp;
  api.Bind(interp, {tall, short_one});
  script::RunResult r = interp.RunMain(R"(
def main():
    heights = []
    for name in ['tall', 'short']:
        heights.append(MaskHeight(obj=0, masks=SAM(image=templates[name])))
    front = FrontView(image=templates['tall'])
    return heights + [len(SAM(image=front)), repr(front)]
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.value.items()[0].AsFloat(), tall_z, 0.006);
  EXPECT_NEAR(r.value.items()[1].AsFloat(), short_z, 0.006);
  EXPECT_EQ(r.value.items()[2].AsInt(), 1);
  EXPECT_EQ(r.value.items()[3].AsStr(), "<Image front view of the template 'tall' 128x256>");
  struct Case {
    const char* program;
    const char* error;
  };
  Case cases[] = {
      {"FrontView(FrontView(templates['tall']))",
       "line 1: ValueError: FrontView() image is a front view already; give the top view or "
       "template it belongs to"},
      {"m = SAM(obs['rgb']['front'])\nRobotExecution(PickPlace(Pixel2Loc(0, m), Pixel2Loc(0, m), "
       "BOUNDS))",
       "line 2: ValueError: the pick location is in a front view, which shows heights, not table "
       "places; pick at a top view's mask"},
      {"i = GetObsImage(obs)\nm = SAM(i)\nRobotExecution(PickPlace(Pixel2Loc(0, m), (0.6, 0.2), "
       "BOUNDS))\nMaskHeight(0, m)",
       "line 4: ValueError: the robot has acted since this top view was taken, so its front view "
       "is gone; take a new one with GetObsImage(obs)"},
  };
  for (const Case& c : cases) {
    script::RunResult bad = interp.RunMain(c.program);
    EXPECT_FALSE(bad.ok) << c.program;
    EXPECT_EQ(bad.error, c.error) << c.program;
  }
}

TEST(Api, ClassifyNamesTexturesShapesAndProfiles) {
  Harness h(Scene({Catalogue("a", "heart", "red", {0.4, -0.25, 0}, 0, false),
                   Catalogue("b", "block", "red", {0.6, 0.0, 0}, 0, false),
                   Catalogue("c", "ring", "blue", {0.4, 0.25, 0}, 0, false)}));
  script::RunResult r = h.Run(R"(
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    order = [CLIPRetrieval(objs, q) for q in ['heart', 'block', 'ring']]
    words = [CLIPClassify(objs, a) for a in ['texture', 'shape', 'profile']]
    return [[w[i] for i in order] for w in words]
)");
  ASSERT_TRUE(r.ok) << r.error;
  auto row = [&](int k) {
    std::vector<std::string> out;
    for (const script::Value& v : r.value.items()[k].items()) out.push_back(v.AsStr());
    return out;
  };
  EXPECT_EQ(row(0), (std::vector<std::string>{"red", "red", "blue"}));
  EXPECT_EQ(row(1), (std::vector<std::string>{"heart", "block", "ring"}));
  EXPECT_EQ(row(2), (std::vector<std::string>{"other", "square", "round"}));
  EXPECT_EQ(h.Run("CLIPClassify([], 'size')").error,
            "line 1: ValueError: CLIPClassify() attribute must be 'texture', 'shape' or 'profile', "
            "got 'size'");
}

// --retriever-vocabulary l1l2: CLIPClassify names an object of L3's with what the retriever
// knows, and a text of none of its words is the ValueError of no match, as any other
TEST(Api, ClassifyAndRetrievalKeepToTheRetrieversVocabulary) {
  auto classify = [](const std::string& vocabulary) {
    Harness h(Scene({Catalogue("a", "star", "magma", {0.4, -0.25, 0}, 0, false),
                     Catalogue("b", "heart", "red", {0.6, 0.1, 0}, 0, false)}),
              perception::MakeSegmenter("oracle"),
              perception::MakeRetriever("features", {}, vocabulary));
    script::RunResult r = h.Run(R"(
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    heart = CLIPRetrieval(objs, 'the red heart')
    star = 1 - heart
    return [CLIPClassify(objs, a)[star] for a in ['texture', 'shape']]
)");
    EXPECT_TRUE(r.ok) << r.error;
    std::vector<std::string> out;
    for (const script::Value& v : r.value.items()) out.push_back(v.AsStr());
    return out;
  };
  EXPECT_EQ(classify("all"), (std::vector<std::string>{"magma", "star"}));
  std::vector<std::string> known = classify("l1l2");
  ASSERT_EQ(known.size(), 2u);
  EXPECT_NE(known[0], "magma");
  EXPECT_NE(known[1], "star");
  const perception::Vocabulary& t = perception::TrainingVocabulary();
  EXPECT_TRUE(std::any_of(t.textures.begin(), t.textures.end(),
                          [&](const perception::TextureWord& w) { return w.name == known[0]; }));
  EXPECT_TRUE(std::any_of(t.kinds.begin(), t.kinds.end(),
                          [&](const perception::KindWord& k) { return k.name == known[1]; }));

  Harness h(Scene({Catalogue("a", "star", "magma", {0.4, -0.25, 0}, 0, false)}),
            perception::MakeSegmenter("oracle"), perception::MakeRetriever("features", {}, "l1l2"));
  EXPECT_EQ(h.Run("objs, masks = ImageCrop(GetObsImage(obs), SAM(GetObsImage(obs)))\n"
                  "CLIPRetrieval(objs, 'the magma star')")
                .error,
            "line 2: ValueError: 'the magma star' names no colour, texture or shape the retriever "
            "knows");
}

TEST(Api, ExecutionReportsWhatTheRobotKnowsAndStopsWhenTheEpisodeIsOver) {
  Harness h(Scene({Catalogue("a", "block", "red", {0.4, -0.3, 0}, 0, false),
                   Catalogue("b", "cross", "green", {0.6, 0.3, 0}, 0, false)}));
  h.robot.set_budget(2);
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
red = Pixel2Loc(CLIPRetrieval(objs, 'red block'), masks)
empty = Pixel2Loc(CLIPRetrieval(objs, 'green cross'), masks)
info = RobotExecution(PickPlace(red, empty, BOUNDS))
print(sorted(info.keys()), info['success'], info['executed'], info['steps'])
try:
    RobotExecution([PickPlace(red, red, BOUNDS), PickPlace(red, red, BOUNDS)])
except BaseException:
    print('never printed: a halt is not catchable')
)");
  // the report holds no verdict of the task, only the cup's sensor and the count
  EXPECT_EQ(r.output, "['executed', 'steps', 'success'] True 1 1\n");
  EXPECT_EQ(r.error_type, "Halt");
  EXPECT_EQ(r.error_message, "the episode is over after 2 actions; the robot takes no more");
  EXPECT_EQ(h.robot.steps(), 2);
}

TEST(Api, DistractorsGoOutOfTheWayOfTheBatchTargets) {
  Harness h(Scene({Catalogue("a", "block", "red", {0.4, -0.3, 0}, 0, false),
                   Catalogue("b", "cross", "green", {0.6, 0.3, 0}, 0, false)}));
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
red = CLIPRetrieval(objs, 'red block')
info = RobotExecution(DistractorActions(masks, [red]))
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(h.robot.last().picked, 2);
  Vec3 green = h.robot.world().Object(2).pose.position;
  Vec3 red = h.robot.world().Object(1).pose.position;
  EXPECT_GT(std::hypot(green.x - red.x, green.y - red.y), 0.15);
}

TEST(Api, MisusesRaisePreciseErrors) {
  Harness h(Scene({Catalogue("a", "block", "red", {0.4, -0.3, 0}, 0, false)}));
  struct Case {
    const char* program;
    const char* error;
  };
  Case cases[] = {
      {"SAM(5)", "line 1: TypeError: SAM() argument 'image' must be Image, not int"},
      {"ImageCrop(GetObsImage(obs), [1])",
       "line 1: TypeError: ImageCrop() argument 'masks' must hold Mask objects, not int"},
      {"Pixel2Loc('a', [])",
       "line 1: TypeError: Pixel2Loc() argument 'obj' must be int or Mask, "
       "not str"},
      {"CLIPRetrieval([], 'red')", "line 1: ValueError: there are no objects to choose from"},
      {"m = SAM(GetObsImage(obs))\nl = Pixel2Loc(0, m)\nPickPlace(l, l, BOUNDS, 30, yaw_angle=2)",
       "line 3: TypeError: PickPlace() takes yaw_angle_degree or yaw_angle, not both"},
      {"m = SAM(GetObsImage(obs))\nRearrangeActions(m, m, [0], [], BOUNDS)",
       "line 2: ValueError: RearrangeActions() pick_ind and place_ind differ in length (1 and 0)"},
      {"obs['depth']", "line 1: KeyError: 'depth'"},
  };
  for (const Case& c : cases) {
    script::RunResult r = h.Run(c.program);
    EXPECT_FALSE(r.ok) << c.program;
    EXPECT_EQ(r.error, c.error) << c.program;
  }
}

TEST(Api, ObjectsPrintReadably) {
  Harness h(Scene({Catalogue("a", "block", "red", {0.5, 0.0, 0}, 0, false)}));
  script::RunResult r = h.Run(R"(
m = SAM(GetObsImage(obs))
l = Pixel2Loc(0, m)
print(l, round(l.x, 2), round(l[1], 2), len(m), GetObsImage(obs).shape)
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "Location(x=0.500, y=0.000) 0.5 0.0 1 (128, 256, 3)\n");
}

// a small red block and, where it should go, a visual-only blue line; the robot holds `tool`
world::SceneSpec BlockAndLine(world::EndEffector tool) {
  world::ObjectSpec line = Catalogue("line", "line", "blue", {0.45, -0.05, 0}, 0, true);
  line.collides = false;
  world::SceneSpec s =
      Scene({Catalogue("block", "small block", "red", {0.65, 0.1, 0}, 0, false), line});
  s.end_effector = tool;
  return s;
}

const char* kPushBlockToLine = R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
block = CLIPRetrieval(objs, 'red small block')
line = CLIPRetrieval(objs, 'blue line', pre_obj1=block)
info = RobotExecution(ACTION(Pixel2Loc(block, masks), Pixel2Loc(line, masks), BOUNDS))
print(info['success'], info['executed'])
)";

std::string PushBlockToLine(const std::string& action) {
  std::string p = kPushBlockToLine;
  p.replace(p.find("ACTION"), 6, action);
  return p;
}

TEST(Api, PushCarriesTheObjectsCentreToThePlace) {
  Harness h(BlockAndLine(world::EndEffector::kSpatula));
  script::RunResult r = h.Run(PushBlockToLine("Push"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(h.robot.last().pushed);
  EXPECT_EQ(h.robot.last().tool, world::EndEffector::kSpatula);
  Vec3 p = h.robot.world().Object(1).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.45, p.y + 0.05), 0.015) << p.x << " " << p.y;
  // the blade's sensor met the block
  EXPECT_EQ(r.output, "True 1\n");
}

TEST(Api, MaskExtentSaysWhereAMaskBeginsAndEndsAndPlacesMayBeNumbers) {
  Harness h(BlockAndLine(world::EndEffector::kSpatula));
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
block = CLIPRetrieval(objs, 'red small block')
(x0, x1), (y0, y1) = MaskExtent(block, masks)
print(round(x0, 2), round(x1, 2), round(y0, 2), round(y1, 2))
RobotExecution(Push(Pixel2Loc(block, masks), ((x0 + x1) / 2 - 0.1, 0), BOUNDS))
)");
  ASSERT_TRUE(r.ok) << r.error;
  // the 3 cm block stands at (0.65, 0.1): its extent is its sides, to a pixel (4 mm)
  double x0, x1, y0, y1;
  ASSERT_EQ(std::sscanf(r.output.c_str(), "%lf %lf %lf %lf", &x0, &x1, &y0, &y1), 4) << r.output;
  EXPECT_NEAR(x0, 0.635, 0.006);
  EXPECT_NEAR(x1, 0.665, 0.006);
  EXPECT_NEAR(y0, 0.085, 0.006);
  EXPECT_NEAR(y1, 0.115, 0.006);
  Vec3 p = h.robot.world().Object(1).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.55, p.y), 0.015) << p.x << " " << p.y;

  Harness bad(BlockAndLine(world::EndEffector::kSpatula));
  r = bad.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
RobotExecution(Push(Pixel2Loc(0, masks), (0.5, 'left'), BOUNDS))
)");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("Push() argument 'place' must be Location or an (x, y) pair of numbers, "
                         "not tuple"),
            std::string::npos)
      << r.error;
}

TEST(Api, TheActionMustFitTheToolTheRobotHolds) {
  Harness spatula(BlockAndLine(world::EndEffector::kSpatula));
  script::RunResult r = spatula.Run(PushBlockToLine("PickPlace"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("holds the spatula in this task: it pushes (Push)"), std::string::npos)
      << r.error;
  Harness cup(BlockAndLine(world::EndEffector::kSuction));
  r = cup.Run(PushBlockToLine("Push"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("holds the suction cup in this task"), std::string::npos) << r.error;
  EXPECT_EQ(cup.robot.steps(), 0);
}

// a block beyond a line it must not touch, and another block beside the line that must not move
TEST(Api, PlanPushGoesRoundTheLineAndPastTheObjectToAvoid) {
  world::ObjectSpec line = Catalogue("line", "line", "blue", {0.5, 0.0, 0}, M_PI / 2, true);
  line.collides = false;
  world::SceneSpec s =
      Scene({Catalogue("block", "small block", "red", {0.65, 0.0, 0}, 0, false), line,
             Catalogue("other", "small block", "green", {0.5, -0.16, 0}, 0, false)});
  s.end_effector = world::EndEffector::kSpatula;
  Harness h(std::move(s));
  std::vector<Vec3> block_way;
  h.robot.world().set_step_watch(
      [&](const world::World& w) { block_way.push_back(w.Object(1).pose.position); });
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
block = CLIPRetrieval(objs, 'red small block')
line = CLIPRetrieval(objs, 'blue line', pre_obj1=block)
other = CLIPRetrieval(objs, 'green small block', pre_obj1=block, pre_obj2=line)
pushes = PlanPush(Pixel2Loc(block, masks), (0.36, 0.0), BOUNDS, line=masks[line],
                  avoid=[masks[other]])
print(len(pushes) >= 2, RobotExecution(pushes)['executed'] == len(pushes))
)");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "True True\n");
  Vec3 p = h.robot.world().Object(1).pose.position;
  EXPECT_LT(std::hypot(p.x - 0.36, p.y), 0.02) << p.x << " " << p.y;
  // the block never came over the line (0.25 m along y, 4 cm across x, at x = 0.5)
  ASSERT_FALSE(block_way.empty());
  for (const Vec3& q : block_way) {
    bool over = std::abs(q.x - 0.5) < 0.02 + 0.015 && std::abs(q.y) < 0.125 + 0.015;
    ASSERT_FALSE(over) << q.x << " " << q.y;
  }
  Vec3 o = h.robot.world().Object(3).pose.position;
  EXPECT_LT(std::hypot(o.x - 0.5, o.y + 0.16), 0.002) << "the object to avoid moved";
}

// a scene to check: a pallet to put a heart on, a line, an L-shaped block to turn and a yellow
// block to put against the line
world::SceneSpec CheckScene() {
  return Scene({Catalogue("pallet", "pallet", "blue", {0.42, -0.25, 0}, 0, true),
                Catalogue("line", "line", "purple", {0.62, 0.05, 0}, 0, true),
                Catalogue("heart", "heart", "red", {0.40, 0.22, 0}, 0, false),
                Catalogue("L", "L-shaped block", "green", {0.62, -0.25, 0}, 0.3, false),
                Catalogue("block", "block", "yellow", {0.35, 0.05, 0}, 0, false)});
}

// acts, then prints each check's verdict on a fresh view: all from masks, crops and the camera
const char* kCheckProgram = R"(
def find(objs, words):
    return CLIPRetrieval(objs, words)

def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    pallet = find(objs, 'blue pallet')
    line = find(objs, 'purple line')
    heart = find(objs, 'red heart')
    turned = find(objs, 'green L-shaped block')
    block = find(objs, 'yellow block')
    print('heart inside before', IsInside(obj=heart, base=pallet, masks=masks))
    print('on the line before', TouchesLine(masks=masks, line=line))
    # the block goes against the line's side, its edge over the line's
    line_at = Pixel2Loc(line, masks)
    line_side = MaskExtent(line, masks)[1][1]
    RobotExecution([PickPlace(Pixel2Loc(heart, masks), Pixel2Loc(pallet, masks), BOUNDS),
                    PickPlace(Pixel2Loc(turned, masks), Pixel2Loc(turned, masks), BOUNDS,
                              yaw_angle_degree=90),
                    PickPlace(Pixel2Loc(block, masks), (line_at.x, line_side + 0.025), BOUNDS)])
    now = GetObsImage(obs)
    objs2, masks2 = ImageCrop(now, SAM(now))
    heart2 = find(objs2, 'red heart')
    turned2 = find(objs2, 'green L-shaped block')
    print('heart inside after', IsInside(obj=masks2[heart2], base=masks[pallet]))
    print('turned 90', IsRotated(masks[turned], masks2[turned2], 90))
    print('turned 0', IsRotated(mask_before=masks[turned], mask_after=masks2[turned2],
                                yaw_angle_degree=0, tolerance=20))
    moved = OutOfPlace(objs2, masks2, objs, masks)
    print('out of place', heart2 in moved, turned2 in moved)
    print('in the pallet', InZone(masks2, masks[pallet]) == [heart2])
    # the block against the line: seen apart from it, or as one mask with it
    touching = TouchesLine(masks2, masks[line])
    print('touching', len(touching), heart2 in touching)
)";

TEST(ApiChecks, LookAgainAfterActingFromPerceptionAlone) {
  // classic segmentation and features retrieval, which read only the images: the same verdicts
  // on a world whose ground-truth ids and labels are scrambled
  std::string expected =
      "heart inside before False\non the line before []\nheart inside after True\n"
      "turned 90 True\nturned 0 False\nout of place True False\nin the pallet True\n"
      "touching 1 False\n";
  RobotHarness<> plain(CheckScene(), perception::MakeSegmenter("classic"),
                       perception::MakeRetriever("features"));
  script::RunResult a = plain.Run(kCheckProgram);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.output, expected);
  RobotHarness<ScrambledRobot> scrambled(CheckScene(), perception::MakeSegmenter("classic"),
                                         perception::MakeRetriever("features"));
  script::RunResult b = scrambled.Run(kCheckProgram);
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.output, a.output);
  // every check is noted with what it looked at and what it decided
  ASSERT_EQ(plain.api.checks().size(), 8u);
  EXPECT_EQ(plain.api.checks()[2].function, "IsInside");
  EXPECT_NE(plain.api.checks()[2].decided.find(": inside"), std::string::npos)
      << plain.api.checks()[2].decided;
}

TEST(ApiChecks, ZonesMayBeWrittenAsExtentsAndIndicesLeaveThemselvesOut) {
  Harness h(CheckScene());
  script::RunResult r = h.Run(R"(
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
pallet = CLIPRetrieval(objs, 'blue pallet')
heart = CLIPRetrieval(objs, 'red heart')
e = MaskExtent(heart, masks)
print(InZone(masks, e) == [heart], InZone(masks, pallet), InZone(masks, [[0.0, 0.01], [0, 0.01]]))
print(TouchesLine(masks, pallet), IsInside(heart, heart, masks))
)");
  ASSERT_TRUE(r.ok) << r.error;
  // an index leaves its own mask out; an object is inside its own outline
  EXPECT_EQ(r.output, "True [] []\n[] True\n");
}

TEST(ApiChecks, MisusesRaisePreciseErrors) {
  Harness h(CheckScene());
  struct Case {
    const char* program;
    const char* error;
  };
  Case cases[] = {
      {"m = SAM(GetObsImage(obs))\nIsInside(0, 9, m)",
       "line 2: IndexError: mask index 9 out of range (5 masks)"},
      {"IsInside(0, 1)", "line 1: IndexError: mask index 0 out of range (0 masks)"},
      {"m = SAM(GetObsImage(obs))\nIsInside('a', 1, m)",
       "line 2: TypeError: IsInside() argument 'obj' must be int or Mask, not str"},
      {"m = SAM(GetObsImage(obs))\nIsRotated(m[0], m[1], 90, tolerance=-1)",
       "line 2: ValueError: IsRotated() tolerance must be from 0 to 180 degrees"},
      {"i = GetObsImage(obs)\no, m = ImageCrop(i, SAM(i))\nOutOfPlace(o, m[:2], o, m)",
       "line 3: ValueError: OutOfPlace() needs one mask per crop: objs and masks (5, 2), "
       "goal_objs and goal_masks (5, 5)"},
      {"m = SAM(GetObsImage(obs))\nInZone(m, [[1, 0], [0, 1]])",
       "line 2: ValueError: InZone() argument 'zone' must be [[x_min, x_max], [y_min, y_max], "
       "...]"},
      {"m = SAM(GetObsImage(obs))\nTouchesLine(m, 0, ignore=['a'])",
       "line 2: TypeError: TouchesLine() argument 'ignore' must hold ints, not str"},
  };
  for (const Case& c : cases) {
    script::RunResult r = h.Run(c.program);
    EXPECT_FALSE(r.ok) << c.program;
    EXPECT_EQ(r.error, c.error) << c.program;
  }
  // while a program only looks (its verify()), the robot does not act
  h.api.set_looking_only(true);
  script::RunResult r = h.Run(
      "m = SAM(GetObsImage(obs))\nl = Pixel2Loc(0, m)\n"
      "RobotExecution(PickPlace(l, l, BOUNDS))");
  EXPECT_EQ(r.error.rfind("line 3: RuntimeError: verify() only looks: RobotExecution() is "
                          "refused while it runs",
                          0),
            0u)
      << r.error;
  EXPECT_EQ(h.robot.steps(), 0);
}

TEST(ApiChecks, DescribeSceneSaysWhereTheObjectsAreAndWhatTheyLookLike) {
  RobotHarness<> h(CheckScene(), perception::MakeSegmenter("classic"),
                   perception::MakeRetriever("features"));
  std::vector<SeenObject> seen = h.api.DescribeScene();
  ASSERT_EQ(seen.size(), 5u);
  bool heart = false;
  for (const SeenObject& s : seen) {
    if (s.shape == "heart" && s.texture == "red") {
      heart = true;
      EXPECT_NEAR(s.x, 0.40, 0.02);
      EXPECT_NEAR(s.y, 0.22, 0.02);
    }
  }
  EXPECT_TRUE(heart);
}

TEST(ApiDocs, EveryFunctionIsDocumentedInDocsApiMd) {
  std::ifstream in(std::string(I2A_SOURCE_DIR) + "/docs/api.md");
  std::stringstream s;
  s << in.rdbuf();
  std::string docs = ApiDocs();
  EXPECT_NE(s.str().find(docs.substr(0, 200)), std::string::npos);
  for (const char* name : {"GetObsImage(obs)", "SAM(image, points=None)",
                           "CLIPRetrieval(objs, query, pre_obj1=None, pre_obj2=None)",
                           "PickPlace(pick, place, bounds, yaw_angle_degree=None, tool='suction'",
                           "RobotExecution(action)", "get_objs_match(objs_list1, objs_list2)"}) {
    EXPECT_NE(docs.find(name), std::string::npos) << name;
    EXPECT_NE(s.str().find(name), std::string::npos) << name;
  }
  // the whole generated text is in the reference, so the two cannot drift apart
  EXPECT_NE(s.str().find(docs), std::string::npos) << "regenerate docs/api.md";
}

}  // namespace
}  // namespace i2a::api
