// The one percentile rule of PBS's figures (a match's tick p99, the benchmarks' p50 / p99): the
// nearest rank, the value at index min(n - 1, floor(p * n)) of the values in order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace pbs {

/// The `p` (0..1) percentile of `values`, which it reorders; T{} when there are none.
template <class T>
T Percentile(std::vector<T>& values, double p) {
  if (values.empty()) return T{};
  const double rank = std::floor(p * static_cast<double>(values.size()) + 1e-9);
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(std::max(0.0, rank)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace pbs
