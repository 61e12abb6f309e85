// Internal to script/: builds the syntax tree of a program (ast.h) from its text.
//
// The parser accepts the Python subset the interpreter runs and refuses, with a SandboxError
// naming the construct, what the sandbox never runs: classes, decorators, `with`, `yield`,
// `async`/`await` and any attribute whose name starts with '_'. Nesting is bounded (brackets,
// indentation and expression depth), so no input can exhaust the native stack.
//
//   std::shared_ptr<const Program> program = Parse("x = 1\nprint(x)\n", "<program>");
//
// Errors are ScriptErrors (SyntaxError, IndentationError, TabError, SandboxError) with a line.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "i2a/script/ast.h"

namespace i2a::script::internal {

// deepest expression tree (and deepest recursion of the parser) accepted
constexpr int kMaxExprDepth = 200;

std::shared_ptr<const Program> Parse(std::string_view source, std::string name);

}  // namespace i2a::script::internal
