// The small part of numpy that programs use for angles and small arrays: np.pi, np.deg2rad,
// np.array with elementwise arithmetic, np.mean, np.abs, np.sqrt, ... Arrays hold float64 (ints
// are kept as an integer dtype while exact in a double); broadcasting covers scalars and equal
// shapes only. Repr follows numpy's layout without its column padding.

#include <cmath>
#include <numbers>

#include "i2a/script/modules.h"
#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"

namespace i2a::script::internal {
namespace {

constexpr size_t kMaxDims = 32;

ScriptError ValueError(const std::string& message) { return ScriptError("ValueError", message); }

// an integer element as a Python int while it fits in 64 bits (a float beyond)
Value IntOrFloat(double d) {
  if (d >= -9.2233720368547758e18 && d < 9.2233720368547758e18) {
    return Value::Int(static_cast<int64_t>(d));
  }
  return Value::Float(d);
}

class Array : public HostObject {
 public:
  static constexpr const char* kTypeName = "ndarray";

  Array(std::vector<double> data, std::vector<int64_t> shape, bool integer)
      : data_(std::move(data)), shape_(std::move(shape)), integer_(integer) {
    CheckContainerSize("array", data_.size());
    ChargeMemory(data_.size() * sizeof(double));
  }

  const std::vector<double>& data() const { return data_; }
  const std::vector<int64_t>& shape() const { return shape_; }
  bool integer() const { return integer_; }

  Value Element(size_t i) const { return integer_ ? IntOrFloat(data_[i]) : Value::Float(data_[i]); }

  // a[i]: a number for a 1-d array, else the sub-array
  Value Sub(int64_t i) const {
    std::vector<int64_t> rest(shape_.begin() + 1, shape_.end());
    size_t stride = 1;
    for (int64_t d : rest) stride *= static_cast<size_t>(d);
    if (rest.empty()) return Element(static_cast<size_t>(i));
    std::vector<double> part(data_.begin() + i * stride, data_.begin() + (i + 1) * stride);
    return Value::Object(std::make_shared<Array>(std::move(part), std::move(rest), integer_));
  }

  Value ToList() const {
    if (shape_.empty()) return Element(0);
    std::vector<Value> items;
    for (int64_t i = 0; i < shape_[0]; ++i) {
      Value sub = Sub(i);
      auto array = sub.ObjectAs<Array>();
      items.push_back(array ? array->ToList() : sub);
    }
    return Value::NewList(std::move(items));
  }

  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override {
    return "array(" + Format(0, 0, ", ", std::string(",\n") + std::string(7, ' ')) + ")";
  }
  std::string Str() const override { return Format(0, 0, " ", "\n "); }
  std::optional<int64_t> Len() const override {
    if (shape_.empty()) throw ScriptError("TypeError", "len() of unsized object");
    return shape_[0];
  }
  bool Iterable() const override { return !shape_.empty(); }
  bool Truthy() const override {
    if (data_.size() != 1) {
      throw ValueError(
          "The truth value of an array with more than one element is ambiguous. Use a.any() or "
          "a.all()");
    }
    return data_[0] != 0;
  }

  std::optional<Value> GetItem(const Value& key) const override {
    if (key.is_tuple()) {
      Value v = Value::Object(std::make_shared<Array>(*this));
      for (const Value& k : key.items()) v = internal::GetItem(v, k);
      return v;
    }
    if (!key.is_integer()) {
      throw ScriptError("IndexError",
                        "only integers are valid indices (slicing ndarrays is not supported)");
    }
    if (shape_.empty()) throw ScriptError("IndexError", "too many indices for array");
    int64_t i = key.AsInt();
    if (i < 0) i += shape_[0];
    if (i < 0 || i >= shape_[0]) {
      throw ScriptError("IndexError", "index " + std::to_string(key.AsInt()) +
                                          " is out of bounds for axis 0 with size " +
                                          std::to_string(shape_[0]));
    }
    return Sub(i);
  }

