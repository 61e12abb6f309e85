#include "i2a/assets/partitions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAreArray;

// the lists of VIMA.md, written out
const NameList kDraggedTextures = {"red",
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
                                   "green paisley"};
const NameList kBaseTextures = {"blue",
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
                                "blue paisley"};
const NameList kDraggedObjects = {"letter A", "letter E", "letter G", "letter M",      "letter T",
                                  "letter V", "block",    "cross",    "triangle",      "flower",
                                  "heart",    "ring",     "pentagon", "L-shaped block"};
const NameList kAsymmetric = {"letter A", "letter E", "letter G", "letter M",
                              "letter T", "letter V", "heart",    "L-shaped block"};
const NameList kBaseObjects = {"bowl", "frame", "container", "square"};
const NameList kNovelTextures = {"brick",
                                 "magma",
                                 "orange",
                                 "pink",
                                 "red and green stripe",
                                 "green and blue stripe",
                                 "red and purple polka dot",
                                 "yellow and green polka dot",
                                 "yellow swirl",
                                 "purple paisley"};

TEST(Partitions, TrainingSetsAreVimasForL1) {
  const LevelSets& l1 = LevelPartition(Level::kL1);
  EXPECT_EQ(l1.level, Level::kL1);
  EXPECT_EQ(l1.dragged_objects, kDraggedObjects);
  EXPECT_EQ(l1.asymmetric_dragged_objects, kAsymmetric);
  EXPECT_EQ(l1.base_objects, kBaseObjects);
  EXPECT_EQ(l1.dragged_textures, kDraggedTextures);
  EXPECT_EQ(l1.base_textures, kBaseTextures);
  EXPECT_EQ(l1.dragged_textures_without_base, kDraggedTextures);
  EXPECT_EQ(kDraggedTextures.size(), 19u);
  EXPECT_EQ(kBaseTextures.size(), 20u);
  EXPECT_TRUE(l1.tasks.empty());
  EXPECT_FALSE(l1.objects_from_task);
}

TEST(Partitions, L2SwapsTheTextureSets) {
  const LevelSets& l2 = LevelPartition(Level::kL2);
  EXPECT_EQ(l2.dragged_objects, kDraggedObjects);
  EXPECT_EQ(l2.asymmetric_dragged_objects, kAsymmetric);
  EXPECT_EQ(l2.base_objects, kBaseObjects);
  EXPECT_EQ(l2.dragged_textures, kBaseTextures);
  EXPECT_EQ(l2.base_textures, kDraggedTextures);
  EXPECT_EQ(l2.dragged_textures_without_base, kBaseTextures);
}

TEST(Partitions, L3HasNovelObjectsAndTheTaskDefaultTextures) {
  const LevelSets& l3 = LevelPartition(Level::kL3);
  EXPECT_THAT(l3.dragged_objects, ElementsAre("letter R", "diamond", "hexagon", "round", "star"));
  EXPECT_THAT(l3.asymmetric_dragged_objects, ElementsAre("letter R"));
  EXPECT_THAT(l3.base_objects, ElementsAre("pallet", "pan"));
  EXPECT_THAT(l3.BaseObjectsFor("pick_in_order_then_restore"), ElementsAre("pallet"));
  EXPECT_THAT(l3.BaseObjectsFor("visual_manipulation"), ElementsAre("pallet", "pan"));
  // VIMA's defaults: the first 24 textures of its encyclopedia for dragged objects, the other
  // 25 for bases, all 49 when a task has no base
  EXPECT_THAT(
      l3.dragged_textures,
      ElementsAre("brick", "tiles", "wooden", "granite", "plastic", "polka dot", "checkerboard",
                  "tiger", "magma", "rainbow", "red and yellow stripe", "red and green stripe",
                  "red and blue stripe", "red and purple stripe", "yellow and green stripe",
                  "yellow and blue stripe", "yellow and purple stripe", "green and blue stripe",
                  "green and purple stripe", "blue and purple stripe", "red and yellow polka dot",
                  "red and green polka dot", "red and blue polka dot", "red and purple polka dot"));
  EXPECT_THAT(
      l3.base_textures,
      ElementsAre("yellow and green polka dot", "yellow and blue polka dot",
                  "yellow and purple polka dot", "green and blue polka dot",
                  "green and purple polka dot", "blue and purple polka dot", "red swirl",
                  "yellow swirl", "green swirl", "blue swirl", "purple swirl", "red paisley",
                  "yellow paisley", "green paisley", "blue paisley", "purple paisley", "blue",
                  "red", "green", "orange", "yellow", "purple", "pink", "cyan", "olive"));
  EXPECT_EQ(l3.dragged_textures_without_base, VimaTextureOrder());
}

