// Tasks 12 sweep_without_exceeding ("Sweep {det} {swept_obj} into {bounds} without exceeding
// {constraint}.", L1 and L2) and 13 sweep_without_touching ("... without touching
// {constraint}.", L4), with the spatula. N = 1, 2 or 3 small blocks of texture T and N of another
// texture start in two piles beyond the open side of a visual-only three-sided rectangle; a
// visual-only line lies across the rectangle (12) or just outside its mouth (13). Exactly the
// number `det` says of the T blocks must end with every corner in the zone, no distractor
// corner may, and no T block may reach the line at any moment.
#include <algorithm>
#include <cmath>

#include "i2a/assets/catalogue.h"
#include "i2a/core/error.h"
#include "i2a/tasks/goals.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"
#include "i2a/world/workspace.h"

namespace i2a::tasks::internal {
namespace {

constexpr double kPropHeight = 0.002;
constexpr double kLineWidth = 0.04;
constexpr double kTargetSpread = 0.18;
// the swept block shown in the prompt, enlarged as VIMA shows it
constexpr double kPromptBlockScale = 7;
// a block's centre starts at least this far inside the workspace's far edge
constexpr double kEdgeMargin = 0.025;

// what differs between the two tasks
struct SweepGeometry {
  double rect_centre_x, rect_size_x, rect_size_y;  // world extents of the three-sided rectangle
  double line_length;                              // along y
  double line_x_min, line_x_max;                   // the line's centre x is drawn in this range
  double distractor_spread;
};

const SweepGeometry kExceeding{0.41, 0.27, 0.27, 0.3375, 0.3425, 0.437, 0.09};
const SweepGeometry kTouching{0.39, 0.172, 0.30, 0.1875, 0.496, 0.496, 0.18};

// the zone a block must be swept into, for a line centred at `line_x`
TableArea ZoneOf(const SweepGeometry& g, bool exceeding, double line_x) {
  double half_y = g.rect_size_y / 2;
  // 12: from just beyond the line to a little past the rectangle's mouth; 13: the rectangle
  if (exceeding) return {line_x + 0.035, 0.56, -half_y, half_y};
  return {g.rect_centre_x - g.rect_size_x / 2, g.rect_centre_x + g.rect_size_x / 2, -half_y,
          half_y};
}

// ---- the oracle: pushes planned on the true state ----

// planned paths keep this far from other objects, and a pushed block this far from the line
constexpr double kClearance = 0.006, kLineClearance = 0.015;
// blocks in the way are pushed aside to a spot in this range of x, on a grid of this step, this
// far from the way they were in
constexpr double kAsideXMin = 0.57, kAsideXMax = 0.73, kAsideStep = 0.03, kAsideFromPlan = 0.07;
// the blade goes down this far behind the block it pushes
constexpr double kGapBehind = 0.003;
// side lanes that lead around the line (their |y|), and where they start (their x)
constexpr double kLaneYs[] = {0.17, 0.21, 0.26};
constexpr double kLaneXs[] = {0.58, 0.64};
// slots in the zone are this far apart, and this far inside its edges beyond the block's radius;
// a slot is free when no other block's centre is within kSlotFree of it (a block swept into a
// slot ends a few millimetres off it, so its neighbours stay free)
constexpr double kSlotSpacing = 0.06, kSlotInset = 0.012, kSlotFree = 0.045;
// a clump with no clear way out is broken up by pushing a block this far
constexpr double kBreakUp = 0.06, kNudgeClearance = 0.002, kNudgeFromZone = 0.03;

Vec3 Flat(Vec3 v) { return {v.x, v.y, 0}; }

// the object's box reaches this far from its centre along unit direction `d`
double Extent(const world::World& world, int id, const Vec3& d) {
  Vec3 c = Flat(world.Object(id).pose.position);
  double e = 0;
  for (const Vec3& corner : BoxCorners(world, id)) {
    Vec3 v = Flat(corner) - c;
    e = std::max(e, v.x * d.x + v.y * d.y);
  }
  return e;
}

// points around the outline of the object's box seen from above, a few millimetres apart
std::vector<Vec3> OutlinePoints(const world::World& world, int id) {
  std::vector<Vec3> c = BoxCorners(world, id);
  // the bottom corners (x0 y0, x0 y1, x1 y0, x1 y1) in order around the box
  Vec3 ring[4] = {Flat(c[0]), Flat(c[2]), Flat(c[6]), Flat(c[4])};
  constexpr int kPerEdge = 8;
  std::vector<Vec3> out;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < kPerEdge; ++i) {
      out.push_back(ring[k] + (ring[(k + 1) % 4] - ring[k]) * (static_cast<double>(i) / kPerEdge));
    }
  }
  return out;
}

double PointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double len2 = ab.x * ab.x + ab.y * ab.y;
  double t = len2 > 0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0;
  return DistXY(p, a + ab * t);
}

double PointAreaDistance(const Vec3& p, const TableArea& area) {
  double dx = std::max({area.x_min - p.x, 0.0, p.x - area.x_max});
  double dy = std::max({area.y_min - p.y, 0.0, p.y - area.y_max});
  return std::hypot(dx, dy);
}

// The push that carries object `id`'s centre to `to`: the blade goes down just behind it and
// stops, kPushShort before pose1, with the block's back against its face.
world::Action PushAction(const world::World& world, int id, const Vec3& to) {
  Vec3 p = Flat(world.Object(id).pose.position);
  Vec3 d = (Flat(to) - p) * (1 / DistXY(to, p));
  double e = Extent(world, id, d);
  Vec3 pose0 = p - d * (e + world::kBladeThickness / 2 + kGapBehind - world::kPushLead);
  Vec3 pose1 = Flat(to) + d * (world::kPushShort - world::kBladeThickness / 2 - e);
  return world::Action::Simple({pose0.x, pose0.y}, 0, {pose1.x, pose1.y}, 0);
}

// a way for one block to the zone
struct Plan {
  int id = 0;
  Vec3 from;
  std::vector<Vec3> path;
  std::vector<int> blocking;  // blocks in the way
  double length = 0;
  // fewer blocks in the way, then fewer pushes, then a shorter way
  bool Better(const Plan& o) const {
    if (blocking.size() != o.blocking.size()) return blocking.size() < o.blocking.size();
    if (path.size() != o.path.size()) return path.size() < o.path.size();
    return length < o.length;
  }
};

// x of the layout's point at canonical x (the generator's layout), in the episode's layout
double LayoutX(const SweepRule& rule, double x) {
  const world::Bounds& b = world::kBounds;
  return rule.turned ? b.x_min + b.x_max - x : x;
}

bool IsDragged(const EpisodeSpec& spec, int id) {
  return std::find(spec.dragged.begin(), spec.dragged.end(), id) != spec.dragged.end();
}

