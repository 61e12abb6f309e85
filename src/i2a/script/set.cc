// Sets as CPython 3.11 builds them (Objects/setobject.c): the same table sizes, probe sequence
// and hashes give the same iteration order, which is what printing a set shows.

#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

#include "i2a/script/function.h"
#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"
#include "i2a/script/value.h"

namespace i2a::script {
namespace {

constexpr size_t kMinSize = 8;
constexpr size_t kLinearProbes = 9;
constexpr int kPerturbShift = 5;

// CPython's numeric hashes reduce modulo the Mersenne prime 2**61 - 1
constexpr int kHashBits = 61;
constexpr uint64_t kHashModulus = (uint64_t{1} << kHashBits) - 1;
constexpr int64_t kHashInf = 314159;
// hash(None) is an address in CPython 3.11; any constant keeps sets of None deterministic
constexpr int64_t kHashNone = 0x5bd1e995;

int64_t NoMinusOne(int64_t h) { return h == -1 ? -2 : h; }

int64_t HashInt(int64_t i) {
  uint64_t magnitude = i < 0 ? 0 - static_cast<uint64_t>(i) : static_cast<uint64_t>(i);
  int64_t h = static_cast<int64_t>(magnitude % kHashModulus);
  return NoMinusOne(i < 0 ? -h : h);
}

// _Py_HashDouble: the hash of the exact rational value, so that hash(2.0) == hash(2)
int64_t HashFloat(double v) {
  if (std::isinf(v)) return v > 0 ? kHashInf : -kHashInf;
  if (std::isnan(v)) return 0;
  int e = 0;
  double m = std::frexp(v, &e);
  int sign = 1;
  if (m < 0) {
    sign = -1;
    m = -m;
  }
  uint64_t x = 0;
  while (m != 0) {
    x = ((x << 28) & kHashModulus) | x >> (kHashBits - 28);
    m *= 268435456.0;  // 2**28
    e -= 28;
    auto y = static_cast<uint64_t>(m);
    m -= static_cast<double>(y);
    x += y;
    if (x >= kHashModulus) x -= kHashModulus;
  }
  e = e >= 0 ? e % kHashBits : kHashBits - 1 - ((-1 - e) % kHashBits);
  x = ((x << e) & kHashModulus) | x >> (kHashBits - e);
  x = x * static_cast<uint64_t>(static_cast<int64_t>(sign));
  return NoMinusOne(static_cast<int64_t>(x));
}

uint64_t Rotl(uint64_t x, int b) { return (x << b) | (x >> (64 - b)); }

void SipRound(uint64_t& v0, uint64_t& v1, uint64_t& v2, uint64_t& v3) {
  v0 += v1;
  v1 = Rotl(v1, 13);
  v1 ^= v0;
  v0 = Rotl(v0, 32);
  v2 += v3;
  v3 = Rotl(v3, 16);
  v3 ^= v2;
  v0 += v3;
  v3 = Rotl(v3, 21);
  v3 ^= v0;
  v2 += v1;
  v1 = Rotl(v1, 17);
  v1 ^= v2;
  v2 = Rotl(v2, 32);
}

// SipHash-1-3 with a zero key (CPython's str hash when PYTHONHASHSEED=0)
uint64_t SipHash13(const std::string& bytes) {
  uint64_t v0 = 0x736f6d6570736575ull, v1 = 0x646f72616e646f6dull;
  uint64_t v2 = 0x6c7967656e657261ull, v3 = 0x7465646279746573ull;
  size_t n = bytes.size();
  size_t full = n / 8 * 8;
  for (size_t i = 0; i < full; i += 8) {
    uint64_t m = 0;
    for (int k = 7; k >= 0; --k) m = (m << 8) | static_cast<unsigned char>(bytes[i + k]);
    v3 ^= m;
    SipRound(v0, v1, v2, v3);
    v0 ^= m;
  }
  uint64_t b = static_cast<uint64_t>(n) << 56;
  for (size_t k = 0; k < n - full; ++k) {
    b |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[full + k])) << (8 * k);
  }
  v3 ^= b;
  SipRound(v0, v1, v2, v3);
  v0 ^= b;
  v2 ^= 0xff;
  for (int i = 0; i < 3; ++i) SipRound(v0, v1, v2, v3);
  return v0 ^ v1 ^ v2 ^ v3;
}

