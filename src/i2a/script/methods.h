// Internal to script/: the methods of the built-in types (str, list, dict, tuple), looked up by
// name and bound to the value they act on.
//
//   std::optional<Value> append = BuiltinMethod(list, "append");   // list.append, bound
//   std::optional<Value> lower = UnboundMethod(str_class, "str", "lower");  // str.lower
#pragma once

#include <optional>
#include <string>

#include "i2a/script/value.h"

namespace i2a::script::internal {

// `self.name` for a built-in method, or nullopt when the type has no such method
std::optional<Value> BuiltinMethod(const Value& self, const std::string& name);
// `cls.name` for the built-in class `cls` named `type` ("str"): the method unbound, as in
// `sorted(words, key=str.lower)`; nullopt when the class has no such method
std::optional<Value> UnboundMethod(const Value& cls, const std::string& type,
                                   const std::string& name);

}  // namespace i2a::script::internal
