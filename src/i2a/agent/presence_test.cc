// Present and absent objects named in words, over the scenes the tasks generate: every object a
// task's prompt names (its placeholders' descriptions) is found on the table as the program's
// CLIPRetrieval sees it (classic segmenter, features retriever, the top view before any action),
// and words naming a coloured texture and a shape nothing on the table looks like, or a shape
// alone that nothing on the table has, are refused (rates: see the test).
// I2A_PRESENCE_SEEDS=FIRST-LAST widens the seeds (seeds 0-2 by default, to keep the test short),
// I2A_PRESENCE_TASKS=a,b narrows the tasks.
#include "i2a/perception/presence.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "i2a/assets/catalogue.h"
#include "i2a/perception/segmenter.h"
#include "i2a/perception/text_query.h"
#include "i2a/perception/vocabulary.h"
#include "i2a/tasks/task.h"

namespace i2a::perception {
namespace {

struct SeedRange {
  uint64_t first = 0, last = 2;
};

SeedRange Seeds() {
  SeedRange r;
  if (const char* s = std::getenv("I2A_PRESENCE_SEEDS")) {
    std::string text = s;
    size_t dash = text.find('-');
    r.first = std::stoull(text.substr(0, dash));
    r.last = dash == std::string::npos ? r.first : std::stoull(text.substr(dash + 1));
  }
  return r;
}

bool Chosen(const std::string& task) {
  const char* s = std::getenv("I2A_PRESENCE_TASKS");
  return !s || ("," + std::string(s) + ",").find("," + task + ",") != std::string::npos;
}

// each crop's best names, for a failure's message
std::string Classified(const Retriever& retriever, const std::vector<Crop>& crops) {
  std::vector<std::string> textures = TextureNames(CatalogueVocabulary()),
                           kinds = KindNames(CatalogueVocabulary());
  std::vector<std::vector<int>> t = RankNames(retriever, crops, textures, 5),
                                k = RankNames(retriever, crops, kinds, 4);
  std::string out;
  for (size_t i = 0; i < crops.size(); ++i) {
    out += "\n  crop " + std::to_string(i) + ":";
    for (int j : t[i]) out += " " + textures[j] + ",";
    out += " /";
    for (int j : k[i]) out += " " + kinds[j] + ",";
  }
  return out;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// the scene's objects as the vocabulary's (texture, kind) indices (ground truth, for the test)
std::vector<std::pair<int, int>> SceneLooks(const tasks::EpisodeSpec& spec) {
  std::vector<std::pair<int, int>> looks;
  for (const world::ObjectSpec& o : spec.scene.objects) {
    int t = IndexOf(TextureNames(CatalogueVocabulary()), o.texture),
        k = IndexOf(KindNames(CatalogueVocabulary()), o.kind);
    if (t >= 0 && k >= 0) looks.push_back({t, k});
  }
  return looks;
}

// whether words describing (texture, kind) could be said of one of the scene's objects
bool SceneAgrees(const std::vector<std::pair<int, int>>& looks, const std::string& words) {
  TextQuery q = ParseTextQuery(words, CatalogueVocabulary());
  return std::any_of(looks.begin(), looks.end(), [&](const std::pair<int, int>& l) {
    return AgreesWith(q, CatalogueVocabulary(), l.first, l.second);
  });
}

// whether words could fairly be taken for one of the scene's objects (where the evidence is
// ambiguous, presence.h): the texture named (a half-hidden object's shape is no evidence), or a
// shape of the family named (or a base) that shares a colour with the words
bool SceneLooksLike(const std::vector<std::pair<int, int>>& looks, const std::string& words) {
  const Vocabulary& v = CatalogueVocabulary();
  TextQuery q = ParseTextQuery(words, v);
  return std::any_of(looks.begin(), looks.end(), [&](const std::pair<int, int>& l) {
    bool base = assets::FindKind(v.kinds[l.second].name).base_type != assets::BaseType::kNone;
    if (TextureAgrees(q, v, l.first)) return true;  // of any shape
    return (KindAgrees(q, v, l.second) || base) && SharesAColour(q, v, l.first);
  });
}

// the textures named by colours (not materials such as brick or wooden, which are among most
// crops' ten best textures, so their absence is rarely clear)
std::vector<std::string> ColouredTextures() {
  const Vocabulary& v = CatalogueVocabulary();
  std::vector<std::string> out;
  for (const TextureWord& t : v.textures) {
    bool coloured = std::any_of(t.words.begin(), t.words.end(), [&](const std::string& w) {
      return std::find(v.colours.begin(), v.colours.end(), w) != v.colours.end();
    });
    if (coloured) out.push_back(t.name);
  }
  return out;
}

// a coloured texture and a kind nothing on the table looks like, chosen by the seed
std::string AbsentWords(const std::vector<std::pair<int, int>>& looks, uint64_t seed) {
  std::vector<std::string> textures = ColouredTextures(), kinds = KindNames(CatalogueVocabulary());
  for (size_t n = 0; n < textures.size() * kinds.size(); ++n) {
    size_t i = (seed * 7919 + n * 104729) % (textures.size() * kinds.size());
    std::string words = "the " + textures[i % textures.size()] + " " + kinds[i / textures.size()];
    if (!SceneLooksLike(looks, words)) return words;
  }
  return "";
}

struct Tally {
  int present = 0, present_refused = 0, absent = 0, absent_found = 0;
  // the same for words naming a shape alone ("the star")
  int shapes = 0, shapes_refused = 0, absent_shapes = 0, absent_shapes_found = 0;
};

// a kind no object on the table has, nor one of its family ("the letter" is any letter), chosen
// by the seed
std::string AbsentShape(const std::vector<std::pair<int, int>>& looks, uint64_t seed) {
  std::vector<std::string> kinds = KindNames(CatalogueVocabulary());
  for (size_t n = 0; n < kinds.size(); ++n) {
    std::string words = "the " + kinds[(seed * 7919 + n) % kinds.size()];
    TextQuery q = ParseTextQuery(words, CatalogueVocabulary());
    bool seen = std::any_of(looks.begin(), looks.end(), [&](const std::pair<int, int>& l) {
      return KindAgrees(q, CatalogueVocabulary(), l.second);
    });
    if (!seen) return words;
  }
  return "";
}

// every object's shape named alone is found, and a shape nothing on the table has is refused
void CheckShapes(const Retriever& retriever, const std::vector<Crop>& crops,
                 const std::vector<std::pair<int, int>>& looks, uint64_t seed,
                 const std::string& where, Tally& tally) {
  std::vector<std::string> kinds = KindNames(CatalogueVocabulary());
  for (const std::pair<int, int>& l : looks) {
    if (assets::FindKind(kinds[l.second]).role == assets::Role::kProp) continue;
    std::string words = "the " + kinds[l.second];
    ++tally.shapes;
    if (std::optional<std::string> why = WhyAbsent(retriever, crops, words)) {
      ++tally.shapes_refused;
      std::printf("%s%s%s\n", where.c_str(), why->c_str(), Classified(retriever, crops).c_str());
    }
  }
  std::string absent = AbsentShape(looks, seed);
  if (absent.empty()) return;
  ++tally.absent_shapes;
  if (!WhyAbsent(retriever, crops, absent)) {
    ++tally.absent_shapes_found;
    std::printf("%s'%s' is not on the table and was not refused%s\n", where.c_str(), absent.c_str(),
                Classified(retriever, crops).c_str());
  }
}

void Check(const std::string& task, assets::Level level, uint64_t seed, Tally& tally) {
  tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(level, seed);
  world::World w(spec.scene);
  // the robot's look: the top view with its depth image, no ground truth
  Frame top{w.Observe().top.rgb.clone(), {}, {}, w.ObserveTopDepth().clone()};
  std::vector<Crop> crops = MakeCrops(top, MakeSegmenter("classic")->Segment(top, {}));
  auto retriever = MakeRetriever("features");
  std::vector<std::pair<int, int>> looks = SceneLooks(spec);
  std::string where = task + " L" + std::to_string(static_cast<int>(level)) + " seed " +
                      std::to_string(seed) + ": ";
  for (const tasks::Placeholder& p : spec.placeholders) {
    if (p.type != tasks::Placeholder::Type::kObject || p.description.empty()) continue;
    // a sweeping task's line is drawn on the table, not an object a program retrieves
    if (assets::FindKind(p.scene.objects.at(0).kind).role == assets::Role::kProp) continue;
    if (!SceneAgrees(looks, p.description)) continue;  // a neutral or novel-word image
    ++tally.present;
    std::optional<std::string> why = WhyAbsent(*retriever, crops, p.description);
    if (why) {
      ++tally.present_refused;
      ADD_FAILURE() << where << *why << Classified(*retriever, crops);
    }
  }
  CheckShapes(*retriever, crops, looks, seed, where, tally);
  std::string absent = AbsentWords(looks, seed);
  if (absent.empty()) return;
  ++tally.absent;
  if (!WhyAbsent(*retriever, crops, absent)) {
    ++tally.absent_found;
    std::printf("%s'%s' is not on the table and was not refused%s\n", where.c_str(), absent.c_str(),
                Classified(*retriever, crops).c_str());
  }
}

TEST(Presence, NamedObjectsOnTheTableAreFoundAndAbsentOnesRefusedOnEveryTask) {
  SeedRange seeds = Seeds();
  Tally tally;
  for (const std::string& task : tasks::TaskNames()) {
    if (!Chosen(task)) continue;
    const tasks::TaskInfo& info = tasks::FindTask(task).info();
    for (assets::Level level : info.levels) {
      for (uint64_t seed = seeds.first; seed <= seeds.last; ++seed) Check(task, level, seed, tally);
    }
  }
  std::printf("present objects refused: %d of %d; absent objects not refused: %d of %d\n",
              tally.present_refused, tally.present, tally.absent_found, tally.absent);
  std::printf("shapes named alone: present refused %d of %d; absent not refused %d of %d\n",
              tally.shapes_refused, tally.shapes, tally.absent_shapes_found, tally.absent_shapes);
  EXPECT_GT(tally.present, 0);
  EXPECT_EQ(tally.present_refused, 0);
  // a rate: the leniency lets an absent object pass when something on the table shows its
  // colours and the classifier's best names for it agree with its words (docs/llm.md,
  // Refusals); 126 of 126 refused on the default seeds, 420 of 420 on seeds 0-9, 839 of 840 on
  // seeds 100-119, 4,195 to 4,200 of 4,200 on seeds 200-299, 300-399, 400-499 and 500-599
  EXPECT_GE(tally.absent - tally.absent_found, 0.99 * tally.absent);
  EXPECT_GT(tally.absent, 0);
  // a shape named alone: every object's is found; one nothing has is refused unless the
  // classifier's best shapes for something include it within the margins and its own geometry
  // does not rule it out (mask_geometry.h): 0 of 126 passed on the default seeds, 0 of 420 on
  // seeds 0-9, 1 of 840 on seeds 100-119, 6 of 4,200 on seeds 200-299, 17 and 8 of 4,200 on
  // seeds 600-699 and 700-799 (before the geometry 2, 2, 4, 30, 40 and 17)
  EXPECT_GT(tally.shapes, 0);
  EXPECT_EQ(tally.shapes_refused, 0);
  EXPECT_GE(tally.absent_shapes - tally.absent_shapes_found, 0.99 * tally.absent_shapes);
}

}  // namespace
}  // namespace i2a::perception
