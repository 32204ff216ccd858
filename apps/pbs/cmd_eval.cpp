#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/eval_maps.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/world_json.h"

namespace pbs::app {

int RunEval(const Args& args) {
  ArgParser p("pbs eval", "Runs one strategy tick on a situation and prints the decision as JSON.",
              "SITUATION.json|- [--config FILE] [--explain] [--repeat N]");
  p.Option("--config", "FILE", "strategy config").Switch("--explain", "add per-edge opponent influences")
      .Option("--repeat", "N", "evaluate each situation N times and add the mean tick time")
      .Option("--maps", "DIR", "write every field robot's heat map (CSV, JSON sidecar, PNG)")
      .Switch("--maps-detail", "with --maps, also each base map's weighted contribution")
      .Positionals(1, 1);
  if (!p.Parse(args)) return 0;
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  const std::string path = p.positionals()[0];
  const Json doc = LoadJsonFile(path);
  const sdk::World world = WorldFromSituation(doc, path, config.field);
  PluginHost host;
  PreparePluginHost(host, config);
  const Json robots = EvalMaps(config, host, world, {p.Value("--maps"), p.Has("--maps-detail")});
  std::cout << Json{{"world", SituationToJson(world)}, {"robots", robots}}.dump() << "\n";
  return 0;
}

}  // namespace pbs::app
