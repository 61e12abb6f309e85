// Tasks 06 novel_adj and 08 novel_adj_and_noun (L4): "{demo_blicker_obj_1} is {novel_adj} than
// {demo_less_blicker_obj_1}. " three times, then "Put the {adv}{novel_adj} {dragged_obj} into the
// {base_obj}." The adjective (daxer, blicker, modier, kobar) means shorter, taller, lighter color
// or darker color, uniformly; only the three image pairs, one random shape each, show which. With
// adv "less " (probability 0.5) the dragged object is the one without it. Heights are z scales
// r ~ U(0.3, 0.4) for short and r + 2 for tall with one texture; colours are a texture and its
// dark version at normal height. The workspace: a fixed base, the dragged object and a confusion
// object of its shape with the opposite look; {dragged_obj} and {base_obj} are neutral-grey
// images at normal size. 08 first defines two nouns by those images (07's sentences, shuffled),
// says the nouns where 06 shows the images, and adds two distractors of other shapes. Success:
// the dragged object within 0.1 m of the base.
#include <algorithm>

#include "i2a/assets/catalogue.h"
#include "i2a/tasks/novel_words.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

using assets::NameList;

constexpr int kDemos = 3, kGeometricDistractors = 2;

enum class Meaning { kShorter, kTaller, kLighter, kDarker };
const std::vector<Meaning> kMeanings = {Meaning::kShorter, Meaning::kTaller, Meaning::kLighter,
                                        Meaning::kDarker};

// how an object looks: its texture and the scale of its height
struct Look {
  std::string texture;
  double height = 1;
};

// the looks of an object that has the adjective and of one that lacks it, from texture `t` and
// the short height scale
std::pair<Look, Look> Looks(Meaning meaning, const std::string& t, double short_z) {
  double tall_z = short_z + 2;
  switch (meaning) {
    case Meaning::kShorter:
      return {{t, short_z}, {t, tall_z}};
    case Meaning::kTaller:
      return {{t, tall_z}, {t, short_z}};
    case Meaning::kLighter:
      return {{LightVersion(t), 1}, {DarkVersion(t), 1}};
    case Meaning::kDarker:
      break;
  }
  // darker
  return {{DarkVersion(t), 1}, {LightVersion(t), 1}};
}

// "short red heart", "tall red heart", "dark red heart"
std::string DescribeLook(const world::ObjectSpec& object, const Look& look) {
  std::string height = look.height < 1 ? "short " : look.height > 1 ? "tall " : "";
  return height + Describe(object);
}

// the catalogue object wearing `look`
world::ObjectSpec Wearing(world::ObjectSpec object, const Look& look) {
  object.texture = look.texture;
  object.shape = assets::ScaledHeight(object.shape, look.height);
  return object;
}

// what a level lets these tasks draw from
struct Lists {
  NameList kinds, base_kinds, textures, base_textures;
};

Lists ListsFor(const std::string& task, const assets::LevelSets& sets) {
  Lists l;
  // VIMA's dragged list for these tasks has no block
  for (const std::string& k :
       sets.objects_from_task ? DefaultDraggedObjects() : sets.dragged_objects) {
    if (k != "block") l.kinds.push_back(k);
  }
  l.base_kinds = sets.objects_from_task ? DefaultBaseObjects() : sets.BaseObjectsFor(task);
  // L1 and L2 give their dragged set; L3 and L4 fall back to the task's default, VIMA's
  // light-and-dark list, cut from all 49 textures
  bool from_level = sets.level == assets::Level::kL1 || sets.level == assets::Level::kL2;
  l.textures = LightAndDark(from_level ? sets.dragged_textures : assets::VimaTextureOrder());
  l.base_textures = sets.base_textures;
  return l;
}

std::string DemoSentences() {
  std::string s;
  for (int k = 1; k <= kDemos; ++k) {
    std::string i = std::to_string(k);
    s += "{demo_blicker_obj_" + i + "} is {novel_adj} than {demo_less_blicker_obj_" + i + "}. ";
  }
  return s;
}

