// Heat maps and targets for every field robot in one tick (the engine of pbs/core/heat_map.h
// with the built-in base maps and the seed team's weights). Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/map_weights.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"

namespace {

// `n` robots a side spread over the field; robot 1 keeps goal; `ours` says who has the ball.
pbs::sdk::World Situation(int n, bool ours) {
  pbs::sdk::World w;
  for (int i = 0; i < n; ++i) {
    pbs::sdk::TeamRobot r;
    r.id = i + 1;
    r.goalkeeper = i == 0;
    const double t = i / static_cast<double>(n);
    r.pose = i == 0 ? pbs::sdk::Pose{-10.4, 0, 0}
                    : pbs::sdk::Pose{-8 + 16 * t, 5.5 * std::sin(7.1 * t + 0.3), 0};
    w.team.push_back(r);
    pbs::sdk::Opponent o;
    o.position =
        i == 0 ? pbs::sdk::Vec2{10.4, 0} : pbs::sdk::Vec2{8 - 15 * t, 5 * std::cos(5.3 * t)};
    w.opponents.push_back(o);
  }
  w.ball.position =
      ours ? w.team[1].pose.position() + pbs::sdk::Vec2{0.3, 0} : w.opponents[1].position;
  w.ball.owner = ours ? pbs::sdk::BallOwner::kOurs : pbs::sdk::BallOwner::kOpponent;
  w.ball.owner_id = ours ? 2 : -1;
  return w;
}

// Fixed player states, so the benchmark times the maps alone (the tick's own benchmark times
// them with the player tree): the holder passes, the others offer lines of pass; without the
// ball everyone defends.
struct BenchRobot {
  int robot_index = -1;
  std::string player_state;
  pbs::sdk::RobotAnchors anchors;
};

std::vector<BenchRobot> FixedStates(const pbs::sdk::World& world) {
  std::vector<BenchRobot> out;
  const int holder =
      world.ball.owner == pbs::sdk::BallOwner::kOurs ? world.IndexOf(world.ball.owner_id) : -1;
  for (std::size_t i = 0; i < world.team.size(); ++i) {
    const pbs::sdk::TeamRobot& r = world.team[i];
    if (r.goalkeeper) continue;
    BenchRobot s;
    s.robot_index = static_cast<int>(i);
    if (holder == static_cast<int>(i)) {
      s.player_state = "OurBall/InPath/MyBall/Pass";
      const std::size_t partner = i + 1 < world.team.size() ? i + 1 : 1;
      s.anchors.has_pass_partner = true;
      s.anchors.pass_partner = world.team[partner].pose.position();
      s.anchors.has_grab_point = true;
      s.anchors.grab_point = r.pose.position();
    } else if (holder >= 0) {
      s.player_state = "OurBall/!InPath/LPass";
      s.anchors.has_pass_partner = true;
      s.anchors.pass_partner = world.team[static_cast<std::size_t>(holder)].pose.position();
    } else {
      s.player_state = "!OurBall/!NearBall/Defending";
    }
    out.push_back(std::move(s));
  }
  return out;
}

// A tick's inputs for `engine`: the default weights' table, a situation of `n` a side, and the
// robots' states, weights and anchors in it (the inputs point into the others).
struct BenchTick {
  BenchTick(const pbs::HeatMapEngine& engine, int n, bool ours)
      : table(pbs::LoadWeightsFile(std::string(PBS_SOURCE_DIR) + "/config/weights-default.json",
                                   engine)),
        world(Situation(n, ours)),
        states(FixedStates(world)) {
    for (const auto& s : states)
      inputs.push_back({s.robot_index, pbs::FindWeights(table, s.player_state), &s.anchors});
  }
  BenchTick(const BenchTick&) = delete;
  BenchTick& operator=(const BenchTick&) = delete;
  std::vector<pbs::PlayerStateWeights> table;
  pbs::sdk::World world;
  std::vector<BenchRobot> states;
  std::vector<pbs::RobotMapInput> inputs;
};

// Two values to alternate for map `index`: its parameters, and the same with the first one that
// is not 0 moved by 1 % (0.99 of a 0 would be no change; a 0 moves by 1 % of its range).
std::pair<pbs::sdk::Params, pbs::sdk::Params> TwoParams(const pbs::HeatMapEngine& engine,
                                                        int index) {
  pbs::sdk::Params a = engine.params(index), b = a;
  std::size_t k = 0;
  while (k + 1 < a.size() && a.values()[k] == 0) ++k;
  const pbs::sdk::ParamDecl& d = a.decls()[k];
  b.Set(k, a.values()[k] != 0 ? a.values()[k] * 0.99 : a.values()[k] + 0.01 * (d.max - d.min));
  return {a, b};
}

void BM_Maps(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double cell_m = state.range(1) / 100.0;
  const bool ours = state.range(2) != 0;
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::StrategyConfig config;
  pbs::HeatMapEngine engine(config.field, cell_m, config.target_tolerance);
  pbs::LoadBaseMaps(host, config, engine);
  const BenchTick tick(engine, n, ours);
  const auto& world = tick.world;
  const auto& inputs = tick.inputs;
  engine.Compute(world, inputs);  // warm: precomputed stamps, cached static sums, buffers
  for (auto _ : state) {
    engine.Compute(world, inputs);
    benchmark::DoNotOptimize(engine.target(0));
  }
  double composed = 0;
  for (int k = 0; k < static_cast<int>(inputs.size()); ++k) composed += engine.composed_tiles(k);
  state.counters["composed_tiles"] = composed / static_cast<double>(inputs.size());
  state.counters["tiles"] = engine.tile_count();
  state.SetLabel(std::to_string(inputs.size()) + " field robots, " +
                 std::to_string(engine.grid().cols) + "x" + std::to_string(engine.grid().rows) +
                 (ours ? ", our ball" : ", their ball"));
}

// Live tuning: one map's parameters change, so its stamps are redone before the tick.
void BM_ParamChange(benchmark::State& state, const char* map) {
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::StrategyConfig config;
  pbs::HeatMapEngine engine(config.field, 0.1, config.target_tolerance);
  pbs::LoadBaseMaps(host, config, engine);
  const BenchTick tick(engine, 5, true);
  engine.Compute(tick.world, tick.inputs);
  const int index = engine.IndexOf(map);
  const auto [a, b] = TwoParams(engine, index);
  bool flip = false;
  for (auto _ : state) {
    engine.SetParams(index, (flip = !flip) ? b : a);
    engine.Compute(tick.world, tick.inputs);
    benchmark::DoNotOptimize(engine.target(0));
  }
}
BENCHMARK_CAPTURE(BM_ParamChange, opponents_cone, "opponents_cone")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParamChange, ideal_pass, "ideal_pass")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParamChange, forward_field, "forward_field")->Unit(benchmark::kMillisecond);

