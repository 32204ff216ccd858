// `base_map` plugins: one positioning influence of the heat maps (seed 7.9.2).
//
// A base map is an *influence* (summed with the player state's weight, eq 7.11) or a *rule*
// (multiplied after the sum, eq 7.12). Its scope is the *team* (computed once per tick, shared by
// every robot, such as the opponents circle) or a *robot* (computed per robot, such as the
// distance map). Its footprint is the whole field, or a *stamp* of a declared radius placed at
// one or more centres; the engine precomputes stamps (and static whole-field maps) once per
// parameter change and only places them per tick. Not for composing maps or finding targets:
// the engine in core (pbs/core/heat_map.h) does that.
//
// Writing one takes three decisions and two functions:
//   - Scope(): kTeam (no robot in the context) or kRobot (ctx.self() is the robot);
//   - Kind(): kInfluence (values in [-1, 1], weighted and summed) or kRule (values in [0, 1],
//     multiplied; 0 excludes a cell);
//   - footprint: a stamp (StampRadius() > 0, StampValue() + Placements()) or the whole field
//     (FillField(), with IsStatic() true when it depends on nothing but the field and params).
//
// @code
//   // A warm ring 2 m around the robot, as a stamp of radius 3 m.
//   constexpr pbs::sdk::ParamTable kParams{
//       pbs::sdk::Number("radius_m", 2.0, 0.5, 8.0, "m", "distance of the warmest ring")};
//   constexpr pbs::sdk::ParamKey kRadius = kParams.Key("radius_m");
//
//   class Ring : public pbs::sdk::BaseMap {
//    public:
//     std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
//     pbs::sdk::MapScope Scope() const override { return pbs::sdk::MapScope::kRobot; }
//     pbs::sdk::MapKind Kind() const override { return pbs::sdk::MapKind::kInfluence; }
//     double StampRadius(const pbs::sdk::Params& p) const override { return p[kRadius] + 1.0; }
//     float StampValue(double dx, double dy, int, const pbs::sdk::Params& p) const override {
//       return std::exp(-std::pow(std::hypot(dx, dy) - p[kRadius], 2));
//     }
//     void Placements(const pbs::sdk::MapContext& ctx, const pbs::sdk::Params&,
//                     std::vector<pbs::sdk::Placement>& out) const override {
//       out.push_back({ctx.self().pose.position()});
//     }
//   };
//   PBS_REGISTER_PLUGIN(Ring, "ring")
// @endcode
//
// What the engine guarantees (docs/heat_maps.md has the whole story):
//   - StampValue() is called at the offsets of cell centres from the centre cell's centre,
//     (i * cell_m, j * cell_m) for |i|, |j| <= ceil(StampRadius / cell_m), once per parameter
//     change; a placement snaps to the cell that holds its centre (at most half a cell off).
//   - Stamps are clipped at the grid's edge; cells outside the square of the stamp take
//     Background(). Overlapping stamps of one influence add their differences from the
//     background; overlapping stamps of one rule keep the value furthest from the background
//     (so the allowed discs of a 0-background rule unite, as do forbidden discs of a
//     1-background rule).
//   - A stamp map that places nothing this tick contributes nothing: an influence adds 0, a rule
//     does not apply (the dribble radius when the robot has no ball).
//   - A map whose weight is 0 for every robot is never asked for anything.
//   - A call that throws, or values the engine cannot use (NaN, infinities, a rule outside
//     [0, 1], a placement that is not a finite point), is a fault of the map that the engine
//     contains: the map contributes nothing to that call's map (a failed precompute: until its
//     parameters change), and the fault is named in the station's status and the log.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

enum class MapScope : std::uint8_t { kTeam, kRobot };
enum class MapKind : std::uint8_t { kInfluence, kRule };

inline const char* ToString(MapScope scope) {
  return scope == MapScope::kTeam ? "team" : "robot";
}
inline const char* ToString(MapKind kind) {
  return kind == MapKind::kRule ? "rule" : "influence";
}

/// The grid of the heat maps: `cols` x `rows` square cells of `cell_m`, covering the field plus
/// its border. Column 0 starts at x = origin_x (the outer corner), row 0 at y = origin_y; columns
/// run towards +x, rows towards +y; cell (col, row) is element `row * cols + col`. World <-> cell
/// conversions live here and nowhere else.
struct GridSpec {
  double cell_m = 0.1;
  int cols = 0;
  int rows = 0;
  double origin_x = 0;  ///< world x of the outer edge of column 0, m
  double origin_y = 0;  ///< world y of the outer edge of row 0, m

