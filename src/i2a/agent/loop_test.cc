// The Instruct2Act loop with a scripted program writer: checks before a program runs, errors
// fed back with their exact line, retries from the world as it is, the task's verdict never
// shown to the writer, and every in-context example of the prompt run on a real episode.
#include <gtest/gtest.h>

#include <mutex>

#include "i2a/agent/episode_runner.h"
#include "i2a/agent/pointing.h"
#include "i2a/agent/test_programs.h"
#include "i2a/agent/verify.h"
#include "i2a/llm/examples.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {
namespace {

// answers with the given programs in turn and keeps every request
class ScriptedWriter : public llm::ProgramWriter {
 public:
  explicit ScriptedWriter(std::vector<std::string> answers) : answers_(std::move(answers)) {}
  std::string name() const override { return "scripted"; }
  llm::Answer Write(const llm::Request& request) override {
    std::lock_guard<std::mutex> lock(mu_);
    requests.push_back(request);
    std::string text = answers_.at(std::min(requests.size(), answers_.size()) - 1);
    return {text, llm::ExtractCode(text), "", {10, 20}};
  }
  std::vector<llm::Request> requests;

 private:
  std::mutex mu_;
  std::vector<std::string> answers_;
};

const std::string kMisspelt =
    "Here is the program:\n" + Fenced(PutProgram("CLIPRetrival")) + "It picks and places.";
const std::string kCorrect = Fenced(PutProgram());

EpisodeRecord RunWith(std::shared_ptr<ScriptedWriter> writer, EpisodeOptions o) {
  o.planner = "offline";  // the record's name; the shared writer answers
  o.shared_writer = writer;
  return RunEpisode(o);
}

TEST(Loop, MisspeltApiNameIsSentBackAndRepaired) {
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{kMisspelt, kCorrect});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  ASSERT_EQ(r.attempts, 2);
  EXPECT_EQ(*r.tries[0].error,
            "script: line 6: NameError: name 'CLIPRetrival' is not defined. Did you mean: "
            "'CLIPRetrieval'?");
  EXPECT_FALSE(r.tries[1].error.has_value());
  EXPECT_EQ(r.tries[0].prompt_tokens, 10);
  EXPECT_EQ(r.tries[1].completion_tokens, 20);
  // the follow-up holds the exact error and says no action ran (the check stopped it first)
  ASSERT_EQ(writer->requests.size(), 2u);
  const std::vector<llm::Message>& chat = writer->requests[1].messages;
  ASSERT_EQ(chat.size(), 3u);
  EXPECT_EQ(chat[1].role, "assistant");
  EXPECT_EQ(chat[1].content, kMisspelt);
  EXPECT_EQ(chat[2].role, "user");
  EXPECT_NE(chat[2].content.find("Your program failed: script: line 6: NameError: name "
                                 "'CLIPRetrival' is not defined"),
            std::string::npos);
  EXPECT_NE(chat[2].content.find("The robot executed no action. The robot may take 5 more"),
            std::string::npos);
  EXPECT_EQ(writer->requests[1].attempt, 2);
  EXPECT_EQ(writer->requests[1].last_error, *r.tries[0].error);
}

