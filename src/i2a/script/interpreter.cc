#include "i2a/script/interpreter.h"

#include <functional>
#include <unordered_set>

#include "i2a/script/evaluator.h"
#include "i2a/script/modules.h"
#include "i2a/script/parser.h"
#include "i2a/script/runtime.h"

namespace i2a::script {

struct Interpreter::State {
  using Body = std::function<Value(internal::Runtime&, internal::Evaluator&)>;

  // runs `body` as one run: its own budget, output and trace; every error becomes the result's
  RunResult Execute(const Body& body, bool note_calls) {
    RunResult result;
    internal::Runtime runtime(limits, heap);
    {
      internal::ActiveRuntime active(&runtime);
      runtime.SetStackBase(__builtin_frame_address(0));
      internal::Evaluator evaluator(runtime, *globals, modules);
      try {
        result.value = body(runtime, evaluator);
      } catch (const ScriptError& e) {
        Fail(result, e);
      } catch (const std::bad_alloc&) {
        Fail(result, ResourceError("out of memory"));
      } catch (const std::exception& e) {
        Fail(result, ScriptError("InternalError", e.what()));
      }
    }
    result.output = runtime.output();
    result.trace = std::move(runtime.trace());
    result.trace_dropped = runtime.trace_dropped();
    result.steps = runtime.steps();
    result.elapsed_ms = runtime.ElapsedSeconds() * 1000;
    if (note_calls) called = runtime.called();
    heap.Collect();
    return result;
  }

  static void Fail(RunResult& result, const ScriptError& e) {
    result.ok = false;
    result.error = e.what();
    result.error_type = e.type();
    result.error_message = e.message();
    result.error_line = e.line();
    result.value = Value();
  }

  void RunProgram(std::string_view source, std::string_view source_name,
                  internal::Evaluator& evaluator) const {
    if (source.size() > static_cast<uint64_t>(limits.max_source_bytes)) {
      throw ResourceError("source size limit " + std::to_string(limits.max_source_bytes) +
                          " bytes exceeded");
    }
    evaluator.Run(internal::Parse(source, std::string(source_name)));
  }

  Limits limits;
  internal::Heap heap;
  std::shared_ptr<internal::Env> globals = std::make_shared<internal::Env>(nullptr);
  internal::ModuleTable modules;
  std::vector<std::shared_ptr<const HostFunction>> functions;
  std::unordered_set<std::string> called;
};

Interpreter::Interpreter(Limits limits) : state_(std::make_unique<State>()) {
  state_->limits = limits;
  for (const std::shared_ptr<Module>& m : internal::DefaultModules()) RegisterModule(m);
}

Interpreter::~Interpreter() {
  // drop the globals, then break the cycles only the program's own objects still hold
  std::vector<Value> values;
  for (auto& [name, value] : state_->globals->vars) values.push_back(std::move(value));
  state_->globals->vars.clear();
  internal::ReleaseDeferred(values);
  state_->heap.Collect();
}

const Limits& Interpreter::limits() const { return state_->limits; }

void Interpreter::set_limits(const Limits& limits) { state_->limits = limits; }

void Interpreter::RegisterFunction(HostFunction function) {
  ValidateHostFunction(function);
  auto shared = std::make_shared<const HostFunction>(std::move(function));
  auto& functions = state_->functions;
  auto same_name = [&](const std::shared_ptr<const HostFunction>& f) {
    return f->name == shared->name;
  };
  auto it = std::find_if(functions.begin(), functions.end(), same_name);
  if (it != functions.end()) {
    *it = shared;
  } else {
    functions.push_back(shared);
  }
  state_->globals->vars[shared->name] = Value::Host(shared);
}

std::vector<std::shared_ptr<const HostFunction>> Interpreter::functions() const {
  return state_->functions;
}

void Interpreter::RegisterModule(std::shared_ptr<Module> module) {
  // submodules (numpy.linalg) are importable by their dotted names too
  for (const auto& [name, value] : module->attributes()) {
    if (auto sub = value.ObjectAs<Module>()) state_->modules[module->name() + "." + name] = sub;
  }
  std::string name = module->name();
  state_->modules[name] = std::move(module);
}

void Interpreter::SetGlobal(const std::string& name, Value value) {
  state_->heap.TrackReachable(value);
  state_->globals->vars[name] = std::move(value);
}

bool Interpreter::HasGlobal(const std::string& name) const {
  return state_->globals->vars.count(name) > 0;
}

std::optional<Value> Interpreter::GetGlobal(const std::string& name) const {
  auto it = state_->globals->vars.find(name);
  if (it == state_->globals->vars.end()) return std::nullopt;
  return it->second;
}

RunResult Interpreter::Run(std::string_view source, std::string_view source_name) {
  return state_->Execute(
      [&](internal::Runtime&, internal::Evaluator& evaluator) {
        state_->RunProgram(source, source_name, evaluator);
        return Value();
      },
      true);
}

RunResult Interpreter::Call(const std::string& function, std::vector<Value> args) {
  return state_->Execute(
      [&](internal::Runtime&, internal::Evaluator& evaluator) {
        std::optional<Value> callee = GetGlobal(function);
        if (!callee) throw ScriptError("NameError", "name '" + function + "' is not defined");
        for (const Value& arg : args) state_->heap.TrackReachable(arg);
        return evaluator.Call(*callee, std::move(args), {}, 0);
      },
      false);
}

RunResult Interpreter::RunMain(std::string_view source, std::string_view source_name,
                               const std::string& entry) {
  bool called_by_program = false;
  RunResult result = state_->Execute(
      [&](internal::Runtime& runtime, internal::Evaluator& evaluator) {
        state_->RunProgram(source, source_name, evaluator);
        called_by_program = runtime.called().count(entry) > 0;
        std::optional<Value> callee = GetGlobal(entry);
        if (called_by_program || !callee || callee->kind() != Value::Kind::kFunction) {
          return Value();
        }
        return evaluator.Call(*callee, {}, {}, 0);
      },
      true);
  result.entry_called_by_program = called_by_program;
  return result;
}

bool Interpreter::WasCalled(const std::string& function) const {
  return state_->called.count(function) > 0;
}

}  // namespace i2a::script
