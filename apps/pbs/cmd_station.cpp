#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"

namespace pbs::app {

int RunStation(const Args& args) {
  ArgParser p("pbs station", "The base station loop without a window: loads the network config, connects to the RefBox, runs the strategy tick on what the robots report and sends their commands.", "[--network FILE] [--config FILE] [--refbox HOST:PORT] [--log FILE] [--json]");
  p.Option("--config", "FILE", "strategy config").Option("--network", "FILE", "network config").Switch("--json", "print JSON for machines").Positionals(0, 1);
  if (!p.Parse(args)) return 0;
  throw Error("this build of pbs does not include the robot link yet (see docs/roadmap.md)");
}

}  // namespace pbs::app
