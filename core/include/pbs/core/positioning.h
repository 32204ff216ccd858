// Position calculation from a heat map (seed 7.9.5): the cells at the map's maximum (within a
// tolerance) form a binary map; its 8-connected regions are found; the target is the centre of
// mass of the largest region, ties going to the region whose centre is nearest the robot.
// Written here (no OpenCV). Not for composing maps: pbs/core/heat_map.h does that.
#pragma once

#include <vector>

#include "pbs/sdk/base_map.h"

namespace pbs {

/// Where a robot should go, and how that was found.
struct TargetResult {
  bool found = false;    ///< false when no cell may be chosen (every cell excluded by a rule)
  sdk::Vec2 target;      ///< centre of mass of the chosen region, world m
  float max_value = 0;   ///< the map's maximum over the cells that may be chosen
  int region_cells = 0;  ///< size of the chosen region
  int regions = 0;       ///< how many regions were at the maximum
  friend bool operator==(const TargetResult&, const TargetResult&) = default;
};

/// Buffers FindTarget() reuses between calls, so a tick allocates nothing once warm.
struct PositioningScratch {
  struct Run {
    int row, c0, c1;  // cells [c0, c1] of `row` are at the maximum
    int parent;       // union-find over runs
  };
  std::vector<Run> runs;
  struct Region {
    long long cells = 0, sum_c = 0, sum_r = 0;
  };
  std::vector<Region> regions;

  /// Appends cells [c0, c1] of `row` to the binary map. Runs must come in scan order (rows
  /// ascending, columns ascending within a row), each a maximal stretch of cells.
  void AddRun(int row, int c0, int c1) {
    const int id = static_cast<int>(runs.size());
    runs.push_back({row, c0, c1, id});
  }
};

/// Finds the target on `values` (grid.size() floats, row-major). A cell may be chosen when
/// `rules` is null or rules[cell] > 0 (the rule product of the engine; 0 excludes). `row_max`, when
/// given, holds each row's maximum over the cells that may be chosen (the engine computes it while
/// composing), so only rows that reach the maximum are searched. Ties between equal regions go to
/// the one nearest `robot`.
TargetResult FindTarget(const float* values, const float* rules, const sdk::GridSpec& grid,
                        float tolerance, sdk::Vec2 robot, PositioningScratch& scratch,
                        const float* row_max = nullptr);

/// The second half of FindTarget(), for a caller that builds the binary map itself: joins the
/// runs in `scratch.runs` (AddRun(), scan order) into 8-connected regions and picks the target
/// as FindTarget() does. `max_value` is the map's maximum, reported as it is.
TargetResult TargetFromRuns(PositioningScratch& scratch, const sdk::GridSpec& grid, float max_value,
                            sdk::Vec2 robot);

}  // namespace pbs
