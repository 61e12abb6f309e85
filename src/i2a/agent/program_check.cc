#include "i2a/agent/program_check.h"

#include <algorithm>

#include "i2a/core/edit_distance.h"
#include "i2a/script/error.h"
#include "i2a/script/outline.h"

namespace i2a::agent {
namespace {

const char kNoMain[] = "check: the program defines no main() and does nothing at its top level";

bool Acts(const script::Outline& o) { return o.defines("main") || o.top_level_calls; }

// CPython's hint for a misspelt name: the closest API function, when it is close
std::string Suggestion(const std::string& name, const script::Interpreter& interp) {
  std::string best;
  int best_distance = static_cast<int>(name.size()) / 3 + 1;
  for (const auto& f : interp.functions()) {
    int d = EditDistance(name, f->name);
    if (d < best_distance) {
      best_distance = d;
      best = f->name;
    }
  }
  return best.empty() ? "" : ". Did you mean: '" + best + "'?";
}

std::optional<std::string> UnknownCall(const script::Outline& o,
                                       const script::Interpreter& interp) {
  // the first unknown call by line, as running would meet it
  std::optional<std::pair<int, std::string>> first;
  for (const auto& [name, line] : o.called) {
    if (o.binds(name) || script::IsBuiltinName(name) || interp.HasGlobal(name)) continue;
    if (!first || line < first->first) first = {line, name};
  }
  if (!first) return std::nullopt;
  return "script: line " + std::to_string(first->first) + ": NameError: name '" + first->second +
         "' is not defined" + Suggestion(first->second, interp);
}

}  // namespace

std::optional<std::string> CheckProgram(const std::string& program,
                                        const script::Interpreter& interp,
                                        const std::vector<std::string>& images) {
  script::Outline o;
  try {
    o = script::OutlineProgram(program);
  } catch (const script::ScriptError& e) {
    return "script: " + std::string(e.what());
  }
  if (!Acts(o)) return std::string(kNoMain);
  if (std::optional<std::string> unknown = UnknownCall(o, interp)) return unknown;
  if (!images.empty() && !o.reads("templates")) {
    std::string names;
    for (const std::string& n : images) names += (names.empty() ? "" : ", ") + ("{" + n + "}");
    return "check: the instruction comes with images (" + names +
           ") but the program never reads templates, where they are";
  }
  return std::nullopt;
}

std::optional<std::string> CheckActs(const std::string& program) {
  script::Outline o;
  try {
    o = script::OutlineProgram(program);
  } catch (const script::ScriptError&) {
    return std::nullopt;
  }
  if (Acts(o)) return std::nullopt;
  std::string defined;
  for (const std::string& f : o.functions) defined += (defined.empty() ? "" : ", ") + f + "()";
  if (defined.empty()) return std::string(kNoMain);
  return std::string(kNoMain) + "; it defines " + defined + ": name the one to run main()";
}

}  // namespace i2a::agent
