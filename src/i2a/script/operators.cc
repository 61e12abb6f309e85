#include "i2a/script/operators.h"

#include <cmath>
#include <limits>

#include "i2a/script/format.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"

namespace i2a::script::internal {
namespace {

constexpr int64_t kIntMax = std::numeric_limits<int64_t>::max();
constexpr int64_t kIntMin = std::numeric_limits<int64_t>::min();

ScriptError TypeError(const std::string& message) { return ScriptError("TypeError", message); }
ScriptError ValueError(const std::string& message) { return ScriptError("ValueError", message); }

ScriptError IntOverflow() {
  return ScriptError("OverflowError", "integer result too large (ints are 64-bit)");
}

std::string Quoted(const Value& v) { return "'" + TypeName(v) + "'"; }

ScriptError Unsupported(BinaryOp op, const Value& a, const Value& b, bool augmented) {
  std::string symbol = BinaryOpSymbol(op);
  if (augmented) {
    symbol += "=";
  } else if (op == BinaryOp::kPow) {
    symbol += " or pow()";
  }
  return TypeError("unsupported operand type(s) for " + symbol + ": " + Quoted(a) + " and " +
                   Quoted(b));
}

int64_t CheckedSub(int64_t a, int64_t b) {
  int64_t r;
  if (__builtin_sub_overflow(a, b, &r)) throw IntOverflow();
  return r;
}

int64_t IntPow(int64_t base, int64_t exponent) {
  int64_t result = 1;
  while (exponent > 0) {
    if (exponent & 1) result = CheckedMul(result, base);
    exponent >>= 1;
    // squaring is only needed while bits remain, so no spurious overflow at the end
    if (exponent > 0) base = CheckedMul(base, base);
  }
  return result;
}

Value FloatPow(double a, double b) {
  if (a == 0 && b < 0) {
    throw ScriptError("ZeroDivisionError", "0.0 cannot be raised to a negative power");
  }
  if (a < 0 && b != std::floor(b) && std::isfinite(b)) {
    throw ScriptError("ValueError", "negative number cannot be raised to a fractional power");
  }
  double r = std::pow(a, b);
  if (std::isinf(r) && std::isfinite(a) && std::isfinite(b)) {
    throw ScriptError("OverflowError", "(34, 'Numerical result out of range')");
  }
  return Value::Float(r);
}

Value IntArithmetic(BinaryOp op, int64_t a, int64_t b) {
  switch (op) {
    case BinaryOp::kAdd:
      return Value::Int(CheckedAdd(a, b));
    case BinaryOp::kSub:
      return Value::Int(CheckedSub(a, b));
    case BinaryOp::kMul:
      return Value::Int(CheckedMul(a, b));
    case BinaryOp::kDiv:
      if (b == 0) throw ScriptError("ZeroDivisionError", "division by zero");
      return Value::Float(static_cast<double>(a) / static_cast<double>(b));
    case BinaryOp::kFloorDiv: {
      if (b == 0) throw ScriptError("ZeroDivisionError", "integer division or modulo by zero");
      if (a == kIntMin && b == -1) throw IntOverflow();
      int64_t q = a / b;
      if (a % b != 0 && ((a < 0) != (b < 0))) --q;
      return Value::Int(q);
    }
    case BinaryOp::kMod: {
      if (b == 0) throw ScriptError("ZeroDivisionError", "integer modulo by zero");
      if (b == -1) return Value::Int(0);
      int64_t r = a % b;
      if (r != 0 && ((r < 0) != (b < 0))) r += b;
      return Value::Int(r);
    }
    case BinaryOp::kPow:
      if (b < 0) return FloatPow(static_cast<double>(a), static_cast<double>(b));
      return Value::Int(IntPow(a, b));
    case BinaryOp::kLShift: {
      if (b < 0) throw ScriptError("ValueError", "negative shift count");
      if (a == 0) return Value::Int(0);
      if (b >= 63) throw IntOverflow();
      int64_t r = static_cast<int64_t>(static_cast<uint64_t>(a) << b);
      if ((r >> b) != a) throw IntOverflow();
      return Value::Int(r);
    }
    case BinaryOp::kRShift:
      if (b < 0) throw ScriptError("ValueError", "negative shift count");
      return Value::Int(b >= 64 ? (a < 0 ? -1 : 0) : a >> b);
    case BinaryOp::kBitAnd:
      return Value::Int(a & b);
    case BinaryOp::kBitOr:
      return Value::Int(a | b);
    case BinaryOp::kBitXor:
      return Value::Int(a ^ b);
  }
  return Value();
}

// CPython's float_divmod: floor division and modulo with the sign of the divisor
std::pair<double, double> FloatDivMod(double x, double y) {
  double mod = std::fmod(x, y);
  double div = (x - mod) / y;
  if (mod != 0) {
    if ((y < 0) != (mod < 0)) {
      mod += y;
      div -= 1.0;
    }
  } else {
    mod = std::copysign(0.0, y);
  }
  double floordiv;
  if (div != 0) {
    floordiv = std::floor(div);
    if (div - floordiv > 0.5) floordiv += 1.0;
  } else {
    floordiv = std::copysign(0.0, x / y);
  }
  return {floordiv, mod};
}

std::optional<Value> FloatArithmetic(BinaryOp op, double a, double b) {
  switch (op) {
    case BinaryOp::kAdd:
      return Value::Float(a + b);
    case BinaryOp::kSub:
      return Value::Float(a - b);
    case BinaryOp::kMul:
      return Value::Float(a * b);
    case BinaryOp::kDiv:
      if (b == 0) throw ScriptError("ZeroDivisionError", "float division by zero");
      return Value::Float(a / b);
    case BinaryOp::kFloorDiv:
      if (b == 0) throw ScriptError("ZeroDivisionError", "float floor division by zero");
      return Value::Float(FloatDivMod(a, b).first);
    case BinaryOp::kMod:
      if (b == 0) throw ScriptError("ZeroDivisionError", "float modulo");
      return Value::Float(FloatDivMod(a, b).second);
    case BinaryOp::kPow:
      return FloatPow(a, b);
    default:
      return std::nullopt;  // bit operations take ints only
  }
}

// n copies of a sequence's items, refused before allocating when too big
std::vector<Value> RepeatItems(const std::vector<Value>& items, int64_t n, const char* type) {
  if (n <= 0 || items.empty()) return {};
  uint64_t total = static_cast<uint64_t>(n) > std::numeric_limits<uint64_t>::max() / items.size()
                       ? std::numeric_limits<uint64_t>::max()
                       : static_cast<uint64_t>(n) * items.size();
  CheckContainerSize(type, total);
  std::vector<Value> out;
  out.reserve(total);
  for (int64_t i = 0; i < n; ++i) out.insert(out.end(), items.begin(), items.end());
  return out;
}

std::string RepeatString(const std::string& s, int64_t n) {
  if (n <= 0 || s.empty()) return "";
  uint64_t total = static_cast<uint64_t>(n) > std::numeric_limits<uint64_t>::max() / s.size()
                       ? std::numeric_limits<uint64_t>::max()
                       : static_cast<uint64_t>(n) * s.size();
  CheckStringSize(total);
  std::string out;
  out.reserve(total);
  for (int64_t i = 0; i < n; ++i) out += s;
  return out;
}

std::optional<Value> Repeat(const Value& seq, const Value& count) {
  if (!seq.is_str() && !seq.is_list() && !seq.is_tuple()) return std::nullopt;
  if (!count.is_integer()) {
    throw TypeError("can't multiply sequence by non-int of type " + Quoted(count));
  }
  int64_t n = count.AsInt();
  if (seq.is_str()) return Value::Str(RepeatString(seq.AsStr(), n));
  if (seq.is_list()) return Value::NewList(RepeatItems(seq.items(), n, "list"));
  return Value::NewTuple(RepeatItems(seq.items(), n, "tuple"));
}

std::vector<Value> Concatenate(const std::vector<Value>& a, const std::vector<Value>& b,
                               const char* type) {
  CheckContainerSize(type, a.size() + b.size());
  std::vector<Value> out;
  out.reserve(a.size() + b.size());
  out.insert(out.end(), a.begin(), a.end());
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

std::optional<Value> SequenceAdd(const Value& a, const Value& b) {
  if (a.is_str()) {
    if (!b.is_str()) {
      throw TypeError("can only concatenate str (not \"" + TypeName(b) + "\") to str");
    }
    CheckStringSize(a.AsStr().size() + b.AsStr().size());
    return Value::Str(a.AsStr() + b.AsStr());
  }
  if (a.is_list() || a.is_tuple()) {
    if (a.kind() != b.kind()) {
      throw TypeError("can only concatenate " + TypeName(a) + " (not \"" + TypeName(b) + "\") to " +
                      TypeName(a));
    }
    if (a.is_list()) return Value::NewList(Concatenate(a.items(), b.items(), "list"));
    return Value::NewTuple(Concatenate(a.items(), b.items(), "tuple"));
  }
  return std::nullopt;
}

std::optional<Value> ObjectArithmetic(BinaryOp op, const Value& a, const Value& b) {
  if (a.is_object()) {
    if (std::optional<Value> r = a.AsObject()->Arithmetic(op, b, false)) return r;
  }
  if (b.is_object()) {
    if (std::optional<Value> r = b.AsObject()->Arithmetic(op, a, true)) return r;
  }
  return std::nullopt;
}

// a | b, a & b, a - b, a ^ b of two sets
Value SetOperation(BinaryOp op, const Value& a, const Value& b) {
  switch (op) {
    case BinaryOp::kBitOr:
      return SetUnion(a, b);
    case BinaryOp::kBitAnd:
      return SetIntersection(a, b);
    case BinaryOp::kSub:
      return SetDifference(a, b);
    default:
      return SetSymmetricDifference(a, b);
  }
}

// a |= b, a &= b, a -= b, a ^= b of two sets: `a` changes in place
void SetInPlace(BinaryOp op, const Value& a, const Value& b) {
  switch (op) {
    case BinaryOp::kBitOr:
      a.AsSet().Update(b);
      return;
    case BinaryOp::kBitAnd: {
      Value common = SetIntersection(a, b);
      a.AsSet().Swap(common.AsSet());
      return;
    }
    case BinaryOp::kSub:
      SetDifferenceUpdate(a, b);
      return;
    default:
      SetSymmetricDifferenceUpdate(a, b);
  }
}

bool IsSetOperator(BinaryOp op) {
  return op == BinaryOp::kBitOr || op == BinaryOp::kBitAnd || op == BinaryOp::kSub ||
         op == BinaryOp::kBitXor;
}

// <, <=, >, >= of sets: proper subset, subset, proper superset, superset
bool SetOrder(CompareOp op, const Value& a, const Value& b) {
  size_t x = a.AsSet().size(), y = b.AsSet().size();
  switch (op) {
    case CompareOp::kLt:
      return x < y && SetIsSubset(a, b);
    case CompareOp::kLe:
      return SetIsSubset(a, b);
    case CompareOp::kGt:
      return x > y && SetIsSuperset(a, b);
    default:
      return SetIsSuperset(a, b);
  }
}

// Python orders an int and a float exactly; long double holds every int64 exactly
long double AsLongDouble(const Value& v) {
  return v.is_float() ? static_cast<long double>(v.AsFloat()) : static_cast<long double>(v.AsInt());
}

template <typename T>
bool Ordered(CompareOp op, const T& a, const T& b) {
  switch (op) {
    case CompareOp::kLt:
      return a < b;
    case CompareOp::kLe:
      return a <= b;
    case CompareOp::kGt:
      return a > b;
    case CompareOp::kGe:
      return a >= b;
    default:
      return false;
  }
}

const char* CompareSymbol(CompareOp op) {
  switch (op) {
    case CompareOp::kLt:
      return "<";
    case CompareOp::kLe:
      return "<=";
    case CompareOp::kGt:
      return ">";
    default:
      return ">=";
  }
}

bool OrderedCompare(CompareOp op, const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) {
    if (a.is_integer() && b.is_integer()) return Ordered(op, a.AsInt(), b.AsInt());
    return Ordered(op, AsLongDouble(a), AsLongDouble(b));
  }
  if (a.is_str() && b.is_str()) return Ordered(op, a.AsStr(), b.AsStr());
  if (a.is_set() && b.is_set()) return SetOrder(op, a, b);
  if ((a.is_list() && b.is_list()) || (a.is_tuple() && b.is_tuple())) {
    // the first unequal items decide; a prefix orders first
    const std::vector<Value>& x = a.items();
    const std::vector<Value>& y = b.items();
    size_t i = 0;
    while (i < x.size() && i < y.size() && (Identical(x[i], y[i]) || Equals(x[i], y[i]))) ++i;
    if (i >= x.size() || i >= y.size()) return Ordered(op, x.size(), y.size());
    Value xi = x[i], yi = y[i];
    return OrderedCompare(op, xi, yi);
  }
  throw TypeError(std::string("'") + CompareSymbol(op) + "' not supported between instances of " +
                  Quoted(a) + " and " + Quoted(b));
}

// Python's slice.indices(): clamped start, stop and step, and the number of items
struct SliceRange {
  int64_t start, step, length;
  int64_t stop;  // the clamped stop index (range slices keep it)
  // the k-th index of the slice, k < length (computed from k, so that stepping past the end
  // cannot overflow)
  int64_t At(int64_t k) const { return start + k * step; }
};

int64_t SliceBound(const Value& v) {
  if (!v.is_integer()) {
    throw TypeError("slice indices must be integers or None or have an __index__ method");
  }
  return v.AsInt();
}

SliceRange ComputeSlice(const Value& lower, const Value& upper, const Value& step_value,
                        int64_t length) {
  int64_t step = 1;
  if (!step_value.is_none()) {
    step = SliceBound(step_value);
    if (step == 0) throw ScriptError("ValueError", "slice step cannot be zero");
    if (step < -kIntMax) step = -kIntMax;
  }
  auto clamp = [&](const Value& v, int64_t fallback) {
    if (v.is_none()) return fallback;
    int64_t i = SliceBound(v);
    if (i < 0) {
      i += length;
      if (i < 0) i = step < 0 ? -1 : 0;
    } else if (i >= length) {
      i = step < 0 ? length - 1 : length;
    }
    return i;
  };
  int64_t start = clamp(lower, step < 0 ? length - 1 : 0);
  int64_t stop = clamp(upper, step < 0 ? -1 : length);
  int64_t count = 0;
  if (step > 0 && stop > start) count = (stop - start - 1) / step + 1;
  if (step < 0 && stop < start) count = (start - stop - 1) / (-step) + 1;
  return {start, step, count, stop};
}

// the index into a sequence of `length`, or -1 when out of range
int64_t NormalizeIndex(int64_t i, int64_t length) {
  if (i < 0) i += length;
  return i >= 0 && i < length ? i : -1;
}

int64_t IndexOrThrow(const Value& key, int64_t length, const std::string& type, const char* what) {
  if (!key.is_integer()) {
    throw TypeError(type + " indices must be integers or slices, not " + TypeName(key));
  }
  int64_t i = NormalizeIndex(key.AsInt(), length);
  if (i < 0) throw ScriptError("IndexError", type + " " + what + " out of range");
  return i;
}

std::string StrAt(const StrObject& s, int64_t i) {
  if (s.ascii()) return std::string(1, s.text()[static_cast<size_t>(i)]);
  std::vector<size_t> offsets = utf8::Offsets(s.text());
  return s.text().substr(offsets[i], offsets[i + 1] - offsets[i]);
}

std::string StrSlice(const StrObject& s, const SliceRange& r) {
  std::string out;
  if (s.ascii()) {
    if (r.step == 1) return s.text().substr(static_cast<size_t>(r.start), r.length);
    for (int64_t k = 0; k < r.length; ++k) out += s.text()[r.At(k)];
    return out;
  }
  std::vector<size_t> offsets = utf8::Offsets(s.text());
  for (int64_t k = 0; k < r.length; ++k) {
    int64_t i = r.At(k);
    out.append(s.text(), offsets[i], offsets[i + 1] - offsets[i]);
  }
  return out;
}

std::vector<Value> SliceItems(const std::vector<Value>& items, const SliceRange& r) {
  std::vector<Value> out;
  out.reserve(r.length);
  for (int64_t k = 0; k < r.length; ++k) out.push_back(items[r.At(k)]);
  return out;
}

ScriptError NotSubscriptable(const Value& v) {
  return TypeError(Quoted(v) + " object is not subscriptable");
}

}  // namespace

int64_t CheckedAdd(int64_t a, int64_t b) {
  int64_t r;
  if (__builtin_add_overflow(a, b, &r)) throw IntOverflow();
  return r;
}

int64_t CheckedMul(int64_t a, int64_t b) {
  int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) throw IntOverflow();
  return r;
}

