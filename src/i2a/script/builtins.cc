#include "i2a/script/builtins.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "i2a/script/format.h"
#include "i2a/script/host.h"
#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"

namespace i2a::script::internal {
namespace {

ScriptError TypeError(const std::string& message) { return ScriptError("TypeError", message); }
ScriptError ValueError(const std::string& message) { return ScriptError("ValueError", message); }

std::string Quoted(const Value& v) { return "'" + TypeName(v) + "'"; }

const std::unordered_map<std::string, std::string>& ExceptionParents() {
  static const std::unordered_map<std::string, std::string> parents = {
      {"Exception", "BaseException"},
      {"ArithmeticError", "Exception"},
      {"OverflowError", "ArithmeticError"},
      {"ZeroDivisionError", "ArithmeticError"},
      {"AssertionError", "Exception"},
      {"AttributeError", "Exception"},
      {"ImportError", "Exception"},
      {"ModuleNotFoundError", "ImportError"},
      {"LookupError", "Exception"},
      {"IndexError", "LookupError"},
      {"KeyError", "LookupError"},
      {"NameError", "Exception"},
      {"UnboundLocalError", "NameError"},
      {"RuntimeError", "Exception"},
      {"NotImplementedError", "RuntimeError"},
      {"RecursionError", "RuntimeError"},
      {"StopIteration", "Exception"},
      {"TypeError", "Exception"},
      {"ValueError", "Exception"},
  };
  return parents;
}

struct Table {
  std::unordered_map<std::string, Value> names;
  // built-in types usable with isinstance(), by their constructor function
  std::unordered_map<const HostFunction*, std::function<bool(const Value&)>> types;
  std::unordered_map<const HostFunction*, std::string> exception_classes;
};

// ---- conversions

int64_t ParseIntText(const std::string& original, int64_t base) {
  auto invalid = [&] {
    return ValueError("invalid literal for int() with base " + std::to_string(base) + ": " +
                      StrRepr(original));
  };
  std::string_view s = original;
  auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  auto has_prefix = [&](char p) {
    return s.size() >= 2 && s[0] == '0' && std::tolower(static_cast<unsigned char>(s[1])) == p;
  };
  int radix = static_cast<int>(base);
  if (base == 0) {
    radix = has_prefix('x') ? 16 : has_prefix('o') ? 8 : has_prefix('b') ? 2 : 10;
    if (radix == 10 && s.size() > 1 && s[0] == '0' &&
        s.find_first_not_of("0_") != std::string_view::npos) {
      throw invalid();
    }
  }
  if ((radix == 16 && has_prefix('x')) || (radix == 8 && has_prefix('o')) ||
      (radix == 2 && has_prefix('b'))) {
    s.remove_prefix(2);
    if (!s.empty() && s[0] == '_') s.remove_prefix(1);
  }
  std::string digits;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '_') {
      if (i == 0 || i + 1 == s.size() || s[i + 1] == '_') throw invalid();
      continue;
    }
    digits += s[i];
  }
  if (digits.empty()) throw invalid();
  uint64_t magnitude = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude, radix);
  if (ec == std::errc::result_out_of_range) {
    throw ScriptError("OverflowError", "int too large (ints are 64-bit)");
  }
  if (ec != std::errc() || ptr != digits.data() + digits.size()) throw invalid();
  uint64_t limit = negative ? uint64_t{1} << 63 : (uint64_t{1} << 63) - 1;
  if (magnitude > limit) throw ScriptError("OverflowError", "int too large (ints are 64-bit)");
  return negative ? static_cast<int64_t>(0 - magnitude) : static_cast<int64_t>(magnitude);
}

double ParseFloatText(const std::string& original) {
  auto invalid = [&] {
    return ValueError("could not convert string to float: " + StrRepr(original));
  };
  std::string_view s = original;
  auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  std::string clean;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '_') {
      bool between_digits = i > 0 && i + 1 < s.size() &&
                            std::isdigit(static_cast<unsigned char>(s[i - 1])) &&
                            std::isdigit(static_cast<unsigned char>(s[i + 1]));
      if (!between_digits) throw invalid();
      continue;
    }
    clean += s[i];
  }
  if (clean.empty() || clean[0] == '+' || clean[0] == '-') throw invalid();
  double d = 0;
  auto [ptr, ec] = std::from_chars(clean.data(), clean.data() + clean.size(), d);
  if (ptr != clean.data() + clean.size()) throw invalid();
  if (ec == std::errc::result_out_of_range) {
    d = clean.find_first_of("eE") != std::string::npos && clean.find("e-") == std::string::npos &&
                clean.find("E-") == std::string::npos
            ? HUGE_VAL
            : 0.0;
  } else if (ec != std::errc()) {
    throw invalid();
  }
  return negative ? -d : d;
}

