// The instruction reader's spelling correction: a misspelt word becomes the one word the reader
// knows (KnownWords) closest to it, when only one is that close; real words (WordNet's verbs,
// adjectives and adverbs) are never corrected. Internal to llm/ (instruction.cc).
//
//   llm::Tokens t = llm::Tokenize("Plcae the hart inot the bowl.");
//   llm::CorrectSpelling(t);
//   llm::Join(t, 0, t.size()) == "place the heart into the bowl."
#pragma once

#include <string>

#include "i2a/llm/tokens.h"

namespace i2a::llm {

// whether spelling correction may change `word`: not when WordNet knows it as a verb, an
// adjective or an adverb (a real word is nobody's misspelling: "about" is no "abort"); a noun
// may still be a shape's misspelling ("hart")
bool MayCorrect(const std::string& word);

// whether a word the reader knows is as close to `word` as a misspelling may be ("pth" to
// "path"), though spelling correction could not settle on one: a typo, not a made-up name
bool NearKnownWord(const std::string& word);

// every word of `tokens` that is not one the reader knows, corrected where it can be
void CorrectSpelling(Tokens& tokens);

}  // namespace i2a::llm