int64_t FloatToInt(double d) {
  if (std::isnan(d)) throw ScriptError("ValueError", "cannot convert float NaN to integer");
  if (std::isinf(d)) throw ScriptError("OverflowError", "cannot convert float infinity to integer");
  double t = std::trunc(d);
  if (t < -9.2233720368547758e18 || t >= 9.2233720368547758e18) throw IntOverflow();
  return static_cast<int64_t>(t);
}

Value BinaryOperation(BinaryOp op, const Value& a, const Value& b, bool augmented) {
  if (a.is_number() && b.is_number()) {
    if (a.is_integer() && b.is_integer()) return IntArithmetic(op, a.AsInt(), b.AsInt());
    if (std::optional<Value> r = FloatArithmetic(op, a.AsFloat(), b.AsFloat())) return *r;
    throw Unsupported(op, a, b, augmented);
  }
  if (std::optional<Value> r = ObjectArithmetic(op, a, b)) return *r;
  switch (op) {
    case BinaryOp::kAdd:
      if (std::optional<Value> r = SequenceAdd(a, b)) return *r;
      break;
    case BinaryOp::kMul:
      if (std::optional<Value> r = Repeat(a, b)) return *r;
      if (std::optional<Value> r = Repeat(b, a)) return *r;
      break;
    case BinaryOp::kMod:
      if (a.is_str()) return Value::Str(PercentFormat(a.AsStr(), b));
      break;
    case BinaryOp::kSub:
    case BinaryOp::kBitAnd:
    case BinaryOp::kBitXor:
      if (a.is_set() && b.is_set()) return SetOperation(op, a, b);
      break;
    case BinaryOp::kBitOr:
      if (a.is_set() && b.is_set()) return SetOperation(op, a, b);
      if (a.is_dict() && b.is_dict()) {
        Value merged = Value::NewDict();
        for (const Value* d : {&a, &b}) {
          for (const Dict::Entry* e : d->AsDict().Entries()) merged.AsDict().Set(e->key, e->value);
        }
        return merged;
      }
      break;
    default:
      break;
  }
  throw Unsupported(op, a, b, augmented);
}

