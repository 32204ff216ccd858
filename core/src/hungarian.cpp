#include "pbs/core/hungarian.h"

#include <algorithm>
#include <limits>

namespace pbs {

// The classic potentials formulation on an n x n matrix (the rectangular input is padded with
// zero-cost dummy rows or columns, which changes no real assignment's relative cost).
const std::vector<int>& Hungarian::Solve(const std::vector<double>& cost, int rows, int cols) {
  result_.assign(static_cast<std::size_t>(std::max(rows, 0)), -1);
  total_ = 0;
  if (rows <= 0 || cols <= 0) return result_;
  const int n = std::max(rows, cols);
  square_.assign(static_cast<std::size_t>(n * n), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) square_[r * n + c] = cost[r * cols + c];

  constexpr double kInf = std::numeric_limits<double>::infinity();
  u_.assign(n + 1, 0);
  v_.assign(n + 1, 0);
  p_.assign(n + 1, 0);
  way_.assign(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p_[0] = i;
    int j0 = 0;
    minv_.assign(n + 1, kInf);
    used_.assign(n + 1, 0);
    do {
      used_[j0] = 1;
      const int i0 = p_[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used_[j]) continue;
        const double cur = square_[(i0 - 1) * n + (j - 1)] - u_[i0] - v_[j];
        if (cur < minv_[j]) {
          minv_[j] = cur;
          way_[j] = j0;
        }
        if (minv_[j] < delta) {  // strict: the lowest column index wins a tie
          delta = minv_[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used_[j]) {
          u_[p_[j]] += delta;
          v_[j] -= delta;
        } else {
          minv_[j] -= delta;
        }
      }
      j0 = j1;
    } while (p_[j0] != 0);
    do {
      const int j1 = way_[j0];
      p_[j0] = p_[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= n; ++j) {
    const int r = p_[j] - 1, c = j - 1;
    if (r < rows && c < cols) {
      result_[r] = c;
      total_ += cost[r * cols + c];
    }
  }
  return result_;
}

}  // namespace pbs
