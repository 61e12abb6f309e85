// Hungarian matching (the paper's get_objs_match): the assignment of rows to columns with the
// largest total score, for rectangular matrices too (min(rows, cols) pairs).
//
//   auto [rows, cols] = perception::MatchMaxScore(similarity);   // rows[k] <-> cols[k]
#pragma once

#include <utility>
#include <vector>

namespace i2a::perception {

// pairs (rows[k], cols[k]) sorted by row; throws InputError on a ragged or non-finite matrix
std::pair<std::vector<int>, std::vector<int>> MatchMaxScore(
    const std::vector<std::vector<double>>& score);

}  // namespace i2a::perception
