// The heat-map engine (seed 7.9.2-7.9.5): composes each robot's positioning map from base-map
// plugins and finds its target.
//
// Per robot, M = clip(sum_i w_i * A_i, -1, 1) over the influence maps (eq 7.11), times the rule
// maps (eq 7.12), each rule applied as 1 - w * (1 - R) so that weight 0 leaves the map alone and
// weight 1 applies the rule fully. A cell whose rule product is 0 is *excluded*: it reads -1
// (the coldest value, the seed team's border) and is never chosen as a target, whatever the
// other cells hold. The target is the centre of mass of the largest 8-connected region of cells
// at the maximum (pbs/core/positioning.h).
//
// Cost: every base map's stamps or static field are precomputed when it is added and when its
// parameters change, never in a tick (SetParamsInBackground() does it on another thread and
// swaps the result in at the start of a later tick); the weighted sum of the static maps is
// cached per distinct weight vector; a tick finds each robot's target over tiles, composing
// exactly only the tiles that may hold the maximum or its region's edge, and composes a robot's
// whole map only when final_map() asks for it; a map whose weight is 0 costs nothing; no
// allocation per tick once warm (docs/heat_maps.md, "Cost").
// Not for choosing weights (the player tree does) or drawing (map_export.h, the GUI).
//
// @code
//   HeatMapEngine engine(config.field, config.cell_m, config.target_tolerance);
//   LoadBaseMaps(host, config, engine);
//   MapWeights w = engine.MakeWeights({{"forward_field", 0.5, "/Pass/forward_field"}}, file);
//   std::vector<RobotMapInput> in = {{world.IndexOf(2), &w, &anchors}};
//   engine.Compute(world, in);
//   sdk::Vec2 go = engine.target(0).target;
// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/positioning.h"
#include "pbs/sdk/base_map.h"

namespace pbs {

class PluginHost;
class PluginFaults;
struct StrategyConfig;

/// The weights of one player state over an engine's maps (index = the engine's map index).
/// Build them with HeatMapEngine::MakeWeights once, when the player states are read.
class MapWeights {
 public:
  MapWeights() = default;
  explicit MapWeights(std::vector<float> values) : values_(std::move(values)) {}
  /// Weight of map `index` (0 for maps added after these weights were made).
  float operator[](std::size_t index) const {
    return index < values_.size() ? values_[index] : 0.0f;
  }
  void Set(std::size_t index, float weight) {
    if (index >= values_.size()) values_.resize(index + 1, 0.0f);
    values_[index] = weight;
  }
  const std::vector<float>& values() const { return values_; }
  friend bool operator==(const MapWeights&, const MapWeights&) = default;

 private:
  std::vector<float> values_;
};

/// One weight as read from a file, kept with where it was for error messages.
struct WeightEntry {
  std::string map;
  double weight = 0;
  std::string pointer;
};

/// One robot to compose a map for.
struct RobotMapInput {
  int robot_index = -1;                        ///< into world.team
  const MapWeights* weights = nullptr;         ///< its player state's weights
  const sdk::RobotAnchors* anchors = nullptr;  ///< null: no anchors set
};

class HeatMapEngine {
 public:
  /// A grid of `cell_m` over `field` plus its border; throws pbs::Error when `cell_m` does not
  /// divide it into whole cells.
  HeatMapEngine(const sdk::Field& field, double cell_m, double target_tolerance);
  ~HeatMapEngine();
  HeatMapEngine(const HeatMapEngine&) = delete;
  HeatMapEngine& operator=(const HeatMapEngine&) = delete;

  const sdk::GridSpec& grid() const { return grid_; }
  const sdk::Field& field() const { return field_; }
  float target_tolerance() const { return tolerance_; }

  /// Where base-map faults go (the strategy's): a map whose call throws or returns values the
  /// engine cannot use (plugin_faults.h) contributes nothing to that call's map. A precompute
  /// that fails when the map is added leaves the map out until its parameters change (the fault
  /// is reported in the next Compute(), the first tick); a failed Placements() or FillField()
  /// leaves it out of that tick's map of that robot (or of every robot, for a team map). Without
  /// a sink a fault throws PluginError.
  void SetFaults(PluginFaults* faults);

