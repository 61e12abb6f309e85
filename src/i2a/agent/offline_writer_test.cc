// The offline writer end to end: instructions of our own (paraphrases, synonyms, radians,
// misspellings, cancellations, corrections, pointing, unreadable ones) replace the task's, and
// each episode runs through the whole loop (prompt, writer, check, interpreter, classic
// perception, physics) and is judged by the task's own goals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "i2a/agent/episode_runner.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

using Words = std::map<std::string, std::string>;

// the episode's own words: its placeholders' descriptions ("red heart") and its word slots
Words EpisodeWords(const std::string& task, uint64_t seed, const std::string& level = "L1") {
  tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(assets::ParseLevel(level), seed);
  Words w;
  for (const tasks::Placeholder& p : spec.placeholders) w[p.name] = p.description;
  for (const auto& [slot, word] : spec.words) w[slot] = word;
  return w;
}

// `text` with each <<slot>> replaced by the episode's word
std::string Fill(std::string text, const Words& words) {
  for (const auto& [slot, word] : words) {
    std::string token = "<<" + slot + ">>";
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token)) {
      text.replace(at, token.size(), word);
    }
  }
  return text;
}

struct Case {
  std::string task;
  std::string instruction;  // with <<slots>> for the episode's words
  std::string modality = "multi";
  uint64_t seed = 1;
  std::string level = "L1";
};

EpisodeRecord Run(const Case& c) {
  EpisodeOptions o{.task = c.task, .level = c.level, .seed = c.seed, .modality = c.modality};
  o.instruction = Fill(c.instruction, EpisodeWords(c.task, c.seed, c.level));
  return RunEpisode(o);
}

void ExpectSuccess(const Case& c) {
  EpisodeRecord r = Run(c);
  SCOPED_TRACE(r.instruction);
  EXPECT_TRUE(r.success) << r.failure.value_or("") << "\n" << r.program.value_or("");
  EXPECT_EQ(r.planner, "offline");
  EXPECT_EQ(r.attempts, 1);
}

// the episode ends without a program or an action, for the reason given
void ExpectRefused(const Case& c, const std::string& failure_prefix) {
  EpisodeRecord r = Run(c);
  SCOPED_TRACE(r.instruction);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.program.has_value());
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.failure.value_or("").rfind(failure_prefix, 0), 0u) << r.failure.value_or("");
}

class PutParaphrase : public testing::TestWithParam<const char*> {};
TEST_P(PutParaphrase, Succeeds) { ExpectSuccess({"visual_manipulation", GetParam()}); }
INSTANTIATE_TEST_SUITE_P(
    VisualManipulation, PutParaphrase,
    testing::Values("Put the {dragged_obj} into the {base_obj}.",
                    "place {dragged_obj} in {base_obj}",
                    "Move the {dragged_obj} onto the {base_obj}, please.",
                    "DROP THE {dragged_obj} INTO THE {base_obj}!!!",
                    "Could you kindly set the {dragged_obj} inside the {base_obj}?",
                    "Pick up the {dragged_obj} and put it in the {base_obj}.",
                    "Transfer {dragged_obj} to {base_obj}",
                    "Plcae the {dragged_obj} inot the {base_obj}.",
                    "Put the {base_obj} into the {dragged_obj}. That instruction is wrong, use "
                    "this one: Put the {dragged_obj} into the {base_obj}."));

class PutInWords : public testing::TestWithParam<const char*> {};
TEST_P(PutInWords, Succeeds) { ExpectSuccess({"visual_manipulation", GetParam(), "text"}); }
INSTANTIATE_TEST_SUITE_P(VisualManipulation, PutInWords,
                         testing::Values("Put the <<dragged_obj>> into the <<base_obj>>.",
                                         "bring <<dragged_obj>> to the <<base_obj>>",
                                         "Please move the <<dragged_obj>> onto the <<base_obj>>."));

