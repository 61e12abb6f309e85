// What a world is built from: the objects on the table, their shapes, looks and poses.
//
// Tasks sample a SceneSpec; world::World turns it into a MuJoCo model. Object ids are the
// positions in `objects` plus one (0 means "no object": the table or empty space), and the same
// ids fill the segmentation images.
//
//   world::SceneSpec scene;
//   scene.objects.push_back({.name = "box", .kind = "block",
//                            .shape = assets::MakeBox({0.07, 0.07, 0.07}), .texture = "red",
//                            .position = {0.5, 0.1, 0}, .yaw = 0.3});
#pragma once

#include <string>
#include <vector>

#include "i2a/assets/geometry.h"
#include "i2a/core/pose.h"

namespace i2a::world {

struct ObjectSpec {
  std::string name;      // unique in the scene, e.g. "dragged_obj_0"
  std::string kind;      // catalogue kind, e.g. "letter R" (for records and descriptions)
  assets::Shape shape;   // in the shape frame: footprint centred at the origin, bottom at z = 0
  double scale = 1;      // the catalogue scale `shape` was made at
  std::string texture;   // a name from assets::TextureNames()
  Vec3 position;         // world xy of the footprint centre; z of the bottom (0 = on the table)
  double yaw = 0;        // radians, about world z
  bool fixed = false;    // bases are fixed; dragged objects and distractors are movable
  bool collides = true;  // false for visual-only props (sweeping boundaries)
};

// the tool the robot holds, chosen by the task as VIMA's tasks choose it: every action of an
// episode is a suction pick-and-place, or (the sweeping tasks) a push of the spatula's blade
enum class EndEffector { kSuction, kSpatula };

struct SceneSpec {
  std::vector<ObjectSpec> objects;
  EndEffector end_effector = EndEffector::kSuction;
  bool table = true;  // false renders objects on black, for prompt assets
  // multi-part objects will be stacked on each other: room for more contacts (slower loads)
  bool stacked = false;
};

// object id of objects[i]
inline int ObjectId(size_t index) { return static_cast<int>(index) + 1; }

}  // namespace i2a::world