TEST(Partitions, L3DefaultsIncludeTheTenNovelTextures) {
  EXPECT_THAT(NovelTextures(), UnorderedElementsAreArray(kNovelTextures));
  const LevelSets& l3 = LevelPartition(Level::kL3);
  for (const std::string& t : kNovelTextures) {
    EXPECT_TRUE(std::count(l3.dragged_textures.begin(), l3.dragged_textures.end(), t) +
                    std::count(l3.base_textures.begin(), l3.base_textures.end(), t) ==
                1)
        << t;
  }
}

TEST(Partitions, VimaTextureOrderHoldsTheFortyNineRegularTextures) {
  const NameList& all = VimaTextureOrder();
  EXPECT_EQ(all.size(), 49u);
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), 49u);
  // the training sets and the novel ones split the 49 exactly
  NameList joined = kDraggedTextures;
  joined.insert(joined.end(), kBaseTextures.begin(), kBaseTextures.end());
  joined.insert(joined.end(), kNovelTextures.begin(), kNovelTextures.end());
  EXPECT_THAT(all, UnorderedElementsAreArray(joined));
}

TEST(Partitions, L4IsTheFourNovelTasks) {
  const LevelSets& l4 = LevelPartition(Level::kL4);
  EXPECT_THAT(l4.tasks, ElementsAre("novel_adj_and_noun", "follow_motion", "sweep_without_touching",
                                    "same_texture"));
  EXPECT_TRUE(l4.objects_from_task);
  EXPECT_TRUE(l4.dragged_objects.empty());
  EXPECT_EQ(l4.dragged_textures, LevelPartition(Level::kL3).dragged_textures);
}

TEST(Partitions, ParsesLevelNames) {
  EXPECT_EQ(ParseLevel("L1"), Level::kL1);
  EXPECT_EQ(ParseLevel("L4"), Level::kL4);
  EXPECT_EQ(LevelName(Level::kL3), "L3");
  for (const char* bad : {"", "L0", "L5", "l1", "1", "L1 "}) {
    try {
      ParseLevel(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("'" + std::string(bad) + "'"));
      EXPECT_THAT(e.what(), HasSubstr("L1, L2, L3, L4"));
    }
  }
}

TEST(Partitions, EveryObjectNameIsACatalogueKind) {
  for (Level level : {Level::kL1, Level::kL2, Level::kL3, Level::kL4}) {
    const LevelSets& s = LevelPartition(level);
    for (const NameList* list :
         {&s.dragged_objects, &s.asymmetric_dragged_objects, &s.base_objects}) {
      for (const std::string& name : *list) EXPECT_NO_THROW(FindKind(name)) << name;
    }
    for (const std::string& name : s.asymmetric_dragged_objects) {
      EXPECT_DOUBLE_EQ(FindKind(name).symmetry, 2 * M_PI) << name;
      EXPECT_TRUE(std::count(s.dragged_objects.begin(), s.dragged_objects.end(), name)) << name;
    }
    for (const std::string& name : s.dragged_objects) {
      EXPECT_EQ(FindKind(name).role, Role::kDragged) << name;
    }
    for (const std::string& name : s.base_objects) {
      EXPECT_EQ(FindKind(name).role, Role::kBase) << name;
    }
  }
}

TEST(Partitions, EveryTextureNameIsInTheTextureCatalogue) {
  const std::vector<std::string>& known = TextureNames();
  for (const std::string& name : VimaTextureOrder()) {
    EXPECT_TRUE(std::count(known.begin(), known.end(), name)) << name;
  }
}

}  // namespace
}  // namespace i2a::assets