class Sweep : public Task {
 public:
  explicit Sweep(bool exceeding)
      : exceeding_(exceeding),
        geometry_(exceeding ? kExceeding : kTouching),
        info_(exceeding
                  ? TaskInfo{"sweep_without_exceeding", 12,
                             "Sweep {det} {swept_obj} into {bounds} without exceeding "
                             "{constraint}.",
                             8,
                             {assets::Level::kL1, assets::Level::kL2}}
                  : TaskInfo{"sweep_without_touching", 13,
                             "Sweep {det} {swept_obj} into {bounds} without touching "
                             "{constraint}.",
                             14,
                             {assets::Level::kL4}}) {}

  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout&) {
      const SweepGeometry& g = geometry_;
      spec.scene.end_effector = world::EndEffector::kSpatula;
      int n = static_cast<int>(rng.Weighted({0.5, 0.25, 0.25})) + 1;
      std::string texture = rng.Choice(sets.dragged_textures);
      std::string other = DrawOther(rng, sets.dragged_textures, texture);
      std::vector<Vec3> piles = {{0.57, -0.22, 0}, {0.58, 0.03, 0}};
      rng.Shuffle(piles);
      for (int i = 0; i < n; ++i) {
        spec.dragged.push_back(AddBlock(spec, rng, "swept_obj_" + std::to_string(i), texture,
                                        piles[0], kTargetSpread));
      }
      for (int i = 0; i < n; ++i) {
        spec.distractors.push_back(AddBlock(spec, rng, "distractor_" + std::to_string(i), other,
                                            piles[1], g.distractor_spread));
      }
      double line_x = g.line_x_min == g.line_x_max ? g.line_x_min
                                                    : rng.Uniform(g.line_x_min, g.line_x_max);
      std::string bounds_texture = rng.Choice(sets.base_textures);
      std::string line_texture = DrawOther(rng, sets.base_textures, bounds_texture);
      // the rectangle is built open towards +y: turned a quarter clockwise, it opens to +x
      world::ObjectSpec bounds = MakeObject("bounds", "three-sided rectangle", bounds_texture,
                                            {g.rect_centre_x, 0, 0}, -M_PI / 2, true);
      bounds.shape = assets::KindShapeOfSize(assets::FindKind(bounds.kind),
                                             {g.rect_size_y, g.rect_size_x, kPropHeight});
      world::ObjectSpec line =
          MakeObject("constraint", "line", line_texture, {line_x, 0, 0}, M_PI / 2, true);
      line.shape = assets::KindShapeOfSize(assets::FindKind(line.kind),
                                           {g.line_length, kLineWidth, kPropHeight});
      AddObject(spec, bounds);
      AddObject(spec, line);

      // det: every word whose number is at most N, and "all"
      std::vector<std::pair<std::string, int>> dets = {{"any", 1}, {"one", 1}};
      if (n >= 2) dets.push_back({"two", 2});
      if (n >= 3) dets.push_back({"three", 3});
      dets.push_back({"all", n});
      auto [det, count] = rng.Choice(dets);
      spec.prompt = ReplaceToken(spec.prompt, "{det}", det);
      spec.words = {{"det", det}};

      world::ObjectSpec shown = spec.scene.objects[spec.dragged[0] - 1];
      shown.scale = kPromptBlockScale;
      shown.shape = assets::KindShape(assets::FindKind(shown.kind), kPromptBlockScale);
      spec.placeholders = {ObjectPlaceholder("swept_obj", shown),
                           ObjectPlaceholder("bounds", bounds),
                           ObjectPlaceholder("constraint", line)};
      bool plural = det == "all" ? n > 1 : count > 1;
      std::string swept = Describe(shown) + (plural ? "s" : "");
      spec.language = ReplaceToken(
          FillTemplate(spec.prompt, {spec.placeholders[1], spec.placeholders[2]}), "{swept_obj}",
          swept);

      SweepRule rule;
      rule.zone = ZoneOf(g, exceeding_, line_x);
      rule.line = {line_x - kLineWidth / 2, line_x + kLineWidth / 2, -g.line_length / 2,
                   g.line_length / 2};
      rule.count = count;
      rule.line_failure = exceeding_ ? "exceeded the line" : "touched the line";
      spec.sweep = rule;
    });
  }

  // Pushes a distractor that starts in the zone out, then sweeps the blocks still needed one push
  // at a time: of the unswept targets, the one whose
  // path to a free slot of the zone is the fewest and shortest pushes, straight or around the
  // line by a side lane, with the block kept off the line. When every such path meets other
  // blocks, a straight way that meets only targets still needed sweeps them along; else the
  // first block in the way is pushed aside to a free spot first, or, with no clear way to one,
  // nudged a few centimetres where it meets nothing.
  std::optional<world::Action> Oracle(const EpisodeSpec& spec, const world::World& world,
                                      const Progress&) const override {
    const SweepRule& rule = *spec.sweep;
    if (CountSwept(spec, world) >= rule.count) return std::nullopt;
    // a distractor can start with a corner in the zone (VIMA's pile reaches into it): out first
    for (int d : spec.distractors) {
      if (!AnyCornerIn(world, d, rule.zone)) continue;
      if (std::optional<Vec3> spot = AsideSpot(spec, world, d, Plan{})) {
        return PushAction(world, d, *spot);
      }
    }
    std::vector<Plan> plans;
    for (int id : spec.dragged) {
      if (AllCornersIn(world, id, rule.zone)) continue;
      Vec3 from = Flat(world.Object(id).pose.position);
      for (const Vec3& slot : FreeSlots(spec, world, id)) {
        for (std::vector<Vec3> path : Paths(rule, from, slot)) {
          PathCheck check = CheckPath(spec, world, id, from, path);
          // a block already swept stays where it is
          bool meets_swept = std::any_of(check.blocking.begin(), check.blocking.end(), [&](int b) {
            return IsDragged(spec, b) && AllCornersIn(world, b, rule.zone);
          });
          if (check.on_line || meets_swept) continue;
          Plan plan{id, from, path, check.blocking, 0};
          Vec3 at = from;
          for (const Vec3& p : path) plan.length += DistXY(at, p), at = p;
          plans.push_back(plan);
        }
      }
    }
    std::stable_sort(plans.begin(), plans.end(),
                     [](const Plan& a, const Plan& b) { return a.Better(b); });
    if (!plans.empty() && plans.front().blocking.empty()) {
      return PushAction(world, plans.front().id, plans.front().path.front());
    }
    // a way that meets only targets still needed, all ahead of the block (not where the blade
    // comes down behind it), sweeps them along
    int need = rule.count - CountSwept(spec, world);
    for (const Plan& plan : plans) {
      Vec3 d = plan.path.front() - plan.from;
      auto ahead = [&](int b) {
        Vec3 v = Flat(world.Object(b).pose.position) - plan.from;
        return v.x * d.x + v.y * d.y > 0;
      };
      bool all_needed = static_cast<int>(plan.blocking.size()) + 1 <= need &&
                        std::all_of(plan.blocking.begin(), plan.blocking.end(),
                                    [&](int b) { return IsDragged(spec, b) && ahead(b); });
      if (all_needed && plan.path.size() == 1) {
        return PushAction(world, plan.id, plan.path.front());
      }
    }
    for (const Plan& plan : plans) {
      int in_the_way = plan.blocking.front();
      if (std::optional<Vec3> spot = AsideSpot(spec, world, in_the_way, plan)) {
        return PushAction(world, in_the_way, *spot);
      }
    }
    if (plans.empty()) return std::nullopt;
    // no block in the way has a clear way to a spot aside: nudge it (or else the block it stands
    // in the way of) a few centimetres in the first of eight directions that meets nothing,
    // keeping a target off the line and out of the zone; or else push it straight away
    const Plan& plan = plans.front();
    int in_the_way = plan.blocking.front();
    Vec3 there = Flat(world.Object(in_the_way).pose.position);
    Vec3 away = (there - plan.from) * (1 / std::max(1e-6, DistXY(there, plan.from)));
    for (int id : {in_the_way, plan.id}) {
      Vec3 at = Flat(world.Object(id).pose.position);
      for (int k = 0; k < 8; ++k) {
        Vec3 to = at + Quat::FromYaw(k * M_PI / 4).Rotate(away) * kBreakUp;
        PathCheck check = CheckPath(spec, world, id, at, {to}, kNudgeClearance);
        if (check.blocking.empty() && !(IsDragged(spec, id) && check.on_line) &&
            PointAreaDistance(to, rule.zone) > kNudgeFromZone &&
            world::kBounds.ContainsXY(to.x, to.y)) {
          return PushAction(world, id, to);
        }
      }
    }
    return PushAction(world, in_the_way, there + away * kBreakUp);
  }

 private:
  int AddBlock(EpisodeSpec& spec, Rng& rng, const std::string& name, const std::string& texture,
               const Vec3& pile, double spread) const {
    world::ObjectSpec o = MakeObject(name, "small block", texture, {}, 0, false);
    double clear = 2 * FootprintRadius(o) + 0.002;
    // blocks do not start overlapping, nor so near the workspace's far edge that no push could
    // start behind them (VIMA's piles reach 1 cm beyond it)
    for (int attempt = 0; attempt < 100; ++attempt) {
      Vec3 p{pile.x + rng.Uniform(0, spread), pile.y + rng.Uniform(0, spread), 0};
      bool free = p.x <= world::kBounds.x_max - kEdgeMargin;
      for (const world::ObjectSpec& other : spec.scene.objects) {
        free = free && DistXY(other.position, p) >= clear;
      }
      if (free) {
        o.position = p;
        return AddObject(spec, o);
      }
    }
    throw ResampleNeeded{};
  }

  // block centres in the zone, a grid inside it, that no other block occupies
  std::vector<Vec3> FreeSlots(const EpisodeSpec& spec, const world::World& world, int id) const {
    const TableArea& z = spec.sweep->zone;
    double inset = FootprintRadius(world.scene().objects[id - 1]) + kSlotInset;
    std::vector<double> xs = Spaced(z.x_min + inset, z.x_max - inset);
    std::vector<double> ys = Spaced(z.y_min + inset, z.y_max - inset);
    std::vector<Vec3> slots;
    for (double x : xs) {
      for (double y : ys) {
        Vec3 s{x, y, 0};
        bool free = true;
        for (int other = 1; other <= world.num_objects(); ++other) {
          if (other == id || world.scene().objects[other - 1].fixed) continue;
          free = free && DistXY(world.Object(other).pose.position, s) >= kSlotFree;
        }
        if (free) slots.push_back(s);
      }
    }
    return slots;
  }

  // points from lo to hi about kSlotSpacing apart, centred when only one fits
  static std::vector<double> Spaced(double lo, double hi) {
    if (hi <= lo) return {(lo + hi) / 2};
    int n = static_cast<int>(std::floor((hi - lo) / kSlotSpacing)) + 1;
    double start = (lo + hi) / 2 - (n - 1) * kSlotSpacing / 2;
    std::vector<double> out;
    for (int i = 0; i < n; ++i) out.push_back(start + i * kSlotSpacing);
    return out;
  }

  // ways to the slot: straight, or by a side lane (down the lane, then across into the slot)
  static std::vector<std::vector<Vec3>> Paths(const SweepRule& rule, const Vec3& from,
                                              const Vec3& slot) {
    std::vector<std::vector<Vec3>> out = {{slot}};
    for (double lane_y : kLaneYs) {
      for (double lane : {lane_y, -lane_y}) {
        for (double lane_x : kLaneXs) {
          // the lane starts at lane_x, or where the block is when that is farther out
          double x = LayoutX(rule, lane_x);
          Vec3 enter{rule.turned ? std::min(from.x, x) : std::max(from.x, x), lane, 0};
          Vec3 across{slot.x, lane, 0};
          out.push_back(Pruned(from, {enter, slot}));
          out.push_back(Pruned(from, {enter, across, slot}));
        }
      }
    }
    return out;
  }

  // the path without waypoints that stand where the previous point is
  static std::vector<Vec3> Pruned(const Vec3& from, const std::vector<Vec3>& path) {
    std::vector<Vec3> out;
    Vec3 at = from;
    for (const Vec3& p : path) {
      if (DistXY(at, p) < 0.01) continue;
      out.push_back(p);
      at = p;
    }
    return out;
  }

  struct PathCheck {
    bool on_line = false;       // the pushed block would come near the line
    std::vector<int> blocking;  // other blocks the blade or the block would meet
  };

  // what pushing `id` along the path meets: other blocks, and the line
  static PathCheck CheckPath(const EpisodeSpec& spec, const world::World& world, int id, Vec3 at,
                             const std::vector<Vec3>& path, double clearance = kClearance) {
    PathCheck check;
    double r = FootprintRadius(world.scene().objects[id - 1]);
    double reach = std::max(world::kBladeWidth / 2, r);
    bool first = true;
    for (const Vec3& to : path) {
      Vec3 d = (to - at) * (1 / DistXY(to, at));
      // the band the blade and the block sweep, from the blade's back face to the block's front;
      // behind the blade only what it would come down on counts
      double e = first ? Extent(world, id, d) : r;
      Vec3 back = at - d * (e + kGapBehind + world::kBladeThickness);
      double length = DistXY(to, back) + e;
      for (int other = 1; other <= world.num_objects(); ++other) {
        if (other == id || world.scene().objects[other - 1].fixed) continue;
        bool meets = false;
        for (const Vec3& point : OutlinePoints(world, other)) {
          Vec3 v = point - back;
          double along = v.x * d.x + v.y * d.y;
          double across = std::abs(v.x * d.y - v.y * d.x);
          if (along < 0) {
            meets = meets || (along > -clearance && across < world::kBladeWidth / 2 + clearance);
          } else {
            double beyond = std::max(0.0, along - length);
            meets = meets || std::hypot(beyond, across) < reach + clearance;
          }
        }
        bool counted = std::find(check.blocking.begin(), check.blocking.end(), other) !=
                       check.blocking.end();
        if (meets && !counted) check.blocking.push_back(other);
      }
      // the block's own way stays off the line
      for (double t = 0; t <= 1; t += 0.02) {
        check.on_line = check.on_line ||
                        PointAreaDistance(at + (to - at) * t, spec.sweep->line) < r + kLineClearance;
      }
      at = to;
      first = false;
    }
    return check;
  }

  // a free spot beyond the zone for block `id`, away from the plan's way, that it can be pushed
  // to without meeting anything; the nearest such
  static std::optional<Vec3> AsideSpot(const EpisodeSpec& spec, const world::World& world, int id,
                                       const Plan& plan) {
    Vec3 here = Flat(world.Object(id).pose.position);
    std::optional<Vec3> best;
    for (double x = kAsideXMin; x <= kAsideXMax; x += kAsideStep) {
      for (double y = world::kBounds.y_min + 0.05; y <= world::kBounds.y_max - 0.05;
           y += kAsideStep) {
        Vec3 spot{LayoutX(*spec.sweep, x), y, 0};
        if (DistXY(spot, here) < 0.01 || (best && DistXY(spot, here) >= DistXY(*best, here))) {
          continue;
        }
        // out of the zone, with room to spare
        bool free = PointAreaDistance(spot, spec.sweep->zone) >= 2 * FootprintRadius(
                                                                      world.scene().objects[id - 1]);
        for (int other = 1; free && other <= world.num_objects(); ++other) {
          if (other == id || world.scene().objects[other - 1].fixed) continue;
          free = DistXY(world.Object(other).pose.position, spot) >= kSlotSpacing;
        }
        Vec3 at = plan.from;
        for (const Vec3& p : plan.path) {
          free = free && PointSegmentDistance(spot, at, p) >= kAsideFromPlan;
          at = p;
        }
        if (!free) continue;
        PathCheck check = CheckPath(spec, world, id, here, {spot});
        // only a target must keep off the line
        if (check.blocking.empty() && !(check.on_line && IsDragged(spec, id))) best = spot;
      }
    }
    return best;
  }

  bool exceeding_;
  SweepGeometry geometry_;
  TaskInfo info_;
};

}  // namespace

