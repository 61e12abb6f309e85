// Internal to script/: Python's string formatting: format specs (f-strings, format(), and
// str.format), and printf-style `%`. Widths and precisions are checked against the string size
// limit before any padding is made.
//
//   FormatValue(Value::Float(3.14159), ".2f");                  // "3.14"
//   FormatString("{} of {}", {Value::Int(1), Value::Int(2)}, {});  // "1 of 2"
//   PercentFormat("%5.1f%%", Value::Float(12.34));             // " 12.3%"
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "i2a/script/value.h"

namespace i2a::script::internal {

// format(value, spec)
std::string FormatValue(const Value& v, std::string_view spec);
// format_string.format(*args, **kwargs)
std::string FormatString(std::string_view format, const std::vector<Value>& args,
                         const std::vector<std::pair<std::string, Value>>& kwargs);
// format % args
std::string PercentFormat(std::string_view format, const Value& args);
// ascii(v): repr with every non-ASCII character escaped
std::string AsciiRepr(const Value& v);

}  // namespace i2a::script::internal
