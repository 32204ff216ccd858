// The play generator (graph + best play + alternative) per tick, for 5 v 5, 8 v 8 and 11 v 11,
// on fixed random situations (a fixed seed, cycled through so branch predictors see variety).
// SPEC.md target: <= 5 us for 5 v 5 on one core. Figures go to docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <random>

#include "pbs/core/config.h"
#include "pbs/core/play.h"
#include "pbs/core/plugin_host.h"

namespace {

std::vector<pbs::sdk::World> Situations(int team, int opponents, int count) {
  std::mt19937 rng(static_cast<unsigned>(42 + team * 100 + opponents));
  const pbs::sdk::Field field;
  std::uniform_real_distribution<double> x(-field.half_length(), field.half_length());
  std::uniform_real_distribution<double> y(-field.half_width(), field.half_width());
  std::vector<pbs::sdk::World> worlds;
  for (int s = 0; s < count; ++s) {
    pbs::sdk::World w;
    for (int i = 0; i < team; ++i) {
      pbs::sdk::TeamRobot r;
      r.id = i + 1;
      r.pose = {x(rng), y(rng), 0};
      w.team.push_back(r);
    }
    for (int i = 0; i < opponents; ++i) w.opponents.push_back({{x(rng), y(rng)}, {}, 1});
    w.ball.owner = pbs::sdk::BallOwner::kOurs;
    w.ball.owner_id = std::uniform_int_distribution<int>(1, team)(rng);
    worlds.push_back(std::move(w));
  }
  return worlds;
}

void BM_PlayGenerator(benchmark::State& state, const char* goal_formula) {
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::StrategyConfig config;
  config.goal_formula = goal_formula;
  pbs::PlayGenerator generator(pbs::CreatePlayFormulas(host, config));
  const int n = static_cast<int>(state.range(0));
  const auto worlds = Situations(n, n, 64);
  std::size_t i = 0;
  double probability = 0;
  for (auto _ : state) {
    const pbs::sdk::PlaySummary& play = generator.Generate(worlds[i], config.field);
    probability += play.probability;
    benchmark::DoNotOptimize(probability);
    i = (i + 1) % worlds.size();
  }
  state.SetLabel(std::to_string(n) + " v " + std::to_string(n) + ", " + goal_formula);
}

BENCHMARK_CAPTURE(BM_PlayGenerator, goal_probability, "goal_probability")->Arg(5)->Arg(8)->Arg(11);
BENCHMARK_CAPTURE(BM_PlayGenerator, goal_open_angle, "goal_open_angle")->Arg(5)->Arg(11);

}  // namespace

BENCHMARK_MAIN();
