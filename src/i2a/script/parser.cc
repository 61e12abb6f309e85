#include "i2a/script/parser.h"

#include <algorithm>
#include <unordered_set>

#include "i2a/script/lexer.h"

namespace i2a::script::internal {
namespace {

const std::unordered_set<std::string>& Keywords() {
  static const std::unordered_set<std::string> keywords = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  return keywords;
}

ScriptError SyntaxError(const std::string& message, int line) {
  return ScriptError("SyntaxError", message, line);
}

ScriptError SandboxError(const std::string& message, int line) {
  return ScriptError("SandboxError", message, line);
}

ScriptError AttributeRefused(const std::string& name, int line) {
  return SandboxError("access to '" + name + "' is not allowed", line);
}

int DepthOf(const ExprPtr& e) { return e ? e->depth : 0; }

// what an assignment target is called in "cannot assign to ..."
std::string TargetDescription(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kCall:
      return "function call";
    case ExprKind::kConstant: {
      const Value& v = static_cast<const ConstantExpr&>(e).value;
      if (v.is_none()) return "None";
      if (v.is_bool()) return v.AsBool() ? "True" : "False";
      return "literal";
    }
    case ExprKind::kFString:
      return "f-string expression";
    case ExprKind::kCompare:
      return "comparison";
    case ExprKind::kIfElse:
      return "conditional expression";
    case ExprKind::kLambda:
      return "lambda";
    case ExprKind::kDict:
      return "dict literal";
    case ExprKind::kSet:
      return "set display";
    case ExprKind::kComprehension:
      switch (static_cast<const ComprehensionExpr&>(e).type) {
        case ComprehensionExpr::Type::kList:
          return "list comprehension";
        case ComprehensionExpr::Type::kSet:
          return "set comprehension";
        default:
          return "dict comprehension";
      }
    case ExprKind::kTuple:
      return "tuple";
    case ExprKind::kList:
      return "list";
    default:
      return "expression";
  }
}

// Names a block binds (assignments, loop targets, defs, imports, except names, del), not
// looking into nested functions or comprehensions, which have scopes of their own.
class BindingCollector {
 public:
  explicit BindingCollector(Scope& scope) : scope_(scope) {}

  void Block(const internal::Block& block) {
    for (const StmtPtr& s : block) Statement(*s);
  }

  void Target(const Expr& e) {
    switch (e.kind) {
      case ExprKind::kName:
        scope_.locals.insert(static_cast<const NameExpr&>(e).name);
        break;
      case ExprKind::kList:
      case ExprKind::kTuple:
        for (const ExprPtr& item : static_cast<const SequenceExpr&>(e).elements) Target(*item);
        break;
      case ExprKind::kStarred:
        Target(*static_cast<const StarredExpr&>(e).value);
        break;
      default:
        break;
    }
  }

 private:
  void Statement(const Stmt& s) {
    switch (s.kind) {
      case StmtKind::kAssign:
        for (const ExprPtr& t : static_cast<const AssignStmt&>(s).targets) Target(*t);
        break;
      case StmtKind::kAugAssign:
        Target(*static_cast<const AugAssignStmt&>(s).target);
        break;
      case StmtKind::kFor: {
        const auto& f = static_cast<const ForStmt&>(s);
        Target(*f.target);
        Block(f.body);
        Block(f.orelse);
        break;
      }
      case StmtKind::kWhile: {
        const auto& w = static_cast<const WhileStmt&>(s);
        Block(w.body);
        Block(w.orelse);
        break;
      }
      case StmtKind::kIf: {
        const auto& i = static_cast<const IfStmt&>(s);
        for (const auto& [test, body] : i.branches) Block(body);
        Block(i.orelse);
        break;
      }
      case StmtKind::kTry: {
        const auto& t = static_cast<const TryStmt&>(s);
        Block(t.body);
        for (const ExceptHandler& h : t.handlers) {
          if (!h.name.empty()) scope_.locals.insert(h.name);
          Block(h.body);
        }
        Block(t.orelse);
        Block(t.finalbody);
        break;
      }
      case StmtKind::kFunctionDef:
        scope_.locals.insert(static_cast<const FunctionDefStmt&>(s).function->name);
        break;
      case StmtKind::kImport:
        for (const auto& item : static_cast<const ImportStmt&>(s).items) {
          scope_.locals.insert(item.alias);
        }
        break;
      case StmtKind::kImportFrom:
        for (const auto& [name, alias] : static_cast<const ImportFromStmt&>(s).names) {
          scope_.locals.insert(alias);
        }
        break;
      case StmtKind::kDel:
        for (const ExprPtr& t : static_cast<const DelStmt&>(s).targets) Target(*t);
        break;
      case StmtKind::kGlobal:
        for (const std::string& n : static_cast<const NamesStmt&>(s).names)
          scope_.globals.insert(n);
        break;
      case StmtKind::kNonlocal:
        for (const std::string& n : static_cast<const NamesStmt&>(s).names) {
          scope_.nonlocals.insert(n);
        }
        break;
      default:
        break;
    }
  }

  Scope& scope_;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, int depth) : tokens_(std::move(tokens)), depth_(depth) {}

  Block ParseFile() {
    Block body;
    while (Peek().kind != TokenKind::kEnd) ParseStatement(body);
    return body;
  }

  // the whole token stream as one expression (an f-string field)
  ExprPtr ParseLoneExpression() {
    ExprPtr e = ParseStarExpressions();
    if (Peek().kind != TokenKind::kNewline && Peek().kind != TokenKind::kEnd) {
      throw SyntaxError("f-string: invalid syntax", Peek().line);
    }
    return e;
  }

