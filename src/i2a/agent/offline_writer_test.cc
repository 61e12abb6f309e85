// The offline writer end to end: instructions of our own (paraphrases, synonyms, radians,
// misspellings, cancellations, corrections, pointing, unreadable ones) replace the task's, and
// each episode runs through the whole loop (prompt, writer, check, interpreter, classic
// perception, physics) and is judged by the task's own goals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "i2a/agent/episode_runner.h"
#include "i2a/api/action_resolver.h"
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

int Successes(EpisodeOptions o, uint64_t first, uint64_t last, std::string& failures);

// a rate over seeds 0-9, not seeds picked around the failures: every seed and wording succeeds
// since a pick holds a stacked letter A on its material, not in the holes the table shows
// through, and a move is found whatever its texture is named in the next frame (before: 8 of
// 10, seeds 1 and 6 failed; now 100 of 100 on seeds 0-99 with VIMA's sentence, 99 at L2)
class FollowOrderParaphrase : public testing::TestWithParam<const char*> {};
TEST_P(FollowOrderParaphrase, SucceedsOnTheSeedRange) {
  std::string failures;
  EpisodeOptions o{.task = "follow_order", .level = "L1", .instruction = GetParam()};
  EXPECT_GE(Successes(o, 0, 9, failures), 10) << failures;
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
        SameCase{"same_texture",
                 "Put all the objects with the same texture as <<base_obj>> into it.", "text",
                 "L4"},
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

// how many of the episodes (task, level, seeds first..last, modality) the offline writer's
// program gets right, and the failures, one a line
int Successes(EpisodeOptions o, uint64_t first, uint64_t last, std::string& failures) {
  int n = 0;
  for (o.seed = first; o.seed <= last; ++o.seed) {
    EpisodeRecord r = RunEpisode(o);
    EXPECT_EQ(r.planner, "offline");
    if (r.success) {
      ++n;
    } else {
      failures += "seed " + std::to_string(o.seed) + ": " + r.failure.value_or("") + "\n";
    }
  }
  return n;
}

// 17 at L1, seed 3057 (a development seed of task 17's, 2500-3499): the first pick's cup comes
// down where the letter's material does not hold it (the cup holds nothing), and neither do the
// program's other picks; verify() sees the letters where they were, and the replanned program's
// first pick comes down elsewhere on the letter (at least kMissClearance from the miss), holds
// it and the episode succeeds (before, the replan's picks came down at the same points)
TEST(OfflineWriterEpisode, APickThatHeldNothingIsTriedElsewhereOnTheObject) {
  EpisodeOptions o{.task = "pick_in_order_then_restore", .level = "L1", .seed = 3057};
  EpisodeRecord r = RunEpisode(o);
  ASSERT_FALSE(r.actions.empty());
  auto held = [](const std::string& action) { return action.ends_with("held an object"); };
  ASSERT_FALSE(held(r.actions.front())) << r.actions.front();
  auto again = std::find_if(r.actions.begin(), r.actions.end(), held);
  ASSERT_NE(again, r.actions.end());
  double x0, y0, x1, y1;
  ASSERT_EQ(std::sscanf(r.actions.front().c_str(), "pick at (%lf, %lf)", &x0, &y0), 2);
  ASSERT_EQ(std::sscanf(again->c_str(), "pick at (%lf, %lf)", &x1, &y1), 2);
  // the record's points are rounded to millimetres
  EXPECT_GE(std::hypot(x1 - x0, y1 - y0), api::kMissClearance - 0.001);
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  EXPECT_EQ(r.attempts, 2);
}

// 13 at L4: the pushes planned round the line's mask and past the other blocks (PlanPush) get
// every one of seeds 0-5 right in both modalities (measured: 30 of 30 on seeds 0-29, multimodal)
TEST(OfflineWriterEpisode, SweepWithoutTouchingSucceedsOnTheSeedRange) {
  for (const char* modality : {"multi", "text"}) {
    std::string failures;
    EpisodeOptions o{.task = "sweep_without_touching", .level = "L4", .modality = modality};
    EXPECT_EQ(Successes(o, 0, 5, failures), 6) << modality << "\n" << failures;
  }
}

// 12 at L1, seeds 80-89: two of them (80, 84) start with a distractor at the zone's open side,
// where a corner of it counts as in the zone; the program pushes it out before it sweeps (both
// failed before it did; measured 9 of 10, seed 88's block pushed along by another crosses the line)
TEST(OfflineWriterEpisode, SweepWithoutExceedingPushesADistractorAtTheMouthOutFirst) {
  std::string failures;
  EpisodeOptions o{.task = "sweep_without_exceeding", .level = "L1"};
  EXPECT_GE(Successes(o, 80, 89, failures), 9) << failures;
}

// 12 at L1, seeds 3020-3069: two of them (3025, 3068) hold a distractor of the swept block's
// mean colour, one plain where the other is textured (MaskTexture tells them apart), and one
// (3056) a distractor with a corner past the zone's open side that only a short push gets out;
// measured 49 of 50 (46 before; seed 3028's block crosses the line)
TEST(OfflineWriterEpisode, SweepWithoutExceedingTellsTexturesApartOnTheSeedRange) {
  std::string failures;
  EpisodeOptions o{.task = "sweep_without_exceeding", .level = "L1"};
  EXPECT_GE(Successes(o, 3020, 3069, failures), 49) << failures;
}

// 13 at L4, seeds 90-99: seed 98's first block lands on the rectangle's side after a way of two
// pushes leaves it short, and the blocks swept then stand across the middle row of places; the
// rows behind and before it leave its last block a way in (measured 10 of 10; 9 before)
TEST(OfflineWriterEpisode, SweepWithoutTouchingFindsAnotherRowWhenTheMiddleOneIsWalledOff) {
  std::string failures;
  EpisodeOptions o{.task = "sweep_without_touching", .level = "L4"};
  EXPECT_GE(Successes(o, 90, 99, failures), 10) << failures;
}

// the layout turned half a turn (the zone opens towards -x): the program reads the zone's open
// side and where the line lies from the masks, so both sweeps still succeed (the generator's
// layout written into the program, as `target_x = zx[1] - 0.04` was, failed all of these)
TEST(OfflineWriterEpisode, SweepsReadTheTurnedLayoutFromTheMasks) {
  for (auto [task, level] :
       {std::pair{"sweep_without_exceeding", "L1"}, std::pair{"sweep_without_touching", "L4"}}) {
    std::string failures;
    EpisodeOptions o{.task = task, .level = level, .turn_sweep_layout = true};
    EXPECT_EQ(Successes(o, 0, 4, failures), 5) << task << "\n" << failures;
  }
}

// a made-up adjective is what its example pairs show; the put takes the object of the dragged
// image's shape that has it, or with "less" the one that lacks it. A colour word shows from above,
// a height word in the front views. Seeds 0-9 hold both kinds of word, with and without "less".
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

constexpr uint64_t kAdjectiveSeeds = 10;

// how many of seeds 0-9 are episodes of a height word (the task's descriptions of its example
// images say "tall" or "short": ground truth, which only the test reads)
int HeightWordSeeds(const std::string& task, const std::string& level) {
  int n = 0;
  for (uint64_t seed = 0; seed < kAdjectiveSeeds; ++seed) {
    tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(assets::ParseLevel(level), seed);
    const tasks::Placeholder* demo = spec.FindPlaceholder("demo_blicker_obj_1");
    const std::string& d = demo->description;
    n += d.find("tall ") != std::string::npos || d.find("short ") != std::string::npos;
  }
  return n;
}

// how many of seeds 0-9 the instruction carries out (each success with the writer's first
// program, whose verify() looked again and saw an object of the dragged shape in the base)
int AdjectiveSuccesses(const std::string& task, const std::string& instruction,
                       const std::string& level) {
  int n = 0;
  for (uint64_t seed = 0; seed < kAdjectiveSeeds; ++seed) {
    EpisodeRecord r = Run({task, instruction, "multi", seed, level});
    if (r.success) {
      EXPECT_EQ(r.attempts, 1) << "seed " << seed;
      bool seen_done = !r.verifications.empty() && r.verifications.back().done == true;
      EXPECT_TRUE(seen_done) << "seed " << seed;
    }
    n += r.success;
  }
  return n;
}

// the floor is the rate measured on these seeds (docs/benchmark.md has 100-episode rates):
// both tasks carry out all ten since neutral-grey images are matched by their outlines (before,
// novel_adj_and_noun's seed 7 retrieved no base)
class NovelAdjectiveParaphrase : public testing::TestWithParam<AdjectiveCase> {};
TEST_P(NovelAdjectiveParaphrase, Succeeds) {
  const AdjectiveCase& c = GetParam();
  EXPECT_GE(HeightWordSeeds(c.task, c.level), 2);
  EXPECT_GE(AdjectiveSuccesses(c.task, c.instruction, c.level), 10);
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
  EXPECT_GE(AdjectiveSuccesses("novel_adj_and_noun", "", "L4"), 10);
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

// --retriever-vocabulary l1l2 knows every texture and shape an L1 episode shows: episodes that
// query by words (visual_manipulation in text), by CLIPClassify (same_shape, twist) and by
// neutral-grey images (novel_adj) write the same programs and run the same actions
TEST(OfflineWriterEpisode, AnL1EpisodeIsTheSameWithTheTrainingVocabulary) {
  const std::vector<std::pair<std::string, std::string>> episodes = {
      {"visual_manipulation", "text"},
      {"visual_manipulation", "multi"},
      {"same_shape", "multi"},
      {"twist", "multi"},
      {"novel_adj", "multi"}};
  for (const auto& [task, modality] : episodes) {
    SCOPED_TRACE(task + " " + modality);
    EpisodeOptions o{.task = task, .seed = 1, .modality = modality};
    EpisodeRecord all = RunEpisode(o);
    o.retriever_vocabulary = "l1l2";
    EpisodeRecord trained = RunEpisode(o);
    EXPECT_TRUE(all.success) << all.failure.value_or("");
    EXPECT_EQ(trained.success, all.success) << trained.failure.value_or("");
    EXPECT_EQ(trained.program, all.program);
    EXPECT_EQ(trained.actions, all.actions);
    EXPECT_EQ(trained.failure, all.failure);
  }
}

// ---- the reader on meaning ----
// A table of instructions in a person's own words, at least ten for each task family (verbs
// WordNet places, pronouns, passive, desire, modal, question and polite forms, verb pairs,
// angles as noun phrases, rearranging said without the word, references split over clauses,
// constraints in other words), each run with the defaults on a real episode; and a table of
// instructions that name something absent or impossible, each refused before any action. Each
// row is a test of its own, so that ctest spreads them.

struct Row {
  const char* name;  // its family's name, then what it shows: "put_verb_pair"
  const char* task;
  std::string instruction;  // with <<slots>> for the episode's words
  const char* modality = "multi";
  uint64_t seed = 1;
  const char* level = "L1";
};

Case CaseOf(const Row& row) {
  return {row.task, row.instruction, row.modality, row.seed, row.level};
}

// ---- carried out ----

const char* const kNounDefinitions =
    "This is a <<novel_name_dragged_obj>> {dragged_obj_1}. This is a <<novel_name_base_obj>> "
    "{base_obj}. ";
std::string Twist(const char* rest) { return kTwistExamples + std::string(rest); }
std::string Nouns(const char* rest) { return kNounDefinitions + std::string(rest); }
std::string Compared(const char* rest) { return kComparisons + std::string(rest); }

const Row kCarriedOut[] = {
    // 01 put
    {"put_verb_pair", "visual_manipulation",
     "Grab the {dragged_obj} and drop it into the {base_obj}."},
    {"put_modal", "visual_manipulation", "The {dragged_obj} should go in the {base_obj}."},
    {"put_desire_passive", "visual_manipulation",
     "I'd like the {dragged_obj} placed into the {base_obj}."},
    {"put_wordnet_stick", "visual_manipulation",
     "Could you please stick the {dragged_obj} in the {base_obj}?"},
    {"put_target_first", "visual_manipulation", "Into the {base_obj}, put the {dragged_obj}."},
    {"put_question_passive", "visual_manipulation",
     "Can the {dragged_obj} be moved onto the {base_obj}?"},
    {"put_pick_then_place", "visual_manipulation",
     "Please pick up the {dragged_obj}, then place it inside the {base_obj}."},
    {"put_slide_over", "visual_manipulation", "Slide the {dragged_obj} over to the {base_obj}."},
    {"put_two_sentences", "visual_manipulation",
     "Take the {dragged_obj}. Put it onto the {base_obj}."},
    {"put_want_you_to", "visual_manipulation",
     "I want you to put the {dragged_obj} into the {base_obj}."},
    {"put_deposit_thanks", "visual_manipulation",
     "Would you deposit the {dragged_obj} in the {base_obj}, thanks."},
    {"put_text_so_that", "visual_manipulation",
     "Move the <<dragged_obj>> so that it ends up in the <<base_obj>>.", "text"},
    {"put_text_lift_set_down", "visual_manipulation",
     "Lift the <<dragged_obj>> and set it down on the <<base_obj>>.", "text"},
    {"put_text_needs_to_go", "visual_manipulation",
     "The <<dragged_obj>> needs to go inside the <<base_obj>>.", "text"},
    {"put_text_relative", "visual_manipulation",
     "Put the <<dragged_obj>>, which is on the table, into the <<base_obj>>.", "text"},
    {"put_pointing_pick_drop", "visual_manipulation", "Pick this up and drop it onto that.",
     "pointing"},
    {"put_pointing_question", "visual_manipulation", "Could you move this one into that one?",
     "pointing"},
    {"put_pointing_goes", "visual_manipulation", "This goes in there.", "pointing"},
    {"put_pointing_goes_there", "visual_manipulation", "this one goes there", "pointing"},
    {"put_arrow", "visual_manipulation", "{dragged_obj} -> {base_obj}"},
    {"put_when_you_can", "visual_manipulation",
     "Take the {dragged_obj} and set it down in the {base_obj} when you get a chance."},
    {"put_place_as_subject", "visual_manipulation",
     "The {base_obj} is where the {dragged_obj} belongs."},
    {"put_place_first_goes", "visual_manipulation", "Into the {base_obj} goes the {dragged_obj}."},
    {"put_snatch_pair", "visual_manipulation",
     "Snatch the {dragged_obj} and drop it in the {base_obj}."},
    {"put_dont_forget", "visual_manipulation",
     "Don't forget to put the {dragged_obj} into the {base_obj}."},
    {"put_not_the_other", "visual_manipulation",
     "Put the <<dragged_obj>> into the <<base_obj>>, not into the other one.", "text"},
    // 03 rotate
    {"rotate_noun_turn", "rotate", "Give the {dragged_obj} a <<angle>> degree turn."},
    {"rotate_modal_passive", "rotate", "The {dragged_obj} should be rotated by <<angle>> degrees."},
    {"rotate_question_through", "rotate",
     "Can you rotate the {dragged_obj} through <<angle>> degrees?"},
    {"rotate_desire", "rotate", "I'd like the {dragged_obj} turned <<angle>> degrees clockwise."},
    {"rotate_wordnet_pivot", "rotate", "Pivot the {dragged_obj} by <<angle>> degrees."},
    {"rotate_twirl_seed2", "rotate", "Twirl {dragged_obj} <<angle>> degrees please", "multi", 2},
    {"rotate_noun_rotation", "rotate", "Apply a <<angle>> degree rotation to the {dragged_obj}."},
    {"rotate_pronoun_after", "rotate", "Spin the {dragged_obj} round by <<angle>> degrees.",
     "multi", 2},
    {"rotate_text_spin_noun", "rotate", "Please give the <<dragged_obj>> a <<angle>>\xc2\xb0 spin.",
     "text"},
    {"rotate_text_needs", "rotate", "The <<dragged_obj>> needs a <<angle>> degree rotation.",
     "text", 2},
    {"rotate_pointing_noun", "rotate", "Give this a <<angle>> degree turn.", "pointing"},
    {"rotate_pointing_passive", "rotate", "Could this one be rotated <<angle>> degrees?",
     "pointing"},
    // 02 put from a scene
    {"scene_split_reference", "scene_understanding",
     "In {scene} there is a <<dragged_texture>> object; put it into the <<base_texture>> one."},
    {"scene_there_is", "scene_understanding",
     "There's a <<dragged_texture>> object in {scene}. Move it onto the <<base_texture>> object."},
    {"scene_take_from", "scene_understanding",
     "Take the <<dragged_texture>> object from {scene} and drop it in the <<base_texture>> "
     "object."},
    {"scene_modal", "scene_understanding",
     "The <<dragged_texture>> object shown in {scene} should go into the <<base_texture>> object."},
    {"scene_looking_at", "scene_understanding",
     "Looking at {scene}, place the <<dragged_texture>> object inside the <<base_texture>> "
     "object."},
    {"scene_you_see", "scene_understanding",
     "Could you put the <<dragged_texture>> object you see in {scene} into the <<base_texture>> "
     "object?"},
    {"scene_grab_then", "scene_understanding",
     "Grab the <<dragged_texture>> object seen in {scene}, then drop it onto the <<base_texture>> "
     "object."},
    {"scene_desire", "scene_understanding",
     "I'd like the <<dragged_texture>> object from {scene} placed in the <<base_texture>> object."},
    {"scene_find_and_move", "scene_understanding",
     "Find the <<dragged_texture>> object in {scene} and move it into the <<base_texture>> "
     "object."},
    {"scene_shows", "scene_understanding",
     "{scene} shows a <<dragged_texture>> object. Put it in the <<base_texture>> object, please."},
    // 04 rearrange
    {"rearrange_match", "rearrange", "Make the table match {scene}."},
    {"rearrange_reproduce", "rearrange", "Reproduce the layout in {scene}."},
    {"rearrange_set_up_as_in", "rearrange", "Set the objects up as in {scene}."},
    {"rearrange_move_to_match", "rearrange", "Move the objects to match {scene}."},
    {"rearrange_question", "rearrange", "Can you arrange things so they look like {scene}?"},
    {"rearrange_want", "rearrange", "I want the workspace to look exactly like {scene}."},
    {"rearrange_everything_where", "rearrange", "Put everything where it is in {scene}."},
    {"rearrange_organise", "rearrange", "Please organise the objects the way {scene} shows."},
    {"rearrange_recreate", "rearrange", "Recreate {scene}."},
    {"rearrange_so_it_matches", "rearrange", "Rearrange the table so it matches {scene}."},
    {"rearrange_look_like", "rearrange", "Make it look like {scene}, please."},
    // 05 rearrange then restore
    {"restore_put_everything_back", "rearrange_then_restore",
     "Move the objects to match {scene}, then put everything back where it was."},
    {"restore_match_restore", "rearrange_then_restore",
     "Make the table match {scene} and then restore it."},
    {"restore_reproduce_return", "rearrange_then_restore",
     "Reproduce {scene}; afterwards, return everything to its original place."},
    {"restore_undo", "rearrange_then_restore", "Set everything up as in {scene}, then undo that."},
    {"restore_move_back", "rearrange_then_restore",
     "First arrange the objects like {scene}, and after that move them back."},
    {"restore_copy_layout", "rearrange_then_restore",
     "Copy the layout of {scene}, then put the objects back where they started."},
    {"restore_once_done_reset", "rearrange_then_restore",
     "Rearrange to match {scene}. Once done, reset everything to the way it was."},
    {"restore_question", "rearrange_then_restore",
     "Could you make the workspace look like {scene} and then bring it back to how it was?"},
    {"restore_revert", "rearrange_then_restore", "Match {scene}, then revert."},
    {"restore_put_them_all_back", "rearrange_then_restore",
     "Arrange things as in {scene} and then put them all back."},
    // 17 put in order then restore
    {"order_then_back", "pick_in_order_then_restore",
     "Put {dragged_obj} into {base_obj_1}, then into {base_obj_2}, and then put it back where it "
     "was."},
    {"order_at_the_end", "pick_in_order_then_restore",
     "put {dragged_obj} in {base_obj_1} then in {base_obj_2} and at the end restore it to the "
     "container it was in"},
    {"order_subject_first", "pick_in_order_then_restore",
     "First the {dragged_obj} goes into the {base_obj_1}; next move it to the {base_obj_2}; "
     "finally return it to its starting container."},
    {"order_sentences", "pick_in_order_then_restore",
     "Move the {dragged_obj} into the {base_obj_1}. After that, put it in the {base_obj_2}. Then "
     "put it back in its original container."},
    {"order_restore_it", "pick_in_order_then_restore",
     "Place {dragged_obj} in {base_obj_1} and then in {base_obj_2}, then restore it."},
    {"order_take_to", "pick_in_order_then_restore",
     "Take the {dragged_obj} to the {base_obj_1}, then to the {base_obj_2}, then back to where it "
     "started."},
    {"order_question", "pick_in_order_then_restore",
     "Could you drop the {dragged_obj} in the {base_obj_1}, then in the {base_obj_2}, and finally "
     "return it?"},
    {"order_three_sentences", "pick_in_order_then_restore",
     "Put {dragged_obj} into {base_obj_1}. Then put it into {base_obj_2}. Then return it to the "
     "original container."},
    {"order_text_pick_drop", "pick_in_order_then_restore",
     "Pick up the <<dragged_obj>>, drop it in the <<base_obj_1>>, then move it to the "
     "<<base_obj_2>>, then bring it back to the container it started in.",
     "text"},
    {"order_text_goes_first", "pick_in_order_then_restore",
     "The <<dragged_obj>> goes into the <<base_obj_1>> first, then into the <<base_obj_2>>, and "
     "finally back into its original container.",
     "text"},
    {"order_pointing", "pick_in_order_then_restore",
     "Move this into this one, then into that one, then put it back where it was.", "pointing"},
    // 10 follow motion (L4)
    {"motion_like_this", "follow_motion",
     "Move the {dragged_obj} like this: {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_have_follow", "follow_motion",
     "Have {dragged_obj} follow {frame_0}, {frame_1} and {frame_2}.", "multi", 1, "L4"},
    {"motion_modal", "follow_motion",
     "The {dragged_obj} should move as shown: {frame_0} {frame_1} {frame_2}.", "multi", 2, "L4"},
    {"motion_through_positions", "follow_motion",
     "Take {dragged_obj} through these positions: {frame_0} {frame_1} {frame_2}.", "multi", 1,
     "L4"},
    {"motion_go_where", "follow_motion",
     "Please make the {dragged_obj} go where these frames show: {frame_0}, {frame_1}, {frame_2}.",
     "multi", 2, "L4"},
    {"motion_copy_trajectory", "follow_motion",
     "Copy this trajectory with {dragged_obj}: {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_bare_list", "follow_motion", "{dragged_obj}: {frame_0} then {frame_1} then {frame_2}.",
     "multi", 2, "L4"},
    {"motion_push_around", "follow_motion",
     "Push the {dragged_obj} around as in {frame_0} {frame_1} {frame_2}.", "multi", 1, "L4"},
    {"motion_frames_first", "follow_motion",
     "Follow the frames {frame_0} {frame_1} {frame_2} with the {dragged_obj}.", "multi", 2, "L4"},
    {"motion_want_steps", "follow_motion",
     "I want {dragged_obj} to follow the steps in {frame_0}, {frame_1} and {frame_2}.", "multi", 1,
     "L4"},
    // 11 follow order
    {"stack_like_this", "follow_order",
     "Stack the objects like this: {frame_0} {frame_1} {frame_2}.", "multi", 2},
    {"stack_build", "follow_order", "Build this stack: {frame_0}, {frame_1}, {frame_2}.", "multi",
     3},
    {"stack_pile_up", "follow_order", "Pile things up as shown in {frame_0} {frame_1} {frame_2}.",
     "multi", 2},
    {"stack_on_top", "follow_order",
     "Put the objects on top of each other like {frame_0}, then {frame_1}, then {frame_2}.",
     "multi", 3},
    {"stack_question", "follow_order",
     "Can you stack them following {frame_0} {frame_1} {frame_2}?", "multi", 2},
    {"stack_moves", "follow_order",
     "Do these moves one after another: {frame_0} {frame_1} {frame_2}.", "multi", 3},
    {"stack_make_go", "follow_order", "Make the stack go {frame_0}, {frame_1}, {frame_2}.", "multi",
     2},
    {"stack_arrange_order", "follow_order",
     "Arrange the objects in the order shown by {frame_0}, {frame_1} and {frame_2}.", "multi", 3},
    {"stack_repeat", "follow_order",
     "Please repeat what these frames show: {frame_0} {frame_1} {frame_2}.", "multi", 2},
    {"stack_step_by_step", "follow_order",
     "Stack up the blocks step by step: {frame_0} {frame_1} {frame_2}.", "multi", 3},
    // 16 old neighbour
    {"neighbour_whatever", "manipulate_old_neighbor",
     "Put {dragged_obj} into {base_obj}, then put whatever used to be <<direction>> of it into the "
     "same {base_obj}."},
    {"neighbour_also", "manipulate_old_neighbor",
     "Move the {dragged_obj} onto the {base_obj}, and then also the object that was to its "
     "<<direction>>.",
     "multi", 2},
    {"neighbour_subject", "manipulate_old_neighbor",
     "The {dragged_obj} goes in the {base_obj}; after that, the one that stood <<direction>> of it "
     "goes there too."},
    {"neighbour_former", "manipulate_old_neighbor",
     "First place {dragged_obj} in {base_obj}. Then take its former <<direction>> neighbour and "
     "put it in {base_obj} as well.",
     "multi", 2},
    {"neighbour_previously", "manipulate_old_neighbor",
     "Drop {dragged_obj} into {base_obj}, then the object previously <<direction>> of it into "
     "{base_obj} too."},
    {"neighbour_modal", "manipulate_old_neighbor",
     "Put {dragged_obj} in {base_obj}. Next, the object that was at its <<direction>> should go "
     "into {base_obj}.",
     "multi", 2},
    {"neighbour_verb_pair", "manipulate_old_neighbor",
     "Grab the {dragged_obj} and put it in the {base_obj}, then do the same with its old "
     "<<direction>> neighbour."},
    {"neighbour_text", "manipulate_old_neighbor",
     "Put the <<dragged_obj>> into the <<base_obj>>, then put the object that used to be "
     "<<direction>> of it in there as well.",
     "text"},
    {"neighbour_text_previous", "manipulate_old_neighbor",
     "Place the <<dragged_obj>> in the <<base_obj>> and then its previous <<direction>> neighbour "
     "too.",
     "text", 2},
    {"neighbour_question", "manipulate_old_neighbor",
     "Could you put {dragged_obj} inside {base_obj} and then move the object that was "
     "<<direction>> of it into {base_obj}?"},
    // 09 twist
    {"twist_rotate_same_way", "twist",
     Twist("Now rotate all the <<twist_obj_texture>> objects the same way.")},
    {"twist_each_please", "twist", Twist("Please twist each <<twist_obj_texture>> object."),
     "multi", 2},
    {"twist_relative", "twist", Twist("Twist every object that is <<twist_obj_texture>>.")},
    {"twist_means", "twist",
     "Twisting means this: from {before_twist_1} to {after_twist_1}, from {before_twist_2} to "
     "{after_twist_2}, from {before_twist_3} to {after_twist_3}. Twist all <<twist_obj_texture>> "
     "objects.",
     "multi", 2},
    {"twist_becomes", "twist",
     "See how objects are twisted: {before_twist_1} becomes {after_twist_1}, {before_twist_2} "
     "becomes {after_twist_2}, {before_twist_3} becomes {after_twist_3}. Now twist the "
     "<<twist_obj_texture>> ones."},
    {"twist_turn_like", "twist",
     Twist("Turn all <<twist_obj_texture>> objects like in the examples."), "multi", 2},
    {"twist_question", "twist", Twist("Could you twist the <<twist_obj_texture>> objects?")},
    {"twist_passive", "twist", Twist("All <<twist_obj_texture>> objects should be twisted."),
     "multi", 2},
    {"twist_with_texture", "twist",
     Twist("Now twist all the objects with the <<twist_obj_texture>> texture.")},
    {"twist_seed3", "twist",
     Twist("Twist the <<twist_obj_texture>> objects in the same way, please."), "multi", 3},
    {"twist_do_the_same", "twist", Twist("Do the same to every <<twist_obj_texture>> object."),
     "multi", 2},
    // 14 same texture (L4)
    {"texture_gather", "same_texture",
     "Gather all objects with the same texture as {base_obj} into it.", "multi", 1, "L4"},
    {"texture_shares", "same_texture",
     "Put everything that shares {base_obj}'s texture into {base_obj}.", "multi", 2, "L4"},
    {"texture_modal", "same_texture", "All objects with {base_obj}'s colour should go into it.",
     "multi", 1, "L4"},
    {"texture_collect_pattern", "same_texture",
     "Collect every object that has the same pattern as the {base_obj} and put them in it.",
     "multi", 2, "L4"},
    {"texture_whose_matches", "same_texture",
     "Move all the objects whose texture matches {base_obj} into {base_obj}.", "multi", 1, "L4"},
    {"texture_coloured_like", "same_texture",
     "Can you put each object coloured like {base_obj} into it?", "multi", 2, "L4"},
    {"texture_of_the_same_colour", "same_texture",
     "Put all objects of the same colour as {base_obj} inside {base_obj}.", "multi", 1, "L4"},
    {"texture_goes_into", "same_texture",
     "Everything with the same texture as {base_obj} goes into it.", "multi", 2, "L4"},
    {"texture_target_first", "same_texture",
     "Put into {base_obj} all objects that have its texture.", "multi", 1, "L4"},
    {"texture_text", "same_texture",
     "Gather everything that shares the texture of the <<base_obj>> inside it.", "text", 2, "L4"},
    {"texture_text_possessive", "same_texture",
     "I would like all objects that have the <<base_obj>>'s texture put into it.", "text", 1,
     "L4"},
    // 15 same profile
    {"profile_shaped_like", "same_shape", "Put all objects shaped like {base_obj} into it."},
    {"profile_goes_into", "same_shape",
     "Everything with the same shape as {base_obj} goes into {base_obj}.", "multi", 2},
    {"profile_outline", "same_shape", "Gather every object with {base_obj}'s outline inside it."},
    {"profile_share", "same_shape",
     "Move all objects that share the profile of {base_obj} into it.", "multi", 2},
    {"profile_question_whose", "same_shape",
     "Could you put each object whose shape matches {base_obj} into {base_obj}?"},
    {"profile_silhouette_passive", "same_shape",
     "All objects with the same silhouette as {base_obj} should be placed in it.", "multi", 2},
    {"profile_collect_drop", "same_shape",
     "Collect the objects of {base_obj}'s shape and drop them into it."},
    {"profile_form", "same_shape", "Put every object of the same form as {base_obj} into it.",
     "multi", 2},
    {"profile_target_first", "same_shape",
     "Into {base_obj}, put all the objects that have its shape."},
    {"profile_text", "same_shape", "Put all objects shaped like the <<base_obj>> into it.", "text",
     2},
    {"profile_text_possessive", "same_shape",
     "Put every object with the <<base_obj>>'s shape into it.", "text"},
    // 12 sweep without exceeding
    {"sweep_dont_go_past", "sweep_without_exceeding",
     "Sweep <<det>> {swept_obj} into {bounds} but don't go past {constraint}."},
    {"sweep_push_crossing", "sweep_without_exceeding",
     "Push <<det>> {swept_obj} into {bounds} without crossing {constraint}.", "multi", 3},
    {"sweep_spatula_dont_touch", "sweep_without_exceeding",
     "Using the spatula, sweep <<det>> {swept_obj} into {bounds} and don't touch {constraint}."},
    {"sweep_brush_beyond", "sweep_without_exceeding",
     "Brush <<det>> {swept_obj} into the {bounds}, never going beyond {constraint}.", "multi", 3},
    {"sweep_question_clear", "sweep_without_exceeding",
     "Can you sweep <<det>> {swept_obj} into {bounds} while keeping clear of {constraint}?"},
    {"sweep_do_not_cross", "sweep_without_exceeding",
     "Sweep <<det>> {swept_obj} into {bounds}; do not cross {constraint}.", "multi", 3},
    {"sweep_shove_short_of", "sweep_without_exceeding",
     "Shove <<det>> {swept_obj} to {bounds}, staying short of {constraint}."},
    {"sweep_passive", "sweep_without_exceeding",
     "<<det>> {swept_obj} should be swept into {bounds} without going over {constraint}.", "multi",
     3},
    {"sweep_text_past", "sweep_without_exceeding",
     "Sweep <<det>> <<swept_obj>>s into the <<bounds>> but don't go past the <<constraint>>.",
     "text"},
    {"sweep_text_push_of", "sweep_without_exceeding",
     "Push <<det>> of the <<swept_obj>>s into the <<bounds>> without crossing the <<constraint>>.",
     "text", 3},
    {"sweep_do_not_exceed", "sweep_without_exceeding",
     "sweep <<det>> of the <<swept_obj>>s into the <<bounds>> and do not exceed the <<constraint>>",
     "text"},
    {"sweep_without_pushing_past", "sweep_without_exceeding",
     "Please sweep <<det>> {swept_obj} into {bounds} without pushing them past {constraint}."},
    {"sweep_line_first", "sweep_without_exceeding",
     "Without going past {constraint}, sweep <<det>> {swept_obj} into {bounds}.", "multi", 3},
    {"sweep_dont_cross", "sweep_without_exceeding",
     "Sweep <<det>> {swept_obj} into {bounds}, and make sure they do not cross {constraint}."},
    // 07 put, by nouns the instruction defines
    {"nouns_verb_pair", "novel_noun",
     Nouns("Grab the <<novel_name_dragged_obj>> and drop it into the <<novel_name_base_obj>>.")},
    {"nouns_modal", "novel_noun",
     Nouns("The <<novel_name_dragged_obj>> should go in the <<novel_name_base_obj>>."), "multi", 2},
    {"nouns_question", "novel_noun",
     Nouns("Could you place a <<novel_name_dragged_obj>> inside a <<novel_name_base_obj>>?"),
     "multi", 3},
    {"nouns_desire", "novel_noun",
     Nouns("I'd like the <<novel_name_dragged_obj>> put into the <<novel_name_base_obj>>.")},
    {"nouns_please", "novel_noun",
     Nouns("Put the <<novel_name_dragged_obj>> in the <<novel_name_base_obj>>, please."), "multi",
     2},
    {"nouns_stick", "novel_noun",
     Nouns("Stick the <<novel_name_dragged_obj>> into the <<novel_name_base_obj>>."), "multi", 3},
    {"nouns_target_first", "novel_noun",
     Nouns("Into the <<novel_name_base_obj>>, put the <<novel_name_dragged_obj>>.")},
    {"nouns_pick_then", "novel_noun",
     Nouns("Pick up the <<novel_name_dragged_obj>>, then set it on the <<novel_name_base_obj>>."),
     "multi", 2},
    {"nouns_needs_to_go", "novel_noun",
     Nouns("The <<novel_name_dragged_obj>> needs to go onto the <<novel_name_base_obj>>."), "multi",
     3},
    {"nouns_want", "novel_noun",
     Nouns("I want you to move the <<novel_name_dragged_obj>> to the <<novel_name_base_obj>>.")},
    // 07's nouns defined in other words: named or called, after a colon, by "we call", word
    // first, joined by "and" or commas; in words, a description given the word
    {"nouns_called_named", "novel_noun",
     "{dragged_obj_1} is named a <<novel_name_dragged_obj>>, and {base_obj} is called a "
     "<<novel_name_base_obj>>. Put the <<novel_name_dragged_obj>> into the "
     "<<novel_name_base_obj>>."},
    {"nouns_here_colon", "novel_noun",
     "Here is a <<novel_name_base_obj>>: {base_obj}. Here is a <<novel_name_dragged_obj>>: "
     "{dragged_obj_1}. Move the <<novel_name_dragged_obj>> onto the <<novel_name_base_obj>>.",
     "multi", 2},
    {"nouns_lets_call", "novel_noun",
     "Let's call {base_obj} a <<novel_name_base_obj>> and {dragged_obj_1} a "
     "<<novel_name_dragged_obj>>. Now drop the <<novel_name_dragged_obj>> in the "
     "<<novel_name_base_obj>>.",
     "multi", 3},
    {"nouns_word_first", "novel_noun",
     "The <<novel_name_dragged_obj>> is {dragged_obj_1} and the <<novel_name_base_obj>> is "
     "{base_obj}; place the <<novel_name_dragged_obj>> inside the <<novel_name_base_obj>>."},
    {"nouns_known_as", "novel_noun",
     "{dragged_obj_1} is known as a <<novel_name_dragged_obj>>, {base_obj} as a "
     "<<novel_name_base_obj>>. The <<novel_name_dragged_obj>> goes into the "
     "<<novel_name_base_obj>>.",
     "multi", 2},
    {"nouns_text_word_first", "novel_noun",
     "A <<novel_name_dragged_obj>> is a <<dragged_obj_1>> and a <<novel_name_base_obj>> is a "
     "<<base_obj>>. Put the <<novel_name_dragged_obj>> on the <<novel_name_base_obj>>.",
     "text"},
    {"nouns_by_i_mean", "novel_noun",
     "By <<novel_name_dragged_obj>> I mean {dragged_obj_1}, and by <<novel_name_base_obj>> I mean "
     "{base_obj}. Put a <<novel_name_dragged_obj>> into a <<novel_name_base_obj>>, please."},
    {"nouns_in_parentheses", "novel_noun",
     "into the <<novel_name_base_obj>> put the <<novel_name_dragged_obj>> ({base_obj} is a "
     "<<novel_name_base_obj>>, {dragged_obj_1} is a <<novel_name_dragged_obj>>)"},
    {"nouns_what_i_mean", "novel_noun",
     "this {dragged_obj_1} is what i mean by <<novel_name_dragged_obj>>, and this {base_obj} is "
     "what i mean by <<novel_name_base_obj>>. place the <<novel_name_dragged_obj>> in the "
     "<<novel_name_base_obj>>"},
    {"nouns_equals", "novel_noun",
     "{dragged_obj_1} = <<novel_name_dragged_obj>>, {base_obj} = <<novel_name_base_obj>>. Put the "
     "<<novel_name_dragged_obj>> into the <<novel_name_base_obj>>."},
    {"nouns_text_called", "novel_noun",
     "The <<dragged_obj_1>> is called a <<novel_name_dragged_obj>>, and the <<base_obj>> is "
     "called a <<novel_name_base_obj>>. Drop the <<novel_name_dragged_obj>> into the "
     "<<novel_name_base_obj>>.",
     "text", 3},
    // 06 put, by an adjective the examples show
    {"adjective_verb_pair", "novel_adj",
     Compared("Grab the <<adv>><<novel_adj>> {dragged_obj} and drop it into the {base_obj}.")},
    {"adjective_modal", "novel_adj",
     Compared("The <<adv>><<novel_adj>> {dragged_obj} should go in the {base_obj}."), "multi", 4},
    {"adjective_desire", "novel_adj",
     Compared("I'd like the <<adv>><<novel_adj>> {dragged_obj} placed into the {base_obj}.")},
    {"adjective_question", "novel_adj",
     Compared("Could you move the <<adv>><<novel_adj>> {dragged_obj} onto the {base_obj}?"),
     "multi", 4},
    {"adjective_stick", "novel_adj",
     Compared("Stick the <<adv>><<novel_adj>> {dragged_obj} in the {base_obj}.")},
    {"adjective_pick_then", "novel_adj",
     Compared("Pick up the <<adv>><<novel_adj>> {dragged_obj}, then put it inside the {base_obj}."),
     "multi", 4},
    {"adjective_target_first", "novel_adj",
     Compared("Into the {base_obj}, put the <<adv>><<novel_adj>> {dragged_obj}.")},
    {"adjective_needs", "novel_adj",
     Compared("The <<adv>><<novel_adj>> {dragged_obj} needs to go into the {base_obj}."), "multi",
     4},
    {"adjective_please", "novel_adj",
     Compared("Please place the <<adv>><<novel_adj>> {dragged_obj} in the {base_obj}, thanks.")},
    {"adjective_want", "novel_adj",
     Compared("I want you to put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}."),
     "multi", 4},
    // 06's comparisons in other words: several in a sentence, "less ... than" reversing the
    // pair, lead-ins, pairs that continue them, the comparisons inside the put's sentence
    {"adjective_as_is", "novel_adj",
     "{demo_blicker_obj_1} is <<novel_adj>> than {demo_less_blicker_obj_1}, as is "
     "{demo_blicker_obj_2} than {demo_less_blicker_obj_2}, and {demo_blicker_obj_3} than "
     "{demo_less_blicker_obj_3}. Put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}."},
    {"adjective_less_likewise", "novel_adj",
     "{demo_less_blicker_obj_1} is less <<novel_adj>> than {demo_blicker_obj_1}; "
     "{demo_less_blicker_obj_2} is less <<novel_adj>> than {demo_blicker_obj_2}; likewise "
     "{demo_less_blicker_obj_3} and {demo_blicker_obj_3}. Place the <<adv>><<novel_adj>> "
     "{dragged_obj} in the {base_obj}.",
     "multi", 4},
    {"adjective_compared_with", "novel_adj",
     "Compared with {demo_less_blicker_obj_1}, {demo_blicker_obj_1} is <<novel_adj>>. The same "
     "goes for {demo_blicker_obj_2} versus {demo_less_blicker_obj_2} and for {demo_blicker_obj_3} "
     "versus {demo_less_blicker_obj_3}. Put the <<adv>><<novel_adj>> {dragged_obj} into the "
     "{base_obj}."},
    {"adjective_not_as", "novel_adj",
     Compared("Take the {dragged_obj} that is not as <<novel_adj>> and put it into the "
              "{base_obj}.")},
    {"adjective_lead_in", "novel_adj",
     "Let me show you what <<novel_adj>> means. {demo_blicker_obj_1} is <<novel_adj>> than "
     "{demo_less_blicker_obj_1}. The same goes for {demo_blicker_obj_2} vs "
     "{demo_less_blicker_obj_2} and {demo_blicker_obj_3} vs {demo_less_blicker_obj_3}. Move the "
     "<<adv>><<novel_adj>> {dragged_obj} onto the {base_obj}.",
     "multi", 2},
    {"adjective_in_the_put", "novel_adj",
     "Since {demo_blicker_obj_1} is <<novel_adj>> than {demo_less_blicker_obj_1}, "
     "{demo_blicker_obj_2} than {demo_less_blicker_obj_2} and {demo_blicker_obj_3} than "
     "{demo_less_blicker_obj_3}, put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}.",
     "multi", 3},
    {"adjective_contrast", "novel_adj",
     "{demo_blicker_obj_1} is <<novel_adj>> and {demo_less_blicker_obj_1} is less so. "
     "{demo_blicker_obj_2} is <<novel_adj>>, but {demo_less_blicker_obj_2} isn't. "
     "{demo_blicker_obj_3} is <<novel_adj>> whereas {demo_less_blicker_obj_3} is not. Put the "
     "<<adv>><<novel_adj>> {dragged_obj} into the {base_obj}.",
     "multi", 2},
    {"adjective_between_first", "novel_adj",
     "Between {demo_blicker_obj_1} and {demo_less_blicker_obj_1}, the first is <<novel_adj>>; the "
     "same holds for {demo_blicker_obj_2} over {demo_less_blicker_obj_2} and for "
     "{demo_blicker_obj_3} over {demo_less_blicker_obj_3}. Put the <<adv>><<novel_adj>> "
     "{dragged_obj} into the {base_obj}.",
     "multi", 3},
    {"adjective_verb_left_out", "novel_adj",
     "look: {demo_blicker_obj_1} <<novel_adj>> than {demo_less_blicker_obj_1}, "
     "{demo_blicker_obj_2} <<novel_adj>> than {demo_less_blicker_obj_2}, {demo_blicker_obj_3} "
     "<<novel_adj>> than {demo_less_blicker_obj_3}. put the <<adv>><<novel_adj>> {dragged_obj} in "
     "the {base_obj} pls"},
    // 08: nouns and comparisons both in other words
    {"adjective_nouns_called", "novel_adj_and_noun",
     "{dragged_obj} is called a <<novel_name_dragged_obj>> and {base_obj} a "
     "<<novel_name_base_obj>>. {demo_blicker_obj_1} is <<novel_adj>> than "
     "{demo_less_blicker_obj_1}, {demo_blicker_obj_2} is <<novel_adj>> than "
     "{demo_less_blicker_obj_2}, {demo_blicker_obj_3} is <<novel_adj>> than "
     "{demo_less_blicker_obj_3}. Put the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> into the "
     "<<novel_name_base_obj>>.",
     "multi", 1, "L4"},
    {"adjective_nouns_so_is", "novel_adj_and_noun",
     "The <<novel_name_base_obj>> is {base_obj}, the <<novel_name_dragged_obj>> is {dragged_obj}. "
     "Compare: {demo_blicker_obj_1} is more <<novel_adj>> than {demo_less_blicker_obj_1}; so is "
     "{demo_blicker_obj_2} than {demo_less_blicker_obj_2}; so is {demo_blicker_obj_3} than "
     "{demo_less_blicker_obj_3}. Could you put the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> "
     "on the <<novel_name_base_obj>>?",
     "multi", 2, "L4"},
    {"adjective_nouns_order_rule", "novel_adj_and_noun",
     "We call {dragged_obj} a <<novel_name_dragged_obj>> and {base_obj} a "
     "<<novel_name_base_obj>>. In each of these pairs the first one is <<novel_adj>> than the "
     "second: {demo_blicker_obj_1} and {demo_less_blicker_obj_1}, {demo_blicker_obj_2} and "
     "{demo_less_blicker_obj_2}, {demo_blicker_obj_3} and {demo_less_blicker_obj_3}. Please move "
     "the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> into the <<novel_name_base_obj>>.",
     "multi", 4, "L4"},
    {"adjective_nouns_defined_after", "novel_adj_and_noun",
     "Into the <<novel_name_base_obj>>, put the <<adv>><<novel_adj>> <<novel_name_dragged_obj>>. "
     "Here a <<novel_name_dragged_obj>> means {dragged_obj} and a <<novel_name_base_obj>> means "
     "{base_obj}; {demo_blicker_obj_1} is <<novel_adj>> than {demo_less_blicker_obj_1}, "
     "{demo_blicker_obj_2} is <<novel_adj>> than {demo_less_blicker_obj_2} and "
     "{demo_blicker_obj_3} is <<novel_adj>> than {demo_less_blicker_obj_3}.",
     "multi", 5, "L4"},
    {"adjective_nouns_we_call_less", "novel_adj_and_noun",
     "We call {base_obj} a <<novel_name_base_obj>> and {dragged_obj} a "
     "<<novel_name_dragged_obj>>. {demo_less_blicker_obj_1} is less <<novel_adj>> than "
     "{demo_blicker_obj_1}, same for {demo_less_blicker_obj_2} and {demo_blicker_obj_2}, and for "
     "{demo_less_blicker_obj_3} and {demo_blicker_obj_3}. The <<adv>><<novel_adj>> "
     "<<novel_name_dragged_obj>> should go into the <<novel_name_base_obj>>.",
     "multi", 3, "L4"},
    // corrections: the instruction after the correction is carried out
    {"correct_oops", "visual_manipulation",
     "Put the {base_obj} into the {dragged_obj}. Oops, I meant the other way: put the "
     "{dragged_obj} into the {base_obj}."},
    {"correct_actually", "rotate",
     "Rotate the {dragged_obj} 10 degrees. Actually, rotate it <<angle>> degrees, the "
     "{dragged_obj} I mean."},
    {"correct_scratch_that", "visual_manipulation",
     "Put the {dragged_obj} into the {dragged_obj}. Scratch that: the {dragged_obj} should go into "
     "the {base_obj}."},
    {"correct_no_wait", "rotate",
     "Turn the {dragged_obj} 45 degrees... no wait, give the {dragged_obj} a <<angle>> degree turn "
     "instead.",
     "multi", 2},
    {"correct_on_second_thought", "visual_manipulation",
     "Move the {dragged_obj} to the {dragged_obj}. On second thought, grab the {dragged_obj} and "
     "drop it in the {base_obj}."},
    {"correct_text", "visual_manipulation",
     "Put the <<base_obj>> in the <<dragged_obj>>. Sorry, I meant: the <<dragged_obj>> goes in the "
     "<<base_obj>>.",
     "text"},
    {"correct_rather", "visual_manipulation",
     "Put the {base_obj} on the {dragged_obj}, or rather, put the {dragged_obj} on the "
     "{base_obj}."},
    {"correct_use_this", "rotate",
     "Rotate the {dragged_obj} by 5 degrees. That is wrong, use this one: give the {dragged_obj} a "
     "<<angle>> degree turn."},
    {"correct_make_that", "pick_in_order_then_restore",
     "Put {dragged_obj} into {base_obj_2}. Make that: put {dragged_obj} into {base_obj_1}, then "
     "{base_obj_2}, then back where it started."},
    {"correct_instead", "rearrange",
     "Rearrange to nothing. Instead: make the table match {scene}."},
    // more of the same kinds, in other words
    {"rotate_question_how", "rotate", "How about turning the {dragged_obj} <<angle>> degrees?",
     "multi", 2},
    {"rotate_text_for_me", "rotate", "Spin the <<dragged_obj>> <<angle>> degrees for me, please.",
     "text"},
    {"put_wordnet_lodge", "visual_manipulation", "Lodge the {dragged_obj} in the {base_obj}."},
    {"put_text_get_into", "visual_manipulation",
     "Can you get the <<dragged_obj>> into the <<base_obj>>?", "text"},
    {"put_wordnet_tuck", "visual_manipulation", "Tuck the {dragged_obj} into the {base_obj}."},
    {"scene_do_you_see", "scene_understanding",
     "Do you see the <<dragged_texture>> object in {scene}? Drop it into the <<base_texture>> "
     "object."},
    {"scene_place_first", "scene_understanding",
     "Into the <<base_texture>> object, put the <<dragged_texture>> object in {scene}."},
    {"rearrange_same_as", "rearrange", "Arrange everything the same as in {scene}."},
    {"order_text_relative", "pick_in_order_then_restore",
     "Put the <<dragged_obj>>, which is on the table, into the <<base_obj_1>>, then the "
     "<<base_obj_2>>, then back where it was.",
     "text"},
    {"sweep_question_past", "sweep_without_exceeding",
     "Could you push <<det>> {swept_obj} into {bounds} without going past {constraint}?", "multi",
     3},
    {"stack_recreate", "follow_order",
     "Could you recreate the stack shown in {frame_0}, {frame_1} and {frame_2}?", "multi", 2},
    {"motion_trace", "follow_motion",
     "Trace out {frame_0} {frame_1} {frame_2} with the {dragged_obj}.", "multi", 2, "L4"},
};

// the rows of a family, by their names' first word
std::vector<Row> RowsOf(const std::string& family) {
  std::vector<Row> out;
  for (const Row& row : kCarriedOut) {
    if (std::string(row.name).rfind(family + "_", 0) == 0) out.push_back(row);
  }
  return out;
}

class CarriedOut : public testing::TestWithParam<const char*> {};
TEST_P(CarriedOut, EveryRowSucceedsInOneAnswer) {
  std::vector<Row> rows = RowsOf(GetParam());
  EXPECT_GE(rows.size(), 10u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.name);
    ExpectSuccess(CaseOf(row));
  }
}
INSTANTIATE_TEST_SUITE_P(Reader, CarriedOut,
                         testing::Values("put", "rotate", "scene", "rearrange", "restore", "order",
                                         "motion", "stack", "neighbour", "twist", "texture",
                                         "profile", "sweep", "nouns", "adjective", "correct"));

// ---- refused before any action ----

struct Refusal {
  Row row;
  const char* failure_prefix;
};

const char* const kCannotRead = "planner: cannot read instruction: ";
const char* const kCancels = "planner: the instruction cancels the task";

const Refusal kRefused[] = {
    {{"unicorn", "visual_manipulation", "Put the unicorn into the {base_obj}."},
     "planner: cannot read instruction: 'unicorn' names no shape"},
    {{"red_dragon", "visual_manipulation", "Put the red dragon into the <<base_obj>>.", "text"},
     "planner: cannot read instruction: 'dragon' names no shape"},
    {{"teapot_target", "visual_manipulation", "Move the <<dragged_obj>> into the teapot.", "text"},
     "planner: cannot read instruction: 'teapot' names no shape"},
    {{"sofa_target", "visual_manipulation", "Could you put the {dragged_obj} on the sofa?"},
     "planner: cannot read instruction: 'sofa' names no shape"},
    {{"rotate_unicorn", "rotate", "Rotate the unicorn <<angle>> degrees."},
     "planner: cannot read instruction: 'unicorn' names no shape"},
    {{"marbles", "sweep_without_exceeding",
      "Sweep all the marbles into {bounds} without exceeding {constraint}."},
     "planner: cannot read instruction: 'marbles' names no shape"},
    {{"box_target", "visual_manipulation", "Drop the <<dragged_obj>> in the red box.", "text"},
     "planner: cannot read instruction: 'box' names no shape"},
    {{"no_target", "visual_manipulation", "Put the {dragged_obj} somewhere."}, kCannotRead},
    {{"no_object", "visual_manipulation", "Put it in the {base_obj}."}, kCannotRead},
    {{"no_angle", "rotate", "Rotate the {dragged_obj} a little."}, kCannotRead},
    {{"eat", "visual_manipulation", "Eat the {dragged_obj}."}, kCannotRead},
    {{"paint", "visual_manipulation", "Paint the {dragged_obj} blue."}, kCannotRead},
    {{"throw_away", "visual_manipulation", "Throw the {dragged_obj} away."}, kCannotRead},
    {{"no_scene", "rearrange", "Make the table look nice."}, kCannotRead},
    {{"four_places", "pick_in_order_then_restore",
      "Put {dragged_obj} into {base_obj_1}, then {base_obj_2}, then {base_obj_1}, then "
      "{base_obj_2}."},
     kCannotRead},
    {{"pointing_too_few_clicks", "visual_manipulation",
      "Move this into that one, then into this one.", "pointing"},
     kCannotRead},
    // told not to, or to do what no family does: no reading of the rest is carried out
    {{"negated_put", "visual_manipulation", "Don't put the {dragged_obj} into the {base_obj}."},
     "planner: cannot read instruction: it is told not to put"},
    {{"negated_rotate", "rotate", "Please never rotate the {dragged_obj} <<angle>> degrees."},
     "planner: cannot read instruction: it is told not to rotate"},
    {{"negated_want", "visual_manipulation", "I do not want the {dragged_obj} in the {base_obj}."},
     "planner: cannot read instruction: it is told not to want"},
    {{"without_moving", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj} without moving it."},
     "planner: cannot read instruction: it is told not to move"},
    {{"negated_description", "visual_manipulation",
      "Put the object that is not red into the <<base_obj>>.", "text"},
     "planner: cannot read instruction: it cannot find an object by what it is not"},
    {{"then_eat", "visual_manipulation", "Put the {dragged_obj} into the {base_obj}, then eat it."},
     "planner: cannot read instruction: it cannot eat"},
    {{"melt_first", "visual_manipulation",
      "Melt the <<dragged_obj>> and then put it in the <<base_obj>>.", "text"},
     "planner: cannot read instruction: it cannot melt"},
    {{"left_where_it_is", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj} but leave it right where it is."},
     "planner: cannot read instruction: it is told to leave the object as it is"},
    {{"unknown_plural_after_texture", "same_shape",
      "Put all the striped pyramids into the <<base_obj>>.", "text"},
     "planner: cannot read instruction: 'pyramids' names no shape"},
    {{"cut_then_put", "visual_manipulation",
      "Cut the {dragged_obj} and put it in the {base_obj}."},
     "planner: cannot read instruction: it cannot cut an object"},
    {{"and_smash", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj} and smash it."},
     "planner: cannot read instruction: it does one action here, and 'smash'"},
    {{"rotate_then_throw", "rotate",
      "Rotate the {dragged_obj} <<angle>> degrees and then throw it away."},
     "planner: cannot read instruction: it does one action here, and 'throw'"},
    {{"then_make_me", "rotate",
      "Rotate the {dragged_obj} <<angle>> degrees and then make me a coffee."},
     "planner: cannot read instruction: 'coffee' is no object it sees or has"},
    {{"keeping_it_still", "rotate",
      "Rotate the {dragged_obj} <<angle>> degrees while keeping it perfectly still."},
     "planner: cannot read instruction: it is told to leave the object as it is"},
    {{"when_the_doorbell", "visual_manipulation",
      "When the doorbell rings, put the {dragged_obj} into the {base_obj}."},
     "planner: cannot read instruction: it checks no condition before it acts"},
    {{"unless_striped", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj} unless it is striped."},
     "planner: cannot read instruction: it checks no condition before it acts"},
    {{"over_your_head", "manipulate_old_neighbor",
      "Put {dragged_obj} into {base_obj}, then put the object that was to its <<direction>> into "
      "the same {base_obj}, and then lift {base_obj} over your head."},
     "planner: cannot read instruction: 'over your head' is no place on the table"},
    {{"keep_spinning", "rotate",
      "Rotate the {dragged_obj} <<angle>> degrees and keep spinning it."},
     "planner: cannot read instruction: it does each thing it is asked once"},
    {{"then_weigh", "sweep_without_exceeding",
      "Sweep <<det>> {swept_obj} into {bounds} without exceeding {constraint}, and then weigh "
      "them for me."},
     "planner: cannot read instruction: it cannot weigh"},
    {{"push_past_after_all", "sweep_without_exceeding",
      "Sweep <<det>> {swept_obj} into {bounds} without exceeding {constraint}, and also push them "
      "past {constraint}."},
     "planner: cannot read instruction: it keeps the objects clear of the line"},
    {{"upside_down", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj} upside down."},
     "planner: cannot read instruction: it sets objects down as they lie"},
    {{"two_angles_at_once", "rotate",
      "Rotate the {dragged_obj} 90 degrees and 180 degrees at the same time."},
     "planner: cannot read instruction: it does one thing at a time"},
    {{"left_of", "visual_manipulation", "Put the {dragged_obj} to the left of the {base_obj}."},
     "planner: cannot read instruction: it puts an object into or onto another, not left of"},
    {{"next_to", "visual_manipulation", "Place the {dragged_obj} next to the {base_obj}."},
     "planner: cannot read instruction: it puts an object into or onto another, not next to"},
    {{"under", "visual_manipulation", "Put the <<dragged_obj>> under the <<base_obj>>.", "text"},
     kCannotRead},
    {{"twice", "visual_manipulation", "Put the {dragged_obj} into the {base_obj} twice."},
     "planner: cannot read instruction: it does each thing it is asked once, not 'twice'"},
    {{"three_times", "rotate", "Rotate the {dragged_obj} <<angle>> degrees three times."},
     "planner: cannot read instruction: it does each thing it is asked once, not 'three times'"},
    {{"two_places", "visual_manipulation", "Put the {dragged_obj} into two bowls at once."},
     "planner: cannot read instruction: it puts an object into one place at a time"},
    {{"same_time", "pick_in_order_then_restore",
      "Put {dragged_obj} into {base_obj_1} and {base_obj_2} at the same time."},
     "planner: cannot read instruction: it puts an object into one place at a time"},
    {{"unknown_place", "same_shape",
      "Put all objects with the same profile as {base_obj} into the fridge."},
     "planner: cannot read instruction: 'fridge' names no shape"},
    {{"no_angle_unit", "rotate", "Rotate the {dragged_obj} 30 meters."},
     "planner: cannot read instruction: '30 meters' is no angle"},
    {{"cancel_never_mind", "visual_manipulation",
      "Put the {dragged_obj} into the {base_obj}. Actually, never mind, don't do anything."},
     kCancels},
    {{"cancel_scratch_that", "rotate", "Rotate the {dragged_obj} <<angle>> degrees. Scratch that."},
     kCancels},
    {{"cancel_forget_it", "visual_manipulation",
      "Grab the {dragged_obj} and drop it into the {base_obj}... forget it."},
     kCancels},
    {{"cancel_stop", "rearrange", "Make the table match {scene}. Stop, stop!"}, kCancels},
    {{"cancel_dont_bother", "same_shape",
      "Put all objects shaped like {base_obj} into it. Don't bother, actually."},
     kCancels},
};

TEST(Reader, RefusesWhatItCannotCarryOutBeforeAnyAction) {
  for (const Refusal& refusal : kRefused) {
    SCOPED_TRACE(refusal.row.name);
    ExpectRefused(CaseOf(refusal.row), refusal.failure_prefix);
  }
}

// ---- an object named in catalogue words that is not on the table ----
// The words name real textures and shapes, so the reader reads them; perception finds no object
// on the table that looks like them, and CLIPRetrieval refuses before any action instead of
// acting on the nearest match. The same words on the seed that has the object are carried out.

// whether the episode's scene (ground truth, for the test's own check) holds a `kind` in `texture`
bool SceneHas(const std::string& task, uint64_t seed, const std::string& texture,
              const std::string& kind) {
  tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(assets::Level::kL1, seed);
  for (const world::ObjectSpec& o : spec.scene.objects) {
    if (o.texture == texture && o.kind == kind) return true;
  }
  return false;
}

void ExpectAbsentRefused(const Case& c, const std::string& words) {
  EpisodeRecord r = Run(c);
  SCOPED_TRACE(r.instruction);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps, 0) << "no action before the refusal";
  // perception's refusal: nothing may be what the words say, or nothing scores above the floor
  std::string failure = r.failure.value_or("");
  bool refused =
      failure.find("ValueError: no object on the table looks like '" + words + "'") !=
          std::string::npos ||
      failure.find("ValueError: no object matches 'the " + words + "'") != std::string::npos;
  EXPECT_TRUE(refused) << failure;
}

