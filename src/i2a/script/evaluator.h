// Internal to script/: walks a program's syntax tree. Statements and expressions each cost a
// step; errors get the line of the innermost statement or expression that was running; calls
// bind arguments against signatures; host calls are traced.
//
//   Evaluator evaluator(runtime, globals, modules);
//   evaluator.Run(program);
//   Value result = evaluator.Call(globals->vars["main"], {}, {}, 0);
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "i2a/script/ast.h"
#include "i2a/script/function.h"
#include "i2a/script/host.h"
#include "i2a/script/runtime.h"

namespace i2a::script::internal {

using Keywords = std::vector<std::pair<std::string, Value>>;
using ModuleTable = std::unordered_map<std::string, std::shared_ptr<Module>>;

class Evaluator : public Caller {
 public:
  Evaluator(Runtime& runtime, Env& globals, const ModuleTable& modules);

  // runs the top level of a program
  void Run(const std::shared_ptr<const Program>& program);
  // calls a function value; `line` is the call's (0 when the host calls)
  Value Call(const Value& callee, std::vector<Value> positional, Keywords keywords, int line);
  // for host callbacks (key= functions)
  Value CallValue(const Value& callable, std::vector<Value> args) override;

 private:
  enum class Flow { kNormal, kBreak, kContinue, kReturn };
  struct Frame {
    std::shared_ptr<Env> env;           // null at module level
    const Scope* scope = nullptr;       // null at module level
    std::shared_ptr<const void> owner;  // keeps the syntax tree alive
    Value return_value;
  };

  Flow ExecBlock(const Block& block, Frame& f);
  Flow Exec(const Stmt& s, Frame& f);
  Flow ExecStatement(const Stmt& s, Frame& f);
  Flow ExecWhile(const WhileStmt& s, Frame& f);
  Flow ExecFor(const ForStmt& s, Frame& f);
  Flow ExecTry(const TryStmt& s, Frame& f);
  Flow ExecTryHandlers(const TryStmt& s, Frame& f);
  void ExecAugAssign(const AugAssignStmt& s, Frame& f);
  void ExecImport(const ImportStmt& s, Frame& f);
  void ExecImportFrom(const ImportFromStmt& s, Frame& f);
  [[noreturn]] void ExecRaise(const RaiseStmt& s, Frame& f);
  void Delete(const Expr& target, Frame& f);

  Value Eval(const Expr& e, Frame& f);
  Value EvalExpression(const Expr& e, Frame& f);
  Value EvalFString(const FStringExpr& e, Frame& f);
  std::string EvalFStringParts(const std::vector<FStringPart>& parts, Frame& f);
  Value EvalCall(const CallExpr& e, Frame& f);
  Value EvalSubscript(const SubscriptExpr& e, Frame& f);
  struct SliceBounds {
    Value lower, upper, step;  // None when omitted
  };
  SliceBounds EvalSlice(const SliceExpr& slice, Frame& f);
  std::vector<Value> EvalElements(const std::vector<ExprPtr>& elements, Frame& f);
  Value EvalSet(const SequenceExpr& e, Frame& f);
  Value ConstantSet(const SequenceExpr& e, Frame& f);
  Value EvalDict(const DictExpr& e, Frame& f);
  Value EvalComprehension(const ComprehensionExpr& e, Frame& f);
  void ComprehensionLoop(const ComprehensionExpr& e, size_t level, const Value& iterable, Frame& f,
                         const Value& result);
  Value MakeFunction(const FunctionInfo& info, Frame& f);

  Value CallFunction(const Function& fn, std::vector<Value> positional, Keywords keywords);
  Value CallHost(const HostFunction& fn, const Value& self, std::vector<Value> positional,
                 Keywords keywords, int line);

  Value LookupName(const std::string& name, const Frame& f) const;
  void StoreName(const std::string& name, Value value, Frame& f);
  void DeleteName(const std::string& name, Frame& f, bool must_exist);
  void Assign(const Expr& target, const Value& value, Frame& f);
  void Unpack(const SequenceExpr& targets, const Value& value, Frame& f);
  Value GetAttribute(const Value& object, const std::string& name) const;

  Runtime& runtime_;
  Env& globals_;
  const ModuleTable& modules_;
  // errors being handled by except blocks, innermost last (for a bare `raise`)
  std::vector<ScriptError> handling_;
};

}  // namespace i2a::script::internal
