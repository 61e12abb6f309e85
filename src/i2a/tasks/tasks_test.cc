#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/partitions.h"
#include "i2a/assets/texture.h"
#include "i2a/core/error.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/goals.h"
#include "i2a/tasks/novel_words.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task.h"

namespace i2a::tasks {
namespace {

using assets::Level;

bool In(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// runs the oracle to the end and returns the final status
Status RunOracle(Episode& ep) {
  while (!ep.status().done) {
    std::optional<world::Action> a = ep.OracleAction();
    if (!a) break;
    ep.Act(*a);
  }
  return ep.Finish();
}

TEST(Registry, SixTasksByVimaName) {
  EXPECT_EQ(ParseTaskList("six"),
            (std::vector<std::string>{"visual_manipulation", "scene_understanding", "rotate",
                                      "rearrange", "rearrange_then_restore",
                                      "pick_in_order_then_restore"}));
  EXPECT_EQ(ParseTaskList("all"), TaskNames());
  EXPECT_EQ(ParseTaskList("rotate,rearrange"), (std::vector<std::string>{"rotate", "rearrange"}));
  EXPECT_THROW(ParseTaskList("rotate,,x"), InputError);
  try {
    FindTask("rotat");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotate"), std::string::npos);
  }
  EXPECT_THROW(FindTask("rotate").Sample(Level::kL4, 0), InputError);
}

TEST(Registry, GridPairsThatNoLevelDefines) {
  EXPECT_TRUE(DefinesPair("rotate", "L3"));
  EXPECT_FALSE(DefinesPair("rotate", "L4"));
  EXPECT_EQ(CheckGridPairs({"rotate"}, {"L1", "L2"}, true), "");
  // a keyword list skips them and says which
  std::string note = CheckGridPairs({"rotate", "rearrange"}, {"L1", "L4"}, false);
  EXPECT_NE(note.find("rotate L4, rearrange L4"), std::string::npos) << note;
  // named tasks asked for each pair
  try {
    CheckGridPairs({"rotate", "rearrange"}, {"L1", "L4"}, true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotate L4, rearrange L4"), std::string::npos);
  }
  // nothing left to run is an error either way
  EXPECT_THROW(CheckGridPairs({"rotate"}, {"L4"}, false), InputError);
}

// what a task may draw its goal objects and bases from at a level
struct Pools {
  std::vector<std::string> kinds, textures, base_kinds;
};

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// VIMA's light-and-dark textures among `names` (the colours but olive, the two-colour stripes
// and polka dots, the swirls), each with its dark version
std::vector<std::string> LightAndDarkOf(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& t : names) {
    bool two_colours = t.find(" and ") != std::string::npos &&
                       (EndsWith(t, " stripe") || EndsWith(t, " polka dot"));
    bool colour = In(assets::ColourNames(), t) && t != "olive";
    if (two_colours || colour || EndsWith(t, " swirl")) {
      out.push_back(t);
      out.push_back("dark " + t);
    }
  }
  return out;
}

// the novel-adjective tasks' pools: no block; L3 and L4 fall back to all 49 textures' light and
// dark versions, L4 to the default kinds
Pools NovelAdjectivePools(const std::string& name, const assets::LevelSets& sets) {
  bool l4 = sets.level == Level::kL4;
  Pools p{{}, {}, l4 ? DefaultBaseObjects() : sets.BaseObjectsFor(name)};
  for (const std::string& k : l4 ? DefaultDraggedObjects() : sets.dragged_objects) {
    if (k != "block") p.kinds.push_back(k);
  }
  bool defaults = sets.level == Level::kL3 || l4;
  p.textures = LightAndDarkOf(defaults ? assets::VimaTextureOrder() : sets.dragged_textures);
  return p;
}

Pools PoolsOf(const std::string& name, const assets::LevelSets& sets) {
  if (name == "novel_adj" || name == "novel_adj_and_noun") return NovelAdjectivePools(name, sets);
  bool has_base = name == "visual_manipulation" || name == "scene_understanding" ||
                  name == "novel_noun" || name == "pick_in_order_then_restore" ||
                  name == "same_shape" || name == "same_texture" ||
                  name == "manipulate_old_neighbor";
  Pools p{sets.dragged_objects,
          has_base ? sets.dragged_textures : sets.dragged_textures_without_base,
          sets.BaseObjectsFor(name)};
  if (name == "rotate" || name == "twist") p.kinds = sets.asymmetric_dragged_objects;
  if (name == "same_shape") p.kinds = WithShorterBlock(sets.dragged_objects);
  if (name == "follow_motion") p.kinds = DefaultDraggedObjects();
  if (name == "sweep_without_exceeding" || name == "sweep_without_touching") {
    p.kinds = {"small block"};
    p.textures = sets.dragged_textures;
  }
  if (name == "same_texture") {
    p.kinds = WithShorterBlock(DefaultDraggedObjects());
    p.textures = sets.base_textures;  // the targets share the base's texture
    p.base_kinds = DefaultBaseObjects();
  }
  return p;
}

// every sampled object comes from its level's sets for its role
TEST(Sampling, RespectsTheLevelSets) {
  for (const std::string& name : TaskNames()) {
    const Task& task = FindTask(name);
    for (Level level : task.info().levels) {
      const assets::LevelSets& sets = assets::LevelPartition(level);
      Pools pools = PoolsOf(name, sets);
      for (uint64_t seed = 0; seed < 15; ++seed) {
        EpisodeSpec spec = task.Sample(level, seed);
        std::string where = name + " " + assets::LevelName(level) + " seed " +
                            std::to_string(seed);
        for (int id : spec.dragged) {
          const world::ObjectSpec& o = spec.scene.objects[id - 1];
          EXPECT_TRUE(In(pools.kinds, o.kind)) << where << ": " << o.kind;
          EXPECT_TRUE(In(pools.textures, o.texture)) << where << ": " << o.texture;
          EXPECT_FALSE(o.fixed);
        }
        for (int id : spec.bases) {
          const world::ObjectSpec& o = spec.scene.objects[id - 1];
          EXPECT_TRUE(In(pools.base_kinds, o.kind)) << where << ": " << o.kind;
          EXPECT_TRUE(In(sets.base_textures, o.texture)) << where << ": " << o.texture;
          EXPECT_TRUE(o.fixed);
        }
        if (level == Level::kL3) {
          for (int id : spec.dragged) {
            const std::string& kind = spec.scene.objects[id - 1].kind;
            EXPECT_TRUE(kind == "shorter block" ||
                        !In(assets::LevelPartition(Level::kL1).dragged_objects, kind))
                << where << ": " << kind;
          }
        }
      }
    }
  }
}

TEST(Levels, VimasPartitions) {
  std::vector<std::string> l3, l4;
  for (const std::string& name : TaskNames()) {
    const TaskInfo& info = FindTask(name).info();
    if (HasLevel(info, Level::kL3)) l3.push_back(name);
    if (HasLevel(info, Level::kL4)) l4.push_back(name);
    // L1 and L2 hold every task outside L4
    EXPECT_EQ(HasLevel(info, Level::kL1), !HasLevel(info, Level::kL4)) << name;
    EXPECT_EQ(HasLevel(info, Level::kL2), !HasLevel(info, Level::kL4)) << name;
  }
  for (const std::string& name : l4) {
    EXPECT_TRUE(In(assets::LevelPartition(Level::kL4).tasks, name)) << name;
  }
}

// the same-attribute tasks: targets share the base's texture or profile, the distractor not
TEST(Sampling, SameTextureAndSameShapeTargets) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    EpisodeSpec t = FindTask("same_texture").Sample(Level::kL4, seed);
    const world::ObjectSpec& base = t.scene.objects[t.bases[0] - 1];
    for (int id : t.dragged) EXPECT_EQ(t.scene.objects[id - 1].texture, base.texture);
    EXPECT_NE(t.scene.objects[t.distractors[0] - 1].texture, base.texture);
    EpisodeSpec s = FindTask("same_shape").Sample(Level::kL1, seed);
    auto profile = [&](int id) { return assets::FindKind(s.scene.objects[id - 1].kind).profile; };
    for (int id : s.dragged) EXPECT_EQ(profile(id), profile(s.bases[0]));
    EXPECT_NE(profile(s.distractors[0]), profile(s.bases[0]));
    EXPECT_EQ(s.stages[0].goals[0].pos_eps,
              s.scene.objects[s.bases[0] - 1].kind == "bowl" ? 0.0875 : 0.125);
  }
}

TEST(Sampling, NovelAdjectiveTextureListsHaveVimasSizes) {
  const std::vector<std::string>& l1 = assets::LevelPartition(Level::kL1).dragged_textures;
  const std::vector<std::string>& l2 = assets::LevelPartition(Level::kL2).dragged_textures;
  EXPECT_EQ(LightAndDark(l1).size(), 24u);
  EXPECT_EQ(LightAndDark(l2).size(), 28u);
  EXPECT_EQ(LightAndDark(assets::VimaTextureOrder()).size(), 66u);
  for (const auto* list : {&l1, &l2, &assets::VimaTextureOrder()}) {
    EXPECT_THAT(LightAndDark(*list), ::testing::UnorderedElementsAreArray(LightAndDarkOf(*list)));
  }
  EXPECT_EQ(LightVersion("dark red swirl"), "red swirl");
  EXPECT_EQ(DarkVersion("red swirl"), "dark red swirl");
  EXPECT_EQ(DarkVersion("dark red"), "dark red");
}

// the height scale of an object against its catalogue shape
double HeightScale(const world::ObjectSpec& o) {
  return o.shape.size.z / assets::FindKind(o.kind).shape.size.z;
}

bool IsDark(const std::string& texture) { return texture.rfind("dark ", 0) == 0; }

// The demos define the adjective; the dragged object has it (or, with "less", lacks it) and the
// confusion object of its shape is the opposite. The images of the dragged object and the base
// show the shape alone, in neutral grey at normal height.
TEST(Sampling, NovelAdjectiveObjectsFollowTheDemos) {
  std::set<std::string> meanings;
  std::set<bool> adverbs;
  const std::vector<std::pair<std::string, Level>> cases = {{"novel_adj", Level::kL1},
                                                            {"novel_adj", Level::kL2},
                                                            {"novel_adj", Level::kL3},
                                                            {"novel_adj_and_noun", Level::kL4}};
  for (const auto& [name, level] : cases) {
    for (uint64_t seed = 0; seed < 40; ++seed) {
      EpisodeSpec spec = FindTask(name).Sample(level, seed);
      std::string where = name + " seed " + std::to_string(seed);
      const world::ObjectSpec& d = spec.scene.objects[spec.dragged[0] - 1];
      const world::ObjectSpec& c = spec.scene.objects[spec.distractors[0] - 1];
      bool less = spec.prompt.find("Put the less ") != std::string::npos;
      adverbs.insert(less);
      EXPECT_EQ(d.kind, c.kind) << where;
      for (int k = 1; k <= 3; ++k) {
        const world::ObjectSpec& with =
            spec.FindPlaceholder("demo_blicker_obj_" + std::to_string(k))->scene.objects[0];
        const world::ObjectSpec& without =
            spec.FindPlaceholder("demo_less_blicker_obj_" + std::to_string(k))->scene.objects[0];
        ASSERT_EQ(with.kind, without.kind) << where;
        if (with.texture == without.texture) {  // shorter or taller
          meanings.insert(HeightScale(with) < 1 ? "shorter" : "taller");
          EXPECT_EQ(d.texture, c.texture) << where;
          double low = std::min(HeightScale(d), HeightScale(c));
          EXPECT_GE(low, 0.3) << where;
          EXPECT_LE(low, 0.4) << where;
          EXPECT_NEAR(std::max(HeightScale(d), HeightScale(c)), low + 2, 1e-9) << where;
          EXPECT_NEAR(HeightScale(with) + HeightScale(without), 2 * low + 2, 1e-9) << where;
          EXPECT_EQ(HeightScale(d) < 1, (HeightScale(with) < 1) != less) << where;
        } else {  // lighter or darker
          meanings.insert(IsDark(with.texture) ? "darker" : "lighter");
          EXPECT_EQ(LightVersion(with.texture), LightVersion(without.texture)) << where;
          EXPECT_NE(IsDark(with.texture), IsDark(without.texture)) << where;
          EXPECT_EQ(LightVersion(d.texture), LightVersion(c.texture)) << where;
          EXPECT_EQ(IsDark(d.texture), IsDark(with.texture) != less) << where;
          EXPECT_EQ(HeightScale(d), 1.0) << where;
          EXPECT_EQ(HeightScale(with), 1.0) << where;
        }
      }
      for (const char* image : {"dragged_obj", "base_obj"}) {
        const world::ObjectSpec& o = spec.FindPlaceholder(image)->scene.objects[0];
        EXPECT_EQ(o.texture, assets::kNeutralTexture) << where;
        EXPECT_NEAR(HeightScale(o), 1.0, 1e-12) << where;
      }
      const std::string& adjective = spec.words[0].second;
      EXPECT_TRUE(In(NovelAdjectives(), adjective)) << where;
      // as a word: "blicker" is also in the names of the demos' placeholders
      std::string word = " " + adjective + " ";
      size_t said = 0;
      for (size_t at = spec.prompt.find(word); at != std::string::npos;
           at = spec.prompt.find(word, at + 1)) {
        ++said;
      }
      EXPECT_EQ(said, 4u) << spec.prompt;
      EXPECT_TRUE(spec.language.empty()) << where;
    }
  }
  EXPECT_EQ(meanings, (std::set<std::string>{"darker", "lighter", "shorter", "taller"}));
  EXPECT_EQ(adverbs.size(), 2u);
}

// the word of a slot
std::string Word(const EpisodeSpec& spec, const std::string& slot) {
  for (const auto& [s, w] : spec.words) {
    if (s == slot) return w;
  }
  return "";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Sampling, NovelNounDefinesTwoNounsByImages) {
  std::set<bool> dragged_first;
  for (Level level : {Level::kL1, Level::kL2, Level::kL3}) {
    for (uint64_t seed = 0; seed < 20; ++seed) {
      EpisodeSpec spec = FindTask("novel_noun").Sample(level, seed);
      std::string n1 = Word(spec, "novel_name_dragged_obj"), n2 = Word(spec, "novel_name_base_obj");
      EXPECT_TRUE(In(NovelNouns(), n1) && In(NovelNouns(), n2) && n1 != n2) << spec.prompt;
      std::string defines_dragged = "This is a " + n1 + " {dragged_obj_1}.";
      std::string defines_base = "This is a " + n2 + " {base_obj}.";
      EXPECT_TRUE(Has(spec.prompt, defines_dragged) && Has(spec.prompt, defines_base))
          << spec.prompt;
      EXPECT_TRUE(EndsWith(spec.prompt, " Put a " + n1 + " into a " + n2 + ".")) << spec.prompt;
      dragged_first.insert(spec.prompt.rfind(defines_dragged, 0) == 0);
      const world::ObjectSpec& d = spec.scene.objects[spec.dragged[0] - 1];
      const world::ObjectSpec& b = spec.scene.objects[spec.bases[0] - 1];
      const world::ObjectSpec& x = spec.scene.objects[spec.distractors[0] - 1];
      EXPECT_NE(x.kind, d.kind);
      EXPECT_NE(x.kind, b.kind);
      for (const Placeholder& p : spec.placeholders) {
        EXPECT_EQ(p.scene.objects[0].texture, assets::kNeutralTexture) << p.name;
      }
      EXPECT_TRUE(Has(spec.language, "This is a " + n1 + " " + d.kind + ".")) << spec.language;
      EXPECT_TRUE(Has(spec.language, "This is a " + n2 + " " + b.kind + ".")) << spec.language;
    }
  }
  EXPECT_EQ(dragged_first.size(), 2u);  // both orders of the definitions
}

TEST(Sampling, NovelAdjAndNounSaysTheNounsAndAddsTwoDistractors) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    EpisodeSpec spec = FindTask("novel_adj_and_noun").Sample(Level::kL4, seed);
    std::string n1 = Word(spec, "novel_name_dragged_obj"), n2 = Word(spec, "novel_name_base_obj");
    EXPECT_NE(n1, n2);
    EXPECT_TRUE(Has(spec.prompt, "This is a " + n1 + " {dragged_obj}.")) << spec.prompt;
    EXPECT_TRUE(Has(spec.prompt, "This is a " + n2 + " {base_obj}.")) << spec.prompt;
    EXPECT_TRUE(EndsWith(spec.prompt, "Put the " + Word(spec, "adv") + Word(spec, "novel_adj") +
                                          " " + n1 + " into the " + n2 + "."))
        << spec.prompt;
    const world::ObjectSpec& d = spec.scene.objects[spec.dragged[0] - 1];
    const world::ObjectSpec& b = spec.scene.objects[spec.bases[0] - 1];
    ASSERT_EQ(spec.distractors.size(), 3u);
    for (size_t i = 1; i < 3; ++i) {
      const world::ObjectSpec& x = spec.scene.objects[spec.distractors[i] - 1];
      EXPECT_NE(x.kind, d.kind);
      EXPECT_NE(x.kind, b.kind);
      EXPECT_EQ(x.fixed, In(DefaultBaseObjects(), x.kind)) << x.kind;
    }
  }
}

