#include "i2a/script/format.h"

#include <cmath>
#include <cstdio>

#include "i2a/script/operators.h"
#include "i2a/script/runtime.h"
#include "i2a/script/utf8.h"

namespace i2a::script::internal {
namespace {

// no width or precision may exceed this whatever the limits (they fit in an int for printf)
constexpr int64_t kMaxFormatNumber = 1'000'000'000;

ScriptError ValueError(const std::string& message) { return ScriptError("ValueError", message); }
ScriptError TypeError(const std::string& message) { return ScriptError("TypeError", message); }

// [[fill]align][sign][#][0][width][grouping][.precision][type]
struct Spec {
  std::string fill = " ";
  char align = 0;
  char sign = 0;  // '+', '-', ' ', or 0 when not given
  bool alternate = false;
  bool zero = false;  // the 0 flag: zero padding after the sign for numbers
  int64_t width = -1;
  char grouping = 0;
  int64_t precision = -1;
  char type = 0;
};

bool IsAlign(char c) { return c == '<' || c == '>' || c == '=' || c == '^'; }

int64_t ParseNumber(std::string_view s, size_t& i) {
  int64_t n = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    n = n * 10 + (s[i++] - '0');
    if (n > kMaxFormatNumber) throw ValueError("Too many decimal digits in format string");
  }
  CheckStringSize(static_cast<size_t>(n));
  return n;
}

Spec ParseSpec(std::string_view text, const Value& v) {
  Spec spec;
  size_t i = 0;
  size_t after_first = 0;
  if (!text.empty()) utf8::Decode(text, after_first);
  if (after_first < text.size() && IsAlign(text[after_first])) {
    spec.fill = std::string(text.substr(0, after_first));
    spec.align = text[after_first];
    i = after_first + 1;
  } else if (!text.empty() && IsAlign(text[0])) {
    spec.align = text[0];
    i = 1;
  }
  if (i < text.size() && (text[i] == '+' || text[i] == '-' || text[i] == ' '))
    spec.sign = text[i++];
  if (i < text.size() && text[i] == '#') {
    spec.alternate = true;
    ++i;
  }
  if (i < text.size() && text[i] == '0') {
    spec.zero = true;
    ++i;
  }
  if (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    spec.width = ParseNumber(text, i);
  }
  if (i < text.size() && (text[i] == ',' || text[i] == '_')) spec.grouping = text[i++];
  if (i < text.size() && text[i] == '.') {
    ++i;
    if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) {
      throw ValueError("Format specifier missing precision");
    }
    spec.precision = ParseNumber(text, i);
  }
  if (i < text.size()) spec.type = text[i++];
  if (i < text.size()) {
    throw ValueError("Invalid format specifier '" + std::string(text) + "' for object of type '" +
                     TypeName(v) + "'");
  }
  return spec;
}

// pads `body` to the width; `prefix_len` bytes (sign, 0x) stay in front for '=' alignment
std::string Pad(std::string body, const Spec& spec, char default_align, size_t prefix_len) {
  int64_t length = static_cast<int64_t>(utf8::Length(body));
  if (spec.width <= length) return body;
  int64_t missing = spec.width - length;
  CheckStringSize(body.size() + missing * spec.fill.size());
  auto fill = [&](int64_t n) {
    std::string s;
    for (int64_t k = 0; k < n; ++k) s += spec.fill;
    return s;
  };
  switch (spec.align ? spec.align : default_align) {
    case '<':
      return body + fill(missing);
    case '^':
      return fill(missing / 2) + body + fill(missing - missing / 2);
    case '=':
      return body.substr(0, prefix_len) + fill(missing) + body.substr(prefix_len);
    default:
      return fill(missing) + body;
  }
}

// inserts `separator` every `group` digits from the right of digits[0, end)
std::string Group(const std::string& digits, size_t end, char separator, int group) {
  std::string out;
  for (size_t i = 0; i < end; ++i) {
    if (i > 0 && (end - i) % group == 0) out += separator;
    out += digits[i];
  }
  return out + digits.substr(end);
}

// numbers pad with zeros between the sign and the digits under the 0 flag
Spec NumberSpec(Spec spec) {
  if (spec.zero && spec.align == 0) {
    spec.fill = "0";
    spec.align = '=';
  }
  return spec;
}