Value IntOf(const Args& a) {
  const Value& x = a[0];
  const Value& base = a[1];
  if (!base.is_none()) {
    if (!base.is_integer())
      throw TypeError("'" + TypeName(base) + "' object cannot be interpreted as an integer");
    if (!x.is_str()) throw TypeError("int() can't convert non-string with explicit base");
    int64_t b = base.AsInt();
    if (b != 0 && (b < 2 || b > 36)) throw ValueError("int() base must be >= 2 and <= 36, or 0");
    return Value::Int(ParseIntText(x.AsStr(), b));
  }
  if (x.is_integer()) return Value::Int(x.AsInt());
  if (x.is_float()) return Value::Int(FloatToInt(x.AsFloat()));
  if (x.is_str()) return Value::Int(ParseIntText(x.AsStr(), 10));
  throw TypeError("int() argument must be a string, a bytes-like object or a real number, not " +
                  Quoted(x));
}

Value FloatOf(const Args& a) {
  const Value& x = a[0];
  if (x.is_number()) return Value::Float(x.AsFloat());
  if (x.is_str()) return Value::Float(ParseFloatText(x.AsStr()));
  throw TypeError("float() argument must be a string or a real number, not " + Quoted(x));
}

// the optional single argument of list(), tuple() and dict()
const Value* OptionalArgument(const Args& a) {
  if (a.rest().size() > 1) {
    throw TypeError(a.function().name + " expected at most 1 argument, got " +
                    std::to_string(a.rest().size()));
  }
  return a.rest().empty() ? nullptr : &a.rest()[0];
}

Value DictOf(const Args& a) {
  Value d = Value::NewDict();
  if (const Value* source = OptionalArgument(a)) UpdateDict(d.AsDict(), *source);
  for (const auto& [k, v] : a.keywords()) d.AsDict().Set(Value::Str(k), v);
  return d;
}

// ---- numbers

Value Abs(const Args& a) {
  const Value& x = a[0];
  if (x.is_integer()) {
    if (x.AsInt() == std::numeric_limits<int64_t>::min()) {
      throw ScriptError("OverflowError", "integer result too large (ints are 64-bit)");
    }
    return Value::Int(std::abs(x.AsInt()));
  }
  if (x.is_float()) return Value::Float(std::fabs(x.AsFloat()));
  throw TypeError("bad operand type for abs(): " + Quoted(x));
}

// round(x, n) for an int and n < 0: to a multiple of 10**-n, ties to even
int64_t RoundInt(int64_t x, int64_t ndigits) {
  if (ndigits >= 0) return x;
  if (ndigits < -18) {
    // to a multiple of 10**19: 0, or +-10**19, past 64 bits, for |x| above half of it
    __int128 magnitude = x < 0 ? -static_cast<__int128>(x) : x;
    if (ndigits == -19 && magnitude > static_cast<__int128>(5'000'000'000'000'000'000ull)) {
      throw ScriptError("OverflowError", "integer result too large (ints are 64-bit)");
    }
    return 0;
  }
  int64_t p = 1;
  for (int64_t i = 0; i < -ndigits; ++i) p *= 10;
  int64_t q = x / p;
  int64_t r = x % p;
  if (r < 0) {
    r += p;
    --q;
  }
  if (2 * static_cast<__int128>(r) > p || (2 * static_cast<__int128>(r) == p && (q & 1))) ++q;
  return CheckedMul(q, p);
}

double RoundFloat(double x, int64_t ndigits) {
  if (!std::isfinite(x) || ndigits > 400) return x;
  if (ndigits >= 0) {
    // printf rounds the exact binary value, ties to even: the same as CPython's round
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(ndigits), x);
    return std::strtod(buf, nullptr);
  }
  if (ndigits < -308) return std::copysign(0.0, x);
  double p = std::pow(10.0, static_cast<double>(-ndigits));
  return std::nearbyint(x / p) * p;
}

