#include "i2a/llm/spelling.h"

#include <cstdlib>
#include <set>
#include <vector>

#include "i2a/core/edit_distance.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/wordnet.h"

namespace i2a::llm {

bool MayCorrect(const std::string& word) {
  using wordnet::Pos;
  return wordnet::BaseForm(word, Pos::kVerb).empty() &&
         wordnet::BaseForm(word, Pos::kAdjective).empty() &&
         wordnet::BaseForm(word, Pos::kAdverb).empty();
}

namespace {

// whether `b` is `a` with two neighbouring letters swapped
bool IsSwap(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] != b[i]) {
      return a[i] == b[i + 1] && a[i + 1] == b[i] &&
             a.compare(i + 2, std::string::npos, b, i + 2) == 0;
    }
  }
  return false;
}

// a misspelt word becomes the one known word closest to it, when only one is that close: in a
// word of 4 letters two neighbouring letters swapped ("inot") or one left out ("hart"), one
// edit from 5 letters ("plcae"), two from 8; other words stay as written (a one-letter change
// of a short word is too often another word: "make", "take")
std::string Corrected(const std::string& word) {
  const std::set<std::string>& known = KnownWords();
  if (known.count(word) || word.size() < 4 || !MayCorrect(word)) return word;
  // a word one letter off a short cancel word ("step", "salt") is too likely another word
  static const std::set<std::string> kNeverGuessed = {"stop", "halt", "abort", "cancel"};
  int allowed = word.size() >= 8 ? 2 : 1;
  std::vector<std::string> best;
  int best_distance = allowed + 1;
  for (const std::string& k : known) {
    if (kNeverGuessed.count(k)) continue;
    if (std::abs(static_cast<int>(k.size()) - static_cast<int>(word.size())) > allowed) continue;
    if (word.size() == 4 && !IsSwap(word, k) && k.size() != 5) continue;
    int d = EditDistance(word, k, /*swaps=*/true);
    if (d < best_distance) {
      best_distance = d;
      best = {k};
    } else if (d == best_distance) {
      best.push_back(k);
    }
  }
  if (best_distance > allowed || best.empty()) return word;
  if (best.size() == 1) return best[0];
  // a word and its plural tie ("degres": degree, degrees): one noun either way, written as the
  // misspelling ends
  std::string noun = wordnet::BaseForm(best[0], wordnet::Pos::kNoun);
  for (const std::string& k : best) {
    if (noun.empty() || wordnet::BaseForm(k, wordnet::Pos::kNoun) != noun) return word;
  }
  for (const std::string& k : best) {
    if (k.back() == word.back()) return k;
  }
  return best[0];
}

}  // namespace

bool NearKnownWord(const std::string& word) {
  int allowed = word.size() >= 8 ? 2 : 1;
  for (const std::string& k : KnownWords()) {
    if (std::abs(static_cast<int>(k.size()) - static_cast<int>(word.size())) > allowed) continue;
    if (EditDistance(word, k, /*swaps=*/true) <= allowed) return true;
  }
  return false;
}

void CorrectSpelling(Tokens& tokens) {
  for (Token& t : tokens) {
    if (t.kind == Token::Kind::kWord) t.text = Corrected(t.text);
  }
}

}  // namespace i2a::llm