class NovelAdjective : public Task {
 public:
  explicit NovelAdjective(bool with_nouns)
      : with_nouns_(with_nouns),
        info_(with_nouns
                  ? TaskInfo{"novel_adj_and_noun",
                             8,
                             "This is a {novel_name_dragged_obj} {dragged_obj}. This is a "
                             "{novel_name_base_obj} {base_obj}. " +
                                 DemoSentences() +
                                 "Put the {adv}{novel_adj} {novel_name_dragged_obj} into the "
                                 "{novel_name_base_obj}.",
                             3,
                             {assets::Level::kL4}}
                  : TaskInfo{"novel_adj", 6,
                             DemoSentences() +
                                 "Put the {adv}{novel_adj} {dragged_obj} into the {base_obj}.",
                             3, StandardLevels()}) {}

  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(
        info_, level, seed,
        [&](Rng& rng, const assets::LevelSets& sets, EpisodeSpec& spec, Layout& layout) {
          Lists lists = ListsFor(info_.name, sets);
          std::string adjective = rng.Choice(NovelAdjectives());
          bool less = rng.Bernoulli(0.5);
          Meaning meaning = rng.Choice(kMeanings);
          double short_z = rng.Uniform(0.3, 0.4);
          spec.words = {{"novel_adj", adjective}, {"adv", less ? "less " : ""}};
          if (with_nouns_) {
            auto [dragged_noun, base_noun] = DrawNouns(rng);
            spec.words.push_back({kDraggedNounSlot, dragged_noun});
            spec.words.push_back({kBaseNounSlot, base_noun});
            spec.prompt = NounDefinitions(rng, "dragged_obj") + " " + DemoSentences() +
                          "Put the {adv}{novel_adj} {" + kDraggedNounSlot + "} into the {" +
                          kBaseNounSlot + "}.";
          }
          spec.prompt = WithWords(spec.prompt, spec.words);
          AddDemos(rng, lists, meaning, short_z, spec);

          std::string base_kind = rng.Choice(lists.base_kinds);
          int b = AddRandomObject(spec, layout, rng, "base_obj", base_kind,
                                  rng.Choice(lists.base_textures), true);
          std::string kind = rng.Choice(lists.kinds);
          auto [with, without] = Looks(meaning, rng.Choice(lists.textures), short_z);
          if (less) std::swap(with, without);
          int d = AddWearing(spec, layout, rng, "dragged_obj", kind, with);
          spec.distractors = {AddWearing(spec, layout, rng, "distractor_0", kind, without)};
          if (with_nouns_) AddGeometricDistractors(rng, lists, kind, base_kind, spec, layout);
          spec.bases = {b};
          spec.dragged = {d};
          const world::ObjectSpec& base = spec.scene.objects[b - 1];
          spec.placeholders.push_back(NeutralPlaceholder("dragged_obj", spec.scene.objects[d - 1]));
          spec.placeholders.push_back(NeutralPlaceholder("base_obj", base));
          Goal into{.object = d, .target = base.position, .pos_eps = 0.1};
          spec.stages = {{"put the dragged object into the base", {into}}};
        });
  }

 private:
  // the three example pairs: one shape each, the first image with the adjective
  static void AddDemos(Rng& rng, const Lists& lists, Meaning meaning, double short_z,
                       EpisodeSpec& spec) {
    for (int k = 1; k <= kDemos; ++k) {
      world::ObjectSpec o = MakeObject("demo_obj", rng.Choice(lists.kinds), "", {}, 0, true);
      auto [with, without] = Looks(meaning, rng.Choice(lists.textures), short_z);
      for (auto [name, look] :
           {std::pair{"demo_blicker_obj_", with}, std::pair{"demo_less_blicker_obj_", without}}) {
        Placeholder p = ObjectPlaceholder(name + std::to_string(k), Wearing(o, look));
        p.description = DescribeLook(o, look);
        spec.placeholders.push_back(std::move(p));
      }
    }
  }

  // a movable object of `kind` wearing `look` at a free spot
  static int AddWearing(EpisodeSpec& spec, Layout& layout, Rng& rng, const std::string& name,
                        const std::string& kind, const Look& look) {
    int id = AddRandomObject(spec, layout, rng, name, kind, look.texture, false);
    spec.scene.objects[id - 1] = Wearing(spec.scene.objects[id - 1], look);
    return id;
  }

  // 08's two more distractors: shapes other than the dragged object's and the base's, from both
  // lists (a base shape stands fixed), textures from both lists
  static void AddGeometricDistractors(Rng& rng, const Lists& lists, const std::string& kind,
                                      const std::string& base_kind, EpisodeSpec& spec,
                                      Layout& layout) {
    NameList kinds, textures = lists.textures;
    for (const NameList* list : {&lists.kinds, &lists.base_kinds}) {
      for (const std::string& k : *list) {
        if (k != kind && k != base_kind) kinds.push_back(k);
      }
    }
    textures.insert(textures.end(), lists.base_textures.begin(), lists.base_textures.end());
    for (int i = 1; i <= kGeometricDistractors; ++i) {
      std::string k = rng.Choice(kinds);
      bool fixed =
          std::find(lists.base_kinds.begin(), lists.base_kinds.end(), k) != lists.base_kinds.end();
      spec.distractors.push_back(AddRandomObject(
          spec, layout, rng, "distractor_" + std::to_string(i), k, rng.Choice(textures), fixed));
    }
  }

  bool with_nouns_;
  TaskInfo info_;
};

}  // namespace

std::unique_ptr<Task> MakeNovelAdj() { return std::make_unique<NovelAdjective>(false); }
std::unique_ptr<Task> MakeNovelAdjAndNoun() { return std::make_unique<NovelAdjective>(true); }

}  // namespace i2a::tasks::internal
