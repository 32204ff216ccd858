// The tick's target search over tiles gives the target of the whole composed map, bit for bit,
// on seeded random situations and weights; and parameters precomputed off the tick's thread
// are swapped in without the tick waiting for them.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>

#include "pbs/core/heat_map.h"
#include "pbs/core/map_weights.h"
#include "tests/maps/map_fixture.h"

namespace pbs {
namespace {

using test::MapFixture;

// A situation of `n` robots a side anywhere on the field (some off it), the ball somewhere,
// every anchor set at random, one robot holding the ball now and then.
void RandomSituation(MapFixture& f, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-11.5, 11.5), y(-7.5, 7.5), u(0, 1);
  f.world.team.clear();
  f.world.opponents.clear();
  for (int i = 0; i < n; ++i) f.AddRobot({x(rng), y(rng)}, i + 1);
  for (int i = 0; i < n; ++i) f.AddOpponent({x(rng), y(rng)});
  f.world.ball.known = u(rng) < 0.9;
  f.world.ball.position = {x(rng), y(rng)};
  f.world.ball.owner = sdk::BallOwner::kNone;
  if (u(rng) < 0.4) {
    const int holder = static_cast<int>(u(rng) * n);
    f.world.ball.owner = sdk::BallOwner::kOurs;
    f.world.ball.owner_id = holder + 1;
    f.world.ball.position = f.world.team[static_cast<std::size_t>(holder)].pose.position();
  }
  f.anchors.assign(f.world.team.size(), sdk::RobotAnchors{});
  for (auto& a : f.anchors) {
    a.has_pass_partner = u(rng) < 0.7;
    a.pass_partner = {x(rng), y(rng)};
    a.has_zone = u(rng) < 0.7;
    a.zone = {x(rng), y(rng)};
    a.has_grab_point = u(rng) < 0.5;
    a.grab_point = {x(rng), y(rng)};
  }
}

// Random weights over every map: about half of them 0, rules 0, 1 or partial.
MapWeights RandomWeights(const HeatMapEngine& engine, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  MapWeights w;
  for (int i = 0; i < engine.map_count(); ++i) {
    const double r = u(rng);
    w.Set(static_cast<std::size_t>(i), r < 0.5 ? 0.0f : static_cast<float>(u(rng)));
  }
  const int outside = engine.IndexOf("outside_field");
  w.Set(static_cast<std::size_t>(outside), u(rng) < 0.8 ? 1.0f : 0.0f);
  return w;
}

// Compares every robot's target with FindTarget() on its whole map; returns the tiles composed.
int ExpectSameTargets(MapFixture& f, const std::string& what) {
  int composed = 0;
  PositioningScratch scratch;
  for (int k = 0; k < static_cast<int>(f.world.team.size()); ++k) {
    const TargetResult& fast = f.engine.target(k);
    composed += f.engine.composed_tiles(k);
    const TargetResult whole = FindTarget(
        f.engine.final_map(k), f.engine.rules(k), f.engine.grid(), f.engine.target_tolerance(),
        f.world.team[static_cast<std::size_t>(k)].pose.position(), scratch);
    EXPECT_EQ(fast, whole) << what << ", robot " << k << ": tiles found (" << fast.target.x << ", "
                           << fast.target.y << ") max " << fast.max_value << " cells "
                           << fast.region_cells << " of " << fast.regions
                           << " regions; the whole map (" << whole.target.x << ", "
                           << whole.target.y << ") max " << whole.max_value << " cells "
                           << whole.region_cells << " of " << whole.regions << " regions";
  }
  return composed;
}

void CheckSearch(double cell_m, int n, int situations, unsigned seed) {
  MapFixture f(cell_m);
  const auto table =
      LoadWeightsFile(std::string(PBS_SOURCE_DIR) + "/config/weights-default.json", f.engine);
  std::mt19937 rng(seed);
  int composed = 0, tiles = 0;
  for (int s = 0; s < situations; ++s) {
    RandomSituation(f, n, rng);
    // Each robot in a player state of the seed team's table, or in random weights.
    f.weights.clear();
    for (int k = 0; k < n; ++k)
      f.weights.push_back(k % 3 == 2 ? RandomWeights(f.engine, rng)
                                     : table[rng() % table.size()].weights);
    f.Compute();
    composed += ExpectSameTargets(f, "situation " + std::to_string(s));
    tiles += n * f.engine.tile_count();
  }
  // The search composes a part of the tiles, not all of them (what makes it worth doing).
  EXPECT_LT(composed, tiles / 2);
}

TEST(HeatMapTiles, FindTheTargetOfTheWholeMap) {
  CheckSearch(0.1, 5, 60, 1);
}

TEST(HeatMapTiles, FindTheTargetOfTheWholeMapElevenASide) {
  CheckSearch(0.1, 11, 15, 2);
}

TEST(HeatMapTiles, FindTheTargetOfTheWholeMapOnAFinerGrid) {
  CheckSearch(0.05, 5, 8, 3);
}

TEST(HeatMapTiles, FindTheTargetWithNoToleranceAndOnPlateaus) {
  // Tolerance 0: only cells exactly at the maximum count. Forward and centre field at 1 saturate
  // the clip over most of the field: a plateau of whole tiles.
  MapFixture f;
  HeatMapEngine exact(sdk::Field{}, 0.1, 0.0);
  LoadBaseMaps(f.host, f.config, exact);
  std::mt19937 rng(4);
  for (int s = 0; s < 20; ++s) {
    RandomSituation(f, 5, rng);
    f.weights.assign(5, RandomWeights(exact, rng));
    if (s % 2) {
      f.weights[0].Set(static_cast<std::size_t>(exact.IndexOf("forward_field")), 1.0f);
      f.weights[0].Set(static_cast<std::size_t>(exact.IndexOf("centre_field")), 1.0f);
    }
    std::vector<RobotMapInput> in;
    for (int k = 0; k < 5; ++k)
      in.push_back(
          {k, &f.weights[static_cast<std::size_t>(k)], &f.anchors[static_cast<std::size_t>(k)]});
    exact.Compute(f.world, in);
    PositioningScratch scratch;
    for (int k = 0; k < 5; ++k) {
      const TargetResult whole =
          FindTarget(exact.final_map(k), exact.rules(k), exact.grid(), 0.0f,
                     f.world.team[static_cast<std::size_t>(k)].pose.position(), scratch);
      EXPECT_EQ(exact.target(k), whole) << "situation " << s << ", robot " << k;
    }
  }
}

// A robot stamp whose precomputation at radius 2 m waits at a gate, and notes the thread.
class GatedMap : public sdk::BaseMap {
 public:
  static inline std::mutex mutex;
  static inline std::condition_variable changed;
  static inline bool open = true, entered = false;
  static inline std::thread::id thread;
  static inline std::atomic<int> gated_values{0};

  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 1.0, 0.1, 5.0, "m", "stamp radius")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    if (p[kRadius] == 0.3) return dx > 0.25 ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
    if (p[kRadius] != 2.0) return 0.25f;
    std::unique_lock lock(mutex);
    if (!entered) {
      entered = true;
      thread = std::this_thread::get_id();
      changed.notify_all();
    }
    // A broken engine that waited for this in a tick fails the test instead of hanging it.
    changed.wait_for(lock, std::chrono::seconds(20), [] { return open; });
    ++gated_values;
    return std::hypot(dx, dy) <= 2.0 + 1e-9 ? 0.5f : 0.0f;
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params&,
                  std::vector<sdk::Placement>& out) const override {
    out.push_back({ctx.self().pose.position()});
  }
};

