// The Hungarian algorithm (Kuhn-Munkres, O(n^3)) for the assignment problems of the tick:
// formation zones to field robots (seed 7.9.1) and opponents to covering robots (7.10.2).
// Rectangular matrices are fine: with more rows than columns some rows stay unassigned, and the
// reverse. Ties are broken deterministically (the result depends only on the matrix).
#pragma once

#include <vector>

namespace pbs {

/// Minimum-cost assignment. `cost` is rows x cols, row-major. Returns, for each row, the column
/// assigned to it or -1 (when rows > cols). Scratch buffers are reused across calls.
class Hungarian {
 public:
  const std::vector<int>& Solve(const std::vector<double>& cost, int rows, int cols);
  /// Total cost of the last solution.
  double total() const { return total_; }

 private:
  std::vector<double> u_, v_, minv_, square_;
  std::vector<int> p_, way_, result_;
  std::vector<char> used_;
  double total_ = 0;
};

}  // namespace pbs