Value Round(const Args& a) {
  const Value& x = a[0];
  const Value& n = a[1];
  if (!x.is_number()) throw TypeError("type " + TypeName(x) + " doesn't define __round__ method");
  if (!n.is_none() && !n.is_integer()) {
    throw TypeError("'" + TypeName(n) + "' object cannot be interpreted as an integer");
  }
  if (x.is_integer()) return Value::Int(n.is_none() ? x.AsInt() : RoundInt(x.AsInt(), n.AsInt()));
  if (x.is_float()) {
    if (n.is_none()) return Value::Int(FloatToInt(std::nearbyint(x.AsFloat())));
    return Value::Float(RoundFloat(x.AsFloat(), n.AsInt()));
  }
  return Value();
}

Value Sum(const Args& a) {
  Value total = a[1];
  if (total.is_str()) throw TypeError("sum() can't sum strings [use ''.join(seq) instead]");
  Iterator it(a[0]);
  while (std::optional<Value> x = it.Next()) total = BinaryOperation(BinaryOp::kAdd, total, *x);
  return total;
}

Value DivMod(const Args& a) {
  if (!a[0].is_number() || !a[1].is_number()) {
    throw TypeError("unsupported operand type(s) for divmod(): " + Quoted(a[0]) + " and " +
                    Quoted(a[1]));
  }
  return Value::NewTuple({BinaryOperation(BinaryOp::kFloorDiv, a[0], a[1]),
                          BinaryOperation(BinaryOp::kMod, a[0], a[1])});
}

Value Pow(const Args& a) {
  if (a[2].is_none()) return BinaryOperation(BinaryOp::kPow, a[0], a[1]);
  if (!a[0].is_integer() || !a[1].is_integer() || !a[2].is_integer()) {
    throw TypeError("pow() 3rd argument not allowed unless all arguments are integers");
  }
  int64_t mod = a[2].AsInt();
  if (mod == 0) throw ValueError("pow() 3rd argument cannot be 0");
  if (a[1].AsInt() < 0) {
    throw ValueError("pow() with a negative exponent and a modulus is not supported");
  }
  // in 128 bits: products of two residues, and INT64_MIN % -1, stay defined
  __int128 m = mod;
  __int128 result = 1 % m;
  __int128 base = a[0].AsInt() % m;
  for (int64_t e = a[1].AsInt(); e > 0; e >>= 1) {
    if (e & 1) result = result * base % m;
    base = base * base % m;
  }
  if (result != 0 && ((result < 0) != (m < 0))) result += m;
  int64_t r = static_cast<int64_t>(result);
  return Value::Int(r);
}

// hex(), oct(), bin(): "-0xff", with the magnitude of INT64_MIN too
Value IntInBase(const Args& a, int radix, const char* prefix) {
  if (!a[0].is_integer()) {
    throw TypeError(Quoted(a[0]) + " object cannot be interpreted as an integer");
  }
  int64_t i = a[0].AsInt();
  uint64_t magnitude = i < 0 ? 0 - static_cast<uint64_t>(i) : static_cast<uint64_t>(i);
  char digits[72];
  auto end = std::to_chars(digits, digits + sizeof digits, magnitude, radix).ptr;
  return Value::Str((i < 0 ? "-" : "") + std::string(prefix) + std::string(digits, end));
}

// ---- sequences

Value Len(const Args& a) { return Value::Int(Length(a[0])); }

Value SetOf(const Args& a) {
  Value s = Value::NewSet();
  if (const Value* source = OptionalArgument(a)) s.AsSet().Update(*source);
  return s;
}

Value RangeOf(const Args& a) {
  const std::vector<Value>& r = a.rest();
  if (r.empty()) throw TypeError("range expected at least 1 argument, got 0");
  if (r.size() > 3)
    throw TypeError("range expected at most 3 arguments, got " + std::to_string(r.size()));
  for (const Value& v : r) {
    if (!v.is_integer()) throw TypeError(Quoted(v) + " object cannot be interpreted as an integer");
  }
  int64_t start = r.size() == 1 ? 0 : r[0].AsInt();
  int64_t stop = r.size() == 1 ? r[0].AsInt() : r[1].AsInt();
  int64_t step = r.size() == 3 ? r[2].AsInt() : 1;
  if (step == 0) throw ValueError("range() arg 3 must not be zero");
  return Value::Object(std::make_shared<Range>(start, stop, step));
}

