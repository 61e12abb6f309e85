// The instruction reader's object phrases: the object a run of tokens names (by a
// {placeholder}, by the user's clicks or by words that hold a catalogue word), and where the
// phrases of a put stand (the object after the verb, its places after the preposition, in
// turn). Internal to llm/ (instruction.cc and the families' readings in families/).
//
//   llm::Tokens t = llm::Tokenize("put the red heart into the bowl then the pan");
//   llm::ObjectReader objects(t, /*clicks=*/0);
//   objects.Read(1, 4, "dragged_obj").text == "the red heart"
//   *llm::PutPreposition(t, 1, t.size()) == 4
//   llm::PlacePhrases(t, 5, t.size()).size() == 2  // "the bowl", "the pan"
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/llm/instruction.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm {

// reads the objects of one instruction, its clicks taken in the order the words point
class ObjectReader {
 public:
  ObjectReader(const Tokens& t, int clicks) : t_(t), clicks_(clicks) {}

  // the object named by tokens [from, to) as `role` ("dragged_obj", "base_obj", ...); throws
  // WriteFailure when they name none, Refusal when they point past the clicks or name a thing
  // outside the catalogue
  ObjectRef Read(size_t from, size_t to, const std::string& role);

  int clicks_used() const { return next_click_; }
  // throws Refusal unless every click was taken
  void CheckEveryClickUsed() const;

 private:
  static std::string RoleName(const std::string& role);
  // the words of [from, to) that describe an object: articles, politeness and verbs dropped;
  // empty unless one of them is a catalogue word
  std::string Description(size_t from, size_t to) const;

  const Tokens& t_;
  int clicks_;
  int next_click_ = 0;
};

struct TokenSpan {
  size_t from, to;
};

// where the object phrase after a put verb ends: the first preposition not followed by the
// scene (02's "the red object in {scene}")
std::optional<size_t> PutPreposition(const Tokens& t, size_t from, size_t to);

// the object phrase ends before "and put it ..." ("pick up the block and put it in the bowl")
size_t PhraseEnd(const Tokens& t, size_t from, size_t to);

// [from, to) without leading words that only join ("then put it into the ..." -> "the ...")
size_t SkipJoiners(const Tokens& t, size_t from, size_t to);

// the phrases after the put preposition up to the sentence's end, split at "then", "finally"
// and the like: "{base_obj_1}", "then in {base_obj_2}", "and finally put it back ..."
std::vector<TokenSpan> PlacePhrases(const Tokens& t, size_t from, size_t to);

}  // namespace i2a::llm