 private:
  // counts recursion of the parser; every recursive path passes through one of these
  class DepthGuard {
   public:
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxExprDepth) {
        throw SyntaxError("expression is nested too deeply", p_.Peek().line);
      }
    }
    ~DepthGuard() { --p_.depth_; }

   private:
    Parser& p_;
  };

  // ---- tokens

  const Token& Peek(size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  int Line() const { return Peek().line; }
  bool IsOp(std::string_view op, size_t ahead = 0) const {
    const Token& t = Peek(ahead);
    return t.kind == TokenKind::kOp && t.text == op;
  }
  bool IsKeyword(std::string_view kw, size_t ahead = 0) const {
    const Token& t = Peek(ahead);
    return t.kind == TokenKind::kName && t.text == kw;
  }
  bool AcceptOp(std::string_view op) {
    if (!IsOp(op)) return false;
    Next();
    return true;
  }
  bool AcceptKeyword(std::string_view kw) {
    if (!IsKeyword(kw)) return false;
    Next();
    return true;
  }
  void ExpectOp(std::string_view op) {
    if (!AcceptOp(op)) throw InvalidSyntax();
  }
  void ExpectColon() {
    if (!AcceptOp(":")) throw SyntaxError("expected ':'", Line());
  }
  ScriptError InvalidSyntax() const { return SyntaxError("invalid syntax", Line()); }

  std::string ExpectName() {
    const Token& t = Peek();
    if (t.kind != TokenKind::kName || Keywords().count(t.text)) throw InvalidSyntax();
    return Next().text;
  }

  // whether the next token can start an expression
  bool StartsExpression(size_t ahead = 0) const {
    const Token& t = Peek(ahead);
    switch (t.kind) {
      case TokenKind::kNumber:
      case TokenKind::kString:
        return true;
      case TokenKind::kName:
        return !Keywords().count(t.text) || t.text == "True" || t.text == "False" ||
               t.text == "None" || t.text == "not" || t.text == "lambda" || t.text == "await" ||
               t.text == "yield";
      case TokenKind::kOp:
        return t.text == "(" || t.text == "[" || t.text == "{" || t.text == "-" || t.text == "+" ||
               t.text == "~" || t.text == "*" || t.text == "...";
      default:
        return false;
    }
  }

  void Deepen(Expr& node, int child_depth) {
    node.depth = child_depth + 1;
    if (node.depth > kMaxExprDepth) throw SyntaxError("expression is nested too deeply", node.line);
  }

  // ---- statements

  void ParseStatement(Block& out) {
    const Token& t = Peek();
    if (t.kind == TokenKind::kIndent)
      throw ScriptError("IndentationError", "unexpected indent", t.line);
    if (IsOp("@")) throw SandboxError("decorators are not allowed", t.line);
    if (t.kind == TokenKind::kName) {
      if (t.text == "if") return out.push_back(ParseIf());
      if (t.text == "while") return out.push_back(ParseWhile());
      if (t.text == "for") return out.push_back(ParseFor());
      if (t.text == "try") return out.push_back(ParseTry());
      if (t.text == "def") return out.push_back(ParseDef());
      if (t.text == "class") throw SandboxError("class definitions are not allowed", t.line);
      if (t.text == "with") throw SandboxError("'with' statements are not allowed", t.line);
      if (t.text == "async") throw SandboxError("'async' is not allowed", t.line);
    }
    ParseSimpleStatements(out);
  }

  void ParseSimpleStatements(Block& out) {
    while (true) {
      out.push_back(ParseSimpleStatement());
      if (!AcceptOp(";")) break;
      if (Peek().kind == TokenKind::kNewline) break;
    }
    if (Peek().kind != TokenKind::kNewline && Peek().kind != TokenKind::kEnd) throw InvalidSyntax();
    Next();
  }

  StmtPtr ParseSimpleStatement() {
    const Token& t = Peek();
    int line = t.line;
    if (t.kind == TokenKind::kName) {
      const std::string& w = t.text;
      if (w == "pass") return Simple(StmtKind::kPass);
      if (w == "break") {
        if (loop_depth_ == 0) throw SyntaxError("'break' outside loop", line);
        return Simple(StmtKind::kBreak);
      }
      if (w == "continue") {
        if (loop_depth_ == 0) throw SyntaxError("'continue' not properly in loop", line);
        return Simple(StmtKind::kContinue);
      }
      if (w == "return") return ParseReturn();
      if (w == "global" || w == "nonlocal") return ParseNames();
      if (w == "import") return ParseImport();
      if (w == "from") return ParseImportFrom();
      if (w == "raise") return ParseRaise();
      if (w == "assert") return ParseAssert();
      if (w == "del") return ParseDel();
      if (w == "yield") throw SandboxError("'yield' is not allowed (no generators)", line);
      if (w == "print" &&
          (Peek(1).kind == TokenKind::kString || Peek(1).kind == TokenKind::kNumber ||
           (Peek(1).kind == TokenKind::kName && !Keywords().count(Peek(1).text)))) {
        throw SyntaxError("Missing parentheses in call to 'print'. Did you mean print(...)?", line);
      }
    }
    ExprPtr first = ParseStarExpressions();
    if (IsOp(":")) return ParseAnnotated(std::move(first));
    if (std::optional<BinaryOp> op = AugmentedOp()) return ParseAugmented(std::move(first), *op);
    if (!IsOp("=")) {
      if (first->kind == ExprKind::kStarred) {
        throw SyntaxError("can't use starred expression here", first->line);
      }
      return std::make_unique<ExprStmt>(line, std::move(first));
    }
    auto assign = std::make_unique<AssignStmt>(line);
    std::vector<ExprPtr> parts;
    parts.push_back(std::move(first));
    while (AcceptOp("=")) {
      if (IsKeyword("yield")) throw SandboxError("'yield' is not allowed (no generators)", Line());
      parts.push_back(ParseStarExpressions());
    }
    assign->value = std::move(parts.back());
    parts.pop_back();
    if (parts.size() == 1 && MaybeMeantEquals(*parts[0])) {
      throw SyntaxError("cannot assign to " + TargetDescription(*parts[0]) +
                            " here. Maybe you meant '==' instead of '='?",
                        parts[0]->line);
    }
    for (ExprPtr& target : parts) {
      CheckTarget(*target, "assign to");
      assign->targets.push_back(std::move(target));
    }
    return assign;
  }

  // `f() = 1`, `x + 1 = 2`: an expression that cannot be assigned to and reads like a
  // comparison written with '=', which CPython points out
  static bool MaybeMeantEquals(const Expr& target) {
    switch (target.kind) {
      case ExprKind::kCall:
      case ExprKind::kFString:
      case ExprKind::kBinary:
      case ExprKind::kDict:
      case ExprKind::kSet:
      case ExprKind::kComprehension:
        return true;
      case ExprKind::kUnary:
        return static_cast<const UnaryExpr&>(target).op != UnaryOp::kNot;
      case ExprKind::kConstant: {
        const Value& v = static_cast<const ConstantExpr&>(target).value;
        return !v.is_none() && !v.is_bool();
      }
      default:
        return false;
    }
  }

  StmtPtr Simple(StmtKind kind) {
    int line = Next().line;
    return std::make_unique<SimpleStmt>(kind, line);
  }

  std::optional<BinaryOp> AugmentedOp() const {
    static const std::pair<const char*, BinaryOp> kOps[] = {
        {"+=", BinaryOp::kAdd},    {"-=", BinaryOp::kSub},       {"*=", BinaryOp::kMul},
        {"/=", BinaryOp::kDiv},    {"//=", BinaryOp::kFloorDiv}, {"%=", BinaryOp::kMod},
        {"**=", BinaryOp::kPow},   {"<<=", BinaryOp::kLShift},   {">>=", BinaryOp::kRShift},
        {"&=", BinaryOp::kBitAnd}, {"|=", BinaryOp::kBitOr},     {"^=", BinaryOp::kBitXor}};
    for (const auto& [text, op] : kOps) {
      if (IsOp(text)) return op;
    }
    return std::nullopt;
  }

  StmtPtr ParseAugmented(ExprPtr target, BinaryOp op) {
    int line = target->line;
    Next();
    if (target->kind != ExprKind::kName && target->kind != ExprKind::kAttribute &&
        target->kind != ExprKind::kSubscript) {
      throw SyntaxError(
          "'" + TargetDescription(*target) + "' is an illegal expression for augmented assignment",
          line);
    }
    auto stmt = std::make_unique<AugAssignStmt>(line, op);
    stmt->target = std::move(target);
    stmt->value = ParseStarExpressions();
    return stmt;
  }

  // x: int = 5 assigns. As in CPython, the annotation is evaluated (last) only at module level
  // and without `from __future__ import annotations`; `a[i]: int` alone then evaluates a and i.
  StmtPtr ParseAnnotated(ExprPtr target) {
    int line = target->line;
    Next();
    if (target->kind == ExprKind::kTuple || target->kind == ExprKind::kList) {
      throw SyntaxError("only single target (not tuple) can be annotated", line);
    }
    CheckTarget(*target, "assign to");
    ExprPtr annotation = ParseTest();
    if (function_depth_ > 0 || postponed_annotations_) annotation.reset();
    if (AcceptOp("=")) {
      auto assign = std::make_unique<AssignStmt>(line);
      assign->targets.push_back(std::move(target));
      assign->value = ParseStarExpressions();
      assign->annotation = std::move(annotation);
      return assign;
    }
    if (!annotation) return std::make_unique<SimpleStmt>(StmtKind::kPass, line);
    // what is evaluated, in order, as the elements of a tuple nobody keeps
    auto evaluated = std::make_unique<SequenceExpr>(ExprKind::kTuple, line);
    if (target->kind == ExprKind::kAttribute) {
      evaluated->elements.push_back(std::move(static_cast<AttributeExpr&>(*target).object));
    } else if (target->kind == ExprKind::kSubscript) {
      auto& sub = static_cast<SubscriptExpr&>(*target);
      evaluated->elements.push_back(std::move(sub.object));
      if (sub.index->kind != ExprKind::kSlice) evaluated->elements.push_back(std::move(sub.index));
    }
    evaluated->elements.push_back(std::move(annotation));
    return std::make_unique<ExprStmt>(line, std::move(evaluated));
  }

  // refuses what cannot be assigned to (or deleted, `verb` "delete")
  void CheckTarget(const Expr& e, const char* verb) {
    switch (e.kind) {
      case ExprKind::kName:
      case ExprKind::kAttribute:
      case ExprKind::kSubscript:
        return;
      case ExprKind::kList:
      case ExprKind::kTuple: {
        int starred = 0;
        for (const ExprPtr& item : static_cast<const SequenceExpr&>(e).elements) {
          if (item->kind == ExprKind::kStarred) {
            if (std::string_view(verb) != "assign to") {
              throw SyntaxError(std::string("cannot ") + verb + " starred", item->line);
            }
            if (++starred > 1) {
              throw SyntaxError("multiple starred expressions in assignment", item->line);
            }
            CheckTarget(*static_cast<const StarredExpr&>(*item).value, verb);
          } else {
            CheckTarget(*item, verb);
          }
        }
        return;
      }
      case ExprKind::kStarred:
        throw SyntaxError("starred assignment target must be in a list or tuple", e.line);
      default:
        throw SyntaxError(std::string("cannot ") + verb + " " + TargetDescription(e), e.line);
    }
  }

  StmtPtr ParseReturn() {
    int line = Next().line;
    if (function_depth_ == 0) throw SyntaxError("'return' outside function", line);
    auto stmt = std::make_unique<ReturnStmt>(line);
    if (StartsExpression()) stmt->value = ParseStarExpressions();
    return stmt;
  }

  StmtPtr ParseNames() {
    const Token& t = Next();
    StmtKind kind = t.text == "global" ? StmtKind::kGlobal : StmtKind::kNonlocal;
    if (kind == StmtKind::kNonlocal && function_depth_ == 0) {
      throw SyntaxError("nonlocal declaration not allowed at module level", t.line);
    }
    auto stmt = std::make_unique<NamesStmt>(kind, t.line);
    do {
      stmt->names.push_back(ExpectName());
    } while (AcceptOp(","));
    return stmt;
  }

  std::string ParseDottedName() {
    std::string name = ExpectName();
    while (AcceptOp(".")) {
      name += '.';
      name += ExpectName();
    }
    return name;
  }

  StmtPtr ParseImport() {
    int line = Next().line;
    auto stmt = std::make_unique<ImportStmt>(line);
    do {
      ImportStmt::Item item;
      item.module = ParseDottedName();
      if (AcceptKeyword("as")) {
        item.alias = ExpectName();
      } else {
        item.alias = item.module.substr(0, item.module.find('.'));
        item.binds_top_module = item.alias != item.module;
      }
      stmt->items.push_back(std::move(item));
    } while (AcceptOp(","));
    return stmt;
  }

  StmtPtr ParseImportFrom() {
    int line = Next().line;
    auto stmt = std::make_unique<ImportFromStmt>(line);
    while (IsOp(".") || IsOp("...")) stmt->module += Next().text;
    if (!IsKeyword("import")) stmt->module += ParseDottedName();
    if (!AcceptKeyword("import")) throw InvalidSyntax();
    if (AcceptOp("*")) {
      if (function_depth_ > 0) throw SyntaxError("import * only allowed at module level", line);
      stmt->star = true;
      return stmt;
    }
    bool parenthesized = AcceptOp("(");
    do {
      if (parenthesized && IsOp(")")) break;
      std::string name = ExpectName();
      if (name[0] == '_' && stmt->module != "__future__") throw AttributeRefused(name, Line());
      std::string alias = AcceptKeyword("as") ? ExpectName() : name;
      if (stmt->module == "__future__" && name == "annotations") postponed_annotations_ = true;
      stmt->names.emplace_back(std::move(name), std::move(alias));
    } while (AcceptOp(","));
    if (parenthesized) ExpectOp(")");
    if (stmt->names.empty()) throw InvalidSyntax();
    return stmt;
  }

  StmtPtr ParseRaise() {
    int line = Next().line;
    auto stmt = std::make_unique<RaiseStmt>(line);
    if (StartsExpression()) {
      stmt->exception = ParseTest();
      if (AcceptKeyword("from")) ParseTest();  // the cause is not kept
    }
    return stmt;
  }

  StmtPtr ParseAssert() {
    int line = Next().line;
    auto stmt = std::make_unique<AssertStmt>(line);
    stmt->test = ParseTest();
    if (AcceptOp(",")) stmt->message = ParseTest();
    return stmt;
  }

  StmtPtr ParseDel() {
    int line = Next().line;
    auto stmt = std::make_unique<DelStmt>(line);
    do {
      if (!StartsExpression()) break;
      ExprPtr target = ParseBitOr();
      CheckTarget(*target, "delete");
      stmt->targets.push_back(std::move(target));
    } while (AcceptOp(","));
    if (stmt->targets.empty()) throw InvalidSyntax();
    return stmt;
  }

  // a condition of if / elif / while, with CPython's hint for `=` written for `==`
  ExprPtr ParseCondition() {
    ExprPtr test = ParseTest();
    if (IsOp("=")) {
      throw SyntaxError("invalid syntax. Maybe you meant '==' or ':=' instead of '='?", Line());
    }
    return test;
  }

  StmtPtr ParseIf() {
    int line = Next().line;
    auto stmt = std::make_unique<IfStmt>(line);
    ExprPtr test = ParseCondition();
    ExpectColon();
    Block body = ParseBlock("'if' statement on line " + std::to_string(line));
    stmt->branches.emplace_back(std::move(test), std::move(body));
    while (IsKeyword("elif")) {
      int elif_line = Next().line;
      ExprPtr elif_test = ParseCondition();
      ExpectColon();
      Block elif_body = ParseBlock("'elif' statement on line " + std::to_string(elif_line));
      stmt->branches.emplace_back(std::move(elif_test), std::move(elif_body));
    }
    stmt->orelse = ParseElse();
    return stmt;
  }

  Block ParseElse() {
    if (!IsKeyword("else")) return {};
    int line = Next().line;
    ExpectColon();
    return ParseBlock("'else' statement on line " + std::to_string(line));
  }

  StmtPtr ParseWhile() {
    int line = Next().line;
    auto stmt = std::make_unique<WhileStmt>(line);
    stmt->test = ParseCondition();
    ExpectColon();
    stmt->body = ParseLoopBody("'while' statement on line " + std::to_string(line));
    stmt->orelse = ParseElse();
    return stmt;
  }

  Block ParseLoopBody(const std::string& what) {
    ++loop_depth_;
    Block body = ParseBlock(what);
    --loop_depth_;
    return body;
  }

  StmtPtr ParseFor() {
    int line = Next().line;
    auto stmt = std::make_unique<ForStmt>(line);
    stmt->target = ParseTargetList();
    if (!AcceptKeyword("in")) throw InvalidSyntax();
    stmt->iter = ParseStarExpressions();
    FoldIterable(*stmt->iter);
    ExpectColon();
    stmt->body = ParseLoopBody("'for' statement on line " + std::to_string(line));
    stmt->orelse = ParseElse();
    return stmt;
  }

  // for-loop and comprehension targets: `x`, `i, x`, `(a, b), c`; stops before `in`
  ExprPtr ParseTargetList() {
    int line = Line();
    auto one = [&]() -> ExprPtr {
      if (AcceptOp("*")) return std::make_unique<StarredExpr>(line, ParseBitOr());
      return ParseBitOr();
    };
    ExprPtr first = one();
    if (!IsOp(",")) {
      CheckTarget(*first, "assign to");
      return first;
    }
    auto tuple = std::make_unique<SequenceExpr>(ExprKind::kTuple, line);
    tuple->elements.push_back(std::move(first));
    while (AcceptOp(",")) {
      if (IsKeyword("in") || IsOp("=")) break;
      tuple->elements.push_back(one());
    }
    CheckTarget(*tuple, "assign to");
    return tuple;
  }

  StmtPtr ParseTry() {
    int line = Next().line;
    auto stmt = std::make_unique<TryStmt>(line);
    ExpectColon();
    stmt->body = ParseBlock("'try' statement on line " + std::to_string(line));
    while (IsKeyword("except")) {
      ExceptHandler handler;
      handler.line = Next().line;
      if (IsOp("*")) throw SyntaxError("'except*' is not supported", handler.line);
      if (!stmt->handlers.empty() && !stmt->handlers.back().type) {
        throw SyntaxError("default 'except:' must be last", stmt->handlers.back().line);
      }
      if (!IsOp(":")) {
        handler.type = ParseTest();
        if (AcceptKeyword("as")) handler.name = ExpectName();
      }
      ExpectColon();
      handler.body = ParseBlock("'except' statement on line " + std::to_string(handler.line));
      stmt->handlers.push_back(std::move(handler));
    }
    if (!stmt->handlers.empty()) stmt->orelse = ParseElse();
    if (IsKeyword("finally")) {
      int finally_line = Next().line;
      ExpectColon();
      stmt->finalbody = ParseBlock("'finally' statement on line " + std::to_string(finally_line));
    }
    if (stmt->handlers.empty() && stmt->finalbody.empty()) {
      throw SyntaxError("expected 'except' or 'finally' block", Line());
    }
    return stmt;
  }

  StmtPtr ParseDef() {
    int line = Next().line;
    auto stmt = std::make_unique<FunctionDefStmt>(line);
    auto info = std::make_unique<FunctionInfo>();
    info->line = line;
    info->name = ExpectName();
    ExpectOp("(");
    ParseParameters(*info, ")", true);
    ExpectOp(")");
    if (AcceptOp("->")) ParseTest();  // the return annotation is never evaluated
    ExpectColon();
    int saved_loops = loop_depth_;
    loop_depth_ = 0;
    ++function_depth_;
    info->body = ParseBlock("function definition on line " + std::to_string(line));
    --function_depth_;
    loop_depth_ = saved_loops;
    info->doc = Docstring(info->body);
    AnalyzeScope(*info);
    stmt->function = std::move(info);
    return stmt;
  }

  static std::string Docstring(const Block& body) {
    if (body.empty() || body[0]->kind != StmtKind::kExpr) return "";
    const Expr& e = *static_cast<const ExprStmt&>(*body[0]).expr;
    if (e.kind != ExprKind::kConstant) return "";
    const Value& v = static_cast<const ConstantExpr&>(e).value;
    return v.is_str() ? v.AsStr() : "";
  }

  void AnalyzeScope(FunctionInfo& info) {
    BindingCollector collector(info.scope);
    collector.Block(info.body);
    std::vector<std::string> params;
    for (const ParamDecl& p : info.params) params.push_back(p.name);
    if (!info.var_positional.empty()) params.push_back(info.var_positional);
    if (!info.var_keyword.empty()) params.push_back(info.var_keyword);
    for (const std::string& p : params) {
      for (const auto* declared : {&info.scope.globals, &info.scope.nonlocals}) {
        if (declared->count(p)) {
          throw SyntaxError("name '" + p + "' is parameter and " +
                                (declared == &info.scope.globals ? "global" : "nonlocal"),
                            DeclarationLine(info.body, p));
        }
      }
      info.scope.locals.insert(p);
    }
    for (const std::string& n : info.scope.globals) info.scope.locals.erase(n);
    for (const std::string& n : info.scope.nonlocals) info.scope.locals.erase(n);
  }

  // the line of the global or nonlocal statement naming `name` (at the top of the body)
  static int DeclarationLine(const Block& body, const std::string& name) {
    for (const StmtPtr& s : body) {
      if (s->kind != StmtKind::kGlobal && s->kind != StmtKind::kNonlocal) continue;
      const auto& names = static_cast<const NamesStmt&>(*s).names;
      if (std::find(names.begin(), names.end(), name) != names.end()) return s->line;
    }
    return body.empty() ? 0 : body[0]->line;
  }

  // def f(a, b: int = 1, *args, c, **kw) / lambda a, b=1: ...
  void ParseParameters(FunctionInfo& info, std::string_view end, bool annotations) {
    std::unordered_set<std::string> seen;
    bool keyword_only = false;
    bool seen_default = false;
    bool bare_star = false;
    auto add_name = [&](const std::string& name) {
      if (!seen.insert(name).second) {
        throw SyntaxError("duplicate argument '" + name + "' in function definition", Line());
      }
    };
    auto annotation = [&] {
      if (annotations && AcceptOp(":")) ParseTest();
    };
    while (!IsOp(end)) {
      if (!info.var_keyword.empty()) {
        throw SyntaxError("arguments cannot follow var-keyword argument", Line());
      }
      if (AcceptOp("**")) {
        info.var_keyword = ExpectName();
        add_name(info.var_keyword);
        annotation();
      } else if (AcceptOp("*")) {
        if (keyword_only) throw SyntaxError("* argument may appear only once", Line());
        keyword_only = true;
        if (IsOp(",") || IsOp(end)) {
          bare_star = true;
        } else {
          info.var_positional = ExpectName();
          add_name(info.var_positional);
          annotation();
        }
      } else if (AcceptOp("/")) {
        if (keyword_only || info.params.empty() || info.positional_only > 0) throw InvalidSyntax();
        info.positional_only = info.params.size();
      } else {
        ParamDecl p;
        p.name = ExpectName();
        add_name(p.name);
        annotation();
        p.keyword_only = keyword_only;
        if (AcceptOp("=")) {
          p.default_value = ParseTest();
          seen_default = seen_default || !keyword_only;
        } else if (seen_default && !keyword_only) {
          throw SyntaxError("non-default argument follows default argument", Line());
        }
        bare_star = false;
        info.params.push_back(std::move(p));
      }
      if (!AcceptOp(",")) break;
    }
    if (bare_star) throw SyntaxError("named arguments must follow bare *", Line());
  }

  // a suite after ':': an indented block, or simple statements on the same line
  Block ParseBlock(const std::string& after) {
    Block body;
    if (Peek().kind != TokenKind::kNewline) {
      ParseSimpleStatements(body);
      return body;
    }
    Next();
    if (Peek().kind != TokenKind::kIndent) {
      throw ScriptError("IndentationError", "expected an indented block after " + after, Line());
    }
    Next();
    while (Peek().kind != TokenKind::kDedent && Peek().kind != TokenKind::kEnd) {
      ParseStatement(body);
    }
    Next();
    return body;
  }

  // ---- expressions

  // a, b, *c (a tuple without parentheses) or a single expression
  ExprPtr ParseStarExpressions() {
    int line = Line();
    ExprPtr first = ParseStarOrTest();
    if (!IsOp(",")) return first;
    auto tuple = std::make_unique<SequenceExpr>(ExprKind::kTuple, line);
    int depth = first->depth;
    tuple->elements.push_back(std::move(first));
    while (AcceptOp(",")) {
      if (!StartsExpression()) break;
      tuple->elements.push_back(ParseStarOrTest());
      depth = std::max(depth, tuple->elements.back()->depth);
    }
    Deepen(*tuple, depth);
    return tuple;
  }

  ExprPtr ParseStarOrTest() {
    if (IsOp("*")) {
      int line = Next().line;
      auto starred = std::make_unique<StarredExpr>(line, ParseBitOr());
      Deepen(*starred, starred->value->depth);
      return starred;
    }
    return ParseTest();
  }

  ExprPtr ParseTest() {
    DepthGuard guard(*this);
    if (IsKeyword("lambda")) return ParseLambda();
    ExprPtr body = ParseOr();
    if (IsOp(":=")) throw SyntaxError("assignment expressions (:=) are not supported", Line());
    if (!IsKeyword("if")) return body;
    int line = body->line;
    Next();
    ExprPtr test = ParseOr();
    if (!AcceptKeyword("else")) throw SyntaxError("expected 'else' after 'if' expression", Line());
    ExprPtr orelse = ParseTest();
    int depth = std::max({body->depth, test->depth, orelse->depth});
    auto e =
        std::make_unique<IfElseExpr>(line, std::move(test), std::move(body), std::move(orelse));
    Deepen(*e, depth);
    return e;
  }

  ExprPtr ParseLambda() {
    int line = Next().line;
    auto lambda = std::make_unique<LambdaExpr>(line);
    auto info = std::make_unique<FunctionInfo>();
    info->name = "<lambda>";
    info->line = line;
    ParseParameters(*info, ":", false);
    ExpectColon();
    auto ret = std::make_unique<ReturnStmt>(Line());
    ++function_depth_;
    ret->value = ParseTest();
    --function_depth_;
    info->body.push_back(std::move(ret));
    AnalyzeScope(*info);
    lambda->function = std::move(info);
    return lambda;
  }

  ExprPtr ParseBoolOp(bool is_and) {
    ExprPtr first = is_and ? ParseNot() : ParseBoolOp(true);
    const char* word = is_and ? "and" : "or";
    if (!IsKeyword(word)) return first;
    auto e = std::make_unique<BoolOpExpr>(first->line, is_and);
    int depth = first->depth;
    e->values.push_back(std::move(first));
    while (AcceptKeyword(word)) {
      e->values.push_back(is_and ? ParseNot() : ParseBoolOp(true));
      depth = std::max(depth, e->values.back()->depth);
    }
    Deepen(*e, depth);
    return e;
  }

  ExprPtr ParseOr() { return ParseBoolOp(false); }

  ExprPtr ParseNot() {
    if (!IsKeyword("not")) return ParseComparison();
    DepthGuard guard(*this);
    int line = Next().line;
    auto e = std::make_unique<UnaryExpr>(line, UnaryOp::kNot, ParseNot());
    Deepen(*e, e->operand->depth);
    return e;
  }

  std::optional<CompareOp> ComparisonOp() {
    static const std::pair<const char*, CompareOp> kOps[] = {
        {"<", CompareOp::kLt},  {"<=", CompareOp::kLe}, {">", CompareOp::kGt},
        {">=", CompareOp::kGe}, {"==", CompareOp::kEq}, {"!=", CompareOp::kNe}};
    for (const auto& [text, op] : kOps) {
      if (AcceptOp(text)) return op;
    }
    if (AcceptKeyword("in")) return CompareOp::kIn;
    if (IsKeyword("not") && IsKeyword("in", 1)) {
      Next();
      Next();
      return CompareOp::kNotIn;
    }
    if (AcceptKeyword("is")) return AcceptKeyword("not") ? CompareOp::kIsNot : CompareOp::kIs;
    return std::nullopt;
  }

  ExprPtr ParseComparison() {
    ExprPtr first = ParseBitOr();
    std::optional<CompareOp> op = ComparisonOp();
    if (!op) return first;
    auto e = std::make_unique<CompareExpr>(first->line, std::move(first));
    int depth = e->first->depth;
    while (op) {
      e->rest.emplace_back(*op, ParseBitOr());
      depth = std::max(depth, e->rest.back().second->depth);
      op = ComparisonOp();
    }
    Deepen(*e, depth);
    return e;
  }

  // left-associative binary levels, from loosest (|) to tightest (* / // %)
  ExprPtr ParseBinaryLevel(int level) {
    static const std::vector<std::vector<std::pair<const char*, BinaryOp>>> kLevels = {
        {{"|", BinaryOp::kBitOr}},
        {{"^", BinaryOp::kBitXor}},
        {{"&", BinaryOp::kBitAnd}},
        {{"<<", BinaryOp::kLShift}, {">>", BinaryOp::kRShift}},
        {{"+", BinaryOp::kAdd}, {"-", BinaryOp::kSub}},
        {{"*", BinaryOp::kMul},
         {"/", BinaryOp::kDiv},
         {"//", BinaryOp::kFloorDiv},
         {"%", BinaryOp::kMod}}};
    auto operand = [&] {
      return level + 1 < static_cast<int>(kLevels.size()) ? ParseBinaryLevel(level + 1)
                                                          : ParseFactor();
    };
    ExprPtr left = operand();
    while (true) {
      if (IsOp("@")) {
        throw SyntaxError("the matrix multiplication operator '@' is not supported", Line());
      }
      const std::pair<const char*, BinaryOp>* match = nullptr;
      for (const auto& entry : kLevels[level]) {
        if (IsOp(entry.first)) match = &entry;
      }
      if (!match) return left;
      int line = left->line;
      Next();
      ExprPtr right = operand();
      int depth = std::max(left->depth, right->depth);
      auto e = std::make_unique<BinaryExpr>(line, match->second, std::move(left), std::move(right));
      Deepen(*e, depth);
      left = std::move(e);
    }
  }

  ExprPtr ParseBitOr() { return ParseBinaryLevel(0); }

  ExprPtr ParseFactor() {
    UnaryOp op;
    if (IsOp("-")) {
      op = UnaryOp::kNeg;
    } else if (IsOp("+")) {
      op = UnaryOp::kPos;
    } else if (IsOp("~")) {
      op = UnaryOp::kInvert;
    } else {
      return ParsePower();
    }
    DepthGuard guard(*this);
    int line = Next().line;
    auto e = std::make_unique<UnaryExpr>(line, op, ParseFactor());
    Deepen(*e, e->operand->depth);
    return e;
  }

  ExprPtr ParsePower() {
    if (IsKeyword("await")) throw SandboxError("'await' is not allowed", Line());
    ExprPtr base = ParsePrimary();
    if (!IsOp("**")) return base;
    DepthGuard guard(*this);
    int line = base->line;
    Next();
    ExprPtr exponent = ParseFactor();
    int depth = std::max(base->depth, exponent->depth);
    auto e =
        std::make_unique<BinaryExpr>(line, BinaryOp::kPow, std::move(base), std::move(exponent));
    Deepen(*e, depth);
    return e;
  }

  ExprPtr ParsePrimary() {
    ExprPtr e = ParseAtom();
    while (true) {
      if (IsOp(".")) {
        Next();
        const Token& t = Peek();
        if (t.kind != TokenKind::kName) throw InvalidSyntax();
        if (t.text[0] == '_' && t.text != kNameAttribute) throw AttributeRefused(t.text, t.line);
        if (Keywords().count(t.text)) throw InvalidSyntax();
        int depth = e->depth;
        e = std::make_unique<AttributeExpr>(e->line, std::move(e), Next().text);
        Deepen(*e, depth);
      } else if (IsOp("(")) {
        Next();
        e = ParseCall(std::move(e));
      } else if (IsOp("[")) {
        Next();
        e = ParseSubscript(std::move(e));
      } else {
        return e;
      }
    }
  }

  ExprPtr ParseCall(ExprPtr func) {
    auto call = std::make_unique<CallExpr>(func->line, std::move(func));
    int depth = call->func->depth;
    std::unordered_set<std::string> keywords;
    bool seen_keyword = false;
    bool seen_double_star = false;
    while (!IsOp(")")) {
      Argument arg;
      int line = Line();
      if (AcceptOp("**")) {
        arg.kind = Argument::Kind::kDoubleStar;
        arg.value = ParseTest();
        seen_double_star = true;
      } else if (AcceptOp("*")) {
        if (seen_double_star) {
          throw SyntaxError("iterable argument unpacking follows keyword argument unpacking", line);
        }
        arg.kind = Argument::Kind::kStar;
        arg.value = ParseTest();
      } else if (Peek().kind == TokenKind::kName && IsOp("=", 1)) {
        arg.kind = Argument::Kind::kKeyword;
        arg.name = ExpectName();
        if (!keywords.insert(arg.name).second) {
          throw SyntaxError("keyword argument repeated: " + arg.name, line);
        }
        Next();
        arg.value = ParseTest();
        seen_keyword = true;
      } else {
        arg.kind = Argument::Kind::kPositional;
        arg.value = ParseTest();
        if (IsOp("=")) {
          throw SyntaxError("expression cannot contain assignment, perhaps you meant \"==\"?",
                            line);
        }
        if (IsKeyword("for")) {
          // f(x for x in y): a generator expression, the only argument
          arg.value =
              ParseComprehension(std::move(arg.value), nullptr, ComprehensionExpr::Type::kList);
          if (!call->args.empty() || !IsOp(")")) {
            throw SyntaxError("Generator expression must be parenthesized", line);
          }
        }
        if (seen_double_star) {
          throw SyntaxError("positional argument follows keyword argument unpacking", line);
        }
        if (seen_keyword) throw SyntaxError("positional argument follows keyword argument", line);
      }
      depth = std::max(depth, arg.value->depth);
      call->args.push_back(std::move(arg));
      if (!AcceptOp(",")) break;
    }
    ExpectClosing(")");
    Deepen(*call, depth);
    return call;
  }

  // the closing bracket of a display or call, with CPython's hint for a missing comma
  void ExpectClosing(std::string_view bracket) {
    if (AcceptOp(bracket)) return;
    if (StartsExpression())
      throw SyntaxError("invalid syntax. Perhaps you forgot a comma?", Line());
    throw InvalidSyntax();
  }

  ExprPtr ParseSubscript(ExprPtr object) {
    int line = object->line;
    ExprPtr index = ParseSliceOrTest();
    if (IsOp(",")) {
      auto tuple = std::make_unique<SequenceExpr>(ExprKind::kTuple, index->line);
      int depth = index->depth;
      tuple->elements.push_back(std::move(index));
      while (AcceptOp(",")) {
        if (IsOp("]")) break;
        tuple->elements.push_back(ParseSliceOrTest());
        depth = std::max(depth, tuple->elements.back()->depth);
      }
      Deepen(*tuple, depth);
      index = std::move(tuple);
    }
    ExpectClosing("]");
    int depth = std::max(object->depth, index->depth);
    auto e = std::make_unique<SubscriptExpr>(line, std::move(object), std::move(index));
    Deepen(*e, depth);
    return e;
  }

  ExprPtr ParseSliceOrTest() {
    int line = Line();
    ExprPtr lower;
    if (!IsOp(":")) {
      lower = ParseTest();
      if (!IsOp(":")) return lower;
    }
    Next();
    auto slice = std::make_unique<SliceExpr>(line);
    slice->lower = std::move(lower);
    auto bound = [&]() -> ExprPtr {
      return IsOp("]") || IsOp(":") || IsOp(",") ? nullptr : ParseTest();
    };
    slice->upper = bound();
    if (AcceptOp(":")) slice->step = bound();
    Deepen(*slice, std::max({DepthOf(slice->lower), DepthOf(slice->upper), DepthOf(slice->step)}));
    return slice;
  }

  ExprPtr ParseAtom() {
    const Token& t = Peek();
    int line = t.line;
    switch (t.kind) {
      case TokenKind::kNumber: {
        Value v = Next().number;
        return std::make_unique<ConstantExpr>(line, std::move(v));
      }
      case TokenKind::kString:
        return ParseStrings();
      case TokenKind::kName: {
        if (t.text == "True" || t.text == "False") {
          Next();
          return std::make_unique<ConstantExpr>(line, Value::Bool(t.text == "True"));
        }
        if (t.text == "None") {
          Next();
          return std::make_unique<ConstantExpr>(line, Value());
        }
        if (t.text == "yield") throw SandboxError("'yield' is not allowed (no generators)", line);
        if (t.text == "await") throw SandboxError("'await' is not allowed", line);
        return std::make_unique<NameExpr>(line, ExpectName());
      }
      case TokenKind::kOp:
        if (t.text == "(") return ParseParenthesized();
        if (t.text == "[") return ParseListDisplay();
        if (t.text == "{") return ParseDictDisplay();
        if (t.text == "...") {
          // Ellipsis, as a placeholder body, reads as None
          Next();
          return std::make_unique<ConstantExpr>(line, Value());
        }
        throw InvalidSyntax();
      default:
        throw InvalidSyntax();
    }
  }

  ExprPtr ParseParenthesized() {
    int line = Next().line;
    if (AcceptOp(")")) return std::make_unique<SequenceExpr>(ExprKind::kTuple, line);
    if (IsKeyword("yield")) throw SandboxError("'yield' is not allowed (no generators)", Line());
    ExprPtr first = ParseStarOrTest();
    if (IsKeyword("for")) {
      ExprPtr comp = ParseComprehension(std::move(first), nullptr, ComprehensionExpr::Type::kList);
      ExpectClosing(")");
      return comp;
    }
    if (AcceptOp(")")) {
      if (first->kind == ExprKind::kStarred) {
        throw SyntaxError("cannot use starred expression here", first->line);
      }
      return first;
    }
    auto tuple = std::make_unique<SequenceExpr>(ExprKind::kTuple, line);
    int depth = first->depth;
    tuple->elements.push_back(std::move(first));
    if (!IsOp(",")) ExpectClosing(")");
    while (AcceptOp(",")) {
      if (IsOp(")")) break;
      tuple->elements.push_back(ParseStarOrTest());
      depth = std::max(depth, tuple->elements.back()->depth);
    }
    ExpectClosing(")");
    Deepen(*tuple, depth);
    return tuple;
  }

  ExprPtr ParseListDisplay() {
    int line = Next().line;
    auto list = std::make_unique<SequenceExpr>(ExprKind::kList, line);
    if (AcceptOp("]")) return list;
    ExprPtr first = ParseStarOrTest();
    if (IsKeyword("for")) {
      ExprPtr comp = ParseComprehension(std::move(first), nullptr, ComprehensionExpr::Type::kList);
      ExpectClosing("]");
      return comp;
    }
    int depth = first->depth;
    list->elements.push_back(std::move(first));
    while (AcceptOp(",")) {
      if (IsOp("]")) break;
      list->elements.push_back(ParseStarOrTest());
      depth = std::max(depth, list->elements.back()->depth);
    }
    ExpectClosing("]");
    Deepen(*list, depth);
    return list;
  }

  // CPython turns a set display of constants that a loop walks into a frozenset constant,
  // built element by element: its order differs from that of the same display elsewhere
  static void FoldIterable(Expr& iter) {
    if (iter.kind != ExprKind::kSet) return;
    auto& set = static_cast<SequenceExpr&>(iter);
    set.folded = std::all_of(set.elements.begin(), set.elements.end(),
                             [](const ExprPtr& e) { return IsFoldedConstant(*e); });
  }

  // {1, 2, *rest} or {x for ...}, after its first element
  ExprPtr ParseSetDisplay(int line, ExprPtr first) {
    if (IsKeyword("for") && first->kind != ExprKind::kStarred) {
      ExprPtr comp = ParseComprehension(std::move(first), nullptr, ComprehensionExpr::Type::kSet);
      ExpectClosing("}");
      return comp;
    }
    auto set = std::make_unique<SequenceExpr>(ExprKind::kSet, line);
    int depth = first->depth;
    set->elements.push_back(std::move(first));
    while (AcceptOp(",")) {
      if (IsOp("}")) break;
      set->elements.push_back(ParseStarOrTest());
      depth = std::max(depth, set->elements.back()->depth);
    }
    ExpectClosing("}");
    Deepen(*set, depth);
    return set;
  }

  ExprPtr ParseDictDisplay() {
    int line = Next().line;
    auto dict = std::make_unique<DictExpr>(line);
    int depth = 0;
    while (!IsOp("}")) {
      if (AcceptOp("**")) {
        dict->items.emplace_back(nullptr, ParseBitOr());
      } else {
        if (dict->items.empty() && IsOp("*")) return ParseSetDisplay(line, ParseStarOrTest());
        ExprPtr key = ParseTest();
        if (!IsOp(":")) {
          if (!dict->items.empty())
            throw SyntaxError("':' expected after dictionary key", key->line);
          return ParseSetDisplay(line, std::move(key));
        }
        Next();
        ExprPtr value = ParseTest();
        if (IsKeyword("for") && dict->items.empty()) {
          ExprPtr comp =
              ParseComprehension(std::move(key), std::move(value), ComprehensionExpr::Type::kDict);
          ExpectClosing("}");
          return comp;
        }
        dict->items.emplace_back(std::move(key), std::move(value));
      }
      depth =
          std::max({depth, DepthOf(dict->items.back().first), dict->items.back().second->depth});
      if (!AcceptOp(",")) break;
    }
    ExpectClosing("}");
    Deepen(*dict, depth);
    return dict;
  }

  ExprPtr ParseComprehension(ExprPtr element, ExprPtr value, ComprehensionExpr::Type type) {
    auto comp = std::make_unique<ComprehensionExpr>(element->line, type);
    int depth = std::max(element->depth, DepthOf(value));
    comp->element = std::move(element);
    comp->value = std::move(value);
    while (IsKeyword("for") || IsKeyword("async")) {
      if (IsKeyword("async")) throw SandboxError("'async' is not allowed", Line());
      Next();
      ComprehensionFor clause;
      clause.target = ParseTargetList();
      if (!AcceptKeyword("in")) throw InvalidSyntax();
      clause.iter = ParseOr();
      FoldIterable(*clause.iter);
      depth = std::max({depth, clause.target->depth, clause.iter->depth});
      while (AcceptKeyword("if")) {
        clause.conditions.push_back(ParseOr());
        depth = std::max(depth, clause.conditions.back()->depth);
      }
      BindingCollector(comp->scope).Target(*clause.target);
      comp->fors.push_back(std::move(clause));
    }
    Deepen(*comp, depth);
    return comp;
  }

  // adjacent literals concatenate: "a" 'b' f"{c}"
  ExprPtr ParseStrings() {
    int line = Line();
    std::vector<FStringPart> parts;
    bool any_fstring = false;
    while (Peek().kind == TokenKind::kString) {
      const Token& t = Next();
      if (!t.fstring) {
        FStringPart part;
        part.literal = t.text;
        parts.push_back(std::move(part));
        continue;
      }
      any_fstring = true;
      for (FStringPart& part : ParseFString(t.text, t.raw, t.line, 0))
        parts.push_back(std::move(part));
    }
    if (!any_fstring) {
      std::string text;
      for (const FStringPart& p : parts) text += p.literal;
      return std::make_unique<ConstantExpr>(line, Value::Str(std::move(text)));
    }
    auto e = std::make_unique<FStringExpr>(line);
    int depth = 0;
    for (const FStringPart& p : parts) {
      depth = std::max(depth, DepthOf(p.expr));
      for (const FStringPart& s : p.spec) depth = std::max(depth, DepthOf(s.expr));
    }
    e->parts = std::move(parts);
    Deepen(*e, depth);
    return e;
  }

  // splits an f-string's text into literal parts and {expr!conversion:spec} fields
  // (a format spec is parsed at nesting 1, one inside it at 2, which may hold text only)
  std::vector<FStringPart> ParseFString(std::string_view text, bool raw, int line, int nesting) {
    std::vector<FStringPart> parts;
    std::string literal;
    auto flush = [&] {
      if (literal.empty()) return;
      FStringPart part;
      part.literal = raw ? literal : DecodeEscapes(literal, line);
      parts.push_back(std::move(part));
      literal.clear();
    };
    size_t i = 0;
    while (i < text.size()) {
      char c = text[i];
      if (c == '{' && i + 1 < text.size() && text[i + 1] == '{') {
        literal += '{';
        i += 2;
      } else if (c == '}' && i + 1 < text.size() && text[i + 1] == '}') {
        literal += '}';
        i += 2;
      } else if (c == '}') {
        throw SyntaxError("f-string: single '}' is not allowed", line);
      } else if (c == '{') {
        if (nesting > 1) throw SyntaxError("f-string: expressions nested too deeply", line);
        flush();
        parts.push_back(ParseFStringField(text, i, raw, line, nesting));
      } else {
        literal += c;
        ++i;
      }
    }
    flush();
    return parts;
  }

  // the field starting at text[i] == '{'; leaves i after its '}'
  FStringPart ParseFStringField(std::string_view text, size_t& i, bool raw, int line, int nesting) {
    int field_line = line + static_cast<int>(std::count(text.begin(), text.begin() + i, '\n'));
    size_t start = ++i;
    int brackets = 0;
    char quote = 0;
    for (; i < text.size(); ++i) {
      char c = text[i];
      // 3.11 refuses a backslash anywhere in the expression, in its strings too
      if (c == '\\') {
        throw SyntaxError("f-string expression part cannot include a backslash", field_line);
      }
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '(' || c == '[' || c == '{') {
        ++brackets;
      } else if (c == ')' || c == ']' || (c == '}' && brackets > 0)) {
        --brackets;
      } else if (brackets == 0 && (c == '}' || c == ':' ||
                                   (c == '!' && (i + 1 >= text.size() || text[i + 1] != '=')))) {
        break;
      } else if (c == '#') {
        throw SyntaxError("f-string expression part cannot include '#'", field_line);
      }
    }
    if (i >= text.size()) throw SyntaxError("f-string: expecting '}'", field_line);
    std::string expr_text(text.substr(start, i - start));
    FStringPart part;
    // f"{x=}" writes "x=" then the value's repr
    size_t last = expr_text.find_last_not_of(" \t\r\n");
    if (last != std::string::npos && expr_text[last] == '=' && last > 0 &&
        std::string_view("=!<>").find(expr_text[last - 1]) == std::string_view::npos) {
      part.debug_text = expr_text;
      expr_text.erase(last);
      part.conversion = 'r';
    }
    if (expr_text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw SyntaxError("f-string: empty expression not allowed", field_line);
    }
    part.expr = ParseFieldExpression(expr_text, field_line);
    if (text[i] == '!') {
      if (i + 1 >= text.size() ||
          std::string_view("rsa").find(text[i + 1]) == std::string_view::npos) {
        throw SyntaxError("f-string: invalid conversion character: expected 's', 'r', or 'a'",
                          field_line);
      }
      part.conversion = text[i + 1];
      i += 2;
    }
    if (i < text.size() && text[i] == ':') {
      size_t spec_start = ++i;
      int depth = 0;
      for (; i < text.size(); ++i) {
        if (text[i] == '{') ++depth;
        if (text[i] == '}') {
          if (depth == 0) break;
          --depth;
        }
      }
      if (i >= text.size()) throw SyntaxError("f-string: expecting '}'", field_line);
      part.spec =
          ParseFString(text.substr(spec_start, i - spec_start), raw, field_line, nesting + 1);
      if (!part.debug_text.empty() && part.conversion == 'r') part.conversion = 0;
    }
    if (i >= text.size() || text[i] != '}')
      throw SyntaxError("f-string: expecting '}'", field_line);
    ++i;
    return part;
  }

  // an f-string field's expression, parsed in parentheses so spaces and line breaks are free
  ExprPtr ParseFieldExpression(const std::string& expr_text, int line) {
    std::vector<Token> tokens;
    try {
      tokens = Tokenize("(" + expr_text + ")");
    } catch (ScriptError& e) {
      e.set_line(line + e.line() - 1);
      throw;
    }
    for (Token& t : tokens) t.line += line - 1;
    Parser sub(std::move(tokens), depth_);
    sub.function_depth_ = function_depth_;
    return sub.ParseLoneExpression();
  }

  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_;
  int function_depth_ = 0;
  // `from __future__ import annotations`: annotations are never evaluated
  bool postponed_annotations_ = false;
  int loop_depth_ = 0;
};

}  // namespace

bool IsFoldedConstant(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kConstant:
      return true;
    case ExprKind::kUnary: {
      const auto& u = static_cast<const UnaryExpr&>(e);
      if (u.op == UnaryOp::kNot || u.operand->kind != ExprKind::kConstant) return false;
      return static_cast<const ConstantExpr&>(*u.operand).value.is_number();
    }
    case ExprKind::kTuple: {
      const auto& t = static_cast<const SequenceExpr&>(e);
      return std::all_of(t.elements.begin(), t.elements.end(),
                         [](const ExprPtr& x) { return IsFoldedConstant(*x); });
    }
    default:
      return false;
  }
}

std::shared_ptr<const Program> Parse(std::string_view source, std::string name) {
  auto program = std::make_shared<Program>();
  program->name = std::move(name);
  program->body = Parser(Tokenize(source), 0).ParseFile();
  return program;
}

}  // namespace i2a::script::internal