TEST(Sampling, L2SwapsTheTextureSetsOfL1) {
  const assets::LevelSets& l1 = assets::LevelPartition(Level::kL1);
  const assets::LevelSets& l2 = assets::LevelPartition(Level::kL2);
  EXPECT_EQ(l2.dragged_textures, l1.base_textures);
  EXPECT_EQ(l2.base_textures, l1.dragged_textures);
  EXPECT_EQ(l2.dragged_objects, l1.dragged_objects);
  // an L2 visual_manipulation scene draws its dragged texture from L1's base textures
  for (uint64_t seed = 0; seed < 10; ++seed) {
    EpisodeSpec spec = FindTask("visual_manipulation").Sample(Level::kL2, seed);
    EXPECT_TRUE(In(l1.base_textures, spec.scene.objects[spec.dragged[0] - 1].texture));
  }
}

TEST(Sampling, ObjectsDoNotOverlapAndStayInTheWorkspace) {
  for (std::string name : {"visual_manipulation", "rotate", "rearrange"}) {
    for (uint64_t seed = 0; seed < 20; ++seed) {
      EpisodeSpec spec = FindTask(name).Sample(Level::kL1, seed);
      Episode ep(spec);
      for (int id = 1; id <= ep.world().num_objects(); ++id) {
        Vec3 p = ep.world().Object(id).pose.position;
        EXPECT_TRUE(world::kBounds.ContainsXY(p.x, p.y));
        // settling moved nothing: the spawn spots were free
        EXPECT_LT(DistXY(p, spec.scene.objects[id - 1].position), 0.005)
            << name << " seed " << seed << " object " << id;
      }
    }
  }
}

