#include "i2a/script/modules.h"

#include <cmath>
#include <numbers>

#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"

namespace i2a::script::internal {
namespace {

ScriptError DomainError() { return ScriptError("ValueError", "math domain error"); }

// wraps f so that domain and range errors read as CPython's math module's
Value CheckedResult(double x, double r) {
  if (std::isnan(r) && !std::isnan(x)) throw DomainError();
  if (std::isinf(r) && std::isfinite(x)) throw ScriptError("OverflowError", "math range error");
  return Value::Float(r);
}

HostFunction Unary(const char* name, double (*f)(double), const char* doc) {
  return {.name = name,
          .params = {{"x"}},
          .doc = doc,
          .callback =
              [f](const Args& a) {
                double x = RealArgument(a[0]);
                return CheckedResult(x, f(x));
              },
          .positional_only = 1,
          .traced = false};
}

Value Log(const Args& a) {
  double x = RealArgument(a[0]);
  if (x <= 0) throw DomainError();
  if (a[1].is_none()) return Value::Float(std::log(x));
  double base = RealArgument(a[1]);
  if (base <= 0 || base == 1)
    throw base == 1 ? ScriptError("ZeroDivisionError", "float division by zero") : DomainError();
  return Value::Float(std::log(x) / std::log(base));
}

// floor and ceil give ints, as in Python 3
HostFunction Rounding(const char* name, double (*f)(double), const char* doc) {
  return {.name = name,
          .params = {{"x"}},
          .doc = doc,
          .callback =
              [f](const Args& a) {
                if (a[0].is_integer()) return Value::Int(a[0].AsInt());
                return Value::Int(FloatToInt(f(RealArgument(a[0]))));
              },
          .positional_only = 1,
          .traced = false};
}

Value IsClose(const Args& a) {
  double x = RealArgument(a[0]), y = RealArgument(a[1]);
  double rel = RealArgument(a[2]), abs_tol = RealArgument(a[3]);
  if (rel < 0 || abs_tol < 0) throw ScriptError("ValueError", "tolerances must be non-negative");
  if (x == y) return Value::Bool(true);
  if (std::isinf(x) || std::isinf(y)) return Value::Bool(false);
  double diff = std::fabs(x - y);
  return Value::Bool(diff <= std::fabs(rel * y) || diff <= std::fabs(rel * x) || diff <= abs_tol);
}

std::shared_ptr<Module> MakeMath() {
  auto m = std::make_shared<Module>("math", "Mathematical functions on floats.");
  m->Set("pi", Value::Float(std::numbers::pi));
  m->Set("e", Value::Float(std::numbers::e));
  m->Set("tau", Value::Float(2 * std::numbers::pi));
  m->Set("inf", Value::Float(HUGE_VAL));
  m->Set("nan", Value::Float(std::nan("")));
  m->AddFunction(Unary(
      "sqrt", [](double x) { return std::sqrt(x); }, "Square root."));
  m->AddFunction(Unary(
      "sin", [](double x) { return std::sin(x); }, "Sine of x radians."));
  m->AddFunction(Unary(
      "cos", [](double x) { return std::cos(x); }, "Cosine of x radians."));
  m->AddFunction(Unary(
      "tan", [](double x) { return std::tan(x); }, "Tangent of x radians."));
  m->AddFunction(Unary(
      "asin", [](double x) { return std::asin(x); }, "Arc sine, in radians."));
  m->AddFunction(Unary(
      "acos", [](double x) { return std::acos(x); }, "Arc cosine, in radians."));
  m->AddFunction(Unary(
      "atan", [](double x) { return std::atan(x); }, "Arc tangent, in radians."));
  m->AddFunction(Unary(
      "exp", [](double x) { return std::exp(x); }, "e ** x."));
  m->AddFunction(Unary(
      "log10", [](double x) { return x <= 0 ? std::nan("") : std::log10(x); },
      "Base-10 logarithm."));
  m->AddFunction(Unary(
      "log2", [](double x) { return x <= 0 ? std::nan("") : std::log2(x); }, "Base-2 logarithm."));
  m->AddFunction(Unary(
      "fabs", [](double x) { return std::fabs(x); }, "Absolute value, as a float."));
  m->AddFunction(Unary(
      "radians", [](double x) { return x * std::numbers::pi / 180; }, "Degrees to radians."));
  m->AddFunction(Unary(
      "degrees", [](double x) { return x * 180 / std::numbers::pi; }, "Radians to degrees."));
  m->AddFunction(Rounding(
      "floor", [](double x) { return std::floor(x); }, "Largest int <= x."));
  m->AddFunction(Rounding(
      "ceil", [](double x) { return std::ceil(x); }, "Smallest int >= x."));
  m->AddFunction(Rounding(
      "trunc", [](double x) { return std::trunc(x); }, "x without its fraction."));
  m->AddFunction({.name = "log",
                  .params = {{"x"}, {"base", Value()}},
                  .doc = "Logarithm (natural by default).",
                  .callback = Log,
                  .positional_only = 2,
                  .traced = false});
  m->AddFunction({.name = "atan2",
                  .params = {{"y"}, {"x"}},
                  .doc = "Arc tangent of y/x, in radians, in the right quadrant.",
                  .callback =
                      [](const Args& a) {
                        return Value::Float(std::atan2(RealArgument(a[0]), RealArgument(a[1])));
                      },
                  .positional_only = 2,
                  .traced = false});
  m->AddFunction({.name = "pow",
                  .params = {{"x"}, {"y"}},
                  .doc = "x ** y as floats.",
                  .callback =
                      [](const Args& a) {
                        double x = RealArgument(a[0]), y = RealArgument(a[1]);
                        return CheckedResult(x * y, std::pow(x, y));
                      },
                  .positional_only = 2,
                  .traced = false});
  m->AddFunction({.name = "fmod",
                  .params = {{"x"}, {"y"}},
                  .doc = "C's fmod.",
                  .callback =
                      [](const Args& a) {
                        double x = RealArgument(a[0]), y = RealArgument(a[1]);
                        if (y == 0) throw DomainError();
                        return Value::Float(std::fmod(x, y));
                      },
                  .positional_only = 2,
                  .traced = false});
  m->AddFunction({.name = "copysign",
                  .params = {{"x"}, {"y"}},
                  .doc = "x with the sign of y.",
                  .callback =
                      [](const Args& a) {
                        return Value::Float(std::copysign(RealArgument(a[0]), RealArgument(a[1])));
                      },
                  .positional_only = 2,
                  .traced = false});
  m->AddFunction({.name = "hypot",
                  .doc = "Euclidean norm of the coordinates.",
                  .callback =
                      [](const Args& a) {
                        double sum = 0;
                        for (const Value& v : a.rest()) sum += RealArgument(v) * RealArgument(v);
                        return Value::Float(std::sqrt(sum));
                      },
                  .var_positional = "coordinates",
                  .traced = false});
  m->AddFunction({.name = "isclose",
                  .params = {{"a"},
                             {"b"},
                             {"rel_tol", Value::Float(1e-9), true},
                             {"abs_tol", Value::Float(0), true}},
                  .doc = "Whether a and b are close.",
                  .callback = IsClose,
                  .positional_only = 2,
                  .traced = false});
  struct Test {
    const char* name;
    bool (*test)(double);
  };
  for (Test t : {Test{"isnan", [](double x) { return std::isnan(x); }},
                 Test{"isinf", [](double x) { return std::isinf(x); }},
                 Test{"isfinite", [](double x) { return std::isfinite(x); }}}) {
    auto test = t.test;
    m->AddFunction(
        {.name = t.name,
         .params = {{"x"}},
         .doc = std::string("Whether x is ") + (t.name + 2) + ".",
         .callback = [test](const Args& a) { return Value::Bool(test(RealArgument(a[0]))); },
         .positional_only = 1,
         .traced = false});
  }
  return m;
}

std::shared_ptr<Module> MakeTime() {
  auto m =
      std::make_shared<Module>("time", "Only sleep(), which returns at once: runs never wait.");
  m->AddFunction({.name = "sleep",
                  .params = {{"secs"}},
                  .doc = "Accepted and ignored: programs never wait.",
                  .callback =
                      [](const Args& a) {
                        if (RealArgument(a[0]) < 0)
                          throw ScriptError("ValueError", "sleep length must be non-negative");
                        return Value();
                      },
                  .positional_only = 1,
                  .traced = false});
  return m;
}

// List, Dict, Optional[...] and friends: names annotations may use, never evaluated
class TypingForm : public HostObject {
 public:
  explicit TypingForm(std::string name) : name_(std::move(name)) {}
  std::string TypeName() const override { return "typing." + name_; }
  std::string Repr() const override { return "typing." + name_; }
  std::optional<Value> GetItem(const Value&) const override {
    return Value::Object(std::make_shared<TypingForm>(name_));
  }