std::unique_ptr<Task> MakeSweepWithoutExceeding() { return std::make_unique<Sweep>(true); }
std::unique_ptr<Task> MakeSweepWithoutTouching() { return std::make_unique<Sweep>(false); }

}  // namespace i2a::tasks::internal

namespace i2a::tasks {

void TurnSweepLayout(EpisodeSpec& spec) {
  if (!spec.sweep) throw InputError("only a sweeping task's layout turns, not " + spec.task + "'s");
  if (spec.sweep->turned) throw InputError("the sweep layout is turned already");
  const world::Bounds& b = world::kBounds;
  auto turn = [&](world::ObjectSpec& o) {
    o.position = {b.x_min + b.x_max - o.position.x, -o.position.y, o.position.z};
    o.yaw += M_PI;
  };
  for (world::ObjectSpec& o : spec.scene.objects) turn(o);
  // the prompt's pictures of the zone and the line show them as they lie
  for (Placeholder& p : spec.placeholders) {
    if (p.name != "swept_obj") {
      for (world::ObjectSpec& o : p.scene.objects) o.yaw += M_PI;
    }
  }
  auto turn_area = [&](TableArea& a) {
    a = {b.x_min + b.x_max - a.x_max, b.x_min + b.x_max - a.x_min, -a.y_max, -a.y_min};
  };
  turn_area(spec.sweep->zone);
  turn_area(spec.sweep->line);
  spec.sweep->turned = true;
}

}  // namespace i2a::tasks
