// Turns a SceneSpec into MJCF text plus the in-memory files it names (meshes and textures in
// MuJoCo's binary formats), ready for MuJoCo's virtual file system. Nothing touches the disk.
//
//   world::ModelFiles files = world::BuildModelFiles(scene, options);
//   // files.xml is the MJCF; files.files maps "obj3_part0.msh" -> bytes
#pragma once

#include <map>
#include <string>
#include <vector>

#include "i2a/world/scene.h"

namespace i2a::world {

struct WorldOptions {
  int scale = 1;            // image size is 128*scale x 256*scale
  double timestep = 0.002;  // physics step, seconds
  bool shadows = true;      // the directional light casts shadows (what pre-processing removes)
};

// The MJCF gives the compiler no room for contacts: it makes an mjData of its own and steps it
// once, and clearing room for hundreds of contacts there cost a third of loading a model. The
// room the scene needs is here instead, for the world to set on the model before it makes the
// mjData it simulates with (the sizes only bound what fits; they change no result). The world
// starts with `first_contacts` and grows the room when a step needs more, up to `contacts`.
struct ModelFiles {
  std::string xml;
  std::map<std::string, std::vector<uint8_t>> files;
  int first_contacts = 0;  // room for contacts to start with (mjModel::nconmax)
  int contacts = 0;        // the most room for contacts the scene may grow to
};

// room for constraint rows (mjModel::njmax) that `contacts` contacts need: 3 rows each (condim 3,
// elliptic cones) and some to spare
int ConstraintRows(int contacts);

// names used inside the model, shared by the builder and the world that reads the model back
inline constexpr const char* kSuctionBody = "suction";
inline constexpr const char* kSpatulaBody = "spatula";
inline constexpr const char* kTableGeom = "table";
std::string ObjectBodyName(size_t index);

// geom group that holds the invisible suction cup and spatula (never rendered, never ray-hit)
inline constexpr int kHiddenGroup = 5;

// The spatula's blade, VIMA's 0.05 x 0.005 x 0.11 collision box: 5 cm wide across the push,
// 5 mm thick along it, 11 cm tall. Its body frame sits at the middle of the blade's bottom edge,
// with x along the push.
inline constexpr double kBladeWidth = 0.05, kBladeThickness = 0.005, kBladeHeight = 0.11;

ModelFiles BuildModelFiles(const SceneSpec& scene, const WorldOptions& options);

}  // namespace i2a::world
