#include "i2a/script/value.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <functional>

#include "i2a/script/builtins.h"
#include "i2a/script/function.h"
#include "i2a/script/host.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"

namespace i2a::script {
namespace {

// Nesting deeper than this in repr, == or hash raises RecursionError, as CPython does at its
// recursion limit, instead of exhausting the native stack.
constexpr int kMaxNesting = 200;

bool AllAscii(const std::string& s) {
  for (unsigned char c : s) {
    if (c >= 0x80) return false;
  }
  return true;
}

void AppendValue(const Value& v, std::vector<GcObject*>& out) {
  if (GcObject* object = v.gc_object()) out.push_back(object);
}

// int and float compared exactly (long double holds every int64 exactly)
bool IntEqualsFloat(int64_t i, double d) { return static_cast<long double>(i) == d; }

class ReprWriter {
 public:
  std::string Write(const Value& v) {
    Append(v);
    return std::move(out_);
  }

 private:
  void Append(const Value& v) {
    internal::Tick();
    internal::CheckStringSize(out_.size());
    switch (v.kind()) {
      case Value::Kind::kList:
        AppendSequence(v, "[", "]", false);
        return;
      case Value::Kind::kTuple:
        AppendSequence(v, "(", ")", v.items().size() == 1);
        return;
      case Value::Kind::kDict:
        AppendDict(v);
        return;
      case Value::Kind::kSet:
        AppendSet(v);
        return;
      default:
        out_ += Repr(v);
    }
  }

  // a container already being written is inside itself: Python writes [...] or {...}
  bool Enter(const Value& v, const char* ellipsis) {
    for (const void* p : active_) {
      if (p == v.identity()) {
        out_ += ellipsis;
        return false;
      }
    }
    if (active_.size() >= kMaxNesting) {
      throw ScriptError("RecursionError",
                        "maximum recursion depth exceeded while getting the repr of an object");
    }
    active_.push_back(v.identity());
    return true;
  }

  void AppendSequence(const Value& v, const char* open, const char* close, bool one_tuple) {
    if (!Enter(v, v.is_list() ? "[...]" : "(...)")) return;
    out_ += open;
    const std::vector<Value>& items = v.items();
    for (size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out_ += ", ";
      Append(items[i]);
    }
    if (one_tuple) out_ += ",";
    out_ += close;
    active_.pop_back();
  }

  void AppendDict(const Value& v) {
    if (!Enter(v, "{...}")) return;
    out_ += "{";
    bool first = true;
    for (const Dict::Entry* e : v.AsDict().Entries()) {
      if (!first) out_ += ", ";
      first = false;
      Append(e->key);
      out_ += ": ";
      Append(e->value);
    }
    out_ += "}";
    active_.pop_back();
  }

  // a set cannot hold itself (sets are unhashable), but its tuples nest
  void AppendSet(const Value& v) {
    std::vector<Value> elements = v.AsSet().Elements();
    if (elements.empty()) {
      out_ += "set()";
      return;
    }
    if (!Enter(v, "{...}")) return;
    out_ += "{";
    for (size_t i = 0; i < elements.size(); ++i) {
      if (i > 0) out_ += ", ";
      Append(elements[i]);
    }
    out_ += "}";
    active_.pop_back();
  }

  std::string out_;
  std::vector<const void*> active_;
};

bool EqualsAt(const Value& a, const Value& b, int depth);

bool SequencesEqual(const std::vector<Value>& a, const std::vector<Value>& b, int depth) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    // identity first, as CPython does, so a list inside itself equals itself
    if (!Identical(a[i], b[i]) && !EqualsAt(a[i], b[i], depth + 1)) return false;
    if (a.size() != b.size()) return false;
  }
  return true;
}

bool DictsEqual(const Dict& a, const Dict& b, int depth) {
  if (a.size() != b.size()) return false;
  for (const Dict::Entry* e : a.Entries()) {
    const Value* other = b.Find(e->key);
    if (other == nullptr) return false;
    if (!Identical(e->value, *other) && !EqualsAt(e->value, *other, depth + 1)) return false;
  }
  return true;
}

