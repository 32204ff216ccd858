// The full strategy tick (fusion, play, trees, heat maps and targets for every field robot,
// assignment, skill arguments), one core: on the representative situations of bench/situations/
// (random ones and ones recorded from a self-play match; docs/benchmarks.md says why they are the
// figures to quote), and on the older seeded ticks of one jittered situation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/json.h"
#include "pbs/core/percentile.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/situation_stream.h"
#include "pbs/core/strategy.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"

namespace {

std::vector<pbs::sdk::World> LoadSituations(const std::string& name) {
  const std::string path = std::string(PBS_SOURCE_DIR) + "/bench/situations/" + name;
  std::vector<pbs::sdk::World> worlds;
  pbs::ForEachSituation(pbs::ReadTextFile(path), path,
                        [&](const pbs::Json& j, const std::string& where) {
                          worlds.push_back(pbs::WorldFromSituation(j, where));
                        });
  return worlds;
}

// Each situation decided on its own, as `pbs eval --repeat` does (Reset, then Decide), cycling
// through the file. Counters: the mean of the tick's own maps stage, and the tiles the heat maps
// composed cell by cell per field robot (of `tiles`).
void BM_Situations(benchmark::State& state, const char* file) {
  const pbs::StrategyConfig config =
      pbs::LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::Strategy strategy(config, host);
  const std::vector<pbs::sdk::World> worlds = LoadSituations(file);
  for (const auto& w : worlds) {  // warm: every buffer grown, every static sum cached
    strategy.Reset();
    strategy.Decide(w);
  }
  std::size_t k = 0;
  double maps_us = 0, composed = 0, robots = 0;
  for (auto _ : state) {
    strategy.Reset();
    const pbs::Decision& d = strategy.Decide(worlds[k++ % worlds.size()]);
    maps_us += d.timing.maps;
    const pbs::HeatMapEngine& engine = strategy.heat_maps();
    for (int r = 0; r < engine.robot_count(); ++r) composed += engine.composed_tiles(r);
    robots += engine.robot_count();
    benchmark::DoNotOptimize(d.robots.data());
  }
  state.counters["maps_us"] = maps_us / static_cast<double>(state.iterations());
  state.counters["composed_tiles"] = robots > 0 ? composed / robots : 0;
  state.counters["tiles"] = strategy.heat_maps().tile_count();
  state.SetLabel(std::to_string(worlds.size()) + " situations");
}
BENCHMARK_CAPTURE(BM_Situations, random_5v5, "random-5v5.jsonl")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Situations, random_11v11, "random-11v11.jsonl")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Situations, match_5v5, "match-5v5.jsonl")->Unit(benchmark::kMicrosecond);

std::vector<pbs::TickInput> Ticks(int team, int opponents, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-10, 10), y(-6.5, 6.5), jitter(-0.05, 0.05);
  std::vector<pbs::sdk::Pose> poses;
  poses.push_back({-10.4, 0, 0});
  for (int i = 1; i < team; ++i) poses.push_back({x(rng), y(rng), 0});
  std::vector<pbs::sdk::Vec2> opps;
  for (int i = 0; i < opponents; ++i) opps.push_back({x(rng), y(rng)});
  pbs::sdk::Vec2 ball{x(rng), y(rng)};
  std::vector<pbs::TickInput> ticks;
  for (int k = 0; k < count; ++k) {
    pbs::TickInput in;
    in.time_s = 0.04 * k;
    for (int i = 0; i < team; ++i) {
      pbs::RobotReport r;
      r.robot_id = i + 1;
      r.time_s = in.time_s;
      poses[static_cast<std::size_t>(i)].x += jitter(rng);
      r.pose = poses[static_cast<std::size_t>(i)];
      r.ball.seen = true;
      r.ball.confidence = 0.8;
      r.ball.relative = ball - r.pose.position();
      r.ball.held = (i == 2 && k % 50 < 25);  // possession changes every second
      for (const auto& o : opps) r.opponents.push_back({o - r.pose.position(), 0.9});
      in.reports.push_back(r);
    }
    ball.x += jitter(rng);
    ticks.push_back(std::move(in));
  }
  return ticks;
}

void BM_Tick(benchmark::State& state) {
  const int team = static_cast<int>(state.range(0));
  const int opps = static_cast<int>(state.range(1));
  pbs::StrategyConfig config =
      pbs::LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  config.cell_m = static_cast<double>(state.range(2)) / 100.0;
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::Strategy strategy(config, host);
  const auto ticks = Ticks(team, opps, 200, 11);
  std::vector<double> times;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& d = strategy.Tick(ticks[k++ % ticks.size()]);
    times.push_back(d.timing.total);
    benchmark::DoNotOptimize(d.robots.data());
  }
  state.counters["p50_us"] = pbs::Percentile(times, 0.50);
  state.counters["p99_us"] = pbs::Percentile(times, 0.99);
}
BENCHMARK(BM_Tick)
    ->Args({5, 5, 10})
    ->Args({11, 11, 10})
    ->Args({5, 5, 5})
    ->Unit(benchmark::kMicrosecond);

// Strategy::MapOf for the GUI: mode 0 copies the tick's map; mode 1 composes another player
// state's map; mode 2 does that and then the tick's map, which composes every robot's map again.
void BM_MapOf(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  pbs::StrategyConfig config =
      pbs::LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::Strategy strategy(config, host);
  const auto ticks = Ticks(5, 5, 1, 11);
  const pbs::Decision& d = strategy.Tick(ticks[0]);
  const int id = d.robots[1].id;
  const std::string other =
      strategy.player_tree().tree()->leaves()[0].name == d.robots[1].player_state
          ? strategy.player_tree().tree()->leaves()[1].name
          : strategy.player_tree().tree()->leaves()[0].name;
  pbs::MapSnapshot snap;
  if (!strategy.MapOf(id, "", snap)) {
    state.SkipWithError("robot has no map");
    return;
  }
  for (auto _ : state) {
    if (mode >= 1) strategy.MapOf(id, other, snap);
    if (mode != 1) strategy.MapOf(id, "", snap);
    benchmark::DoNotOptimize(snap.values.data());
  }
}
BENCHMARK(BM_MapOf)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