Value Enumerate(const Args& a) {
  if (!a[1].is_integer())
    throw TypeError(Quoted(a[1]) + " object cannot be interpreted as an integer");
  int64_t i = a[1].AsInt();
  std::vector<Value> out;
  Iterator it(a[0]);
  if (std::optional<size_t> n = it.SizeHint()) CheckContainerSize("list", *n);
  while (std::optional<Value> x = it.Next()) {
    CheckContainerSize("list", out.size() + 1);
    out.push_back(Value::NewTuple({Value::Int(i), std::move(*x)}));
    i = CheckedAdd(i, 1);
  }
  return Value::NewList(std::move(out));
}

Value Zip(const Args& a) {
  std::vector<std::vector<Value>> columns;
  size_t shortest = std::numeric_limits<size_t>::max();
  for (const Value& v : a.rest()) {
    columns.push_back(Collect(v));
    shortest = std::min(shortest, columns.back().size());
  }
  if (columns.empty()) return Value::NewList();
  if (Truthy(a[0])) {
    for (size_t c = 1; c < columns.size(); ++c) {
      if (columns[c].size() != columns[0].size()) {
        throw ValueError("zip() argument " + std::to_string(c + 1) + " is " +
                         (columns[c].size() < columns[0].size() ? "shorter" : "longer") +
                         " than argument 1");
      }
    }
  }
  std::vector<Value> rows;
  rows.reserve(shortest);
  for (size_t i = 0; i < shortest; ++i) {
    std::vector<Value> row;
    for (const std::vector<Value>& column : columns) row.push_back(column[i]);
    rows.push_back(Value::NewTuple(std::move(row)));
  }
  return Value::NewList(std::move(rows));
}

// min() and max(): one iterable or several arguments, with key= and default=
Value Extreme(const Args& a, bool want_max) {
  const char* name = want_max ? "max" : "min";
  Value key;
  std::optional<Value> fallback;
  for (const auto& [k, v] : a.keywords()) {
    if (k == "key") {
      key = v;
    } else if (k == "default") {
      fallback = v;
    } else {
      throw TypeError(std::string(name) + "() got an unexpected keyword argument '" + k + "'");
    }
  }
  const std::vector<Value>& args = a.rest();
  if (args.empty()) throw TypeError(std::string(name) + " expected at least 1 argument, got 0");
  if (args.size() > 1 && fallback) {
    throw TypeError(std::string("Cannot specify a default for ") + name +
                    "() with multiple positional arguments");
  }
  std::vector<Value> items = args.size() == 1 ? Collect(args[0]) : args;
  if (items.empty()) {
    if (fallback) return *fallback;
    throw ValueError(std::string(name) + "() arg is an empty sequence");
  }
  size_t best = 0;
  Value best_key = key.is_none() ? items[0] : a.Call(key, {items[0]});
  for (size_t i = 1; i < items.size(); ++i) {
    Value k = key.is_none() ? items[i] : a.Call(key, {items[i]});
    // the first of equal items wins; CPython asks item > best for max, item < best for min
    if (want_max ? Compare(CompareOp::kGt, k, best_key) : Less(k, best_key)) {
      best = i;
      best_key = std::move(k);
    }
  }
  return items[best];
}

}  // namespace

void SortItems(std::vector<Value>& items, const Value& key, bool reverse, const Args& a) {
  std::vector<Value> keys;
  if (!key.is_none()) {
    keys.reserve(items.size());
    for (const Value& item : items) keys.push_back(a.Call(key, {item}));
  }
  const std::vector<Value>& by = key.is_none() ? items : keys;
  std::vector<Value> order;
  order.reserve(items.size());
  for (size_t i = 0; i < items.size(); ++i) order.push_back(Value::Int(static_cast<int64_t>(i)));
  SortValues(order, [&](const Value& x, const Value& y) {
    const Value& kx = by[x.AsInt()];
    const Value& ky = by[y.AsInt()];
    return reverse ? Less(ky, kx) : Less(kx, ky);
  });
  std::vector<Value> sorted;
  sorted.reserve(items.size());
  for (const Value& i : order) sorted.push_back(items[i.AsInt()]);
  items = std::move(sorted);
}

