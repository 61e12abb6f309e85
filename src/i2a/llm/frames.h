// The reader's action frames: what a person's phrasing means, read by frame (put, rotate,
// rearrange, restore, follow order, follow motion, sweep, twist, same attribute, old
// neighbour) and slot (object, target, angle, scene, constraint, frames, direction), and said
// again as the frame's own sentence, which the family's reading (families/) takes. Internal
// to llm/.
//
// A slot may be a noun phrase, a pronoun ("it", "them", "everything") standing for an object
// named in an earlier clause ("In {scene} there is a red object; put it into the green one."),
// the subject of a passive, desire or modal form ("I'd like the {dragged_obj} placed into the
// {base_obj}", "{dragged_obj} should go in {base_obj}"), or the object of the first verb of a
// pair ("grab X and drop it into Y"); an angle may be a noun phrase ("give X a 30 degree turn").
// A verb the frames do not list is placed by WordNet (PlaceWords): its base form, and its senses
// and their hypernyms, when they lead to one frame.
//
//   llm::Tokens t = llm::Tokenize("I'd like the {dragged_obj} placed into the {base_obj}.");
//   llm::PlaceWords(t);
//   llm::Rephrasing p = llm::Rephrase(t, 0);
//   llm::Join(*p.tokens, 0, p.tokens->size()) == "put the {dragged_obj} into the {base_obj}."
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "i2a/llm/lexicon.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm {

// the words of the frames' lexicon (verbs, particles, attribute and limit words), which the
// reader knows besides those of its families' readings
const std::vector<std::string>& FrameWords();

// words it takes as they are written: a word the reader does not know becomes its base form
// when that is one it knows ("placed" -> "place", "hearts" -> "heart"), and a verb becomes its
// frame's verb when WordNet's senses of it lead to exactly one frame ("stick" -> "put",
// "pivot" -> "rotate"); each keeps what was written
void PlaceWords(Tokens& t);

// throws Refusal for a word of [from, to) that names a thing (WordNet knows it as a
// noun) the reader does not know: no catalogue shape, texture or colour. In an object phrase
// (`phrase`) any such noun; elsewhere only one that is no verb too
void RefuseUnknownThings(const Tokens& t, size_t from, size_t to, bool phrase);

// what the frames made of an instruction
struct Rephrasing {
  std::optional<Tokens> tokens;       // the frame's own sentence, when every slot was filled
  std::string reading;                // the frame and the slots it filled: "put: object ..., ..."
  std::string question;               // what it would need: "which object goes into the bowl?"
  std::vector<std::string> unplaced;  // words it could not place, as written
};

// reads `t` (its words placed, its spelling corrected, cancellations and corrections done) by
// frame; throws Refusal
Rephrasing Rephrase(const Tokens& t, int clicks);

}  // namespace i2a::llm
