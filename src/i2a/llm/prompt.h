// The prompt a program writer is sent, built from the paper's sections: the libraries a program
// may import, the API grouped by level with signatures and docstrings (generated from the api/
// registrations, never a second copy), in-context examples (llm/examples.h: by default those
// of the families the instruction reads as, see ChosenExamples), "Think step by
// step to carry out the instruction", the instruction with what comes with it (its template
// images, or the user's clicks), and the request to implement only main(). Styles for the
// paper's ablation: `full` (API and examples), `api` (API only), `examples` (examples only).
//
//   llm::PromptInput in{.instruction = "Put the {dragged_obj} into the {base_obj}.",
//                       .modality = "multi", .images = {"dragged_obj", "base_obj"}};
//   std::string prompt = llm::BuildPrompt(in);
//   std::string again = llm::FollowUp(error, actions_run, actions_left);
//   again = llm::UnmetFollowUp(why, seen, actions_run, actions_left);   // verify() said not done
#pragma once

#include <string>
#include <vector>

#include "i2a/llm/examples.h"

namespace i2a::llm {

struct PromptInput {
  std::string instruction = {};
  std::string modality = "multi";  // multi | text | pointing
  std::string style = "full";      // full | api | examples
  // which in-context examples: `retrieved` (those of the families the offline writer's reader
  // reads the instruction as, or the nearest by their words where it cannot read it, and one
  // general example) or `all` (one per family)
  std::string examples = "retrieved";
  // the placeholders whose images are in `templates` (multi)
  std::vector<std::string> images = {};
  int clicks = 0;  // pointing: points the user clicked
};

// throws InputError for a modality or style it does not know
std::string BuildPrompt(const PromptInput& input);
// throws the InputError BuildPrompt would for the input's modality, style or examples, without
// building the prompt (which reads the instruction and chooses examples)
void CheckPromptOptions(const PromptInput& input);

// the message that sends a failed program back: its error (exact, with its line), the actions
// the robot already ran (the world stays as they left it) and how many it may still take
std::string FollowUp(const std::string& error, const std::vector<std::string>& actions_run,
                     int actions_left);
// the message after a program whose verify() said the instruction is not done: its `why`, what
// the robot sees now (a line per object: its words and place), the actions run so far and how
// many it may still take
std::string UnmetFollowUp(const std::string& why, const std::vector<std::string>& seen,
                          const std::vector<std::string>& actions_run, int actions_left);

// the prompt styles BuildPrompt accepts
const std::vector<std::string>& PromptStyles();
// the example choices BuildPrompt accepts (`retrieved`, `all`)
const std::vector<std::string>& PromptExampleChoices();

// the in-context examples a prompt for `input` carries, in the order it shows them
std::vector<Example> ChosenExamples(const PromptInput& input);

}  // namespace i2a::llm