TEST(HeatMapEngine, ParametersArePrecomputedOffTheTickAndSwappedInAfter) {
  MapFixture f;
  auto map = std::make_shared<GatedMap>();
  const int index = f.engine.AddMap("gated", map, sdk::Params(map->Parameters(), {1.0}));
  f.AddRobot({0.05, 0.05});
  f.Weights({{"gated", 1.0}});
  f.Compute();
  EXPECT_FLOAT_EQ(f.At(0, {0.55, 0.05}), 0.25f);
  EXPECT_FLOAT_EQ(f.At(0, {1.55, 0.05}), 0.0f);  // beyond the 1 m stamp

  {
    std::unique_lock lock(GatedMap::mutex);
    GatedMap::open = false;
    GatedMap::entered = false;
  }
  GatedMap::gated_values = 0;
  f.engine.SetParamsInBackground(index, sdk::Params(map->Parameters(), {2.0}));
  EXPECT_TRUE(f.engine.params_pending());
  {
    std::unique_lock lock(GatedMap::mutex);
    GatedMap::changed.wait_for(lock, std::chrono::seconds(20), [] { return GatedMap::entered; });
    EXPECT_TRUE(GatedMap::entered);
    EXPECT_NE(GatedMap::thread, std::this_thread::get_id());  // not the tick's thread
  }
  // Ticks go on with the old stamps while the new ones are made.
  for (int i = 0; i < 3; ++i) f.Compute();
  EXPECT_EQ(GatedMap::gated_values, 0);  // no tick waited for the precomputation
  EXPECT_FLOAT_EQ(f.At(0, {0.55, 0.05}), 0.25f);
  EXPECT_FLOAT_EQ(f.At(0, {1.55, 0.05}), 0.0f);
  EXPECT_EQ(f.engine.params(index).Get("radius_m"), 1.0);
  EXPECT_TRUE(f.engine.params_pending());

  {
    std::unique_lock lock(GatedMap::mutex);
    GatedMap::open = true;
  }
  GatedMap::changed.notify_all();
  f.engine.WaitForParams();
  EXPECT_FALSE(f.engine.params_pending());
  f.Compute();  // the first tick after it swaps the new stamps in
  EXPECT_EQ(f.engine.params(index).Get("radius_m"), 2.0);
  EXPECT_FLOAT_EQ(f.At(0, {0.55, 0.05}), 0.5f);
  EXPECT_FLOAT_EQ(f.At(0, {1.55, 0.05}), 0.5f);
  EXPECT_TRUE(f.engine.TakeParamErrors().empty());
}