TEST(Sampling, SameSeedSameSpecOtherSeedOtherSpec) {
  for (const std::string& name : TaskNames()) {
    Level level = FindTask(name).info().levels[0];
    EpisodeSpec a = FindTask(name).Sample(level, 11);
    EpisodeSpec b = FindTask(name).Sample(level, 11);
    EpisodeSpec c = FindTask(name).Sample(level, 12);
    ASSERT_EQ(a.scene.objects.size(), b.scene.objects.size());
    for (size_t i = 0; i < a.scene.objects.size(); ++i) {
      EXPECT_EQ(a.scene.objects[i].position.x, b.scene.objects[i].position.x);
      EXPECT_EQ(a.scene.objects[i].texture, b.scene.objects[i].texture);
    }
    EXPECT_EQ(a.prompt, b.prompt);
    bool differs = a.scene.objects.size() != c.scene.objects.size() || a.prompt != c.prompt ||
                   a.scene.objects[0].position.x != c.scene.objects[0].position.x ||
                   a.scene.objects[0].texture != c.scene.objects[0].texture ||
                   a.stages[0].goals[0].target.y != c.stages[0].goals[0].target.y;
    EXPECT_TRUE(differs) << name;
  }
}

TEST(Prompts, TemplatesPlaceholdersAndLanguage) {
  EpisodeSpec vm = FindTask("visual_manipulation").Sample(Level::kL1, 3);
  EXPECT_EQ(vm.prompt, "Put the {dragged_obj} into the {base_obj}.");
  const world::ObjectSpec& d = vm.scene.objects[vm.dragged[0] - 1];
  const world::ObjectSpec& b = vm.scene.objects[vm.bases[0] - 1];
  EXPECT_EQ(vm.language,
            "Put the " + d.texture + " " + d.kind + " into the " + b.texture + " " + b.kind + ".");
  ASSERT_NE(vm.FindPlaceholder("dragged_obj"), nullptr);
  EXPECT_FALSE(vm.FindPlaceholder("dragged_obj")->scene.table);

  EpisodeSpec rot = FindTask("rotate").Sample(Level::kL1, 3);
  EXPECT_NE(rot.prompt.find(" degrees."), std::string::npos);
  EpisodeSpec su = FindTask("scene_understanding").Sample(Level::kL1, 3);
  EXPECT_EQ(su.prompt.find("{dragged_texture}"), std::string::npos);
  EXPECT_NE(su.prompt.find("{scene}"), std::string::npos);
  EXPECT_TRUE(su.language.empty());
  EpisodeSpec pio = FindTask("pick_in_order_then_restore").Sample(Level::kL1, 3);
  EXPECT_EQ(pio.language.rfind("Put the ", 0), 0u) << pio.language;
}

