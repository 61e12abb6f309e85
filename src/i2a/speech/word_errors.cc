#include "i2a/speech/word_errors.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "i2a/core/edit_distance.h"

namespace i2a::speech {
namespace {

// what a number word contributes: a value below 100, or "hundred"
struct NumberWord {
  enum class Kind { kUnit, kTeen, kTens, kHundred };
  Kind kind;
  int value;
};

std::optional<NumberWord> AsNumberWord(const std::string& w) {
  using K = NumberWord::Kind;
  static const std::map<std::string, NumberWord> kWords = {
      {"zero", {K::kUnit, 0}},      {"one", {K::kUnit, 1}},         {"two", {K::kUnit, 2}},
      {"three", {K::kUnit, 3}},     {"four", {K::kUnit, 4}},        {"five", {K::kUnit, 5}},
      {"six", {K::kUnit, 6}},       {"seven", {K::kUnit, 7}},       {"eight", {K::kUnit, 8}},
      {"nine", {K::kUnit, 9}},      {"ten", {K::kTeen, 10}},        {"eleven", {K::kTeen, 11}},
      {"twelve", {K::kTeen, 12}},   {"thirteen", {K::kTeen, 13}},   {"fourteen", {K::kTeen, 14}},
      {"fifteen", {K::kTeen, 15}},  {"sixteen", {K::kTeen, 16}},    {"seventeen", {K::kTeen, 17}},
      {"eighteen", {K::kTeen, 18}}, {"nineteen", {K::kTeen, 19}},   {"twenty", {K::kTens, 20}},
      {"thirty", {K::kTens, 30}},   {"forty", {K::kTens, 40}},      {"fifty", {K::kTens, 50}},
      {"sixty", {K::kTens, 60}},    {"seventy", {K::kTens, 70}},    {"eighty", {K::kTens, 80}},
      {"ninety", {K::kTens, 90}},   {"hundred", {K::kHundred, 100}}};
  auto it = kWords.find(w);
  if (it == kWords.end()) return std::nullopt;
  return it->second;
}

// Reads runs of number words as one number: "one hundred and twenty" -> "120", "forty five"
// -> "45", "a hundred" -> "100"; a word that cannot continue the run starts another.
class NumberReader {
 public:
  explicit NumberReader(std::vector<std::string>& out) : out_(out) {}

  // takes `word` (followed by `next`, if any) into the number being read and returns true, or
  // returns false for a word that is not part of a number
  bool Take(const std::string& word, const std::string* next) {
    using K = NumberWord::Kind;
    // "and" joins only "hundred" to what follows it; "a" counts only before "hundred"
    std::optional<NumberWord> after = next ? AsNumberWord(*next) : std::nullopt;
    if (word == "and") return reading_ && last_ == K::kHundred && after && after->value < 100;
    if (word == "a") {
      if (!after || after->kind != K::kHundred) return false;
      Start(1, K::kUnit);
      return true;
    }
    std::optional<NumberWord> n = AsNumberWord(word);
    if (!n) return false;
    bool after_hundred = reading_ && last_ == K::kHundred;
    if (n->kind == K::kHundred && reading_ && last_ == K::kUnit && value_ < 10) {
      value_ *= 100;
    } else if (n->kind == K::kUnit && reading_ && (last_ == K::kTens || after_hundred) &&
               value_ % 10 == 0) {
      value_ += n->value;
    } else if (n->kind != K::kHundred && after_hundred) {
      value_ += n->value;
    } else {
      Start(n->value, n->kind);
    }
    last_ = n->kind;
    return true;
  }

  void Flush() {
    if (reading_) out_.push_back(std::to_string(value_));
    reading_ = false;
  }

 private:
  void Start(int value, NumberWord::Kind kind) {
    Flush();
    reading_ = true;
    value_ = value;
    last_ = kind;
  }

  std::vector<std::string>& out_;
  bool reading_ = false;
  int value_ = 0;
  NumberWord::Kind last_ = NumberWord::Kind::kUnit;
};


// lower-case words and digit runs; other characters separate them
std::vector<std::string> Tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (size_t i = 0; i <= text.size(); ++i) {
    unsigned char c = i < text.size() ? text[i] : ' ';
    bool digit = std::isdigit(c);
    bool letter = std::isalpha(c) || c == '\'';
    if ((letter || digit) && !word.empty() &&
        (std::isdigit(static_cast<unsigned char>(word.back())) != 0) != digit) {
      out.push_back(word);
      word.clear();
    }
    if (letter) {
      if (c != '\'') word += static_cast<char>(std::tolower(c));
    } else if (digit) {
      word += static_cast<char>(c);
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> NormalisedWords(const std::string& text) {
  std::vector<std::string> tokens = Tokens(text);
  std::vector<std::string> out;
  NumberReader numbers(out);
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string* next = i + 1 < tokens.size() ? &tokens[i + 1] : nullptr;
    if (numbers.Take(tokens[i], next)) continue;
    numbers.Flush();
    out.push_back(tokens[i]);
  }
  numbers.Flush();
  return out;
}

WordErrors CountWordErrors(const std::string& reference, const std::string& hypothesis) {
  std::vector<std::string> ref = NormalisedWords(reference);
  std::vector<std::string> hyp = NormalisedWords(hypothesis);
  return {EditDistance(ref, hyp), static_cast<int>(ref.size())};
}

}  // namespace i2a::speech