// same size and every element of one in the other
bool SetsEqual(const Set& a, const Set& b) {
  if (a.size() != b.size()) return false;
  for (const Value& x : a.Elements()) {
    internal::Tick();
    if (!b.Contains(x)) return false;
  }
  return true;
}

bool EqualsAt(const Value& a, const Value& b, int depth) {
  internal::Tick();
  if (depth > kMaxNesting) {
    throw ScriptError("RecursionError", "maximum recursion depth exceeded in comparison");
  }
  using K = Value::Kind;
  if (a.is_number() && b.is_number()) {
    if (a.is_float() && b.is_float()) return a.AsFloat() == b.AsFloat();
    if (a.is_float()) return IntEqualsFloat(b.AsInt(), a.AsFloat());
    if (b.is_float()) return IntEqualsFloat(a.AsInt(), b.AsFloat());
    return a.AsInt() == b.AsInt();
  }
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case K::kNone:
      return true;
    case K::kStr:
      return a.AsStr() == b.AsStr();
    case K::kList:
    case K::kTuple:
      return SequencesEqual(a.items(), b.items(), depth);
    case K::kDict:
      return DictsEqual(a.AsDict(), b.AsDict(), depth);
    case K::kSet:
      return SetsEqual(a.AsSet(), b.AsSet());
    case K::kObject:
      return a.AsObject()->Equals(*b.AsObject());
    case K::kMethod:
      return Identical(a.AsMethod().self, b.AsMethod().self) &&
             a.AsMethod().method == b.AsMethod().method;
    default:
      return a.identity() == b.identity();
  }
}

size_t CombineHash(size_t seed, size_t h) {
  return seed ^ (h + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
}

size_t HashAt(const Value& v, int depth) {
  using K = Value::Kind;
  switch (v.kind()) {
    case K::kNone:
      return 0x5bd1e995;
    case K::kBool:
    case K::kInt:
      return std::hash<int64_t>()(v.AsInt());
    case K::kFloat: {
      double d = v.AsFloat();
      // equal numbers hash alike: 1.0 like 1, -0.0 like 0
      if (d == std::floor(d) && d >= -9.2233720368547758e18 && d < 9.2233720368547758e18) {
        return std::hash<int64_t>()(static_cast<int64_t>(d));
      }
      return std::hash<double>()(d);
    }
    case K::kStr:
      return std::hash<std::string>()(v.AsStr());
    case K::kTuple: {
      if (depth > kMaxNesting) {
        throw ScriptError("RecursionError", "maximum recursion depth exceeded while hashing");
      }
      size_t h = 0x345678;
      for (const Value& item : v.items()) {
        internal::Tick();
        h = CombineHash(h, HashAt(item, depth + 1));
      }
      return h;
    }
    case K::kList:
    case K::kDict:
    case K::kSet:
      throw ScriptError("TypeError", "unhashable type: '" + TypeName(v) + "'");
    default:
      return std::hash<const void*>()(v.identity());
  }
}

// cuts `s` to at most `max_chars` bytes on a code point boundary, marking the cut with "..."
std::string Truncate(std::string s, size_t max_chars) {
  if (s.size() <= max_chars) return s;
  size_t cut = max_chars > 3 ? max_chars - 3 : 0;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "...";
}

std::string SummarizeAt(const Value& v, size_t max_chars, int depth) {
  switch (v.kind()) {
    case Value::Kind::kStr: {
      std::string r = StrRepr(v.AsStr());
      return r.size() <= max_chars ? r : Truncate(r, max_chars - 1) + r.back();
    }
    case Value::Kind::kObject:
      return Truncate(v.AsObject()->Summary(), max_chars);
    case Value::Kind::kSet:
      if (v.AsSet().size() == 0) return "set()";
      [[fallthrough]];
    case Value::Kind::kList:
    case Value::Kind::kTuple:
    case Value::Kind::kDict: {
      bool is_dict = v.is_dict();
      bool braces = is_dict || v.is_set();
      const char* open = v.is_list() ? "[" : braces ? "{" : "(";
      const char* close = v.is_list() ? "]" : braces ? "}" : ")";
      bool empty = is_dict ? v.AsDict().size() == 0 : v.is_set() ? false : v.items().empty();
      // two levels down is enough for a trace, and stops at containers inside themselves
      if (depth >= 2 && !empty) return std::string(open) + "..." + close;
      std::vector<std::string> parts;
      if (is_dict) {
        for (const Dict::Entry* e : v.AsDict().Entries()) {
          parts.push_back(SummarizeAt(e->key, 30, depth + 1) + ": " +
                          SummarizeAt(e->value, 40, depth + 1));
        }
      } else {
        for (const Value& item : v.is_set() ? v.AsSet().Elements() : v.items())
          parts.push_back(SummarizeAt(item, 40, depth + 1));
      }
      std::string text = open;
      std::string cut = "... (" + std::to_string(parts.size()) + " items)" + close;
      for (size_t i = 0; i < parts.size(); ++i) {
        std::string piece = (i > 0 ? ", " : "") + parts[i];
        // leave room to say how many items there were when the rest does not fit
        bool last = i + 1 == parts.size();
        if (text.size() + piece.size() + (last ? 1 : cut.size() + 2) > max_chars) {
          return text + (i > 0 ? ", " : "") + cut;
        }
        text += piece;
      }
      if (v.is_tuple() && parts.size() == 1) text += ",";
      return text + close;
    }
    default:
      return Truncate(Repr(v), max_chars);
  }
}

}  // namespace