// CPython hashes a str's code points stored in 1, 2 or 4 bytes each (little-endian), the
// narrowest that holds its largest code point
int64_t HashStr(const StrObject& s) {
  if (s.text().empty()) return 0;
  if (s.ascii()) return NoMinusOne(static_cast<int64_t>(SipHash13(s.text())));
  std::vector<uint32_t> points;
  uint32_t widest = 0;
  for (size_t pos = 0; pos < s.text().size();) {
    points.push_back(utf8::Decode(s.text(), pos));
    widest = std::max(widest, points.back());
  }
  size_t width = widest < 0x100 ? 1 : widest < 0x10000 ? 2 : 4;
  std::string units;
  units.reserve(points.size() * width);
  for (uint32_t c : points) {
    for (size_t k = 0; k < width; ++k) units += static_cast<char>((c >> (8 * k)) & 0xff);
  }
  return NoMinusOne(static_cast<int64_t>(SipHash13(units)));
}

// tuplehash: xxHash's mixing of the items' hashes
int64_t HashTuple(const std::vector<Value>& items, int depth);

int64_t HashAt(const Value& v, int depth) {
  switch (v.kind()) {
    case Value::Kind::kNone:
      return kHashNone;
    case Value::Kind::kBool:
    case Value::Kind::kInt:
      return HashInt(v.AsInt());
    case Value::Kind::kFloat: {
      double d = v.AsFloat();
      if (d == std::trunc(d) && std::fabs(d) < 9.2233720368547758e18) {
        return HashInt(static_cast<int64_t>(d));
      }
      return HashFloat(d);
    }
    case Value::Kind::kStr:
      return HashStr(v.AsStrObject());
    case Value::Kind::kTuple:
      return HashTuple(v.items(), depth);
    case Value::Kind::kList:
    case Value::Kind::kDict:
    case Value::Kind::kSet:
      throw ScriptError("TypeError", "unhashable type: '" + TypeName(v) + "'");
    default: {
      // _Py_HashPointer: the address rotated by 4 bits
      auto p = reinterpret_cast<uintptr_t>(v.identity());
      return NoMinusOne(static_cast<int64_t>(std::rotr(static_cast<uint64_t>(p), 4)));
    }
  }
}

int64_t HashTuple(const std::vector<Value>& items, int depth) {
  if (depth > 200) {
    throw ScriptError("RecursionError", "maximum recursion depth exceeded while hashing");
  }
  constexpr uint64_t kPrime1 = 11400714785074694791ull;
  constexpr uint64_t kPrime2 = 14029467366897019727ull;
  constexpr uint64_t kPrime5 = 2870177450012600261ull;
  uint64_t acc = kPrime5;
  for (const Value& item : items) {
    internal::Tick();
    uint64_t lane = static_cast<uint64_t>(HashAt(item, depth + 1));
    acc += lane * kPrime2;
    acc = Rotl(acc, 31);
    acc *= kPrime1;
  }
  acc += items.size() ^ (kPrime5 ^ 3527539ull);
  if (acc == static_cast<uint64_t>(-1)) return 1546275796;
  return static_cast<int64_t>(acc);
}

bool SameKey(const Value& a, const Value& b) { return Identical(a, b) || Equals(a, b); }

