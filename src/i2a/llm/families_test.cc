// The family table and its program templates: every Family is in the table, in enum order, with
// templates that exist, and every template file parses by the interpreter's own parser once its
// <<slots>> are filled with values of the kinds the offline writer fills them with. Also the
// readings applied around the families': definitions of made-up nouns and comparisons by a
// made-up adjective.
#include "i2a/llm/families/families.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "i2a/core/error.h"
#include "i2a/llm/examples.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/frames.h"
#include "i2a/script/error.h"
#include "i2a/script/outline.h"

namespace i2a::llm {
namespace {

// a value of the kind the offline writer puts in a slot of that name
std::string SampleValue(const std::string& slot) {
  static const Slots samples = {
      {"function", "main"},
      {"verify", "verify"},
      {"instruction", "Put the \"red\" heart into the {base_obj}."},
      {"imports", "import math\n"},
      {"angle", "-math.degrees(0.5)"},
      {"direction", "'north'"},
      {"frames", FramesSlot({"frame_0", "frame_1"})},
      {"demos", DemosSlot({{"before_1", "after_1"}, {"before_2", "after_2"}})},
      {"count", CountSlot(2)},
      {"less", "True"},
      {"restore", RestoreSlot(true)},
      {"last_base", LastBaseSlot(true)},
      {"attribute", AttributeSlot(Family::kSameTexture)},
  };
  auto it = samples.find(slot);
  // every other slot names an object: a query (an image, words) or a click's index
  return it != samples.end() ? it->second : "templates['" + slot + "']";
}

// `text` with every <<slot>> replaced by its sample value (the instruction as a docstring's text)
std::string Filled(std::string_view text) {
  std::string out;
  size_t at = 0;
  for (size_t open = text.find("<<"); open != std::string_view::npos; open = text.find("<<", at)) {
    size_t close = text.find(">>", open);
    if (close == std::string_view::npos) return out + std::string(text.substr(at));
    std::string slot(text.substr(open + 2, close - open - 2));
    std::string value = SampleValue(slot);
    if (slot == "instruction") {
      std::string escaped;
      for (char c : value) escaped += c == '"' ? std::string("\\\"") : std::string(1, c);
      value = escaped;
    }
    out += std::string(text.substr(at, open - at)) + value;
    at = close + 2;
  }
  return out + std::string(text.substr(at));
}

// why `file`'s filled text is not a program the writer can send, naming the file, or ""
std::string TemplateProblem(const std::string& file, std::string_view text) {
  try {
    script::Outline outline = script::OutlineProgram(Filled(text));
    if (!outline.defines("main")) return file + ": defines no function <<function>>";
    if (outline.top_level_calls) return file + ": calls something outside a function";
  } catch (const script::ScriptError& e) {
    return file + ": " + e.what();
  }
  return "";
}

TEST(FamilyTemplates, EveryTemplateParsesWithItsSlotsFilled) {
  ASSERT_FALSE(TemplateFiles().empty());
  for (const std::string& file : TemplateFiles()) {
    std::string problem = TemplateProblem(file, ProgramTemplate(file));
    EXPECT_EQ(problem, "") << problem;
  }
}

TEST(FamilyTemplates, ASyntaxErrorNamesTheFile) {
  std::string problem =
      TemplateProblem("broken.py", "def <<function>>() -> dict:\n    x = (1,\n    return x\n");
  EXPECT_NE(problem.find("broken.py: "), std::string::npos) << problem;
  EXPECT_NE(problem.find("SyntaxError"), std::string::npos) << problem;
  EXPECT_NE(TemplateProblem("top.py", "SAM(image=1)\ndef <<function>>():\n    return 1\n"), "");
}

TEST(FamilyTemplates, TheSweepTemplateKeepsItsBlankLinesOnlyInTheFile) {
  // the file is the program as a reader sees it; FillProgram drops the lines left empty
  std::string_view text = ProgramTemplate("sweep.py");
  EXPECT_NE(text.find("\n\n\n# rows of places 6 cm apart"), std::string_view::npos);
  Slots slots;
  for (const char* s : {"function", "instruction", "bounds", "constraint", "swept_obj", "count"})
    slots[s] = SampleValue(s);
  EXPECT_EQ(FillProgram(Family::kSweep, Naming::kQuery, slots).find("\n\n"), std::string::npos);
}

TEST(FamilyTable, HasEveryFamilyInEnumOrderWithItsTemplates) {
  const std::vector<FamilySpec>& table = FamilyTable();
  ASSERT_EQ(table.size(), static_cast<size_t>(Family::kNovelAdj) + 1);
  std::set<std::string> names, tasks, used;
  for (size_t i = 0; i < table.size(); ++i) {
    const FamilySpec& spec = table[i];
    EXPECT_EQ(static_cast<size_t>(spec.family), i) << spec.name;
    EXPECT_EQ(&FamilyOf(spec.family), &spec) << spec.name;
    EXPECT_TRUE(names.insert(spec.name).second) << "two families named " << spec.name;
    EXPECT_TRUE(tasks.insert(spec.task).second) << "two families read like " << spec.task;
    EXPECT_NO_THROW(ProgramTemplate(spec.query_template)) << spec.name;
    used.insert(spec.query_template);
    EXPECT_TRUE(HasProgram(spec.family, Naming::kQuery)) << spec.name;
    EXPECT_EQ(HasProgram(spec.family, Naming::kPointing), spec.pointing_template != nullptr);
    if (spec.pointing_template) used.insert(spec.pointing_template);
    EXPECT_FALSE(spec.examples("multi").empty()) << spec.name << " has no example";
    for (const std::string modality : {"multi", "text", "pointing"}) {
      for (const Example& e : spec.examples(modality)) EXPECT_EQ(e.family, spec.family);
    }
  }
  // every embedded file is some family's template
  std::vector<std::string> files = TemplateFiles();
  EXPECT_EQ(std::set<std::string>(files.begin(), files.end()), used);
  EXPECT_THROW(ProgramTemplate("unicorn.py"), Error);
}

// every family's frame part is asked once, in its own order, and the lexicons say each verb
// for one frame only (so the order of the parts does not decide a clause's frame)
TEST(FrameParts, AreTheTablesOnceEachWithOneFramePerVerb) {
  const std::vector<const frames::Part*>& parts = frames::Parts();
  std::set<const frames::Part*> in_table;
  for (const FamilySpec& spec : FamilyTable()) {
    if (spec.frame_part) in_table.insert(spec.frame_part);
  }
  EXPECT_EQ(std::set<const frames::Part*>(parts.begin(), parts.end()), in_table);
  EXPECT_EQ(parts.size(), in_table.size());
  EXPECT_EQ(FamilyOf(Family::kSameTexture).frame_part, FamilyOf(Family::kSameProfile).frame_part);
  std::map<std::string, frames::Frame> heads;
  std::set<frames::Frame> lexicons;
  std::set<int> orders;
  for (const frames::Part* part : parts) {
    EXPECT_TRUE(part->asks && part->says);
    EXPECT_TRUE(orders.insert(part->order).second) << "two parts asked at " << part->order;
    for (const frames::Lexicon& lexicon : part->lexicons) {
      EXPECT_TRUE(lexicons.insert(lexicon.frame).second) << "a frame in two lexicons";
      for (const char* verb : lexicon.heads) {
        auto [it, fresh] = heads.emplace(verb, lexicon.frame);
        EXPECT_TRUE(fresh || it->second == lexicon.frame) << "'" << verb << "' heads two frames";
      }
    }
  }
  EXPECT_EQ(lexicons, (std::set<frames::Frame>{frames::Frame::kPut, frames::Frame::kLocate,
                                               frames::Frame::kRotate, frames::Frame::kRearrange,
                                               frames::Frame::kRestore, frames::Frame::kSweep}));
}

// what the frames make of a phrasing that only `family`'s frame part reads, and whether that
// part was the first to ask for it
struct Said {
  std::string reading;
  bool by_its_part = false;
};
Said SaidBy(Family family, const std::string& text, int clicks = 0) {
  Tokens t = Tokenize(text);
  PlaceWords(t);
  frames::Reader reader(t, clicks);
  Said said;
  for (const frames::Part* part : frames::Parts()) {
    if (part->asks(reader)) {
      said.by_its_part = part == FamilyOf(family).frame_part;
      break;
    }
  }
  said.reading = Rephrase(t, clicks).reading;
  return said;
}

TEST(FrameParts, EachFamilysPartReadsItsFramesPhrasing) {
  const std::vector<std::tuple<Family, std::string, std::string>> cases = {
      {Family::kFollowMotion, "Move the {dragged_obj} as shown in {frame_0} {frame_1}.",
       "follow motion: object {dragged_obj}, frames {frame_0} {frame_1}"},
      {Family::kFollowOrder, "Stack the objects like this: {frame_0} {frame_1}.",
       "follow order: frames {frame_0} {frame_1}"},
      {Family::kTwist, "{before_twist_1} becomes {after_twist_1}. Turn the red objects like that.",
       "twist: objects of texture 'red', examples from {before_twist_1} to {after_twist_1}."},
      {Family::kPutFromScene, "In {scene} there is one purple object; put it into the green one.",
       "put from scene: object 'purple' seen in {scene}, target 'green'"},
      {Family::kRearrangeRestore, "Make the table match {scene}, then put everything back.",
       "rearrange then restore: scene {scene}"},
      {Family::kRearrange, "Reproduce the layout in {scene}.", "rearrange: scene {scene}"},
      {Family::kSameTexture, "Gather all objects that share {base_obj}'s texture.",
       "same texture: base {base_obj}"},
      {Family::kSameProfile, "Put all objects shaped like {base_obj} into it.",
       "same profile: base {base_obj}"},
      {Family::kSweep, "Push two of the {swept_obj} into {bounds} but don't go past {constraint}.",
       "sweep: objects two of the {swept_obj}, zone {bounds}, line {constraint}"},
      {Family::kRotate, "Give the {dragged_obj} a 30 degree turn.",
       "rotate: object the {dragged_obj}, angle from 'give a 30 degree turn'"},
      {Family::kOldNeighbour,
       "Grab {dragged_obj} and drop it into {base_obj}, then put the one at its north there too.",
       "old neighbour: object {dragged_obj}, target {base_obj}, then its old north neighbour "
       "into it"},
      {Family::kPut, "I'd like the red heart placed into the blue bowl.",
       "put: object the red heart, target the blue bowl"},
  };
  for (const auto& [family, text, reading] : cases) {
    Said said = SaidBy(family, text);
    EXPECT_TRUE(said.by_its_part) << text;
    EXPECT_EQ(said.reading, reading) << text;
  }
}

// the instruction with its definitions taken out and their words made what they stand for
std::string Defined(const std::string& text) {
  Tokens t = internal::ApplyDefinitions(Tokenize(text));
  return Join(t, 0, t.size());
}

TEST(Definitions, AreReadInTheWaysPeopleSayThem) {
  const std::string put = "put the {dragged_obj_1} into the {base_obj}.";
  for (const char* text : {
           "This is a dax {dragged_obj_1}. This is a wug {base_obj}. Put the dax into the wug.",
           "This is a wug: {base_obj}. And this one is a dax: {dragged_obj_1}. Put the dax into "
           "the wug.",
           "Here's a dax: {dragged_obj_1}, and here is the wug {base_obj}. Put the dax into the "
           "wug.",
           "{dragged_obj_1} is called a dax and {base_obj} is named a wug. Put the dax into the "
           "wug.",
           "{dragged_obj_1} is known as a dax, {base_obj} is a wug. Put the dax into the wug.",
           "We call {dragged_obj_1} a dax and {base_obj} a wug. Put the dax into the wug.",
           "Let's call {base_obj} the wug; call {dragged_obj_1} a dax. Put the dax into the wug.",
           "The dax is {dragged_obj_1}, and a wug is {base_obj}. Put the dax into the wug.",
           "Names: dax means {dragged_obj_1} and wug means {base_obj}. Put the dax into the wug.",
           "Meet the wug: {base_obj}. Let {dragged_obj_1} be a dax. Put the dax into the wug.",
           "{dragged_obj_1} is what we call a dax, and {base_obj} will be called a wug. Put the "
           "dax into the wug.",
           "A dax looks like {dragged_obj_1} and the wug stands for {base_obj}. Put the dax into "
           "the wug.",
           "Let us call {dragged_obj_1} a dax. {base_obj} is our wug. Put the dax into the wug.",
       }) {
    EXPECT_EQ(Defined(text), put) << text;
  }
}

TEST(Definitions, GiveAWordToADescriptionThatMayHoldAnd) {
  EXPECT_EQ(Defined("A dax is a red and yellow stripe heart, and a wug is an L-shaped block. "
                    "Put the dax into the wug."),
            "put the red and yellow stripe heart into the l shaped block.");
  EXPECT_EQ(Defined("the diamond is a zup. the pallet is a blicket. put the zup in the blicket"),
            "put the diamond in the pallet");
  // said after the instruction, in parentheses, or in its sentence before or after a cut
  EXPECT_EQ(Defined("Put the dax into the {base_obj}. {dragged_obj} is called a dax."),
            "put the {dragged_obj} into the {base_obj}.");
  EXPECT_EQ(Defined("into the dax put the wug ({base_obj} is a dax, {dragged_obj} is a wug)"),
            "into the {base_obj} put the {dragged_obj}");
  EXPECT_EQ(Defined("hey, the heart is a dax and the pan is a wug, so stick the dax in the wug"),
            "stick the heart in the pan");
  EXPECT_EQ(Defined("put the dax into the wug, where {dragged_obj} is a dax and {base_obj} is a "
                    "wug."),
            "put the {dragged_obj} into the {base_obj}.");
  // in other words: what I mean, what it counts as, "=", "think of ... as", "the word W means"
  EXPECT_EQ(Defined("{dragged_obj} is what I mean by dax. {base_obj} counts as a wug. Put the dax "
                    "into the wug."),
            "put the {dragged_obj} into the {base_obj}.");
  EXPECT_EQ(Defined("{dragged_obj} = dax, {base_obj} = wug. Put the dax into the wug."),
            "put the {dragged_obj} into the {base_obj}.");
  EXPECT_EQ(Defined("Think of the pallet as a wug and the heart as a dax. Put a dax in a wug."),
            "put a heart in a pallet.");
  EXPECT_EQ(Defined("The word zup means {dragged_obj}. Let's say {base_obj} is a dax. Put the zup "
                    "in the dax."),
            "put the {dragged_obj} in the {base_obj}.");
  EXPECT_EQ(Defined("When I say dax I mean {dragged_obj}, and when I say wug I mean {base_obj}. "
                    "Put the dax in the wug."),
            "put the {dragged_obj} in the {base_obj}.");
  EXPECT_EQ(Defined("In my language a heart is a 'dax' and a pan is a 'wug'. Put a dax in a wug."),
            "put a heart in a pan.");
  EXPECT_EQ(Defined("Into the wug, put the dax. (The wug is the pallet; the dax is the star.)"),
            "into the pallet, put the star.");
  EXPECT_EQ(Defined("I would like the dax placed in the wug (by dax I mean the heart, and by wug "
                    "the pan)."),
            "i would like the heart placed in the pan.");
  EXPECT_EQ(Defined("this is a dax {x} and this a wug {y}, put the dax into the wug"),
            "put the {x} into the {y}");
  EXPECT_EQ(Defined("The thing like {y} is a dax; the thing like {x} is a wug. Put the wug in the "
                    "dax."),
            "put the {x} in the {y}.");
  // a word compared by is an adjective, which no definition names
  EXPECT_EQ(Defined("{b} is less daxer, while {a} is daxer. Put the daxer {x} into {y}."),
            "{b} is less daxer, while {a} is daxer. put the daxer {x} into {y}.");
}

TEST(Definitions, AreOnlyOfUnknownWordsUsedElsewhere) {
  // the word is one the reader knows: a statement about the object, kept as it is
  EXPECT_EQ(Defined("{base_obj} is a bowl. Put the {dragged_obj} into the bowl."),
            "{base_obj} is a bowl. put the {dragged_obj} into the bowl.");
  // a made-up word never used again defines nothing
  EXPECT_EQ(Defined("This is a dax {dragged_obj}. Put the {dragged_obj} into the {base_obj}."),
            "this is a dax {dragged_obj}. put the {dragged_obj} into the {base_obj}.");
  // what a word is given to must be an object's image or a description of one
  EXPECT_EQ(Defined("The dax is over there. Put the dax into the {base_obj}."),
            "the dax is over there. put the dax into the {base_obj}.");
  EXPECT_EQ(Defined("{scene} is a dax. Put the dax into the {base_obj}."),
            "{scene} is a dax. put the dax into the {base_obj}.");
  // where a thing is, or what it is like, is no definition
  EXPECT_EQ(Defined("The dax is in the {base_obj}. Put the dax into the {base_obj}."),
            "the dax is in the {base_obj}. put the dax into the {base_obj}.");
  EXPECT_EQ(Defined("The dax is next to the bowl. Put the dax into the {base_obj}."),
            "the dax is next to the bowl. put the dax into the {base_obj}.");
}

struct Taken {
  std::string rest;
  internal::Comparisons compared;
  bool less = false;
};

Taken TakeComparisons(const std::string& text) {
  Taken out;
  Tokens t = internal::TakeComparisons(Tokenize(text), &out.compared, &out.less);
  out.rest = Join(t, 0, t.size());
  return out;
}

using Pairs = std::vector<std::pair<std::string, std::string>>;

TEST(Comparisons, AreTakenWhereverTheyStand) {
  const Pairs three = {{"a", "b"}, {"c", "d"}, {"e", "f"}};
  for (const char* text : {
           "{a} is kobar than {b}, {c} is kobar than {d} and {e} is kobar than {f}. Put the "
           "kobar {x} into {y}.",
           "Compare: {a} is kobar than {b}; {c} is more kobar than {d}; {e} looks kobar than "
           "{f}. Put the kobar {x} into {y}.",
           "Here's what kobar means. {a} is kobar than {b}. same for {c} and {d}, and for {e} "
           "and {f}. Put the kobar {x} into {y}.",
           "Here is what kobar means: {a} is kobar than {b}, so is {c} than {d}; likewise {e} vs "
           "{f}. Put the kobar {x} into {y}.",
           "Since {a} is kobar than {b}, {c} than {d} and {e} than {f}, put the kobar {x} into "
           "{y}.",
           "{a} is a bit more kobar than {b}, {c} is kobar compared to {d}, and {e} looks "
           "slightly kobar than {f}. Put the kobar {x} into {y}.",
       }) {
    Taken taken = TakeComparisons(text);
    EXPECT_EQ(taken.compared.word, "kobar") << text;
    EXPECT_EQ(taken.compared.pairs, three) << text;
    EXPECT_EQ(taken.rest, "put the {x} into {y}.") << text;
    EXPECT_FALSE(taken.less) << text;
  }
}

TEST(Comparisons, LessReversesThePairAndItsContinuations) {
  Taken taken = TakeComparisons(
      "{b} is less kobar than {a}. The same goes for {d} and {c}. {e} is kobar than {f}. Put the "
      "less kobar {x} into {y}.");
  EXPECT_EQ(taken.compared.pairs, (Pairs{{"a", "b"}, {"c", "d"}, {"e", "f"}}));
  EXPECT_TRUE(taken.less);
  EXPECT_EQ(taken.rest, "put the {x} into {y}.");
}

TEST(Comparisons, APairIsAContinuationOnlyAfterWordsThatContinue) {
  Taken taken =
      TakeComparisons("{a} is kobar than {b}. Put the kobar {x} into {y}, then stack {c} and {d}.");
  EXPECT_EQ(taken.compared.pairs, (Pairs{{"a", "b"}}));
  EXPECT_EQ(taken.rest, "put the {x} into {y}, then stack {c} and {d}.");
  // and none before a comparison
  EXPECT_TRUE(TakeComparisons("same for {c} and {d}. Put {x} into {y}.").compared.pairs.empty());
}

TEST(FrameParts, ARotationWithoutAnAngleAsksHowFar) {
  Tokens t = Tokenize("Twirl the {dragged_obj} around.");
  PlaceWords(t);
  Rephrasing said = Rephrase(t, 0);
  EXPECT_FALSE(said.tokens);
  EXPECT_EQ(said.reading, "rotate");
  EXPECT_EQ(said.question, "by how much should it be rotated (an angle in degrees or radians)?");
}

}  // namespace
}  // namespace i2a::llm