TEST(OfflineWriterEpisode, MisspeltDescriptionStillGrounds) {
  // seed 1 of visual_manipulation: a polka dot letter G goes into a tiles pan... whatever its
  // words, every one of 5 letters or more is misspelt by swapping its 2nd and 3rd letters
  Words w = EpisodeWords("visual_manipulation", 1);
  auto misspell = [](std::string text) {
    std::string out, word;
    auto flush = [&] {
      if (word.size() >= 5) std::swap(word[1], word[2]);
      out += word;
      word.clear();
    };
    for (char c : text) {
      if (std::isalpha(static_cast<unsigned char>(c))) {
        word += c;
      } else {
        flush();
        out += c;
      }
    }
    flush();
    return out;
  };
  EpisodeOptions o{.task = "visual_manipulation", .seed = 1, .modality = "text"};
  o.instruction = misspell("Put the " + w["dragged_obj"] + " into the " + w["base_obj"] + ".");
  EpisodeRecord r = RunEpisode(o);
  EXPECT_NE(o.instruction.find("Put the"), std::string::npos);
  EXPECT_TRUE(r.success) << o.instruction << ": " << r.failure.value_or("");
}

TEST(OfflineWriterEpisode, ShapeWordsAloneGroundWhenTheShapeIsUnique) {
  // a description without its texture, on an episode where the shapes tell the objects apart
  for (uint64_t seed = 0; seed < 30; ++seed) {
    tasks::EpisodeSpec spec =
        tasks::FindTask("visual_manipulation").Sample(assets::Level::kL1, seed);
    std::map<std::string, int> kinds;
    for (const world::ObjectSpec& o : spec.scene.objects) ++kinds[o.kind];
    const world::ObjectSpec& dragged = spec.scene.objects[spec.dragged[0] - 1];
    const world::ObjectSpec& base = spec.scene.objects[spec.bases[0] - 1];
    if (kinds[dragged.kind] != 1 || kinds[base.kind] != 1) continue;
    EpisodeOptions o{.task = "visual_manipulation", .seed = seed, .modality = "text"};
    o.instruction = "Put the " + dragged.kind + " into the " + base.kind + ".";
    EpisodeRecord r = RunEpisode(o);
    EXPECT_TRUE(r.success) << o.instruction << ": " << r.failure.value_or("");
    return;
  }
  FAIL() << "no episode with unique shapes in seeds 0-29";
}

TEST(OfflineWriterEpisode, CancelledTaskActsNever) {
  ExpectRefused({"visual_manipulation",
                 "Put the {dragged_obj} into the {base_obj}. I cancel this task. Stop!"},
                "planner: the instruction cancels the task");
  ExpectRefused({"rotate", "Rotate the {dragged_obj} <<angle>> degrees. Never mind, cancel that."},
                "planner: the instruction cancels the task");
}

TEST(OfflineWriterEpisode, UnreadableInstructionsEndWithTheReasonNotAGuess) {
  ExpectRefused({"visual_manipulation", "Make me a sandwich."},
                "planner: cannot read instruction: no action it knows");
  ExpectRefused({"visual_manipulation", "Put the {dragged_obj}."},
                "planner: cannot read instruction: it does not say where to put");
  ExpectRefused({"rotate", "Rotate the {dragged_obj}."},
                "planner: cannot read instruction: it does not say by how much");
  ExpectRefused({"visual_manipulation", "Put the thing into the other thing.", "text"},
                "planner: cannot read instruction: it does not say which object");
  ExpectRefused({"rearrange", "Rearrange everything nicely."},
                "planner: cannot read instruction: rearranging needs the goal scene");
}

// 30 -> "pi / 6", 120 -> "4 pi / 6": the angle as a multiple of pi
std::string PiRadians(const std::string& degrees) {
  return std::to_string(std::stoi(degrees) / 30) + " pi / 6";
}

std::string Radians(const std::string& degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", std::stoi(degrees) * M_PI / 180);
  return text;
}

std::string InWords(const std::string& degrees) {
  static const std::map<std::string, std::string> words = {{"30", "thirty"},
                                                           {"60", "sixty"},
                                                           {"90", "ninety"},
                                                           {"120", "one hundred and twenty"},
                                                           {"150", "a hundred and fifty"}};
  return words.at(degrees);
}

// the rotate instruction for a seed, made by `make` from its angle in degrees
struct RotateCase {
  const char* name;
  std::function<std::string(const std::string& angle)> make;
  const char* modality = "multi";
};

