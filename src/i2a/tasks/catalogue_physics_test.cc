// Physics acceptance of the object catalogue in the world: every dragged kind is held where the
// catalogue says a suction cup can hold it, goes into (or onto) every base kind, and a ray
// through a hole or between a letter's strokes holds nothing. And how the catalogue renders: a
// flat-coloured kind shows one colour over its whole top, where its parts overlap too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "i2a/assets/catalogue.h"
#include "i2a/core/rng.h"
#include "i2a/tasks/sampling.h"
#include "i2a/world/world.h"

namespace i2a::tasks {
namespace {

using assets::Vec2;

const std::vector<std::string> kBaseKinds = {"bowl",      "frame",  "square",
                                             "container", "pallet", "pan"};
// placed objects end this close to the base centre (VIMA.md task 17's tolerance)
constexpr double kPlaceTolerance = 0.05;
// how far a resting object may sink into what holds it, or sit above a pallet's deck (an object
// rocking on a single contact point sinks 1-3 mm)
constexpr double kRestTolerance = 0.001;
// footprint vertices may stick out of a base's outline by this much (a tilted object leans)
constexpr double kOutlineTolerance = 0.002;
constexpr int kPicksPerKind = 20;

std::vector<std::string> DraggedKinds() {
  std::vector<std::string> names;
  for (const assets::ObjectKind& k : assets::Kinds()) {
    if (k.role == assets::Role::kDragged) names.push_back(k.name);
  }
  return names;
}

// a catalogue object at a free random spot of `layout`, with a random yaw
world::ObjectSpec AtRandom(Layout& layout, Rng& rng, const std::string& kind, bool fixed) {
  world::ObjectSpec o = MakeObject(kind, kind, fixed ? "blue" : "red", {}, RandomYaw(rng), fixed);
  std::optional<Vec3> spot = layout.Place(FootprintRadius(o));
  if (!spot) throw std::runtime_error("no free spot for a " + kind);
  o.position = *spot;
  return o;
}

std::string Where(const world::ObjectState& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.4f) yaw %.2f", s.pose.position.x,
                s.pose.position.y, s.pose.position.z, s.yaw);
  return buf;
}

// where the suction cup holds object `id` now, in the world
Vec3 GraspNow(const world::World& w, int id) {
  const world::ObjectSpec& spec = w.scene().objects[id - 1];
  return assets::GraspPoint(assets::FindKind(spec.kind), w.Object(id).pose, spec.scale);
}

// picks object `id` at its grasp point and releases it so that its footprint centre comes down
// over `target`: the cup carries the grasp's offset from the centre along
world::ActionResult PutCentreOver(world::World& w, int id, const Vec3& target) {
  Vec3 grasp = GraspNow(w, id);
  Vec3 place = target + (grasp - w.Object(id).pose.position);
  return w.Execute(world::Action::Simple({grasp.x, grasp.y}, 0, {place.x, place.y}, 0));
}

// a world point in the frame of an object at `pose`
Vec3 ToLocal(const Pose& pose, const Vec3& world) {
  const Quat& q = pose.orientation;
  return Quat{q.w, -q.x, -q.y, -q.z}.Rotate(world - pose.position);
}

// the footprint vertices of object `id` as it lies now, in the frame of object `base`
std::vector<Vec2> FootprintInBaseFrame(const world::World& w, int id, int base) {
  const world::ObjectSpec& spec = w.scene().objects[id - 1];
  Pose pose = w.Object(id).pose, base_pose = w.Object(base).pose;
  std::vector<Vec2> points;
  for (const assets::Polygon& part : assets::KindOutline(assets::FindKind(spec.kind), spec.scale)) {
    for (const Vec2& v : part) {
      Vec3 p = ToLocal(base_pose, assets::ToWorld(pose, {v.x, v.y, 0}));
      points.push_back({p.x, p.y});
    }
  }
  return points;
}

// why object `id` does not lie in or on `base`, or nothing when it does: holders keep it above
// their floor, below their rim and inside their walls; zones keep it inside their outline's box;
// the pallet keeps it on its deck
std::optional<std::string> WhyNotInside(const world::World& w, int id, int base) {
  const assets::ObjectKind& kind = assets::FindKind(w.scene().objects[base - 1].kind);
  double z = ToLocal(w.Object(base).pose, w.Object(id).pose.position).z;
  std::vector<Vec2> footprint = FootprintInBaseFrame(w, id, base);
  if (kind.base_type == assets::BaseType::kHolder) {
    double floor = *assets::TopSurfaceHeight(kind, 1.0, 0, 0);
    if (z < floor - kRestTolerance) return "below the floor at " + std::to_string(floor);
    if (z > kind.size.z) return "above the rim at " + std::to_string(kind.size.z);
    std::vector<Vec2> rim;
    for (const assets::Polygon& part : kind.outline) {
      rim.insert(rim.end(), part.begin(), part.end());
    }
    assets::Polygon walls = assets::ConvexHull(rim);
    for (const Vec2& p : footprint) {
      if (!assets::ContainsConvex(walls, p, kOutlineTolerance)) return "outside the walls";
    }
    return std::nullopt;
  }
  if (kind.name == "pallet" && std::abs(z - kind.size.z) > kRestTolerance) {
    return "not on the deck at " + std::to_string(kind.size.z);
  }
  for (const Vec2& p : footprint) {
    if (p.x < kind.footprint_min.x - kOutlineTolerance ||
        p.x > kind.footprint_max.x + kOutlineTolerance ||
        p.y < kind.footprint_min.y - kOutlineTolerance ||
        p.y > kind.footprint_max.y + kOutlineTolerance) {
      return "outside the outline's box";
    }
  }
  return std::nullopt;
}

