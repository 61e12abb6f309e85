// The instruction reader's vocabulary: the words its readings look for, by what they mark (put
// and rotate verbs, prepositions, restore and cancel words, the words of motions, orders,
// directions, shared attributes and sweeps), and the sets of words it knows, which spelling
// correction corrects towards and the frames leave in place. Internal to llm/ (the reader's
// parts: instruction.cc, frames.cc, spelling.cc, object_phrases.cc, families/).
//
//   llm::Tokens t = llm::Tokenize("Spin the heart 90 degrees.");
//   llm::IsWordOf(t[0], llm::lexicon::kRotateVerbs);  // true
//   llm::KnownWords().count("heart");                 // 1: a catalogue word
#pragma once

#include <set>
#include <string>

#include "i2a/llm/tokens.h"

namespace i2a::llm {
namespace lexicon {

inline constexpr const char* kPutVerbs[] = {
    "put",  "place", "move", "drop",     "set",     "bring", "stack", "insert",   "pick",
    "take", "carry", "lay",  "transfer", "deposit", "load",  "get",   "position", "relocate"};
inline constexpr const char* kRotateVerbs[] = {"rotate", "spin",    "turn",
                                               "twist",  "revolve", "swivel"};
inline constexpr const char* kRearrangeVerbs[] = {"rearrange", "arrange", "reorganize",
                                                  "reorganise", "reposition"};
inline constexpr const char* kRestoreWords[] = {"restore",    "back",    "return",  "original",
                                                "originally", "started", "initial", "reset",
                                                "undo",       "revert"};
inline constexpr const char* kPrepositions[] = {"into", "in",     "inside", "onto", "on",
                                                "to",   "within", "atop",   "over"};
inline constexpr const char* kThenWords[] = {"then",  "next",  "afterwards",
                                             "after", "later", "followed"};
inline constexpr const char* kPointingWords[] = {"this", "that", "these", "those", "here", "there"};
inline constexpr const char* kCancelWords[] = {"cancel", "abort", "stop", "halt", "nevermind"};
// a sequence of frames shows a motion of one object, or an order of moves
inline constexpr const char* kMotionWords[] = {"motion", "movement", "path", "trajectory"};
inline constexpr const char* kOrderWords[] = {"order", "sequence"};
inline constexpr const char* kDirectionWords[] = {"north", "south", "east", "west"};
// what objects share with a base: its texture, or its profile (VIMA's same_shape means the
// outline's family, square or round)
inline constexpr const char* kTextureAttribute[] = {"texture", "colour", "color", "pattern",
                                                    "look"};
inline constexpr const char* kProfileAttribute[] = {"profile", "outline", "silhouette", "shape"};
inline constexpr const char* kAllWords[] = {"all", "every", "each", "any"};
inline constexpr const char* kEverything[] = {"everything", "everyone", "anything"};
// a sweep: its verbs, how a line is to be kept clear ("without exceeding the line"), and how
// many objects it asks for
inline constexpr const char* kSweepVerbs[] = {"sweep", "push", "brush", "shove"};
inline constexpr const char* kSweepLimits[] = {"exceeding", "touching", "crossing", "passing",
                                               "reaching",  "hitting",  "exceed",   "touch",
                                               "cross",     "pass"};
inline constexpr const char* kSweepOne[] = {"any", "one", "a", "an", "single"};

inline constexpr const char* kOtherWords[] = {"the",
                                              "a",
                                              "an",
                                              "object",
                                              "objects",
                                              "one",
                                              "it",
                                              "its",
                                              "and",
                                              "of",
                                              "from",
                                              "by",
                                              "degrees",
                                              "degree",
                                              "deg",
                                              "radians",
                                              "radian",
                                              "rad",
                                              "pi",
                                              "clockwise",
                                              "anticlockwise",
                                              "counterclockwise",
                                              "counter",
                                              "anti",
                                              "finally",
                                              "please",
                                              "now",
                                              "scene",
                                              "setup",
                                              "this",
                                              "use",
                                              "instruction",
                                              "wrong",
                                              "instead",
                                              "meant",
                                              "correction",
                                              "actually",
                                              "sorry",
                                              "task",
                                              "container",
                                              "up",
                                              "over",
                                              "half",
                                              "quarter",
                                              "full",
                                              "times",
                                              "twice",
                                              "where",
                                              "was",
                                              "same",
                                              "place",
                                              "position",
                                              "first",
                                              "second",
                                              "again",
                                              "i",
                                              "you",
                                              "could",
                                              "would",
                                              "kindly",
                                              "carefully",
                                              "mind",
                                              "never",
                                              "forget",
                                              "nothing",
                                              "do",
                                              "dont",
                                              "not",
                                              "is",
                                              "are",
                                              "with",
                                              "shown",
                                              "seen",
                                              "picture",
                                              "image",
                                              "left",
                                              "right",
                                              "zero",
                                              "one",
                                              "two",
                                              "three",
                                              "four",
                                              "five",
                                              "six",
                                              "seven",
                                              "eight",
                                              "nine",
                                              "ten",
                                              "eleven",
                                              "twelve",
                                              "thirteen",
                                              "fourteen",
                                              "fifteen",
                                              "sixteen",
                                              "seventeen",
                                              "eighteen",
                                              "nineteen",
                                              "twenty",
                                              "thirty",
                                              "forty",
                                              "fifty",
                                              "sixty",
                                              "seventy",
                                              "eighty",
                                              "ninety",
                                              "hundred",
                                              "forty",
                                              "turn",
                                              "follow",
                                              "these",
                                              "frames",
                                              "shows",
                                              "stood",
                                              "previously",
                                              "formerly",
                                              "neighbour",
                                              "neighbor",
                                              "defined",
                                              "rotating",
                                              "specific",
                                              "angle",
                                              "examples",
                                              "example",
                                              "without",
                                              "blocks",
                                              "objects",
                                              "line",
                                              "zone"};

}  // namespace lexicon

// whether [from, to) says to put something back (restore, return, original ...)
bool HasRestore(const Tokens& t, size_t from, size_t to);

// the words the reader knows: the catalogue's colours, textures and shapes, and those with every
// word of its readings, its frames and its function words
const std::set<std::string>& CatalogueWords();
const std::set<std::string>& KnownWords();

}  // namespace i2a::llm