// every {token} left in a prompt is a placeholder, every placeholder is in the prompt, and each
// renders something
TEST(Prompts, EveryTaskHasItsPlaceholders) {
  for (const std::string& name : TaskNames()) {
    Level level = FindTask(name).info().levels[0];
    EpisodeSpec spec = FindTask(name).Sample(level, 2);
    std::set<std::string> tokens;
    for (size_t at = spec.prompt.find('{'); at != std::string::npos;
         at = spec.prompt.find('{', at + 1)) {
      tokens.insert(spec.prompt.substr(at + 1, spec.prompt.find('}', at) - at - 1));
    }
    std::set<std::string> names;
    for (const Placeholder& p : spec.placeholders) names.insert(p.name);
    EXPECT_EQ(tokens, names) << name << ": " << spec.prompt;
    for (const PromptImage& image : RenderPlaceholders(spec, {}, PromptViews::kTop)) {
      EXPECT_GT(cv::countNonZero(image.top.segmentation), 50) << name << " " << image.name;
    }
    if (!spec.language.empty()) {
      EXPECT_EQ(spec.language.find('{'), std::string::npos) << name;
    }
  }
}

TEST(Prompts, AssetsRenderTheObjectAloneOnBlack) {
  EpisodeSpec spec = FindTask("visual_manipulation").Sample(Level::kL1, 5);
  std::vector<PromptImage> images = RenderPlaceholders(spec, {});
  ASSERT_EQ(images.size(), 2u);
  for (const PromptImage& p : images) {
    // the object fills the centre, and everything it does not cover is black
    EXPECT_EQ(p.top.segmentation.at<uint8_t>(64, 128), 1) << p.name;
    cv::Mat background = p.top.segmentation == 0;
    EXPECT_EQ(cv::mean(p.top.rgb, background)[0], 0.0) << p.name;
    EXPECT_GT(cv::countNonZero(p.top.segmentation), 100);
  }
}

