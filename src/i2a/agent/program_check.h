// Checks a written program before it runs, with what the robot itself can know: it parses, it
// defines main() or acts at its top level, every function it calls exists (the interpreter's
// built-ins, the API bound into `interp`, or its own), and, when the instruction comes with
// images, it reads `templates` (the paper's naive filtering). A failure is the message the
// writer gets back: "script: line 7: NameError: name 'CLIPRetrival' is not defined. Did you
// mean: 'CLIPRetrieval'?", "check: the program defines no main() and does nothing at its top
// level".
//
// A program given to run as it is (a file, a program edited in the web UI) gets only the check
// that it acts: CheckActs.
//
//   std::optional<std::string> why = agent::CheckProgram(program, interp, {"dragged_obj"});
//   why = agent::CheckActs("def mian_5():\n    pass\n");   // "check: ... defines no main() ..."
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

// whether a program given to run acts: it defines main() or calls something at its top level;
// the message names the functions it defines instead. A program that does not parse passes
// (running it reports the syntax error and its line).
std::optional<std::string> CheckActs(const std::string& program);

}  // namespace i2a::agent
