// Internal to script/: the syntax tree the parser builds and the evaluator walks.
//
// Every node carries the line it starts on, which is the line errors report. Nodes are plain
// structs told apart by `kind`; the evaluator switches on it. A `Program` owns its whole tree;
// functions the program defines keep it alive through shared ownership.
//
//   std::shared_ptr<const Program> program = Parse(source, limits);
//   for (const StmtPtr& s : program->body) ...
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "i2a/script/value.h"

namespace i2a::script::internal {

// the one attribute starting with '_' a program may use, read-only: the name of a class,
// function or module (`type(e).__name__`); every other such attribute is a SandboxError
inline constexpr std::string_view kNameAttribute = "__name__";

struct Expr;
struct Stmt;
using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

// Which names a function (or comprehension) binds itself, and which it declares global or
// nonlocal; everything else it reads from enclosing scopes, globals or built-ins.
struct Scope {
  std::unordered_set<std::string> locals;
  std::unordered_set<std::string> globals;
  std::unordered_set<std::string> nonlocals;
};

enum class ExprKind {
  kName,
  kConstant,
  kFString,
  kUnary,
  kBinary,
  kBoolOp,
  kCompare,
  kIfElse,
  kCall,
  kAttribute,
  kSubscript,
  kSlice,
  kList,
  kTuple,
  kSet,
  kDict,
  kComprehension,
  kLambda,
  kStarred,
};

struct Expr {
  Expr(ExprKind k, int l) : kind(k), line(l) {}
  virtual ~Expr() = default;
  ExprKind kind;
  int line;
  int depth = 1;  // height of the tree below, bounded by the parser
};

struct NameExpr : Expr {
  NameExpr(int l, std::string n) : Expr(ExprKind::kName, l), name(std::move(n)) {}
  std::string name;
};

struct ConstantExpr : Expr {
  ConstantExpr(int l, Value v) : Expr(ExprKind::kConstant, l), value(std::move(v)) {}
  Value value;
};

// f"text {expr!r:spec} text": literal parts and replacement fields in order
struct FStringPart {
  std::string literal;  // used when expr is null
  ExprPtr expr;
  char conversion = 0;            // 0, 'r', 's' or 'a'
  std::vector<FStringPart> spec;  // the format spec, itself possibly holding fields
  std::string debug_text;         // "x=" for f"{x=}"
};

struct FStringExpr : Expr {
  explicit FStringExpr(int l) : Expr(ExprKind::kFString, l) {}
  std::vector<FStringPart> parts;
};

enum class UnaryOp { kNeg, kPos, kInvert, kNot };

struct UnaryExpr : Expr {
  UnaryExpr(int l, UnaryOp o, ExprPtr e)
      : Expr(ExprKind::kUnary, l), op(o), operand(std::move(e)) {}
  UnaryOp op;
  ExprPtr operand;
};

struct BinaryExpr : Expr {
  BinaryExpr(int l, BinaryOp o, ExprPtr a, ExprPtr b)
      : Expr(ExprKind::kBinary, l), op(o), left(std::move(a)), right(std::move(b)) {}
  BinaryOp op;
  ExprPtr left;
  ExprPtr right;
};

// a and b and c / a or b or c
struct BoolOpExpr : Expr {
  BoolOpExpr(int l, bool is_and) : Expr(ExprKind::kBoolOp, l), and_op(is_and) {}
  bool and_op;
  std::vector<ExprPtr> values;
};

enum class CompareOp { kLt, kLe, kGt, kGe, kEq, kNe, kIn, kNotIn, kIs, kIsNot };

// a < b <= c: `first`, then (op, operand) pairs
struct CompareExpr : Expr {
  CompareExpr(int l, ExprPtr f) : Expr(ExprKind::kCompare, l), first(std::move(f)) {}
  ExprPtr first;
  std::vector<std::pair<CompareOp, ExprPtr>> rest;
};

struct IfElseExpr : Expr {
  IfElseExpr(int l, ExprPtr t, ExprPtr b, ExprPtr e)
      : Expr(ExprKind::kIfElse, l), test(std::move(t)), body(std::move(b)), orelse(std::move(e)) {}
  ExprPtr test;
  ExprPtr body;
  ExprPtr orelse;
};

struct Argument {
  enum class Kind { kPositional, kKeyword, kStar, kDoubleStar };
  Kind kind;
  std::string name;  // for kKeyword
  ExprPtr value;
};

struct CallExpr : Expr {
  CallExpr(int l, ExprPtr f) : Expr(ExprKind::kCall, l), func(std::move(f)) {}
  ExprPtr func;
  std::vector<Argument> args;
};

struct AttributeExpr : Expr {
  AttributeExpr(int l, ExprPtr o, std::string n)
      : Expr(ExprKind::kAttribute, l), object(std::move(o)), name(std::move(n)) {}
  ExprPtr object;
  std::string name;
};

struct SubscriptExpr : Expr {
  SubscriptExpr(int l, ExprPtr o, ExprPtr i)
      : Expr(ExprKind::kSubscript, l), object(std::move(o)), index(std::move(i)) {}
  ExprPtr object;
  ExprPtr index;  // a SliceExpr for a[1:2]
};

// lower:upper:step, each possibly null; only as the index of a subscript
struct SliceExpr : Expr {
  explicit SliceExpr(int l) : Expr(ExprKind::kSlice, l) {}
  ExprPtr lower;
  ExprPtr upper;
  ExprPtr step;
};

// list, tuple or set display; elements may be StarredExpr
struct SequenceExpr : Expr {
  SequenceExpr(ExprKind k, int l) : Expr(k, l) {}
  std::vector<ExprPtr> elements;
  // a set display of constants a loop walks, which CPython builds as a frozenset constant
  bool folded = false;
};

// what CPython's compiler folds into a constant: literals, their negation and tuples of them
bool IsFoldedConstant(const Expr& e);

// {k: v, **d}: a null key marks a ** spread of `value`
struct DictExpr : Expr {
  explicit DictExpr(int l) : Expr(ExprKind::kDict, l) {}
  std::vector<std::pair<ExprPtr, ExprPtr>> items;
};

struct ComprehensionFor {
  ExprPtr target;
  ExprPtr iter;
  std::vector<ExprPtr> conditions;
};

// [elt for ...], {elt for ...}, {key: value for ...}; generator expressions are evaluated as
// lists
struct ComprehensionExpr : Expr {
  enum class Type { kList, kSet, kDict };
  ComprehensionExpr(int l, Type t) : Expr(ExprKind::kComprehension, l), type(t) {}
  Type type;
  ExprPtr element;  // the key for a dict
  ExprPtr value;    // dict only
  std::vector<ComprehensionFor> fors;
  Scope scope;
};

struct StarredExpr : Expr {
  StarredExpr(int l, ExprPtr v) : Expr(ExprKind::kStarred, l), value(std::move(v)) {}
  ExprPtr value;
};

struct ParamDecl {
  std::string name;
  ExprPtr default_value;  // null when required
  bool keyword_only = false;
};

struct FunctionInfo {
  std::string name;  // "<lambda>" for lambdas
  int line = 0;
  std::vector<ParamDecl> params;
  size_t positional_only = 0;
  std::string var_positional;
  std::string var_keyword;
  Block body;
  std::string doc;
  Scope scope;
};

struct LambdaExpr : Expr {
  explicit LambdaExpr(int l) : Expr(ExprKind::kLambda, l) {}
  std::unique_ptr<FunctionInfo> function;
};

enum class StmtKind {
  kExpr,
  kAssign,
  kAugAssign,
  kIf,
  kWhile,
  kFor,
  kBreak,
  kContinue,
  kPass,
  kReturn,
  kFunctionDef,
  kGlobal,
  kNonlocal,
  kImport,
  kImportFrom,
  kTry,
  kRaise,
  kAssert,
  kDel,
};

struct Stmt {
  Stmt(StmtKind k, int l) : kind(k), line(l) {}
  virtual ~Stmt() = default;
  StmtKind kind;
  int line;
};

struct ExprStmt : Stmt {
  ExprStmt(int l, ExprPtr e) : Stmt(StmtKind::kExpr, l), expr(std::move(e)) {}
  ExprPtr expr;
};

// a = b = value (an annotated assignment without value is a kPass, or evaluates its annotation)
struct AssignStmt : Stmt {
  explicit AssignStmt(int l) : Stmt(StmtKind::kAssign, l) {}
  std::vector<ExprPtr> targets;
  ExprPtr value;
  ExprPtr annotation;  // x: T = v at module level: T is evaluated after the assignment
};

struct AugAssignStmt : Stmt {
  AugAssignStmt(int l, BinaryOp o) : Stmt(StmtKind::kAugAssign, l), op(o) {}
  BinaryOp op;
  ExprPtr target;
  ExprPtr value;
};

// if / elif ... / else, flat so a long elif chain nests nothing
struct IfStmt : Stmt {
  explicit IfStmt(int l) : Stmt(StmtKind::kIf, l) {}
  std::vector<std::pair<ExprPtr, Block>> branches;
  Block orelse;
};

struct WhileStmt : Stmt {
  explicit WhileStmt(int l) : Stmt(StmtKind::kWhile, l) {}
  ExprPtr test;
  Block body;
  Block orelse;
};

struct ForStmt : Stmt {
  explicit ForStmt(int l) : Stmt(StmtKind::kFor, l) {}
  ExprPtr target;
  ExprPtr iter;
  Block body;
  Block orelse;
};

struct SimpleStmt : Stmt {
  using Stmt::Stmt;  // break, continue, pass
};

struct ReturnStmt : Stmt {
  explicit ReturnStmt(int l) : Stmt(StmtKind::kReturn, l) {}
  ExprPtr value;  // may be null
};

struct FunctionDefStmt : Stmt {
  explicit FunctionDefStmt(int l) : Stmt(StmtKind::kFunctionDef, l) {}
  std::unique_ptr<FunctionInfo> function;
};

// global / nonlocal
struct NamesStmt : Stmt {
  NamesStmt(StmtKind k, int l) : Stmt(k, l) {}
  std::vector<std::string> names;
};

struct ImportStmt : Stmt {
  explicit ImportStmt(int l) : Stmt(StmtKind::kImport, l) {}
  struct Item {
    std::string module;  // dotted
    std::string alias;   // the bound name
    // `import a.b` without `as` binds the top module a, as in Python
    bool binds_top_module = false;
  };
  std::vector<Item> items;
};

struct ImportFromStmt : Stmt {
  explicit ImportFromStmt(int l) : Stmt(StmtKind::kImportFrom, l) {}
  std::string module;
  std::vector<std::pair<std::string, std::string>> names;  // (name, alias)
  bool star = false;
};

struct ExceptHandler {
  int line = 0;
  ExprPtr type;  // null for a bare except
  std::string name;
  Block body;
};

struct TryStmt : Stmt {
  explicit TryStmt(int l) : Stmt(StmtKind::kTry, l) {}
  Block body;
  std::vector<ExceptHandler> handlers;
  Block orelse;
  Block finalbody;
};

struct RaiseStmt : Stmt {
  explicit RaiseStmt(int l) : Stmt(StmtKind::kRaise, l) {}
  ExprPtr exception;  // null for a bare raise
};

struct AssertStmt : Stmt {
  explicit AssertStmt(int l) : Stmt(StmtKind::kAssert, l) {}
  ExprPtr test;
  ExprPtr message;
};

struct DelStmt : Stmt {
  explicit DelStmt(int l) : Stmt(StmtKind::kDel, l) {}
  std::vector<ExprPtr> targets;
};

struct Program {
  std::string name;
  Block body;
};

}  // namespace i2a::script::internal