  std::optional<Value> GetAttr(std::string_view name) const override;
  std::optional<Value> Arithmetic(BinaryOp op, const Value& other, bool reflected) const override;
  std::optional<Value> Negate() const override {
    std::vector<double> out = data_;
    for (double& d : out) d = -d;
    return Value::Object(std::make_shared<Array>(std::move(out), shape_, integer_));
  }

 private:
  std::string FormatElement(double d) const {
    if (integer_) return script::Repr(IntOrFloat(d));
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 1e16) {
      std::string s = FloatRepr(d);
      return s.substr(0, s.size() - 1);  // numpy writes 1.0 as "1."
    }
    return FloatRepr(d);
  }

  // the nested brackets from dimension `dim` on, starting at element `offset`
  std::string Format(size_t dim, size_t offset, const std::string& sep,
                     const std::string& row_sep) const {
    if (shape_.empty()) return FormatElement(data_[0]);
    size_t stride = 1;
    for (size_t d = dim + 1; d < shape_.size(); ++d) stride *= static_cast<size_t>(shape_[d]);
    std::string out = "[";
    for (int64_t i = 0; i < shape_[dim]; ++i) {
      if (i > 0) out += dim + 1 < shape_.size() ? row_sep + std::string(dim, ' ') : sep;
      out += dim + 1 < shape_.size() ? Format(dim + 1, offset + i * stride, sep, row_sep)
                                     : FormatElement(data_[offset + i]);
    }
    return out + "]";
  }

  std::vector<double> data_;
  std::vector<int64_t> shape_;
  bool integer_;
};

// the items of a list, tuple or array one level down; false for anything else
bool Children(const Value& v, std::vector<Value>& out) {
  if (v.is_list() || v.is_tuple()) {
    out = v.items();
    return true;
  }
  if (auto array = v.ObjectAs<Array>()) {
    if (array->shape().empty()) return false;
    out.clear();
    for (int64_t i = 0; i < array->shape()[0]; ++i) out.push_back(array->Sub(i));
    return true;
  }
  return false;
}

void Fill(const Value& v, size_t depth, const std::vector<int64_t>& shape,
          std::vector<double>& data, bool& integer) {
  std::vector<Value> children;
  if (Children(v, children)) {
    if (depth >= shape.size() || static_cast<int64_t>(children.size()) != shape[depth]) {
      throw ValueError(
          "setting an array element with a sequence. The requested array has an inhomogeneous "
          "shape after " +
          std::to_string(depth) + " dimensions.");
    }
    for (const Value& c : children) Fill(c, depth + 1, shape, data, integer);
    return;
  }
  if (depth != shape.size()) {
    throw ValueError(
        "setting an array element with a sequence. The requested array has an inhomogeneous "
        "shape after " +
        std::to_string(depth) + " dimensions.");
  }
  if (auto array = v.ObjectAs<Array>()) {  // a 0-d array inside a list
    data.push_back(array->data()[0]);
    integer = integer && array->integer();
    return;
  }
  if (!v.is_number()) {
    throw ValueError("could not convert " + TypeName(v) +
                     " to a number for an array: " + Summarize(v, 40));
  }
  data.push_back(v.AsFloat());
  integer = integer && v.is_integer();
}

std::shared_ptr<const Array> ToArray(const Value& v) {
  if (auto array = v.ObjectAs<Array>()) return array;
  std::vector<int64_t> shape;
  Value cur = v;
  std::vector<Value> children;
  while (Children(cur, children)) {
    if (shape.size() >= kMaxDims) throw ValueError("arrays have at most 32 dimensions");
    shape.push_back(static_cast<int64_t>(children.size()));
    if (children.empty()) break;
    cur = children[0];
  }
  std::vector<double> data;
  bool integer = true;
  Fill(v, 0, shape, data, integer);
  return std::make_shared<Array>(std::move(data), std::move(shape), integer && !data.empty());
}

Value ArrayValue(std::vector<double> data, std::vector<int64_t> shape, bool integer) {
  return Value::Object(std::make_shared<Array>(std::move(data), std::move(shape), integer));
}

double Apply(BinaryOp op, double x, double y, bool integer) {
  switch (op) {
    case BinaryOp::kAdd:
      return x + y;
    case BinaryOp::kSub:
      return x - y;
    case BinaryOp::kMul:
      return x * y;
    case BinaryOp::kDiv:
      return x / y;
    case BinaryOp::kFloorDiv:
      return integer && y == 0 ? 0 : std::floor(x / y);
    case BinaryOp::kMod:
      if (integer && y == 0) return 0;
      return x - std::floor(x / y) * y;
    case BinaryOp::kPow:
      return std::pow(x, y);
    default:
      return 0;
  }
}

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i)
    s += std::to_string(shape[i]) + (shape.size() == 1 || i + 1 < shape.size() ? "," : "");
  return s + ")";
}