StrObject::StrObject(std::string text)
    : text_(std::move(text)), length_(AllAscii(text_) ? text_.size() : utf8::Length(text_)) {}

Value Value::Bool(bool b) {
  Value v;
  v.data_ = b;
  return v;
}

Value Value::Int(int64_t i) {
  Value v;
  v.data_ = i;
  return v;
}

Value Value::Float(double f) {
  Value v;
  v.data_ = f;
  return v;
}

Value Value::Str(std::string s) {
  internal::CheckStringSize(s.size());
  internal::ChargeMemory(s.size());
  Value v;
  v.data_ = std::make_shared<const StrObject>(std::move(s));
  return v;
}

Value Value::NewList(std::vector<Value> items) {
  internal::CheckContainerSize("list", items.size());
  internal::ChargeMemory(items.size() * sizeof(Value));
  auto list = std::make_shared<List>(std::move(items));
  internal::Track(list);
  Value v;
  v.data_ = std::move(list);
  return v;
}

Value Value::NewTuple(std::vector<Value> items) {
  internal::CheckContainerSize("tuple", items.size());
  internal::ChargeMemory(items.size() * sizeof(Value));
  auto tuple = std::make_shared<Tuple>(std::move(items));
  internal::Track(tuple);
  Value v;
  v.data_ = std::move(tuple);
  return v;
}

Value Value::NewDict() {
  auto dict = std::make_shared<Dict>();
  internal::Track(dict);
  Value v;
  v.data_ = std::move(dict);
  return v;
}

Value Value::NewSet() {
  auto set = std::make_shared<Set>();
  internal::Track(set);
  Value v;
  v.data_ = std::move(set);
  return v;
}

Value Value::Object(std::shared_ptr<HostObject> object) {
  Value v;
  v.data_ = std::move(object);
  return v;
}

Value Value::Host(std::shared_ptr<const HostFunction> function) {
  Value v;
  v.data_ = std::move(function);
  return v;
}

Value Value::FromFunction(std::shared_ptr<Function> function) {
  Value v;
  v.data_ = std::move(function);
  return v;
}

Value Value::FromMethod(std::shared_ptr<BoundMethod> method) {
  Value v;
  v.data_ = std::move(method);
  return v;
}

bool Value::is_callable() const {
  return kind() == Kind::kFunction || kind() == Kind::kHostFunction || kind() == Kind::kMethod;
}

int64_t Value::AsInt() const { return is_bool() ? AsBool() : std::get<int64_t>(data_); }

