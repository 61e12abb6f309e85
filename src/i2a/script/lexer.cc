#include "i2a/script/lexer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "i2a/script/utf8.h"

namespace i2a::script::internal {
namespace {

// longest first, so that "**=" wins over "**" and "*"
constexpr const char* kOperators[] = {
    "**=", "//=", ">>=", "<<=", "...", "->", "**", "//", "==", "!=", "<=", ">=",
    "<<",  ">>",  "+=",  "-=",  "*=",  "/=", "%=", "&=", "|=", "^=", "@=", ":=",
    "+",   "-",   "*",   "/",   "%",   "@",  "&",  "|",  "^",  "~",  "<",  ">",
    "(",   ")",   "[",   "]",   "{",   "}",  ",",  ":",  ".",  ";",  "=",  "!"};

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

ScriptError SyntaxError(const std::string& message, int line) {
  return ScriptError("SyntaxError", message, line);
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

class Lexer {
 public:
  explicit Lexer(std::string_view source) : src_(source) {}

  std::vector<Token> Run() {
    if (src_.find('\0') != std::string_view::npos) {
      throw SyntaxError("source code cannot contain null bytes", 1);
    }
    if (!utf8::IsValid(src_)) throw SyntaxError("invalid UTF-8 in source", LineOfInvalidUtf8());
    while (true) {
      if (at_line_start_ && brackets_.empty()) Indentation();
      at_line_start_ = false;
      SkipSpaces();
      if (pos_ >= src_.size()) break;
      char c = src_[pos_];
      if (c == '#') {
        while (pos_ < src_.size() && src_[pos_] != '\n' && src_[pos_] != '\r') ++pos_;
      } else if (c == '\\') {
        LineContinuation();
      } else if (c == '\n' || c == '\r') {
        Newline();
      } else if (IsNameStart(c)) {
        NameOrString();
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && pos_ + 1 < src_.size() &&
                  std::isdigit(static_cast<unsigned char>(src_[pos_ + 1])))) {
        Number();
      } else if (c == '\'' || c == '"') {
        String(false, false);
      } else {
        Operator();
      }
    }
    Finish();
    return std::move(tokens_);
  }

 private:
  int LineOfInvalidUtf8() const {
    int line = 1;
    size_t start = 0;
    for (size_t i = 0; i <= src_.size(); ++i) {
      if (i == src_.size() || src_[i] == '\n') {
        if (!utf8::IsValid(src_.substr(start, i - start))) return line;
        ++line;
        start = i + 1;
      }
    }
    return line;
  }

  void Emit(TokenKind kind, std::string text) {
    Token t;
    t.kind = kind;
    t.text = std::move(text);
    t.line = line_;
    tokens_.push_back(std::move(t));
  }

  bool LineHasContent() const {
    return !tokens_.empty() && tokens_.back().kind != TokenKind::kNewline &&
           tokens_.back().kind != TokenKind::kIndent && tokens_.back().kind != TokenKind::kDedent;
  }

  void SkipSpaces() {
    while (pos_ < src_.size() && (src_[pos_] == ' ' || src_[pos_] == '\t' || src_[pos_] == '\f')) {
      ++pos_;
    }
  }

  // measures the indentation of a new line and emits INDENT / DEDENT; blank lines and
  // comment-only lines do not count
  void Indentation() {
    int col = 0;
    int alt_col = 0;  // with tabs as one column, to detect inconsistent tabs and spaces
    size_t p = pos_;
    for (; p < src_.size(); ++p) {
      char c = src_[p];
      if (c == ' ') {
        ++col;
        ++alt_col;
      } else if (c == '\t') {
        col = (col / 8 + 1) * 8;
        ++alt_col;
      } else if (c == '\f') {
        col = alt_col = 0;
      } else {
        break;
      }
    }
    pos_ = p;
    if (p >= src_.size() || src_[p] == '#' || src_[p] == '\n' || src_[p] == '\r') return;
    if (col > indents_.back()) {
      if (alt_col <= alt_indents_.back()) throw TabError();
      if (static_cast<int>(indents_.size()) >= kMaxIndentDepth) {
        throw ScriptError("IndentationError", "too many levels of indentation", line_);
      }
      indents_.push_back(col);
      alt_indents_.push_back(alt_col);
      Emit(TokenKind::kIndent, "");
      return;
    }
    while (col < indents_.back()) {
      indents_.pop_back();
      alt_indents_.pop_back();
      Emit(TokenKind::kDedent, "");
    }
    if (col != indents_.back()) {
      throw ScriptError("IndentationError", "unindent does not match any outer indentation level",
                        line_);
    }
    if (alt_col != alt_indents_.back()) throw TabError();
  }

  ScriptError TabError() const {
    return ScriptError("TabError", "inconsistent use of tabs and spaces in indentation", line_);
  }

  void LineContinuation() {
    size_t p = pos_ + 1;
    if (p < src_.size() && src_[p] == '\r') ++p;
    if (p < src_.size() && src_[p] == '\n') ++p;
    if (p > pos_ + 1) {
      pos_ = p;
      ++line_;
      return;
    }
    if (p >= src_.size()) throw SyntaxError("unexpected EOF while parsing", line_);
    throw SyntaxError("unexpected character after line continuation character", line_);
  }

  void Newline() {
    if (src_[pos_] == '\r' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    if (brackets_.empty() && LineHasContent()) Emit(TokenKind::kNewline, "");
    ++line_;
    at_line_start_ = true;
  }

  void NameOrString() {
    size_t start = pos_;
    while (pos_ < src_.size() && IsNameChar(src_[pos_])) ++pos_;
    std::string name(src_.substr(start, pos_ - start));
    if (pos_ < src_.size() && (src_[pos_] == '\'' || src_[pos_] == '"') && name.size() <= 2) {
      std::string prefix;
      for (char c : name) prefix += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      bool raw = prefix.find('r') != std::string::npos;
      bool f = prefix.find('f') != std::string::npos;
      bool bytes = prefix.find('b') != std::string::npos;
      static constexpr const char* kPrefixes[] = {"r", "u", "f", "b", "rb", "br", "fr", "rf"};
      for (const char* p : kPrefixes) {
        if (prefix != p) continue;
        if (bytes) throw SyntaxError("bytes literals are not supported", line_);
        String(raw, f);
        return;
      }
    }
    Emit(TokenKind::kName, std::move(name));
  }

  void String(bool raw, bool fstring) {
    int start_line = line_;
    char quote = src_[pos_];
    bool triple = src_.substr(pos_, 3) == std::string(3, quote);
    pos_ += triple ? 3 : 1;
    size_t body_start = pos_;
    while (true) {
      if (pos_ >= src_.size()) {
        if (triple) {
          // the line of the last character, as CPython counts
          int last = src_.ends_with('\n') || src_.ends_with('\r') ? line_ - 1 : line_;
          throw SyntaxError("unterminated triple-quoted string literal (detected at line " +
                                std::to_string(last) + ")",
                            start_line);
        }
        throw SyntaxError(
            "unterminated string literal (detected at line " + std::to_string(line_) + ")",
            start_line);
      }
      char c = src_[pos_];
      if (c == '\\' && pos_ + 1 < src_.size()) {
        char next = src_[pos_ + 1];
        pos_ += 2;
        if (next == '\r' && pos_ < src_.size() && src_[pos_] == '\n') ++pos_;
        if (next == '\n' || next == '\r') ++line_;
        continue;
      }
      if (c == '\n' || c == '\r') {
        if (!triple) {
          throw SyntaxError(
              "unterminated string literal (detected at line " + std::to_string(line_) + ")",
              start_line);
        }
        if (!(c == '\r' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '\n')) ++line_;
        ++pos_;
        continue;
      }
      if (c == quote && (!triple || src_.substr(pos_, 3) == std::string(3, quote))) break;
      ++pos_;
    }
    std::string_view body = src_.substr(body_start, pos_ - body_start);
    pos_ += triple ? 3 : 1;
    Token t;
    t.kind = TokenKind::kString;
    t.line = start_line;
    t.fstring = fstring;
    t.raw = raw;
    // an f-string keeps its text as written: the parser splits out the fields first
    t.text = raw || fstring ? std::string(body) : DecodeEscapes(body, start_line);
    tokens_.push_back(std::move(t));
  }

  void Number() {
    size_t start = pos_;
    bool is_float = false;
    int base = 10;
    if (src_[pos_] == '0' && pos_ + 1 < src_.size() &&
        std::string_view("xXoObB").find(src_[pos_ + 1]) != std::string_view::npos) {
      char p = static_cast<char>(std::tolower(static_cast<unsigned char>(src_[pos_ + 1])));
      base = p == 'x' ? 16 : p == 'o' ? 8 : 2;
      pos_ += 2;
      while (pos_ < src_.size() &&
             (std::isxdigit(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_')) {
        ++pos_;
      }
    } else {
      auto digits = [&] {
        while (pos_ < src_.size() &&
               (std::isdigit(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_')) {
          ++pos_;
        }
      };
      digits();
      if (pos_ < src_.size() && src_[pos_] == '.') {
        is_float = true;
        ++pos_;
        digits();
      }
      if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
        size_t save = pos_;
        ++pos_;
        if (pos_ < src_.size() && (src_[pos_] == '+' || src_[pos_] == '-')) ++pos_;
        if (pos_ < src_.size() && std::isdigit(static_cast<unsigned char>(src_[pos_]))) {
          is_float = true;
          digits();
        } else {
          pos_ = save;
        }
      }
    }
    if (pos_ < src_.size() && (src_[pos_] == 'j' || src_[pos_] == 'J')) {
      throw SyntaxError("complex numbers are not supported", line_);
    }
    std::string text(src_.substr(start, pos_ - start));
    if ((pos_ < src_.size() && IsNameChar(src_[pos_])) || text.back() == '_' ||
        text.find("__") != std::string::npos) {
      throw SyntaxError(std::string("invalid ") +
                            (base == 16  ? "hexadecimal"
                             : base == 8 ? "octal"
                             : base == 2 ? "binary"
                                         : "decimal") +
                            " literal",
                        line_);
    }
    std::string clean;
    for (char c : text) {
      if (c != '_') clean += c;
    }
    Token t;
    t.kind = TokenKind::kNumber;
    t.text = text;
    t.line = line_;
    t.number = is_float ? ParseFloat(clean) : ParseInt(clean, base);
    tokens_.push_back(std::move(t));
  }

  Value ParseFloat(const std::string& text) {
    double d = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), d);
    if (ec == std::errc::result_out_of_range) {
      // from_chars leaves d unset: overflow reads as inf, underflow as 0, like Python
      bool tiny = text.find("e-") != std::string::npos || text.find("E-") != std::string::npos;
      d = tiny ? 0.0 : HUGE_VAL;
    } else if (ec != std::errc() || ptr != text.data() + text.size()) {
      throw SyntaxError("invalid decimal literal", line_);
    }
    return Value::Float(d);
  }

  Value ParseInt(const std::string& text, int base) {
    std::string_view digits =
        base == 10 ? std::string_view(text) : std::string_view(text).substr(2);
    if (digits.empty()) throw SyntaxError("invalid syntax", line_);
    if (base == 10 && digits.size() > 1 && digits[0] == '0' &&
        digits.find_first_not_of('0') != std::string_view::npos) {
      throw SyntaxError(
          "leading zeros in decimal integer literals are not permitted; use an 0o prefix for "
          "octal integers",
          line_);
    }
    int64_t value = 0;
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
    if (ec == std::errc::result_out_of_range) {
      throw SyntaxError("integer literal is too large (ints are 64-bit)", line_);
    }
    if (ec != std::errc() || ptr != digits.data() + digits.size()) {
      const char* kind = base == 16 ? "hexadecimal" : base == 8 ? "octal" : "binary";
      throw SyntaxError(std::string("invalid digit in ") + kind + " literal", line_);
    }
    return Value::Int(value);
  }

  void Operator() {
    for (const char* op : kOperators) {
      std::string_view candidate(op);
      if (src_.substr(pos_, candidate.size()) != candidate) continue;
      pos_ += candidate.size();
      Bracket(candidate);
      Emit(TokenKind::kOp, std::string(candidate));
      return;
    }
    size_t p = pos_;
    uint32_t cp = utf8::Decode(src_, p);
    if (cp >= 0x80) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "U+%04X", cp);
      throw SyntaxError(
          "invalid character '" + std::string(src_.substr(pos_, p - pos_)) + "' (" + buf + ")",
          line_);
    }
    throw SyntaxError("invalid syntax", line_);
  }

  void Bracket(std::string_view op) {
    char c = op[0];
    if (op.size() != 1) return;
    if (c == '(' || c == '[' || c == '{') {
      if (static_cast<int>(brackets_.size()) >= kMaxBracketDepth) {
        throw SyntaxError("too many nested parentheses", line_);
      }
      brackets_.push_back({c, line_});
      return;
    }
    if (c != ')' && c != ']' && c != '}') return;
    if (brackets_.empty()) throw SyntaxError(std::string("unmatched '") + c + "'", line_);
    auto [open, open_line] = brackets_.back();
    char expected = open == '(' ? ')' : open == '[' ? ']' : '}';
    if (c != expected) {
      std::string where = open_line != line_ ? " on line " + std::to_string(open_line) : "";
      throw SyntaxError(std::string("closing parenthesis '") + c +
                            "' does not match opening parenthesis '" + open + "'" + where,
                        line_);
    }
    brackets_.pop_back();
  }

  void Finish() {
    if (!brackets_.empty()) {
      throw SyntaxError(std::string("'") + brackets_.back().first + "' was never closed",
                        brackets_.back().second);
    }
    // errors at the end of the text point at its last line, as CPython's do
    if (!tokens_.empty()) line_ = tokens_.back().line;
    if (LineHasContent()) Emit(TokenKind::kNewline, "");
    while (indents_.size() > 1) {
      indents_.pop_back();
      Emit(TokenKind::kDedent, "");
    }
    Emit(TokenKind::kEnd, "");
  }

  std::string_view src_;
  size_t pos_ = 0;
  int line_ = 1;
  bool at_line_start_ = true;
  std::vector<int> indents_{0};
  std::vector<int> alt_indents_{0};
  std::vector<std::pair<char, int>> brackets_;
  std::vector<Token> tokens_;
};

}  // namespace

std::vector<Token> Tokenize(std::string_view source) { return Lexer(source).Run(); }

std::string DecodeEscapes(std::string_view body, int line) {
  std::string out;
  out.reserve(body.size());
  auto error = [&](const std::string& what) {
    return SyntaxError("(unicode error) 'unicodeescape' codec can't decode bytes: " + what, line);
  };
  for (size_t i = 0; i < body.size(); ++i) {
    char c = body[i];
    if (c != '\\' || i + 1 >= body.size()) {
      out += c;
      continue;
    }
    char e = body[++i];
    switch (e) {
      case '\n':
        break;  // a backslash at the end of a line joins it to the next
      case '\r':
        if (i + 1 < body.size() && body[i + 1] == '\n') ++i;
        break;
      case '\\':
      case '\'':
      case '"':
        out += e;
        break;
      case 'n':
        out += '\n';
        break;
      case 't':
        out += '\t';
        break;
      case 'r':
        out += '\r';
        break;
      case 'a':
        out += '\a';
        break;
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'v':
        out += '\v';
        break;
      case 'x':
      case 'u':
      case 'U': {
        size_t n = e == 'x' ? 2 : e == 'u' ? 4 : 8;
        uint32_t cp = 0;
        for (size_t k = 0; k < n; ++k) {
          int h = i + 1 + k < body.size() ? HexValue(body[i + 1 + k]) : -1;
          if (h < 0) throw error(std::string("truncated \\") + e + std::string(n, 'X') + " escape");
          cp = cp * 16 + static_cast<uint32_t>(h);
        }
        if (cp > 0x10FFFF) throw error("illegal Unicode character");
        i += n;
        utf8::Append(out, cp);
        break;
      }
      case 'N':
        throw error("\\N{...} escapes are not supported");
      default:
        if (e >= '0' && e <= '7') {
          uint32_t cp = static_cast<uint32_t>(e - '0');
          for (int k = 0; k < 2 && i + 1 < body.size() && body[i + 1] >= '0' && body[i + 1] <= '7';
               ++k) {
            cp = cp * 8 + static_cast<uint32_t>(body[++i] - '0');
          }
          utf8::Append(out, cp);
        } else {
          out += '\\';  // unknown escapes stay as written, as in Python
          out += e;
        }
    }
  }
  return out;
}

}  // namespace i2a::script::internal
