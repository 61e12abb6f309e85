// Edit distance between two sequences (strings, or lists of words): the fewest insertions,
// deletions and substitutions that turn one into the other, and with `swaps` a swap of two
// neighbours counted as one edit (the optimal string alignment distance). Used for "did you
// mean" hints, misspelling correction and word error rates, all on short sequences.
//
//   int d = EditDistance(std::string("clip"), std::string("cilp"), /*swaps=*/true);  // 1
#pragma once

#include <algorithm>
#include <vector>

namespace i2a {

template <typename Sequence>
int EditDistance(const Sequence& a, const Sequence& b, bool swaps = false) {
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (swaps && i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace i2a
