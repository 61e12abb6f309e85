// Internal to script/: what Python's operators do on values, with CPython's error messages.
// Arithmetic on 64-bit ints raises OverflowError instead of wrapping; sizes are checked against
// the run's limits before anything big is allocated.
//
//   Value sum = BinaryOperation(BinaryOp::kAdd, Value::Int(1), Value::Float(0.5));  // 1.5
//   Value item = GetItem(list, Value::Int(-1));
//   for (Iterator it(value); std::optional<Value> x = it.Next();) ...
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "i2a/script/ast.h"
#include "i2a/script/value.h"

namespace i2a::script::internal {

// `a op b`; `augmented` words errors for `a op= b`
Value BinaryOperation(BinaryOp op, const Value& a, const Value& b, bool augmented = false);
// `a op= b`: lists extend and repeat in place, everything else as BinaryOperation
Value InPlaceOperation(BinaryOp op, const Value& a, const Value& b);
Value UnaryOperation(UnaryOp op, const Value& v);
// every comparison operator, `in` and `is` included
bool Compare(CompareOp op, const Value& a, const Value& b);
// `item in container`
bool Contains(const Value& container, const Value& item);
// `a < b` for sorting, min and max
bool Less(const Value& a, const Value& b);
// stable merge sort (safe with any comparison, unlike std::sort)
void SortValues(std::vector<Value>& values,
                const std::function<bool(const Value&, const Value&)>& less);

// len(v)
int64_t Length(const Value& v);
Value GetItem(const Value& object, const Value& key);
// object[lower:upper:step], None for an omitted bound
Value GetSlice(const Value& object, const Value& lower, const Value& upper, const Value& step);
void SetItem(const Value& object, const Value& key, Value value);
void SetSlice(const Value& object, const Value& lower, const Value& upper, const Value& step,
              const Value& value);
void DelItem(const Value& object, const Value& key);
void DelSlice(const Value& object, const Value& lower, const Value& upper, const Value& step);

// integer arithmetic that raises OverflowError
int64_t CheckedAdd(int64_t a, int64_t b);
int64_t CheckedMul(int64_t a, int64_t b);
// a float turned into an int (int(), round()), with CPython's errors for nan and inf
int64_t FloatToInt(double d);

// range(start, stop, step): lazy, so range(10**9) costs nothing until iterated
class Range : public HostObject {
 public:
  Range(int64_t start, int64_t stop, int64_t step);
  int64_t start() const { return start_; }
  int64_t step() const { return step_; }
  int64_t size() const { return size_; }
  int64_t At(int64_t i) const { return start_ + i * step_; }
  bool Has(int64_t v) const;

  std::string TypeName() const override { return "range"; }
  std::string Repr() const override;
  std::optional<int64_t> Len() const override { return size_; }
  std::optional<Value> GetItem(const Value& key) const override;
  bool Iterable() const override { return true; }
  bool Truthy() const override { return size_ > 0; }
  bool Equals(const HostObject& other) const override;

 private:
  int64_t start_, stop_, step_, size_;
};

// Walks any iterable as Python's `for` does; every item costs a step. A list is read live (items
// appended during the loop are visited); a dict that changes size raises RuntimeError.
class Iterator {
 public:
  // TypeError "'int' object is not iterable"
  explicit Iterator(Value iterable);
  std::optional<Value> Next();
  // how many items a fresh iterator will yield, when known up front (to refuse huge
  // collections before allocating)
  std::optional<size_t> SizeHint() const;

 private:
  enum class Source { kList, kTuple, kStr, kDict, kSet, kRange, kObject };
  Value iterable_;
  Source source_;
  size_t index_ = 0;
  uint64_t dict_version_ = 0;
  const Range* range_ = nullptr;
  int64_t length_ = 0;
};

// CPython's set algorithms, whose order of visiting decides the order of the result. `s` is a
// set; `other` any iterable (the operators check that both are sets first).
Value SetCopy(const Value& s);
Value SetUnion(const Value& s, const Value& other);
Value SetIntersection(const Value& s, const Value& other);
Value SetDifference(const Value& s, const Value& other);
Value SetSymmetricDifference(const Value& s, const Value& other);
void SetDifferenceUpdate(const Value& s, const Value& other);
void SetSymmetricDifferenceUpdate(const Value& s, const Value& other);
bool SetIsSubset(const Value& s, const Value& other);
bool SetIsSuperset(const Value& s, const Value& other);
bool SetIsDisjoint(const Value& s, const Value& other);

// whether `for x in v` works
bool IsIterable(const Value& v);
// list(iterable)
std::vector<Value> Collect(const Value& iterable);
// d.update(source): a dict, or an iterable of (key, value) pairs
void UpdateDict(Dict& d, const Value& source);

}  // namespace i2a::script::internal