double Value::AsFloat() const {
  return is_float() ? std::get<double>(data_) : static_cast<double>(AsInt());
}

const std::vector<Value>& Value::items() const {
  return is_list() ? AsList().items : AsTuple().items();
}

GcObject* Value::gc_object() const {
  switch (kind()) {
    case Kind::kList:
      return std::get<std::shared_ptr<List>>(data_).get();
    case Kind::kTuple:
      return std::get<std::shared_ptr<Tuple>>(data_).get();
    case Kind::kDict:
      return std::get<std::shared_ptr<Dict>>(data_).get();
    case Kind::kSet:
      return std::get<std::shared_ptr<Set>>(data_).get();
    case Kind::kFunction:
      return std::get<std::shared_ptr<Function>>(data_).get();
    case Kind::kMethod:
      return std::get<std::shared_ptr<BoundMethod>>(data_).get();
    default:
      return nullptr;
  }
}

std::shared_ptr<GcObject> Value::gc_shared() const {
  GcObject* object = gc_object();
  return object ? object->shared_from_this() : nullptr;
}

const void* Value::identity() const {
  return std::visit(
      [](const auto& alternative) -> const void* {
        if constexpr (requires { alternative.get(); }) {
          return alternative.get();
        } else {
          return nullptr;
        }
      },
      data_);
}

const char* BinaryOpSymbol(BinaryOp op) {
  switch (op) {
    case BinaryOp::kAdd:
      return "+";
    case BinaryOp::kSub:
      return "-";
    case BinaryOp::kMul:
      return "*";
    case BinaryOp::kDiv:
      return "/";
    case BinaryOp::kFloorDiv:
      return "//";
    case BinaryOp::kMod:
      return "%";
    case BinaryOp::kPow:
      return "**";
    case BinaryOp::kLShift:
      return "<<";
    case BinaryOp::kRShift:
      return ">>";
    case BinaryOp::kBitAnd:
      return "&";
    case BinaryOp::kBitOr:
      return "|";
    case BinaryOp::kBitXor:
      return "^";
  }
  return "?";
}

List::~List() { internal::ReleaseDeferred(items); }

void List::AppendReferences(std::vector<GcObject*>& out) const {
  for (const Value& v : items) AppendValue(v, out);
}

Tuple::~Tuple() { internal::ReleaseDeferred(items_); }

void Tuple::AppendReferences(std::vector<GcObject*>& out) const {
  for (const Value& v : items_) AppendValue(v, out);
}

Dict::~Dict() { Clear(); }

void Dict::AppendReferences(std::vector<GcObject*>& out) const {
  for (const std::optional<Entry>& slot : slots_) {
    if (!slot) continue;
    AppendValue(slot->key, out);
    AppendValue(slot->value, out);
  }
}

void Dict::ClearReferences() { Clear(); }

const Value* Dict::Find(const Value& key) const { return const_cast<Dict*>(this)->Find(key); }

Value* Dict::Find(const Value& key) {
  auto [begin, end] = index_.equal_range(Hash(key));
  for (auto it = begin; it != end; ++it) {
    std::optional<Entry>& slot = slots_[it->second];
    if (slot && (Identical(slot->key, key) || Equals(slot->key, key))) return &slot->value;
  }
  return nullptr;
}

void Dict::Set(const Value& key, Value value) {
  if (Value* existing = Find(key)) {
    *existing = std::move(value);
    return;
  }
  internal::CheckContainerSize("dict", size_ + 1);
  internal::ChargeMemory(2 * sizeof(Value));
  size_t hash = Hash(key);
  slots_.push_back(Entry{key, std::move(value), hash});
  index_.emplace(hash, slots_.size() - 1);
  ++size_;
  ++version_;
}