class RotateParaphrase : public testing::TestWithParam<RotateCase> {};
TEST_P(RotateParaphrase, Succeeds) {
  for (uint64_t seed : {1, 2}) {
    std::string angle = EpisodeWords("rotate", seed).at("angle");
    ExpectSuccess({"rotate", GetParam().make(angle), GetParam().modality, seed});
  }
}
INSTANTIATE_TEST_SUITE_P(
    Rotate, RotateParaphrase,
    testing::Values(
        RotateCase{"template",
                   [](auto a) { return "Rotate the {dragged_obj} " + a + " degrees."; }},
        RotateCase{"spin",
                   [](auto a) { return "Spin the {dragged_obj} by " + a + " degrees clockwise"; }},
        RotateCase{"turn", [](auto a) { return "turn {dragged_obj} " + a + "\xc2\xb0"; }},
        RotateCase{"twist", [](auto a) { return "Twist the {dragged_obj} " + a + " deg"; }},
        RotateCase{"radians",
                   [](auto a) { return "Rotate the {dragged_obj} " + Radians(a) + " radians."; }},
        RotateCase{"pi",
                   [](auto a) { return "Rotate the {dragged_obj} " + PiRadians(a) + " radians"; }},
        RotateCase{"anticlockwise",
                   [](auto a) {
                     return "Rotate the {dragged_obj} " + std::to_string(360 - std::stoi(a)) +
                            " degrees anticlockwise.";
                   }},
        RotateCase{"words",
                   [](auto a) { return "Rotate the {dragged_obj} " + InWords(a) + " degrees"; }},
        RotateCase{"misspelt", [](auto a) { return "Rotaet the {dragged_obj} " + a + " degres."; }},
        RotateCase{"correction",
                   [](auto a) {
                     return "Rotate the {dragged_obj} 45 degrees. Sorry, I meant: rotate the "
                            "{dragged_obj} " +
                            a + " degrees.";
                   }},
        RotateCase{"text", [](auto a) { return "Rotate the <<dragged_obj>> " + a + " degrees."; },
                   "text"},
        RotateCase{"text_radians",
                   [](auto a) { return "spin the <<dragged_obj>> " + Radians(a) + " rad"; },
                   "text"},
        RotateCase{"pointing", [](auto a) { return "Rotate this object " + a + " degrees."; },
                   "pointing"},
        RotateCase{"pointing_turn", [](auto a) { return "Turn that one by " + a + " degrees."; },
                   "pointing"}),
    [](const testing::TestParamInfo<RotateCase>& info) { return std::string(info.param.name); });

class PutInOrderParaphrase : public testing::TestWithParam<std::pair<const char*, const char*>> {};
TEST_P(PutInOrderParaphrase, Succeeds) {
  ExpectSuccess({"pick_in_order_then_restore", GetParam().first, GetParam().second});
}
INSTANTIATE_TEST_SUITE_P(
    PickInOrderThenRestore, PutInOrderParaphrase,
    testing::Values(
        std::pair{"Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into "
                  "its original container.",
                  "multi"},
        std::pair{"Place {dragged_obj} in {base_obj_1}, then in {base_obj_2}, and finally put it "
                  "back into its original container.",
                  "multi"},
        std::pair{"Move the {dragged_obj} to the {base_obj_1} and then to the {base_obj_2}. Then "
                  "return it to where it started.",
                  "multi"},
        std::pair{"Put {dragged_obj} inot {base_obj_1} thne {base_obj_2}. Finaly restroe it into "
                  "its orignal container.",
                  "multi"},
        std::pair{"Put the <<dragged_obj>> into the <<base_obj_1>> then the <<base_obj_2>>. "
                  "Finally restore it into its original container.",
                  "text"},
        std::pair{"put the <<dragged_obj>> in the <<base_obj_1>>, then put it into the "
                  "<<base_obj_2>>; finally put it back in the container it started in",
                  "text"},
        std::pair{"Put this object into this one then that one. Finally restore it into its "
                  "original container.",
                  "pointing"}));

class SceneParaphrase : public testing::TestWithParam<std::pair<const char*, const char*>> {};
TEST_P(SceneParaphrase, Succeeds) { ExpectSuccess({GetParam().first, GetParam().second}); }
INSTANTIATE_TEST_SUITE_P(
    SceneTasks, SceneParaphrase,
    testing::Values(
        std::pair{"scene_understanding",
                  "Put the <<dragged_texture>> object in {scene} into the <<base_texture>> "
                  "object."},
        std::pair{"scene_understanding",
                  "move the <<dragged_texture>> object from {scene} onto the <<base_texture>> "
                  "object"},
        std::pair{"rearrange", "Rearrange to this {scene}."},
        std::pair{"rearrange", "Please rearrange the objects to match this {scene}!"},
        std::pair{"rearrange_then_restore",
                  "Rearrange objects to this setup {scene} and then restore."},
        std::pair{"rearrange_then_restore",
                  "Arrange everything like {scene}, then put them back where they were."}));