// CPython's probe sequence for `hash` in a table of mask + 1 slots: each start slot and the nine
// after it while they fit, then a jump perturbed by the hash's higher bits; the first slot
// `stop` accepts (the table always has an empty one)
template <typename Stop>
size_t Probe(size_t mask, int64_t hash, Stop stop) {
  size_t perturb = static_cast<size_t>(hash);
  size_t i = perturb & mask;
  while (true) {
    size_t probes = i + kLinearProbes <= mask ? kLinearProbes : 0;
    for (size_t j = i; j <= i + probes; ++j) {
      if (stop(j)) return j;
    }
    perturb >>= kPerturbShift;
    i = (i * 5 + 1 + perturb) & mask;
  }
}

}  // namespace

int64_t PyHash(const Value& v) { return HashAt(v, 0); }

Set::~Set() { Clear(); }

void Set::AppendReferences(std::vector<GcObject*>& out) const {
  for (const Slot& slot : slots_) {
    if (GcObject* object = slot.key.gc_object()) out.push_back(object);
  }
}

size_t Set::Lookup(const Value& key, int64_t hash) const {
  return Probe(slots_.size() - 1, hash, [&](size_t j) {
    const Slot& slot = slots_[j];
    return slot.state == SlotState::kEmpty ||
           (slot.state == SlotState::kActive && slot.hash == hash && SameKey(slot.key, key));
  });
}

bool Set::Contains(const Value& key) const {
  return slots_[Lookup(key, PyHash(key))].state == SlotState::kActive;
}

bool Set::Add(const Value& key) { return AddEntry(key, PyHash(key)); }

// set_add_entry: the last removed slot on the probe sequence before its empty slot is reused
// (as CPython 3.11 does, measured), else the empty slot is filled (and the table may grow)
bool Set::AddEntry(const Value& key, int64_t hash) {
  size_t mask = slots_.size() - 1;
  std::optional<size_t> free_slot;
  size_t at = Probe(mask, hash, [&](size_t j) {
    const Slot& slot = slots_[j];
    if (slot.state == SlotState::kDummy) free_slot = j;
    return slot.state == SlotState::kEmpty ||
           (slot.state == SlotState::kActive && slot.hash == hash && SameKey(slot.key, key));
  });
  if (slots_[at].state == SlotState::kActive) return false;
  internal::CheckContainerSize("set", used_ + 1);
  internal::ChargeMemory(sizeof(Slot));
  ++used_;
  slots_[free_slot.value_or(at)] = Slot{key, hash, SlotState::kActive};
  if (free_slot) return true;
  ++fill_;
  if (fill_ * 5 >= mask * 3) Resize(used_ > 50000 ? used_ * 2 : used_ * 4);
  return true;
}

void Set::InsertClean(std::vector<Slot>& table, const Value& key, int64_t hash) {
  size_t at =
      Probe(table.size() - 1, hash, [&](size_t j) { return table[j].state == SlotState::kEmpty; });
  table[at] = Slot{key, hash, SlotState::kActive};
}

void Set::Resize(size_t min_used) {
  size_t size = kMinSize;
  while (size <= min_used) size <<= 1;
  internal::ChargeMemory(size * sizeof(Slot));
  std::vector<Slot> table(size);
  for (Slot& slot : slots_) {
    if (slot.state == SlotState::kActive) InsertClean(table, slot.key, slot.hash);
  }
  std::vector<Value> released;
  for (Slot& slot : slots_) released.push_back(std::move(slot.key));
  slots_ = std::move(table);
  fill_ = used_;
  internal::ReleaseDeferred(released);
}

bool Set::Discard(const Value& key) {
  size_t at = Lookup(key, PyHash(key));
  Slot& slot = slots_[at];
  if (slot.state != SlotState::kActive) return false;
  std::vector<Value> released{std::move(slot.key)};
  slot = Slot{Value(), -1, SlotState::kDummy};
  --used_;
  internal::ReleaseDeferred(released);
  return true;
}