  /// The grid over `field` plus its border at `cell_m` (240 x 160 for 22 x 14 m at 0.1 m).
  /// The arena should be a whole number of cells (see Fits()); otherwise it is rounded.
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
  /// True when `cell_m` divides the field plus its border into whole cells (to 1e-6).
  static bool Fits(const Field& field, double cell_m) {
    auto whole = [cell_m](double len) {
      const double n = len / cell_m;
      return n >= 1 && std::abs(n - std::round(n)) < 1e-6 * n;
    };
    return cell_m > 0 && whole(field.length_m + 2 * field.border_m) &&
           whole(field.width_m + 2 * field.border_m);
  }
  /// World position of the centre of cell (col, row).
  Vec2 CellCentre(int col, int row) const {
    return {origin_x + (col + 0.5) * cell_m, origin_y + (row + 0.5) * cell_m};
  }
  /// World position of fractional cell coordinates: (col + 0.5, row + 0.5) is that cell's centre
  /// (a region's centre of mass in cells, for instance).
  Vec2 Point(double col, double row) const {
    return {origin_x + col * cell_m, origin_y + row * cell_m};
  }
  /// World position of the centre of cell `index` (row-major).
  Vec2 CellCentre(int index) const { return CellCentre(index % cols, index / cols); }
  /// Column of world x (may be outside [0, cols)).
  int Col(double x) const { return static_cast<int>(std::floor((x - origin_x) / cell_m)); }
  /// Row of world y (may be outside [0, rows)).
  int Row(double y) const { return static_cast<int>(std::floor((y - origin_y) / cell_m)); }
  /// Row-major index of (col, row).
  int Index(int col, int row) const { return row * cols + col; }
  bool Contains(int col, int row) const { return col >= 0 && row >= 0 && col < cols && row < rows; }
  int size() const { return cols * rows; }
  /// Half-width of a stamp of `radius_m` in cells: the stamp is (2n + 1) cells square.
  int StampHalfCells(double radius_m) const {
    return static_cast<int>(std::ceil(radius_m / cell_m - 1e-9));
  }
};

/// What the strategy knows about one robot that its maps may be centred on. Unset points have
/// `has_*` false; a map whose centre is unset places nothing.
struct RobotAnchors {
  bool has_pass_partner = false;
  Vec2 pass_partner;  ///< next robot in the play for the holder; the passer for a receiver
  bool has_zone = false;
  Vec2 zone;  ///< centre of the formation zone assigned to this robot
  bool has_grab_point = false;
  Vec2 grab_point;  ///< where this robot grabbed the ball (dribble rule)
};

/// What a base map may read this tick. For team maps `robot_index` is -1 and `anchors` null;
/// for static whole-field maps `world` is null too.
struct MapContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const GridSpec* grid = nullptr;
  int robot_index = -1;  ///< index into world->team for robot maps
  const RobotAnchors* anchors = nullptr;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
  /// True when the robot of a robot map holds the ball (by its flag or the ball's owner).
  bool SelfHoldsBall() const {
    const TeamRobot& r = self();
    return r.holds_ball || (world->ball.owner == BallOwner::kOurs && world->ball.owner_id == r.id);
  }
};

/// One stamp placed this tick: its centre, which pre-rotated variant, and a scale on its values
/// (influences only; a rule's stamps are used as they are).
struct Placement {
  Vec2 centre;
  int variant = 0;
  float scale = 1.0f;
};

/// True when `d_m` is within `radius_m`, the rim included. Use it in StampValue(): the offsets
/// are multiples of the cell size (30 * 0.1 = 3.0000000000000004), so a plain `d <= r` would
/// drop some rim cells and not others.
inline bool WithinRadius(double d_m, double radius_m) {
  return d_m <= radius_m + 1e-9;
}

/// The variant of a stamp with `variants` pre-rotated copies that points along `angle_rad`:
/// variant k points at k * 360 / variants degrees (rounded to the nearest).
inline int DirectionVariant(double angle_rad, int variants) {
  constexpr double kTwoPi = 6.283185307179586;
  double t = std::fmod(angle_rad / kTwoPi, 1.0);
  if (t < 0) t += 1.0;
  const int k = static_cast<int>(std::lround(t * variants));
  return k >= variants ? k - variants : k;
}
/// The direction in radians that variant `k` of `variants` points along.
inline double VariantAngle(int variant, int variants) {
  return 6.283185307179586 * variant / variants;
}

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
  /// Where this tick's stamps go (none: the map sits this tick out).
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
