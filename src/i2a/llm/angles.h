// The instruction reader's numbers and angles: numbers written in words ("one hundred and
// twenty") and angles in degrees, radians or multiples of pi, clockwise unless anticlockwise is
// said. Internal to llm/ (the choice of family in instruction.cc, and the families' readings).
//
//   llm::Tokens t = llm::Tokenize("spin it pi/3 anticlockwise");
//   size_t at = 0;
//   std::optional<llm::Angle> a = llm::FindAngle(t, 0, t.size(), &at);
//   // a->radians, a->written == "-math.pi / 3", at == 2
#pragma once

#include <cstddef>
#include <optional>

#include "i2a/llm/instruction.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm {

// "one hundred and twenty", "forty five", "ninety" at `i`; the tokens it took in `*used`
std::optional<double> NumberInWords(const Tokens& t, size_t i, size_t* used);

// the angle among tokens [from, to): a number or number words with an optional unit, a
// multiple of pi ("pi/3", "2 pi / 3", "0.5 pi"), "a quarter turn"; clockwise unless
// anticlockwise is said. Where the angle starts is stored in `*at`. Throws WriteFailure for an
// angle divided by zero.
std::optional<Angle> FindAngle(const Tokens& t, size_t from, size_t to, size_t* at);

}  // namespace i2a::llm
