// The command line of `pbs` and `pbs-simulator`: one table of subcommands each, and one way of
// running them (help, --version, did-you-mean, every error turned into one line on stderr with
// exit 2 for a bad command line or file and 1 for anything else).
#pragma once

#include <string>
#include <vector>

#include "commands.h"

namespace pbs::app {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args&);  ///< null: the command is pbs-simulator's (see RunInSimulator)
};

/// The executable next to this one that runs the simulator's commands.
inline constexpr const char* kSimulatorProgram = "pbs-simulator";

/// Runs the command `argv[1]` names from `commands`; `program` is how messages call us ("pbs").
/// A command whose `run` is null is handed to pbs-simulator (RunInSimulator).
int Dispatch(const std::vector<Command>& commands, const char* program, int argc, char** argv);

/// Replaces this process with `<folder of this executable>/pbs-simulator COMMAND ARGS...`
/// (exec: the same process id, standard streams, signals and exit status). Returns only by
/// throwing, when it cannot.
[[noreturn]] void RunInSimulator(const std::string& command, const Args& args);

}  // namespace pbs::app
