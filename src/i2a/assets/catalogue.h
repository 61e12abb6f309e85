// The object catalogue: every VIMA-Bench object kind, its shape and the facts tasks need.
//
// Each kind has VIMA's name ("letter A", "L-shaped block", "bowl", ...), a shape generated here
// as a union of convex parts (what renders is what collides), its declared size, rotational
// symmetry, profile, role, and footprint outline. Graspable points and an on-material test let
// oracles, perception and tests reason about where a suction cup can hold an object.
//
// Object frame: origin at the footprint centre (the centre of symmetry for symmetric kinds, the
// round body's centre for the pan, else the bounding box's centre), z = 0 at the bottom.
//
//   const assets::ObjectKind& heart = assets::FindKind("heart");
//   assets::Shape big = assets::KindShape(heart, 1.2);
//   Vec3 suction = assets::GraspPoint(heart, pose, 1.2);   // world frame, on the top surface
//   bool solid = assets::IsOnMaterial(heart, 1.0, 0.0, 0.01);
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "i2a/assets/geometry.h"
#include "i2a/assets/polygon.h"
#include "i2a/core/pose.h"

namespace i2a::assets {

// what a kind is for in a task
enum class Role {
  kDragged,  // moved by the robot (and distractors)
  kBase,     // fixed targets: containers and zones
  kProp,     // sweeping props, drawn but not touched
};

// VIMA's profiles, for "same profile" tasks
enum class Profile { kNone, kSquareLike, kCircleLike };

// how a base takes objects
enum class BaseType {
  kNone,    // not a base
  kHolder,  // a vessel with a floor and walls (bowl, container, pan)
  kZone,    // a flat area objects are put onto or inside (frame, square, pallet)
};

struct ObjectKind {
  std::string name;  // VIMA's name, as prompts say it
  Role role = Role::kDragged;
  Profile profile = Profile::kNone;
  BaseType base_type = BaseType::kNone;
  bool collides = true;  // false only for the visual-only sweeping props
  // smallest turn (radians) after which the object looks the same: 2 pi for none, 0 for any
  double symmetry = 2 * M_PI;
  Vec3 size;    // declared footprint (x, y) and height (z), metres, at scale 1
  Shape shape;  // at scale 1
  // the footprint seen from above: one convex counter-clockwise polygon per part, object frame
  std::vector<Polygon> outline;
  Vec2 footprint_min, footprint_max;  // bounding box of the outline in the object frame
  double radius = 0;                  // farthest footprint point from the origin
  // where a suction cup holds the object at scale 1 (object frame, on the top surface)
  Vec3 grasp_point;
};

// every kind, in catalogue order (dragged kinds, then bases, then props)
const std::vector<ObjectKind>& Kinds();
// every kind's name, in catalogue order
const std::vector<std::string>& KindNames();
// the kind of that name; throws InputError naming the unknown name and listing the known ones
const ObjectKind& FindKind(std::string_view name);

// the kind's shape scaled uniformly by `scale` (VIMA samples sizes within a range)
Shape KindShape(const ObjectKind& kind, double scale = 1.0);
// the kind built at another declared size (footprint x, y and height z): the sweeping props,
// which each task sizes its own way
Shape KindShapeOfSize(const ObjectKind& kind, const Vec3& size);
// the kind's footprint outline at that scale (object frame)
std::vector<Polygon> KindOutline(const ObjectKind& kind, double scale = 1.0);

// whether a vertical ray down through (x, y) in the object frame hits the object at that scale:
// false in a ring's hole or between a letter's strokes, true on a vessel's floor
bool IsOnMaterial(const ObjectKind& kind, double scale, double x, double y);
// the height of the object's top surface above (x, y) in the object frame, or nothing when the
// point is off the material
std::optional<double> TopSurfaceHeight(const ObjectKind& kind, double scale, double x, double y);

// a point on the top surface, on the material and as near the footprint's centroid as a suction
// cup can sit (a vessel's floor centre, a frame's strip), in the object frame
Vec3 GraspPointLocal(const ObjectKind& kind, double scale = 1.0);
// the same point in the world for an object whose frame is at `pose`
Vec3 GraspPoint(const ObjectKind& kind, const Pose& pose, double scale = 1.0);
// a point of the object frame at `pose` in the world
Vec3 ToWorld(const Pose& pose, const Vec3& local);

}  // namespace i2a::assets
