#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"

namespace pbs::app {

int RunSim(const Args& args) {
  ArgParser p("pbs sim", "The simulator as its own process, in real time, speaking the robots' UDP protocol.", "[--network FILE] [--seed N] [--opponent KIND]");
  p.Option("--config", "FILE", "strategy config").Option("--network", "FILE", "network config").Switch("--json", "print JSON for machines").Positionals(0, 1);
  if (!p.Parse(args)) return 0;
  throw Error("this build of pbs does not include the simulator yet (see docs/roadmap.md)");
}

}  // namespace pbs::app
