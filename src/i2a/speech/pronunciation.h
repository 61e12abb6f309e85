// Pronunciations for the words of a grammar, from a CMU pronouncing dictionary (PocketSphinx's
// cmudict-en-us.dict: "word PH O NE S", variants as "word(2) ..."). A word the dictionary lacks
// is pronounced as the dictionary words it is made of ("anticlockwise" = "anti" + "clockwise",
// at most three parts, the fewest that cover it), else spelled letter by letter, so that every
// word of the grammar can be recognised.
//
//   speech::Dictionary d = speech::Dictionary::Load(path);   // Error if it cannot be read
//   std::string text = speech::DictionaryFor(grammar.words, d);  // a small dictionary file
#pragma once

#include <map>
#include <string>
#include <vector>

namespace i2a::speech {

class Dictionary {
 public:
  // reads a dictionary file; throws Error when it cannot be read
  static Dictionary Load(const std::string& path);
  // parses dictionary text (for tests)
  static Dictionary Parse(const std::string& text);

  // the word's pronunciations (phones separated by spaces), empty when it has none
  const std::vector<std::string>& Find(const std::string& word) const;

  // the word's pronunciations: the dictionary's (with the few variants people say that it
  // lacks), else composed of dictionary words, else spelled
  std::vector<std::string> Pronounce(const std::string& word) const;

 private:
  std::map<std::string, std::vector<std::string>> entries_;
};

// the dictionary text for `words`: one line per pronunciation, "word(2)" for the second
std::string DictionaryFor(const std::vector<std::string>& words, const Dictionary& dictionary);

}  // namespace i2a::speech