bool Dict::Erase(const Value& key) {
  auto [begin, end] = index_.equal_range(Hash(key));
  for (auto it = begin; it != end; ++it) {
    std::optional<Entry>& slot = slots_[it->second];
    if (slot && (Identical(slot->key, key) || Equals(slot->key, key))) {
      std::vector<Value> released{std::move(slot->key), std::move(slot->value)};
      slot.reset();
      index_.erase(it);
      --size_;
      ++version_;
      internal::ReleaseDeferred(released);
      if (slots_.size() > 32 && size_ * 2 < slots_.size()) Compact();
      return true;
    }
  }
  return false;
}

void Dict::Compact() {
  std::vector<std::optional<Entry>> live;
  live.reserve(size_);
  index_.clear();
  for (std::optional<Entry>& slot : slots_) {
    if (!slot) continue;
    index_.emplace(slot->hash, live.size());
    live.push_back(std::move(slot));
  }
  slots_ = std::move(live);
}

void Dict::Clear() {
  std::vector<Value> released;
  released.reserve(2 * size_);
  for (std::optional<Entry>& slot : slots_) {
    if (!slot) continue;
    released.push_back(std::move(slot->key));
    released.push_back(std::move(slot->value));
  }
  slots_.clear();
  index_.clear();
  size_ = 0;
  ++version_;
  internal::ReleaseDeferred(released);
}

std::vector<const Dict::Entry*> Dict::Entries() const {
  std::vector<const Entry*> entries;
  entries.reserve(size_);
  for (const std::optional<Entry>& slot : slots_) {
    if (slot) entries.push_back(&*slot);
  }
  return entries;
}

std::string HostObject::Repr() const {
  std::string text = "<";
  text += TypeName();
  return text + " object>";
}

std::string TypeName(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::kNone:
      return "NoneType";
    case Value::Kind::kBool:
      return "bool";
    case Value::Kind::kInt:
      return "int";
    case Value::Kind::kFloat:
      return "float";
    case Value::Kind::kStr:
      return "str";
    case Value::Kind::kList:
      return "list";
    case Value::Kind::kTuple:
      return "tuple";
    case Value::Kind::kDict:
      return "dict";
    case Value::Kind::kSet:
      return "set";
    case Value::Kind::kFunction:
      return "function";
    case Value::Kind::kHostFunction:
      return internal::BuiltinClassName(v.AsHost()) ? "type" : "builtin_function_or_method";
    case Value::Kind::kMethod:
      return v.AsMethod().unbound ? "method_descriptor" : "builtin_function_or_method";
    case Value::Kind::kObject:
      return v.AsObject()->TypeName();
  }
  return "object";
}

bool Truthy(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::kNone:
      return false;
    case Value::Kind::kBool:
      return v.AsBool();
    case Value::Kind::kInt:
      return v.AsInt() != 0;
    case Value::Kind::kFloat:
      return v.AsFloat() != 0;
    case Value::Kind::kStr:
      return !v.AsStr().empty();
    case Value::Kind::kList:
    case Value::Kind::kTuple:
      return !v.items().empty();
    case Value::Kind::kDict:
      return v.AsDict().size() > 0;
    case Value::Kind::kSet:
      return v.AsSet().size() > 0;
    case Value::Kind::kObject:
      return v.AsObject()->Truthy();
    default:
      return true;
  }
}

std::string Repr(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::kNone:
      return "None";
    case Value::Kind::kBool:
      return v.AsBool() ? "True" : "False";
    case Value::Kind::kInt:
      return std::to_string(v.AsInt());
    case Value::Kind::kFloat:
      return FloatRepr(v.AsFloat());
    case Value::Kind::kStr:
      return StrRepr(v.AsStr());
    case Value::Kind::kList:
    case Value::Kind::kTuple:
    case Value::Kind::kDict:
    case Value::Kind::kSet:
      return ReprWriter().Write(v);
    case Value::Kind::kFunction:
      return "<function " + v.AsFunction().info->name + ">";
    case Value::Kind::kHostFunction:
      if (std::optional<std::string> cls = internal::BuiltinClassName(v.AsHost())) {
        return "<class '" + *cls + "'>";
      }
      return "<built-in function " + v.AsHost().name + ">";
    case Value::Kind::kMethod: {
      const BoundMethod& m = v.AsMethod();
      size_t dot = m.method->name.find('.');
      std::string name = m.method->name.substr(dot + 1);
      if (m.unbound) {
        return "<method '" + name + "' of '" + m.method->name.substr(0, dot) + "' objects>";
      }
      return "<built-in method " + name + " of " + TypeName(m.self) + " object>";
    }
    case Value::Kind::kObject:
      return v.AsObject()->Repr();
  }
  return "?";
}

