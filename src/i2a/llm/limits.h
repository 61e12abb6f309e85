// What the instruction reader refuses whatever reading it made of the rest: an instruction
// that says not to do what it reads ("don't put ...", "without moving it"), asks for an action
// no family does ("... and then paint it", "once you have painted it"), a place beside an object
// rather than in or on it ("to the left of", "next to", "under"), a repetition ("twice", "keep
// spinning it"), a thing the table has not got ("make me a coffee", "a glorp"), a condition
// ("unless it is red", "when the doorbell rings"), something meanwhile or at once, a choice, an
// exception, a question, a time, or what its pick and place cannot do ("upside down"). A reading
// takes the words it knows and reads past the others, so without this check "Put the
// {dragged_obj} into the {base_obj} and smash it" would be carried out as the put alone.
// Internal to llm/ (instruction.cc).
//
//   llm::Tokens t = llm::Tokenize("Don't put the {dragged_obj} into the {base_obj}.");
//   llm::RefuseWhatItCannotDo(t, reading);  // throws Refusal: "it is told not to put ..."
#pragma once

#include "i2a/llm/instruction.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm {

// throws Refusal when `t` (its words placed, its corrections done) asks for more or other than
// `reading` does
void RefuseWhatItCannotDo(const Tokens& t, const Reading& reading);

}  // namespace i2a::llm