TEST(Loop, RetryContinuesFromTheWorldAsItIsAndSaysWhatRan) {
  // the first program acts, then fails at run time: its action stays done and is reported
  const char* acts_then_fails = R"(```python
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    RobotExecution(PickPlace(loc, loc, BOUNDS))
    return masks[10]
```)";
  auto writer =
      std::make_shared<ScriptedWriter>(std::vector<std::string>{acts_then_fails, kCorrect});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  ASSERT_EQ(r.attempts, 2);
  EXPECT_EQ(*r.tries[0].error, "script: line 6: IndexError: list index out of range");
  EXPECT_EQ(r.steps, 2);
  ASSERT_EQ(r.actions.size(), 2u);
  const std::string& follow_up = writer->requests[1].messages[2].content;
  EXPECT_NE(follow_up.find("Before that the robot executed:\n- " + r.actions[0] + "\n"),
            std::string::npos);
  EXPECT_NE(follow_up.find("may take 4 more actions"), std::string::npos);
  EXPECT_TRUE(r.success) << r.failure.value_or("");
}

TEST(Loop, TheTaskVerdictNeverReachesTheWriter) {
  // a program that runs without error but only lifts the object and sets it down again: the
  // task fails, and the writer is not asked again (it would learn the verdict)
  const char* wrong = R"(```python
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    RobotExecution(PickPlace(loc, loc, BOUNDS))
    return {}
```)";
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{wrong});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure.value_or("").rfind("task: ", 0), 0u);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(writer->requests.size(), 1u);
}

TEST(Loop, ProgramsThatCannotRunFailBeforeTheyRun) {
  struct Case {
    const char* answer;
    const char* error;
  };
  for (const Case& c : std::vector<Case>{
           {"```python\nx = 1\n```",
            "check: the program defines no main() and does nothing at its top level"},
           {"```python\ndef solve():\n    return 1\n```",
            "check: the program defines no main() and does nothing at its top level"},
           {"```python\ndef main():\n    image = GetObsImage(obs)\n    objs, masks = "
            "ImageCrop(image, SAM(image))\n    return RobotExecution(PickPlace(Pixel2Loc(0, "
            "masks), Pixel2Loc(1, masks), BOUNDS))\n```",
            "check: the instruction comes with images ({dragged_obj}, {base_obj}) but the "
            "program never reads templates, where they are"},
           {"```python\ndef main(:\n    pass\n```",
            "script: line 1: SyntaxError: '(' was never closed"},
           {"I cannot help with that.",
            "check: the program defines no main() and does nothing "
            "at its top level"}}) {
    SCOPED_TRACE(c.answer);
    auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{c.answer});
    EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2, .attempts = 2});
    EXPECT_EQ(r.steps, 0);
    ASSERT_EQ(r.attempts, 2);
    EXPECT_EQ(r.tries[0].error.value_or(""), c.error);
    // the same answer again is not run again
    EXPECT_EQ(r.tries[1].error.value_or("").rfind("agent: the writer wrote the same program", 0),
              0u);
    EXPECT_EQ(r.failure.value_or(""), c.error);
  }
}

TEST(Verify, AnUnmetVerdictIsSentBackWithWhatTheRobotSeesAndTheReplanSucceeds) {
  std::string second = Fenced(PutProgram() + "\n" + kVerifyInside);
  auto writer =
      std::make_shared<ScriptedWriter>(std::vector<std::string>{StaysPut(kVerifyInside), second});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  ASSERT_EQ(r.attempts, 2);
  EXPECT_EQ(r.tries[0].error.value_or(""),
            "verify: not done: the dragged object is not in the base");
  EXPECT_FALSE(r.tries[1].error.has_value());
  // both verdicts are in the record, with the check each made and what the robot saw
  ASSERT_EQ(r.verifications.size(), 2u);
  EXPECT_EQ(r.verifications[0].attempt, 1);
  EXPECT_EQ(r.verifications[0].done, std::optional<bool>(false));
  EXPECT_EQ(r.verifications[1].done, std::optional<bool>(true));
  ASSERT_EQ(r.verifications[0].checks.size(), 1u);
  EXPECT_EQ(r.verifications[0].checks[0].function, "IsInside");
  EXPECT_NE(r.verifications[0].checks[0].decided.find("not inside"), std::string::npos);
  ASSERT_FALSE(r.verifications[0].seen.empty());
  EXPECT_TRUE(r.verifications[1].seen.empty());
  // the follow-up: the reason, the robot's view now, what ran, and the budget left
  ASSERT_EQ(writer->requests.size(), 2u);
  const std::string& follow_up = writer->requests[1].messages[2].content;
  EXPECT_NE(follow_up.find("its verify() says the instruction is not done: the dragged object "
                           "is not in the base\n\nThe robot sees now:\n- " +
                           r.verifications[0].seen[0] + "\n"),
            std::string::npos)
      << follow_up;
  EXPECT_NE(follow_up.find("So far the robot executed:\n- " + r.actions[0] + "\n"),
            std::string::npos);
  EXPECT_NE(follow_up.find("may take 4 more actions"), std::string::npos);
  EXPECT_EQ(writer->requests[1].last_error, *r.tries[0].error);
  // the robot's view names objects by what perception calls them, at their places
  EXPECT_NE(follow_up.find(" at (0."), std::string::npos);
  // in the JSON record
  Json j = r.ToJson();
  ASSERT_EQ(j["verifications"].size(), 2u);
  EXPECT_EQ(j["verifications"][0]["done"], false);
  EXPECT_EQ(j["verifications"][0]["checks"][0]["function"], "IsInside");
  EXPECT_TRUE(j["verifications"][1]["error"].is_null());
}