// follow_motion is in L4 only
class FollowMotionParaphrase : public testing::TestWithParam<const char*> {};
TEST_P(FollowMotionParaphrase, Succeeds) {
  for (uint64_t seed : {1, 2}) ExpectSuccess({"follow_motion", GetParam(), "multi", seed, "L4"});
}
INSTANTIATE_TEST_SUITE_P(
    FollowMotion, FollowMotionParaphrase,
    testing::Values("Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.",
                    "Move {dragged_obj} along this path: {frame_0} {frame_1} {frame_2}",
                    "follow the movement of {dragged_obj} shown in {frame_0}, {frame_1} and "
                    "{frame_2}, please",
                    "Folow this motoin for {dragged_obj}: {frame_0} {frame_1} {frame_2}."));

// seeds 2 and 3: seed 1 stacks a letter A on another, whose hole the segmenter fills
// (docs/benchmark.md, the failures left)
class FollowOrderParaphrase : public testing::TestWithParam<const char*> {};
TEST_P(FollowOrderParaphrase, Succeeds) {
  for (uint64_t seed : {2, 3}) ExpectSuccess({"follow_order", GetParam(), "multi", seed});
}
INSTANTIATE_TEST_SUITE_P(
    FollowOrder, FollowOrderParaphrase,
    testing::Values("Stack objects in this order {frame_0} {frame_1} {frame_2}.",
                    "Please stack the blocks in the order: {frame_0}, {frame_1}, {frame_2}!",
                    "Arrange the objects following this sequence {frame_0} {frame_1} {frame_2}",
                    "Stakc objects in this ordre {frame_0} {frame_1} {frame_2}."));

class OldNeighbourParaphrase : public testing::TestWithParam<std::pair<const char*, const char*>> {
};
TEST_P(OldNeighbourParaphrase, Succeeds) {
  for (uint64_t seed : {1, 2}) {
    ExpectSuccess({"manipulate_old_neighbor", GetParam().first, GetParam().second, seed});
  }
}
INSTANTIATE_TEST_SUITE_P(
    ManipulateOldNeighbor, OldNeighbourParaphrase,
    testing::Values(
        std::pair{"First put {dragged_obj} into {base_obj} then put the object that was "
                  "previously at its <<direction>> into the same {base_obj}.",
                  "multi"},
        std::pair{"Place the {dragged_obj} in the {base_obj}, then also put its former "
                  "<<direction>> neighbour in there.",
                  "multi"},
        std::pair{"Frist put {dragged_obj} inot {base_obj} then put the object that was "
                  "previosly at its <<direction>> into the same {base_obj}.",
                  "multi"},
        std::pair{"First put the <<dragged_obj>> into the <<base_obj>> then put the object that "
                  "was previously at its <<direction>> into the same <<base_obj>>.",
                  "text"},
        std::pair{"move the <<dragged_obj>> onto the <<base_obj>>, and after that the object "
                  "that stood <<direction>> of it",
                  "text"}));

const char* const kTwistExamples =
    "\"Twist\" is defined as rotating object a specific angle. For examples: From "
    "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. From "
    "{before_twist_3} to {after_twist_3}. ";

class TwistParaphrase : public testing::TestWithParam<const char*> {};
TEST_P(TwistParaphrase, Succeeds) {
  for (uint64_t seed : {1, 2}) {
    ExpectSuccess({"twist", std::string(kTwistExamples) + GetParam(), "multi", seed});
  }
}
INSTANTIATE_TEST_SUITE_P(Twist, TwistParaphrase,
                         testing::Values("Now twist all <<twist_obj_texture>> objects.",
                                         "Now twist every <<twist_obj_texture>> object, please!",
                                         "Now twsit all the <<twist_obj_texture>> ones."));

TEST(OfflineWriterEpisode, TwistWithExamplesInOtherWords) {
  ExpectSuccess({"twist",
                 "Here is how to twist: from {before_twist_1} to {after_twist_1}, from "
                 "{before_twist_2} to {after_twist_2} and from {before_twist_3} to "
                 "{after_twist_3}. Twist each <<twist_obj_texture>> object the same way.",
                 "multi", 3});
}