Value Set::Pop() {
  if (used_ == 0) throw ScriptError("KeyError", "'pop from an empty set'");
  size_t i = finger_ & (slots_.size() - 1);
  while (slots_[i].state != SlotState::kActive) i = (i + 1) & (slots_.size() - 1);
  Value key = std::move(slots_[i].key);
  slots_[i] = Slot{Value(), -1, SlotState::kDummy};
  --used_;
  finger_ = i + 1;
  return key;
}

void Set::Clear() {
  std::vector<Value> released;
  released.reserve(used_);
  for (Slot& slot : slots_) {
    if (slot.state == SlotState::kActive) released.push_back(std::move(slot.key));
  }
  slots_ = std::vector<Slot>(kMinSize);
  fill_ = used_ = 0;
  finger_ = 0;
  internal::ReleaseDeferred(released);
}

void Set::Swap(Set& other) {
  std::swap(slots_, other.slots_);
  std::swap(fill_, other.fill_);
  std::swap(used_, other.used_);
  std::swap(finger_, other.finger_);
}

void Set::CompactAfterRemovals() {
  if (fill_ - used_ > (slots_.size() - 1) / 4) Resize(used_ > 50000 ? used_ * 2 : used_ * 4);
}

void Set::Merge(const Set& other) {
  if (&other == this || other.used_ == 0) return;
  internal::CheckContainerSize("set", used_ + other.used_);
  if ((fill_ + other.used_) * 5 >= (slots_.size() - 1) * 3) Resize((used_ + other.used_) * 2);
  bool other_clean = other.fill_ == other.used_;
  if (fill_ == 0 && slots_.size() == other.slots_.size() && other_clean) {
    internal::ChargeMemory(other.slots_.size() * sizeof(Slot));
    slots_ = other.slots_;
    fill_ = used_ = other.used_;
    return;
  }
  if (fill_ == 0) {
    internal::ChargeMemory(other.used_ * sizeof(Slot));
    for (const Slot& slot : other.slots_) {
      if (slot.state == SlotState::kActive) InsertClean(slots_, slot.key, slot.hash);
    }
    fill_ = used_ = other.used_;
    return;
  }
  for (const Slot& slot : other.slots_) {
    internal::Tick();
    if (slot.state == SlotState::kActive) AddEntry(slot.key, slot.hash);
  }
}

void Set::Update(const Value& source) {
  if (source.is_set()) {
    Merge(source.AsSet());
    return;
  }
  if (source.is_dict()) {
    const Dict& d = source.AsDict();
    if ((fill_ + d.size()) * 5 >= (slots_.size() - 1) * 3) Resize((used_ + d.size()) * 2);
    for (const Dict::Entry* e : d.Entries()) {
      internal::Tick();
      AddEntry(e->key, PyHash(e->key));
    }
    return;
  }
  internal::Iterator it(source);
  while (std::optional<Value> x = it.Next()) Add(*x);
}

std::vector<Value> Set::Elements() const {
  std::vector<Value> out;
  out.reserve(used_);
  for (const Slot& slot : slots_) {
    if (slot.state == SlotState::kActive) out.push_back(slot.key);
  }
  return out;
}

