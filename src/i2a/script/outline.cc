#include "i2a/script/outline.h"

#include "i2a/script/ast.h"
#include "i2a/script/builtins.h"
#include "i2a/script/parser.h"

namespace i2a::script {
namespace {

using namespace internal;

// walks the tree once, noting definitions, bindings, calls and reads
class Walker {
 public:
  explicit Walker(Outline& out) : out_(out) {}

  void TopLevel(const Block& body) {
    for (const StmtPtr& s : body) {
      if (s->kind == StmtKind::kFunctionDef) {
        out_.functions.insert(static_cast<const FunctionDefStmt&>(*s).function->name);
      }
      in_function_ = false;
      Statement(*s);
    }
  }

 private:
  void Note(std::map<std::string, int>& names, const std::string& name, int line) {
    names.emplace(name, line);  // keeps the first line
  }

  void Bind(const Expr& target) {
    switch (target.kind) {
      case ExprKind::kName:
        out_.bound.insert(static_cast<const NameExpr&>(target).name);
        return;
      case ExprKind::kList:
      case ExprKind::kTuple:
        for (const ExprPtr& e : static_cast<const SequenceExpr&>(target).elements) Bind(*e);
        return;
      case ExprKind::kStarred:
        Bind(*static_cast<const StarredExpr&>(target).value);
        return;
      default:  // a subscript or attribute target reads its object
        Expression(target);
    }
  }

  void Function(const FunctionInfo& f) {
    out_.bound.insert(f.name);
    for (const ParamDecl& p : f.params) {
      out_.bound.insert(p.name);
      if (p.default_value) Expression(*p.default_value);
    }
    if (!f.var_positional.empty()) out_.bound.insert(f.var_positional);
    if (!f.var_keyword.empty()) out_.bound.insert(f.var_keyword);
    bool outer = in_function_;
    in_function_ = true;
    Statements(f.body);
    in_function_ = outer;
  }

  void Statements(const Block& body) {
    for (const StmtPtr& s : body) Statement(*s);
  }

  void Statement(const Stmt& s) {
    switch (s.kind) {
      case StmtKind::kExpr:
        Expression(*static_cast<const ExprStmt&>(s).expr);
        return;
      case StmtKind::kAssign: {
        const auto& a = static_cast<const AssignStmt&>(s);
        Expression(*a.value);
        for (const ExprPtr& t : a.targets) Bind(*t);
        return;
      }
      case StmtKind::kAugAssign: {
        const auto& a = static_cast<const AugAssignStmt&>(s);
        Expression(*a.value);
        Expression(*a.target);
        Bind(*a.target);
        return;
      }
      case StmtKind::kIf: {
        const auto& i = static_cast<const IfStmt&>(s);
        for (const auto& [test, body] : i.branches) {
          Expression(*test);
          Statements(body);
        }
        Statements(i.orelse);
        return;
      }
      case StmtKind::kWhile: {
        const auto& w = static_cast<const WhileStmt&>(s);
        Expression(*w.test);
        Statements(w.body);
        Statements(w.orelse);
        return;
      }
      case StmtKind::kFor: {
        const auto& f = static_cast<const ForStmt&>(s);
        Expression(*f.iter);
        Bind(*f.target);
        Statements(f.body);
        Statements(f.orelse);
        return;
      }
      case StmtKind::kReturn:
        if (const auto& r = static_cast<const ReturnStmt&>(s); r.value) Expression(*r.value);
        return;
      case StmtKind::kFunctionDef:
        Function(*static_cast<const FunctionDefStmt&>(s).function);
        return;
      case StmtKind::kImport:
        for (const auto& item : static_cast<const ImportStmt&>(s).items) {
          out_.bound.insert(item.alias);
        }
        return;
      case StmtKind::kImportFrom:
        for (const auto& [name, alias] : static_cast<const ImportFromStmt&>(s).names) {
          out_.bound.insert(alias.empty() ? name : alias);
        }
        return;
      case StmtKind::kTry: {
        const auto& t = static_cast<const TryStmt&>(s);
        Statements(t.body);
        for (const ExceptHandler& h : t.handlers) {
          if (h.type) Expression(*h.type);
          if (!h.name.empty()) out_.bound.insert(h.name);
          Statements(h.body);
        }
        Statements(t.orelse);
        Statements(t.finalbody);
        return;
      }
      case StmtKind::kRaise:
        if (const auto& r = static_cast<const RaiseStmt&>(s); r.exception) Expression(*r.exception);
        return;
      case StmtKind::kAssert: {
        const auto& a = static_cast<const AssertStmt&>(s);
        Expression(*a.test);
        if (a.message) Expression(*a.message);
        return;
      }
      case StmtKind::kDel:
        for (const ExprPtr& t : static_cast<const DelStmt&>(s).targets) Expression(*t);
        return;
      case StmtKind::kBreak:
      case StmtKind::kContinue:
      case StmtKind::kPass:
      case StmtKind::kGlobal:
      case StmtKind::kNonlocal:
        return;
    }
  }