TEST(AbsentObject, NamedInWordsIsRefusedBeforeAnyActionAndCarriedOutWhereItIs) {
  struct Pair {
    uint64_t has, lacks;  // seeds of visual_manipulation L1
    const char* texture;
    const char* kind;
  };
  for (const Pair& p : {Pair{2, 1, "rainbow", "triangle"}, Pair{9, 1, "yellow", "cross"},
                        Pair{10, 3, "green swirl", "heart"}}) {
    std::string words = std::string(p.texture) + " " + p.kind;
    SCOPED_TRACE(words);
    ASSERT_TRUE(SceneHas("visual_manipulation", p.has, p.texture, p.kind));
    ASSERT_FALSE(SceneHas("visual_manipulation", p.lacks, p.texture, p.kind));
    std::string instruction = "Put the " + words + " into the <<base_obj>>.";
    ExpectSuccess({"visual_manipulation", instruction, "text", p.has});
    ExpectAbsentRefused({"visual_manipulation", instruction, "text", p.lacks}, words);
  }
}

TEST(AbsentObject, ATargetNamedInWordsThatIsNotThereIsRefused) {
  // seed 1: a red and blue polka dot pentagon goes into a blue container; there is no pan
  ASSERT_FALSE(SceneHas("visual_manipulation", 1, "yellow", "pan"));
  ExpectAbsentRefused(
      {"visual_manipulation", "Put the <<dragged_obj>> into the yellow pan.", "text", 1},
      "yellow pan");
}

}  // namespace
}  // namespace i2a::agent