namespace internal {
namespace {

// `other` when it is a set, else a new set of its elements
Value AsSetValue(const Value& other) {
  if (other.is_set()) return other;
  Value s = Value::NewSet();
  s.AsSet().Update(other);
  return s;
}

// calls `f` on each element of a set, or each item of another iterable, until it returns false;
// false when it did
template <typename F>
bool EachElement(const Value& iterable, F f) {
  if (iterable.is_set()) {
    for (const Value& x : iterable.AsSet().Elements()) {
      Tick();
      if (!f(x)) return false;
    }
    return true;
  }
  Iterator it(iterable);
  while (std::optional<Value> x = it.Next()) {
    if (!f(*x)) return false;
  }
  return true;
}

// what CPython walks, and the set it looks each element up in, for `s & other` and
// `s.isdisjoint(other)`: the smaller of two sets walked against the larger, or any other
// iterable walked against s
std::pair<const Value*, const Set*> WalkAndProbe(const Value& s, const Value& other) {
  if (other.is_set() && other.AsSet().size() > s.AsSet().size()) return {&s, &other.AsSet()};
  return {&other, &s.AsSet()};
}

// `s -= s` and `s ^= s` empty s
bool ClearedAsItself(const Value& s, const Value& other) {
  if (!Identical(s, other)) return false;
  s.AsSet().Clear();
  return true;
}

}  // namespace

Value SetCopy(const Value& s) {
  Value copy = Value::NewSet();
  copy.AsSet().Update(s);
  return copy;
}

Value SetUnion(const Value& s, const Value& other) {
  Value result = SetCopy(s);
  if (!Identical(s, other)) result.AsSet().Update(other);
  return result;
}

Value SetIntersection(const Value& s, const Value& other) {
  if (Identical(s, other)) return SetCopy(s);
  Value result = Value::NewSet();
  // (not a structured binding: clang 14 cannot capture one)
  std::pair<const Value*, const Set*> walk = WalkAndProbe(s, other);
  const Set* probed = walk.second;
  EachElement(*walk.first, [&](const Value& x) {
    if (probed->Contains(x)) result.AsSet().Add(x);
    return true;
  });
  return result;
}

void SetDifferenceUpdate(const Value& s, const Value& other) {
  if (ClearedAsItself(s, other)) return;
  Value removed = other;
  // a much larger other: only the common elements matter
  if (other.is_set() && (other.AsSet().size() >> 3) > s.AsSet().size()) {
    removed = SetIntersection(s, other);
  }
  EachElement(removed, [&](const Value& x) {
    s.AsSet().Discard(x);
    return true;
  });
  s.AsSet().CompactAfterRemovals();
}

Value SetDifference(const Value& s, const Value& other) {
  std::optional<size_t> other_size;
  if (other.is_set()) other_size = other.AsSet().size();
  if (other.is_dict()) other_size = other.AsDict().size();
  if (!other_size || (s.AsSet().size() >> 2) > *other_size) {
    Value result = SetCopy(s);
    SetDifferenceUpdate(result, other);
    return result;
  }
  Value result = Value::NewSet();
  for (const Value& x : s.AsSet().Elements()) {
    Tick();
    bool in_other = other.is_set() ? other.AsSet().Contains(x) : other.AsDict().Find(x) != nullptr;
    if (!in_other) result.AsSet().Add(x);
  }
  return result;
}

void SetSymmetricDifferenceUpdate(const Value& s, const Value& other) {
  if (ClearedAsItself(s, other)) return;
  Set& set = s.AsSet();
  std::vector<Value> elements;
  if (other.is_dict()) {
    for (const Dict::Entry* e : other.AsDict().Entries()) elements.push_back(e->key);
  } else {
    elements = AsSetValue(other).AsSet().Elements();
  }
  for (const Value& x : elements) {
    Tick();
    if (!set.Discard(x)) set.Add(x);
  }
}

Value SetSymmetricDifference(const Value& s, const Value& other) {
  Value result = Value::NewSet();
  result.AsSet().Update(other);
  SetSymmetricDifferenceUpdate(result, s);
  return result;
}

bool SetIsSubset(const Value& s, const Value& other) {
  Value o = AsSetValue(other);
  if (s.AsSet().size() > o.AsSet().size()) return false;
  return EachElement(s, [&](const Value& x) { return o.AsSet().Contains(x); });
}

bool SetIsSuperset(const Value& s, const Value& other) {
  if (other.is_set()) return SetIsSubset(other, s);
  return EachElement(other, [&](const Value& x) { return s.AsSet().Contains(x); });
}

bool SetIsDisjoint(const Value& s, const Value& other) {
  std::pair<const Value*, const Set*> walk = WalkAndProbe(s, other);
  const Set* probed = walk.second;
  return EachElement(*walk.first, [&](const Value& x) { return !probed->Contains(x); });
}

}  // namespace internal
}  // namespace i2a::script
