#include "i2a/script/evaluator.h"

#include <algorithm>

#include "i2a/core/timer.h"
#include "i2a/script/binding.h"
#include "i2a/script/builtins.h"
#include "i2a/script/format.h"
#include "i2a/script/methods.h"
#include "i2a/script/operators.h"

namespace i2a::script::internal {
namespace {

ScriptError TypeError(const std::string& message) { return ScriptError("TypeError", message); }

std::string CalleeName(const Value& callee) {
  switch (callee.kind()) {
    case Value::Kind::kFunction:
      return callee.AsFunction().info->name;
    case Value::Kind::kHostFunction:
      return callee.AsHost().name;
    case Value::Kind::kMethod:
      return callee.AsMethod().method->name;
    default:
      return TypeName(callee);
  }
}

// a str CPython interns as a constant: ASCII letters, digits and underscores, not empty
bool IsNameLike(const Value& v) {
  if (!v.is_str() || v.AsStr().empty()) return false;
  return std::all_of(v.AsStr().begin(), v.AsStr().end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// sets the line of an error that does not have one yet
template <typename F>
auto WithLine(int line, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (ScriptError& e) {
    if (e.line() == 0) e.set_line(line);
    throw;
  }
}

// keeps a list of errors being handled in step with the except blocks that handle them
class Handling {
 public:
  Handling(std::vector<ScriptError>& stack, ScriptError error) : stack_(stack) {
    stack_.push_back(std::move(error));
  }
  ~Handling() { stack_.pop_back(); }

 private:
  std::vector<ScriptError>& stack_;
};

}  // namespace

Evaluator::Evaluator(Runtime& runtime, Env& globals, const ModuleTable& modules)
    : runtime_(runtime), globals_(globals), modules_(modules) {}

void Evaluator::Run(const std::shared_ptr<const Program>& program) {
  Frame top;
  top.owner = program;
  ExecBlock(program->body, top);
}

Value Evaluator::CallValue(const Value& callable, std::vector<Value> args) {
  return Call(callable, std::move(args), {}, 0);
}

// ---- statements

Evaluator::Flow Evaluator::ExecBlock(const Block& block, Frame& f) {
  for (const StmtPtr& s : block) {
    Flow flow = Exec(*s, f);
    if (flow != Flow::kNormal) return flow;
  }
  return Flow::kNormal;
}

Evaluator::Flow Evaluator::Exec(const Stmt& s, Frame& f) {
  return WithLine(s.line, [&] {
    runtime_.Tick();
    runtime_.CheckStack();
    return ExecStatement(s, f);
  });
}

Evaluator::Flow Evaluator::ExecStatement(const Stmt& s, Frame& f) {
  switch (s.kind) {
    case StmtKind::kExpr:
      Eval(*static_cast<const ExprStmt&>(s).expr, f);
      return Flow::kNormal;
    case StmtKind::kAssign: {
      const auto& a = static_cast<const AssignStmt&>(s);
      Value value = Eval(*a.value, f);
      for (const ExprPtr& target : a.targets) Assign(*target, value, f);
      if (a.annotation) Eval(*a.annotation, f);
      return Flow::kNormal;
    }
    case StmtKind::kAugAssign:
      ExecAugAssign(static_cast<const AugAssignStmt&>(s), f);
      return Flow::kNormal;
    case StmtKind::kIf: {
      const auto& i = static_cast<const IfStmt&>(s);
      for (const auto& [test, body] : i.branches) {
        if (Truthy(Eval(*test, f))) return ExecBlock(body, f);
      }
      return ExecBlock(i.orelse, f);
    }
    case StmtKind::kWhile:
      return ExecWhile(static_cast<const WhileStmt&>(s), f);
    case StmtKind::kFor:
      return ExecFor(static_cast<const ForStmt&>(s), f);
    case StmtKind::kBreak:
      return Flow::kBreak;
    case StmtKind::kContinue:
      return Flow::kContinue;
    case StmtKind::kPass:
    case StmtKind::kGlobal:
    case StmtKind::kNonlocal:
      return Flow::kNormal;
    case StmtKind::kReturn: {
      const auto& r = static_cast<const ReturnStmt&>(s);
      f.return_value = r.value ? Eval(*r.value, f) : Value();
      return Flow::kReturn;
    }
    case StmtKind::kFunctionDef: {
      const FunctionInfo& info = *static_cast<const FunctionDefStmt&>(s).function;
      StoreName(info.name, MakeFunction(info, f), f);
      return Flow::kNormal;
    }
    case StmtKind::kImport:
      ExecImport(static_cast<const ImportStmt&>(s), f);
      return Flow::kNormal;
    case StmtKind::kImportFrom:
      ExecImportFrom(static_cast<const ImportFromStmt&>(s), f);
      return Flow::kNormal;
    case StmtKind::kTry:
      return ExecTry(static_cast<const TryStmt&>(s), f);
    case StmtKind::kRaise:
      ExecRaise(static_cast<const RaiseStmt&>(s), f);
      return Flow::kNormal;
    case StmtKind::kAssert: {
      const auto& a = static_cast<const AssertStmt&>(s);
      if (!Truthy(Eval(*a.test, f))) {
        throw ScriptError("AssertionError", a.message ? ToString(Eval(*a.message, f)) : "");
      }
      return Flow::kNormal;
    }
    case StmtKind::kDel:
      for (const ExprPtr& target : static_cast<const DelStmt&>(s).targets) Delete(*target, f);
      return Flow::kNormal;
  }
  return Flow::kNormal;
}

Evaluator::Flow Evaluator::ExecWhile(const WhileStmt& s, Frame& f) {
  for (int64_t iterations = 1; Truthy(Eval(*s.test, f)); ++iterations) {
    runtime_.CheckLoopIterations(iterations);
    Flow flow = ExecBlock(s.body, f);
    if (flow == Flow::kBreak) return Flow::kNormal;
    if (flow == Flow::kReturn) return flow;
  }
  return ExecBlock(s.orelse, f);
}

Evaluator::Flow Evaluator::ExecFor(const ForStmt& s, Frame& f) {
  Iterator it(Eval(*s.iter, f));
  for (int64_t iterations = 1; std::optional<Value> item = it.Next(); ++iterations) {
    runtime_.CheckLoopIterations(iterations);
    Assign(*s.target, *item, f);
    Flow flow = ExecBlock(s.body, f);
    if (flow == Flow::kBreak) return Flow::kNormal;
    if (flow == Flow::kReturn) return flow;
  }
  return ExecBlock(s.orelse, f);
}

Evaluator::Flow Evaluator::ExecTry(const TryStmt& s, Frame& f) {
  if (s.finalbody.empty()) return ExecTryHandlers(s, f);
  std::exception_ptr pending;
  Flow flow = Flow::kNormal;
  try {
    flow = ExecTryHandlers(s, f);
  } catch (const ScriptError& e) {
    // limits stop the run at once: no finally block runs after one
    if (!e.catchable()) throw;
    pending = std::current_exception();
  }
  Value saved_return = f.return_value;
  Flow final_flow = ExecBlock(s.finalbody, f);
  // a return, break or continue in finally replaces the error or the earlier flow
  if (final_flow != Flow::kNormal) return final_flow;
  f.return_value = std::move(saved_return);
  if (pending) std::rethrow_exception(pending);
  return flow;
}

Evaluator::Flow Evaluator::ExecTryHandlers(const TryStmt& s, Frame& f) {
  std::optional<ScriptError> caught;
  Flow flow = Flow::kNormal;
  try {
    flow = ExecBlock(s.body, f);
  } catch (const ScriptError& e) {
    if (!e.catchable()) throw;
    caught = e;
  }
  if (!caught) return flow == Flow::kNormal ? ExecBlock(s.orelse, f) : flow;
  for (const ExceptHandler& h : s.handlers) {
    bool matches = !h.type;
    if (h.type) {
      Value type = Eval(*h.type, f);
      std::vector<Value> classes = type.is_tuple() ? type.items() : std::vector<Value>{type};
      for (const Value& cls : classes) {
        std::optional<std::string> name = ExceptionClassName(cls);
        if (!name) {
          throw ScriptError(
              "TypeError", "catching classes that do not inherit from BaseException is not allowed",
              h.line);
        }
        matches = matches || ExceptionIsA(caught->type(), *name);
      }
    }
    if (!matches) continue;
    if (!h.name.empty()) StoreName(h.name, MakeExceptionValue(*caught), f);
    Handling handling(handling_, *caught);
    Flow handler_flow = ExecBlock(h.body, f);
    if (!h.name.empty()) DeleteName(h.name, f, false);  // Python unbinds it after the block
    return handler_flow;
  }
  throw *caught;
}

void Evaluator::ExecRaise(const RaiseStmt& s, Frame& f) {
  if (!s.exception) {
    if (handling_.empty()) throw ScriptError("RuntimeError", "No active exception to reraise");
    throw handling_.back();
  }
  Value v = Eval(*s.exception, f);
  if (std::optional<std::string> name = ExceptionClassName(v)) throw ScriptError(*name, "");
  if (auto e = v.ObjectAs<ExceptionObject>()) throw ScriptError(e->type(), e->message());
  throw TypeError("exceptions must derive from BaseException");
}

void Evaluator::ExecAugAssign(const AugAssignStmt& s, Frame& f) {
  const Expr& target = *s.target;
  if (target.kind == ExprKind::kName) {
    const std::string& name = static_cast<const NameExpr&>(target).name;
    Value current = WithLine(target.line, [&] { return LookupName(name, f); });
    Value operand = Eval(*s.value, f);
    StoreName(name, InPlaceOperation(s.op, current, operand), f);
    return;
  }
  if (target.kind == ExprKind::kAttribute) {
    // as CPython: read, evaluate, operate, and only then fail to store
    const auto& a = static_cast<const AttributeExpr&>(target);
    Value object = Eval(*a.object, f);
    Value current = WithLine(target.line, [&] { return GetAttribute(object, a.name); });
    InPlaceOperation(s.op, current, Eval(*s.value, f));
    throw ScriptError("AttributeError",
                      "'" + TypeName(object) + "' object attribute '" + a.name + "' is read-only");
  }
  // a[i] += v and a[i:j] += v: the object and the index are evaluated once
  const auto& sub = static_cast<const SubscriptExpr&>(target);
  Value object = Eval(*sub.object, f);
  if (sub.index->kind == ExprKind::kSlice) {
    SliceBounds b = EvalSlice(static_cast<const SliceExpr&>(*sub.index), f);
    Value current = GetSlice(object, b.lower, b.upper, b.step);
    Value result = InPlaceOperation(s.op, current, Eval(*s.value, f));
    SetSlice(object, b.lower, b.upper, b.step, result);
    return;
  }
  Value key = Eval(*sub.index, f);
  Value current = WithLine(target.line, [&] { return GetItem(object, key); });
  Value operand = Eval(*s.value, f);
  SetItem(object, key, InPlaceOperation(s.op, current, operand));
}

void Evaluator::ExecImport(const ImportStmt& s, Frame& f) {
  for (const ImportStmt::Item& item : s.items) {
    // a.b.c needs a, a.b and a.b.c, and names the first one missing
    for (size_t dot = item.module.find('.');; dot = item.module.find('.', dot + 1)) {
      std::string prefix = item.module.substr(0, dot);
      if (!modules_.count(prefix)) {
        throw ScriptError("ModuleNotFoundError", "No module named '" + prefix + "'");
      }
      if (dot == std::string::npos) break;
    }
    const std::string& bound = item.binds_top_module ? item.alias : item.module;
    StoreName(item.alias, Value::Object(modules_.at(bound)), f);
  }
}

void Evaluator::ExecImportFrom(const ImportFromStmt& s, Frame& f) {
  if (s.module.starts_with(".")) {
    throw ScriptError("ImportError", "attempted relative import with no known parent package");
  }
  auto it = modules_.find(s.module);
  if (it == modules_.end()) {
    throw ScriptError("ModuleNotFoundError", "No module named '" + s.module + "'");
  }
  const Module& module = *it->second;
  if (s.star) {
    for (const auto& [name, value] : module.attributes()) {
      if (name[0] != '_') StoreName(name, value, f);
    }
    return;
  }
  for (const auto& [name, alias] : s.names) {
    std::optional<Value> v = module.GetAttr(name);
    if (!v) {
      throw ScriptError("ImportError",
                        "cannot import name '" + name + "' from '" + module.name() + "'");
    }
    StoreName(alias, std::move(*v), f);
  }
}

void Evaluator::Delete(const Expr& target, Frame& f) {
  WithLine(target.line, [&] {
    switch (target.kind) {
      case ExprKind::kName:
        DeleteName(static_cast<const NameExpr&>(target).name, f, true);
        return;
      case ExprKind::kList:
      case ExprKind::kTuple:
        for (const ExprPtr& e : static_cast<const SequenceExpr&>(target).elements) Delete(*e, f);
        return;
      case ExprKind::kSubscript: {
        const auto& sub = static_cast<const SubscriptExpr&>(target);
        Value object = Eval(*sub.object, f);
        if (sub.index->kind == ExprKind::kSlice) {
          SliceBounds b = EvalSlice(static_cast<const SliceExpr&>(*sub.index), f);
          DelSlice(object, b.lower, b.upper, b.step);
        } else {
          DelItem(object, Eval(*sub.index, f));
        }
        return;
      }
      default: {
        const auto& a = static_cast<const AttributeExpr&>(target);
        Value object = Eval(*a.object, f);
        throw ScriptError("AttributeError", "'" + TypeName(object) + "' object attribute '" +
                                                a.name + "' is read-only");
      }
    }
  });
}

// ---- names and targets

Value Evaluator::LookupName(const std::string& name, const Frame& f) const {
  if (f.scope && !f.scope->globals.count(name)) {
    if (f.scope->locals.count(name)) {
      auto it = f.env->vars.find(name);
      if (it != f.env->vars.end()) return it->second;
      throw ScriptError("UnboundLocalError", "cannot access local variable '" + name +
                                                 "' where it is not associated with a value");
    }
    for (const Env* e = f.env->parent.get(); e; e = e->parent.get()) {
      auto it = e->vars.find(name);
      if (it != e->vars.end()) return it->second;
    }
  }
  auto it = globals_.vars.find(name);
  if (it != globals_.vars.end()) return it->second;
  if (const Value* builtin = FindBuiltin(name)) return *builtin;
  throw ScriptError("NameError", "name '" + name + "' is not defined");
}

void Evaluator::StoreName(const std::string& name, Value value, Frame& f) {
  if (!f.scope || f.scope->globals.count(name)) {
    globals_.vars[name] = std::move(value);
    return;
  }
  if (f.scope->nonlocals.count(name)) {
    for (Env* e = f.env->parent.get(); e; e = e->parent.get()) {
      auto it = e->vars.find(name);
      if (it != e->vars.end()) {
        it->second = std::move(value);
        return;
      }
    }
    throw ScriptError("NameError", "no binding for nonlocal '" + name + "' found");
  }
  f.env->vars[name] = std::move(value);
}

void Evaluator::DeleteName(const std::string& name, Frame& f, bool must_exist) {
  auto& vars = !f.scope || f.scope->globals.count(name) ? globals_.vars : f.env->vars;
  if (vars.erase(name) == 0 && must_exist) {
    throw ScriptError("NameError", "name '" + name + "' is not defined");
  }
}

void Evaluator::Assign(const Expr& target, const Value& value, Frame& f) {
  switch (target.kind) {
    case ExprKind::kName:
      StoreName(static_cast<const NameExpr&>(target).name, value, f);
      return;
    case ExprKind::kSubscript: {
      const auto& sub = static_cast<const SubscriptExpr&>(target);
      Value object = Eval(*sub.object, f);
      if (sub.index->kind == ExprKind::kSlice) {
        SliceBounds b = EvalSlice(static_cast<const SliceExpr&>(*sub.index), f);
        WithLine(target.line, [&] { SetSlice(object, b.lower, b.upper, b.step, value); });
        return;
      }
      Value key = Eval(*sub.index, f);
      WithLine(target.line, [&] { SetItem(object, key, value); });
      return;
    }
    case ExprKind::kAttribute: {
      const auto& a = static_cast<const AttributeExpr&>(target);
      Value object = Eval(*a.object, f);
      throw ScriptError("AttributeError",
                        "'" + TypeName(object) + "' object attribute '" + a.name + "' is read-only",
                        target.line);
    }
    case ExprKind::kList:
    case ExprKind::kTuple:
      Unpack(static_cast<const SequenceExpr&>(target), value, f);
      return;
    default:
      throw ScriptError("SyntaxError", "cannot assign to expression", target.line);
  }
}

void Evaluator::Unpack(const SequenceExpr& targets, const Value& value, Frame& f) {
  const std::vector<ExprPtr>& elements = targets.elements;
  size_t n = elements.size();
  size_t star = n;
  for (size_t i = 0; i < n; ++i) {
    if (elements[i]->kind == ExprKind::kStarred) star = i;
  }
  std::vector<Value> items;
  if (value.is_list() || value.is_tuple()) {
    items = value.items();
  } else {
    if (!IsIterable(value)) {
      throw TypeError("cannot unpack non-iterable " + TypeName(value) + " object");
    }
    // without a starred target, reading one item more than needed tells "too many"
    Iterator it(value);
    while (star < n || items.size() <= n) {
      std::optional<Value> item = it.Next();
      if (!item) break;
      CheckContainerSize("list", items.size() + 1);
      items.push_back(std::move(*item));
    }
  }
  if (star == n) {
    if (items.size() > n) {
      throw ScriptError("ValueError",
                        "too many values to unpack (expected " + std::to_string(n) + ")");
    }
    if (items.size() < n) {
      throw ScriptError("ValueError", "not enough values to unpack (expected " + std::to_string(n) +
                                          ", got " + std::to_string(items.size()) + ")");
    }
    for (size_t i = 0; i < n; ++i) Assign(*elements[i], items[i], f);
    return;
  }
  if (items.size() < n - 1) {
    throw ScriptError("ValueError", "not enough values to unpack (expected at least " +
                                        std::to_string(n - 1) + ", got " +
                                        std::to_string(items.size()) + ")");
  }
  size_t after = n - 1 - star;
  for (size_t i = 0; i < star; ++i) Assign(*elements[i], items[i], f);
  std::vector<Value> middle(items.begin() + star, items.end() - after);
  Assign(*static_cast<const StarredExpr&>(*elements[star]).value, Value::NewList(std::move(middle)),
         f);
  for (size_t i = 0; i < after; ++i)
    Assign(*elements[star + 1 + i], items[items.size() - after + i], f);
}

namespace {

// `v.__name__`, the one dunder a program may read: the name of a class, function or module
Value NameAttribute(const Value& v) {
  if (std::optional<std::string> cls = ClassNameOf(v)) return Value::Str(*cls);
  auto after_dot = [](const std::string& name) { return name.substr(name.rfind('.') + 1); };
  switch (v.kind()) {
    case Value::Kind::kFunction:
      return Value::Str(v.AsFunction().info->name);
    case Value::Kind::kHostFunction:
      return Value::Str(after_dot(v.AsHost().name));
    case Value::Kind::kMethod:
      return Value::Str(after_dot(v.AsMethod().method->name));
    default:
      if (auto module = v.ObjectAs<Module>()) return Value::Str(module->name());
      throw ScriptError("AttributeError",
                        "'" + TypeName(v) + "' object has no attribute '__name__'");
  }
}

}  // namespace

Value Evaluator::GetAttribute(const Value& object, const std::string& name) const {
  if (name == kNameAttribute) return NameAttribute(object);
  if (name.empty() || name[0] == '_') {
    throw ScriptError("SandboxError", "access to '" + name + "' is not allowed");
  }
  if (object.kind() == Value::Kind::kHostFunction) {
    if (std::optional<std::string> cls = BuiltinClassName(object.AsHost())) {
      if (std::optional<Value> method = UnboundMethod(object, *cls, name)) return *method;
      throw ScriptError("AttributeError",
                        "type object '" + *cls + "' has no attribute '" + name + "'");
    }
  }
  if (object.is_object()) {
    if (std::optional<Value> v = object.AsObject()->GetAttr(name)) return *v;
    if (auto module = object.ObjectAs<Module>()) {
      throw ScriptError("AttributeError",
                        "module '" + module->name() + "' has no attribute '" + name + "'");
    }
  } else if (std::optional<Value> method = BuiltinMethod(object, name)) {
    return *method;
  }
  throw ScriptError("AttributeError",
                    "'" + TypeName(object) + "' object has no attribute '" + name + "'");
}

// ---- expressions

Value Evaluator::Eval(const Expr& e, Frame& f) {
  return WithLine(e.line, [&] {
    runtime_.Tick();
    runtime_.CheckStack();
    return EvalExpression(e, f);
  });
}

Value Evaluator::EvalExpression(const Expr& e, Frame& f) {
  switch (e.kind) {
    case ExprKind::kName:
      return LookupName(static_cast<const NameExpr&>(e).name, f);
    case ExprKind::kConstant:
      return static_cast<const ConstantExpr&>(e).value;
    case ExprKind::kFString:
      return EvalFString(static_cast<const FStringExpr&>(e), f);
    case ExprKind::kUnary: {
      const auto& u = static_cast<const UnaryExpr&>(e);
      return UnaryOperation(u.op, Eval(*u.operand, f));
    }
    case ExprKind::kBinary: {
      const auto& b = static_cast<const BinaryExpr&>(e);
      Value left = Eval(*b.left, f);
      Value right = Eval(*b.right, f);
      return BinaryOperation(b.op, left, right);
    }
    case ExprKind::kBoolOp: {
      const auto& b = static_cast<const BoolOpExpr&>(e);
      Value v = Eval(*b.values[0], f);
      for (size_t i = 1; i < b.values.size(); ++i) {
        if (Truthy(v) != b.and_op) return v;  // short-circuit
        v = Eval(*b.values[i], f);
      }
      return v;
    }
    case ExprKind::kCompare: {
      const auto& c = static_cast<const CompareExpr&>(e);
      Value left = Eval(*c.first, f);
      for (const auto& [op, operand] : c.rest) {
        Value right = Eval(*operand, f);
        if (!Compare(op, left, right)) return Value::Bool(false);
        left = std::move(right);
      }
      return Value::Bool(true);
    }
    case ExprKind::kIfElse: {
      const auto& c = static_cast<const IfElseExpr&>(e);
      return Truthy(Eval(*c.test, f)) ? Eval(*c.body, f) : Eval(*c.orelse, f);
    }
    case ExprKind::kCall:
      return EvalCall(static_cast<const CallExpr&>(e), f);
    case ExprKind::kAttribute: {
      const auto& a = static_cast<const AttributeExpr&>(e);
      return GetAttribute(Eval(*a.object, f), a.name);
    }
    case ExprKind::kSubscript:
      return EvalSubscript(static_cast<const SubscriptExpr&>(e), f);
    case ExprKind::kList:
      return Value::NewList(EvalElements(static_cast<const SequenceExpr&>(e).elements, f));
    case ExprKind::kTuple:
      return Value::NewTuple(EvalElements(static_cast<const SequenceExpr&>(e).elements, f));
    case ExprKind::kSet:
      return EvalSet(static_cast<const SequenceExpr&>(e), f);
    case ExprKind::kDict:
      return EvalDict(static_cast<const DictExpr&>(e), f);
    case ExprKind::kComprehension:
      return EvalComprehension(static_cast<const ComprehensionExpr&>(e), f);
    case ExprKind::kLambda:
      return MakeFunction(*static_cast<const LambdaExpr&>(e).function, f);
    case ExprKind::kSlice: {
      // its bounds first, as CPython builds the slice before it finds no use for it
      EvalSlice(static_cast<const SliceExpr&>(e), f);
      throw TypeError("slices are only supported as the only index (a[i:j], not a[i:j, k])");
    }
    case ExprKind::kStarred:
      throw ScriptError("SyntaxError", "can't use starred expression here");
  }
  return Value();
}

Value Evaluator::EvalFString(const FStringExpr& e, Frame& f) {
  return Value::Str(EvalFStringParts(e.parts, f));
}

std::string Evaluator::EvalFStringParts(const std::vector<FStringPart>& parts, Frame& f) {
  std::string out;
  for (const FStringPart& part : parts) {
    if (!part.expr) {
      out += part.literal;
    } else {
      Value v = Eval(*part.expr, f);
      if (part.conversion == 'r') v = Value::Str(Repr(v));
      if (part.conversion == 'a') v = Value::Str(AsciiRepr(v));
      if (part.conversion == 's') v = Value::Str(ToString(v));
      std::string spec = EvalFStringParts(part.spec, f);
      out += part.debug_text;
      out += FormatValue(v, spec);
    }
    CheckStringSize(out.size());
  }
  return out;
}

Value Evaluator::EvalSubscript(const SubscriptExpr& e, Frame& f) {
  Value object = Eval(*e.object, f);
  if (e.index->kind != ExprKind::kSlice) return GetItem(object, Eval(*e.index, f));
  SliceBounds b = EvalSlice(static_cast<const SliceExpr&>(*e.index), f);
  return GetSlice(object, b.lower, b.upper, b.step);
}

Evaluator::SliceBounds Evaluator::EvalSlice(const SliceExpr& slice, Frame& f) {
  SliceBounds b;
  if (slice.lower) b.lower = Eval(*slice.lower, f);
  if (slice.upper) b.upper = Eval(*slice.upper, f);
  if (slice.step) b.step = Eval(*slice.step, f);
  return b;
}

std::vector<Value> Evaluator::EvalElements(const std::vector<ExprPtr>& elements, Frame& f) {
  std::vector<Value> values;
  values.reserve(elements.size());
  for (const ExprPtr& element : elements) {
    if (element->kind != ExprKind::kStarred) {
      values.push_back(Eval(*element, f));
      continue;
    }
    std::vector<Value> spread = Collect(Eval(*static_cast<const StarredExpr&>(*element).value, f));
    CheckContainerSize("list", values.size() + spread.size());
    values.insert(values.end(), spread.begin(), spread.end());
  }
  return values;
}

// A set display of constants that CPython's compiler makes a frozenset constant: built from
// the elements, rebuilt from its own order when the compiler merges constants, and rebuilt once
// more when it interns a name-like string of it (what CPython's code does, measured on 3.11).
Value Evaluator::ConstantSet(const SequenceExpr& e, Frame& f) {
  Value set = Value::NewSet();
  bool interned = false;
  for (const ExprPtr& element : e.elements) {
    Value v = Eval(*element, f);
    interned = interned || IsNameLike(v);
    set.AsSet().Add(v);
  }
  for (int rebuild = 0; rebuild < (interned ? 2 : 1); ++rebuild) {
    Value again = Value::NewSet();
    for (const Value& x : set.AsSet().Elements()) again.AsSet().Add(x);
    set = std::move(again);
  }
  return set;
}

// element by element as CPython's BUILD_SET and SET_UPDATE, so that the table grows the same
// way; a display of more than two constants updates an empty set from a frozenset constant
Value Evaluator::EvalSet(const SequenceExpr& e, Frame& f) {
  if (e.folded) return ConstantSet(e, f);
  if (e.elements.size() > 2 && std::all_of(e.elements.begin(), e.elements.end(),
                                           [](const ExprPtr& x) { return IsFoldedConstant(*x); })) {
    Value set = Value::NewSet();
    set.AsSet().Update(ConstantSet(e, f));
    return set;
  }
  // the elements before the first starred one are all evaluated before any is added
  Value set = Value::NewSet();
  size_t first_star = 0;
  while (first_star < e.elements.size() && e.elements[first_star]->kind != ExprKind::kStarred) {
    ++first_star;
  }
  std::vector<Value> leading;
  for (size_t i = 0; i < first_star; ++i) leading.push_back(Eval(*e.elements[i], f));
  for (size_t i = 0; i < first_star; ++i) {
    WithLine(e.elements[i]->line, [&] { set.AsSet().Add(leading[i]); });
  }
  for (size_t i = first_star; i < e.elements.size(); ++i) {
    const Expr& element = *e.elements[i];
    if (element.kind == ExprKind::kStarred) {
      Value source = Eval(*static_cast<const StarredExpr&>(element).value, f);
      WithLine(element.line, [&] { set.AsSet().Update(source); });
    } else {
      Value v = Eval(element, f);
      WithLine(element.line, [&] { set.AsSet().Add(v); });
    }
  }
  return set;
}

Value Evaluator::EvalDict(const DictExpr& e, Frame& f) {
  Value dict = Value::NewDict();
  for (const auto& [key, value] : e.items) {
    if (!key) {
      Value other = Eval(*value, f);
      if (!other.is_dict()) throw TypeError("'" + TypeName(other) + "' object is not a mapping");
      for (const Dict::Entry* entry : other.AsDict().Entries())
        dict.AsDict().Set(entry->key, entry->value);
      continue;
    }
    Value k = Eval(*key, f);
    Value v = Eval(*value, f);
    WithLine(key->line, [&] { dict.AsDict().Set(k, std::move(v)); });
  }
  return dict;
}

Value Evaluator::EvalComprehension(const ComprehensionExpr& e, Frame& f) {
  // the first iterable belongs to the enclosing scope, as in Python
  Value first = Eval(*e.fors[0].iter, f);
  Frame inner;
  inner.env = NewEnv(f.env);
  inner.scope = &e.scope;
  inner.owner = f.owner;
  Value result = e.type == ComprehensionExpr::Type::kList  ? Value::NewList()
                 : e.type == ComprehensionExpr::Type::kSet ? Value::NewSet()
                                                           : Value::NewDict();
  ComprehensionLoop(e, 0, first, inner, result);
  return result;
}

void Evaluator::ComprehensionLoop(const ComprehensionExpr& e, size_t level, const Value& iterable,
                                  Frame& f, const Value& result) {
  const ComprehensionFor& clause = e.fors[level];
  Iterator it(iterable);
  for (int64_t iterations = 1; std::optional<Value> item = it.Next(); ++iterations) {
    runtime_.CheckLoopIterations(iterations);
    Assign(*clause.target, *item, f);
    bool keep = true;
    for (const ExprPtr& condition : clause.conditions) {
      if (!Truthy(Eval(*condition, f))) {
        keep = false;
        break;
      }
    }
    if (!keep) continue;
    if (level + 1 < e.fors.size()) {
      ComprehensionLoop(e, level + 1, Eval(*e.fors[level + 1].iter, f), f, result);
    } else if (e.type == ComprehensionExpr::Type::kList) {
      Value v = Eval(*e.element, f);
      std::vector<Value>& items = result.AsList().items;
      CheckContainerSize("list", items.size() + 1);
      ChargeMemory(sizeof(Value));
      items.push_back(std::move(v));
    } else if (e.type == ComprehensionExpr::Type::kSet) {
      Value v = Eval(*e.element, f);
      WithLine(e.element->line, [&] { result.AsSet().Add(v); });
    } else {
      Value k = Eval(*e.element, f);
      Value v = Eval(*e.value, f);
      result.AsDict().Set(k, std::move(v));
    }
  }
}

Value Evaluator::MakeFunction(const FunctionInfo& info, Frame& f) {
  auto fn = std::make_shared<Function>();
  fn->info = std::shared_ptr<const FunctionInfo>(f.owner, &info);
  for (const ParamDecl& p : info.params) {
    std::optional<Value> default_value;
    if (p.default_value) default_value = Eval(*p.default_value, f);
    fn->params.push_back(Param{p.name, std::move(default_value), p.keyword_only});
  }
  fn->closure = f.env;
  Track(fn);
  return Value::FromFunction(std::move(fn));
}

// ---- calls

Value Evaluator::EvalCall(const CallExpr& e, Frame& f) {
  Value callee = Eval(*e.func, f);
  std::vector<Value> positional;
  Keywords keywords;
  for (const Argument& arg : e.args) {
    switch (arg.kind) {
      case Argument::Kind::kPositional:
        positional.push_back(Eval(*arg.value, f));
        break;
      case Argument::Kind::kStar: {
        Value iterable = Eval(*arg.value, f);
        if (!IsIterable(iterable)) {
          throw TypeError(CalleeName(callee) + "() argument after * must be an iterable, not " +
                          TypeName(iterable));
        }
        std::vector<Value> spread = Collect(iterable);
        positional.insert(positional.end(), spread.begin(), spread.end());
        break;
      }
      case Argument::Kind::kKeyword:
        keywords.emplace_back(arg.name, Eval(*arg.value, f));
        break;
      case Argument::Kind::kDoubleStar: {
        Value mapping = Eval(*arg.value, f);
        if (!mapping.is_dict()) {
          throw TypeError(CalleeName(callee) + "() argument after ** must be a mapping, not " +
                          TypeName(mapping));
        }
        for (const Dict::Entry* entry : mapping.AsDict().Entries()) {
          if (!entry->key.is_str()) throw TypeError("keywords must be strings");
          for (const auto& [name, value] : keywords) {
            if (name == entry->key.AsStr()) {
              throw TypeError(CalleeName(callee) + "() got multiple values for keyword argument '" +
                              name + "'");
            }
          }
          keywords.emplace_back(entry->key.AsStr(), entry->value);
        }
        break;
      }
    }
  }
  return Call(callee, std::move(positional), std::move(keywords), e.line);
}

Value Evaluator::Call(const Value& callee, std::vector<Value> positional, Keywords keywords,
                      int line) {
  switch (callee.kind()) {
    case Value::Kind::kFunction:
      return CallFunction(callee.AsFunction(), std::move(positional), std::move(keywords));
    case Value::Kind::kHostFunction:
      return CallHost(callee.AsHost(), Value(), std::move(positional), std::move(keywords), line);
    case Value::Kind::kMethod: {
      const BoundMethod& m = callee.AsMethod();
      if (!m.unbound) {
        return CallHost(*m.method, m.self, std::move(positional), std::move(keywords), line);
      }
      // str.lower(s): the first argument is the value the method acts on
      const std::string& full = m.method->name;
      std::string type = full.substr(0, full.find('.'));
      if (positional.empty()) throw TypeError("unbound method " + full + "() needs an argument");
      Value self = std::move(positional.front());
      positional.erase(positional.begin());
      // a host object may call its type anything, so only a built-in value passes
      if (self.is_object() || TypeName(self) != type) {
        throw TypeError("descriptor '" + full.substr(type.size() + 1) + "' for '" + type +
                        "' objects doesn't apply to a '" + TypeName(self) + "' object");
      }
      return CallHost(*m.method, self, std::move(positional), std::move(keywords), line);
    }
    default:
      throw TypeError("'" + TypeName(callee) + "' object is not callable");
  }
}

Value Evaluator::CallFunction(const Function& fn, std::vector<Value> positional,
                              Keywords keywords) {
  const FunctionInfo& info = *fn.info;
  BoundArguments bound =
      Bind({info.name, fn.params, info.positional_only, info.var_positional, info.var_keyword},
           std::move(positional), std::move(keywords));
  runtime_.EnterCall();
  struct Leave {
    Runtime& runtime;
    ~Leave() { runtime.LeaveCall(); }
  } leave{runtime_};
  runtime_.NoteCall(info.name);
  Frame frame;
  frame.env = NewEnv(fn.closure);
  frame.scope = &info.scope;
  frame.owner = fn.info;
  for (size_t i = 0; i < fn.params.size(); ++i) {
    frame.env->vars[fn.params[i].name] = std::move(bound.values[i]);
  }
  if (!info.var_positional.empty()) {
    frame.env->vars[info.var_positional] = Value::NewTuple(std::move(bound.extra_positional));
  }
  if (!info.var_keyword.empty()) {
    Value kwargs = Value::NewDict();
    for (auto& [name, value] : bound.extra_keywords)
      kwargs.AsDict().Set(Value::Str(name), std::move(value));
    frame.env->vars[info.var_keyword] = std::move(kwargs);
  }
  Flow flow = ExecBlock(info.body, frame);
  return flow == Flow::kReturn ? frame.return_value : Value();
}

Value Evaluator::CallHost(const HostFunction& fn, const Value& self, std::vector<Value> positional,
                          Keywords keywords, int line) {
  BoundArguments bound =
      Bind({fn.name, fn.params, fn.positional_only, fn.var_positional, fn.var_keyword},
           std::move(positional), std::move(keywords));
  bool traced = fn.traced && runtime_.trace_enabled();
  if (fn.traced && !traced) runtime_.DropTrace();
  TraceEntry entry;
  if (traced) {
    entry.function = fn.name;
    entry.line = line;
    for (size_t i = 0; i < fn.params.size(); ++i) {
      entry.args.push_back(fn.params[i].name + "=" + Summarize(bound.values[i]));
    }
    for (const Value& v : bound.extra_positional) entry.args.push_back(Summarize(v));
    for (const auto& [name, value] : bound.extra_keywords)
      entry.args.push_back(name + "=" + Summarize(value));
  }
  Args args(fn, std::move(bound.values), std::move(bound.extra_positional),
            std::move(bound.extra_keywords), self, this);
  Stopwatch watch;
  auto record = [&](std::string result, std::string error) {
    if (!traced) return;
    entry.result = std::move(result);
    entry.error = std::move(error);
    entry.ms = watch.ElapsedMs();
    runtime_.AddTrace(std::move(entry));
  };
  try {
    Value result = fn.callback(args);
    record(Summarize(result), "");
    return result;
  } catch (const ScriptError& e) {
    record("", e.message().empty() ? e.type() : e.type() + ": " + e.message());
    throw;
  } catch (const std::bad_alloc&) {
    record("", "ResourceError: out of memory");
    throw ResourceError("out of memory in " + fn.name + "()");
  } catch (const std::exception& e) {
    // a failure inside the host reads to the program as a RuntimeError of that call
    record("", std::string("RuntimeError: ") + e.what());
    throw ScriptError("RuntimeError", fn.name + "() failed: " + e.what());
  }
}

}  // namespace i2a::script::internal