  void FString(const std::vector<FStringPart>& parts) {
    for (const FStringPart& p : parts) {
      if (p.expr) Expression(*p.expr);
      FString(p.spec);
    }
  }

  void Expression(const Expr& e) {
    switch (e.kind) {
      case ExprKind::kName:
        Note(out_.read, static_cast<const NameExpr&>(e).name, e.line);
        return;
      case ExprKind::kConstant:
        return;
      case ExprKind::kFString:
        FString(static_cast<const FStringExpr&>(e).parts);
        return;
      case ExprKind::kUnary:
        Expression(*static_cast<const UnaryExpr&>(e).operand);
        return;
      case ExprKind::kBinary: {
        const auto& b = static_cast<const BinaryExpr&>(e);
        Expression(*b.left);
        Expression(*b.right);
        return;
      }
      case ExprKind::kBoolOp:
        for (const ExprPtr& v : static_cast<const BoolOpExpr&>(e).values) Expression(*v);
        return;
      case ExprKind::kCompare: {
        const auto& c = static_cast<const CompareExpr&>(e);
        Expression(*c.first);
        for (const auto& [op, operand] : c.rest) Expression(*operand);
        return;
      }
      case ExprKind::kIfElse: {
        const auto& i = static_cast<const IfElseExpr&>(e);
        Expression(*i.test);
        Expression(*i.body);
        Expression(*i.orelse);
        return;
      }
      case ExprKind::kCall: {
        const auto& c = static_cast<const CallExpr&>(e);
        if (!in_function_) out_.top_level_calls = true;
        if (c.func->kind == ExprKind::kName) {
          Note(out_.called, static_cast<const NameExpr&>(*c.func).name, e.line);
        }
        Expression(*c.func);
        for (const Argument& a : c.args) Expression(*a.value);
        return;
      }
      case ExprKind::kAttribute:
        Expression(*static_cast<const AttributeExpr&>(e).object);
        return;
      case ExprKind::kSubscript: {
        const auto& s = static_cast<const SubscriptExpr&>(e);
        Expression(*s.object);
        Expression(*s.index);
        return;
      }
      case ExprKind::kSlice: {
        const auto& s = static_cast<const SliceExpr&>(e);
        for (const ExprPtr* p : {&s.lower, &s.upper, &s.step}) {
          if (*p) Expression(**p);
        }
        return;
      }
      case ExprKind::kList:
      case ExprKind::kTuple:
      case ExprKind::kSet:
        for (const ExprPtr& x : static_cast<const SequenceExpr&>(e).elements) Expression(*x);
        return;
      case ExprKind::kDict:
        for (const auto& [k, v] : static_cast<const DictExpr&>(e).items) {
          if (k) Expression(*k);
          Expression(*v);
        }
        return;
      case ExprKind::kComprehension: {
        const auto& c = static_cast<const ComprehensionExpr&>(e);
        for (const ComprehensionFor& f : c.fors) {
          Expression(*f.iter);
          Bind(*f.target);
          for (const ExprPtr& cond : f.conditions) Expression(*cond);
        }
        Expression(*c.element);
        if (c.value) Expression(*c.value);
        return;
      }
      case ExprKind::kLambda: {
        // a lambda's body runs when it is called, not where it is written
        bool outer = in_function_;
        const FunctionInfo& f = *static_cast<const LambdaExpr&>(e).function;
        for (const ParamDecl& p : f.params) out_.bound.insert(p.name);
        in_function_ = true;
        Statements(f.body);
        in_function_ = outer;
        return;
      }
      case ExprKind::kStarred:
        Expression(*static_cast<const StarredExpr&>(e).value);
        return;
    }
  }

  Outline& out_;
  bool in_function_ = false;
};

}  // namespace

Outline OutlineProgram(std::string_view source) {
  std::shared_ptr<const Program> program = Parse(source, "<program>");
  Outline out;
  Walker(out).TopLevel(program->body);
  return out;
}

bool IsBuiltinName(const std::string& name) { return FindBuiltin(name) != nullptr; }

}  // namespace i2a::script
