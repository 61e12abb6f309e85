#include "i2a/tasks/goals.h"

#include <cmath>

#include "i2a/assets/catalogue.h"
#include "i2a/tasks/sampling.h"

namespace i2a::tasks {

double DistXY(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool GoalMet(const Goal& g, const world::World& world, double yaw_eps) {
  world::ObjectState s = world.Object(g.object);
  if (DistXY(s.pose.position, g.target) >= g.pos_eps) return false;
  return !g.check_yaw || YawErrorModulo(s.yaw, g.yaw, g.symmetry) < yaw_eps;
}

namespace {

// the turn from `from` to `to` with the smallest magnitude among those that look the same
double SmallestTurn(double from, double to, double symmetry) {
  double d = AngleDiff(to, from);
  if (symmetry <= 0) return 0;
  if (symmetry < 2 * M_PI) {
    d = std::fmod(d, symmetry);
    if (d > symmetry / 2) d -= symmetry;
    if (d < -symmetry / 2) d += symmetry;
  }
  return d;
}

}  // namespace

world::Action MoveObjectAction(const world::World& world, int id, const Vec3& target,
                               std::optional<double> yaw) {
  const world::ObjectSpec& spec = world.scene().objects[id - 1];
  const assets::ObjectKind& kind = assets::FindKind(spec.kind);
  world::ObjectState s = world.Object(id);
  Vec3 grasp = assets::GraspPoint(kind, s.pose, spec.scale);
  double turn = yaw ? SmallestTurn(s.yaw, *yaw, kind.symmetry) : 0.0;
  Vec3 offset = Quat::FromYaw(turn).Rotate(grasp - s.pose.position);
  return world::Action::Simple({grasp.x, grasp.y}, 0, {target.x + offset.x, target.y + offset.y},
                               turn);
}

std::vector<Vec3> BoxCorners(const world::World& world, int id) {
  const world::ObjectSpec& spec = world.scene().objects[id - 1];
  const assets::ObjectKind& kind = assets::FindKind(spec.kind);
  double s = spec.scale;
  Pose pose = world.Object(id).pose;
  std::vector<Vec3> corners;
  for (double x : {kind.footprint_min.x, kind.footprint_max.x}) {
    for (double y : {kind.footprint_min.y, kind.footprint_max.y}) {
      for (double z : {0.0, kind.size.z}) corners.push_back(assets::ToWorld(pose, Vec3{x, y, z} * s));
    }
  }
  return corners;
}

bool AllCornersIn(const world::World& world, int id, const TableArea& area) {
  for (const Vec3& c : BoxCorners(world, id)) {
    if (!area.Contains(c.x, c.y)) return false;
  }
  return true;
}

bool AnyCornerIn(const world::World& world, int id, const TableArea& area) {
  for (const Vec3& c : BoxCorners(world, id)) {
    if (area.Contains(c.x, c.y)) return true;
  }
  return false;
}

int CountSwept(const EpisodeSpec& spec, const world::World& world) {
  int swept = 0;
  for (int id : spec.dragged) swept += AllCornersIn(world, id, spec.sweep->zone) ? 1 : 0;
  return swept;
}

std::optional<Vec3> FreeSpotFor(const world::World& world, int id, const std::vector<Vec3>& avoid,
                                double clear) {
  const world::ObjectSpec& me = world.scene().objects[id - 1];
  double r = FootprintRadius(me);
  Vec3 here = world.Object(id).pose.position;
  std::optional<Vec3> best;
  double best_d = 1e9;
  const world::Bounds& b = world::kBounds;
  for (double x = b.x_min + r; x <= b.x_max - r; x += 0.01) {
    for (double y = b.y_min + r; y <= b.y_max - r; y += 0.01) {
      Vec3 c{x, y, 0};
      bool ok = true;
      for (int other = 1; ok && other <= world.num_objects(); ++other) {
        if (other == id) continue;
        double ro = FootprintRadius(world.scene().objects[other - 1]);
        ok = DistXY(c, world.Object(other).pose.position) > r + ro + 0.01;
      }
      for (const Vec3& a : avoid) ok = ok && DistXY(c, a) > clear + r;
      double d = DistXY(c, here);
      if (ok && d < best_d) {
        best = c;
        best_d = d;
      }
    }
  }
  return best;
}

}  // namespace i2a::tasks
