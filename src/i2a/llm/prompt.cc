#include "i2a/llm/prompt.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "i2a/api/api.h"
#include "i2a/core/error.h"
#include "i2a/llm/examples.h"
#include "i2a/llm/instruction.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

const char* const kIntroduction =
    "You write Python programs that control a robot arm with a suction cup above a tabletop. "
    "A camera looks down at the workspace; the functions below perceive it and act in it. The "
    "program runs in a restricted Python interpreter: only the modules listed below can be "
    "imported, and there is no file, network or process access.\n\n";

const char* const kLibraries =
    "Python libraries you may import:\n"
    "import math\n"
    "import numpy as np   # a small part: np.pi, np.deg2rad, np.rad2deg, np.array, ...\n"
    "import time          # time.sleep returns at once\n"
    "from typing import Dict, List, Optional, Tuple\n\n";

const char* const kThink = "Think step by step to carry out the instruction.\n\n";

std::string Points(int n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }

// the names called in `program` (every identifier before a parenthesis)
std::set<std::string> CalledNames(const std::string& program) {
  std::set<std::string> out;
  std::string word;
  for (char c : program) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      word += c;
      continue;
    }
    if (c == '(' && !word.empty()) out.insert(word);
    word.clear();
  }
  return out;
}

// the API's reference: in full with every example, else (retrieved examples, so that the prompt
// fits a small model's context) the docstrings of the functions the examples call, and the
// others' signatures
std::string ApiSection(const PromptInput& in, const std::vector<Example>& chosen) {
  std::string docs;
  if (in.examples == "all" || in.style == "api") {
    docs = api::ApiDocs();
  } else {
    std::set<std::string> called;
    for (const Example& e : chosen) called.merge(CalledNames(ExampleProgram(e, "f")));
    docs = api::ApiDocs(called);
  }
  return "The API, by level:\n\n" + docs;
}

// how many examples the nearest by words are, where the reader cannot read the instruction
constexpr size_t kNearest = 3;

// an instruction's words (placeholders by their names), for the nearness of two instructions
std::map<std::string, int> WordCounts(const std::string& text) {
  std::map<std::string, int> out;
  std::string word;
  auto flush = [&] {
    if (word.size() > 1) ++out[word];
    word.clear();
  };
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      flush();
    }
  }
  flush();
  return out;
}

// the cosine of two word counts
double Nearness(const std::map<std::string, int>& a, const std::map<std::string, int>& b) {
  double dot = 0, na = 0, nb = 0;
  for (const auto& [w, n] : a) {
    na += n * n;
    if (auto it = b.find(w); it != b.end()) dot += n * it->second;
  }
  for (const auto& [w, n] : b) nb += n * n;
  return na == 0 || nb == 0 ? 0 : dot / std::sqrt(na * nb);
}

// the family the reader reads the instruction as, or none where it cannot read it
std::set<Family> ReadFamilies(const PromptInput& in) {
  try {
    Reading r = ReadInstruction(in.instruction, in.clicks);
    if (r.cancelled.empty()) return {r.family};
  } catch (const WriteFailure&) {
  }
  return {};
}

std::string ExamplesSection(const std::vector<Example>& chosen) {
  std::string out = "Examples of complete programs:\n\n";
  int k = 0;
  for (const Example& e : chosen) {
    out += "# Instruction: " + e.instruction + "\n";
    if (e.clicks > 0) {
      out += "# The user clicked " + Points(e.clicks) + " on the top view.\n";
    }
    out += ExampleProgram(e, "main_" + std::to_string(++k)) + "\n";
  }
  return out;
}

// what comes with the instruction, in the modality's terms
std::string Context(const PromptInput& in) {
  if (in.modality == "text") {
    return "The instruction is in words only: templates is empty, so name objects to "
           "CLIPRetrieval by their words.\n";
  }
  if (in.modality == "pointing") {
    return "The user clicked " + Points(in.clicks) +
           " on the top view, in the order the instruction names the objects; "
           "SAM(image) on the top view returns the mask under each click, in click order.\n";
  }
  if (in.images.empty()) return "";
  std::string out = "Its images are in the environment cache:";
  for (size_t i = 0; i < in.images.size(); ++i) {
    out += (i ? ", " : " ") + std::string("templates['") + in.images[i] + "']";
  }
  return out + ".\n";
}

void Check(const std::string& value, const std::vector<std::string>& accepted,
           const std::string& what) {
  if (std::find(accepted.begin(), accepted.end(), value) != accepted.end()) return;
  std::string list;
  for (const std::string& a : accepted) list += (list.empty() ? "" : ", ") + a;
  throw InputError("unknown " + what + " '" + value + "'; accepted: " + list);
}

}  // namespace

