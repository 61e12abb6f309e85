// Internal to llm/: how the families read an instruction. The choice of family
// (instruction.cc) finds where the instruction's action words stand (Cues); each family's file
// says whether those cues ask for it (FamilySpec::claims) and reads the instruction when they do
// (FamilySpec::read). Also the parts of the readings that instruction.cc applies around them:
// words the instruction defines (07, definitions.cc) and comparisons by made-up adjectives (06,
// novel_adj.cc).
//
//   llm::Tokens t = llm::Tokenize("Rotate the {dragged_obj} 90 degrees.");
//   llm::Cues cues = llm::FindCues(t, /*clicks=*/0);  // cues.rotate == 0, cues.rotates
//   llm::Reading r = llm::internal::RotateFamily().read(cues);
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "i2a/llm/families/families.h"
#include "i2a/llm/instruction.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm {

// where an instruction's action words stand, which decides the family it asks for
struct Cues {
  const Tokens& t;
  int clicks;  // how many points the user clicked
  std::optional<size_t> put = {}, rotate = {}, motion = {}, order = {}, direction = {}, sweep = {},
                        rearrange = {};
  std::optional<std::pair<size_t, Family>> same = {};  // "same texture" or "same profile"
  bool rotates = false;  // a rotate verb with an angle, or with no put verb beside it
  bool twists = false;   // a rotation shown by pairs of images and said by no angle
};

// the cues of `t` (instruction.cc); throws WriteFailure for an angle divided by zero
Cues FindCues(const Tokens& t, int clicks);

namespace internal {

// the attribute family of "same <attribute>" (within two words of "same"), where it is
// (same_attribute.cc)
std::optional<std::pair<size_t, Family>> SameAttribute(const Tokens& t);

// throws WriteFailure unless a sequence shows at least two frames (families.cc)
void CheckFrames(const std::vector<std::string>& frames);

// whether `x` is a word the reader does not know, which an instruction may define or compare
// by ("dax", "kobar") (definitions.cc)
bool IsNewWord(const Token& x);

// a word the reader does not know, given to an image or a description and used later
// ("This is a dax {dragged_obj_1}.", "{base_obj} is called a wug", "we call {x} a zup and {y} a
// wug", "a dax is a square"): the definitions taken out, and each later use of a defined word
// made what it stands for (definitions.cc)
Tokens ApplyDefinitions(const Tokens& t);

// what comparisons by a made-up word show ("{a} is kobar than {b}", "{c} is less kobar than
// {d}", "same for {e} and {f}"): the word, and the pairs of images compared, the one with more
// of the word first (novel_adj.cc)
struct Comparisons {
  std::string word;
  std::vector<std::pair<std::string, std::string>> pairs;
};
// takes the comparisons (wherever they stand in a sentence, with their lead-ins and
// continuations) out of `t` into `*out`, and the word (with a "less" or "more" before it, "less"
// setting `*less`) out of the sentences that use it
Tokens TakeComparisons(const Tokens& t, Comparisons* out, bool* less);
// throws WriteFailure for "{a} is kobar than {b}" said of no two images
void RefuseUnknownComparisons(const Tokens& t);
// makes a put `r` a put of the object the compared word fits (or, with "less", does not)
void ComparedPut(const Comparisons& compared, bool less, Reading& r);

}  // namespace internal
}  // namespace i2a::llm
