// A program's verify(): when its main() has returned, the loop calls the program's verify()
// (if it defines one) in the same interpreter, on the scene as main() left it (`obs` is live, so
// a fresh GetObsImage(obs) is the new view). It may only look: the API refuses RobotExecution
// while it runs. It returns {'done': bool, 'why': str}; anything else is a precise error, and
// an exception in it is reported as one in main() is, with its line. When it says not done, the
// robot's own view of the scene (SeenLines: perception only, never the ground truth) goes to
// the writer with its `why`. The task's judge is never asked.
//
//   agent::VerifyRun v = agent::RunVerify(interp, bindings, attempt);
//   if (v.ran && v.verification.done == false) follow_up = llm::UnmetFollowUp(...);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/agent/episode_record.h"
#include "i2a/api/api.h"
#include "i2a/script/interpreter.h"

namespace i2a::agent {

struct VerifyRun {
  bool ran = false;  // the program defines verify() (or binds the name to something else)
  Verification verification = {};
  script::RunResult run = {};  // the call's (output, trace); empty when it did not run
};

// calls the program's verify() after its main() returned in `interp`; `bindings` is the API
// bound into it (its checks are noted in the verification, and what the robot sees is described
// when verify() says not done)
VerifyRun RunVerify(script::Interpreter& interp, api::Api& bindings, int attempt);

// reads verify()'s return value into `v` (done, why); the error when it is not
// {'done': bool, 'why': str} ('why' may be left out when done is True)
std::optional<std::string> ReadVerdict(const script::Value& value, Verification& v);

// the objects the robot sees, a line each: "red heart at (0.512, -0.103)"
std::vector<std::string> SeenLines(const std::vector<api::SeenObject>& seen);

}  // namespace i2a::agent
