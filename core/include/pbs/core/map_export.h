// Writing heat maps to files for people and tools: a CSV of the values, a JSON sidecar that
// says how to place them on the field, and a PNG coloured by the seed's eq 8.1 (red-blue for
// values in [-1, 1]). Used by `pbs eval --maps DIR`. Not for drawing in the GUI (it colours
// the same way with Qt) nor for logs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pbs/sdk/base_map.h"

namespace pbs {

/// Eq 8.1: R = 128 + 127 v, G = 0, B = 127 - 127 v for v clipped to [-1, 1] (rounded).
std::array<std::uint8_t, 3> HeatColour(float value);

/// The map as CSV: one line per grid row, row 0 (y = origin_y) first, `cols` comma-separated
/// values each in shortest round-trip form.
std::string MapToCsv(const sdk::GridSpec& grid, const float* values);

/// The map as a PNG coloured by eq 8.1, one pixel per cell, +y at the top (as the field is drawn).
std::string MapToPng(const sdk::GridSpec& grid, const float* values);

/// What the sidecar says about one exported map beyond the grid.
struct MapExportInfo {
  int robot_id = 0;
  std::string player_state;
  std::string map = "final";  ///< "final", or the base map of a --maps-detail contribution
  double weight = 1;          ///< for a contribution: the weight it was multiplied by
  bool has_target = false;
  sdk::Vec2 target;
};

/// Writes `<dir>/<stem>.csv`, `<stem>.json` (robot, player_state, map, origin_m, cell_m, rows,
/// cols, row_order, column_order, png_top, target) and `<stem>.png`, creating `dir` if needed.
/// Throws pbs::Error naming a file it cannot write.
void WriteMapFiles(const std::string& dir, const std::string& stem, const sdk::GridSpec& grid,
                   const float* values, const MapExportInfo& info);

}  // namespace pbs