TEST(Prompts, TopViewsAloneAreTheSameAsWithTheFrontViews) {
  EpisodeSpec spec = FindTask("pick_in_order_then_restore").Sample(Level::kL2, 7);
  std::vector<PromptImage> both = RenderPlaceholders(spec, {});
  std::vector<PromptImage> top = RenderPlaceholders(spec, {}, PromptViews::kTop);
  ASSERT_EQ(top.size(), both.size());
  for (size_t i = 0; i < top.size(); ++i) {
    EXPECT_EQ(top[i].name, both[i].name);
    EXPECT_EQ(cv::norm(top[i].top.rgb, both[i].top.rgb, cv::NORM_L1), 0) << top[i].name;
    EXPECT_TRUE(top[i].front.rgb.empty()) << top[i].name;
    EXPECT_FALSE(both[i].front.rgb.empty()) << both[i].name;
  }
}

// a robot that reads no ground truth gets the same pictures, without the segmentation pass; a
// picture cached without its segmentation is never handed to one that reads it
TEST(Prompts, PicturesWithoutTruthAreTheSamePictures) {
  EpisodeSpec spec = FindTask("rearrange").Sample(Level::kL1, 11);
  std::vector<PromptImage> bare =
      RenderPlaceholders(spec, {}, PromptViews::kTopAndFront, PromptTruth::kPicturesOnly);
  std::vector<PromptImage> segmented = RenderPlaceholders(spec, {});
  ASSERT_EQ(bare.size(), segmented.size());
  for (size_t i = 0; i < bare.size(); ++i) {
    for (auto [b, s] : {std::pair{&bare[i].top, &segmented[i].top},
                        std::pair{&bare[i].front, &segmented[i].front}}) {
      EXPECT_EQ(cv::norm(b->rgb, s->rgb, cv::NORM_L1), 0) << bare[i].name;
      EXPECT_TRUE(b->segmentation.empty()) << bare[i].name;
      EXPECT_GT(cv::countNonZero(s->segmentation), 50) << segmented[i].name;
    }
  }
}

TEST(Oracle, SucceedsOnEveryTaskAndLevel) {
  for (const std::string& name : TaskNames()) {
    for (Level level : FindTask(name).info().levels) {
      for (uint64_t seed = 0; seed < 4; ++seed) {
        Episode ep(FindTask(name).Sample(level, seed));
        Status s = RunOracle(ep);
        EXPECT_TRUE(s.success) << name << " " << assets::LevelName(level) << " seed " << seed
                               << ": " << s.failure;
        EXPECT_LE(ep.steps(), ep.spec().max_steps);
      }
    }
  }
}

// the index of the first base of pick_in_order_then_restore that is not a target
int SpareBase(const EpisodeSpec& spec) { return spec.bases[3]; }

TEST(Checks, WrongContainerFails) {
  Episode ep(FindTask("pick_in_order_then_restore").Sample(Level::kL1, 2));
  int spare = SpareBase(ep.spec());
  ep.Act(MoveObjectAction(ep.world(), ep.spec().dragged[0],
                          ep.world().Object(spare).pose.position));
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: wrong container");
}

TEST(Checks, WrongOrderFails) {
  Episode ep(FindTask("pick_in_order_then_restore").Sample(Level::kL1, 2));
  // base_obj_2 first
  ep.Act(MoveObjectAction(ep.world(), ep.spec().dragged[0], ep.spec().stages[1].goals[0].target));
  EXPECT_TRUE(ep.status().done);
  EXPECT_EQ(ep.status().failure, "task: wrong order");
}

TEST(Checks, InOrderVisitsSucceed) {
  Episode ep(FindTask("pick_in_order_then_restore").Sample(Level::kL1, 2));
  for (const GoalStage& stage : ep.spec().stages) {
    ep.Act(MoveObjectAction(ep.world(), ep.spec().dragged[0], stage.goals[0].target));
  }
  EXPECT_TRUE(ep.status().success) << ep.status().failure;
}

TEST(Checks, NotRotatedFails) {
  Episode ep(FindTask("rotate").Sample(Level::kL1, 4));
  int d = ep.spec().dragged[0];
  // picked and put back in place without the turn
  ep.Act(MoveObjectAction(ep.world(), d, ep.world().Object(d).pose.position));
  EXPECT_FALSE(ep.status().done);
  EXPECT_EQ(ep.Finish().failure, "task: not rotated");
}

TEST(Checks, RotatingTheWrongWayFails) {
  Episode ep(FindTask("rotate").Sample(Level::kL1, 4));
  const Goal& g = ep.spec().stages[0].goals[0];
  world::ObjectState s = ep.world().Object(g.object);
  double counter_clockwise = s.yaw + AngleDiff(s.yaw, g.yaw);
  ep.Act(MoveObjectAction(ep.world(), g.object, s.pose.position, counter_clockwise));
  EXPECT_FALSE(ep.Finish().success);
}

TEST(Checks, DistractorLeftOnTargetFails) {
  // find a rearrange episode whose distractor starts on the target
  for (uint64_t seed = 0; seed < 200; ++seed) {
    EpisodeSpec spec = FindTask("rearrange").Sample(Level::kL1, seed);
    if (spec.distractors.empty()) continue;
    const Goal& g = spec.stages[0].goals[0];
    if (DistXY(spec.scene.objects[spec.distractors[0] - 1].position, g.target) > 1e-9) continue;
    Episode ep(spec);
    ep.Act(MoveObjectAction(ep.world(), g.object, g.target));
    Status s = ep.Finish();
    EXPECT_FALSE(s.success);
    EXPECT_EQ(s.failure, "task: distractor left on a target") << "seed " << seed;
    // with the distractor moved away first, the same target succeeds
    Episode again(spec);
    Status ok = RunOracle(again);
    EXPECT_TRUE(ok.success) << ok.failure;
    return;
  }
  FAIL() << "no rearrange seed put the distractor on the target";
}