const std::vector<std::string>& PromptStyles() {
  static const std::vector<std::string> styles = {"full", "api", "examples"};
  return styles;
}

const std::vector<std::string>& PromptExampleChoices() {
  static const std::vector<std::string> choices = {"retrieved", "all"};
  return choices;
}

std::vector<Example> ChosenExamples(const PromptInput& in) {
  std::vector<Example> all = PromptExamples(in.modality);
  if (in.examples == "all") return all;
  std::set<Family> families = ReadFamilies(in);
  std::set<size_t> chosen;  // indices into `all`, shown in its order
  // RoboMP2's retrieval: the examples by how near their instructions are to this one's words
  std::map<std::string, int> words = WordCounts(in.instruction);
  std::vector<std::pair<double, size_t>> nearest;
  for (size_t i = 0; i < all.size(); ++i) {
    nearest.push_back({-Nearness(words, WordCounts(all[i].instruction)), i});
  }
  std::stable_sort(nearest.begin(), nearest.end());
  if (families.empty()) {
    for (size_t i = 0; i < nearest.size() && i < kNearest; ++i) {
      chosen.insert(nearest[i].second);
      families.insert(all[nearest[i].second].family);
    }
  } else {
    // the nearest example of each family read (put has one of its own task and one of nouns
    // an instruction defines)
    std::set<Family> shown;
    for (const auto& [distance, i] : nearest) {
      if (families.count(all[i].family) && shown.insert(all[i].family).second) chosen.insert(i);
    }
  }
  // and one general example: the first of another family, in the prompt's order
  for (size_t i = 0; i < all.size(); ++i) {
    if (!families.count(all[i].family)) {
      chosen.insert(i);
      break;
    }
  }
  std::vector<Example> out;
  for (size_t i : chosen) out.push_back(all[i]);
  return out;
}

void CheckPromptOptions(const PromptInput& in) {
  Check(in.modality, {"multi", "text", "pointing"}, "modality");
  Check(in.style, PromptStyles(), "prompt style");
  Check(in.examples, PromptExampleChoices(), "prompt examples");
}

std::string BuildPrompt(const PromptInput& in) {
  CheckPromptOptions(in);
  std::string out = kIntroduction;
  out += kLibraries;
  // chosen once for both sections: choosing reads the instruction
  std::vector<Example> chosen = ChosenExamples(in);
  if (in.style != "examples") out += ApiSection(in, chosen);
  if (in.style != "api") out += ExamplesSection(chosen);
  out += kThink;
  out += "Instruction: " + in.instruction + "\n";
  out += Context(in);
  out +=
      "\nImplement only main() -> dict, and verify() -> dict, which looks again after main() "
      "has acted and returns {'done': bool, 'why': str}, in one ```python code block, calling "
      "only the functions above.\n";
  return out;
}

namespace {

// what the robot executed, what it may still do, and the request to write again
std::string AgainFrom(const std::vector<std::string>& actions_run, int actions_left,
                      const char* before) {
  std::string out;
  if (actions_run.empty()) {
    out += "The robot executed no action.";
  } else {
    out += std::string(before) + ":\n";
    for (const std::string& a : actions_run) out += "- " + a + "\n";
    out += "The workspace stays as those actions left it.";
  }
  out += " The robot may take " + std::to_string(actions_left) +
         " more actions. Write main() again, in one ```python code block, to carry out the "
         "instruction from the workspace as it is now.\n";
  return out;
}

}  // namespace

std::string FollowUp(const std::string& error, const std::vector<std::string>& actions_run,
                     int actions_left) {
  return "Your program failed: " + error + "\n\n" +
         AgainFrom(actions_run, actions_left, "Before that the robot executed");
}

std::string UnmetFollowUp(const std::string& why, const std::vector<std::string>& seen,
                          const std::vector<std::string>& actions_run, int actions_left) {
  std::string out = "Your program ran, and its verify() says the instruction is not done: " + why +
                    "\n\nThe robot sees now:\n";
  for (const std::string& s : seen) out += "- " + s + "\n";
  if (seen.empty()) out += "- no object\n";
  out += "(x, y) are the centres of the objects' masks in robot coordinates.\n";
  return out + AgainFrom(actions_run, actions_left, "So far the robot executed") +
         "Define verify() again too, to look at the result.\n";
}

}  // namespace i2a::llm
