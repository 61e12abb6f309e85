// Limits on what one run of a program may use. Every limit has its own error, raised as an
// uncatchable `ResourceError` naming the limit ("ResourceError: step limit 1000000 exceeded").
//
//   script::Limits limits;
//   limits.max_seconds = 30;            // a host whose calls are slow
//   script::Interpreter interp(limits);
#pragma once

#include <cstdint>

namespace i2a::script {

struct Limits {
  // statements executed plus expressions evaluated (and elements visited by built-ins)
  int64_t max_steps = 1'000'000;
  // iterations of any one loop; with the default step limit a loop runs out of steps first
  int64_t max_loop_iterations = 1'000'000;
  // nested calls of the program's functions
  int max_recursion_depth = 100;
  // bytes (UTF-8) of any one string
  int64_t max_string_bytes = 1'000'000;
  // elements of any one list, tuple or dict
  int64_t max_container_size = 100'000;
  // bytes of strings and container elements created during the run (never given back, so it
  // also bounds garbage)
  int64_t max_memory_bytes = 256ll << 20;
  // wall time of the run, host calls included; checked every 1024 steps
  double max_seconds = 10;
  // bytes of program text
  int64_t max_source_bytes = 100'000;
  // bytes print() may write
  int64_t max_output_bytes = 1'000'000;
  // native stack the evaluator may use (deeply nested expressions inside deep recursion); keep
  // it well below the stack of the thread that runs the interpreter (8 MB by default on Linux).
  // A call of the program costs about 2-4 KB in a release build.
  int64_t max_stack_bytes = 2ll << 20;
  // host calls kept in the trace; later ones are counted, not kept
  int64_t max_trace_entries = 10'000;
};

}  // namespace i2a::script