std::optional<Value> Array::Arithmetic(BinaryOp op, const Value& other, bool reflected) const {
  if (op != BinaryOp::kAdd && op != BinaryOp::kSub && op != BinaryOp::kMul &&
      op != BinaryOp::kDiv && op != BinaryOp::kFloorDiv && op != BinaryOp::kMod &&
      op != BinaryOp::kPow) {
    return std::nullopt;
  }
  if (!other.is_number() && !other.is_list() && !other.is_tuple() && !other.ObjectAs<Array>()) {
    return std::nullopt;
  }
  std::shared_ptr<const Array> rhs = ToArray(other);
  bool scalar = rhs->data().size() == 1 && rhs->shape().size() <= shape_.size();
  if (!scalar && rhs->shape() != shape_) {
    throw ValueError("operands could not be broadcast together with shapes " + ShapeText(shape_) +
                     " " + ShapeText(rhs->shape()));
  }
  bool integer = integer_ && rhs->integer() && op != BinaryOp::kDiv;
  std::vector<double> out(data_.size());
  for (size_t i = 0; i < data_.size(); ++i) {
    double x = data_[i];
    double y = rhs->data()[scalar ? 0 : i];
    if (reflected) std::swap(x, y);
    if (op == BinaryOp::kPow && y < 0) integer = false;
    out[i] = Apply(op, x, y, integer);
  }
  return ArrayValue(std::move(out), shape_, integer);
}

double Sum(const Array& a) {
  double s = 0;
  for (double d : a.data()) s += d;
  return s;
}

Value Reduce(const Value& v, const char* what) {
  std::shared_ptr<const Array> a = ToArray(v);
  std::string name = what;
  if (name == "mean") {
    return Value::Float(a->data().empty() ? std::nan("")
                                          : Sum(*a) / static_cast<double>(a->data().size()));
  }
  if (name == "sum") return a->integer() ? IntOrFloat(Sum(*a)) : Value::Float(Sum(*a));
  if (a->data().empty()) {
    throw ValueError("zero-size array to reduction operation " + name + " which has no identity");
  }
  double best = a->data()[0];
  for (double d : a->data()) best = name == "min" ? std::min(best, d) : std::max(best, d);
  return a->integer() ? IntOrFloat(best) : Value::Float(best);
}

