// Word errors of a transcript against what was said: the word-level edit distance
// (substitutions, deletions and insertions) after both texts are normalised the same way, so
// that spelling the same words differently is no error: lower case, punctuation dropped,
// hyphens as spaces ("L-shaped" = "l shaped"), numbers as digits ("one hundred and twenty" =
// "120"). The word error rate of many transcripts is their summed errors over their summed
// reference words.
//
//   speech::WordErrors e = speech::CountWordErrors("Rotate the heart 120 degrees.",
//                                                  "rotate the hard one hundred twenty degrees");
//   e.errors == 1; e.words == 5; e.rate() == 0.2
#pragma once

#include <string>
#include <vector>

namespace i2a::speech {

struct WordErrors {
  int errors = 0;  // substitutions + deletions + insertions
  int words = 0;   // in the reference
  double rate() const { return words == 0 ? 0 : static_cast<double>(errors) / words; }
  WordErrors& operator+=(const WordErrors& other) {
    errors += other.errors;
    words += other.words;
    return *this;
  }
};

WordErrors CountWordErrors(const std::string& reference, const std::string& hypothesis);

// the words of `text` as they are compared
std::vector<std::string> NormalisedWords(const std::string& text);

}  // namespace i2a::speech