TEST(Verify, AnExceptionInVerifyIsReportedAsOneInMain) {
  std::string raises =
      "def verify():\n"
      "    seen = SAM(GetObsImage(obs))\n"
      "    return {'done': len(seen) / 0 > 1, 'why': ''}\n";
  auto writer = std::make_shared<ScriptedWriter>(
      std::vector<std::string>{StaysPut(raises), Fenced(PutProgram())});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  ASSERT_EQ(r.attempts, 2);
  EXPECT_EQ(r.tries[0].error.value_or(""), "script: line 10: ZeroDivisionError: division by zero");
  ASSERT_EQ(r.verifications.size(), 1u);  // the second program defines no verify()
  EXPECT_FALSE(r.verifications[0].done.has_value());
  EXPECT_EQ(r.verifications[0].error, r.tries[0].error);
  EXPECT_NE(writer->requests[1].messages[2].content.find(
                "Your program failed: script: line 10: ZeroDivisionError: division by zero"),
            std::string::npos);
}

TEST(Verify, AVerdictThatIsNotDoneAndWhyIsAPreciseError) {
  struct Case {
    const char* returns;
    const char* error;
  };
  for (const Case& c : std::vector<Case>{
           {"3", "check: verify() must return a dict {'done': bool, 'why': str}, not int"},
           {"None", "check: verify() must return a dict {'done': bool, 'why': str}, not NoneType"},
           {"{'why': 'x'}",
            "check: verify() returned a dict without 'done': it returns {'done': bool, 'why': "
            "str}"},
           {"{'done': 1, 'why': 'x'}",
            "check: verify() returned 'done' as int; it must be True or False"},
           {"{'done': False, 'why': 2}", "check: verify() returned 'why' as int; it must be a str"},
           {"{'done': False}",
            "check: verify() said not done without saying why: return {'done': False, 'why': "
            "'...'}"},
           {"{'done': True, 'seen': 2}",
            "check: verify() returned the key 'seen'; it returns {'done': bool, 'why': str} and "
            "nothing else"},
       }) {
    SCOPED_TRACE(c.returns);
    script::Interpreter interp;
    ASSERT_TRUE(interp.Run(std::string("def verify():\n    return ") + c.returns + "\n").ok);
    Verification v;
    EXPECT_EQ(ReadVerdict(interp.Call("verify").value, v).value_or(""), c.error);
    EXPECT_FALSE(v.done.has_value());
  }
  script::Interpreter interp;
  ASSERT_TRUE(interp.Run("def verify():\n    return {'done': True}\n").ok);
  Verification v;
  EXPECT_FALSE(ReadVerdict(interp.Call("verify").value, v).has_value());
  EXPECT_EQ(v.done, std::optional<bool>(true));
  // in an episode the error goes back to the writer like any other
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{
      StaysPut("def verify():\n    return [True]\n"), Fenced(PutProgram())});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_EQ(r.tries[0].error.value_or(""),
            "check: verify() must return a dict {'done': bool, 'why': str}, not list");
  EXPECT_TRUE(r.success) << r.failure.value_or("");
}

TEST(Verify, VerifyOnlyLooks) {
  std::string acts =
      "def verify():\n"
      "    masks = SAM(GetObsImage(obs))\n"
      "    RobotExecution(PickPlace(Pixel2Loc(0, masks), Pixel2Loc(1, masks), BOUNDS))\n"
      "    return {'done': True}\n";
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{StaysPut(acts)});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2, .attempts = 1});
  EXPECT_EQ(r.steps, 1);  // main's action only
  EXPECT_EQ(
      r.tries[0].error.value_or("").rfind(
          "script: line 10: RuntimeError: verify() only looks: RobotExecution() is refused", 0),
      0u)
      << r.tries[0].error.value_or("");
}

TEST(Verify, TheSameProgramRunsAgainAfterAnUnmetVerdictAndNoVerifyTurnsItOff) {
  // the world moved on since the program ran: its repeat is run, not refused
  std::string program = StaysPut(kVerifyInside);
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{program});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2, .attempts = 2});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps, 2);
  ASSERT_EQ(r.verifications.size(), 2u);
  EXPECT_EQ(r.tries[1].error.value_or(""),
            "verify: not done: the dragged object is not in the base");
  EXPECT_EQ(r.failure, r.tries[1].error);
  // --no-verify: main() alone, and the task's judge has the last word
  writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{program});
  r = RunWith(writer, {.task = "visual_manipulation", .seed = 2, .attempts = 2, .verify = false});
  EXPECT_EQ(r.attempts, 1);
  EXPECT_TRUE(r.verifications.empty());
  EXPECT_EQ(r.failure.value_or("").rfind("task: ", 0), 0u) << r.failure.value_or("");
}