  /// Adds a base map under `name` with resolved `params` and precomputes it; returns its index.
  /// Throws pbs::Error naming the map when its Scope() or Kind() throws or is not a known value
  /// (the map is not added); a failed precompute is a fault (SetFaults).
  int AddMap(std::string name, std::shared_ptr<const sdk::BaseMap> map, sdk::Params params);
  int map_count() const;
  /// Index of the map called `name`, or -1.
  int IndexOf(std::string_view name) const;
  const std::string& name(int index) const;
  const sdk::BaseMap& map(int index) const;
  const sdk::Params& params(int index) const;
  /// Replaces a map's parameters and precomputes its stamps or field now, on this thread (the
  /// next Compute() uses them); other maps keep theirs. Setting the values it already has costs
  /// nothing. Throws pbs::Error (naming the map, the call, the value and the parameters) when
  /// the map throws or gives a value it may not, and then keeps the parameters it had (this is
  /// not in a tick: the one tuning it is told).
  void SetParams(int index, sdk::Params params);
  /// The same for live tuning: the precomputation runs on the engine's worker thread while ticks
  /// go on with the parameters in use; the first Compute() after it finished swaps it in. Later
  /// requests for the same map replace one not yet started. A precomputation that fails keeps the
  /// old parameters and leaves its message for TakeParamErrors().
  void SetParamsInBackground(int index, sdk::Params params);
  /// True while a background precomputation is queued, running, or done but not swapped in.
  bool params_pending() const;
  /// Waits for the background precomputations and swaps them in (tests, shutdown).
  void WaitForParams();
  /// The messages of background precomputations that failed since the last call (the last 8 at
  /// most, as recent_param_errors() keeps them).
  std::vector<std::string> TakeParamErrors();
  /// Swaps in the background precomputations that are done (Compute() does it first): for a
  /// window that shows the maps without ticking.
  void SwapInParams();
  /// The values map `index` was last asked to have: in use, or being precomputed.
  const std::vector<double>& requested_params(int index) const;
  /// How many background precomputations failed since the engine was made, and the messages of
  /// the last few (at most 8, oldest first): for readers that may miss a call in between.
  std::uint64_t param_error_count() const;
  const std::vector<std::string>& recent_param_errors() const;

  /// Dense weights from named entries; throws "FILE: POINTER: no base map 'x' (did you mean
  /// 'y'?)" for an unknown name and "FILE: POINTER: weight W is out of [0, 1]" for a bad value.
  MapWeights MakeWeights(const std::vector<WeightEntry>& entries, const std::string& file) const;

  /// Makes the sum of the static influences and the product of the static rules for each of
  /// these weights now (a player tree's leaves, when the tree is loaded), so that no tick has to
  /// make them; they stay cached, and are made again when a static map's parameters change.
  /// Weights not given here are made by the first tick that uses them. Replaces the last call's.
  void PrepareWeights(std::span<const MapWeights> weights);

  /// Finds the target of every robot in `robots`, read with target(k), k the position in
  /// `robots`. The world, weights and anchors are copied: they need not outlive the call.
  void Compute(const sdk::World& world, std::span<const RobotMapInput> robots);
  const TargetResult& target(int k) const;
  /// Robot k's final map of the last Compute(), composed on the first call (the tick itself
  /// needs only the target); valid until the next Compute().
  const float* final_map(int k) const;
  /// Robot k's rule product per cell (a cell is excluded where it is <= 0), or null when no rule
  /// applied to it; composed with final_map(k). Valid until the next Compute().
  const float* rules(int k) const;

  /// The weighted contribution of one map to one robot's map, before the clip: w * A for an
  /// influence, 1 - w * (1 - R) for a rule (for `pbs eval --maps-detail` and the GUI; slow).
  void Contribution(const sdk::World& world, const RobotMapInput& robot, int map,
                    std::vector<float>& out);

  /// How many times stamps or static fields were precomputed (tests check the caching).
  int precompute_count() const;
  /// How many static sums and products were made, by PrepareWeights or by a tick (tests).
  int static_sums_made() const;
  /// How many tiles the last Compute() composed cell by cell for robot k, of tile_count()
  /// (benchmarks; 0 when robot k's whole map was composed instead).
  int composed_tiles(int k) const;
  int tile_count() const;
  /// How many robots the last Compute() was given.
  int robot_count() const;

 private:
  struct Slot;
  struct Impl;
  struct Background;

  sdk::Field field_;
  sdk::GridSpec grid_;
  float tolerance_;
  std::unique_ptr<Impl> impl_;
};

/// Adds every base map `host` knows (built-ins, plugin folders, the config's) to `engine`, with
/// the config's parameter overrides, in name order.
void LoadBaseMaps(PluginHost& host, const StrategyConfig& config, HeatMapEngine& engine);

}  // namespace pbs