// a goal met by a round disc 0.08 m from its target, with a small block `gap` metres from the
// disc on the far side (so farther than pos_eps from the target)
EpisodeSpec DiscBesideABlock(double gap) {
  EpisodeSpec spec;
  spec.task = "rearrange";
  spec.max_steps = 1;
  spec.scene.objects = {
      MakeObject("dragged_obj_0", "round", "red", {0.5, 0.0, 0}, 0, false),
      MakeObject("distractor", "small block", "blue", {0.5, gap, 0}, 0, false)};
  spec.dragged = {1};
  spec.distractors = {2};
  spec.stages = {{"rearrange", {{.object = 1, .target = {0.5, -0.08, 0}, .pos_eps = 0.1}}}};
  return spec;
}

TEST(Checks, GoalObjectBesideADistractorFails) {
  // picks on bare table corners change nothing
  world::Action idle = world::Action::Simple({0.251, -0.499}, 0, {0.251, -0.499}, 0);
  Episode near(DiscBesideABlock(0.095));
  near.Act(idle);
  EXPECT_FALSE(near.status().success);
  EXPECT_EQ(near.Finish().failure, "task: goal object beside a distractor");
  Episode clear(DiscBesideABlock(0.11));
  clear.Act(idle);
  EXPECT_TRUE(clear.status().success) << clear.status().failure;
}

TEST(Checks, RestoreSkippedFails) {
  Episode ep(FindTask("rearrange_then_restore").Sample(Level::kL1, 6));
  for (const Goal& g : ep.spec().stages[0].goals) {
    ep.Act(MoveObjectAction(ep.world(), g.object, g.target));
  }
  EXPECT_EQ(ep.progress().stage, 1u);
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: restore not done");
}

TEST(Checks, NeighbourFirstFails) {
  Episode ep(FindTask("manipulate_old_neighbor").Sample(Level::kL1, 3));
  const Goal& neighbour = ep.spec().stages[1].goals[1];
  ep.Act(MoveObjectAction(ep.world(), neighbour.object, neighbour.target));
  EXPECT_TRUE(ep.status().done);
  EXPECT_EQ(ep.status().failure, "task: neighbour put first");
}

TEST(Checks, FollowOrderOutOfOrderFails) {
  Episode ep(FindTask("follow_order").Sample(Level::kL1, 5));
  // the second move first: it meets no next goal
  const Goal& second = ep.spec().stages[1].goals[0];
  ep.Act(MoveObjectAction(ep.world(), second.object, second.target));
  EXPECT_TRUE(ep.status().done);
  EXPECT_EQ(ep.status().failure.rfind("task: an action met no next goal", 0), 0u)
      << ep.status().failure;
}

TEST(Checks, FollowMotionSkippingAFrameFails) {
  Episode ep(FindTask("follow_motion").Sample(Level::kL4, 5));
  const Goal& last = ep.spec().stages[1].goals[0];
  const Goal& first = ep.spec().stages[0].goals[0];
  if (DistXY(first.target, last.target) < first.pos_eps) GTEST_SKIP() << "path returns";
  ep.Act(MoveObjectAction(ep.world(), last.object, last.target));
  EXPECT_TRUE(ep.status().done);
  EXPECT_FALSE(ep.status().success);
}

TEST(Checks, WrongTwistAngleFails) {
  EpisodeSpec spec = FindTask("twist").Sample(Level::kL1, 4);
  Episode ep(spec);
  // each target turned by the angle the other way
  for (const Goal& g : spec.stages[0].goals) {
    world::ObjectState s = ep.world().Object(g.object);
    ep.Act(MoveObjectAction(ep.world(), g.object, s.pose.position,
                            s.yaw + AngleDiff(s.yaw, g.yaw)));
  }
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: not rotated");
}

TEST(Checks, SameTextureNeedsEveryTarget) {
  Episode ep(FindTask("same_texture").Sample(Level::kL4, 6));
  const Goal& g = ep.spec().stages[0].goals[0];
  ep.Act(MoveObjectAction(ep.world(), g.object, g.target));
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: dragged_obj_1 not at its target");
}

// the wrong one of the two look-alikes into the base
TEST(Checks, NovelAdjConfusionObjectInsteadFails) {
  Episode ep(FindTask("novel_adj").Sample(Level::kL1, 3));
  const Goal& g = ep.spec().stages[0].goals[0];
  ep.Act(MoveObjectAction(ep.world(), ep.spec().distractors[0], g.target));
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: dragged_obj not at its target");
}

// both look-alikes into the base: the confusion object sits on the target
TEST(Checks, NovelAdjConfusionObjectAlsoInTheBaseFails) {
  Episode ep(FindTask("novel_adj").Sample(Level::kL2, 5));
  const Goal& g = ep.spec().stages[0].goals[0];
  ep.Act(MoveObjectAction(ep.world(), ep.spec().distractors[0], g.target));
  ep.Act(MoveObjectAction(ep.world(), g.object, g.target));
  EXPECT_TRUE(GoalMet(g, ep.world(), ep.spec().yaw_eps));
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: distractor left on a target");
}

TEST(Checks, NovelNounDistractorInsteadFails) {
  Episode ep(FindTask("novel_noun").Sample(Level::kL3, 4));
  ep.Act(
      MoveObjectAction(ep.world(), ep.spec().distractors[0], ep.spec().stages[0].goals[0].target));
  Status s = ep.Finish();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, "task: dragged_obj not at its target");
}