 private:
  std::string name_;
};

std::shared_ptr<Module> MakeTyping() {
  auto m = std::make_shared<Module>("typing", "Type names for annotations.");
  for (const char* name :
       {"Any", "List", "Dict", "Tuple", "Optional", "Union", "Callable", "Sequence", "Iterable",
        "Mapping", "Set", "Type", "NamedTuple", "TypedDict"}) {
    m->Set(name, Value::Object(std::make_shared<TypingForm>(name)));
  }
  return m;
}

std::shared_ptr<Module> MakeFuture() {
  auto m = std::make_shared<Module>("__future__", "Accepted and ignored.");
  for (const char* name : {"annotations", "division", "print_function", "absolute_import"}) {
    m->Set(name, Value::Bool(true));
  }
  return m;
}

}  // namespace

double RealArgument(const Value& v) {
  if (!v.is_number()) throw ScriptError("TypeError", "must be real number, not " + TypeName(v));
  return v.AsFloat();
}

const std::vector<std::shared_ptr<Module>>& DefaultModules() {
  static const std::vector<std::shared_ptr<Module>> modules = [] {
    ActiveRuntime no_run(nullptr);  // shared by every run, so owned by none
    return std::vector<std::shared_ptr<Module>>{MakeMath(), MakeNumpyModule(), MakeTime(),
                                                MakeTyping(), MakeFuture()};
  }();
  return modules;
}

}  // namespace i2a::script::internal
