// The trace of a run: one entry per call of a traced host function, in call order.
//
//   for (const script::TraceEntry& e : result.trace)
//     std::cout << e.line << " " << e.function << "(" << e.args[0] << ") -> " << e.result;
#pragma once

#include <string>
#include <vector>

namespace i2a::script {

struct TraceEntry {
  std::string function;
  // one per argument: "name=summary" for parameters, "summary" for extra positional ones
  std::vector<std::string> args;
  // summary of the returned value; empty when the call raised
  std::string result;
  // "ValueError: ..." when the call raised, else empty
  std::string error;
  double ms = 0;
  // line of the call in the program
  int line = 0;
};

}  // namespace i2a::script
