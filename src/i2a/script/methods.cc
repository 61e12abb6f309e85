#include "i2a/script/methods.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "i2a/script/builtins.h"
#include "i2a/script/format.h"
#include "i2a/script/function.h"
#include "i2a/script/host.h"
#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"

namespace i2a::script::internal {
namespace {

using MethodTable = std::unordered_map<std::string, std::shared_ptr<const HostFunction>>;

ScriptError TypeError(const std::string& message) { return ScriptError("TypeError", message); }
ScriptError ValueError(const std::string& message) { return ScriptError("ValueError", message); }

const std::string& Self(const Args& a) { return a.self().AsStr(); }
std::vector<Value>& Items(const Args& a) { return a.self().AsList().items; }

// a str argument; `message` is CPython's for any other type, with %s for that type's name
const std::string& StrArg(const Args& a, size_t i, const char* message) {
  if (!a[i].is_str()) {
    std::string text = message;
    size_t at = text.find("%s");
    if (at != std::string::npos) text.replace(at, 2, TypeName(a[i]));
    throw TypeError(text);
  }
  return a[i].AsStr();
}

int64_t IntArg(const Args& a, size_t i) {
  if (!a[i].is_integer()) {
    throw TypeError("'" + TypeName(a[i]) + "' object cannot be interpreted as an integer");
  }
  return a[i].AsInt();
}

// ---- str

bool IsSpace(uint32_t c) {
  return c == ' ' || (c >= '\t' && c <= '\r') || (c >= 0x1C && c <= 0x1F) || c == 0x85 ||
         c == 0xA0 || (c >= 0x2000 && c <= 0x200A) || c == 0x2028 || c == 0x2029 || c == 0x202F ||
         c == 0x205F || c == 0x3000;
}

std::vector<uint32_t> CodePoints(const std::string& s) {
  std::vector<uint32_t> out;
  for (size_t pos = 0; pos < s.size();) out.push_back(utf8::Decode(s, pos));
  return out;
}

size_t CodePointIndex(const std::string& s, size_t byte_offset) {
  return utf8::Length(std::string_view(s).substr(0, byte_offset));
}

Value NewStr(std::string s) { return Value::Str(std::move(s)); }

// the bytes [begin, end) of s[start:end] with Python's index clamping, for find() and friends
std::pair<size_t, size_t> ByteRange(const Value& self, const Value& start, const Value& end) {
  const StrObject& s = self.AsStrObject();
  int64_t n = static_cast<int64_t>(s.length());
  auto clamp = [&](const Value& v, int64_t fallback) {
    if (v.is_none()) return fallback;
    if (!v.is_integer()) {
      throw TypeError("slice indices must be integers or None or have an __index__ method");
    }
    int64_t i = v.AsInt();
    if (i < 0) i = std::max<int64_t>(i + n, 0);
    return std::min(i, n);
  };
  int64_t b = clamp(start, 0);
  int64_t e = std::max(clamp(end, n), b);
  if (s.ascii()) return {static_cast<size_t>(b), static_cast<size_t>(e)};
  std::vector<size_t> offsets = utf8::Offsets(s.text());
  return {offsets[b], offsets[e]};
}

// find / rfind / index / rindex: a code point index, or -1
int64_t Find(const Args& a, bool from_right) {
  const std::string& s = Self(a);
  const std::string& sub = StrArg(a, 0, "must be str, not %s");
  auto [begin, end] = ByteRange(a.self(), a[1], a[2]);
  if (sub.size() > end - begin) return -1;
  std::string_view window = std::string_view(s).substr(begin, end - begin);
  size_t found = from_right ? window.rfind(sub) : window.find(sub);
  if (found == std::string_view::npos) return -1;
  return static_cast<int64_t>(CodePointIndex(s, begin + found));
}

Value Count(const Args& a) {
  const std::string& sub = StrArg(a, 0, "must be str, not %s");
  auto [begin, end] = ByteRange(a.self(), a[1], a[2]);
  std::string_view window = std::string_view(Self(a)).substr(begin, end - begin);
  if (sub.empty()) return Value::Int(static_cast<int64_t>(utf8::Length(window)) + 1);
  int64_t n = 0;
  for (size_t pos = window.find(sub); pos != std::string_view::npos;
       pos = window.find(sub, pos + sub.size())) {
    Tick();
    ++n;
  }
  return Value::Int(n);
}

Value AffixTest(const Args& a, bool prefix) {
  auto [begin, end] = ByteRange(a.self(), a[1], a[2]);
  std::string_view window = std::string_view(Self(a)).substr(begin, end - begin);
  auto test = [&](const Value& v) {
    if (!v.is_str()) {
      throw TypeError(std::string(prefix ? "startswith" : "endswith") +
                      " first arg must be str or a tuple of str, not " + TypeName(v));
    }
    return prefix ? window.starts_with(v.AsStr()) : window.ends_with(v.AsStr());
  };
  if (a[0].is_tuple()) {
    for (const Value& v : a[0].items()) {
      if (test(v)) return Value::Bool(true);
    }
    return Value::Bool(false);
  }
  return Value::Bool(test(a[0]));
}

// simple case mapping: ASCII, Latin-1, Latin Extended-A, Greek and Cyrillic letters
uint32_t ToUpper(uint32_t c) {
  if (c < 0x80) return static_cast<uint32_t>(std::toupper(static_cast<int>(c)));
  if (c == 0xFF) return 0x178;
  if (c == 0x3C2) return 0x3A3;
  if ((c >= 0xE0 && c <= 0xFE && c != 0xF7) || (c >= 0x3B1 && c <= 0x3CB) ||
      (c >= 0x430 && c <= 0x44F)) {
    return c - 0x20;
  }
  if (c >= 0x450 && c <= 0x45F) return c - 0x50;
  if (c >= 0x100 && c <= 0x17F && c != 0x130 && c != 0x131 && c != 0x138 && c != 0x149 &&
      c != 0x17F && ((c < 0x139 || (c > 0x148 && c < 0x179)) ? (c & 1) : !(c & 1))) {
    return c - 1;
  }
  return c;
}

uint32_t ToLower(uint32_t c) {
  if (c < 0x80) return static_cast<uint32_t>(std::tolower(static_cast<int>(c)));
  if (c == 0x178) return 0xFF;
  if ((c >= 0xC0 && c <= 0xDE && c != 0xD7) || (c >= 0x391 && c <= 0x3AB && c != 0x3A2) ||
      (c >= 0x410 && c <= 0x42F)) {
    return c + 0x20;
  }
  if (c >= 0x400 && c <= 0x40F) return c + 0x50;
  if (c >= 0x100 && c <= 0x17F && c != 0x130 && c != 0x131 && c != 0x138 && c != 0x149 &&
      c != 0x17F && c != 0x178 && ((c < 0x139 || (c > 0x148 && c < 0x179)) ? !(c & 1) : (c & 1))) {
    return c + 1;
  }
  return c;
}

constexpr uint32_t kSharpS = 0xDF;  // ß, lowercase, whose upper case is "SS"

bool IsCased(uint32_t c) { return ToUpper(c) != c || ToLower(c) != c || c == kSharpS; }

// c in upper case (`title`: title case, where ß is "Ss")
void AppendUpper(std::string& out, uint32_t c, bool title = false) {
  if (c == kSharpS) {
    out += title ? "Ss" : "SS";
  } else {
    utf8::Append(out, ToUpper(c));
  }
}

std::string MapCase(const std::string& s, uint32_t (*f)(uint32_t)) {
  std::string out;
  out.reserve(s.size());
  for (size_t pos = 0; pos < s.size();) utf8::Append(out, f(utf8::Decode(s, pos)));
  return out;
}

std::string Upper(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t pos = 0; pos < s.size();) AppendUpper(out, utf8::Decode(s, pos));
  return out;
}

bool IsDigit(uint32_t c) { return c >= '0' && c <= '9'; }
// letters: ASCII, and beyond it the scripts the case mapping knows plus CJK, kana and hangul
bool IsAlpha(uint32_t c) {
  if (c < 0x80) return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  if (c == 0xAA || c == 0xB5 || c == 0xBA || (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7)) {
    return true;
  }
  return ToUpper(c) != c || ToLower(c) != c || (c >= 0x3040 && c <= 0x30FF) ||
         (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0xAC00 && c <= 0xD7A3);
}
bool IsAlnum(uint32_t c) { return IsDigit(c) || IsAlpha(c); }

Value Title(const Args& a) {
  std::string out;
  bool previous_cased = false;
  for (uint32_t c : CodePoints(Self(a))) {
    bool cased = IsCased(c);
    if (cased && !previous_cased) {
      AppendUpper(out, c, true);
    } else {
      utf8::Append(out, cased ? ToLower(c) : c);
    }
    previous_cased = cased;
  }
  return NewStr(std::move(out));
}

// the first character in title case, the rest in lower case
Value Capitalize(const Args& a) {
  const std::string& s = Self(a);
  std::string out;
  size_t pos = 0;
  if (!s.empty()) AppendUpper(out, utf8::Decode(s, pos), true);
  return NewStr(out + MapCase(s.substr(pos), ToLower));
}

// whether every code point passes `test` (false for the empty string)
Value AllChars(const Args& a, bool (*test)(uint32_t)) {
  const std::string& s = Self(a);
  if (s.empty()) return Value::Bool(false);
  for (size_t pos = 0; pos < s.size();) {
    if (!test(utf8::Decode(s, pos))) return Value::Bool(false);
  }
  return Value::Bool(true);
}

// isupper / islower: some cased character, and none of the other case
Value CaseTest(const Args& a, bool upper) {
  bool cased = false;
  for (unsigned char c : Self(a)) {
    if (std::isupper(c) && c < 0x80) {
      if (!upper) return Value::Bool(false);
      cased = true;
    } else if (std::islower(c) && c < 0x80) {
      if (upper) return Value::Bool(false);
      cased = true;
    }
  }
  return Value::Bool(cased);
}

// strip / lstrip / rstrip
Value Strip(const Args& a, bool left, bool right) {
  std::vector<uint32_t> chars;
  if (!a[0].is_none() && !a[0].is_str()) {
    const char* name = left && right ? "strip" : left ? "lstrip" : "rstrip";
    throw TypeError(std::string(name) + " arg must be None or str");
  }
  if (!a[0].is_none()) chars = CodePoints(a[0].AsStr());
  auto strip = [&](uint32_t c) {
    return a[0].is_none() ? IsSpace(c) : std::find(chars.begin(), chars.end(), c) != chars.end();
  };
  const std::string& s = Self(a);
  std::vector<size_t> offsets = utf8::Offsets(s);
  size_t first = 0, last = offsets.size() - 1;  // code point range [first, last)
  auto at = [&](size_t i) {
    size_t pos = offsets[i];
    return utf8::Decode(s, pos);
  };
  while (left && first < last && strip(at(first))) ++first;
  while (right && last > first && strip(at(last - 1))) --last;
  return NewStr(s.substr(offsets[first], offsets[last] - offsets[first]));
}

void AddPiece(std::vector<Value>& pieces, std::string piece) {
  CheckContainerSize("list", pieces.size() + 1);
  pieces.push_back(NewStr(std::move(piece)));
}

std::vector<Value> SplitWhitespace(const std::string& s, int64_t maxsplit) {
  std::vector<Value> pieces;
  std::vector<size_t> offsets = utf8::Offsets(s);
  auto space_at = [&](size_t i) {
    size_t pos = offsets[i];
    return IsSpace(utf8::Decode(s, pos));
  };
  size_t n = offsets.size() - 1, i = 0;
  while (true) {
    while (i < n && space_at(i)) ++i;
    if (i >= n) break;
    if (maxsplit >= 0 && static_cast<int64_t>(pieces.size()) >= maxsplit) {
      size_t end = n;
      while (end > i && space_at(end - 1)) --end;
      AddPiece(pieces, s.substr(offsets[i], offsets[end] - offsets[i]));
      break;
    }
    size_t start = i;
    while (i < n && !space_at(i)) ++i;
    AddPiece(pieces, s.substr(offsets[start], offsets[i] - offsets[start]));
  }
  return pieces;
}

Value Split(const Args& a, bool from_right) {
  const std::string& s = Self(a);
  int64_t maxsplit = IntArg(a, 1);
  if (a[0].is_none()) {
    if (!from_right || maxsplit < 0) return Value::NewList(SplitWhitespace(s, maxsplit));
    // rsplit with a limit: split the reversed text, then reverse back
    std::vector<uint32_t> cps = CodePoints(s);
    std::string reversed;
    for (auto it = cps.rbegin(); it != cps.rend(); ++it) utf8::Append(reversed, *it);
    std::vector<Value> pieces = SplitWhitespace(reversed, maxsplit);
    std::reverse(pieces.begin(), pieces.end());
    for (Value& p : pieces) {
      std::vector<uint32_t> pc = CodePoints(p.AsStr());
      std::string back;
      for (auto it = pc.rbegin(); it != pc.rend(); ++it) utf8::Append(back, *it);
      p = NewStr(std::move(back));
    }
    return Value::NewList(std::move(pieces));
  }
  const std::string& sep = StrArg(a, 0, "must be str or None, not %s");
  if (sep.empty()) throw ValueError("empty separator");
  std::vector<Value> pieces;
  if (!from_right) {
    size_t start = 0;
    for (size_t pos = s.find(sep); pos != std::string::npos; pos = s.find(sep, start)) {
      if (maxsplit >= 0 && static_cast<int64_t>(pieces.size()) >= maxsplit) break;
      AddPiece(pieces, s.substr(start, pos - start));
      start = pos + sep.size();
    }
    AddPiece(pieces, s.substr(start));
    return Value::NewList(std::move(pieces));
  }
  size_t end = s.size();
  while (maxsplit < 0 || static_cast<int64_t>(pieces.size()) < maxsplit) {
    if (end < sep.size()) break;
    size_t pos = s.rfind(sep, end - sep.size());
    if (pos == std::string::npos) break;
    AddPiece(pieces, s.substr(pos + sep.size(), end - pos - sep.size()));
    end = pos;
  }
  AddPiece(pieces, s.substr(0, end));
  std::reverse(pieces.begin(), pieces.end());
  return Value::NewList(std::move(pieces));
}

Value SplitLines(const Args& a) {
  const std::string& s = Self(a);
  bool keep = Truthy(a[0]);
  std::vector<Value> pieces;
  size_t start = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c != '\n' && c != '\r' && c != '\v' && c != '\f' && !(c >= 0x1C && c <= 0x1E)) continue;
    size_t end = i;
    if (c == '\r' && i + 1 < s.size() && s[i + 1] == '\n') ++i;
    AddPiece(pieces, s.substr(start, (keep ? i + 1 : end) - start));
    start = i + 1;
  }
  if (start < s.size()) AddPiece(pieces, s.substr(start));
  return Value::NewList(std::move(pieces));
}

