#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"

namespace pbs::app {

int RunMatch(const Args& args) {
  ArgParser p("pbs match", "Plays a headless simulated match and prints the score and statistics.",
              "[--opponent ball-chaser|static|CONFIG] [--seed N] [--duration SECONDS] [--log FILE] [--json]");
  p.Option("--config", "FILE", "strategy config").Option("--opponent", "KIND", "the opponent team")
      .Option("--seed", "N", "random seed").Option("--duration", "SECONDS", "simulated time")
      .Option("--log", "FILE", "match log").Switch("--json", "print JSON for machines");
  if (!p.Parse(args)) return 0;
  // Until the simulator is part of PBS, a match is one strategy tick on a fixed demo situation.
  std::cerr << "pbs match: the simulator is not in this build yet; evaluating the demo situation "
               "(share/pbs/config/situations/demo.json) with pbs eval instead\n";
  Args eval_args = {ShareDir() + "/config/situations/demo.json"};
  if (p.Has("--config")) eval_args.insert(eval_args.end(), {"--config", p.Value("--config")});
  return RunEval(eval_args);
}

}  // namespace pbs::app