Value InPlaceOperation(BinaryOp op, const Value& a, const Value& b) {
  if (a.is_list() && op == BinaryOp::kAdd) {
    std::vector<Value> extra = Collect(b);
    std::vector<Value>& items = a.AsList().items;
    CheckContainerSize("list", items.size() + extra.size());
    ChargeMemory(extra.size() * sizeof(Value));
    items.insert(items.end(), extra.begin(), extra.end());
    return a;
  }
  if (a.is_set() && b.is_set() && IsSetOperator(op)) {
    SetInPlace(op, a, b);
    return a;
  }
  if (a.is_list() && op == BinaryOp::kMul && b.is_integer()) {
    std::vector<Value> repeated = RepeatItems(a.items(), b.AsInt(), "list");
    ChargeMemory(repeated.size() * sizeof(Value));
    a.AsList().items = std::move(repeated);
    return a;
  }
  return BinaryOperation(op, a, b, true);
}

Value UnaryOperation(UnaryOp op, const Value& v) {
  switch (op) {
    case UnaryOp::kNot:
      return Value::Bool(!Truthy(v));
    case UnaryOp::kNeg:
      if (v.is_integer()) {
        if (v.AsInt() == kIntMin) throw IntOverflow();
        return Value::Int(-v.AsInt());
      }
      if (v.is_float()) return Value::Float(-v.AsFloat());
      if (v.is_object()) {
        if (std::optional<Value> r = v.AsObject()->Negate()) return *r;
      }
      throw TypeError("bad operand type for unary -: " + Quoted(v));
    case UnaryOp::kPos:
      if (v.is_integer()) return Value::Int(v.AsInt());
      if (v.is_float()) return v;
      throw TypeError("bad operand type for unary +: " + Quoted(v));
    case UnaryOp::kInvert:
      if (v.is_integer()) return Value::Int(~v.AsInt());
      throw TypeError("bad operand type for unary ~: " + Quoted(v));
  }
  return Value();
}

