#include "i2a/llm/lexicon.h"

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/llm/frames.h"

namespace i2a::llm {

bool HasRestore(const Tokens& t, size_t from, size_t to) {
  return FindWord(t, lexicon::kRestoreWords, from, to).has_value();
}

// the catalogue's words: colours, texture words and shape words
const std::set<std::string>& CatalogueWords() {
  static const std::set<std::string> words = [] {
    std::set<std::string> out;
    auto add = [&out](const std::string& name) {
      for (const Token& t : Tokenize(name)) {
        if (t.kind == Token::Kind::kWord) out.insert(t.text);
      }
    };
    for (const std::string& n : assets::TextureNames()) add(n);
    for (const std::string& n : assets::KindNames()) add(n);
    add("stripes striped dots dotted dark");
    return out;
  }();
  return words;
}

const std::set<std::string>& KnownWords() {
  static const std::set<std::string> words = [] {
    std::set<std::string> out = CatalogueWords();
    auto add = [&out](const auto& list) {
      for (const char* w : list) out.insert(w);
    };
    add(lexicon::kPutVerbs);
    add(lexicon::kRotateVerbs);
    add(lexicon::kRearrangeVerbs);
    add(lexicon::kRestoreWords);
    add(lexicon::kPrepositions);
    add(lexicon::kThenWords);
    add(lexicon::kPointingWords);
    add(lexicon::kCancelWords);
    add(lexicon::kMotionWords);
    add(lexicon::kOrderWords);
    add(lexicon::kDirectionWords);
    add(lexicon::kTextureAttribute);
    add(lexicon::kProfileAttribute);
    add(lexicon::kAllWords);
    add(lexicon::kEverything);
    add(lexicon::kSweepVerbs);
    add(lexicon::kSweepLimits);
    add(lexicon::kSweepOne);
    add(lexicon::kOtherWords);
    for (const std::string& w : FrameWords()) out.insert(w);
    return out;
  }();
  return words;
}

}  // namespace i2a::llm