// how an off-material point is surrounded by material: on both sides along x or along y (a gap
// between strokes), or along both (a hole)
enum class Enclosure { kGap, kHole };

// an off-material point of the kind's footprint box enclosed by material as asked, as far from
// the material and the box's edge as such points go; nothing when none clears them by
// `clearance`
std::optional<Vec2> PointBetweenStrokes(const assets::ObjectKind& kind, double clearance,
                                        Enclosure enclosure) {
  constexpr double kStep = 0.0005;
  int cols = static_cast<int>((kind.footprint_max.x - kind.footprint_min.x) / kStep);
  int rows = static_cast<int>((kind.footprint_max.y - kind.footprint_min.y) / kStep);
  auto at = [&](int r, int c) {
    return kind.footprint_min + Vec2{(c + 0.5) * kStep, (r + 0.5) * kStep};
  };
  cv::Mat empty(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      Vec2 p = at(r, c);
      empty.at<uint8_t>(r, c) = assets::IsOnMaterial(kind, 1.0, p.x, p.y) ? 0 : 255;
    }
  }
  // distances count the box's edge as material, so the point sits inside the gap, not at its mouth
  cv::Mat framed, distance;
  cv::copyMakeBorder(empty, framed, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(framed, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance = distance(cv::Rect(1, 1, cols, rows));
  // whether a run of cells holds any material
  auto solid = [](const cv::Mat& run) {
    return !run.empty() && cv::countNonZero(run) < static_cast<int>(run.total());
  };
  std::optional<Vec2> best;
  double best_distance = clearance / kStep;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (distance.at<float>(r, c) < best_distance) continue;
      bool along_x = solid(empty.row(r).colRange(0, c)) && solid(empty.row(r).colRange(c, cols));
      bool along_y = solid(empty.col(c).rowRange(0, r)) && solid(empty.col(c).rowRange(r, rows));
      bool enclosed = enclosure == Enclosure::kHole ? along_x && along_y : along_x || along_y;
      if (!enclosed) continue;
      best_distance = distance.at<float>(r, c);
      best = at(r, c);
    }
  }
  return best;
}

TEST(CataloguePhysics, EveryDraggedKindGoesIntoEveryBase) {
  Rng rng(17);
  for (const std::string& base_kind : kBaseKinds) {
    for (const std::string& dragged_kind : DraggedKinds()) {
      SCOPED_TRACE(dragged_kind + " into " + base_kind);
      Layout layout(rng);
      world::SceneSpec scene;
      scene.objects.push_back(AtRandom(layout, rng, base_kind, true));
      scene.objects.push_back(AtRandom(layout, rng, dragged_kind, false));
      world::World w(scene);
      const int base = 1, dragged = 2;
      Vec3 centre = w.Object(base).pose.position;

      world::ActionResult r = PutCentreOver(w, dragged, centre);
      ASSERT_EQ(r.picked, dragged);
      EXPECT_TRUE(r.settled) << "still moving after " << r.settle_steps << " steps";
      world::ObjectState end = w.Object(dragged);
      EXPECT_LT((end.pose.position - centre).NormXY(), kPlaceTolerance)
          << "ends at " << Where(end) << ", base centre (" << centre.x << ", " << centre.y << ")";
      std::optional<std::string> why = WhyNotInside(w, dragged, base);
      EXPECT_FALSE(why.has_value()) << *why << ": ends at " << Where(end);
    }
  }
}

// moves the object of a one-object world to a new pose on the table and lets it rest there;
// cheaper than building a world per pose. Its free joint is the model's only joint, so qpos
// holds its position and then its orientation (w, x, y, z)
void MoveTheOnlyObject(world::World& w, const Vec3& position, double yaw) {
  world::Snapshot s = w.Save();
  Quat q = Quat::FromYaw(yaw);
  s.qpos = {position.x, position.y, s.qpos[2], q.w, q.x, q.y, q.z};
  std::fill(s.qvel.begin(), s.qvel.end(), 0.0);
  w.Restore(s);
  w.Settle();
}

