// libFuzzer target: runs arbitrary bytes as a program under tight limits, with host functions
// whose signatures (defaults, keyword-only, *args) exercise argument binding, an opaque object
// type, a host error, a callback into the program and a host module. Any crash, sanitizer
// report, leak or hang is a bug: every input must end as a RunResult.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "i2a/script/interpreter.h"

namespace {

using namespace i2a::script;

class Thing : public HostObject {
 public:
  static constexpr const char* kTypeName = "Thing";
  explicit Thing(int64_t id) : id_(id) {}
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override { return "<Thing " + std::to_string(id_) + ">"; }
  std::optional<Value> GetAttr(std::string_view name) const override {
    if (name == "id") return Value::Int(id_);
    return std::nullopt;
  }
  std::optional<int64_t> Len() const override { return 2; }
  bool Iterable() const override { return true; }
  std::optional<Value> GetItem(const Value& key) const override {
    if (!key.is_int() || key.AsInt() < 0 || key.AsInt() > 1)
      throw HostError("IndexError", "bad index");
    return Value::Int(id_ + key.AsInt());
  }

 private:
  int64_t id_;
};

Limits TightLimits() {
  Limits limits;
  limits.max_steps = 20'000;
  limits.max_loop_iterations = 5'000;
  limits.max_recursion_depth = 30;
  limits.max_string_bytes = 10'000;
  limits.max_container_size = 1'000;
  limits.max_memory_bytes = 8 << 20;
  limits.max_seconds = 2;
  limits.max_source_bytes = 8'192;
  limits.max_output_bytes = 10'000;
  limits.max_stack_bytes = 512 << 10;
  limits.max_trace_entries = 50;
  return limits;
}

void RegisterHost(Interpreter& interp) {
  interp.RegisterFunction({.name = "PickPlace",
                           .params = {{"pick"},
                                      {"place"},
                                      {"bounds", Value()},
                                      {"yaw_angle_degree", Value()},
                                      {"tool", Value::Str("suction")}},
                           .doc = "A pick-and-place action.",
                           .callback = [](const Args& a) {
                             if (!a.IsNone("yaw_angle_degree")) a.Float("yaw_angle_degree");
                             if (a.Str("tool") != "suction")
                               throw HostError("ValueError", "bad tool");
                             return Value::NewTuple({a.Get("pick"), a.Get("place")});
                           }});
  interp.RegisterFunction(
      {.name = "Make",
       .params = {{"id", Value::Int(0)}, {"tag", Value(), true}},
       .doc = "A Thing.",
       .callback =
           [](const Args& a) { return Value::Object(std::make_shared<Thing>(a.Int("id"))); },
       .var_positional = "rest",
       .var_keyword = "options"});
  interp.RegisterFunction(
      {.name = "Apply", .params = {{"f"}, {"x"}}, .doc = "f(x).", .callback = [](const Args& a) {
         return a.Call(a.Get("f"), {a.Get("x")});
       }});
  interp.RegisterFunction({.name = "Only",
                           .params = {{"a"}, {"b", Value::Int(1)}},
                           .callback = [](const Args& a) { return a.Get("a"); },
                           .positional_only = 1,
                           .traced = false});
  auto module = std::make_shared<Module>("robot");
  module->Set("LIMIT", Value::Float(0.5));
  module->AddFunction({.name = "go", .params = {{"where"}}, .callback = [](const Args& a) {
                         return Value::Object(std::make_shared<Thing>(a.Int("where")));
                       }});
  interp.RegisterModule(module);
  Value templates = Value::NewDict();
  templates.AsDict().Set(Value::Str("dragged_obj"), Value::Object(std::make_shared<Thing>(1)));
  templates.AsDict().Set(Value::Str("base_obj"), Value::NewList({Value::Int(1), Value::Str("x")}));
  interp.SetGlobal("templates", templates);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Limits limits = TightLimits();
  Interpreter interp(limits);
  RegisterHost(interp);
  std::string_view source(reinterpret_cast<const char*>(data), size);
  RunResult r = interp.RunMain(source, "<fuzz>");
  // look at everything a host would
  Summarize(r.value);
  for (const TraceEntry& e : r.trace) Summarize(Value::Str(e.result));
  if (r.ok && interp.HasGlobal("main")) interp.Call("main");
  return 0;
}
