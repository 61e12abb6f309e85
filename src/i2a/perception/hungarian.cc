#include "i2a/perception/hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "i2a/core/error.h"

namespace i2a::perception {
namespace {

// Kuhn-Munkres with potentials on a square cost matrix (1-based arrays), O(n^3); returns the
// column assigned to each row
std::vector<int> MinCostAssignment(const std::vector<std::vector<double>>& cost) {
  int n = static_cast<int>(cost.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      int i0 = p[j0], j1 = 0;
      double delta = inf;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= n; ++j) {
    if (p[j] > 0) col_of_row[p[j] - 1] = j - 1;
  }
  return col_of_row;
}

}  // namespace

std::pair<std::vector<int>, std::vector<int>> MatchMaxScore(
    const std::vector<std::vector<double>>& score) {
  size_t rows = score.size(), cols = rows ? score[0].size() : 0;
  double top = 0;
  for (const auto& row : score) {
    if (row.size() != cols) throw InputError("similarity matrix rows differ in length");
    for (double s : row) {
      if (!std::isfinite(s)) throw InputError("similarity matrix holds a non-finite value");
      top = std::max(top, s);
    }
  }
  if (rows == 0 || cols == 0) return {};
  // pad to a square of zero-score cells, then minimise (top - score)
  size_t n = std::max(rows, cols);
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, top));
  for (size_t i = 0; i < rows; ++i) {
    for (size_t j = 0; j < cols; ++j) cost[i][j] = top - score[i][j];
  }
  std::vector<int> assigned = MinCostAssignment(cost);
  std::vector<int> r, c;
  for (size_t i = 0; i < rows; ++i) {
    if (assigned[i] >= 0 && assigned[i] < static_cast<int>(cols)) {
      r.push_back(static_cast<int>(i));
      c.push_back(assigned[i]);
    }
  }
  return {r, c};
}

}  // namespace i2a::perception