TEST(CataloguePhysics, EveryDraggedKindIsHeldAtItsGraspPointAnywhere) {
  Rng rng(29);
  for (const std::string& kind : DraggedKinds()) {
    Layout first(rng);
    world::World w({.objects = {AtRandom(first, rng, kind, false)}});
    ASSERT_EQ(w.Save().qpos.size(), 7u);
    double radius = FootprintRadius(w.scene().objects[0]);
    for (int i = 0; i < kPicksPerKind; ++i) {
      Layout layout(rng);
      Vec3 spot = *layout.Place(radius);
      MoveTheOnlyObject(w, spot, RandomYaw(rng));
      ASSERT_LT((w.Object(1).pose.position - spot).NormXY(), 0.002) << kind << " did not rest";
      Vec3 grasp = GraspNow(w, 1);
      world::ActionResult r =
          w.Execute(world::Action::Simple({grasp.x, grasp.y}, 0, {grasp.x, grasp.y}, 0));
      EXPECT_EQ(r.picked, 1) << kind << " at " << Where(w.Object(1)) << " missed at (" << grasp.x
                             << ", " << grasp.y << ")";
    }
  }
}

// a ray through a point of the object frame that is off the material holds nothing, while the
// grasp point of the same object is held
void ExpectMissThenHold(const std::string& kind, const Vec2& off_material) {
  SCOPED_TRACE(kind);
  Rng rng(41);
  Layout layout(rng);
  world::SceneSpec scene;
  scene.objects.push_back(AtRandom(layout, rng, kind, false));
  world::World w(scene);
  Vec3 hole = assets::ToWorld(w.Object(1).pose, {off_material.x, off_material.y, 0});
  EXPECT_EQ(w.Execute(world::Action::Simple({hole.x, hole.y}, 0, {0.5, 0}, 0)).picked, 0);
  Vec3 grasp = GraspNow(w, 1);
  EXPECT_EQ(w.Execute(world::Action::Simple({grasp.x, grasp.y}, 0, {0.5, 0}, 0)).picked, 1);
}

TEST(CataloguePhysics, ARingPickedAtItsCentreHoldsNothing) {
  ASSERT_FALSE(assets::IsOnMaterial(assets::FindKind("ring"), 1.0, 0, 0));
  ExpectMissThenHold("ring", {0, 0});
}

TEST(CataloguePhysics, ALetterPickedInItsHoleHoldsNothing) {
  for (const char* letter : {"letter A", "letter R"}) {
    std::optional<Vec2> hole =
        PointBetweenStrokes(assets::FindKind(letter), 0.003, Enclosure::kHole);
    ASSERT_TRUE(hole) << letter << " has no hole 6 mm wide";
    ExpectMissThenHold(letter, *hole);
  }
}

TEST(CataloguePhysics, ALetterPickedBetweenItsStrokesHoldsNothing) {
  // T has no such gap: everything off its strokes is open to one side
  for (const char* letter :
       {"letter A", "letter E", "letter G", "letter M", "letter R", "letter V"}) {
    std::optional<Vec2> gap = PointBetweenStrokes(assets::FindKind(letter), 0.003, Enclosure::kGap);
    ASSERT_TRUE(gap) << letter << " has no gap 6 mm wide between its strokes";
    ExpectMissThenHold(letter, *gap);
  }
}

TEST(CatalogueRendering, EveryKindShowsOneColourOverItsTop) {
  // the top view of each kind alone in flat blue (no channel near saturation): the pixels of its
  // top face (its segmentation, one pixel in from the outline, where side faces and edges show)
  // are within a few grey levels of their median; where parts overlap they once rendered up to
  // ~18% brighter
  constexpr int kMaxLevels = 6;
  for (const std::string& kind : DraggedKinds()) {
    SCOPED_TRACE(kind);
    world::SceneSpec scene;
    scene.objects.push_back(MakeObject(kind, kind, "blue", {0.5, 0, 0}, 0, true));
    world::World w(scene);
    const world::View& top = w.Observe().top;
    Mask inside;
    cv::erode(top.segmentation == 1, inside, cv::Mat());
    cv::Mat grey;
    cv::cvtColor(top.rgb, grey, cv::COLOR_RGB2GRAY);
    std::vector<uint8_t> values;
    for (int r = 0; r < grey.rows; ++r) {
      for (int c = 0; c < grey.cols; ++c) {
        if (inside.at<uint8_t>(r, c)) values.push_back(grey.at<uint8_t>(r, c));
      }
    }
    ASSERT_FALSE(values.empty());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    int median = values[values.size() / 2];
    int brightest = *std::max_element(values.begin(), values.end());
    EXPECT_LE(brightest - median, kMaxLevels) << "median " << median;
  }
}

}  // namespace
}  // namespace i2a::tasks