// digits[0, end) padded with zeros so that head + grouped digits reach the width, the way
// CPython fills zero padding with group separators too ("0,000,042"); the number of zeros is
// found first, so a wide field costs its width, not its square
std::string ZeroPadGrouped(std::string digits, size_t end, const Spec& spec, size_t head,
                           int group) {
  size_t width = static_cast<size_t>(std::max<int64_t>(spec.width, 0));
  size_t tail = digits.size() - end;  // what follows the integer digits (ASCII)
  auto length = [&](size_t n) { return head + n + (n > 0 ? (n - 1) / group : 0) + tail; };
  size_t n = end;
  while (length(n) < width) ++n;
  digits.insert(0, n - end, '0');
  return Group(digits, n, spec.grouping, group);
}

std::string SignOf(bool negative, const Spec& spec) {
  if (negative) return "-";
  if (spec.sign == '+') return "+";
  if (spec.sign == ' ') return " ";
  return "";
}

// C's snprintf into a string of the right size
template <typename... A>
std::string CFormat(const char* format, A... args) {
  int n = std::snprintf(nullptr, 0, format, args...);
  std::string out(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), format, args...);
  out.resize(static_cast<size_t>(n));
  return out;
}

std::string StripTrailingZeros(std::string s) {
  size_t e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e);
  std::string exponent = e == std::string::npos ? "" : s.substr(e);
  if (mantissa.find('.') != std::string::npos) {
    mantissa.erase(mantissa.find_last_not_of('0') + 1);
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + exponent;
}

// Python's format of a float without a type but with a precision: like 'g', but fixed notation
// keeps a digit after the point and exponents start at precision - 1
std::string GeneralWithPoint(double d, int64_t precision) {
  if (!std::isfinite(d)) return FloatRepr(d);
  int p = static_cast<int>(std::max<int64_t>(precision, 1));
  std::string sci = CFormat("%.*e", p - 1, d);
  int exponent = std::stoi(sci.substr(sci.find('e') + 1));
  if (exponent < -4 || exponent >= p - 1) return StripTrailingZeros(sci);
  std::string fixed = StripTrailingZeros(CFormat("%.*f", p - 1 - exponent, d));
  if (fixed.find('.') == std::string::npos) fixed += ".0";
  return fixed;
}

