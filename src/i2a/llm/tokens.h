// The instruction reader's tokens: words (lower case, hyphens split them), numbers,
// {placeholders} and punctuation, with the small helpers every part of the reader shares.
// Internal to llm/ (the reader's parts: instruction.cc, frames.cc, spelling.cc,
// object_phrases.cc and the families' readings in families/).
//
//   llm::Tokens t = llm::Tokenize("Turn the {dragged_obj} 90°.");
//   // t[0].Is("turn"), t[2].kind == Token::Kind::kPlaceholder, t[4].text == "degrees"
//   llm::Join(t, 0, t.size()) == "turn the {dragged_obj} 90 degrees."
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "i2a/llm/writer.h"

namespace i2a::llm {

struct Token {
  enum class Kind { kWord, kNumber, kPlaceholder, kPunct };
  Kind kind;
  std::string text;  // lower-case word, number text, placeholder name, or the punctuation
  double number = 0;
  // the word as the instruction wrote it, when the reader replaced it (a base form, a frame's
  // verb, a spelling correction), for what it says back
  std::string written = {};

  bool Is(const char* word) const { return kind == Kind::kWord && text == word; }
  bool IsPunct(char c) const { return kind == Kind::kPunct && text[0] == c; }
  bool EndsSentence() const { return IsPunct('.') || IsPunct('!') || IsPunct('?') || IsPunct(';'); }
  bool IsPlaceholder() const { return kind == Kind::kPlaceholder; }
  const std::string& Written() const { return written.empty() ? text : written; }
};
using Tokens = std::vector<Token>;

// throws WriteFailure("planner: cannot read instruction: " + why)
[[noreturn]] void CannotRead(const std::string& why);

// a refusal no other reading lifts: an object phrase whose word names nothing in the catalogue
// ("the unicorn"), or more objects pointed at than the user clicked; refused before any action,
// whatever else the reader could make of the instruction
class Refusal : public WriteFailure {
 public:
  using WriteFailure::WriteFailure;
};

// throws Refusal("planner: cannot read instruction: " + why)
[[noreturn]] void Refuse(const std::string& why);

// "°" reads as "degrees"; throws WriteFailure for a '{' without its '}'
Tokens Tokenize(const std::string& text);

template <size_t N>
bool OneOf(const std::string& w, const char* const (&list)[N]) {
  for (const char* x : list) {
    if (w == x) return true;
  }
  return false;
}

template <size_t N>
bool IsWordOf(const Token& t, const char* const (&list)[N]) {
  return t.kind == Token::Kind::kWord && OneOf(t.text, list);
}

// the first token of `list` in [from, to)
template <size_t N>
size_t FindWordAt(const Tokens& t, const char* const (&list)[N], size_t from, size_t to) {
  for (size_t i = from; i < t.size() && i < to; ++i) {
    if (IsWordOf(t[i], list)) return i;
  }
  return std::string::npos;
}

// the first token of `list` in [from, to), if any
template <size_t N>
std::optional<size_t> FindWord(const Tokens& t, const char* const (&list)[N], size_t from = 0,
                               size_t to = std::string::npos) {
  size_t at = FindWordAt(t, list, from, to);
  return at == std::string::npos ? std::nullopt : std::optional<size_t>(at);
}

// the placeholders among tokens [from, to), in order
std::vector<std::string> Placeholders(const Tokens& t, size_t from, size_t to);

// the name of the first placeholder that shows a scene ("scene", "goal_scene"), if any
std::optional<std::string> ScenePlaceholder(const Tokens& t);

// whether `words` stand at t[i], t[i + 1], ...
bool MatchesAt(const Tokens& t, size_t i, const std::vector<std::string>& words);
// the same for a phrase written in place ({"at", "the", "same", "time"}), without building strings
bool MatchesAt(const Tokens& t, size_t i, std::initializer_list<const char*> words);

// where the sentence that holds `from` ends (its '.', '!', '?' or ';', or the end)
size_t SentenceEnd(const Tokens& t, size_t from);

// tokens [from, to) as text, placeholders in braces
std::string Join(const Tokens& t, size_t from, size_t to);

}  // namespace i2a::llm