TEST(HeatMapEngine, ABackgroundPrecomputationThatFailsKeepsTheOldParameters) {
  MapFixture f;
  auto map = std::make_shared<GatedMap>();
  const int index = f.engine.AddMap("gated", map, sdk::Params(map->Parameters(), {1.0}));
  f.AddRobot({0.05, 0.05});
  f.Weights({{"gated", 1.0}});
  f.engine.SetParamsInBackground(index, sdk::Params(map->Parameters(), {0.3}));
  f.engine.WaitForParams();
  const std::vector<std::string> errors = f.engine.TakeParamErrors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0],
              ::testing::ContainsRegex(
                  "^base map 'gated': StampValue\\(\\) returned .* at \\(0.3, -0.3\\) of "
                  "variant 0, not a finite number \\(radius_m = 0.3\\)$"));
  f.Compute();
  EXPECT_EQ(f.engine.params(index).Get("radius_m"), 1.0);
  EXPECT_FLOAT_EQ(f.At(0, {0.55, 0.05}), 0.25f);
  // A request superseded by a newer one before it is swapped in never shows.
  f.engine.SetParamsInBackground(index, sdk::Params(map->Parameters(), {1.5}));
  f.engine.SetParams(index, sdk::Params(map->Parameters(), {0.5}));
  f.engine.WaitForParams();
  f.Compute();
  EXPECT_EQ(f.engine.params(index).Get("radius_m"), 0.5);
  EXPECT_FLOAT_EQ(f.At(0, {0.55, 0.05}), 0.25f);
  EXPECT_FLOAT_EQ(f.At(0, {0.65, 0.05}), 0.0f);  // beyond the 0.5 m stamp
}

}  // namespace
}  // namespace pbs
