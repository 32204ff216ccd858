// `pbs`: the base station's command line. The simulator's commands (match, sim, tune) are listed
// here but run by pbs-simulator, the one executable that links Simbody (commands.h).
#include "dispatch.h"

int main(int argc, char** argv) {
  using pbs::app::Command;
  const std::vector<Command> commands = {
      {"match", "play a headless simulated match and print the score and statistics", nullptr},
      {"eval", "run one strategy tick on a situation and print the decision as JSON",
       pbs::app::RunEval},
      {"station", "the base station loop without a window: robots over UDP or the simulator",
       pbs::app::RunStation},
      {"sim", "the simulator as its own process, speaking the robots' UDP protocol", nullptr},
      {"tune", "tune heat-map weights and thresholds by self-play (CMA-ES, on every core or MPI)",
       nullptr},
      {"refbox", "a RefBox emulator (server), scripted from a file or standard input",
       pbs::app::RunRefbox},
      {"replay", "play a match log back; with --config, re-run the strategy on its inputs",
       pbs::app::RunReplay},
      {"log", "look into match logs: 'pbs log stats LOG' for per-robot link statistics",
       pbs::app::RunLog},
      {"calibrate", "fit the probability formulae to what happened in match logs",
       pbs::app::RunCalibrate},
      {"plugins", "every plugin found, with its parameters, defaults, ranges and units",
       pbs::app::RunPlugins},
      {"vision", "a robot's cameras over gRPC: list them, or grab one frame as PNG or JPEG",
       pbs::app::RunVision},
  };
  return pbs::app::Dispatch(commands, "pbs", argc, argv);
}
