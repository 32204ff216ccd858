// Internals of the heat-map engine (pbs/core/heat_map.h), shared by its two translation units:
// heat_map.cpp (the maps, their precomputation, the caches, whole maps) and heat_map_tiles.cpp
// (the tick's target search over tiles). Not a public header: nothing here is part of the API.
//
// How a tick finds a target without composing the whole map: the grid is cut into tiles of
// kTile x kTile cells; per tile, bounds of every term of the map (static sums, stamps, fields,
// rules) give bounds of the final value; the tiles that may hold the maximum are composed
// exactly, cell by cell, until the maximum is known; then every tile is either below the
// maximum's tolerance band (no cell at the maximum), wholly inside it (every cell at it), or
// composed exactly. Exactly composed cells go through the very operations, in the very order,
// that the whole map's composition uses (ComposeRect), so the target is the one FindTarget()
// gives on the whole map, bit for bit.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "pbs/core/positioning.h"
#include "pbs/sdk/base_map.h"

// The functions of the tile search a tick calls are built twice, for any x86-64 CPU and for one
// with AVX2 (twice the floats per instruction), and the loader picks one for the CPU it runs
// on. Each version has every function it calls inlined, so the whole search is built for its CPU.
// AVX2 does not bring FMA, so no multiply and add is contracted: both give the same floats.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define PBS_HEAT_KERNEL __attribute__((target_clones("avx2", "default"), flatten))
#else
#define PBS_HEAT_KERNEL
#endif

namespace pbs::heat {

/// Cells a side of a tile (at 10 cm: 2 m). Tiles are aligned on the field's lines where the grid
/// allows, so a rule that excludes the border is constant over each tile.
inline constexpr int kTile = 20;
static_assert(kTile < 64, "a row of a tile is a bit mask of one 64-bit word");

/// What one base map precomputes at one set of parameters. Immutable once made, so a tick can
/// go on using it while its successor is made on another thread.
struct Prepared {
  sdk::Params params;
  bool failed = false;  // the precompute failed (a fault): the map is left out of every tick
  bool is_stamp = false;
  bool is_static = false;
  int half = 0;  // stamp half-width in cells
  int side = 1;
  int variants = 1;
  float background = 0;
  std::vector<float> stamps;  // variants x side x side; influences store value - background
  // Bounds of the stamp for the tiles: min and max over windows of `window` x `window` cells
  // whose first cell is a multiple of `anchor_step` (clipped at the stamp's edge), `anchors` a
  // side per variant. A window covers any kTile-wide stretch that starts at or after its anchor.
  int anchor_step = 1;
  int anchors = 0;
  int window = 0;
  std::vector<float> window_lo, window_hi;
  float stamp_abs_max = 0;   // the greatest magnitude of any stamp value (stored, shifted)
  std::vector<float> field;  // static whole-field values

  int Variant(int v) const { return ((v % variants) + variants) % variants; }
  const float* Stamp(int variant) const {
    return stamps.data() + static_cast<std::size_t>(variant) * static_cast<std::size_t>(side) *
                               static_cast<std::size_t>(side);
  }
  std::size_t WindowIndex(int variant, int sx, int sy) const {
    return (static_cast<std::size_t>(variant) * static_cast<std::size_t>(anchors) +
            static_cast<std::size_t>(sy / anchor_step)) *
               static_cast<std::size_t>(anchors) +
           static_cast<std::size_t>(sx / anchor_step);
  }
};

/// Computes the window bounds of `p`'s stamps (Prepared::window_lo/hi).
void BuildWindowBounds(Prepared& p);

/// The tiles of a grid. Tile (tx, ty) covers columns X0(tx)..X1(tx) and rows Y0(ty)..Y1(ty).
struct Tiling {
  int cols = 0, rows = 0;
  int shift_x = 0, shift_y = 0;  // the first tile is kTile - shift cells wide
  int nx = 0, ny = 0;

