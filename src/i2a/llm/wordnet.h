// WordNet, the lexical database (Debian's wordnet-base, read through its C API in libwordnet),
// as the instruction reader asks it: a word's base form ("placed" -> "place"), whether it is a
// noun, verb or adjective, and a verb's senses with their hypernyms, so that a verb the reader's
// frames do not list can be placed by what it means. The dictionary is opened once per process;
// every call is safe from any thread (WordNet's C library is not, so calls are serialised) and
// its answers are remembered.
//
//   llm::wordnet::BaseForm("placed", llm::wordnet::Pos::kVerb) == "place"
//   for (const auto& sense : llm::wordnet::VerbSenses("pivot"))   // levels {{"pivot",
//     ...                                                          //  "swivel"}, {"turn"}, ...}
#pragma once

#include <string>
#include <vector>

namespace i2a::llm::wordnet {

enum class Pos { kNoun, kVerb, kAdjective, kAdverb };

// whether the dictionary could be opened (wordnet-base installed)
bool Available();

// the base form of `word` as that part of speech ("grabbing" -> "grab", "boxes" -> "box"), the
// word itself when it is already one WordNet knows, or "" when WordNet knows no such word
std::string BaseForm(const std::string& word, Pos pos);

// a verb's sense: what kind of doing it is (its lexicographer file: "verb.motion" for
// "slide", "verb.consumption" for "eat", "verb.cognition" for "remember"), and the words of its
// synset and then of its hypernyms, nearest first
struct Sense {
  std::string kind;
  std::vector<std::vector<std::string>> levels;
};
// a verb's senses, WordNet's most frequent first (at most `max_senses`), each with its
// hypernyms at most `max_depth` levels up; empty for a word WordNet does not know as a verb
std::vector<Sense> VerbSenses(const std::string& base, int max_senses = 4, int max_depth = 3);

// the kind of doing of a verb's most frequent sense, or "" for a word WordNet does not know as
// a verb
std::string VerbKind(const std::string& base);

// the kind of thing a noun's most frequent sense names (its lexicographer file: "noun.food" for
// "coffee", "noun.artifact" for "umbrella", "noun.time" for "minute"), or "" for a word WordNet
// does not know as a noun
std::string NounKind(const std::string& base);

}  // namespace i2a::llm::wordnet
