#include "i2a/assets/partitions.h"

#include <algorithm>
#include <span>

#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

NameList List(std::span<const std::string_view> names) {
  return NameList(names.begin(), names.end());
}

// VIMA's training texture sets (train.yaml color_set_1 and color_set_2)
constexpr std::string_view kTrainDraggedTextures[] = {
    "red",
    "green",
    "yellow",
    "granite",
    "polka dot",
    "tiger",
    "rainbow",
    "red and yellow stripe",
    "yellow and green stripe",
    "red and yellow polka dot",
    "red and green polka dot",
    "red and blue polka dot",
    "yellow and blue polka dot",
    "green and blue polka dot",
    "red swirl",
    "green swirl",
    "red paisley",
    "yellow paisley",
    "green paisley",
};

constexpr std::string_view kTrainBaseTextures[] = {
    "blue",
    "purple",
    "cyan",
    "olive",
    "tiles",
    "wooden",
    "plastic",
    "checkerboard",
    "red and blue stripe",
    "yellow and blue stripe",
    "red and purple stripe",
    "yellow and purple stripe",
    "green and purple stripe",
    "blue and purple stripe",
    "yellow and purple polka dot",
    "green and purple polka dot",
    "blue and purple polka dot",
    "purple swirl",
    "blue swirl",
    "blue paisley",
};

constexpr std::string_view kTrainDraggedObjects[] = {
    "letter A", "letter E", "letter G", "letter M", "letter T", "letter V", "block",
    "cross",    "triangle", "flower",   "heart",    "ring",     "pentagon", "L-shaped block",
};
constexpr std::string_view kTrainAsymmetric[] = {"letter A", "letter E",      "letter G",
                                                 "letter M", "letter T",      "letter V",
                                                 "heart",    "L-shaped block"};
constexpr std::string_view kTrainBaseObjects[] = {"bowl", "frame", "container", "square"};

constexpr std::string_view kNovelDraggedObjects[] = {"letter R", "diamond", "hexagon", "round",
                                                     "star"};
constexpr std::string_view kNovelAsymmetric[] = {"letter R"};
constexpr std::string_view kNovelBaseObjects[] = {"pallet", "pan"};

// VIMA's texture encyclopedia without the dark variants, in its order: images, stripes,
// polka dots, swirls, paisleys, flat colours
constexpr std::string_view kVimaTextureOrder[] = {
    "brick",
    "tiles",
    "wooden",
    "granite",
    "plastic",
    "polka dot",
    "checkerboard",
    "tiger",
    "magma",
    "rainbow",
    "red and yellow stripe",
    "red and green stripe",
    "red and blue stripe",
    "red and purple stripe",
    "yellow and green stripe",
    "yellow and blue stripe",
    "yellow and purple stripe",
    "green and blue stripe",
    "green and purple stripe",
    "blue and purple stripe",
    "red and yellow polka dot",
    "red and green polka dot",
    "red and blue polka dot",
    "red and purple polka dot",
    "yellow and green polka dot",
    "yellow and blue polka dot",
    "yellow and purple polka dot",
    "green and blue polka dot",
    "green and purple polka dot",
    "blue and purple polka dot",
    "red swirl",
    "yellow swirl",
    "green swirl",
    "blue swirl",
    "purple swirl",
    "red paisley",
    "yellow paisley",
    "green paisley",
    "blue paisley",
    "purple paisley",
    "blue",
    "red",
    "green",
    "orange",
    "yellow",
    "purple",
    "pink",
    "cyan",
    "olive",
};

constexpr std::string_view kLevelTasksL4[] = {"novel_adj_and_noun", "follow_motion",
                                              "sweep_without_touching", "same_texture"};

