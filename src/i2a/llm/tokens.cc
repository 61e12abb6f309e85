#include "i2a/llm/tokens.h"

#include <algorithm>
#include <cctype>

#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

bool IsWordChar(unsigned char c) { return std::isalpha(c) || c == '\''; }

}  // namespace

[[noreturn]] void CannotRead(const std::string& why) {
  throw WriteFailure("planner: cannot read instruction: " + why);
}

[[noreturn]] void Refuse(const std::string& why) {
  throw Refusal("planner: cannot read instruction: " + why);
}

// words (hyphens split them), numbers, {placeholders} and punctuation; "°" reads as "degrees"
Tokens Tokenize(const std::string& text) {
  Tokens out;
  for (size_t i = 0; i < text.size();) {
    unsigned char c = text[i];
    bool starts_word = i == 0 || !IsWordChar(static_cast<unsigned char>(text[i - 1]));
    if ((c == 'w' || c == 'W') && starts_word && text.compare(i + 1, 2, "/o") == 0 &&
        (i + 3 == text.size() || !IsWordChar(static_cast<unsigned char>(text[i + 3])))) {
      out.push_back({Token::Kind::kWord, "without", 0, text.substr(i, 3)});  // "w/o"
      i += 3;
    } else if (c == '{') {
      size_t close = text.find('}', i);
      if (close == std::string::npos) CannotRead("a '{' without its '}'");
      out.push_back({Token::Kind::kPlaceholder, text.substr(i + 1, close - i - 1)});
      i = close + 1;
    } else if (std::isdigit(c) || (c == '.' && i + 1 < text.size() && std::isdigit(text[i + 1]))) {
      size_t end = i;
      while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                   (text[end] == '.' && end + 1 < text.size() &&
                                    std::isdigit(static_cast<unsigned char>(text[end + 1]))))) {
        ++end;
      }
      std::string n = text.substr(i, end - i);
      out.push_back({Token::Kind::kNumber, n, std::stod(n)});
      i = end;
    } else if (IsWordChar(c)) {
      size_t end = i;
      while (end < text.size() && IsWordChar(static_cast<unsigned char>(text[end]))) ++end;
      std::string w = text.substr(i, end - i);
      std::transform(w.begin(), w.end(), w.begin(),
                     [](unsigned char x) { return std::tolower(x); });
      // a possessive is its noun ("the red frame's texture" is no "frames"); a contraction is
      // one word ("it's" -> "its", "let's" -> "lets")
      static const char* const kContracted[] = {"it",  "that", "here", "there", "let", "what",
                                                "who", "he",   "she",  "where", "how"};
      if (w.size() > 2 && w.compare(w.size() - 2, 2, "'s") == 0 &&
          !OneOf(w.substr(0, w.size() - 2), kContracted)) {
        w.resize(w.size() - 2);
      }
      w.erase(std::remove(w.begin(), w.end(), '\''), w.end());
      if (w == "theres") {  // "there's a red object": "there is", as it reads in a scene
        out.push_back({Token::Kind::kWord, "there"});
        out.push_back({Token::Kind::kWord, "is"});
      } else if (!w.empty()) {
        out.push_back({Token::Kind::kWord, w});
      }
      i = end;
    } else if (text.compare(i, 2, "\xc2\xb0") == 0) {  // the degree sign in UTF-8
      out.push_back({Token::Kind::kWord, "degrees"});
      i += 2;
    } else if (text.compare(i, 2, "->") == 0 || text.compare(i, 2, "=>") == 0 ||
               text.compare(i, 3, "\xe2\x86\x92") == 0) {  // an arrow, "{x} -> {y}", says "to"
      size_t size = text[i] == '\xe2' ? 3 : 2;
      out.push_back({Token::Kind::kWord, "to", 0, text.substr(i, size)});
      i += size;
    } else if (text.compare(i, 2, "\xcf\x80") == 0) {  // π in UTF-8
      out.push_back({Token::Kind::kWord, "pi", 0, "\xcf\x80"});
      i += 2;
    } else if (c == '=') {  // "{x} = blicket" says "is"
      out.push_back({Token::Kind::kWord, "is", 0, "="});
      ++i;
    } else if (c == '-' && i + 1 < text.size() && std::isdigit(text[i + 1]) &&
               (out.empty() || out.back().kind != Token::Kind::kNumber)) {
      out.push_back({Token::Kind::kPunct, "-"});
      ++i;
    } else {
      if (std::string(".,;:!?/*()").find(c) != std::string::npos) {
        out.push_back({Token::Kind::kPunct, std::string(1, c)});
      }
      ++i;
    }
  }
  return out;
}

bool MatchesAt(const Tokens& t, size_t i, std::initializer_list<const char*> words) {
  if (i + words.size() > t.size()) return false;
  for (const char* w : words) {
    if (!t[i++].Is(w)) return false;
  }
  return true;
}

bool MatchesAt(const Tokens& t, size_t i, const std::vector<std::string>& words) {
  if (i + words.size() > t.size()) return false;
  for (size_t k = 0; k < words.size(); ++k) {
    if (!t[i + k].Is(words[k].c_str())) return false;
  }
  return true;
}

std::vector<std::string> Placeholders(const Tokens& t, size_t from, size_t to) {
  std::vector<std::string> out;
  for (size_t i = from; i < to && i < t.size(); ++i) {
    if (t[i].kind == Token::Kind::kPlaceholder) out.push_back(t[i].text);
  }
  return out;
}

std::optional<std::string> ScenePlaceholder(const Tokens& t) {
  for (const Token& x : t) {
    if (x.kind == Token::Kind::kPlaceholder && x.text.find("scene") != std::string::npos) {
      return x.text;
    }
  }
  return std::nullopt;
}

size_t SentenceEnd(const Tokens& t, size_t from) {
  while (from < t.size() && !t[from].EndsSentence()) ++from;
  return from;
}

std::string Join(const Tokens& t, size_t from, size_t to) {
  std::string out;
  for (size_t i = from; i < to && i < t.size(); ++i) {
    const Token& x = t[i];
    bool glue = x.kind == Token::Kind::kPunct && x.text != "-";
    if (!out.empty() && !glue) out += ' ';
    out += x.kind == Token::Kind::kPlaceholder ? "{" + x.text + "}" : x.text;
  }
  return out;
}

}  // namespace i2a::llm