std::optional<Value> Array::GetAttr(std::string_view name) const {
  if (name == "shape") {
    std::vector<Value> dims;
    for (int64_t d : shape_) dims.push_back(Value::Int(d));
    return Value::NewTuple(std::move(dims));
  }
  if (name == "ndim") return Value::Int(static_cast<int64_t>(shape_.size()));
  if (name == "size") return Value::Int(static_cast<int64_t>(data_.size()));
  if (name == "T") {
    if (shape_.size() != 2) return Value::Object(std::make_shared<Array>(*this));
    std::vector<double> out(data_.size());
    for (int64_t r = 0; r < shape_[0]; ++r) {
      for (int64_t c = 0; c < shape_[1]; ++c) out[c * shape_[0] + r] = data_[r * shape_[1] + c];
    }
    return ArrayValue(std::move(out), {shape_[1], shape_[0]}, integer_);
  }
  auto self = std::make_shared<Array>(*this);
  auto method = [&](const char* method_name, std::function<Value(const Array&)> f) {
    HostFunction fn{.name = std::string("ndarray.") + method_name,
                    .callback = [self, f](const Args&) { return f(*self); },
                    .traced = false};
    return Value::Host(std::make_shared<const HostFunction>(std::move(fn)));
  };
  if (name == "tolist") return method("tolist", [](const Array& a) { return a.ToList(); });
  if (name == "copy")
    return method("copy", [](const Array& a) { return Value::Object(std::make_shared<Array>(a)); });
  if (name == "flatten") {
    return method("flatten", [](const Array& a) {
      return ArrayValue(a.data(), {static_cast<int64_t>(a.data().size())}, a.integer());
    });
  }
  for (const char* reduction : {"mean", "sum", "min", "max"}) {
    if (name == reduction) {
      return method(reduction, [reduction](const Array& a) {
        return Reduce(Value::Object(std::make_shared<Array>(a)), reduction);
      });
    }
  }
  return std::nullopt;
}

// f applied to a number (a Python float back) or to each element of an array-like
Value Elementwise(const Value& x, double (*f)(double), bool keeps_int) {
  if (x.is_number()) {
    double r = f(x.AsFloat());
    return keeps_int && x.is_integer() ? IntOrFloat(r) : Value::Float(r);
  }
  std::shared_ptr<const Array> a = ToArray(x);
  std::vector<double> out = a->data();
  for (double& d : out) d = f(d);
  return ArrayValue(std::move(out), a->shape(), keeps_int && a->integer());
}

HostFunction UnaryFunction(const char* name, double (*f)(double), bool keeps_int, const char* doc) {
  return {.name = name,
          .params = {{"x"}},
          .doc = doc,
          .callback = [f, keeps_int](const Args& a) { return Elementwise(a[0], f, keeps_int); },
          .positional_only = 1,
          .traced = false};
}

bool IntegerDtype(const Value& dtype) {
  if (dtype.is_none()) return false;
  std::string name = dtype.is_str()                               ? dtype.AsStr()
                     : dtype.kind() == Value::Kind::kHostFunction ? dtype.AsHost().name
                                                                  : "";
  if (name == "int" || name == "int32" || name == "int64") return true;
  if (name == "float" || name == "float32" || name == "float64") return false;
  throw ScriptError("TypeError", "data type " + Repr(dtype) + " not understood");
}

Value MakeArray(const Args& a) {
  std::shared_ptr<const Array> array = ToArray(a[0]);
  bool integer = a[1].is_none() ? array->integer() : IntegerDtype(a[1]);
  std::vector<double> data = array->data();
  if (integer) {
    for (double& d : data) d = std::trunc(d);
  }
  return ArrayValue(std::move(data), array->shape(), integer);
}

Value Filled(const Args& a, double value) {
  std::vector<int64_t> shape;
  for (const Value& d : a[0].is_integer() ? std::vector<Value>{a[0]} : Collect(a[0])) {
    if (!d.is_integer() || d.AsInt() < 0) throw ValueError("negative dimensions are not allowed");
    shape.push_back(d.AsInt());
  }
  uint64_t total = 1;
  for (int64_t d : shape) {
    total = d == 0 ? 0 : total > (1ull << 40) / static_cast<uint64_t>(d) ? (1ull << 40) : total * d;
  }
  CheckContainerSize("array", total);
  bool integer = !a[1].is_none() && IntegerDtype(a[1]);
  return ArrayValue(std::vector<double>(total, value), std::move(shape), integer);
}