// The task defaults L3 falls back to, as VIMA's task classes define them when a partition gives
// no texture list: a task with a base object splits the encyclopedia in two, the first
// int(49 / 2) = 24 textures for dragged objects and the other 25 for bases; a task without a
// base draws dragged objects from all 49. Together they cover the 10 textures that L1 and L2
// never use (brick, magma, red and green stripe, green and blue stripe and red and purple polka
// dot fall in the first half; yellow and green polka dot, yellow swirl, purple paisley, orange and
// pink in the second).
void SetDefaultTextures(LevelSets& sets) {
  NameList all = List(kVimaTextureOrder);
  auto half = all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2);
  sets.dragged_textures.assign(all.begin(), half);
  sets.base_textures.assign(half, all.end());
  sets.dragged_textures_without_base = all;
}

LevelSets TrainingObjects(Level level) {
  LevelSets s;
  s.level = level;
  s.dragged_objects = List(kTrainDraggedObjects);
  s.asymmetric_dragged_objects = List(kTrainAsymmetric);
  s.base_objects = List(kTrainBaseObjects);
  return s;
}

std::vector<LevelSets> BuildLevels() {
  // L1: training objects and textures in new placements
  LevelSets l1 = TrainingObjects(Level::kL1);
  l1.dragged_textures = List(kTrainDraggedTextures);
  l1.base_textures = List(kTrainBaseTextures);
  l1.dragged_textures_without_base = l1.dragged_textures;

  // L2: the same objects with the two texture sets swapped
  LevelSets l2 = TrainingObjects(Level::kL2);
  l2.dragged_textures = List(kTrainBaseTextures);
  l2.base_textures = List(kTrainDraggedTextures);
  l2.dragged_textures_without_base = l2.dragged_textures;

  // L3: novel objects; pick_in_order_then_restore uses the pallet alone
  LevelSets l3;
  l3.level = Level::kL3;
  l3.dragged_objects = List(kNovelDraggedObjects);
  l3.asymmetric_dragged_objects = List(kNovelAsymmetric);
  l3.base_objects = List(kNovelBaseObjects);
  l3.base_objects_by_task["pick_in_order_then_restore"] = {"pallet"};
  SetDefaultTextures(l3);

  // L4: novel tasks, each with its own objects; textures as the task defaults of L3
  LevelSets l4;
  l4.level = Level::kL4;
  l4.tasks = List(kLevelTasksL4);
  l4.objects_from_task = true;
  SetDefaultTextures(l4);

  return {l1, l2, l3, l4};
}

}  // namespace

const NameList& LevelSets::BaseObjectsFor(std::string_view task) const {
  auto it = base_objects_by_task.find(task);
  return it == base_objects_by_task.end() ? base_objects : it->second;
}

const LevelSets& LevelPartition(Level level) {
  static const std::vector<LevelSets>* levels = new std::vector<LevelSets>(BuildLevels());
  return levels->at(static_cast<size_t>(level) - 1);
}

Level ParseLevel(std::string_view text) {
  for (Level l : {Level::kL1, Level::kL2, Level::kL3, Level::kL4}) {
    if (text == LevelName(l)) return l;
  }
  throw InputError("level must be one of L1, L2, L3, L4, got '" + std::string(text) + "'");
}

std::string LevelName(Level level) {
  // built by insertion: GCC 12 warns falsely (-Wrestrict) about "L" + std::string
  std::string name = std::to_string(static_cast<int>(level));
  name.insert(name.begin(), 'L');
  return name;
}

const NameList& VimaTextureOrder() {
  static const NameList* order = new NameList(List(kVimaTextureOrder));
  return *order;
}

const NameList& NovelTextures() {
  static const NameList* novel = [] {
    auto* out = new NameList;
    auto in = [](std::span<const std::string_view> list, std::string_view t) {
      return std::find(list.begin(), list.end(), t) != list.end();
    };
    for (std::string_view t : kVimaTextureOrder) {
      if (!in(kTrainDraggedTextures, t) && !in(kTrainBaseTextures, t)) out->emplace_back(t);
    }
    return out;
  }();
  return *novel;
}

}  // namespace i2a::assets
