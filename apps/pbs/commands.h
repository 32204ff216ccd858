// The subcommands of `pbs`. Each lives in its own cmd_<name>.cpp, takes the arguments after its
// name, and returns the exit status; errors are thrown (pbs::UsageError and pbs::Error exit 2,
// anything else 1). The simulator's commands (match, sim) are built into `pbs-simulator`, the
// only executable that links Simbody: `pbs` hands them over to it (dispatch.h), so the base
// station (`pbs station`) never loads the simulator.
#pragma once

#include <string>
#include <vector>

namespace pbs::app {

using Args = std::vector<std::string>;

int RunPlugins(const Args& args);
int RunEval(const Args& args);
int RunStation(const Args& args);
int RunRefbox(const Args& args);
int RunReplay(const Args& args);
int RunLog(const Args& args);
int RunVision(const Args& args);
int RunCalibrate(const Args& args);
// In pbs-simulator only:
int RunMatch(const Args& args);
int RunSim(const Args& args);
int RunTune(const Args& args);

}  // namespace pbs::app