namespace {

Value Sorted(const Args& a) {
  std::vector<Value> items = Collect(a[0]);
  SortItems(items, a[1], Truthy(a[2]), a);
  return Value::NewList(std::move(items));
}

Value Reversed(const Args& a) {
  const Value& v = a[0];
  if (!v.is_list() && !v.is_tuple() && !v.is_str() && !v.is_dict() && !v.ObjectAs<Range>()) {
    throw TypeError(Quoted(v) + " object is not reversible");
  }
  std::vector<Value> items = Collect(v);
  std::reverse(items.begin(), items.end());
  return Value::NewList(std::move(items));
}

Value Map(const Args& a) {
  std::vector<std::vector<Value>> columns{Collect(a[1])};
  for (const Value& v : a.rest()) columns.push_back(Collect(v));
  size_t shortest = columns[0].size();
  for (const auto& c : columns) shortest = std::min(shortest, c.size());
  std::vector<Value> out;
  out.reserve(shortest);
  for (size_t i = 0; i < shortest; ++i) {
    std::vector<Value> call_args;
    for (const auto& c : columns) call_args.push_back(c[i]);
    out.push_back(a.Call(a[0], std::move(call_args)));
  }
  return Value::NewList(std::move(out));
}

Value Filter(const Args& a) {
  std::vector<Value> out;
  Iterator it(a[1]);
  while (std::optional<Value> x = it.Next()) {
    bool keep = a[0].is_none() ? Truthy(*x) : Truthy(a.Call(a[0], {*x}));
    if (keep) out.push_back(std::move(*x));
  }
  return Value::NewList(std::move(out));
}

Value AnyAll(const Args& a, bool want_all) {
  Iterator it(a[0]);
  while (std::optional<Value> x = it.Next()) {
    if (Truthy(*x) != want_all) return Value::Bool(!want_all);
  }
  return Value::Bool(want_all);
}

// ---- text

Value Print(const Args& a) {
  auto text_of = [&](const char* name, const char* fallback) {
    const Value& v = a.Get(name);
    if (v.is_none()) return std::string(fallback);
    if (!v.is_str())
      throw TypeError(std::string(name) + " must be None or a string, not " + TypeName(v));
    return v.AsStr();
  };
  std::string sep = text_of("sep", " ");
  std::string text;
  for (size_t i = 0; i < a.rest().size(); ++i) {
    if (i > 0) text += sep;
    text += ToString(a.rest()[i]);
    CheckStringSize(text.size());
  }
  text += text_of("end", "\n");
  if (Runtime* runtime = Runtime::Current()) runtime->Print(text);
  return Value();
}

Value Chr(const Args& a) {
  if (!a[0].is_integer())
    throw TypeError(Quoted(a[0]) + " object cannot be interpreted as an integer");
  int64_t i = a[0].AsInt();
  if (i < 0 || i > 0x10FFFF) throw ValueError("chr() arg not in range(0x110000)");
  std::string s;
  utf8::Append(s, static_cast<uint32_t>(i));
  return Value::Str(std::move(s));
}

Value Ord(const Args& a) {
  if (!a[0].is_str())
    throw TypeError("ord() expected string of length 1, but " + TypeName(a[0]) + " found");
  const StrObject& s = a[0].AsStrObject();
  if (s.length() != 1) {
    throw TypeError("ord() expected a character, but string of length " +
                    std::to_string(s.length()) + " found");
  }
  size_t pos = 0;
  return Value::Int(utf8::Decode(s.text(), pos));
}

Value Format(const Args& a) {
  if (!a[1].is_str()) throw TypeError("format() argument 2 must be str, not " + TypeName(a[1]));
  return Value::Str(FormatValue(a[0], a[1].AsStr()));
}

// ---- types

const Table& Builtins();

bool IsInstanceOfClass(const Value& v, const Value& cls) {
  if (cls.kind() == Value::Kind::kHostFunction) {
    const HostFunction* f = &cls.AsHost();
    auto type = Builtins().types.find(f);
    if (type != Builtins().types.end()) return type->second(v);
    auto exception = Builtins().exception_classes.find(f);
    if (exception != Builtins().exception_classes.end()) {
      auto object = v.ObjectAs<ExceptionObject>();
      return object && ExceptionIsA(object->type(), exception->second);
    }
    // a host function named like a host type stands for it (np.ndarray)
    return v.is_object() && v.AsObject()->TypeName() == f->name;
  }
  throw TypeError("isinstance() arg 2 must be a type, a tuple of types, or a union");
}

Value IsInstance(const Args& a) {
  if (a[1].is_tuple()) {
    for (const Value& cls : a[1].items()) {
      if (IsInstanceOfClass(a[0], cls)) return Value::Bool(true);
    }
    return Value::Bool(false);
  }
  return Value::Bool(IsInstanceOfClass(a[0], a[1]));
}

// what type() gives for values of types that are not built-in classes here (NoneType, function,
// host types): a name to print and compare
class TypeTag : public HostObject {
 public:
  explicit TypeTag(std::string name) : name_(std::move(name)) {}
  std::string TypeName() const override { return "type"; }
  std::string Repr() const override { return "<class '" + name_ + "'>"; }
  const std::string& name() const { return name_; }
  bool Equals(const HostObject& other) const override {
    const auto* tag = dynamic_cast<const TypeTag*>(&other);
    return tag && tag->name_ == name_;
  }

