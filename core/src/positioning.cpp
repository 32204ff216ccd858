#include "pbs/core/positioning.h"

#include <algorithm>
#include <limits>

namespace pbs {

TargetResult FindTarget(const float* values, const std::uint8_t* excluded,
                        const sdk::GridSpec& grid, float tolerance, sdk::Vec2 robot,
                        PositioningScratch& s, const float* row_max) {
  TargetResult result;
  const int cols = grid.cols, rows = grid.rows, n = grid.size();
  constexpr float kNone = -std::numeric_limits<float>::infinity();

  float max = kNone;
  if (row_max) {
    for (int r = 0; r < rows; ++r) max = std::max(max, row_max[r]);
  } else {
    for (int i = 0; i < n; ++i)
      if (!excluded || !excluded[i]) max = std::max(max, values[i]);
  }
  if (max == kNone) return result;
  result.max_value = max;
  const float threshold = max - tolerance;

  if (static_cast<int>(s.label.size()) != n) s.label.assign(static_cast<std::size_t>(n), 0);
  s.candidates.clear();
  for (int r = 0; r < rows; ++r) {
    if (row_max && row_max[r] < threshold) continue;
    const int base = r * cols;
    for (int c = 0; c < cols; ++c) {
      const int i = base + c;
      if (values[i] >= threshold && (!excluded || !excluded[i])) {
        s.candidates.push_back(i);
        s.label[static_cast<std::size_t>(i)] = -1;
      }
    }
  }

  // Flood fill over the 8 neighbours; regions are numbered in scan order.
  int best_cells = 0;
  double best_dist2 = 0;
  sdk::Vec2 best;
  int region = 0;
  for (int seed : s.candidates) {
    if (s.label[static_cast<std::size_t>(seed)] != -1) continue;
    ++region;
    s.stack.clear();
    s.stack.push_back(seed);
    s.label[static_cast<std::size_t>(seed)] = region;
    long long cells = 0, sum_c = 0, sum_r = 0;
    while (!s.stack.empty()) {
      const int i = s.stack.back();
      s.stack.pop_back();
      const int r = i / cols, c = i % cols;
      ++cells;
      sum_c += c;
      sum_r += r;
      for (int dr = -1; dr <= 1; ++dr) {
        const int rr = r + dr;
        if (rr < 0 || rr >= rows) continue;
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc;
          if (cc < 0 || cc >= cols) continue;
          int& l = s.label[static_cast<std::size_t>(rr * cols + cc)];
          if (l == -1) {
            l = region;
            s.stack.push_back(rr * cols + cc);
          }
        }
      }
    }
    const double mc = static_cast<double>(sum_c) / static_cast<double>(cells);
    const double mr = static_cast<double>(sum_r) / static_cast<double>(cells);
    const sdk::Vec2 centre{grid.origin_x + (mc + 0.5) * grid.cell_m,
                           grid.origin_y + (mr + 0.5) * grid.cell_m};
    const double d2 = (centre - robot).SquaredNorm();
    if (cells > best_cells || (cells == best_cells && d2 < best_dist2)) {
      best_cells = static_cast<int>(cells);
      best_dist2 = d2;
      best = centre;
    }
  }
  for (int i : s.candidates) s.label[static_cast<std::size_t>(i)] = 0;

  result.found = true;
  result.target = best;
  result.region_cells = best_cells;
  result.regions = region;
  return result;
}

}  // namespace pbs
