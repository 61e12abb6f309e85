// Internal to script/: the methods of the built-in types (str, list, dict, tuple), looked up by
// name and bound to the value they act on.
//
//   std::optional<Value> append = BuiltinMethod(list, "append");   // list.append, bound
#pragma once

#include <optional>
#include <string>

#include "i2a/script/value.h"

namespace i2a::script::internal {

// `self.name` for a built-in method, or nullopt when the type has no such method
std::optional<Value> BuiltinMethod(const Value& self, const std::string& name);

}  // namespace i2a::script::internal