 private:
  std::string name_;
};

// type(x): the built-in class for built-in types, so that `type(x) == list` works
Value TypeOf(const Args& a) {
  for (const char* name : {"bool", "int", "float", "str", "list", "tuple", "dict", "set"}) {
    const Value* cls = FindBuiltin(name);
    if (IsInstanceOfClass(a[0], *cls)) return *cls;
  }
  if (auto e = a[0].ObjectAs<ExceptionObject>()) {
    if (const Value* cls = FindBuiltin(e->type())) return *cls;
  }
  return Value::Object(std::make_shared<TypeTag>(TypeName(a[0])));
}

class Builder {
 public:
  Builder() : no_run_(nullptr) {}

  std::shared_ptr<const HostFunction> Add(HostFunction f) {
    f.traced = false;
    auto p = std::make_shared<const HostFunction>(std::move(f));
    table_.names[p->name] = Value::Host(p);
    return p;
  }
  void AddType(HostFunction f, std::function<bool(const Value&)> is_instance) {
    auto p = Add(std::move(f));
    table_.types[p.get()] = std::move(is_instance);
  }
  void AddException(const std::string& name) {
    auto p = Add({.name = name,
                  .doc = "The built-in exception " + name + ".",
                  .callback = [name](const Args& a) { return NewException(name, a.rest()); },
                  .var_positional = "args"});
    table_.exception_classes[p.get()] = name;
  }
  void Set(const std::string& name, Value v) { table_.names[name] = std::move(v); }
  Table Finish() { return std::move(table_); }

 private:
  static Value NewException(const std::string& type, const std::vector<Value>& args) {
    std::string message;
    std::string args_repr;
    for (size_t i = 0; i < args.size(); ++i) args_repr += (i > 0 ? ", " : "") + Repr(args[i]);
    if (args.size() == 1) {
      message = type == "KeyError" ? Repr(args[0]) : ToString(args[0]);
    } else if (args.size() > 1) {
      message = "(" + args_repr + ")";
    }
    return Value::Object(std::make_shared<ExceptionObject>(type, message, args_repr));
  }

