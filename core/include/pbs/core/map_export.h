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
#include "pbs/sdk/world.h"

namespace pbs {

/// Eq 8.1: R = 128 + 127 v, G = 0, B = 127 - 127 v for v clipped to [-1, 1] (rounded).
std::array<std::uint8_t, 3> HeatColour(float value);

/// The map as CSV: one line per grid row, row 0 (y = origin_y) first, `cols` comma-separated
/// values each in shortest round-trip form.
std::string MapToCsv(const sdk::GridSpec& grid, const float* values);

/// The map as a PNG coloured by eq 8.1, one pixel per cell, +y at the top (as the field is drawn).
std::string MapToPng(const sdk::GridSpec& grid, const float* values);

/// What is drawn over a map: the world's robots and ball, and the robot's target. Positions in
/// field coordinates (m), as in the sdk::World the map was made from.
struct MapMarkers {
  bool has_self = false;
  sdk::Vec2 self;                    ///< the robot whose map it is: a filled white disc
  std::vector<sdk::Vec2> teammates;  ///< our other robots: white rings
  std::vector<sdk::Vec2> opponents;  ///< filled black discs
  bool has_ball = false;
  sdk::Vec2 ball;  ///< a filled orange disc
  bool has_target = false;
  sdk::Vec2 target;  ///< a green cross
};

/// Marker colours (RGB), as the legend shows them. The heat colours never have green, so none of
/// these is a map value.
inline constexpr std::array<std::uint8_t, 3> kMarkerSelf{255, 255, 255};
inline constexpr std::array<std::uint8_t, 3> kMarkerTeammate{255, 255, 255};
inline constexpr std::array<std::uint8_t, 3> kMarkerOpponent{0, 0, 0};
inline constexpr std::array<std::uint8_t, 3> kMarkerBall{255, 160, 0};
inline constexpr std::array<std::uint8_t, 3> kMarkerTarget{0, 255, 0};
inline constexpr std::array<std::uint8_t, 3> kLegendBackground{32, 32, 32};
/// Robot and ball radii the markers are drawn with (m).
inline constexpr double kMarkerRobotRadiusM = 0.25;
inline constexpr double kMarkerBallRadiusM = 0.11;

/// Pixels per cell side of an annotated PNG: about 3 cm per pixel, 1 to 8 (3 at 0.1 m cells).
int AnnotatedPngCellPixels(const sdk::GridSpec& grid);
/// Height in pixels of the legend strip under the field of an annotated PNG.
int AnnotatedPngLegendPixels();

/// The map as a PNG for people: the field coloured by eq 8.1 at AnnotatedPngCellPixels() per
/// cell (+y at the top), the markers drawn over it, and under it a legend strip: the colour
/// scale from -1 to +1 with its values, and a key naming each marker. Cell (c, r) is the square
/// of pixels x = c*S .. c*S+S-1, y = (rows-1-r)*S .. (rows-1-r)*S+S-1.
std::string MapToAnnotatedPng(const sdk::GridSpec& grid, const float* values,
                              const MapMarkers& markers);

/// The markers of robot `robot_id`'s map in `world`: it, its teammates, the opponents, the ball
/// when known, and `target` when `has_target`.
MapMarkers MarkersFor(const sdk::World& world, int robot_id, bool has_target, sdk::Vec2 target);

/// A plateau warning is given when more than this share of a map's cells is at its maximum.
inline constexpr double kPlateauWarnShare = 0.05;

/// The share (0..1) of the map's cells within `tolerance` of its maximum: the binary map the
/// target is found in (pbs/core/positioning.h). A large share is a flat plateau (weights so
/// high the clip to [-1, 1] saturates), whose centre is a poor target.
double MaxPlateauShare(const sdk::GridSpec& grid, const float* values, float tolerance);

/// "" when `share` is at most kPlateauWarnShare; otherwise one line naming the robot, its
/// state, the share and what to do about it.
std::string PlateauWarning(int robot_id, const std::string& player_state, double share);

/// What the sidecar says about one exported map beyond the grid.
struct MapExportInfo {
  int robot_id = 0;
  std::string player_state;
  std::string map = "final";  ///< "final", or the base map of a --maps-detail contribution
  double weight = 1;          ///< for a contribution: the weight it was multiplied by
  bool has_target = false;
  sdk::Vec2 target;
  /// Drawn on the PNG when set; without, the PNG has the legend but no markers.
  const MapMarkers* markers = nullptr;
  /// Cells within this of the maximum are "at it" (the sidecar's max_plateau_share).
  float target_tolerance = 1e-3f;
};

/// Writes `<dir>/<stem>.csv`, `<stem>.json` (robot, player_state, map, origin_m, cell_m, rows,
/// cols, row_order, column_order, png_top, png_cell_px, png_legend_px, max_plateau_share,
/// target) and `<stem>.png` (MapToAnnotatedPng()), creating `dir` if needed.
/// Throws pbs::Error naming a file it cannot write.
void WriteMapFiles(const std::string& dir, const std::string& stem, const sdk::GridSpec& grid,
                   const float* values, const MapExportInfo& info);

}  // namespace pbs
