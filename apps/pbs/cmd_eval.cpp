#include <chrono>
#include <iostream>
#include <iterator>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/json.h"
#include "pbs/core/map_export.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/situation_stream.h"
#include "pbs/core/strategy.h"
#include "pbs/core/world_json.h"

namespace pbs::app {
namespace {

// A JSON Lines file of recorded situations may be long; one situation is about 1 kB.
constexpr std::size_t kMaxSituationBytes = 64u << 20;

std::string ReadInput(const std::string& path) {
  // Bounded like any file: `pbs eval /dev/zero` is refused, not read until memory runs out.
  if (path != "-") return ReadTextFile(path, kMaxSituationBytes);
  return ReadStream(std::cin, "<stdin>", kMaxSituationBytes);
}

// The maps of the last decision into `dir` (Strategy::WriteMaps: each with the world's robots,
// ball and the robot's target drawn over it); a map whose maximum is a plateau over
// kPlateauWarnShare of the field gets a warning on stderr.
void WriteMarkedMaps(Strategy& strategy, const std::string& dir, bool detail) {
  strategy.WriteMaps(dir, detail);
  const float tolerance = strategy.heat_maps().target_tolerance();
  MapSnapshot snap;
  for (const sdk::TeamRobot& t : strategy.last().world.team) {
    if (!strategy.MapOf(t.id, "", snap)) continue;
    const std::string warning = PlateauWarning(
        t.id, snap.player_state, MaxPlateauShare(snap.grid, snap.values.data(), tolerance));
    if (!warning.empty()) std::cerr << "pbs eval: warning: " << warning << "\n";
  }
}

}  // namespace

int RunEval(const Args& args) {
  ArgParser p("pbs eval", "Runs one strategy tick on a situation and prints the decision as JSON.",
              "SITUATION.json|SITUATIONS.jsonl|- [--config FILE] [--explain] [--repeat N] "
              "[--maps DIR [--maps-detail]] [--pretty] | [--config FILE] --explain-config");
  p.Option("--config", "FILE", "strategy config, layered over the shipped one (docs/formats.md)")
      .Switch("--explain-config",
              "print the effective strategy config, each key with the file it came from, and exit")
      .Switch("--explain", "add per-edge opponent influences")
      .Option("--repeat", "N", "evaluate each situation N times and add the mean tick time")
      .Option("--maps", "DIR", "write every field robot's heat map (CSV, JSON sidecar, PNG)")
      .Switch("--maps-detail", "with --maps, also each base map's weighted contribution")
      .Switch("--pretty", "indent the JSON (one decision is then several lines)")
      .Epilog(
          "The input is one situation (a JSON object) or JSON Lines (one situation per line);\n"
          "'-' reads standard input (to its end, then decides). One decision is printed per\n"
          "situation, one per line. Each situation is decided on its own (no memory of the one\n"
          "before). timing_us: each stage of the tick and the total, after an untimed warm-up\n"
          "tick; with --repeat N also mean_us (the mean total over N ticks) and repeat.")
      .Positionals(0, 1);
  if (!p.Parse(args)) return 0;
  if (p.Has("--explain-config")) {
    if (!p.positionals().empty())
      throw UsageError("pbs eval: --explain-config takes no situation (it decides nothing)");
    std::cout << ExplainStrategyConfig(LoadStrategyConfigOrDefault(p.Value("--config")));
    return 0;
  }
  if (p.positionals().empty())
    throw UsageError(
        "pbs eval: missing argument (usage: pbs eval SITUATION.json|"
        "SITUATIONS.jsonl|- [FLAGS...]; see pbs eval --help)");
  const long repeat = p.Integer("--repeat", 1);
  if (repeat < 1 || repeat > 1000000)
    throw UsageError(
        "pbs eval: --repeat expects a count of at least 1 (and at most 1000000), got " +
        p.Value("--repeat"));
  const bool explain = p.Has("--explain");
  const int indent = p.Has("--pretty") ? 2 : -1;

  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  Strategy strategy(config, host);
  const std::string maps_dir = p.Value("--maps");
  if (p.Has("--maps-detail") && maps_dir.empty())
    throw UsageError("pbs eval: --maps-detail needs --maps DIR");

  const std::string path = p.positionals()[0];
  const std::string label = path == "-" ? "<stdin>" : path;
  ForEachSituation(ReadInput(path), label, [&](const Json& situation, const std::string& where) {
    const sdk::World world = WorldFromSituation(situation, where, config.field);
    // Each situation is a snapshot of its own: no memory (hysteresis, timers, RefBox state)
    // carries over from the one before, so a line of a JSON Lines file decides as it would alone.
    // The first tick in a process binds the plugins' symbols and grows every buffer (a few
    // hundred microseconds, once); a station never times its first tick, so neither does eval.
    strategy.Reset();
    strategy.Decide(world);
    strategy.Reset();
    const Decision& decision = strategy.Decide(world);
    Json out = DecisionToJson(decision, strategy, explain);
    if (repeat > 1) {
      double sum = 0;
      for (long i = 0; i < repeat; ++i) {
        strategy.Reset();
        sum += strategy.Decide(world).timing.total;
      }
      out["timing_us"]["mean_us"] = sum / static_cast<double>(repeat);
      out["timing_us"]["repeat"] = repeat;
      strategy.Reset();
      strategy.Decide(world);
    }
    if (!maps_dir.empty()) WriteMarkedMaps(strategy, maps_dir, p.Has("--maps-detail"));
    std::cout << out.dump(indent) << "\n";
  });
  return 0;
}

}  // namespace pbs::app