Value Clip(const Args& a) {
  double lo = a[1].is_none() ? -HUGE_VAL : RealArgument(a[1]);
  double hi = a[2].is_none() ? HUGE_VAL : RealArgument(a[2]);
  if (a[0].is_number()) {
    double r = std::min(std::max(a[0].AsFloat(), lo), hi);
    bool integer = a[0].is_integer() && (a[1].is_none() || a[1].is_integer()) &&
                   (a[2].is_none() || a[2].is_integer());
    return integer ? IntOrFloat(r) : Value::Float(r);
  }
  std::shared_ptr<const Array> array = ToArray(a[0]);
  std::vector<double> out = array->data();
  for (double& d : out) d = std::min(std::max(d, lo), hi);
  return ArrayValue(std::move(out), array->shape(),
                    array->integer() && std::floor(lo) == lo && std::floor(hi) == hi);
}

Value Round(const Args& a) {
  if (!a[1].is_integer()) throw ScriptError("TypeError", "decimals must be an integer");
  double scale = std::pow(10.0, static_cast<double>(a[1].AsInt()));
  auto round = [scale](double d) { return std::nearbyint(d * scale) / scale; };
  if (a[0].is_number()) return a[0].is_integer() ? a[0] : Value::Float(round(a[0].AsFloat()));
  std::shared_ptr<const Array> array = ToArray(a[0]);
  std::vector<double> out = array->data();
  if (!array->integer()) {
    for (double& d : out) d = round(d);
  }
  return ArrayValue(std::move(out), array->shape(), array->integer());
}

Value Norm(const Args& a) {
  std::shared_ptr<const Array> array = ToArray(a[0]);
  double s = 0;
  for (double d : array->data()) s += d * d;
  return Value::Float(std::sqrt(s));
}

HostFunction Reduction(const char* name, const char* what, const char* doc) {
  return {.name = name,
          .params = {{"a"}},
          .doc = doc,
          .callback = [what](const Args& a) { return Reduce(a[0], what); },
          .traced = false};
}

}  // namespace

