// Internal to script/: the names every program sees without importing (len, range, print, the
// exception types, __name__, ...), and the exception objects `except E as e` binds.
//
// Not there, on purpose: eval, exec, compile, open, input, getattr, setattr, globals, locals,
// vars, dir, __import__, breakpoint, exit. Calling one fails like any unknown name:
// "NameError: name 'eval' is not defined".
//
//   const Value* len = FindBuiltin("len");
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/script/host.h"
#include "i2a/script/value.h"

namespace i2a::script::internal {

// null when there is no such built-in
const Value* FindBuiltin(const std::string& name);

// sorts `items` by key(item) (by the items when `key` is None), stable like Python's sort,
// optionally reversed; `caller` calls the key function
void SortItems(std::vector<Value>& items, const Value& key, bool reverse, const Args& caller);

// An exception as a value: what `except ValueError as e` binds and `raise e` raises.
class ExceptionObject : public HostObject {
 public:
  // `args_repr` is how the arguments read inside ValueError(...) in repr
  ExceptionObject(std::string type, std::string message, std::string args_repr);
  const std::string& type() const { return type_; }
  const std::string& message() const { return message_; }

  std::string TypeName() const override { return type_; }
  std::string Repr() const override { return type_ + "(" + args_repr_ + ")"; }
  std::string Str() const override { return message_; }

 private:
  std::string type_;
  std::string message_;
  std::string args_repr_;
};

// the name of the built-in class (int, list, ValueError, ...) `f` constructs, or nullopt for a
// function that is not a class
std::optional<std::string> BuiltinClassName(const HostFunction& f);
// the name of the class `v` is: a built-in class (int, list, ValueError) or what type() gives
// for other types (NoneType, function); nullopt when `v` is not a class
std::optional<std::string> ClassNameOf(const Value& v);
// the exception value for an error that was raised
Value MakeExceptionValue(const ScriptError& error);
// the name of the exception class `v` is (the built-in ValueError, ...), or nullopt
std::optional<std::string> ExceptionClassName(const Value& v);
// whether an exception of `type` is an instance of class `base` (unknown types, such as a
// host's own, count as subclasses of Exception)
bool ExceptionIsA(const std::string& type, const std::string& base);

}  // namespace i2a::script::internal
