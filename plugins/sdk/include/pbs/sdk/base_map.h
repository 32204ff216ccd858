// `base_map` plugins: one positioning influence of the heat maps (seed 7.9.2).
//
// A base map is an *influence* (summed with the player state's weight, eq 7.11) or a *rule*
// (multiplied after the sum, eq 7.12). Its scope is the *team* (computed once per tick, shared by
// every robot, such as the opponents circle) or a *robot* (computed per robot, such as the
// distance map). Its footprint is the whole field, or a *stamp* of a declared radius placed at
// one or more centres; the engine precomputes stamps (and static whole-field maps) once per
// parameter change and only places them per tick. Not for composing maps or finding targets:
// the engine in core does that.
//
// @code
//   // A ring of warm cells 2 m around the robot, as a stamp.
//   class Ring : public pbs::sdk::BaseMap {
//    public:
//     pbs::sdk::MapScope Scope() const override { return pbs::sdk::MapScope::kRobot; }
//     pbs::sdk::MapKind Kind() const override { return pbs::sdk::MapKind::kInfluence; }
//     double StampRadius(const pbs::sdk::Params&) const override { return 3.0; }
//     float StampValue(double dx, double dy, int, const pbs::sdk::Params&) const override {
//       return std::exp(-std::pow(std::hypot(dx, dy) - 2.0, 2));
//     }
//     void Placements(const pbs::sdk::MapContext& ctx, const pbs::sdk::Params&,
//                     std::vector<pbs::sdk::Placement>& out) const override {
//       out.push_back({ctx.self().pose.position()});
//     }
//   };
//   PBS_REGISTER_PLUGIN(Ring, "ring")
// @endcode
#pragma once

#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

enum class MapScope : std::uint8_t { kTeam, kRobot };
enum class MapKind : std::uint8_t { kInfluence, kRule };

/// The grid of the heat maps: `cols` x `rows` square cells of `cell_m`, covering the field plus
/// its border. Column 0 starts at x = origin_x (the outer corner), row 0 at y = origin_y; rows
/// run towards +y. World <-> cell conversions live here and nowhere else.
struct GridSpec {
  double cell_m = 0.1;
  int cols = 0;
  int rows = 0;
  double origin_x = 0;
  double origin_y = 0;

  /// The grid over `field` plus its border at `cell_m` (240 x 160 for 22 x 14 m at 0.1 m).
  static GridSpec ForField(const Field& field, double cell_m) {
    GridSpec g;
    g.cell_m = cell_m;
    const double w = field.length_m + 2 * field.border_m, h = field.width_m + 2 * field.border_m;
    g.cols = static_cast<int>(std::lround(w / cell_m));
    g.rows = static_cast<int>(std::lround(h / cell_m));
    g.origin_x = -w / 2;
    g.origin_y = -h / 2;
    return g;
  }
  /// World position of the centre of cell (col, row).
  Vec2 CellCentre(int col, int row) const {
    return {origin_x + (col + 0.5) * cell_m, origin_y + (row + 0.5) * cell_m};
  }
  /// Column of world x (may be outside [0, cols)).
  int Col(double x) const { return static_cast<int>(std::floor((x - origin_x) / cell_m)); }
  /// Row of world y (may be outside [0, rows)).
  int Row(double y) const { return static_cast<int>(std::floor((y - origin_y) / cell_m)); }
  bool Contains(int col, int row) const { return col >= 0 && row >= 0 && col < cols && row < rows; }
  int size() const { return cols * rows; }
};

/// What the strategy knows about one robot that its maps may be centred on. Unset points have
/// `has_*` false; a map whose centre is unset places nothing.
struct RobotAnchors {
  bool has_pass_partner = false;
  Vec2 pass_partner;   ///< next robot in the play for the holder; the passer for a receiver
  bool has_zone = false;
  Vec2 zone;           ///< centre of the formation zone assigned to this robot
  bool has_grab_point = false;
  Vec2 grab_point;     ///< where this robot grabbed the ball (dribble rule)
};

/// What a base map may read this tick. For team maps `robot_index` is -1 and `anchors` null.
struct MapContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const GridSpec* grid = nullptr;
  int robot_index = -1;                 ///< index into world->team for robot maps
  const RobotAnchors* anchors = nullptr;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
};

/// One stamp placed this tick: its centre, which pre-rotated variant, and a scale on its values.
struct Placement {
  Vec2 centre;
  int variant = 0;
  float scale = 1.0f;
};

/// A writable whole-field map (row-major, `grid.cols` floats per row).
struct MapView {
  float* data = nullptr;
  const GridSpec* grid = nullptr;
  float& at(int col, int row) { return data[row * grid->cols + col]; }
};

class PBS_SDK_API BaseMap : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kBaseMap;

  virtual MapScope Scope() const = 0;
  virtual MapKind Kind() const = 0;

  /// Radius of the stamp in metres, or 0 for a whole-field map.
  virtual double StampRadius(const Params&) const { return 0; }
  /// Number of pre-rotated variants of the stamp (1, or 360 for a direction-dependent stamp).
  virtual int StampVariants(const Params&) const { return 1; }
  /// Stamp value at offset (dx_m, dy_m) from its centre for `variant`; called only while
  /// precomputing, so it may be slow.
  virtual float StampValue(double dx_m, double dy_m, int variant, const Params&) const {
    (void)dx_m, (void)dy_m, (void)variant;
    return 0;
  }
  /// Value of the map where no stamp lies: 0 for influences; for rules 1 (allowed) by default,
  /// 0 for a rule that only allows what its stamp covers (the dribble radius).
  virtual float Background(const Params&) const { return Kind() == MapKind::kRule ? 1.0f : 0.0f; }
  /// Where this tick's stamps go. Stamps of one map add up (influences) or take the larger value
  /// (rules).
  virtual void Placements(const MapContext& ctx, const Params& params,
                          std::vector<Placement>& out) const {
    (void)ctx, (void)params, (void)out;
  }

  /// Whole-field maps: true when the values depend only on the field and the parameters, so the
  /// engine computes them once per parameter change.
  virtual bool IsStatic() const { return false; }
  /// Whole-field maps: writes every cell of `out`. For static maps `ctx.world` is null.
  virtual void FillField(const MapContext& ctx, const Params& params, MapView out) const {
    (void)ctx, (void)params, (void)out;
  }
};

}  // namespace pbs::sdk
