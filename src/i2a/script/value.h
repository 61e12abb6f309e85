// Values of the script language: what programs compute with, and what host functions receive
// and return.
//
// A `Value` is None, a bool, a 64-bit int, a float, a str, a list, a tuple, a dict, a set, a
// function (defined by the program, a host function, or a bound method of a built-in type) or an
// opaque host object. Lists and dicts are shared like Python's: copying a Value copies a reference,
// so `a = b; a.append(1)` changes b. Dicts keep insertion order.
//
//   Value list = Value::NewList({Value::Int(1), Value::Str("a")});
//   list.AsList().items.push_back(Value::None());
//   Repr(list);                          // "[1, 'a', None]"
//   Value d = Value::NewDict();
//   d.AsDict().Set(Value::Str("k"), list);
//
// Host objects are C++ classes derived from `HostObject`: the program sees them as opaque values
// of a named type and uses only what the class offers (attributes, len, indexing, iteration).
//
//   class Mask : public HostObject {
//    public:
//     static constexpr const char* kTypeName = "Mask";
//     std::string TypeName() const override { return kTypeName; }
//     std::string Repr() const override { return "<Mask 40x30>"; }
//   };
//   Value m = Value::Object(std::make_shared<Mask>());
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "i2a/script/error.h"

namespace i2a::script {

class List;
class Tuple;
class Dict;
class Set;
class Function;
struct HostFunction;
class BoundMethod;
class HostObject;
class GcObject;

// An immutable string with its length in code points (strings are UTF-8 inside).
class StrObject {
 public:
  explicit StrObject(std::string text);
  const std::string& text() const { return text_; }
  // code points; equal to text().size() when ascii()
  size_t length() const { return length_; }
  bool ascii() const { return length_ == text_.size(); }

 private:
  std::string text_;
  size_t length_;
};

class Value {
 public:
  // in the order of the alternatives of `data_`
  enum class Kind : uint8_t {
    kNone,
    kBool,
    kInt,
    kFloat,
    kStr,
    kList,
    kTuple,
    kDict,
    kSet,
    kFunction,      // defined by the program with def or lambda
    kHostFunction,  // registered by the host, or built in
    kMethod,        // a built-in method bound to its list, dict, str or tuple
    kObject,        // an opaque host object (also modules)
  };

  Value() = default;  // None
  static Value None() { return Value(); }
  static Value Bool(bool b);
  static Value Int(int64_t i);
  static Value Float(double f);
  static Value Str(std::string s);
  static Value NewList(std::vector<Value> items = {});
  static Value NewTuple(std::vector<Value> items = {});
  static Value NewDict();
  static Value NewSet();
  static Value Object(std::shared_ptr<HostObject> object);
  static Value Host(std::shared_ptr<const HostFunction> function);
  static Value FromFunction(std::shared_ptr<Function> function);
  static Value FromMethod(std::shared_ptr<BoundMethod> method);

  Kind kind() const { return static_cast<Kind>(data_.index()); }
  bool is_none() const { return kind() == Kind::kNone; }
  bool is_bool() const { return kind() == Kind::kBool; }
  bool is_int() const { return kind() == Kind::kInt; }
  bool is_float() const { return kind() == Kind::kFloat; }
  bool is_str() const { return kind() == Kind::kStr; }
  bool is_list() const { return kind() == Kind::kList; }
  bool is_tuple() const { return kind() == Kind::kTuple; }
  bool is_dict() const { return kind() == Kind::kDict; }
  bool is_set() const { return kind() == Kind::kSet; }
  bool is_object() const { return kind() == Kind::kObject; }
  // bool or int: what Python accepts as an integer
  bool is_integer() const { return is_bool() || is_int(); }
  // bool, int or float
  bool is_number() const { return is_integer() || is_float(); }
  bool is_callable() const;

  bool AsBool() const { return std::get<bool>(data_); }
  // bool or int
  int64_t AsInt() const;
  // bool, int or float
  double AsFloat() const;
  const std::string& AsStr() const { return AsStrObject().text(); }
  const StrObject& AsStrObject() const {
    return *std::get<std::shared_ptr<const StrObject>>(data_);
  }
  List& AsList() const { return *std::get<std::shared_ptr<List>>(data_); }
  const Tuple& AsTuple() const { return *std::get<std::shared_ptr<Tuple>>(data_); }
  Dict& AsDict() const { return *std::get<std::shared_ptr<Dict>>(data_); }
  Set& AsSet() const { return *std::get<std::shared_ptr<Set>>(data_); }
  Function& AsFunction() const { return *std::get<std::shared_ptr<Function>>(data_); }
  const HostFunction& AsHost() const {
    return *std::get<std::shared_ptr<const HostFunction>>(data_);
  }
  const BoundMethod& AsMethod() const { return *std::get<std::shared_ptr<BoundMethod>>(data_); }
  const std::shared_ptr<HostObject>& AsObject() const {
    return std::get<std::shared_ptr<HostObject>>(data_);
  }
  const std::shared_ptr<const HostFunction>& host_ptr() const {
    return std::get<std::shared_ptr<const HostFunction>>(data_);
  }
  // the object as T, or null when it is not an object of that class
  template <typename T>
  std::shared_ptr<T> ObjectAs() const {
    return is_object() ? std::dynamic_pointer_cast<T>(AsObject()) : nullptr;
  }
  // the items of a list or a tuple
  const std::vector<Value>& items() const;

