// VIMA-Bench's generalisation levels as data: which object kinds and textures a task may draw
// from at each level (L1 placement, L2 combinatorial, L3 novel object, L4 novel task).
//
// Names are the catalogue's kind names and the texture catalogue's texture names. A task with a
// base object draws dragged objects from `dragged_textures` and bases from `base_textures`; a
// task without one (rotate, rearrange, ...) draws from `dragged_textures_without_base`.
//
//   const assets::LevelSets& sets = assets::LevelPartition(assets::ParseLevel("L2"));
//   const std::string& kind = rng.Choice(sets.dragged_objects);
//   const auto& bases = sets.BaseObjectsFor("pick_in_order_then_restore");
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace i2a::assets {

enum class Level { kL1 = 1, kL2 = 2, kL3 = 3, kL4 = 4 };

using NameList = std::vector<std::string>;

struct LevelSets {
  Level level = Level::kL1;
  NameList dragged_objects;
  NameList asymmetric_dragged_objects;  // the subset rotation tasks use
  NameList base_objects;
  NameList dragged_textures;               // tasks with a base object
  NameList base_textures;                  // tasks with a base object
  NameList dragged_textures_without_base;  // tasks without a base object
  // tasks whose base objects differ from `base_objects` at this level
  std::map<std::string, NameList, std::less<>> base_objects_by_task;
  // L4 only: the tasks evaluated at this level (empty: every task). L4 sets no lists of its own:
  // its tasks sample from their own defaults, which they define
  NameList tasks;
  bool objects_from_task = false;

  // the base objects `task` may use at this level
  const NameList& BaseObjectsFor(std::string_view task) const;
};

// the sets of that level
const LevelSets& LevelPartition(Level level);
// "L1" .. "L4"; throws InputError naming the bad value and the accepted ones
Level ParseLevel(std::string_view text);
// "L1" .. "L4"
std::string LevelName(Level level);

// the 49 regular textures in VIMA's catalogue order (the order its default lists are cut from)
const NameList& VimaTextureOrder();
// the 10 regular textures that neither L1 nor L2 uses
const NameList& NovelTextures();

}  // namespace i2a::assets
