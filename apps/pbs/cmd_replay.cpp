#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"

namespace pbs::app {

int RunReplay(const Args& args) {
  ArgParser p("pbs replay", "Plays a match log back without a window and prints the decisions; with --config, re-runs the strategy on the recorded inputs and reports where the decisions differ.", "LOG [--config FILE] [--json]");
  p.Option("--config", "FILE", "strategy config").Option("--network", "FILE", "network config").Switch("--json", "print JSON for machines").Positionals(0, 1);
  if (!p.Parse(args)) return 0;
  throw Error("this build of pbs does not include the match recorder yet (see docs/roadmap.md)");
}

}  // namespace pbs::app
