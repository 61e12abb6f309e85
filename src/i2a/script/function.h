// Internal to script/: the scopes of running functions, the functions a program defines, and
// built-in methods bound to the value they act on.
//
// A Function keeps the syntax tree it was defined in alive (its `info` shares ownership of the
// whole Program) and, when defined inside another function, that function's scope.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "i2a/script/ast.h"
#include "i2a/script/host.h"
#include "i2a/script/value.h"

namespace i2a::script {
namespace internal {

// The variables of one call of a function (or one comprehension).
class Env : public GcObject {
 public:
  explicit Env(std::shared_ptr<Env> enclosing) : parent(std::move(enclosing)) {}
  ~Env() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override;

  std::unordered_map<std::string, Value> vars;
  // the scope of the enclosing function; null for module-level functions, which read globals
  std::shared_ptr<Env> parent;
};

// a new scope registered with the current run's cycle collector
std::shared_ptr<Env> NewEnv(std::shared_ptr<Env> parent);

}  // namespace internal

class Function : public GcObject {
 public:
  ~Function() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override;

  std::shared_ptr<const internal::FunctionInfo> info;
  // the parameters with their defaults evaluated when `def` ran
  std::vector<Param> params;
  std::shared_ptr<internal::Env> closure;
};

// A built-in method bound to its value (`[].append`), or, when `unbound`, taken from its class
// (`str.lower`, with `self` the class): then the first argument of a call is the value.
class BoundMethod : public GcObject {
 public:
  BoundMethod(Value s, std::shared_ptr<const HostFunction> m, bool from_class = false)
      : self(std::move(s)), method(std::move(m)), unbound(from_class) {}
  ~BoundMethod() override;
  void AppendReferences(std::vector<GcObject*>& out) const override;
  void ClearReferences() override { self = Value(); }

  Value self;
  std::shared_ptr<const HostFunction> method;
  bool unbound;
};

}  // namespace i2a::script