std::string FormatFloat(double d, const Spec& given) {
  Spec spec = NumberSpec(given);
  bool negative = std::signbit(d) && !std::isnan(d);
  double a = std::fabs(d);
  int p = static_cast<int>(spec.precision < 0 ? 6 : spec.precision);
  std::string digits;
  switch (spec.type) {
    case 0:
      digits = spec.precision < 0 ? FloatRepr(a) : GeneralWithPoint(a, spec.precision);
      break;
    case 'f':
    case 'F':
      digits = CFormat(spec.alternate ? "%#.*f" : "%.*f", p, a);
      break;
    case 'e':
      digits = CFormat(spec.alternate ? "%#.*e" : "%.*e", p, a);
      break;
    case 'E':
      digits = CFormat(spec.alternate ? "%#.*E" : "%.*E", p, a);
      break;
    case 'g':
    case 'n':
      digits = CFormat(spec.alternate ? "%#.*g" : "%.*g", p == 0 ? 1 : p, a);
      break;
    case 'G':
      digits = CFormat(spec.alternate ? "%#.*G" : "%.*G", p == 0 ? 1 : p, a);
      break;
    case '%':
      digits = CFormat(spec.alternate ? "%#.*f" : "%.*f", p, a * 100) + "%";
      break;
    default:
      throw ValueError(std::string("Unknown format code '") + spec.type +
                       "' for object of type 'float'");
  }
  if (spec.type == 'F') {
    for (char& c : digits) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  std::string sign = SignOf(negative, spec);
  if (spec.grouping && std::isfinite(a)) {
    size_t end = digits.find_first_not_of("0123456789");
    end = end == std::string::npos ? digits.size() : end;
    digits = spec.align == '=' && spec.fill == "0"
                 ? ZeroPadGrouped(digits, end, spec, sign.size(), 3)
                 : Group(digits, end, spec.grouping, 3);
  }
  return Pad(sign + digits, spec, '>', sign.size());
}

std::string FormatInt(int64_t v, const Spec& given, const std::string& type_name) {
  Spec spec = NumberSpec(given);
  if (spec.type != 0 && std::string_view("eEfFgG%").find(spec.type) != std::string_view::npos) {
    return FormatFloat(static_cast<double>(v), given);
  }
  if (spec.type != 0 && std::string_view("dnbxXoc").find(spec.type) == std::string_view::npos) {
    throw ValueError(std::string("Unknown format code '") + spec.type + "' for object of type '" +
                     type_name + "'");
  }
  if (spec.precision >= 0) throw ValueError("Precision not allowed in integer format specifier");
  if (spec.type == 'c') {
    if (v < 0 || v > 0x10FFFF) throw ScriptError("OverflowError", "%c arg not in range(0x110000)");
    std::string c;
    utf8::Append(c, static_cast<uint32_t>(v));
    return Pad(c, spec, '<', 0);
  }
  int base = 10;
  const char* prefix = "";
  switch (spec.type) {
    case 0:
    case 'd':
    case 'n':
      break;
    case 'b':
      base = 2;
      prefix = "0b";
      break;
    case 'o':
      base = 8;
      prefix = "0o";
      break;
    case 'x':
      base = 16;
      prefix = "0x";
      break;
    case 'X':
      base = 16;
      prefix = "0X";
      break;
    default:
      break;
  }
  if (spec.grouping == ',' && base != 10) {
    throw ValueError(std::string("Cannot specify ',' with '") + spec.type + "'.");
  }
  uint64_t magnitude = v < 0 ? 0 - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
  const char* symbols = spec.type == 'X' ? "0123456789ABCDEF" : "0123456789abcdef";
  std::string digits;
  do {
    digits.insert(digits.begin(), symbols[magnitude % base]);
    magnitude /= base;
  } while (magnitude > 0);
  std::string head = SignOf(v < 0, spec) + (spec.alternate ? prefix : "");
  if (spec.grouping) {
    int group = base == 10 ? 3 : 4;
    digits = spec.align == '=' && spec.fill == "0"
                 ? ZeroPadGrouped(digits, digits.size(), spec, head.size(), group)
                 : Group(digits, digits.size(), spec.grouping, group);
  }
  return Pad(head + digits, spec, '>', head.size());
}

std::string FormatStr(const std::string& s, Spec spec) {
  if (spec.zero && spec.align == 0) spec.fill = "0";
  if (spec.type != 0 && spec.type != 's') {
    throw ValueError(std::string("Unknown format code '") + spec.type +
                     "' for object of type 'str'");
  }
  if (spec.sign == ' ') throw ValueError("Space not allowed in string format specifier");
  if (spec.sign != 0) throw ValueError("Sign not allowed in string format specifier");
  if (spec.alternate) throw ValueError("Alternate form (#) not allowed in string format specifier");
  if (spec.align == '=') throw ValueError("'=' alignment not allowed in string format specifier");
  if (spec.grouping)
    throw ValueError(std::string("Cannot specify '") + spec.grouping + "' with 's'.");
  std::string body = s;
  if (spec.precision >= 0 && static_cast<size_t>(spec.precision) < utf8::Length(s)) {
    std::vector<size_t> offsets = utf8::Offsets(s);
    body = s.substr(0, offsets[spec.precision]);
  }
  return Pad(body, spec, '<', 0);
}

// state of one str.format call: automatic or manual field numbering
class StringFormatter {
 public:
  StringFormatter(const std::vector<Value>& args,
                  const std::vector<std::pair<std::string, Value>>& kwargs)
      : args_(args), kwargs_(kwargs) {}

  std::string Format(std::string_view text, int nesting) {
    if (nesting > 2) throw ValueError("Max string recursion exceeded");
    std::string out;
    for (size_t i = 0; i < text.size();) {
      char c = text[i];
      if (c == '{' && i + 1 < text.size() && text[i + 1] == '{') {
        out += '{';
        i += 2;
      } else if (c == '}' && i + 1 < text.size() && text[i + 1] == '}') {
        out += '}';
        i += 2;
      } else if (c == '}') {
        throw ValueError("Single '}' encountered in format string");
      } else if (c == '{') {
        size_t end = FieldEnd(text, i);
        out += Field(text.substr(i + 1, end - i - 1), nesting);
        i = end + 1;
      } else {
        out += c;
        ++i;
      }
      CheckStringSize(out.size());
    }
    return out;
  }

 private:
  // the '}' closing the field opened at `open`; braces nest, but not inside the [...] of the
  // field's name, which CPython skips whole
  static size_t FieldEnd(std::string_view text, size_t open) {
    int depth = 0;
    bool nested = false;  // a field inside this one's spec
    bool in_name = true;
    for (size_t i = open + 1; i < text.size(); ++i) {
      if (in_name && depth == 0 && (text[i] == ':' || text[i] == '!')) in_name = false;
      if (in_name && text[i] == '[') {
        size_t close = text.find(']', i);
        if (close == std::string_view::npos) break;
        i = close;
        continue;
      }
      if (text[i] == '{') {
        ++depth;
        nested = true;
      }
      if (text[i] == '}') {
        if (depth == 0) return i;
        --depth;
      }
    }
    if (open + 1 >= text.size()) throw ValueError("Single '{' encountered in format string");
    throw ValueError(nested ? "unmatched '{' in format spec" : "expected '}' before end of string");
  }

  // where a field's name ends: at ':' or '!' outside [...]; a '{' in it is CPython's ValueError
  static size_t NameEnd(std::string_view field) {
    for (size_t i = 0; i < field.size(); ++i) {
      if (field[i] == '{') throw ValueError("unexpected '{' in field name");
      if (field[i] == ':' || field[i] == '!') return i;
      if (field[i] == '[') {
        i = field.find(']', i);
        if (i == std::string_view::npos) return i;
      }
    }
    return std::string_view::npos;
  }

  std::string Field(std::string_view field, int nesting) {
    size_t name_end = NameEnd(field);
    std::string_view name = field.substr(0, name_end);
    char conversion = 0;
    std::string_view spec;
    if (name_end != std::string_view::npos && field[name_end] == '!') {
      if (name_end + 1 >= field.size() ||
          std::string_view("rsa").find(field[name_end + 1]) == std::string_view::npos) {
        throw ValueError("Unknown conversion specifier " +
                         std::string(field.substr(name_end + 1, 1)));
      }
      conversion = field[name_end + 1];
      if (name_end + 2 < field.size()) {
        if (field[name_end + 2] != ':') throw ValueError("expected ':' after conversion specifier");
        spec = field.substr(name_end + 3);
      }
    } else if (name_end != std::string_view::npos) {
      spec = field.substr(name_end + 1);
    }
    Value value = Lookup(name);
    if (conversion == 'r') value = Value::Str(Repr(value));
    if (conversion == 'a') value = Value::Str(AsciiRepr(value));
    if (conversion == 's') value = Value::Str(ToString(value));
    std::string expanded =
        spec.find('{') == std::string_view::npos ? std::string(spec) : Format(spec, nesting + 1);
    return FormatValue(value, expanded);
  }

  // "", "0", "name", then [key] lookups
  Value Lookup(std::string_view name) {
    size_t first_end = name.find_first_of(".[");
    std::string_view head = name.substr(0, first_end);
    Value value;
    if (head.empty()) {
      if (manual_) {
        throw ValueError(
            "cannot switch from manual field specification to automatic field numbering");
      }
      automatic_ = true;
      value = Positional(next_++);
    } else if (std::all_of(head.begin(), head.end(),
                           [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
      if (automatic_) {
        throw ValueError(
            "cannot switch from automatic field numbering to manual field specification");
      }
      manual_ = true;
      size_t i = 0;
      value = Positional(static_cast<size_t>(ParseNumber(head, i)));
    } else {
      value = Keyword(std::string(head));
    }
    size_t i = first_end;
    while (i != std::string_view::npos && i < name.size()) {
      if (name[i] == '.') {
        throw ScriptError("SandboxError", "attribute access in format fields is not allowed");
      }
      if (name[i] != '[')
        throw ValueError("Only '.' or '[' may follow ']' in format field specifier");
      size_t close = name.find(']', i);
      if (close == std::string_view::npos) throw ValueError("Missing ']' in format string");
      std::string key(name.substr(i + 1, close - i - 1));
      if (key.empty()) throw ValueError("Empty attribute in format string");
      bool numeric = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
      if (numeric && key.size() > 18) throw ValueError("Too many decimal digits in format string");
      value = GetItem(value, numeric ? Value::Int(std::stoll(key)) : Value::Str(key));
      i = close + 1;
    }
    return value;
  }

  Value Positional(size_t index) const {
    if (index >= args_.size()) {
      throw ScriptError("IndexError", "Replacement index " + std::to_string(index) +
                                          " out of range for positional args tuple");
    }
    return args_[index];
  }

  Value Keyword(const std::string& name) const {
    for (const auto& [key, value] : kwargs_) {
      if (key == name) return value;
    }
    throw ScriptError("KeyError", StrRepr(name));
  }

  const std::vector<Value>& args_;
  const std::vector<std::pair<std::string, Value>>& kwargs_;
  size_t next_ = 0;
  bool automatic_ = false;
  bool manual_ = false;
};

// one %-directive's flags, width and precision
struct Directive {
  std::string flags;
  int64_t width = -1;
  int64_t precision = -1;
  char conversion = 0;
};

// %d %i %u %x %X %o: built by hand, since C's flags differ from Python's for negative numbers
std::string PercentInt(const Directive& d, char conversion, const Value& v) {
  int64_t n = v.is_float() ? FloatToInt(v.AsFloat()) : v.AsInt();
  int base = conversion == 'x' || conversion == 'X' ? 16 : conversion == 'o' ? 8 : 10;
  const char* symbols = conversion == 'X' ? "0123456789ABCDEF" : "0123456789abcdef";
  uint64_t magnitude = n < 0 ? 0 - static_cast<uint64_t>(n) : static_cast<uint64_t>(n);
  std::string digits;
  do {
    digits.insert(digits.begin(), symbols[magnitude % base]);
    magnitude /= base;
  } while (magnitude > 0);
  if (d.precision > static_cast<int64_t>(digits.size())) {
    digits.insert(0, static_cast<size_t>(d.precision) - digits.size(), '0');
  }
  auto has = [&](char flag) { return d.flags.find(flag) != std::string::npos; };
  std::string head = n < 0 ? "-" : has('+') ? "+" : has(' ') ? " " : "";
  if (has('#') && base != 10) head += conversion == 'X' ? "0X" : conversion == 'x' ? "0x" : "0o";
  int64_t missing = d.width - static_cast<int64_t>(head.size() + digits.size());
  if (missing <= 0) return head + digits;
  if (has('-')) return head + digits + std::string(static_cast<size_t>(missing), ' ');
  if (has('0')) return head + std::string(static_cast<size_t>(missing), '0') + digits;
  return std::string(static_cast<size_t>(missing), ' ') + head + digits;
}

// %e %f %g and friends, whose flags C's printf reads as Python does
std::string PercentFloat(const Directive& d, char conversion, const Value& v) {
  std::string format = "%" + d.flags + "*.*" + conversion;
  int width = static_cast<int>(std::max<int64_t>(d.width, 0));
  int precision = static_cast<int>(d.precision < 0 ? 6 : d.precision);
  return CFormat(format.c_str(), width, precision, v.AsFloat());
}

std::string PadText(std::string text, const Directive& d) {
  Spec spec;
  spec.width = d.width;
  spec.align = d.flags.find('-') != std::string::npos ? '<' : '>';
  return Pad(std::move(text), spec, '>', 0);
}

}  // namespace

std::string AsciiRepr(const Value& v) {
  std::string repr = Repr(v);
  std::string out;
  for (size_t pos = 0; pos < repr.size();) {
    uint32_t cp = utf8::Decode(repr, pos);
    char buf[16];
    if (cp < 0x80) {
      out += static_cast<char>(cp);
      continue;
    }
    std::snprintf(buf, sizeof buf,
                  cp < 0x100     ? "\\x%02x"
                  : cp < 0x10000 ? "\\u%04x"
                                 : "\\U%08x",
                  cp);
    out += buf;
  }
  return out;
}

std::string FormatValue(const Value& v, std::string_view spec_text) {
  if (spec_text.empty()) return ToString(v);
  Spec spec = ParseSpec(spec_text, v);
  switch (v.kind()) {
    case Value::Kind::kStr:
      return FormatStr(v.AsStr(), spec);
    case Value::Kind::kBool:
    case Value::Kind::kInt:
      return FormatInt(v.AsInt(), spec, TypeName(v));
    case Value::Kind::kFloat:
      return FormatFloat(v.AsFloat(), spec);
    default:
      throw TypeError("unsupported format string passed to " + TypeName(v) + ".__format__");
  }
}

std::string FormatString(std::string_view format, const std::vector<Value>& args,
                         const std::vector<std::pair<std::string, Value>>& kwargs) {
  return StringFormatter(args, kwargs).Format(format, 0);
}

std::string PercentFormat(std::string_view format, const Value& args) {
  std::vector<Value> items = args.is_tuple() ? args.items() : std::vector<Value>{args};
  const Dict* mapping = args.is_dict() ? &args.AsDict() : nullptr;
  size_t next = 0;
  bool used_mapping = false;
  auto next_arg = [&]() -> Value {
    if (next >= items.size()) throw TypeError("not enough arguments for format string");
    return items[next++];
  };
  std::string out;
  for (size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '%') {
      out += format[i];
      continue;
    }
    ++i;
    if (i >= format.size()) throw ValueError("incomplete format");
    size_t directive_start = i;
    Directive d;
    std::optional<Value> keyed;
    if (format[i] == '(') {
      if (!mapping) throw TypeError("format requires a mapping");
      size_t close = format.find(')', i);
      if (close == std::string_view::npos) throw ValueError("incomplete format key");
      Value key = Value::Str(std::string(format.substr(i + 1, close - i - 1)));
      const Value* found = mapping->Find(key);
      if (!found) throw ScriptError("KeyError", Repr(key));
      keyed = *found;
      used_mapping = true;
      i = close + 1;
    }
    while (i < format.size() &&
           std::string_view("-+ #0").find(format[i]) != std::string_view::npos) {
      d.flags += format[i++];
    }
    auto number = [&]() -> int64_t {
      if (i < format.size() && format[i] == '*') {
        ++i;
        Value n = next_arg();
        if (!n.is_integer()) throw TypeError("* wants int");
        CheckStringSize(static_cast<size_t>(std::max<int64_t>(n.AsInt(), 0)));
        return std::min(std::max<int64_t>(n.AsInt(), 0), kMaxFormatNumber);
      }
      return ParseNumber(format, i);
    };
    if (i < format.size() &&
        (std::isdigit(static_cast<unsigned char>(format[i])) || format[i] == '*')) {
      d.width = number();
    }
    if (i < format.size() && format[i] == '.') {
      ++i;
      d.precision = number();
    }
    while (i < format.size() && (format[i] == 'h' || format[i] == 'l' || format[i] == 'L')) ++i;
    if (i >= format.size()) throw ValueError("incomplete format");
    char c = format[i];
    // "%%" is a '%'; with a key, flags, width or precision between, CPython takes an argument
    // and then refuses the '%' as a conversion
    if (c == '%' && i == directive_start) {
      out += '%';
      continue;
    }
    Value v = keyed ? *keyed : next_arg();
    switch (c) {
      case 's':
      case 'r':
      case 'a': {
        std::string text = c == 's' ? ToString(v) : c == 'r' ? Repr(v) : AsciiRepr(v);
        if (d.precision >= 0 && static_cast<size_t>(d.precision) < utf8::Length(text)) {
          text = text.substr(0, utf8::Offsets(text)[d.precision]);
        }
        out += PadText(std::move(text), d);
        break;
      }
      case 'c': {
        std::string text;
        if (v.is_str() && v.AsStrObject().length() == 1) {
          text = v.AsStr();
        } else if (v.is_integer()) {
          if (v.AsInt() < 0 || v.AsInt() > 0x10FFFF) {
            throw ScriptError("OverflowError", "%c arg not in range(0x110000)");
          }
          utf8::Append(text, static_cast<uint32_t>(v.AsInt()));
        } else {
          throw TypeError("%c requires int or char");
        }
        out += PadText(std::move(text), d);
        break;
      }
      case 'd':
      case 'i':
      case 'u':
        if (!v.is_number()) {
          throw TypeError(std::string("%") + c + " format: a real number is required, not " +
                          TypeName(v));
        }
        out += PercentInt(d, c, v);
        break;
      case 'x':
      case 'X':
      case 'o':
        if (!v.is_integer()) {
          throw TypeError(std::string("%") + c + " format: an integer is required, not " +
                          TypeName(v));
        }
        out += PercentInt(d, c, v);
        break;
      case 'e':
      case 'E':
      case 'f':
      case 'F':
      case 'g':
      case 'G':
        if (!v.is_number()) throw TypeError("must be real number, not " + TypeName(v));
        out += PercentFloat(d, c, v);
        break;
      default: {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%x", static_cast<unsigned char>(c));
        throw ValueError(std::string("unsupported format character '") + c + "' (" + buf +
                         ") at index " + std::to_string(i));
      }
    }
    CheckStringSize(out.size());
  }
  // CPython takes any subscriptable argument but a tuple or str as a mapping, and then does not
  // complain about unused arguments ('ab' % [1, 2] is 'ab')
  bool mapping_like = mapping || args.is_list();
  if (!used_mapping && !mapping_like && next < items.size()) {
    throw TypeError("not all arguments converted during string formatting");
  }
  return out;
}

}  // namespace i2a::script::internal