// The same change as the GUI's parameter trackbars make it (SetParamsInBackground): the ticks go
// on, back to back, while the engine's worker precomputes. Time: the slowest tick from the
// request until the new stamps are in use; `ticks`: how many ticks that took; `swap_tick_us`: the
// tick that swapped them in.
void BM_ParamChangeInBackground(benchmark::State& state, const char* map) {
  pbs::PluginHost host;
  host.AddStaticPlugins();
  // The shipped strategy's engine: its player tree's leaves have their static sums prepared,
  // which a static map's change makes again.
  pbs::Strategy strategy(pbs::LoadStrategyConfigOrDefault(""), host);
  pbs::HeatMapEngine& engine = strategy.heat_maps();
  const BenchTick tick(engine, 5, true);
  engine.Compute(tick.world, tick.inputs);
  const int index = engine.IndexOf(map);
  const auto [a, b] = TwoParams(engine, index);
  bool flip = false;
  double ticks = 0, swap_s = 0;
  for (auto _ : state) {
    engine.SetParamsInBackground(index, (flip = !flip) ? b : a);
    double slowest = 0, last = 0;
    do {
      const auto t0 = std::chrono::steady_clock::now();
      engine.Compute(tick.world, tick.inputs);
      last = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      slowest = std::max(slowest, last);
      benchmark::DoNotOptimize(engine.target(0));
      ++ticks;
    } while (engine.params_pending());
    swap_s += last;
    state.SetIterationTime(slowest);
  }
  state.counters["ticks"] = benchmark::Counter(ticks, benchmark::Counter::kAvgIterations);
  state.counters["swap_tick_us"] =
      benchmark::Counter(swap_s * 1e6, benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_ParamChangeInBackground, opponents_cone, "opponents_cone")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParamChangeInBackground, ideal_pass, "ideal_pass")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParamChangeInBackground, forward_field, "forward_field")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

// Args: robots a side, cell size in cm, 1 when we hold the ball.
BENCHMARK(BM_Maps)
    ->Args({5, 10, 1})
    ->Args({5, 10, 0})
    ->Args({11, 10, 1})
    ->Args({11, 10, 0})
    ->Args({5, 5, 1})
    ->Args({5, 5, 0})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
