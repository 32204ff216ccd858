#include "pbs/core/positioning.h"

#include <algorithm>
#include <limits>

namespace pbs {
namespace {

int Find(PositioningScratch& s, int i) {
  while (s.runs[static_cast<std::size_t>(i)].parent != i) {
    auto& p = s.runs[static_cast<std::size_t>(i)].parent;
    p = s.runs[static_cast<std::size_t>(p)].parent;
    i = p;
  }
  return i;
}

// Joins the runs [begin, end) of one row with the runs [prev_begin, prev_end) of the row above
// where they touch, 8-connected. The root of a set is its first run in scan order.
void JoinRows(PositioningScratch& s, int prev_begin, int prev_end, int begin, int end) {
  int a = prev_begin;
  for (int b = begin; b < end; ++b) {
    const auto& rb = s.runs[static_cast<std::size_t>(b)];
    while (a < prev_end && s.runs[static_cast<std::size_t>(a)].c1 + 1 < rb.c0) ++a;
    for (int k = a; k < prev_end && s.runs[static_cast<std::size_t>(k)].c0 <= rb.c1 + 1; ++k) {
      const int ra = Find(s, k), rr = Find(s, b);
      if (ra != rr) s.runs[static_cast<std::size_t>(std::max(ra, rr))].parent = std::min(ra, rr);
    }
  }
}

}  // namespace

TargetResult FindTarget(const float* values, const float* rules, const sdk::GridSpec& grid,
                        float tolerance, sdk::Vec2 robot, PositioningScratch& s,
                        const float* row_max) {
  const int cols = grid.cols, rows = grid.rows, n = grid.size();
  constexpr float kNone = std::numeric_limits<float>::lowest();

  float max = kNone;
  if (row_max) {
    for (int r = 0; r < rows; ++r) max = std::max(max, row_max[r]);
  } else {
    for (int i = 0; i < n; ++i)
      if (!rules || rules[i] > 0) max = std::max(max, values[i]);
  }
  if (max == kNone) return TargetResult{};
  const float threshold = max - tolerance;

  // The binary map as runs of cells at the maximum, row by row (far cheaper than a flood fill
  // over every cell on the large plateaus the clip to [-1, 1] makes).
  s.runs.clear();
  for (int r = 0; r < rows; ++r) {
    if (row_max && row_max[r] < threshold) continue;
    const float* v = values + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols);
    const float* q =
        rules ? rules + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) : nullptr;
    for (int c = 0; c < cols;) {
      // Skip blocks of 16 cells below the threshold at once (the test vectorises).
      if (c + 16 <= cols) {
        bool any = false;
        for (int k = 0; k < 16; ++k) any |= v[c + k] >= threshold;
        if (!any) {
          c += 16;
          continue;
        }
      }
      if (!(v[c] >= threshold && (!q || q[c] > 0))) {
        ++c;
        continue;
      }
      const int c0 = c;
      while (c < cols && v[c] >= threshold && (!q || q[c] > 0)) ++c;
      s.AddRun(r, c0, c - 1);
    }
  }
  return TargetFromRuns(s, grid, max, robot);
}

TargetResult TargetFromRuns(PositioningScratch& s, const sdk::GridSpec& grid, float max_value,
                            sdk::Vec2 robot) {
  TargetResult result;
  // 8-connected runs of adjacent rows are joined with union-find.
  const int count = static_cast<int>(s.runs.size());
  int prev_begin = 0, prev_end = 0, prev_row = -2;
  for (int begin = 0; begin < count;) {
    const int row = s.runs[static_cast<std::size_t>(begin)].row;
    int end = begin;
    while (end < count && s.runs[static_cast<std::size_t>(end)].row == row) ++end;
    if (prev_row == row - 1) JoinRows(s, prev_begin, prev_end, begin, end);
    prev_begin = begin;
    prev_end = end;
    prev_row = row;
    begin = end;
  }

  // Regions in order of their first run (scan order); sizes and centres of mass.
  s.regions.assign(s.runs.size(), PositioningScratch::Region{});
  int region_count = 0;
  for (int i = 0; i < count; ++i) {
    const auto& run = s.runs[static_cast<std::size_t>(i)];
    auto& g = s.regions[static_cast<std::size_t>(Find(s, i))];
    if (g.cells == 0) ++region_count;
    const long long len = run.c1 - run.c0 + 1;
    g.cells += len;
    g.sum_c += (static_cast<long long>(run.c0) + run.c1) * len / 2;
    g.sum_r += static_cast<long long>(run.row) * len;
  }
  int best_cells = 0;
  double best_dist2 = 0;
  sdk::Vec2 best;
  for (const auto& g : s.regions) {
    if (g.cells == 0) continue;
    const double mc = static_cast<double>(g.sum_c) / static_cast<double>(g.cells);
    const double mr = static_cast<double>(g.sum_r) / static_cast<double>(g.cells);
    const sdk::Vec2 centre = grid.Point(mc + 0.5, mr + 0.5);
    const double d2 = (centre - robot).SquaredNorm();
    if (g.cells > best_cells || (g.cells == best_cells && d2 < best_dist2)) {
      best_cells = static_cast<int>(g.cells);
      best_dist2 = d2;
      best = centre;
    }
  }
  result.found = true;
  result.target = best;
  result.max_value = max_value;
  result.region_cells = best_cells;
  result.regions = region_count;
  return result;
}

}  // namespace pbs
