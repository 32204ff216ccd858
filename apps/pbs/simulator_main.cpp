// `pbs-simulator`: the simulator's commands of `pbs` (`pbs match`, `pbs sim`, `pbs tune`), in the
// one executable that links Simbody; `pbs` execs it for them, so it speaks as `pbs`.
#include "dispatch.h"

int main(int argc, char** argv) {
  using pbs::app::Command;
  const std::vector<Command> commands = {
      {"match", "play a headless simulated match and print the score and statistics",
       pbs::app::RunMatch},
      {"sim", "the simulator as its own process, speaking the robots' UDP protocol",
       pbs::app::RunSim},
      {"tune", "tune heat-map weights and thresholds by self-play (CMA-ES, on every core or MPI)",
       pbs::app::RunTune},
  };
  return pbs::app::Dispatch(commands, "pbs", argc, argv);
}