// 08's extra distractors are checked too
TEST(Checks, NovelAdjAndNounExtraDistractorInTheBaseFails) {
  for (uint64_t seed = 0; seed < 50; ++seed) {
    EpisodeSpec spec = FindTask("novel_adj_and_noun").Sample(Level::kL4, seed);
    int extra = spec.distractors[1];
    if (spec.scene.objects[extra - 1].fixed) continue;
    Episode ep(spec);
    const Goal& g = spec.stages[0].goals[0];
    ep.Act(MoveObjectAction(ep.world(), extra, g.target));
    ep.Act(MoveObjectAction(ep.world(), g.object, g.target));
    Status s = ep.Finish();
    EXPECT_FALSE(s.success) << "seed " << seed;
    EXPECT_EQ(s.failure, "task: distractor left on a target") << "seed " << seed;
    return;
  }
  FAIL() << "no seed had a movable extra distractor";
}

TEST(Checks, StepBudgetEndsTheEpisode) {
  Episode ep(FindTask("visual_manipulation").Sample(Level::kL1, 1));
  // picks on bare table corners change nothing
  world::Action idle = world::Action::Simple({0.251, -0.499}, 0, {0.251, -0.499}, 0);
  for (int i = 0; i < ep.action_budget(); ++i) ep.Act(idle);
  EXPECT_TRUE(ep.status().done);
  EXPECT_EQ(ep.status().failure.rfind("task: step budget of 5 actions used up", 0), 0u)
      << ep.status().failure;
  EXPECT_THROW(ep.Act(idle), InputError);
}

// ---- the sweeping tasks ----

TEST(Sweep, ScenesPromptsAndRules) {
  for (std::string name : {"sweep_without_exceeding", "sweep_without_touching"}) {
    for (Level level : FindTask(name).info().levels) {
      const assets::LevelSets& sets = assets::LevelPartition(level);
      for (uint64_t seed = 0; seed < 15; ++seed) {
        EpisodeSpec spec = FindTask(name).Sample(level, seed);
        std::string where = name + " " + assets::LevelName(level) + " seed " +
                            std::to_string(seed);
        EXPECT_EQ(spec.scene.end_effector, world::EndEffector::kSpatula);
        ASSERT_TRUE(spec.sweep.has_value());
        EXPECT_TRUE(spec.stages.empty());
        // N targets of one texture and N distractors of another, N from 1 to 3
        size_t n = spec.dragged.size();
        EXPECT_GE(n, 1u);
        EXPECT_LE(n, 3u);
        EXPECT_EQ(spec.distractors.size(), n);
        const std::string& t = spec.scene.objects[spec.dragged[0] - 1].texture;
        for (int id : spec.dragged) EXPECT_EQ(spec.scene.objects[id - 1].texture, t);
        for (int id : spec.distractors) {
          EXPECT_NE(spec.scene.objects[id - 1].texture, t) << where;
          EXPECT_TRUE(In(sets.dragged_textures, spec.scene.objects[id - 1].texture));
        }
        // the props: base textures, visual only, different from each other
        const world::ObjectSpec& bounds = spec.scene.objects[spec.scene.objects.size() - 2];
        const world::ObjectSpec& line = spec.scene.objects.back();
        EXPECT_EQ(bounds.kind, "three-sided rectangle");
        EXPECT_EQ(line.kind, "line");
        EXPECT_FALSE(bounds.collides);
        EXPECT_FALSE(line.collides);
        EXPECT_NE(bounds.texture, line.texture);
        EXPECT_TRUE(In(sets.base_textures, bounds.texture) && In(sets.base_textures, line.texture));
        // det says how many: a word for a number up to N, or all of them
        ASSERT_EQ(spec.words.size(), 1u);
        const std::string& det = spec.words[0].second;
        int count = spec.sweep->count;
        if (det == "all") {
          EXPECT_EQ(count, static_cast<int>(n));
        } else {
          EXPECT_EQ(count, det == "two" ? 2 : det == "three" ? 3 : 1) << det;
        }
        EXPECT_LE(count, static_cast<int>(n));
        EXPECT_NE(spec.prompt.find("Sweep " + det + " {swept_obj} into {bounds} without "),
                  std::string::npos);
        EXPECT_EQ(spec.language.rfind("Sweep " + det + " " + t + " small block", 0), 0u)
            << spec.language;
        // the swept block is shown enlarged
        EXPECT_EQ(spec.FindPlaceholder("swept_obj")->scene.objects[0].scale, 7);
        // the zone and the line: 12's line crosses the rectangle in front of the zone, 13's lies
        // across the rectangle's mouth
        const SweepRule& rule = *spec.sweep;
        if (name == "sweep_without_exceeding") {
          EXPECT_NEAR(rule.zone.x_min, line.position.x + 0.035, 1e-12);
          EXPECT_NEAR(rule.zone.x_max, 0.56, 1e-12);
          EXPECT_NEAR(rule.line.y_max - rule.line.y_min, 0.3375, 1e-12);
          EXPECT_EQ(rule.line_failure, "exceeded the line");
        } else {
          EXPECT_NEAR(rule.zone.x_min, 0.304, 1e-12);
          EXPECT_NEAR(rule.zone.x_max, 0.476, 1e-12);
          EXPECT_NEAR(rule.line.x_min, 0.476, 1e-12);
          EXPECT_NEAR(rule.line.x_max, 0.516, 1e-12);
          EXPECT_EQ(rule.line_failure, "touched the line");
        }
        // every block starts outside the zone and off the line
        for (int id : spec.dragged) {
          const Vec3& p = spec.scene.objects[id - 1].position;
          EXPECT_FALSE(rule.zone.Contains(p.x, p.y)) << where;
          EXPECT_FALSE(rule.line.Contains(p.x, p.y)) << where;
        }
      }
    }
  }
  EXPECT_THROW(FindTask("sweep_without_exceeding").Sample(Level::kL3, 0), InputError);
  EXPECT_THROW(FindTask("sweep_without_touching").Sample(Level::kL1, 0), InputError);
}