std::shared_ptr<Module> MakeNumpyModule() {
  constexpr double kPi = std::numbers::pi;
  auto np = std::make_shared<Module>(
      "numpy", "A small part of numpy: angles, elementwise math, small arrays.");
  np->Set("pi", Value::Float(kPi));
  np->Set("e", Value::Float(std::numbers::e));
  np->Set("inf", Value::Float(HUGE_VAL));
  np->Set("nan", Value::Float(std::nan("")));
  np->AddFunction({.name = "array",
                   .params = {{"object"}, {"dtype", Value()}},
                   .doc = "An array from a (nested) list of numbers.",
                   .callback = MakeArray,
                   .traced = false});
  np->AddFunction({.name = "ndarray",
                   .params = {{"object"}, {"dtype", Value()}},
                   .doc = "The array type (for isinstance); called, like array().",
                   .callback = MakeArray,
                   .traced = false});
  np->AddFunction({.name = "asarray",
                   .params = {{"a"}, {"dtype", Value()}},
                   .doc = "An array from a (nested) list of numbers.",
                   .callback = MakeArray,
                   .traced = false});
  np->AddFunction({.name = "zeros",
                   .params = {{"shape"}, {"dtype", Value()}},
                   .doc = "An array of zeros.",
                   .callback = [](const Args& a) { return Filled(a, 0); },
                   .traced = false});
  np->AddFunction({.name = "ones",
                   .params = {{"shape"}, {"dtype", Value()}},
                   .doc = "An array of ones.",
                   .callback = [](const Args& a) { return Filled(a, 1); },
                   .traced = false});
  np->AddFunction(UnaryFunction(
      "deg2rad", [](double x) { return x * kPi / 180; }, false, "Degrees to radians."));
  np->AddFunction(UnaryFunction(
      "radians", [](double x) { return x * kPi / 180; }, false, "Degrees to radians."));
  np->AddFunction(UnaryFunction(
      "rad2deg", [](double x) { return x * 180 / kPi; }, false, "Radians to degrees."));
  np->AddFunction(UnaryFunction(
      "degrees", [](double x) { return x * 180 / kPi; }, false, "Radians to degrees."));
  np->AddFunction(UnaryFunction(
      "abs", [](double x) { return std::fabs(x); }, true, "Absolute value."));
  np->AddFunction(UnaryFunction(
      "absolute", [](double x) { return std::fabs(x); }, true, "Absolute value."));
  np->AddFunction(UnaryFunction(
      "sqrt", [](double x) { return std::sqrt(x); }, false, "Square root."));
  np->AddFunction(UnaryFunction(
      "sin", [](double x) { return std::sin(x); }, false, "Sine."));
  np->AddFunction(UnaryFunction(
      "cos", [](double x) { return std::cos(x); }, false, "Cosine."));
  np->AddFunction(UnaryFunction(
      "tan", [](double x) { return std::tan(x); }, false, "Tangent."));
  np->AddFunction(UnaryFunction(
      "arcsin", [](double x) { return std::asin(x); }, false, "Arc sine."));
  np->AddFunction(UnaryFunction(
      "arccos", [](double x) { return std::acos(x); }, false, "Arc cosine."));
  np->AddFunction(UnaryFunction(
      "arctan", [](double x) { return std::atan(x); }, false, "Arc tangent."));
  np->AddFunction(UnaryFunction(
      "exp", [](double x) { return std::exp(x); }, false, "e ** x."));
  np->AddFunction(UnaryFunction(
      "log", [](double x) { return std::log(x); }, false, "Natural logarithm."));
  np->AddFunction(UnaryFunction(
      "floor", [](double x) { return std::floor(x); }, true, "Floor."));
  np->AddFunction(UnaryFunction(
      "ceil", [](double x) { return std::ceil(x); }, true, "Ceiling."));
  np->AddFunction({.name = "arctan2",
                   .params = {{"y"}, {"x"}},
                   .doc = "Arc tangent of y/x in the right quadrant.",
                   .callback =
                       [](const Args& a) {
                         return Value::Float(std::atan2(RealArgument(a[0]), RealArgument(a[1])));
                       },
                   .traced = false});
  np->AddFunction(Reduction("mean", "mean", "Mean of the elements."));
  np->AddFunction(Reduction("sum", "sum", "Sum of the elements."));
  np->AddFunction(Reduction("min", "min", "Smallest element."));
  np->AddFunction(Reduction("max", "max", "Largest element."));
  np->AddFunction(Reduction("amin", "min", "Smallest element."));
  np->AddFunction(Reduction("amax", "max", "Largest element."));
  np->AddFunction({.name = "clip",
                   .params = {{"a"}, {"a_min"}, {"a_max"}},
                   .doc = "Values limited to [a_min, a_max].",
                   .callback = Clip,
                   .traced = false});
  np->AddFunction({.name = "round",
                   .params = {{"a"}, {"decimals", Value::Int(0)}},
                   .doc = "Rounds half to even.",
                   .callback = Round,
                   .traced = false});
  np->AddFunction({.name = "around",
                   .params = {{"a"}, {"decimals", Value::Int(0)}},
                   .doc = "Rounds half to even.",
                   .callback = Round,
                   .traced = false});
  for (const char* name : {"float32", "float64"}) {
    np->AddFunction({.name = name,
                     .params = {{"x", Value::Float(0)}},
                     .doc = "A float.",
                     .callback = [](const Args& a) { return Value::Float(RealArgument(a[0])); },
                     .traced = false});
  }
  for (const char* name : {"int32", "int64"}) {
    np->AddFunction(
        {.name = name,
         .params = {{"x", Value::Int(0)}},
         .doc = "An int.",
         .callback = [](const Args& a) { return Value::Int(FloatToInt(RealArgument(a[0]))); },
         .traced = false});
  }
  auto linalg = std::make_shared<Module>("numpy.linalg", "Vector norms.");
  linalg->AddFunction({.name = "norm",
                       .params = {{"x"}},
                       .doc = "Euclidean norm.",
                       .callback = Norm,
                       .traced = false});
  np->Set("linalg", Value::Object(linalg));
  return np;
}

}  // namespace i2a::script::internal