bool Compare(CompareOp op, const Value& a, const Value& b) {
  switch (op) {
    case CompareOp::kEq:
      return Equals(a, b);
    case CompareOp::kNe:
      return !Equals(a, b);
    case CompareOp::kIn:
      return Contains(b, a);
    case CompareOp::kNotIn:
      return !Contains(b, a);
    case CompareOp::kIs:
      return Identical(a, b);
    case CompareOp::kIsNot:
      return !Identical(a, b);
    default:
      return OrderedCompare(op, a, b);
  }
}

bool Contains(const Value& container, const Value& item) {
  switch (container.kind()) {
    case Value::Kind::kStr:
      if (!item.is_str()) {
        throw TypeError("'in <string>' requires string as left operand, not " + TypeName(item));
      }
      return container.AsStr().find(item.AsStr()) != std::string::npos;
    case Value::Kind::kDict:
      return container.AsDict().Find(item) != nullptr;
    case Value::Kind::kSet:
      return container.AsSet().Contains(item);
    case Value::Kind::kObject:
      if (auto range = container.ObjectAs<Range>()) {
        if (item.is_integer()) return range->Has(item.AsInt());
      }
      if (!container.AsObject()->Iterable()) {
        throw TypeError("argument of type " + Quoted(container) + " is not iterable");
      }
      break;
    case Value::Kind::kList:
    case Value::Kind::kTuple:
      break;
    default:
      throw TypeError("argument of type " + Quoted(container) + " is not iterable");
  }
  Iterator it(container);
  while (std::optional<Value> x = it.Next()) {
    if (Identical(*x, item) || Equals(*x, item)) return true;
  }
  return false;
}

