#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"

namespace pbs::app {

int RunRefbox(const Args& args) {
  ArgParser p("pbs refbox", "A RefBox emulator (server) speaking the MSL protocol, scripted from a file or standard input.", "[--port N] [SCRIPT]");
  p.Option("--config", "FILE", "strategy config").Option("--network", "FILE", "network config").Switch("--json", "print JSON for machines").Positionals(0, 1);
  if (!p.Parse(args)) return 0;
  throw Error("this build of pbs does not include the RefBox emulator yet (see docs/roadmap.md)");
}

}  // namespace pbs::app
