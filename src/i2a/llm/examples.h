// The in-context examples of the prompt and the programs the offline writer writes come from
// the same templates: one Python program per task family and way of naming objects, with
// `<<slot>>` marks for what an instruction fills in (its queries, its angle, its docstring).
// The templates are the files llm/families/*.py, embedded at build time; each family's file
// there (llm/families/put.cc, ...) holds its examples, and llm/families/families.h lists them
// all. A test runs every example against a real episode of its task.
//
//   llm::Slots s = {{"function", "main"}, {"instruction", "Put the {dragged_obj} into ..."},
//                   {"dragged_obj", "templates['dragged_obj']"}, {"base_obj", "..."}};
//   std::string program = llm::FillProgram(llm::Family::kPut, llm::Naming::kQuery, s);
//   for (const llm::Example& e : llm::PromptExamples("multi")) ...
#pragma once

#include <map>
#include <string>
#include <vector>

namespace i2a::llm {

// what an instruction asks, by the VIMA task it reads like
enum class Family {
  kPut,               // 01: put an object into a base
  kPutFromScene,      // 02: put the object of a texture seen in a scene into a base
  kRotate,            // 03: rotate an object by an angle
  kRearrange,         // 04: rearrange to a goal scene
  kRearrangeRestore,  // 05: rearrange to a goal scene, then restore
  kPutInOrder,        // 17: put an object into one base then another, then (maybe) back
  kFollowMotion,      // 10: move an object through the places a sequence of frames shows
  kFollowOrder,       // 11: stack objects as a sequence of frames shows, one move a frame
  kOldNeighbour,      // 16: put an object into a base, then the one that stood beside it
  kTwist,             // 09: turn every object of a texture by the angle examples show
  kSameTexture,       // 14: put every object of a base's texture into it
  kSameProfile,       // 15: put every object of a base's profile (square, round) into it
  kSweep,             // 12, 13: push some objects of a texture into a zone, clear of a line
  kNovelAdj,          // 06, 08: put the object a made-up adjective (shown by examples) fits
};

// how the instruction names its objects
enum class Naming {
  kQuery,     // by template images or words: programs retrieve them with CLIPRetrieval
  kPointing,  // by the user's clicks: SAM returns their masks in click order
};

// slot name -> the text it is replaced with
using Slots = std::map<std::string, std::string>;

// the program of `family` named that way, its slots filled; throws Error for a slot left
// unfilled (a template the family does not have, such as kRearrange with kPointing). The
// <<verify>> slot, a template's verify() that looks again after acting, is named after
// <<function>> (VerifyName) unless given.
std::string FillProgram(Family family, Naming naming, const Slots& slots);
// the name of the verify() paired with main function `function`: verify for main, verify_2 for
// main_2
std::string VerifyName(const std::string& function);
// whether a family can be named that way (pointing needs objects, not scenes)
bool HasProgram(Family family, Naming naming);

// the <<restore>> slot of kPutInOrder: the action back to the start, or nothing
std::string RestoreSlot(bool restore);

// the <<frames>> slot of kFollowMotion and kFollowOrder: the list of the frames' templates
std::string FramesSlot(const std::vector<std::string>& names);
// the <<demos>> slot of kTwist: the list of (before, after) template pairs
std::string DemosSlot(const std::vector<std::pair<std::string, std::string>>& pairs);
// the <<count>> slot of kSweep: how many objects to sweep, every one that matches when 0
std::string CountSlot(int count);
// the <<attribute>> slot of kSameTexture and kSameProfile ('texture' or 'profile'), or ""
std::string AttributeSlot(Family family);

// the VIMA task the family reads like ("visual_manipulation", ...)
const char* FamilyTask(Family family);

struct Example {
  Family family;
  Naming naming;
  std::string instruction;  // the instruction of the example, as the prompt shows it
  int clicks = 0;           // pointing: how many clicks it comes with
  Slots slots;              // what fills the template (without "function")
  // the VIMA task it comes from when that is not the family's (FamilyTask), or ""
  std::string task = {};
};

// the VIMA task an example comes from
std::string ExampleTask(const Example& example);

// the examples a prompt of that modality shows ("multi", "text" or "pointing"), in order
std::vector<Example> PromptExamples(const std::string& modality);
// an example's program with its function named `function` ("main_1" in a prompt)
std::string ExampleProgram(const Example& example, const std::string& function);

}  // namespace i2a::llm