bool Less(const Value& a, const Value& b) { return OrderedCompare(CompareOp::kLt, a, b); }

void SortValues(std::vector<Value>& values,
                const std::function<bool(const Value&, const Value&)>& less) {
  // bottom-up merge sort: stable like Python's, and never out of bounds whatever `less` says
  std::vector<Value> buffer(values.size());
  for (size_t width = 1; width < values.size(); width *= 2) {
    for (size_t lo = 0; lo < values.size(); lo += 2 * width) {
      size_t mid = std::min(lo + width, values.size());
      size_t hi = std::min(lo + 2 * width, values.size());
      size_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) {
        Tick();
        buffer[k++] = less(values[j], values[i]) ? values[j++] : values[i++];
      }
      while (i < mid) buffer[k++] = values[i++];
      while (j < hi) buffer[k++] = values[j++];
    }
    values.swap(buffer);
  }
}

int64_t Length(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::kStr:
      return static_cast<int64_t>(v.AsStrObject().length());
    case Value::Kind::kList:
    case Value::Kind::kTuple:
      return static_cast<int64_t>(v.items().size());
    case Value::Kind::kDict:
      return static_cast<int64_t>(v.AsDict().size());
    case Value::Kind::kSet:
      return static_cast<int64_t>(v.AsSet().size());
    case Value::Kind::kObject:
      if (std::optional<int64_t> n = v.AsObject()->Len()) return *n;
      break;
    default:
      break;
  }
  throw TypeError("object of type " + Quoted(v) + " has no len()");
}