  ActiveRuntime no_run_;  // built-ins are shared by every run, so none may own them
  Table table_;
};

Table MakeTable() {
  Builder b;
  b.Add({.name = "print",
         .params = {{"sep", Value::Str(" "), true},
                    {"end", Value::Str("\n"), true},
                    {"flush", Value::Bool(false), true}},
         .doc = "Writes the values, separated by sep and followed by end, to the run's output.",
         .callback = Print,
         .var_positional = "args"});
  b.Add({.name = "len",
         .params = {{"obj"}},
         .doc = "The number of items.",
         .callback = Len,
         .positional_only = 1});
  b.Add({.name = "range",
         .doc = "range(stop) or range(start, stop[, step]).",
         .callback = RangeOf,
         .var_positional = "args"});
  b.Add({.name = "enumerate",
         .params = {{"iterable"}, {"start", Value::Int(0)}},
         .doc = "A list of (index, item) pairs.",
         .callback = Enumerate});
  b.Add({.name = "zip",
         .params = {{"strict", Value::Bool(false), true}},
         .doc = "A list of tuples, one item from each iterable.",
         .callback = Zip,
         .var_positional = "iterables"});
  b.Add({.name = "min",
         .doc = "The smallest item.",
         .callback = [](const Args& a) { return Extreme(a, false); },
         .var_positional = "args",
         .var_keyword = "kwargs"});
  b.Add({.name = "max",
         .doc = "The largest item.",
         .callback = [](const Args& a) { return Extreme(a, true); },
         .var_positional = "args",
         .var_keyword = "kwargs"});
  b.Add({.name = "abs",
         .params = {{"x"}},
         .doc = "Absolute value.",
         .callback = Abs,
         .positional_only = 1});
  b.Add({.name = "round",
         .params = {{"number"}, {"ndigits", Value()}},
         .doc = "Rounds half to even, to ndigits decimals.",
         .callback = Round});
  b.Add({.name = "sum",
         .params = {{"iterable"}, {"start", Value::Int(0)}},
         .doc = "The sum of the items.",
         .callback = Sum,
         .positional_only = 1});
  b.Add({.name = "sorted",
         .params = {{"iterable"}, {"key", Value(), true}, {"reverse", Value::Bool(false), true}},
         .doc = "A new sorted list.",
         .callback = Sorted,
         .positional_only = 1});
  b.Add({.name = "reversed",
         .params = {{"sequence"}},
         .doc = "The items in reverse order, as a list.",
         .callback = Reversed,
         .positional_only = 1});
  b.Add({.name = "map",
         .params = {{"function"}, {"iterable"}},
         .doc = "A list of function(item) for each item.",
         .callback = Map,
         .positional_only = 2,
         .var_positional = "iterables"});
  b.Add({.name = "filter",
         .params = {{"function"}, {"iterable"}},
         .doc = "A list of the items for which function(item) is true.",
         .callback = Filter,
         .positional_only = 2});
  b.Add({.name = "any",
         .params = {{"iterable"}},
         .doc = "Whether any item is true.",
         .callback = [](const Args& a) { return AnyAll(a, false); },
         .positional_only = 1});
  b.Add({.name = "all",
         .params = {{"iterable"}},
         .doc = "Whether every item is true.",
         .callback = [](const Args& a) { return AnyAll(a, true); },
         .positional_only = 1});
  b.Add({.name = "hash",
         .params = {{"obj"}},
         .doc = "The hash of a hashable value.",
         .callback = [](const Args& a) { return Value::Int(PyHash(a[0])); },
         .positional_only = 1});
  b.Add({.name = "repr",
         .params = {{"obj"}},
         .doc = "The printable representation.",
         .callback = [](const Args& a) { return Value::Str(Repr(a[0])); },
         .positional_only = 1});
  b.Add({.name = "divmod",
         .params = {{"x"}, {"y"}},
         .doc = "(x // y, x % y).",
         .callback = DivMod,
         .positional_only = 2});
  b.Add({.name = "pow",
         .params = {{"base"}, {"exp"}, {"mod", Value()}},
         .doc = "base ** exp, modulo mod if given.",
         .callback = Pow});
  b.Add({.name = "chr",
         .params = {{"i"}},
         .doc = "The character of a code point.",
         .callback = Chr,
         .positional_only = 1});
  b.Add({.name = "ord",
         .params = {{"c"}},
         .doc = "The code point of a character.",
         .callback = Ord,
         .positional_only = 1});
  struct Base {
    const char* name;
    int radix;
    const char* prefix;
  };
  for (Base base : {Base{"hex", 16, "0x"}, Base{"oct", 8, "0o"}, Base{"bin", 2, "0b"}}) {
    b.Add({.name = base.name,
           .params = {{"number"}},
           .doc = std::string("The integer in base ") + std::to_string(base.radix) + ", prefixed " +
                  base.prefix + ".",
           .callback = [base](const Args& a) { return IntInBase(a, base.radix, base.prefix); },
           .positional_only = 1});
  }
  b.Add({.name = "format",
         .params = {{"value"}, {"format_spec", Value::Str("")}},
         .doc = "format(value, spec) as in f-strings.",
         .callback = Format,
         .positional_only = 2});
  b.AddType({.name = "int",
             .params = {{"x", Value::Int(0)}, {"base", Value()}},
             .doc = "An integer from a number or a string.",
             .callback = IntOf,
             .positional_only = 1},
            [](const Value& v) { return v.is_integer(); });
  b.AddType({.name = "float",
             .params = {{"x", Value::Float(0)}},
             .doc = "A float.",
             .callback = FloatOf,
             .positional_only = 1},
            [](const Value& v) { return v.is_float(); });
  b.AddType({.name = "str",
             .params = {{"object", Value::Str("")}},
             .doc = "The text of a value.",
             .callback = [](const Args& a) { return Value::Str(ToString(a[0])); }},
            [](const Value& v) { return v.is_str(); });
  b.AddType({.name = "bool",
             .params = {{"x", Value::Bool(false)}},
             .doc = "Truth value.",
             .callback = [](const Args& a) { return Value::Bool(Truthy(a[0])); },
             .positional_only = 1},
            [](const Value& v) { return v.is_bool(); });
  b.AddType({.name = "list",
             .doc = "A new list of the items of an iterable.",
             .callback =
                 [](const Args& a) {
                   const Value* source = OptionalArgument(a);
                   return Value::NewList(source ? Collect(*source) : std::vector<Value>{});
                 },
             .var_positional = "args"},
            [](const Value& v) { return v.is_list(); });
  b.AddType({.name = "tuple",
             .doc = "A tuple of the items of an iterable.",
             .callback =
                 [](const Args& a) {
                   const Value* source = OptionalArgument(a);
                   if (source && source->is_tuple()) return *source;
                   return Value::NewTuple(source ? Collect(*source) : std::vector<Value>{});
                 },
             .var_positional = "args"},
            [](const Value& v) { return v.is_tuple(); });
  b.AddType({.name = "dict",
             .doc = "A new dict from a mapping or (key, value) pairs, and keywords.",
             .callback = DictOf,
             .var_positional = "args",
             .var_keyword = "kwargs"},
            [](const Value& v) { return v.is_dict(); });
  b.AddType({.name = "set",
             .doc = "A new set of the items of an iterable.",
             .callback = SetOf,
             .var_positional = "args"},
            [](const Value& v) { return v.is_set(); });
  b.Add({.name = "isinstance",
         .params = {{"obj"}, {"class_or_tuple"}},
         .doc = "Whether obj is of the type (or one of the types).",
         .callback = IsInstance,
         .positional_only = 2});
  b.Add({.name = "type",
         .params = {{"obj"}},
         .doc = "The type of a built-in value.",
         .callback = TypeOf,
         .positional_only = 1});
  b.AddException("BaseException");
  for (const auto& [name, parent] : ExceptionParents()) b.AddException(name);
  b.Set("__name__", Value::Str("__main__"));
  return b.Finish();
}

const Table& Builtins() {
  static const Table table = MakeTable();
  return table;
}

}  // namespace