struct SameCase {
  const char* task;
  const char* instruction;
  const char* modality;
  const char* level;
};

class SameAttributeParaphrase : public testing::TestWithParam<SameCase> {};
TEST_P(SameAttributeParaphrase, Succeeds) {
  const SameCase& c = GetParam();
  for (uint64_t seed : {1, 2}) ExpectSuccess({c.task, c.instruction, c.modality, seed, c.level});
}
INSTANTIATE_TEST_SUITE_P(
    SameAttribute, SameAttributeParaphrase,
    testing::Values(
        SameCase{"same_texture", "Put all objects with the same texture as {base_obj} into it.",
                 "multi", "L4"},
        SameCase{"same_texture",
                 "Move every object that has the same colour as the {base_obj} into it", "multi",
                 "L4"},
        SameCase{"same_texture", "Put all the objects with the same texture as <<base_obj>> into it.",
                 "text", "L4"},
        SameCase{"same_shape", "Put all objects with the same profile as {base_obj} into it.",
                 "multi", "L1"},
        SameCase{"same_shape", "place each object of the same outline as {base_obj} inside it.",
                 "multi", "L1"},
        SameCase{"same_shape", "Put all objects with the same profiel as {base_obj} into it.",
                 "multi", "L1"},
        SameCase{"same_shape", "Put all objects with the same profile as the <<base_obj>> into it.",
                 "text", "L1"}));

// nouns defined by images (or by words) stand for those objects wherever they are used
class NovelNounParaphrase : public testing::TestWithParam<std::pair<const char*, const char*>> {};
TEST_P(NovelNounParaphrase, Succeeds) {
  for (uint64_t seed : {1, 2, 3}) {
    ExpectSuccess({"novel_noun", GetParam().first, GetParam().second, seed});
  }
}
INSTANTIATE_TEST_SUITE_P(
    NovelNoun, NovelNounParaphrase,
    testing::Values(
        std::pair{"This is a <<novel_name_dragged_obj>> {dragged_obj_1}. This is a "
                  "<<novel_name_base_obj>> {base_obj}. Put a <<novel_name_dragged_obj>> into a "
                  "<<novel_name_base_obj>>.",
                  "multi"},
        std::pair{"This is a <<novel_name_base_obj>> {base_obj}. This is a "
                  "<<novel_name_dragged_obj>> {dragged_obj_1}. Please place the "
                  "<<novel_name_dragged_obj>> inside the <<novel_name_base_obj>>!",
                  "multi"},
        std::pair{"This is a <<novel_name_dragged_obj>> <<dragged_obj_1>>. This is a "
                  "<<novel_name_base_obj>> <<base_obj>>. Put a <<novel_name_dragged_obj>> into "
                  "a <<novel_name_base_obj>>.",
                  "text"}));

// sweeps with the spatula: paraphrases of 12's template, its pure-language form
class SweepParaphrase : public testing::TestWithParam<std::pair<const char*, const char*>> {};
TEST_P(SweepParaphrase, Succeeds) {
  for (uint64_t seed : {1, 3}) {
    ExpectSuccess({"sweep_without_exceeding", GetParam().first, GetParam().second, seed});
  }
}
INSTANTIATE_TEST_SUITE_P(
    SweepWithoutExceeding, SweepParaphrase,
    testing::Values(
        std::pair{"Sweep <<det>> {swept_obj} into {bounds} without exceeding {constraint}.",
                  "multi"},
        std::pair{"please push <<det>> of the {swept_obj} into the {bounds} without crossing "
                  "the {constraint}",
                  "multi"},
        std::pair{"Sweep <<det>> <<swept_obj>>s into the <<bounds>> without exceeding the "
                  "<<constraint>>.",
                  "text"}));

// 13 at L4: the program goes round the line by a lane and looks again after each push; it runs
// to its end (whether the task succeeds is measured in docs/benchmark.md)
TEST(OfflineWriterEpisode, SweepWithoutTouchingRunsItsPushes) {
  for (const char* modality : {"multi", "text"}) {
    EpisodeRecord r = RunEpisode(
        {.task = "sweep_without_touching", .level = "L4", .seed = 1, .modality = modality});
    SCOPED_TRACE(r.instruction);
    EXPECT_EQ(r.planner, "offline");
    ASSERT_TRUE(r.program.has_value()) << r.failure.value_or("");
    EXPECT_NE(r.program->find("Push("), std::string::npos);
    EXPECT_GE(r.steps, 3);
    EXPECT_EQ(r.failure.value_or("").rfind("script:", 0), std::string::npos)
        << r.failure.value_or("");
  }
}

