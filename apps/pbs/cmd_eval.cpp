#include <chrono>
#include <iostream>
#include <iterator>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/play.h"
#include "pbs/core/play_json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/situation_stream.h"
#include "pbs/core/eval_maps.h"
#include "pbs/core/world_json.h"

namespace pbs::app {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

std::string ReadInput(const std::string& path) {
  if (path != "-") return ReadTextFile(path);
  return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
}

}  // namespace

int RunEval(const Args& args) {
  ArgParser p(
      "pbs eval", "Runs one strategy tick on a situation and prints the decision as JSON.",
      "SITUATION.json|SITUATIONS.jsonl|- [--config FILE] [--explain] [--repeat N] [--pretty]");
  p.Option("--config", "FILE", "strategy config")
      .Switch("--explain", "add per-edge opponent influences")
      .Option("--repeat", "N", "evaluate each situation N times and add the mean tick time")
      .Option("--maps", "DIR", "write every field robot's heat map (CSV, JSON sidecar, PNG)")
      .Switch("--maps-detail", "with --maps, also each base map's weighted contribution")
      .Switch("--pretty", "indent the JSON (one decision is then several lines)")
      .Epilog(
          "The input is one situation (a JSON object) or JSON Lines (one situation per line);\n"
          "'-' reads standard input (to its end, then decides). One decision is printed per\n"
          "situation, one per line. timing_us: play (one run after an untimed warm-up run),\n"
          "total (situation to decision), with --repeat also mean_us and repeat.")
      .Positionals(1, 1);
  if (!p.Parse(args)) return 0;
  const long repeat = p.Integer("--repeat", 1);
  if (repeat < 1)
    throw UsageError("pbs eval: --repeat expects a count of at least 1, got " +
                     p.Value("--repeat"));
  const bool explain = p.Has("--explain");
  const int indent = p.Has("--pretty") ? 2 : -1;

  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  PlayGenerator generator(CreatePlayFormulas(host, config));

  const std::string path = p.positionals()[0];
  const std::string label = path == "-" ? "<stdin>" : path;
  ForEachSituation(ReadInput(path), label, [&](const Json& situation, const std::string& where) {
    const Clock::time_point start = Clock::now();
    const sdk::World world = WorldFromSituation(situation, where, config.field);
    // The first call in a process binds the plugins' symbols and grows the buffers (some
    // 100 us, once); a station never times its first tick, so neither does eval.
    generator.Generate(world, config.field);
    const Clock::time_point play_start = Clock::now();
    generator.Generate(world, config.field);
    const double play_us = MicrosecondsSince(play_start);
    Json decision = Json::object();
    AddPlayToDecision(generator, world, explain, decision);
    decision["robots"] = EvalMaps(config, host, world, {p.Value("--maps"), p.Has("--maps-detail")});
    Json timing{{"play", play_us}, {"total", MicrosecondsSince(start)}};
    if (repeat > 1) {
      // The tick, for now, is the play generator; the mean is over `repeat` fresh runs.
      const Clock::time_point loop = Clock::now();
      for (long i = 0; i < repeat; ++i) generator.Generate(world, config.field);
      timing["mean_us"] = MicrosecondsSince(loop) / static_cast<double>(repeat);
      timing["repeat"] = repeat;
    }
    decision["timing_us"] = std::move(timing);
    std::cout << decision.dump(indent) << "\n";
  });
  return 0;
}

}  // namespace pbs::app