  // the container behind a list, tuple, dict, set, function or method, for the cycle collector
  GcObject* gc_object() const;
  std::shared_ptr<GcObject> gc_shared() const;
  // address of the shared part (containers, functions, objects), null for scalars
  const void* identity() const;

 private:
  std::variant<std::monostate, bool, int64_t, double, std::shared_ptr<const StrObject>,
               std::shared_ptr<List>, std::shared_ptr<Tuple>, std::shared_ptr<Dict>,
               std::shared_ptr<Set>, std::shared_ptr<Function>, std::shared_ptr<const HostFunction>,
               std::shared_ptr<BoundMethod>, std::shared_ptr<HostObject>>
      data_;
};

// The binary operators, also offered to host objects that want arithmetic.
enum class BinaryOp {
  kAdd,
  kSub,
  kMul,
  kDiv,
  kFloorDiv,
  kMod,
  kPow,
  kLShift,
  kRShift,
  kBitAnd,
  kBitOr,
  kBitXor,
};
// "+", "//", ...
const char* BinaryOpSymbol(BinaryOp op);

// A container the cycle collector can see into (lists, tuples, dicts, scopes, functions).
class GcObject : public std::enable_shared_from_this<GcObject> {
 public:
  virtual ~GcObject() = default;
  // the containers this one holds references to, one entry per reference
  virtual void AppendReferences(std::vector<GcObject*>& out) const = 0;
  // drops every reference this container holds (it is garbage in a cycle)
  virtual void ClearReferences() = 0;
};

class List : public GcObject {
 public:
  List() = default;
  explicit List(std::vector<Value> values) : items(std::move(values)) {}
  ~List() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override { items.clear(); }

  std::vector<Value> items;
};

class Tuple : public GcObject {
 public:
  explicit Tuple(std::vector<Value> values) : items_(std::move(values)) {}
  ~Tuple() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override { items_.clear(); }
  const std::vector<Value>& items() const { return items_; }

 private:
  std::vector<Value> items_;
};

// An insertion-ordered hash map. Keys are hashable values (None, bool, int, float, str, tuples
// of those, functions and host objects by identity); 1, 1.0 and True are the same key.
class Dict : public GcObject {
 public:
  struct Entry {
    Value key;
    Value value;
    size_t hash;
  };
  ~Dict() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override;

  size_t size() const { return size_; }
  // null when absent; throws TypeError for an unhashable key
  const Value* Find(const Value& key) const;
  Value* Find(const Value& key);
  void Set(const Value& key, Value value);
  // false when absent
  bool Erase(const Value& key);
  void Clear();
  // live entries in insertion order
  std::vector<const Entry*> Entries() const;
  // slots for iteration that notices changes: entries may be empty (erased) slots
  size_t slot_count() const { return slots_.size(); }
  const std::optional<Entry>& slot(size_t i) const { return slots_[i]; }
  // changes whenever a key is added or removed
  uint64_t version() const { return version_; }

 private:
  void Compact();
  std::vector<std::optional<Entry>> slots_;
  std::unordered_multimap<size_t, size_t> index_;  // hash -> slot
  size_t size_ = 0;
  uint64_t version_ = 0;
};

// A set laid out as CPython lays its sets out (open addressing with CPython's probe sequence,
// growth and hashes: `PyHash`), so that a set iterates, and prints, in the order CPython's does:
// `{3, 1, 2}` prints as {1, 2, 3}, `{'b', 'a'}` as CPython prints it with PYTHONHASHSEED=0.
// Elements are hashable values (Hash's rules); 1, 1.0 and True are the same element.
class Set : public GcObject {
 public:
  ~Set() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override { Clear(); }