Value Join(const Args& a) {
  const std::string& sep = Self(a);
  if (!IsIterable(a[0])) throw TypeError("can only join an iterable");
  std::vector<Value> items = Collect(a[0]);
  size_t total = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    if (!items[i].is_str()) {
      throw TypeError("sequence item " + std::to_string(i) + ": expected str instance, " +
                      TypeName(items[i]) + " found");
    }
    total += items[i].AsStr().size() + (i > 0 ? sep.size() : 0);
  }
  CheckStringSize(total);
  std::string out;
  out.reserve(total);
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i].AsStr();
  }
  return NewStr(std::move(out));
}

Value Replace(const Args& a) {
  const std::string& s = Self(a);
  const std::string& old_text = StrArg(a, 0, "replace() argument 1 must be str, not %s");
  const std::string& new_text = StrArg(a, 1, "replace() argument 2 must be str, not %s");
  int64_t count = IntArg(a, 2);
  // where the replacements go (byte offsets), counted first so the size is checked up front
  std::vector<size_t> at;
  if (old_text.empty()) {
    std::vector<size_t> offsets = utf8::Offsets(s);
    at = offsets;
  } else {
    for (size_t pos = s.find(old_text); pos != std::string::npos;
         pos = s.find(old_text, pos + old_text.size())) {
      at.push_back(pos);
    }
  }
  if (count >= 0 && static_cast<size_t>(count) < at.size()) at.resize(static_cast<size_t>(count));
  CheckStringSize(s.size() + at.size() * new_text.size() - at.size() * old_text.size());
  std::string out;
  size_t start = 0;
  for (size_t pos : at) {
    out.append(s, start, pos - start);
    out += new_text;
    start = pos + old_text.size();
  }
  out.append(s, std::min(start, s.size()), std::string::npos);
  return NewStr(std::move(out));
}

