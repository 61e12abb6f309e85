// The offline program writer: deterministic rules, built in, no network and no weights. It is
// not a language model. It reads the instruction (and how many clicks came with it) with
// llm::ReadInstruction and fills the in-context example of the family it reads like
// (llm/examples.h), so its programs are in the style a model is shown. It never sees the task's
// spec, its object roles or its goals: only what a language model would be given.
//
//   std::unique_ptr<llm::ProgramWriter> w = llm::MakeOfflineWriter();
//   llm::Answer a = w->Write(request);   // a.program, or a.declined for a cancelled task
#pragma once

#include <memory>
#include <string>

#include "i2a/llm/instruction.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {

std::unique_ptr<ProgramWriter> MakeOfflineWriter();

// the program for a reading of `instruction` (the text goes into its docstring)
std::string OfflineProgram(const Reading& reading, const std::string& instruction);

}  // namespace i2a::llm