  size_t size() const { return used_; }
  // these throw TypeError for an unhashable element
  bool Contains(const Value& key) const;
  // false when it was there already (the element kept is the first one added)
  bool Add(const Value& key);
  // false when absent
  bool Discard(const Value& key);
  // removes and returns an element, as set.pop() does; KeyError when empty
  Value Pop();
  void Clear();
  // adds every element of `source`: another set (CPython's merge), a dict's keys or any iterable
  void Update(const Value& source);
  // the elements in iteration order
  std::vector<Value> Elements() const;
  // slots for iteration: a slot may be empty
  size_t slot_count() const { return slots_.size(); }
  const Value* slot(size_t i) const {
    return slots_[i].state == SlotState::kActive ? &slots_[i].key : nullptr;
  }
  // swaps the contents (what CPython does for `a &= b`)
  void Swap(Set& other);
  // rebuilds the table when more than a quarter of it is removed elements, as CPython does
  // after difference_update
  void CompactAfterRemovals();

 private:
  enum class SlotState : uint8_t { kEmpty, kActive, kDummy };
  struct Slot {
    Value key;
    int64_t hash = 0;
    SlotState state = SlotState::kEmpty;
  };
  // the slot holding `key`, or the empty slot that ends its probe sequence
  size_t Lookup(const Value& key, int64_t hash) const;
  bool AddEntry(const Value& key, int64_t hash);
  void Resize(size_t min_used);
  void Merge(const Set& other);
  static void InsertClean(std::vector<Slot>& table, const Value& key, int64_t hash);

  std::vector<Slot> slots_ = std::vector<Slot>(8);
  size_t fill_ = 0;    // active and dummy slots
  size_t used_ = 0;    // active slots
  size_t finger_ = 0;  // where pop() looks first
};

// CPython 3.11's hash(v) for None (a constant here), bool, int, float, str (SipHash-1-3 with
// the key PYTHONHASHSEED=0 gives), tuples of those, and functions and objects by identity;
// TypeError for list, dict and set
int64_t PyHash(const Value& v);

// A program's object of a type defined by the host (images, masks, locations, modules, ...).
// The interpreter never looks inside; it uses only these hooks. Attribute names starting with
// '_' never reach GetAttr. An object that keeps Values the program gave it (lists, dicts) hides
// them from the cycle collector: a cycle through it is not broken, so keep what you need as C++
// data instead.
class HostObject {
 public:
  virtual ~HostObject() = default;
  // the type name programs see in messages: "'Mask' object has no attribute 'x'"
  virtual std::string TypeName() const = 0;
  // what repr() shows; by default "<Mask object>"
  virtual std::string Repr() const;
  // what str() and print() show; by default Repr()
  virtual std::string Str() const { return Repr(); }
  // a short text for traces; by default Repr()
  virtual std::string Summary() const { return Repr(); }
  // `obj.name`, or nullopt when there is no such attribute (AttributeError)
  virtual std::optional<Value> GetAttr(std::string_view name) const { return std::nullopt; }
  // len(obj), or nullopt when it has none (TypeError)
  virtual std::optional<int64_t> Len() const { return std::nullopt; }
  // obj[key], or nullopt when it is not subscriptable; throw HostError("IndexError", ...) or
  // ("KeyError", ...) for a bad key
  virtual std::optional<Value> GetItem(const Value& key) const { return std::nullopt; }
  // whether `for x in obj` works; it visits GetItem(0) .. GetItem(Len() - 1)
  virtual bool Iterable() const { return false; }
  virtual bool Truthy() const { return true; }
  // `==`; by default identity. Objects hash by identity, so keep Equals consistent with it
  // if they are used as dict keys.
  virtual bool Equals(const HostObject& other) const { return this == &other; }
  // `self op other` (or `other op self` when `reflected`), nullopt when not supported
  virtual std::optional<Value> Arithmetic(BinaryOp op, const Value& other, bool reflected) const {
    return std::nullopt;
  }
  // `-self`, nullopt when not supported
  virtual std::optional<Value> Negate() const { return std::nullopt; }
};

// Python's name of the value's type: 'int', 'NoneType', 'list', 'function', 'Mask', ...
std::string TypeName(const Value& v);
// Python's truthiness
bool Truthy(const Value& v);
// repr(v): "'a'", "[1, 2]", "{'k': (1,)}"; a list inside itself prints as [...]
std::string Repr(const Value& v);
// str(v): the text itself for a str, HostObject::Str() for an object, else repr
std::string ToString(const Value& v);
// deep `==` (1 == 1.0 == True, lists and dicts element-wise)
bool Equals(const Value& a, const Value& b);
// `is`: the same object (scalars: the same value)
bool Identical(const Value& a, const Value& b);
// hash consistent with Equals; throws TypeError "unhashable type: 'list'"
size_t Hash(const Value& v);
// a short one-line description for traces (long strings and lists cut), never throws
std::string Summarize(const Value& v, size_t max_chars = 80);

// Python's repr of a float: shortest text that reads back the same ("0.1", "1e+16", "inf")
std::string FloatRepr(double d);
// Python's repr of a str, in single quotes unless the text holds a single quote only
std::string StrRepr(std::string_view s);

}  // namespace i2a::script