// ljust / rjust / center / zfill
Value Justify(const Args& a, char how) {
  const std::string& s = Self(a);
  int64_t width = IntArg(a, 0);
  std::string fill = " ";
  if (how != 'z') {
    fill = StrArg(a, 1, "The fill character must be a unicode character, not %s");
    if (utf8::Length(fill) != 1) {
      throw TypeError("The fill character must be exactly one character long");
    }
  }
  int64_t length = static_cast<int64_t>(a.self().AsStrObject().length());
  if (width <= length) return a.self();
  int64_t margin = width - length;
  CheckStringSize(static_cast<size_t>(margin));  // first, so the product below cannot wrap
  CheckStringSize(s.size() + static_cast<size_t>(margin) * fill.size());
  auto repeat = [&](int64_t n, const std::string& f) {
    std::string out;
    for (int64_t i = 0; i < n; ++i) out += f;
    return out;
  };
  switch (how) {
    case 'l':
      return NewStr(s + repeat(margin, fill));
    case 'r':
      return NewStr(repeat(margin, fill) + s);
    case 'c': {
      // CPython's split of an odd margin
      int64_t left = margin / 2 + (margin & width & 1);
      return NewStr(repeat(left, fill) + s + repeat(margin - left, fill));
    }
    default: {
      size_t sign = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
      return NewStr(s.substr(0, sign) + repeat(margin, "0") + s.substr(sign));
    }
  }
}

