// The task families in one table: for each Family its name, the VIMA task it reads like, its
// program templates (files of llm/families/, embedded at build time), its in-context examples,
// and its reading: the frame it is said by, when an instruction asks for it and how it is read.
// Each family has one file here (put.cc with put.py and put_pointing.py, ...); the table lists
// them in the order of the Family enum, which is the order the prompt shows them.
//
//   const llm::FamilySpec& f = llm::FamilyOf(llm::Family::kRotate);
//   f.name == "rotate"; f.task == "rotate"; f.query_template == "rotate.py"
//   std::string_view text = llm::ProgramTemplate(f.query_template);  // with its <<slot>> marks
//   for (const llm::Example& e : f.examples("text")) ...
//   for (const llm::FamilySpec* reader : llm::FamilyReaders()) ...  // in the order they claim
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "i2a/llm/examples.h"

namespace i2a::llm {

struct Reading;
struct Cues;  // where an instruction's words stand (families/readings.h, internal)

struct FamilySpec {
  Family family;
  const char* name;               // "put", "put_from_scene", ... (the reading's JSON names it so)
  const char* task;               // the VIMA task it reads like: "visual_manipulation", ...
  const char* query_template;     // the template for objects named by queries: "put.py"
  const char* pointing_template;  // the template for objects named by clicks, or nullptr
  // its in-context examples for a prompt of that modality ("multi", "text", "pointing")
  std::vector<Example> (*examples)(const std::string& modality);
  const char* frame;  // the frame its reading is said by: "put in order" (ReadingSlots)
  // its reading, for the families that have their own (put's reads put_from_scene and
  // put_in_order too, rearrange's rearrange_then_restore; novel_adj is a put by a compared
  // word): the claims are asked in claim_order (lowest first), and the first family that
  // claims the instruction's cues reads it. nullptr for the others
  int claim_order;
  bool (*claims)(const Cues& cues);
  Reading (*read)(const Cues& cues);
};

// every family, in the order of the Family enum
const std::vector<FamilySpec>& FamilyTable();
const FamilySpec& FamilyOf(Family family);
// the families that have a reading, in the order their claims are asked
const std::vector<const FamilySpec*>& FamilyReaders();

// the text of a template file of llm/families ("put.py"); throws Error for a file not embedded
std::string_view ProgramTemplate(std::string_view file);
// the names of every embedded template file, in name order
std::vector<std::string> TemplateFiles();

}  // namespace i2a::llm