std::string ToString(const Value& v) {
  if (v.is_str()) return v.AsStr();
  if (v.is_object()) return v.AsObject()->Str();
  return Repr(v);
}

bool Equals(const Value& a, const Value& b) { return EqualsAt(a, b, 0); }

bool Identical(const Value& a, const Value& b) {
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case Value::Kind::kNone:
      return true;
    case Value::Kind::kBool:
      return a.AsBool() == b.AsBool();
    case Value::Kind::kInt:
      return a.AsInt() == b.AsInt();
    case Value::Kind::kFloat:
      return std::bit_cast<uint64_t>(a.AsFloat()) == std::bit_cast<uint64_t>(b.AsFloat());
    case Value::Kind::kStr:
      return a.AsStr() == b.AsStr();
    default:
      return a.identity() == b.identity();
  }
}

size_t Hash(const Value& v) { return HashAt(v, 0); }

std::string Summarize(const Value& v, size_t max_chars) {
  try {
    return SummarizeAt(v, max_chars, 0);
  } catch (const std::exception&) {
    return "<" + TypeName(v) + ">";
  }
}

std::string FloatRepr(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::scientific);
  std::string sci(buf, result.ptr);
  // split "-1.2345e+16" into sign, digits "12345" and exponent 16
  std::string sign;
  size_t pos = 0;
  if (sci[0] == '-') {
    sign = "-";
    pos = 1;
  }
  size_t e = sci.find('e');
  std::string digits;
  for (size_t i = pos; i < e; ++i) {
    if (sci[i] != '.') digits += sci[i];
  }
  int exponent = std::stoi(sci.substr(e + 1));
  int point = exponent + 1;  // digits before the decimal point
  int n = static_cast<int>(digits.size());
  // Python switches to exponent notation outside 1e-4 <= |d| < 1e16
  if (point <= -4 || point > 16) {
    std::string text = sign + digits.substr(0, 1);
    if (n > 1) text += "." + digits.substr(1);
    char exp_buf[16];
    std::snprintf(exp_buf, sizeof exp_buf, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return text + exp_buf;
  }
  if (point <= 0) return sign + "0." + std::string(-point, '0') + digits;
  if (point >= n) return sign + digits + std::string(point - n, '0') + ".0";
  return sign + digits.substr(0, point) + "." + digits.substr(point);
}

std::string StrRepr(std::string_view s) {
  bool has_single = s.find('\'') != std::string_view::npos;
  bool has_double = s.find('"') != std::string_view::npos;
  char quote = has_single && !has_double ? '"' : '\'';
  std::string out(1, quote);
  size_t pos = 0;
  while (pos < s.size()) {
    size_t start = pos;
    uint32_t cp = utf8::Decode(s, pos);
    char buf[16];
    if (cp == '\\') {
      out += "\\\\";
    } else if (cp == static_cast<uint32_t>(quote)) {
      out += '\\';
      out += quote;
    } else if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp < 0x20 || (cp >= 0x7F && cp <= 0xA0) || cp == 0xAD) {
      std::snprintf(buf, sizeof buf, "\\x%02x", cp);
      out += buf;
    } else if ((cp >= 0xD800 && cp <= 0xDFFF) || (cp >= 0x200B && cp <= 0x200F) || cp == 0x2028 ||
               cp == 0x2029 || cp == 0xFEFF) {
      std::snprintf(buf, sizeof buf, "\\u%04x", cp);
      out += buf;
    } else {
      out.append(s.substr(start, pos - start));
    }
  }
  out += quote;
  return out;
}

}  // namespace i2a::script