Value Partition(const Args& a, bool from_right) {
  const std::string& s = Self(a);
  const std::string& sep = StrArg(a, 0, "must be str, not %s");
  if (sep.empty()) throw ValueError("empty separator");
  size_t pos = from_right ? s.rfind(sep) : s.find(sep);
  if (pos == std::string::npos) {
    return from_right ? Value::NewTuple({NewStr(""), NewStr(""), a.self()})
                      : Value::NewTuple({a.self(), NewStr(""), NewStr("")});
  }
  return Value::NewTuple(
      {NewStr(s.substr(0, pos)), NewStr(sep), NewStr(s.substr(pos + sep.size()))});
}

Value StrFormat(const Args& a) { return NewStr(FormatString(Self(a), a.rest(), a.keywords())); }

// ---- list

void Grow(const std::vector<Value>& items, size_t added) {
  CheckContainerSize("list", items.size() + added);
  ChargeMemory(added * sizeof(Value));
}

Value Append(const Args& a) {
  Grow(Items(a), 1);
  Items(a).push_back(a[0]);
  return Value();
}

Value Extend(const Args& a) {
  std::vector<Value> extra = Collect(a[0]);
  Grow(Items(a), extra.size());
  Items(a).insert(Items(a).end(), extra.begin(), extra.end());
  return Value();
}

