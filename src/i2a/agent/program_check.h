// Checks a written program before it runs, with what the robot itself can know: it parses, it
// defines main() or acts at its top level, every function it calls exists (the interpreter's
// built-ins, the API bound into `interp`, or its own), and, when the instruction comes with
// images, it reads `templates` (the paper's naive filtering). A failure is the message the
// writer gets back: "script: line 7: NameError: name 'CLIPRetrival' is not defined. Did you
// mean: 'CLIPRetrieval'?", "check: the program defines no main() and does nothing at its top
// level".
//
//   std::optional<std::string> why = agent::CheckProgram(program, interp, {"dragged_obj"});
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/script/interpreter.h"

namespace i2a::agent {

// `images`: the placeholders whose images the instruction comes with (empty: none)
std::optional<std::string> CheckProgram(const std::string& program,
                                        const script::Interpreter& interp,
                                        const std::vector<std::string>& images);

}  // namespace i2a::agent
