// The task families in one table: for each Family its name, the VIMA task it reads like, its
// program templates (files of llm/families/, embedded at build time) and its in-context
// examples. Each family has one file here (put.cc with put.py and put_pointing.py, ...); the
// table lists them in the order of the Family enum, which is the order the prompt shows them.
//
//   const llm::FamilySpec& f = llm::FamilyOf(llm::Family::kRotate);
//   f.name == "rotate"; f.task == "rotate"; f.query_template == "rotate.py"
//   std::string_view text = llm::ProgramTemplate(f.query_template);  // with its <<slot>> marks
//   for (const llm::Example& e : f.examples("text")) ...
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "i2a/llm/examples.h"

namespace i2a::llm {

struct FamilySpec {
  Family family;
  const char* name;               // "put", "put_from_scene", ... (the reading's JSON names it so)
  const char* task;               // the VIMA task it reads like: "visual_manipulation", ...
  const char* query_template;     // the template for objects named by queries: "put.py"
  const char* pointing_template;  // the template for objects named by clicks, or nullptr
  // its in-context examples for a prompt of that modality ("multi", "text", "pointing")
  std::vector<Example> (*examples)(const std::string& modality);
};

// every family, in the order of the Family enum
const std::vector<FamilySpec>& FamilyTable();
const FamilySpec& FamilyOf(Family family);

// the text of a template file of llm/families ("put.py"); throws Error for a file not embedded
std::string_view ProgramTemplate(std::string_view file);
// the names of every embedded template file, in name order
std::vector<std::string> TemplateFiles();

}  // namespace i2a::llm