Value Insert(const Args& a) {
  std::vector<Value>& items = Items(a);
  int64_t n = static_cast<int64_t>(items.size());
  int64_t i = IntArg(a, 0);
  if (i < 0) i = std::max<int64_t>(i + n, 0);
  i = std::min(i, n);
  Grow(items, 1);
  items.insert(items.begin() + i, a[1]);
  return Value();
}

Value Pop(const Args& a) {
  std::vector<Value>& items = Items(a);
  int64_t i = IntArg(a, 0);
  if (items.empty()) throw ScriptError("IndexError", "pop from empty list");
  int64_t n = static_cast<int64_t>(items.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw ScriptError("IndexError", "pop index out of range");
  Value v = std::move(items[i]);
  items.erase(items.begin() + i);
  return v;
}

// the index of `value` in items[start:stop], or -1
int64_t IndexOf(const std::vector<Value>& items, const Value& value, int64_t start, int64_t stop) {
  int64_t n = static_cast<int64_t>(items.size());
  if (start < 0) start = std::max<int64_t>(start + n, 0);
  if (stop < 0) stop = std::max<int64_t>(stop + n, 0);
  for (int64_t i = start; i < std::min(stop, static_cast<int64_t>(items.size())); ++i) {
    Tick();
    if (Identical(items[i], value) || Equals(items[i], value)) return i;
  }
  return -1;
}

Value SequenceIndex(const Args& a) {
  for (size_t k = 1; k <= 2; ++k) {
    if (!a[k].is_integer()) {
      throw TypeError("slice indices must be integers or have an __index__ method");
    }
  }
  int64_t i = IndexOf(a.self().items(), a[0], a[1].AsInt(), a[2].AsInt());
  if (i < 0) {
    if (a.self().is_list()) throw ValueError(Repr(a[0]) + " is not in list");
    throw ValueError("tuple.index(x): x not in tuple");
  }
  return Value::Int(i);
}

Value SequenceCount(const Args& a) {
  int64_t n = 0;
  for (const Value& v : a.self().items()) {
    Tick();
    if (Identical(v, a[0]) || Equals(v, a[0])) ++n;
  }
  return Value::Int(n);
}

Value Remove(const Args& a) {
  std::vector<Value>& items = Items(a);
  int64_t i = IndexOf(items, a[0], 0, static_cast<int64_t>(items.size()));
  if (i < 0) throw ValueError("list.remove(x): x not in list");
  Value removed = std::move(items[i]);
  items.erase(items.begin() + i);
  return Value();
}

Value Sort(const Args& a) {
  // sort a copy, so that a key function changing the list cannot break the sort
  std::vector<Value> items = Items(a);
  SortItems(items, a[0], Truthy(a[1]), a);
  Items(a) = std::move(items);
  return Value();
}

// ---- dict

Dict& SelfDict(const Args& a) { return a.self().AsDict(); }

Value DictGet(const Args& a) {
  const Value* v = SelfDict(a).Find(a[0]);
  return v ? *v : a[1];
}

Value DictKeys(const Args& a, int what) {
  std::vector<Value> out;
  for (const Dict::Entry* e : SelfDict(a).Entries()) {
    if (what == 0) out.push_back(e->key);
    if (what == 1) out.push_back(e->value);
    if (what == 2) out.push_back(Value::NewTuple({e->key, e->value}));
  }
  return Value::NewList(std::move(out));
}

Value DictUpdate(const Args& a) {
  if (a.rest().size() > 1) {
    throw TypeError("update expected at most 1 argument, got " + std::to_string(a.rest().size()));
  }
  Dict& d = SelfDict(a);
  if (!a.rest().empty()) UpdateDict(d, a.rest()[0]);
  for (const auto& [k, v] : a.keywords()) d.Set(Value::Str(k), v);
  return Value();
}

Value DictPop(const Args& a) {
  const std::vector<Value>& r = a.rest();
  if (r.empty()) throw TypeError("pop expected at least 1 argument, got 0");
  if (r.size() > 2)
    throw TypeError("pop expected at most 2 arguments, got " + std::to_string(r.size()));
  Dict& d = SelfDict(a);
  if (const Value* v = d.Find(r[0])) {
    Value out = *v;
    d.Erase(r[0]);
    return out;
  }
  if (r.size() == 2) return r[1];
  throw ScriptError("KeyError", Repr(r[0]));
}

Value DictPopItem(const Args& a) {
  Dict& d = SelfDict(a);
  std::vector<const Dict::Entry*> entries = d.Entries();
  if (entries.empty()) throw ScriptError("KeyError", "'popitem(): dictionary is empty'");
  Value key = entries.back()->key;
  Value pair = Value::NewTuple({key, entries.back()->value});
  d.Erase(key);
  return pair;
}

Value DictSetDefault(const Args& a) {
  Dict& d = SelfDict(a);
  if (const Value* v = d.Find(a[0])) return *v;
  d.Set(a[0], a[1]);
  return a[1];
}

Value DictCopy(const Args& a) {
  Value copy = Value::NewDict();
  for (const Dict::Entry* e : SelfDict(a).Entries()) copy.AsDict().Set(e->key, e->value);
  return copy;
}

// ---- set

Set& SelfSet(const Args& a) { return a.self().AsSet(); }

// s.intersection(*others): the set itself, narrowed by each
Value SetIntersectionOfAll(const Args& a) {
  if (a.rest().empty()) return SetCopy(a.self());
  Value result = a.self();
  for (const Value& other : a.rest()) result = SetIntersection(result, other);
  return result;
}

Value SetDifferenceOfAll(const Args& a) {
  if (a.rest().empty()) return SetCopy(a.self());
  Value result = SetDifference(a.self(), a.rest()[0]);
  for (size_t i = 1; i < a.rest().size(); ++i) SetDifferenceUpdate(result, a.rest()[i]);
  return result;
}

Value SetUnionOfAll(const Args& a) {
  Value result = SetCopy(a.self());
  for (const Value& other : a.rest()) result.AsSet().Update(other);
  return result;
}

// a method of one argument, positional only
HostFunction OneArgument(std::string name, std::function<Value(const Args&)> callback) {
  return {.name = std::move(name),
          .params = {{"other"}},
          .callback = std::move(callback),
          .positional_only = 1};
}

// a method of any number of positional arguments
HostFunction AnyArguments(std::string name, std::function<Value(const Args&)> callback) {
  return {.name = std::move(name), .callback = std::move(callback), .var_positional = "others"};
}

std::vector<HostFunction> SetMethods() {
  return {
      OneArgument("add",
                  [](const Args& a) {
                    SelfSet(a).Add(a[0]);
                    return Value();
                  }),
      OneArgument("remove",
                  [](const Args& a) {
                    if (!SelfSet(a).Discard(a[0])) throw ScriptError("KeyError", Repr(a[0]));
                    return Value();
                  }),
      OneArgument("discard",
                  [](const Args& a) {
                    SelfSet(a).Discard(a[0]);
                    return Value();
                  }),
      {.name = "pop", .callback = [](const Args& a) { return SelfSet(a).Pop(); }},
      {.name = "clear",
       .callback =
           [](const Args& a) {
             SelfSet(a).Clear();
             return Value();
           }},
      {.name = "copy", .callback = [](const Args& a) { return SetCopy(a.self()); }},
      AnyArguments("union", SetUnionOfAll),
      AnyArguments("intersection", SetIntersectionOfAll),
      AnyArguments("difference", SetDifferenceOfAll),
      OneArgument("symmetric_difference",
                  [](const Args& a) { return SetSymmetricDifference(a.self(), a[0]); }),
      AnyArguments("update",
                   [](const Args& a) {
                     for (const Value& other : a.rest()) SelfSet(a).Update(other);
                     return Value();
                   }),
      AnyArguments("intersection_update",
                   [](const Args& a) {
                     Value common = SetIntersectionOfAll(a);
                     SelfSet(a).Swap(common.AsSet());
                     return Value();
                   }),
      AnyArguments("difference_update",
                   [](const Args& a) {
                     for (const Value& other : a.rest()) SetDifferenceUpdate(a.self(), other);
                     return Value();
                   }),
      OneArgument("symmetric_difference_update",
                  [](const Args& a) {
                    SetSymmetricDifferenceUpdate(a.self(), a[0]);
                    return Value();
                  }),
      OneArgument("issubset",
                  [](const Args& a) { return Value::Bool(SetIsSubset(a.self(), a[0])); }),
      OneArgument("issuperset",
                  [](const Args& a) { return Value::Bool(SetIsSuperset(a.self(), a[0])); }),
      OneArgument("isdisjoint",
                  [](const Args& a) { return Value::Bool(SetIsDisjoint(a.self(), a[0])); }),
  };
}

// ---- tables

MethodTable MakeTable(const std::string& type, std::vector<HostFunction> functions) {
  MethodTable table;
  for (HostFunction& f : functions) {
    std::string name = f.name;
    f.name = type + "." + name;
    f.traced = false;
    table[name] = std::make_shared<const HostFunction>(std::move(f));
  }
  return table;
}

const Value kNone;
const Value kMaxIndex = Value::Int(std::numeric_limits<int64_t>::max());

std::vector<HostFunction> StrMethods() {
  Value none;
  auto unary = [](const char* name, Value (*f)(const Args&)) {
    return HostFunction{.name = name, .callback = f};
  };
  auto range_params = [&](const char* first) {
    return std::vector<Param>{{first}, {"start", none}, {"end", none}};
  };
  return {
      {.name = "lower",
       .callback = [](const Args& a) { return NewStr(MapCase(Self(a), ToLower)); }},
      {.name = "upper", .callback = [](const Args& a) { return NewStr(Upper(Self(a))); }},
      unary("title", Title),
      unary("capitalize", Capitalize),
      {.name = "strip",
       .params = {{"chars", none}},
       .callback = [](const Args& a) { return Strip(a, true, true); },
       .positional_only = 1},
      {.name = "lstrip",
       .params = {{"chars", none}},
       .callback = [](const Args& a) { return Strip(a, true, false); },
       .positional_only = 1},
      {.name = "rstrip",
       .params = {{"chars", none}},
       .callback = [](const Args& a) { return Strip(a, false, true); },
       .positional_only = 1},
      {.name = "split",
       .params = {{"sep", none}, {"maxsplit", Value::Int(-1)}},
       .callback = [](const Args& a) { return Split(a, false); }},
      {.name = "rsplit",
       .params = {{"sep", none}, {"maxsplit", Value::Int(-1)}},
       .callback = [](const Args& a) { return Split(a, true); }},
      {.name = "splitlines", .params = {{"keepends", Value::Bool(false)}}, .callback = SplitLines},
      {.name = "join", .params = {{"iterable"}}, .callback = Join, .positional_only = 1},
      {.name = "replace",
       .params = {{"old"}, {"new"}, {"count", Value::Int(-1)}},
       .callback = Replace,
       .positional_only = 3},
      {.name = "startswith",
       .params = range_params("prefix"),
       .callback = [](const Args& a) { return AffixTest(a, true); },
       .positional_only = 3},
      {.name = "endswith",
       .params = range_params("suffix"),
       .callback = [](const Args& a) { return AffixTest(a, false); },
       .positional_only = 3},
      {.name = "find",
       .params = range_params("sub"),
       .callback = [](const Args& a) { return Value::Int(Find(a, false)); },
       .positional_only = 3},
      {.name = "rfind",
       .params = range_params("sub"),
       .callback = [](const Args& a) { return Value::Int(Find(a, true)); },
       .positional_only = 3},
      {.name = "index",
       .params = range_params("sub"),
       .callback =
           [](const Args& a) {
             int64_t i = Find(a, false);
             if (i < 0) throw ValueError("substring not found");
             return Value::Int(i);
           },
       .positional_only = 3},
      {.name = "rindex",
       .params = range_params("sub"),
       .callback =
           [](const Args& a) {
             int64_t i = Find(a, true);
             if (i < 0) throw ValueError("substring not found");
             return Value::Int(i);
           },
       .positional_only = 3},
      {.name = "count", .params = range_params("sub"), .callback = Count, .positional_only = 3},
      {.name = "format", .callback = StrFormat, .var_positional = "args", .var_keyword = "kwargs"},
      {.name = "isdigit", .callback = [](const Args& a) { return AllChars(a, IsDigit); }},
      {.name = "isdecimal", .callback = [](const Args& a) { return AllChars(a, IsDigit); }},
      {.name = "isnumeric", .callback = [](const Args& a) { return AllChars(a, IsDigit); }},
      {.name = "isalpha", .callback = [](const Args& a) { return AllChars(a, IsAlpha); }},
      {.name = "isalnum", .callback = [](const Args& a) { return AllChars(a, IsAlnum); }},
      {.name = "isspace", .callback = [](const Args& a) { return AllChars(a, IsSpace); }},
      {.name = "isupper", .callback = [](const Args& a) { return CaseTest(a, true); }},
      {.name = "islower", .callback = [](const Args& a) { return CaseTest(a, false); }},
      {.name = "zfill",
       .params = {{"width"}},
       .callback = [](const Args& a) { return Justify(a, 'z'); },
       .positional_only = 1},
      {.name = "ljust",
       .params = {{"width"}, {"fillchar", Value::Str(" ")}},
       .callback = [](const Args& a) { return Justify(a, 'l'); },
       .positional_only = 2},
      {.name = "rjust",
       .params = {{"width"}, {"fillchar", Value::Str(" ")}},
       .callback = [](const Args& a) { return Justify(a, 'r'); },
       .positional_only = 2},
      {.name = "center",
       .params = {{"width"}, {"fillchar", Value::Str(" ")}},
       .callback = [](const Args& a) { return Justify(a, 'c'); },
       .positional_only = 2},
      {.name = "partition",
       .params = {{"sep"}},
       .callback = [](const Args& a) { return Partition(a, false); },
       .positional_only = 1},
      {.name = "rpartition",
       .params = {{"sep"}},
       .callback = [](const Args& a) { return Partition(a, true); },
       .positional_only = 1},
      {.name = "removeprefix",
       .params = {{"prefix"}},
       .callback =
           [](const Args& a) {
             const std::string& p = StrArg(a, 0, "removeprefix() argument must be str, not %s");
             return Self(a).starts_with(p) ? NewStr(Self(a).substr(p.size())) : a.self();
           },
       .positional_only = 1},
      {.name = "removesuffix",
       .params = {{"suffix"}},
       .callback =
           [](const Args& a) {
             const std::string& p = StrArg(a, 0, "removesuffix() argument must be str, not %s");
             return Self(a).ends_with(p) && !p.empty()
                        ? NewStr(Self(a).substr(0, Self(a).size() - p.size()))
                        : a.self();
           },
       .positional_only = 1},
  };
}

std::vector<HostFunction> ListMethods() {
  return {
      {.name = "append", .params = {{"object"}}, .callback = Append, .positional_only = 1},
      {.name = "extend", .params = {{"iterable"}}, .callback = Extend, .positional_only = 1},
      {.name = "insert",
       .params = {{"index"}, {"object"}},
       .callback = Insert,
       .positional_only = 2},
      {.name = "pop", .params = {{"index", Value::Int(-1)}}, .callback = Pop, .positional_only = 1},
      {.name = "remove", .params = {{"value"}}, .callback = Remove, .positional_only = 1},
      {.name = "index",
       .params = {{"value"}, {"start", Value::Int(0)}, {"stop", kMaxIndex}},
       .callback = SequenceIndex,
       .positional_only = 3},
      {.name = "count", .params = {{"value"}}, .callback = SequenceCount, .positional_only = 1},
      {.name = "sort",
       .params = {{"key", kNone, true}, {"reverse", Value::Bool(false), true}},
       .callback = Sort},
      {.name = "reverse",
       .callback =
           [](const Args& a) {
             std::reverse(Items(a).begin(), Items(a).end());
             return Value();
           }},
      {.name = "clear",
       .callback =
           [](const Args& a) {
             std::vector<Value> old = std::move(Items(a));
             Items(a).clear();
             ReleaseDeferred(old);
             return Value();
           }},
      {.name = "copy", .callback = [](const Args& a) { return Value::NewList(Items(a)); }},
  };
}

std::vector<HostFunction> DictMethods() {
  return {
      {.name = "get",
       .params = {{"key"}, {"default", kNone}},
       .callback = DictGet,
       .positional_only = 2},
      {.name = "keys", .callback = [](const Args& a) { return DictKeys(a, 0); }},
      {.name = "values", .callback = [](const Args& a) { return DictKeys(a, 1); }},
      {.name = "items", .callback = [](const Args& a) { return DictKeys(a, 2); }},
      {.name = "update", .callback = DictUpdate, .var_positional = "args", .var_keyword = "kwargs"},
      {.name = "pop", .callback = DictPop, .var_positional = "args"},
      {.name = "popitem", .callback = DictPopItem},
      {.name = "setdefault",
       .params = {{"key"}, {"default", kNone}},
       .callback = DictSetDefault,
       .positional_only = 2},
      {.name = "clear",
       .callback =
           [](const Args& a) {
             SelfDict(a).Clear();
             return Value();
           }},
      {.name = "copy", .callback = DictCopy},
  };
}

std::vector<HostFunction> TupleMethods() {
  return {
      {.name = "index",
       .params = {{"value"}, {"start", Value::Int(0)}, {"stop", kMaxIndex}},
       .callback = SequenceIndex,
       .positional_only = 3},
      {.name = "count", .params = {{"value"}}, .callback = SequenceCount, .positional_only = 1},
  };
}

const MethodTable* TableNamed(const std::string& type) {
  static const auto tables = [] {
    ActiveRuntime no_run(nullptr);  // shared by every run, so owned by none
    return std::unordered_map<std::string, MethodTable>{
        {"str", MakeTable("str", StrMethods())},
        {"list", MakeTable("list", ListMethods())},
        {"dict", MakeTable("dict", DictMethods())},
        {"tuple", MakeTable("tuple", TupleMethods())},
        {"set", MakeTable("set", SetMethods())}};
  }();
  auto it = tables.find(type);
  return it != tables.end() ? &it->second : nullptr;
}

const MethodTable* TableFor(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::kStr:
    case Value::Kind::kList:
    case Value::Kind::kDict:
    case Value::Kind::kTuple:
    case Value::Kind::kSet:
      return TableNamed(TypeName(v));
    default:
      return nullptr;
  }
}

std::optional<Value> MethodOf(const MethodTable* table, const Value& self, const std::string& name,
                              bool unbound) {
  if (!table) return std::nullopt;
  auto it = table->find(name);
  if (it == table->end()) return std::nullopt;
  auto method = std::make_shared<BoundMethod>(self, it->second, unbound);
  Track(method);
  return Value::FromMethod(std::move(method));
}

}  // namespace

std::optional<Value> BuiltinMethod(const Value& self, const std::string& name) {
  return MethodOf(TableFor(self), self, name, false);
}

std::optional<Value> UnboundMethod(const Value& cls, const std::string& type,
                                   const std::string& name) {
  return MethodOf(TableNamed(type), cls, name, true);
}

}  // namespace i2a::script::internal