// pick_in_order_then_restore's program, restoring (the whole instruction) or not (the object
// left out of its original container), its verify() asking for the restore either way
std::string PutInOrderProgram(bool restore) {
  llm::Slots slots = {{"function", "main"},
                      {"instruction", "Put the object into one base then another, then back."},
                      {"restore", llm::RestoreSlot(restore)},
                      {"last_base", llm::LastBaseSlot(true)}};
  for (const char* role : {"dragged_obj", "base_obj_1", "base_obj_2"}) {
    slots[role] = std::string("templates['") + role + "']";
  }
  return Fenced(llm::FillProgram(llm::Family::kPutInOrder, llm::Naming::kQuery, slots));
}

TEST(Verify, PutInOrderSaysNotDoneWhenTheObjectIsNotBackWhereItStarted) {
  EpisodeOptions o = {.task = "pick_in_order_then_restore", .seed = 0, .attempts = 1};
  auto writer =
      std::make_shared<ScriptedWriter>(std::vector<std::string>{PutInOrderProgram(false)});
  EpisodeRecord r = RunWith(writer, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps, 2);
  ASSERT_EQ(r.verifications.size(), 1u);
  EXPECT_EQ(r.verifications[0].done, std::optional<bool>(false));
  EXPECT_EQ(r.tries[0].error.value_or(""), "verify: not done: not in its last base");
  ASSERT_FALSE(r.verifications[0].checks.empty());
  EXPECT_EQ(r.verifications[0].checks.back().function, "IsInside");
  // the whole program: the object is back in its container, and verify() sees it there
  writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{PutInOrderProgram(true)});
  r = RunWith(writer, o);
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  ASSERT_EQ(r.verifications.size(), 1u);
  EXPECT_EQ(r.verifications[0].done, std::optional<bool>(true));
}

TEST(Loop, TopLevelProgramsAndKnownFunctionsPassTheCheck) {
  const char* top_level = R"(```python
import math
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
base = CLIPRetrieval(objs, templates['base_obj'])
dragged = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)
def place(i, j):
    return PickPlace(Pixel2Loc(i, masks), Pixel2Loc(j, masks), BOUNDS)
info = RobotExecution(place(dragged, base))
print(len(objs), math.pi, sorted([3, 1]))
```)";
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{top_level});
  EpisodeRecord r = RunWith(writer, {.task = "visual_manipulation", .seed = 2});
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  EXPECT_EQ(r.attempts, 1);
  // what it printed is in the record
  ASSERT_EQ(r.printed.size(), 1u);
  EXPECT_NE(r.printed[0].find(" 3.14159"), std::string::npos) << r.printed[0];
  EXPECT_NE(r.printed[0].find("[1, 3]"), std::string::npos) << r.printed[0];
}

// A program given to run as it is: a --program file, or the program a person edited in the web
// UI (its text, EpisodeOptions::program, which the web's /api/run sets)
TEST(Loop, AProgramGivenToRunMustActAndWhatItPrintsIsRecorded) {
  EpisodeRecord r = RunEpisode(
      {.task = "visual_manipulation", .seed = 2, .program = "def mian_5():\n    print('no')\n"});
  EXPECT_EQ(r.planner, "program");
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.failure.value_or(""),
            "check: the program defines no main() and does nothing at its top level; it defines "
            "mian_5(): name the one to run main()");
  EXPECT_TRUE(r.printed.empty());
  r = RunEpisode({.task = "visual_manipulation", .seed = 2, .program = "x = 1\n"});
  EXPECT_EQ(r.failure.value_or(""),
            "check: the program defines no main() and does nothing at its top level");
  // a program that does not parse is left to the interpreter, which names the line
  r = RunEpisode({.task = "visual_manipulation", .seed = 2, .program = "def main(:\n    pass\n"});
  EXPECT_EQ(r.failure.value_or(""), "script: line 1: SyntaxError: '(' was never closed");
  // top-level prints and main's, in order, also when the program then fails
  r = RunEpisode({.task = "visual_manipulation",
                  .seed = 2,
                  .program = "print('top', 1)\ndef main():\n    print('in main')\n    1 / 0\n"});
  EXPECT_EQ(r.printed, (std::vector<std::string>{"top 1", "in main"}));
  EXPECT_EQ(r.failure.value_or("").rfind("script: line 4: ZeroDivisionError", 0), 0u)
      << r.failure.value_or("");
}

TEST(Loop, TheEpisodeEndsTheProgramWithoutBlame) {
  // a program acting past the step budget is halted when the episode is over: not an error
  const char* busy = R"(```python
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    while True:
        RobotExecution(PickPlace(loc, loc, BOUNDS))
