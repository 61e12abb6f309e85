// The sandboxed interpreter of the Python subset programs are written in. It knows nothing of
// robots: a host (the api module) binds its functions, modules and values into it, runs a
// program's top level, then calls the program's main().
//
// The sandbox holds by construction: there is no file, network, process, clock or environment
// access to reach (no open, eval, exec, __import__, getattr, ... and no attribute starting with
// '_'); classes, decorators, `with`, `yield` and `async` are refused before anything runs; steps,
// loop iterations, recursion, string and container sizes, memory, output, wall time and the
// native stack are bounded (Limits). Whatever the program, Run() returns a RunResult: the
// process and the interpreter stay usable.
//
//   script::Interpreter interp;   // default Limits
//   interp.RegisterFunction({
//       .name = "PickPlace",
//       .params = {{"pick"}, {"place"}, {"bounds"}, {"yaw_angle_degree", script::Value()},
//                  {"tool", script::Value::Str("suction")}},
//       .doc = "One pick-and-place action.",
//       .callback = [](const script::Args& args) { ...; return script::Value::Object(action); }});
//   interp.SetGlobal("templates", templates);  // a dict of opaque images
//   script::RunResult r = interp.RunMain(program_text, "<program>");
//   if (!r.ok) feedback = r.error;   // "line 7: NameError: name 'Foo' is not defined"
//   for (const script::TraceEntry& call : r.trace) ...
//
// A reference cycle the program makes (a list appended to itself) is broken when the run ends,
// unless something outside the interpreter still holds a part of it.
//
// One interpreter serves one thread at a time; use one per thread, and do not share mutable
// values (lists, dicts) between interpreters that run at the same time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "i2a/script/error.h"
#include "i2a/script/host.h"
#include "i2a/script/limits.h"
#include "i2a/script/trace.h"
#include "i2a/script/value.h"

namespace i2a::script {

struct RunResult {
  bool ok = true;
  // the error as the program's author should read it, "line 7: NameError: name 'Foo' is not
  // defined" (no "line N: " when no line applies); empty when ok
  std::string error;
  std::string error_type;     // "NameError"
  std::string error_message;  // "name 'Foo' is not defined"
  int error_line = 0;
  // what print() wrote
  std::string output;
  // the traced host calls, in order, and how many more the trace limit left out
  std::vector<TraceEntry> trace;
  int64_t trace_dropped = 0;
  // what the called function returned (Call, RunMain); None for Run
  Value value;
  // RunMain: whether the program called the entry function itself (then it is not called again)
  bool entry_called_by_program = false;
  int64_t steps = 0;
  double elapsed_ms = 0;
};

class Interpreter {
 public:
  explicit Interpreter(Limits limits = {});
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  const Limits& limits() const;
  void set_limits(const Limits& limits);

  // a global host function; one of the same name is replaced. Throws i2a::Error for a signature
  // that cannot be bound against (see ValidateHostFunction).
  void RegisterFunction(HostFunction function);
  // the registered host functions, in registration order (for documentation)
  std::vector<std::shared_ptr<const HostFunction>> functions() const;
  // a module `import name` finds; replaces a default one of the same name
  void RegisterModule(std::shared_ptr<Module> module);

  // a global variable programs see (and may reassign)
  void SetGlobal(const std::string& name, Value value);
  bool HasGlobal(const std::string& name) const;
  std::optional<Value> GetGlobal(const std::string& name) const;

  // runs a program's top level; the globals it defines stay for Call()
  RunResult Run(std::string_view source, std::string_view source_name = "<program>");
  // calls a global function (one the program defined, or a host function)
  RunResult Call(const std::string& function, std::vector<Value> args = {});
  // Run, then call `entry` with no arguments if the program defined it and did not call it
  // itself; output and trace cover both, `value` is what the entry returned
  RunResult RunMain(std::string_view source, std::string_view source_name = "<program>",
                    const std::string& entry = "main");
  // whether the last Run (or RunMain) called a function of the program with that name
  bool WasCalled(const std::string& function) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace i2a::script