Value GetItem(const Value& object, const Value& key) {
  switch (object.kind()) {
    case Value::Kind::kList:
    case Value::Kind::kTuple: {
      const std::vector<Value>& items = object.items();
      return items[IndexOrThrow(key, static_cast<int64_t>(items.size()), TypeName(object),
                                "index")];
    }
    case Value::Kind::kStr: {
      const StrObject& s = object.AsStrObject();
      if (!key.is_integer()) {
        throw TypeError("string indices must be integers, not '" + TypeName(key) + "'");
      }
      int64_t i = NormalizeIndex(key.AsInt(), static_cast<int64_t>(s.length()));
      if (i < 0) throw ScriptError("IndexError", "string index out of range");
      return Value::Str(StrAt(s, i));
    }
    case Value::Kind::kDict: {
      if (const Value* v = object.AsDict().Find(key)) return *v;
      throw ScriptError("KeyError", Repr(key));
    }
    case Value::Kind::kObject:
      if (std::optional<Value> v = object.AsObject()->GetItem(key)) return *v;
      break;
    default:
      break;
  }
  throw NotSubscriptable(object);
}

Value GetSlice(const Value& object, const Value& lower, const Value& upper, const Value& step) {
  switch (object.kind()) {
    case Value::Kind::kList:
    case Value::Kind::kTuple: {
      const std::vector<Value>& items = object.items();
      std::vector<Value> out =
          SliceItems(items, ComputeSlice(lower, upper, step, static_cast<int64_t>(items.size())));
      return object.is_list() ? Value::NewList(std::move(out)) : Value::NewTuple(std::move(out));
    }
    case Value::Kind::kStr: {
      const StrObject& s = object.AsStrObject();
      return Value::Str(
          StrSlice(s, ComputeSlice(lower, upper, step, static_cast<int64_t>(s.length()))));
    }
    case Value::Kind::kObject:
      if (auto range = object.ObjectAs<Range>()) {
        // CPython's bounds: the clamped slice indices mapped through the range, empty or not
        SliceRange r = ComputeSlice(lower, upper, step, range->size());
        auto item = [&](int64_t i) {
          return CheckedAdd(range->start(), CheckedMul(i, range->step()));
        };
        return Value::Object(std::make_shared<Range>(item(r.start), item(r.stop),
                                                     CheckedMul(range->step(), r.step)));
      }
      throw TypeError(Quoted(object) + " object does not support slicing");
    case Value::Kind::kDict:
      throw TypeError("unhashable type: 'slice'");
    default:
      break;
  }
  throw NotSubscriptable(object);
}

void SetItem(const Value& object, const Value& key, Value value) {
  if (object.is_list()) {
    std::vector<Value>& items = object.AsList().items;
    items[IndexOrThrow(key, static_cast<int64_t>(items.size()), "list", "assignment index")] =
        std::move(value);
    return;
  }
  if (object.is_dict()) {
    object.AsDict().Set(key, std::move(value));
    return;
  }
  throw TypeError(Quoted(object) + " object does not support item assignment");
}