const Value* FindBuiltin(const std::string& name) {
  auto it = Builtins().names.find(name);
  return it != Builtins().names.end() ? &it->second : nullptr;
}

ExceptionObject::ExceptionObject(std::string type, std::string message, std::string args_repr)
    : type_(std::move(type)), message_(std::move(message)), args_repr_(std::move(args_repr)) {}

Value MakeExceptionValue(const ScriptError& error) {
  // a KeyError's message is already the key's repr
  std::string args_repr = error.message().empty()      ? ""
                          : error.type() == "KeyError" ? error.message()
                                                       : StrRepr(error.message());
  return Value::Object(std::make_shared<ExceptionObject>(error.type(), error.message(), args_repr));
}

std::optional<std::string> BuiltinClassName(const HostFunction& f) {
  if (Builtins().types.count(&f)) return f.name;
  auto it = Builtins().exception_classes.find(&f);
  if (it != Builtins().exception_classes.end()) return it->second;
  return std::nullopt;
}

std::optional<std::string> ClassNameOf(const Value& v) {
  if (v.kind() == Value::Kind::kHostFunction) return BuiltinClassName(v.AsHost());
  if (auto tag = v.ObjectAs<TypeTag>()) return tag->name();
  return std::nullopt;
}

std::optional<std::string> ExceptionClassName(const Value& v) {
  if (v.kind() != Value::Kind::kHostFunction) return std::nullopt;
  auto it = Builtins().exception_classes.find(&v.AsHost());
  if (it == Builtins().exception_classes.end()) return std::nullopt;
  return it->second;
}

bool ExceptionIsA(const std::string& type, const std::string& base) {
  std::string t = type;
  while (true) {
    if (t == base) return true;
    if (t == "BaseException") return false;
    auto it = ExceptionParents().find(t);
    t = it != ExceptionParents().end() ? it->second : "Exception";
  }
}

}  // namespace i2a::script::internal