  /// Tiles over `grid` with edges on the columns and rows of the field's lines.
  static Tiling For(const sdk::GridSpec& grid, const sdk::Field& field);
  int TileCol(int c) const { return (c + shift_x) / kTile; }
  int TileRow(int r) const { return (r + shift_y) / kTile; }
  int X0(int tx) const { return std::max(0, tx * kTile - shift_x); }
  int X1(int tx) const { return std::min(cols, (tx + 1) * kTile - shift_x) - 1; }
  int Y0(int ty) const { return std::max(0, ty * kTile - shift_y); }
  int Y1(int ty) const { return std::min(rows, (ty + 1) * kTile - shift_y) - 1; }
  int count() const { return nx * ny; }
};

/// Per tile, the least and greatest value of one term (unweighted), whether it varies over the
/// tile (when it does not, every cell of the tile goes through the same operations on the same
/// values), and the greatest magnitude over all tiles (for the rounding margin).
struct TileBounds {
  std::vector<float> lo, hi;
  std::vector<std::uint8_t> varies;
  float abs_max = 0;
  std::vector<std::uint8_t> maybe_background;  // scratch of StampTileBounds
};

/// A placement resolved once per tick: the cell of its centre, its variant's stamp, its scale.
struct Placed {
  int col, row;
  const float* stamp;
  float scale;
};
/// Resolves `placements` of the stamps of `p` on `grid` into `out`.
void Resolve(const Prepared& p, const std::vector<sdk::Placement>& placements,
             const sdk::GridSpec& grid, std::vector<Placed>& out);

/// Min and max of a whole-field array per tile.
void FieldTileBounds(const float* values, const Tiling& tiling, TileBounds& out);
/// Bounds per tile of a stamp map's placements: for an influence, the sum over placements of
/// scale x (value - background), 0 where no stamp lies; for a rule, the value of its layer
/// (background, or the stamp value furthest from it).
void StampTileBounds(const Prepared& p, bool rule, const std::vector<Placed>& placed,
                     const Tiling& tiling, TileBounds& out);

/// One influence or rule of one robot's map this tick, in composition order.
struct Term {
  const Prepared* prep = nullptr;
  float weight = 0;
  const std::vector<Placed>* placed = nullptr;  // a stamp's; null: a whole field
  const float* field = nullptr;                 // a whole field's values
  // Per tile, unweighted; null for a robot's own stamp influence, whose placements the tile
  // search bounds one by one (cheaper than a whole array for a few stamps).
  const TileBounds* bounds = nullptr;
};

/// Everything one robot's map is made of this tick: M = clip(static + influences + offset)
/// times (static rules x rules), exclusion where that product is 0.
struct RobotPlan {
  const float* static_sum = nullptr;  // weighted sum of the static influences, whole field
  const TileBounds* static_sum_bounds = nullptr;
  const float* static_rules = nullptr;  // product of the static rules, or null when none applies
  const TileBounds* static_rule_bounds = nullptr;
  std::vector<Term> influences, rules;
  float offset = 0;  // sum of weight x background of the stamp influences placed

  bool has_rules() const { return static_rules || !rules.empty(); }
};

struct Rect {
  int x0, y0, x1, y1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

inline float EffectiveRule(float weight, float value) {
  return 1.0f - weight * (1.0f - value);
}

/// Adds weight x stamps over `rect` of `out` (row stride `stride`, `out` at rect's corner).
void AddStampsRect(const Prepared& p, const std::vector<Placed>& placed, float weight,
                   const Rect& rect, float* out, int stride);
/// Writes a stamp rule's layer over `rect`: its background, then its stamps (the value furthest
/// from the background wins where they overlap).
void StampLayerRect(const Prepared& p, const std::vector<Placed>& placed, const Rect& rect,
                    float* out, int stride);

/// Composes a robot's final map over `rect` into `values` (and its rule product into `q` when
/// the plan has rules; `q` may be null otherwise), rows `stride` apart. Returns the maximum over
/// the cells that may be chosen (lowest() when none); `row_max`, when given, gets it per row.
float ComposeRect(const RobotPlan& plan, const sdk::GridSpec& grid, const Rect& rect, float* values,
                  float* q, int stride, std::vector<float>& layer, float* row_max = nullptr);

/// One cell of ComposeRect(), the same float: its final value, and whether it may be chosen.
float ComposeCell(const RobotPlan& plan, const sdk::GridSpec& grid, int col, int row,
                  bool& allowed);

/// Buffers of the tile search, reused between robots and ticks.
struct TileScratch {
  std::vector<float> f_lo, f_hi;    // final value per tile
  std::vector<float> q_lo, q_hi;    // rule product per tile
  std::vector<float> priority;      // of the search for the maximum
  std::vector<int> order;           // the tiles in that order
  std::vector<std::uint8_t> state;  // see heat_map_tiles.cpp
  std::vector<std::uint8_t> all_allowed, uniform, saturated, q_one;
  std::vector<std::size_t> offset;  // composed tiles: where their first cell is in `values`
  std::vector<int> stride;          // and how far apart their rows are
  std::vector<float> values, q;     // composed cells (and their rule product)
  std::size_t used = 0;             // of `values`
  std::vector<float> tile_max;
  std::vector<float> layer;
  std::vector<std::uint64_t> bits;       // one row of the binary map
  std::vector<std::uint64_t> full_bits;  // that row's bits of the tiles wholly in it
  std::vector<int> active;               // the tiles of one tile row in it
  int composed = 0;                      // tiles composed in the last search (for the benchmarks)
};

/// The target of one robot's map, as FindTarget() would find it on the whole composed map; or
/// nothing when the bounds leave most tiles in doubt, so that composing the whole map is cheaper.
std::optional<TargetResult> FindTargetByTiles(const RobotPlan& plan, const sdk::GridSpec& grid,
                                              const Tiling& tiling, float tolerance,
                                              sdk::Vec2 robot, TileScratch& tiles,
                                              PositioningScratch& positioning);

}  // namespace pbs::heat