void SetSlice(const Value& object, const Value& lower, const Value& upper, const Value& step,
              const Value& value) {
  if (!object.is_list()) {
    throw TypeError(Quoted(object) + " object does not support item assignment");
  }
  std::vector<Value> replacement = Collect(value);
  std::vector<Value>& items = object.AsList().items;
  SliceRange r = ComputeSlice(lower, upper, step, static_cast<int64_t>(items.size()));
  if (r.step == 1) {
    int64_t stop = r.start + r.length;
    CheckContainerSize("list", items.size() - r.length + replacement.size());
    ChargeMemory(replacement.size() * sizeof(Value));
    items.erase(items.begin() + r.start, items.begin() + stop);
    items.insert(items.begin() + r.start, replacement.begin(), replacement.end());
    return;
  }
  if (static_cast<int64_t>(replacement.size()) != r.length) {
    throw ScriptError("ValueError", "attempt to assign sequence of size " +
                                        std::to_string(replacement.size()) +
                                        " to extended slice of size " + std::to_string(r.length));
  }
  for (int64_t k = 0; k < r.length; ++k) items[r.At(k)] = replacement[k];
}

void DelItem(const Value& object, const Value& key) {
  if (object.is_list()) {
    std::vector<Value>& items = object.AsList().items;
    int64_t i = IndexOrThrow(key, static_cast<int64_t>(items.size()), "list", "assignment index");
    Value removed = std::move(items[i]);
    items.erase(items.begin() + i);
    return;
  }
  if (object.is_dict()) {
    if (!object.AsDict().Erase(key)) throw ScriptError("KeyError", Repr(key));
    return;
  }
  throw TypeError(Quoted(object) + " object doesn't support item deletion");
}

void DelSlice(const Value& object, const Value& lower, const Value& upper, const Value& step) {
  if (!object.is_list()) throw TypeError(Quoted(object) + " object doesn't support item deletion");
  std::vector<Value>& items = object.AsList().items;
  SliceRange r = ComputeSlice(lower, upper, step, static_cast<int64_t>(items.size()));
  std::vector<char> drop(items.size(), 0);
  for (int64_t k = 0; k < r.length; ++k) drop[r.At(k)] = 1;
  std::vector<Value> kept;
  std::vector<Value> removed;
  for (size_t i = 0; i < items.size(); ++i)
    (drop[i] ? removed : kept).push_back(std::move(items[i]));
  items = std::move(kept);
  ReleaseDeferred(removed);
}

Range::Range(int64_t start, int64_t stop, int64_t step) : start_(start), stop_(stop), step_(step) {
  // computed in unsigned 128 bits so that no start/stop/step overflows
  __int128 span =
      step > 0 ? static_cast<__int128>(stop) - start : static_cast<__int128>(start) - stop;
  __int128 s = step > 0 ? step : -static_cast<__int128>(step);
  __int128 size = span <= 0 ? 0 : (span - 1) / s + 1;
  if (size > std::numeric_limits<int64_t>::max()) {
    throw ScriptError("OverflowError", "range() has more than 2**63 - 1 items");
  }
  size_ = static_cast<int64_t>(size);
}

bool Range::Has(int64_t v) const {
  if (size_ == 0) return false;
  __int128 offset = static_cast<__int128>(v) - start_;
  if (offset % step_ != 0) return false;
  __int128 index = offset / step_;
  return index >= 0 && index < size_;
}

std::string Range::Repr() const {
  std::string text = "range(" + std::to_string(start_) + ", " + std::to_string(stop_);
  if (step_ != 1) text += ", " + std::to_string(step_);
  return text + ")";
}

std::optional<Value> Range::GetItem(const Value& key) const {
  if (!key.is_integer()) {
    throw TypeError("range indices must be integers or slices, not " + script::TypeName(key));
  }
  int64_t i = NormalizeIndex(key.AsInt(), size_);
  if (i < 0) throw ScriptError("IndexError", "range object index out of range");
  return Value::Int(At(i));
}

bool Range::Equals(const HostObject& other) const {
  const auto* r = dynamic_cast<const Range*>(&other);
  if (r == nullptr) return false;
  if (size_ != r->size_) return false;
  if (size_ == 0) return true;
  return start_ == r->start_ && (size_ == 1 || step_ == r->step_);
}

Iterator::Iterator(Value iterable) : iterable_(std::move(iterable)) {
  switch (iterable_.kind()) {
    case Value::Kind::kList:
      source_ = Source::kList;
      return;
    case Value::Kind::kTuple:
      source_ = Source::kTuple;
      return;
    case Value::Kind::kStr:
      source_ = Source::kStr;
      return;
    case Value::Kind::kDict:
      source_ = Source::kDict;
      dict_version_ = iterable_.AsDict().version();
      return;
    case Value::Kind::kSet:
      source_ = Source::kSet;
      length_ = static_cast<int64_t>(iterable_.AsSet().size());
      return;
    case Value::Kind::kObject: {
      const std::shared_ptr<HostObject>& object = iterable_.AsObject();
      if ((range_ = dynamic_cast<const Range*>(object.get()))) {
        source_ = Source::kRange;
        length_ = range_->size();
        return;
      }
      std::optional<int64_t> n = object->Iterable() ? object->Len() : std::nullopt;
      if (n) {
        source_ = Source::kObject;
        length_ = *n;
        return;
      }
      break;
    }
    default:
      break;
  }
  throw TypeError(Quoted(iterable_) + " object is not iterable");
}