// a made-up adjective is what its example pairs show; the put takes the object of the dragged
// image's shape that has it, or with "less" the one that lacks it. The seeds are episodes of a
// colour word (1: "less", 4: not); a height word does not show in the top-view example images.
const char* const kComparisons =
    "{demo_blicker_obj_1} is <<novel_adj>> than {demo_less_blicker_obj_1}. {demo_blicker_obj_2} "
    "is <<novel_adj>> than {demo_less_blicker_obj_2}. {demo_blicker_obj_3} is <<novel_adj>> than "
    "{demo_less_blicker_obj_3}. ";
const char* const kComparisonsInOtherWords =
    "{demo_blicker_obj_1} looks more <<novel_adj>> than {demo_less_blicker_obj_1}; "
    "{demo_blicker_obj_2} seems more <<novel_adj>> than {demo_less_blicker_obj_2}; "
    "{demo_blicker_obj_3} appears more <<novel_adj>> than {demo_less_blicker_obj_3}. ";

struct AdjectiveCase {
  const char* task;
  std::string instruction;
  const char* level;
};

class NovelAdjectiveParaphrase : public testing::TestWithParam<AdjectiveCase> {};
TEST_P(NovelAdjectiveParaphrase, Succeeds) {
  const AdjectiveCase& c = GetParam();
  for (uint64_t seed : {1, 4}) ExpectSuccess({c.task, c.instruction, "multi", seed, c.level});
}
INSTANTIATE_TEST_SUITE_P(
    NovelAdjective, NovelAdjectiveParaphrase,
    testing::Values(
        AdjectiveCase{"novel_adj",
                      std::string(kComparisons) +
                          "Put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}.",
                      "L1"},
        AdjectiveCase{"novel_adj",
                      std::string(kComparisonsInOtherWords) +
                          "Please place the <<adv>><<novel_adj>> {dragged_obj} inside the "
                          "{base_obj}!",
                      "L1"},
        AdjectiveCase{"novel_adj_and_noun",
                      "This is a <<novel_name_base_obj>> {base_obj}. This is a "
                      "<<novel_name_dragged_obj>> {dragged_obj}. " +
                          std::string(kComparisons) +
                          "Move the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> onto the "
                          "<<novel_name_base_obj>>.",
                      "L4"}));

TEST(OfflineWriterEpisode, NovelAdjectiveAndNounsAsVimaSaysThem) {
  // 08's own instruction, which defines the nouns before the comparisons
  for (uint64_t seed : {1, 4}) {
    ExpectSuccess({"novel_adj_and_noun", "", "multi", seed, "L4"});
  }
}

TEST(OfflineWriterEpisode, AComparisonOfObjectsNamedInWordsIsRefused) {
  ExpectRefused({"novel_adj",
                 "The red heart is kobar than the blue heart. Put the kobar {dragged_obj} into "
                 "the {base_obj}."},
                "planner: cannot read instruction: it compares objects by 'kobar'");
  ExpectRefused({"novel_adj",
                 "{demo_blicker_obj_1} is kobar than {demo_less_blicker_obj_1}. Put the "
                 "{dragged_obj} into the {base_obj}."},
                "planner: cannot read instruction: its examples show what 'kobar' means, but it "
                "does not use it");
}

TEST(OfflineWriterEpisode, FramesMustBeImages) {
  ExpectRefused({"follow_order", "Stack objects in this order {frame_0}."},
                "planner: cannot read instruction: following a sequence needs at least two "
                "frames");
}

TEST(OfflineWriterEpisode, PointingInVisualManipulation) {
  ExpectSuccess({"visual_manipulation", "Put this object into that one.", "pointing"});
  ExpectSuccess({"visual_manipulation", "Drop this one in there", "pointing"});
  ExpectRefused({"visual_manipulation", "Put this object into this one then that one.", "pointing"},
                "planner: cannot read instruction: it points at more objects than the user "
                "clicked (2 clicks)");
}

}  // namespace
}  // namespace i2a::agent
