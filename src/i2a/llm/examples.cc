#include "i2a/llm/examples.h"

#include <map>
#include <sstream>
#include <string_view>

#include "i2a/core/error.h"
#include "i2a/llm/families/families.h"

namespace i2a::llm {
namespace {

// the template of a family named that way; null when there is none
const std::string_view* Template(Family family, Naming naming) {
  static const std::map<std::pair<Family, Naming>, std::string_view> templates = [] {
    std::map<std::pair<Family, Naming>, std::string_view> out;
    for (const FamilySpec& spec : FamilyTable()) {
      out[{spec.family, Naming::kQuery}] = ProgramTemplate(spec.query_template);
      if (spec.pointing_template) {
        out[{spec.family, Naming::kPointing}] = ProgramTemplate(spec.pointing_template);
      }
    }
    return out;
  }();
  auto it = templates.find({family, naming});
  return it == templates.end() ? nullptr : &it->second;
}

// text inside a """docstring""": backslashes and triple quotes escaped
std::string DocstringText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string Fill(std::string_view templ, const Slots& slots) {
  std::string out;
  size_t at = 0;
  for (size_t open = templ.find("<<"); open != std::string_view::npos;
       open = templ.find("<<", at)) {
    size_t close = templ.find(">>", open);
    if (close == std::string_view::npos) throw Error("program template slot << is not closed");
    std::string name(templ.substr(open + 2, close - open - 2));
    auto it = slots.find(name);
    if (it == slots.end()) throw Error("program template slot <<" + name + ">> is not filled");
    out += templ.substr(at, open - at);
    out += name == "instruction" ? DocstringText(it->second) : it->second;
    at = close + 2;
  }
  out += templ.substr(at);
  return out;
}

// drops the lines a slot left empty
std::string WithoutEmptyLines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out += line + "\n";
  }
  return out;
}

}  // namespace

bool HasProgram(Family family, Naming naming) { return Template(family, naming) != nullptr; }

std::string FillProgram(Family family, Naming naming, const Slots& given) {
  const std::string_view* templ = Template(family, naming);
  if (!templ) throw Error(std::string("no pointing program for task family ") + FamilyTask(family));
  Slots slots = given;
  auto function = slots.find("function");
  if (function != slots.end() && !slots.count("verify"))
    slots["verify"] = VerifyName(function->second);
  return WithoutEmptyLines(Fill(*templ, slots));
}

std::string VerifyName(const std::string& function) {
  // main_2's is verify_2, so that the examples of one prompt keep their pairs apart
  if (function.rfind("main", 0) == 0) return "verify" + function.substr(4);
  return "verify_" + function;
}

const char* FamilyTask(Family family) { return FamilyOf(family).task; }

std::string ExampleProgram(const Example& example, const std::string& function) {
  Slots slots = example.slots;
  slots["function"] = function;
  slots["instruction"] = example.instruction;
  return FillProgram(example.family, example.naming, slots);
}

std::string FramesSlot(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) {
    out += (i ? ", templates['" : "templates['") + names[i] + "']";
  }
  return out + "]";
}

std::string DemosSlot(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string out = "[";
  for (size_t i = 0; i < pairs.size(); ++i) {
    out += std::string(i ? ",\n                " : "") + "(templates['" + pairs[i].first +
           "'], templates['" + pairs[i].second + "'])";
  }
  return out + "]";
}

std::string ExampleTask(const Example& example) {
  return example.task.empty() ? FamilyTask(example.family) : example.task;
}

std::vector<Example> PromptExamples(const std::string& modality) {
  std::vector<Example> out;
  for (const FamilySpec& spec : FamilyTable()) {
    for (Example& example : spec.examples(modality)) out.push_back(std::move(example));
  }
  return out;
}

}  // namespace i2a::llm
