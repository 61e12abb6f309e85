// The family table and its program templates: every Family is in the table, in enum order, with
// templates that exist, and every template file parses by the interpreter's own parser once its
// <<slots>> are filled with values of the kinds the offline writer fills them with.
#include "i2a/llm/families/families.h"

#include <gtest/gtest.h>

#include <set>

#include "i2a/core/error.h"
#include "i2a/llm/examples.h"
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
  EXPECT_NE(text.find("\n\n\n# places 6 cm apart"), std::string_view::npos);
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

}  // namespace
}  // namespace i2a::llm