std::optional<Value> Iterator::Next() {
  Tick();
  switch (source_) {
    case Source::kList:
    case Source::kTuple: {
      const std::vector<Value>& items = iterable_.items();
      if (index_ >= items.size()) return std::nullopt;
      return items[index_++];
    }
    case Source::kStr: {
      const std::string& s = iterable_.AsStr();
      if (index_ >= s.size()) return std::nullopt;
      size_t start = index_;
      utf8::Decode(s, index_);
      return Value::Str(s.substr(start, index_ - start));
    }
    case Source::kDict: {
      const Dict& d = iterable_.AsDict();
      if (d.version() != dict_version_) {
        throw ScriptError("RuntimeError", "dictionary changed size during iteration");
      }
      while (index_ < d.slot_count() && !d.slot(index_)) ++index_;
      if (index_ >= d.slot_count()) return std::nullopt;
      return d.slot(index_++)->key;
    }
    case Source::kSet: {
      const Set& set = iterable_.AsSet();
      if (static_cast<int64_t>(set.size()) != length_) {
        length_ = -1;  // and stays raised, as in CPython
        throw ScriptError("RuntimeError", "Set changed size during iteration");
      }
      while (index_ < set.slot_count() && !set.slot(index_)) ++index_;
      if (index_ >= set.slot_count()) return std::nullopt;
      return *set.slot(index_++);
    }
    case Source::kRange:
      if (static_cast<int64_t>(index_) >= length_) return std::nullopt;
      return Value::Int(range_->At(static_cast<int64_t>(index_++)));
    case Source::kObject: {
      if (static_cast<int64_t>(index_) >= length_) return std::nullopt;
      std::optional<Value> v =
          iterable_.AsObject()->GetItem(Value::Int(static_cast<int64_t>(index_++)));
      if (!v) throw NotSubscriptable(iterable_);
      return v;
    }
  }
  return std::nullopt;
}

std::optional<size_t> Iterator::SizeHint() const {
  switch (source_) {
    case Source::kRange:
    case Source::kObject:
      return static_cast<size_t>(length_) - index_;
    case Source::kTuple:
      return iterable_.items().size() - index_;
    case Source::kStr:
      return iterable_.AsStrObject().length();
    case Source::kDict:
      return iterable_.AsDict().size();
    case Source::kSet:
      return iterable_.AsSet().size();
    default:
      return std::nullopt;
  }
}

void UpdateDict(Dict& d, const Value& source) {
  if (source.is_dict()) {
    for (const Dict::Entry* e : source.AsDict().Entries()) d.Set(e->key, e->value);
    return;
  }
  Iterator it(source);
  for (size_t i = 0; std::optional<Value> item = it.Next(); ++i) {
    if (!item->is_list() && !item->is_tuple() && !item->is_str()) {
      throw TypeError("cannot convert dictionary update sequence element #" + std::to_string(i) +
                      " to a sequence");
    }
    std::vector<Value> pair = Collect(*item);
    if (pair.size() != 2) {
      throw ValueError("dictionary update sequence element #" + std::to_string(i) + " has length " +
                       std::to_string(pair.size()) + "; 2 is required");
    }
    d.Set(pair[0], pair[1]);
  }
}

bool IsIterable(const Value& v) {
  if (v.is_list() || v.is_tuple() || v.is_str() || v.is_dict() || v.is_set()) return true;
  return v.is_object() &&
         (v.ObjectAs<Range>() || (v.AsObject()->Iterable() && v.AsObject()->Len()));
}

std::vector<Value> Collect(const Value& iterable) {
  if (iterable.is_list() || iterable.is_tuple()) return iterable.items();
  Iterator it(iterable);
  std::vector<Value> items;
  if (std::optional<size_t> n = it.SizeHint()) {
    CheckContainerSize("list", *n);
    items.reserve(*n);
  }
  while (std::optional<Value> v = it.Next()) {
    CheckContainerSize("list", items.size() + 1);
    items.push_back(std::move(*v));
  }
  return items;
}

}  // namespace i2a::script::internal
