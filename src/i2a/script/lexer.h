// Internal to script/: turns program text into tokens, with Python's indentation rules
// (INDENT/DEDENT tokens), implicit line joining inside brackets and string literals decoded.
//
//   std::vector<Token> tokens = Tokenize("if x:\n    y = 1\n");
//   // NAME if, NAME x, OP :, NEWLINE, INDENT, NAME y, OP =, NUMBER 1, NEWLINE, DEDENT, END
//
// Errors are ScriptErrors of type SyntaxError, IndentationError or TabError with the line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "i2a/script/value.h"

namespace i2a::script::internal {

enum class TokenKind { kName, kNumber, kString, kOp, kNewline, kIndent, kDedent, kEnd };

struct Token {
  TokenKind kind;
  // a name, an operator, or a string's decoded text (an f-string's text as written)
  std::string text;
  int line = 0;
  Value number;          // kNumber
  bool fstring = false;  // kString with an f prefix
  bool raw = false;      // kString with an r prefix
};

// most brackets open at once; also a guard against deep nesting
constexpr int kMaxBracketDepth = 200;
// most indentation levels (CPython's limit)
constexpr int kMaxIndentDepth = 100;

std::vector<Token> Tokenize(std::string_view source);

// decodes the backslash escapes of a string literal body; `line` is for errors
std::string DecodeEscapes(std::string_view body, int line);

}  // namespace i2a::script::internal