```)";
  auto writer = std::make_shared<ScriptedWriter>(std::vector<std::string>{busy});
  EpisodeRecord r = RunWith(writer, {.task = "rotate", .seed = 2});
  EXPECT_EQ(r.attempts, 1);
  EXPECT_FALSE(r.tries[0].error.has_value());
  EXPECT_EQ(r.steps, 5);  // max steps 3, plus 2
  EXPECT_EQ(r.failure.value_or("").rfind("task: ", 0), 0u);
}

// the example's program with this episode's own words in its slots
std::string ForEpisode(const llm::Example& e, const tasks::EpisodeSpec& spec) {
  llm::Slots slots = e.slots;
  for (const auto& [slot, word] : spec.words) {
    if (slot == "angle") slots["angle"] = word;
    if (slot == "dragged_texture" || slot == "base_texture") slots[slot] = "'" + word + " object'";
    if (slot == "direction") slots[slot] = "'" + word + "'";
    if (slot == "twist_obj_texture") slots["dragged_texture"] = "'" + word + " objects'";
    if (slot == "det") {
      std::map<std::string, int> counts = {{"all", 0}, {"two", 2}, {"three", 3}};
      slots["count"] = llm::CountSlot(counts.count(word) ? counts[word] : 1);
    }
    if (slot == "adv") slots["less"] = word.empty() ? "False" : "True";
  }
  // a pure-language example names its objects in words: this episode's words
  for (const tasks::Placeholder& p : spec.placeholders) {
    auto it = e.slots.find(p.name);
    if (it != e.slots.end() && it->second[0] == '\'') slots[p.name] = "'the " + p.description + "'";
  }
  slots["imports"] = "";
  slots["function"] = "main";
  slots["instruction"] = e.instruction;
  return llm::FillProgram(e.family, e.naming, slots);
}

// the first seed from 3 whose episode an example's program can succeed on for certain: a
// made-up adjective meaning a height does not show in the top-view example images, so there
// the program's pick is a guess; its episode is one of a colour word
uint64_t SeedFor(const std::string& task, assets::Level level) {
  for (uint64_t seed = 3; seed < 100; ++seed) {
    tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(level, seed);
    const tasks::Placeholder* demo = spec.FindPlaceholder("demo_blicker_obj_1");
    const std::string& shown = demo ? demo->description : "";
    if (shown.rfind("short ", 0) != 0 && shown.rfind("tall ", 0) != 0) return seed;
  }
  ADD_FAILURE() << task << " has no episode of a colour word in seeds 3-99";
  return 3;
}

TEST(Loop, EveryInContextExampleSucceedsOnAnEpisodeOfItsTask) {
  for (const char* modality : {"multi", "text", "pointing"}) {
    for (const llm::Example& e : llm::PromptExamples(modality)) {
      SCOPED_TRACE(std::string(modality) + ": " + e.instruction);
      std::string task = llm::ExampleTask(e);
      // the task's first level (follow_motion is in L4 only)
      assets::Level level = tasks::FindTask(task).info().levels.front();
      uint64_t seed = SeedFor(task, level);
      tasks::EpisodeSpec spec = tasks::FindTask(task).Sample(level, seed);
      auto writer = std::make_shared<ScriptedWriter>(
          std::vector<std::string>{"```python\n" + ForEpisode(e, spec) + "```"});
      EpisodeRecord r = RunWith(
          writer,
          {.task = task, .level = assets::LevelName(level), .seed = seed, .modality = modality});
      EXPECT_TRUE(r.success) << r.failure.value_or("") << "\n" << r.program.value_or("");
    }
  }
}

TEST(Pointing, InstructionsSayThisAndThatAndClicksLandOnTheirObjects) {
  tasks::EpisodeSpec put = tasks::FindTask("visual_manipulation").Sample(assets::Level::kL1, 4);
  EXPECT_EQ(PointingInstruction(put), "Put this object into that one.");
  tasks::EpisodeSpec order =
      tasks::FindTask("pick_in_order_then_restore").Sample(assets::Level::kL1, 4);
  EXPECT_EQ(PointingInstruction(order),
            "Put this object into this one then that one. Finally restore it into its original "
            "container.");
  tasks::EpisodeSpec rotate = tasks::FindTask("rotate").Sample(assets::Level::kL1, 4);
  EXPECT_EQ(PointingInstruction(rotate).rfind("Rotate this object ", 0), 0u);
  tasks::EpisodeSpec scene = tasks::FindTask("rearrange").Sample(assets::Level::kL1, 4);
  EXPECT_THROW(PointingInstruction(scene), InputError);

  tasks::Episode episode(order);
  const world::View& top = episode.world().Observe().top;
  std::vector<perception::Point> clicks = SimulatedClicks(order, top, 4);
  ASSERT_EQ(clicks.size(), 3u);
  // each click is on the object its placeholder shows, and the same seed clicks the same
  std::vector<int> ids = {order.dragged[0], order.bases[1], order.bases[2]};
  for (size_t k = 0; k < clicks.size(); ++k) {
    EXPECT_EQ(top.segmentation.at<uint8_t>(clicks[k].row, clicks[k].col), ids[k]);
  }
  std::vector<perception::Point> again = SimulatedClicks(order, top, 4);
  EXPECT_EQ(again[2].row, clicks[2].row);
  EXPECT_EQ(again[2].col, clicks[2].col);
}

// the JSON of a record without what depends on the machine's speed
Json Untimed(const EpisodeRecord& r) {
  Json j = r.ToJson();
  j.erase("timings_ms");
  for (Json& t : j["tries"]) t.erase("ms");
  return j;
}

TEST(Pointing, APersonsClicksAreTheProgramsAndBadOnesAreNamed) {
  EpisodeOptions o{.task = "visual_manipulation", .seed = 3, .modality = "pointing"};
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::Level::kL1, o.seed);
  tasks::Episode episode(spec);
  std::vector<perception::Point> simulated =
      SimulatedClicks(spec, episode.world().Observe().top, 3);
  // a person who clicks where the simulated user does gets the same episode
  EpisodeOptions person = o;
  person.clicks = simulated;
  EXPECT_EQ(Untimed(RunEpisode(person)), Untimed(RunEpisode(o)));
  // the other way round, the base is taken for the object to move
  std::swap(person.clicks[0], person.clicks[1]);
  EpisodeRecord swapped = RunEpisode(person);
  EXPECT_FALSE(swapped.success);

  cv::Size size(256, 128);
  CheckClicks({{0, 0}, {127, 255}}, 2, size);
  auto message = [&](const std::vector<perception::Point>& clicks) {
    try {
      CheckClicks(clicks, 2, size);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{0, 0}, {128, 3}}),
            "click 2 (row 128, col 3) is outside the 256x128 top view");
  EXPECT_EQ(message({{0, -1}, {1, 1}}), "click 1 (row 0, col -1) is outside the 256x128 top view");
  EXPECT_EQ(message({{0, 0}}),
            "pointing needs one click per object the instruction points at: 2 clicks, got 1");
  person.clicks = {{5, 5}};
  EXPECT_THROW(RunEpisode(person), InputError);
}

TEST(Loop, TheDraftIsTheLoopsFirstProgram) {
  for (const char* modality : {"multi", "pointing"}) {
    EpisodeOptions o{.task = "visual_manipulation", .seed = 3, .modality = modality};
    Draft d = DraftProgram(o);
    EXPECT_FALSE(d.error.has_value()) << *d.error;
    EpisodeRecord r = RunEpisode(o);
    ASSERT_FALSE(r.tries.empty());
    EXPECT_EQ(d.program, r.tries[0].program.value_or(""));
    // the draft, run as a program's text, does what the writer's run did
    o.program = d.program;
    EXPECT_EQ(RunEpisode(o).actions, r.actions);
  }
  EXPECT_THROW(DraftProgram({.task = "visual_manipulation", .planner = "oracle"}), InputError);
}

TEST(Loop, SameSeedSameRecord) {
  EpisodeOptions o{.task = "pick_in_order_then_restore", .seed = 7, .modality = "pointing"};
  Json a = RunEpisode(o).ToJson(), b = RunEpisode(o).ToJson();
  a.erase("timings_ms");
  b.erase("timings_ms");
  for (Json* j : {&a, &b}) {
    for (Json& t : (*j)["tries"]) t.erase("ms");
  }
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace i2a::agent
