// Functions and modules a host adds to the interpreter, and the arguments their callbacks get.
//
// A host function has a Python signature: parameter names, defaults, keyword-only parameters,
// optionally *args and **kwargs. The interpreter binds each call's arguments against it, with
// CPython's messages for missing, unexpected or repeated arguments, before the callback runs;
// the callback sees every parameter filled in. Its signature and docstring are what
// documentation (and the prompt of a language model) lists.
//
//   script::HostFunction pick_place{
//       .name = "PickPlace",
//       .params = {{"pick"}, {"place"}, {"bounds"},
//                  {"yaw_angle_degree", script::Value()},     // default None
//                  {"tool", script::Value::Str("suction")}},
//       .doc = "One pick-and-place action from `pick` to `place`.",
//       .callback = [](const script::Args& args) {
//         std::shared_ptr<Location> pick = args.Object<Location>("pick");
//         double yaw = args.IsNone("yaw_angle_degree") ? 0 : args.Float("yaw_angle_degree");
//         if (args.Str("tool") != "suction")
//           throw script::HostError("ValueError", "tool must be 'suction'");
//         return script::Value::Object(std::make_shared<Action>(...));
//       }};
//   pick_place.Signature();  // "PickPlace(pick, place, bounds, yaw_angle_degree=None,
//   tool='suction')"
//
// A module is a host object whose attributes are values, typically host functions:
//
//   auto math = std::make_shared<script::Module>("math");
//   math->Set("pi", script::Value::Float(M_PI));
//   math->AddFunction({.name = "sqrt", .params = {{"x"}}, .callback = ...});
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "i2a/script/value.h"

namespace i2a::script {

struct Param {
  std::string name{};
  // nullopt: the caller must pass it; Value() is a default of None
  std::optional<Value> default_value = std::nullopt;
  // may only be passed by keyword (written after `*` in Python)
  bool keyword_only = false;
};

class Args;
using HostCallback = std::function<Value(const Args&)>;

struct HostFunction {
  std::string name{};
  // positional-or-keyword parameters first, then keyword-only ones
  std::vector<Param> params{};
  std::string doc{};
  HostCallback callback{};
  // how many leading parameters may not be passed by keyword (written before `/` in Python)
  size_t positional_only = 0;
  // the name of a *args parameter collecting extra positional arguments, empty for none
  std::string var_positional{};
  // the name of a **kwargs parameter collecting extra keyword arguments, empty for none
  std::string var_keyword{};
  // whether calls are recorded in the run's trace
  bool traced = true;

  // "PickPlace(pick, place, bounds, yaw_angle_degree=None, tool='suction')"
  std::string Signature() const;
};

// Throws i2a::Error when `function` cannot be bound against (parameters out of order, a
// parameter without default after one with a default, a repeated name, no callback).
void ValidateHostFunction(const HostFunction& function);

// Lets a callback call a function value it was given (a key= argument); the interpreter is one.
class Caller {
 public:
  virtual ~Caller() = default;
  virtual Value CallValue(const Value& callable, std::vector<Value> args) = 0;
};

// The arguments of one host call, bound to the function's parameters.
class Args {
 public:
  Args(const HostFunction& function, std::vector<Value> values, std::vector<Value> rest,
       std::vector<std::pair<std::string, Value>> keywords, Value self, Caller* caller);

  const HostFunction& function() const { return function_; }
  // one value per parameter, in the order of HostFunction::params
  size_t size() const { return values_.size(); }
  const Value& operator[](size_t i) const { return values_[i]; }
  // the value of parameter `name`; throws i2a::Error when the function has no such parameter
  const Value& Get(std::string_view name) const;
  bool IsNone(std::string_view name) const { return Get(name).is_none(); }

  // typed access; a value of another type raises TypeError in CPython's words:
  // "PickPlace() argument 'tool' must be str, not int"
  double Float(std::string_view name) const;  // int or float
  int64_t Int(std::string_view name) const;
  const std::string& Str(std::string_view name) const;
  // an object of host class T, which names its type in `static constexpr const char*
  // kTypeName` for the message
  template <typename T>
  std::shared_ptr<T> Object(std::string_view name) const {
    const Value& v = Get(name);
    std::shared_ptr<T> object = v.ObjectAs<T>();
    if (!object) throw WrongType(name, T::kTypeName, v);
    return object;
  }

  // extra positional arguments collected by *args
  const std::vector<Value>& rest() const { return rest_; }
  // extra keyword arguments collected by **kwargs, in call order
  const std::vector<std::pair<std::string, Value>>& keywords() const { return keywords_; }
  // the value a built-in method is bound to (None for plain functions)
  const Value& self() const { return self_; }
  // calls a function value with positional arguments (errors propagate as ScriptError)
  Value Call(const Value& callable, std::vector<Value> args) const;

  // TypeError "f() argument 'name' must be <expected>, not <type of v>"
  ScriptError WrongType(std::string_view name, std::string_view expected, const Value& v) const;

 private:
  const HostFunction& function_;
  std::vector<Value> values_;
  std::vector<Value> rest_;
  std::vector<std::pair<std::string, Value>> keywords_;
  Value self_;
  Caller* caller_;
};

// A module programs import (`import math`, `from numpy import pi`): a host object with named
// attributes.
class Module : public HostObject {
 public:
  explicit Module(std::string name, std::string doc = {});

  // adds or replaces an attribute
  void Set(const std::string& name, Value value);
  // adds a host function (validated) as an attribute under its name
  void AddFunction(HostFunction function);

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  // in the order they were added
  const std::vector<std::pair<std::string, Value>>& attributes() const { return attributes_; }

  std::string TypeName() const override { return "module"; }
  std::string Repr() const override { return "<module '" + name_ + "'>"; }
  std::optional<Value> GetAttr(std::string_view name) const override;

 private:
  std::string name_;
  std::string doc_;
  std::vector<std::pair<std::string, Value>> attributes_;
  std::unordered_map<std::string, size_t> index_;
};

}  // namespace i2a::script