// two small blocks in a row along -x, the second a target or a distractor, with 12's zone and a
// line beyond it; one push along -x carries both into the zone
EpisodeSpec BlocksInARow(bool second_is_target, int count) {
  EpisodeSpec spec;
  spec.task = "sweep_without_exceeding";
  spec.max_steps = 8;
  spec.scene.end_effector = world::EndEffector::kSpatula;
  spec.scene.objects = {MakeObject("swept_obj_0", "small block", "red", {0.64, 0, 0}, 0, false),
                        MakeObject("second", "small block", second_is_target ? "red" : "blue",
                                   {0.60, 0.005, 0}, 0, false)};
  spec.dragged = {1};
  (second_is_target ? spec.dragged : spec.distractors).push_back(2);
  spec.sweep = SweepRule{.zone = {0.42, 0.56, -0.135, 0.135},
                         .line = {0.36, 0.40, -0.17, 0.17},
                         .count = count,
                         .line_failure = "exceeded the line"};
  return spec;
}

// the push along -x from just behind the first block whose blade stops at `blade_end`
world::Action AlongMinusX(double blade_end) {
  return world::Action::Simple({0.64 + 0.0205 - world::kPushLead, 0}, 0,
                               {blade_end - world::kPushShort, 0}, 0);
}

TEST(Sweep, TooManySweptFails) {
  Episode ep(BlocksInARow(true, 1));
  ep.Act(AlongMinusX(0.55));
  EXPECT_EQ(CountSwept(ep.spec(), ep.world()), 2);
  EXPECT_EQ(ep.status().failure, "task: too many swept (2 where 1 were asked)");
  // asked for two, the same push succeeds
  Episode two(BlocksInARow(true, 2));
  two.Act(AlongMinusX(0.55));
  EXPECT_TRUE(two.status().success) << two.status().failure;
}

TEST(Sweep, TooFewSweptFails) {
  Episode ep(BlocksInARow(true, 2));
  // a short push: the second block reaches the zone, the first not
  ep.Act(AlongMinusX(0.58));
  EXPECT_FALSE(ep.status().done);
  EXPECT_EQ(ep.Finish().failure, "task: too few swept (1 of 2)");
}

TEST(Sweep, ADistractorInTheZoneFails) {
  Episode ep(BlocksInARow(false, 1));
  ep.Act(AlongMinusX(0.55));
  EXPECT_EQ(ep.status().failure, "task: a distractor was swept into the zone");
}

TEST(Sweep, TheLineIsCheckedOnTheWay) {
  Episode ep(BlocksInARow(false, 1));
  // far through the line: the blocks end beyond it, off the line and out of the zone
  ep.Act(AlongMinusX(0.35));
  EXPECT_FALSE(AnyCornerIn(ep.world(), 1, ep.spec().sweep->line));
  EXPECT_LT(ep.world().Object(1).pose.position.x, 0.36);
  EXPECT_EQ(ep.status().failure, "task: exceeded the line");
}

TEST(Sweep, TouchingTheLineFails) {
  // 13: a target pushed straight at the rectangle's centre runs over the line in its mouth
  Episode ep(FindTask("sweep_without_touching").Sample(Level::kL4, 1));
  int id = ep.spec().dragged[0];
  Vec3 p = ep.world().Object(id).pose.position;
  Vec3 centre{0.39, 0, 0};
  double len = DistXY(p, centre);
  Vec3 d{(centre.x - p.x) / len, (centre.y - p.y) / len, 0};
  // the blade comes down 2.6 cm behind the block's centre, clear of it
  Vec3 pose0 = p - d * 0.006;
  ep.Act(world::Action::Simple({pose0.x, pose0.y}, 0, {centre.x, centre.y}, 0));
  EXPECT_EQ(ep.status().failure, "task: touched the line");
}

TEST(Sweep, TheOracleSweepsExactlyTheCount) {
  for (std::string name : {"sweep_without_exceeding", "sweep_without_touching"}) {
    Level level = FindTask(name).info().levels[0];
    for (uint64_t seed = 0; seed < 6; ++seed) {
      Episode ep(FindTask(name).Sample(level, seed));
      Status s = RunOracle(ep);
      EXPECT_TRUE(s.success) << name << " seed " << seed << ": " << s.failure;
      EXPECT_EQ(CountSwept(ep.spec(), ep.world()), ep.spec().sweep->count);
      for (int d : ep.spec().distractors) {
        EXPECT_FALSE(AnyCornerIn(ep.world(), d, ep.spec().sweep->zone));
      }
    }
  }
}

// the layout turned half a turn: the zone opens towards -x, the blocks start at small x, and the
// oracle still sweeps every episode (seeds 0-5 of each task)
TEST(Sweep, TheTurnedLayoutOpensTheOtherWayAndTheOracleStillSucceeds) {
  for (std::string name : {"sweep_without_exceeding", "sweep_without_touching"}) {
    Level level = FindTask(name).info().levels[0];
    for (uint64_t seed = 0; seed < 6; ++seed) {
      EpisodeSpec spec = FindTask(name).Sample(level, seed);
      EpisodeSpec turned = spec;
      TurnSweepLayout(turned);
      EXPECT_NEAR(turned.sweep->zone.x_min, 1.0 - spec.sweep->zone.x_max, 1e-12);
      EXPECT_NEAR(turned.sweep->line.y_max, -spec.sweep->line.y_min, 1e-12);
      for (int id : turned.dragged) EXPECT_LT(turned.scene.objects[id - 1].position.x, 0.45);
      EXPECT_THROW(TurnSweepLayout(turned), InputError);
      Episode ep(turned);
      Status s = RunOracle(ep);
      EXPECT_TRUE(s.success) << name << " seed " << seed << ": " << s.failure;
    }
  }
  EpisodeSpec other = FindTask("rotate").Sample(Level::kL1, 0);
  EXPECT_THROW(TurnSweepLayout(other), InputError);
}

}  // namespace
}  // namespace i2a::tasks
