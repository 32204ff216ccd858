// `pbs`: the base station's command line. Dispatches to one subcommand; turns every error into
// one line on stderr (exit 2 for a bad command line, 1 for anything else).
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "pbs/core/error.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const pbs::app::Args&);
};

const Command kCommands[] = {
    {"match", "play a headless simulated match and print the score and statistics",
     pbs::app::RunMatch},
    {"eval", "run one strategy tick on a situation and print the decision as JSON",
     pbs::app::RunEval},
    {"station", "the base station loop without a window: robots over UDP or the simulator",
     pbs::app::RunStation},
    {"sim", "the simulator as its own process, speaking the robots' UDP protocol",
     pbs::app::RunSim},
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

void PrintHelp() {
  std::cout << "usage: pbs COMMAND [FLAGS...]\n\n"
               "PBS, the Probability-Based Strategy base station for RoboCup MSL robots.\n\n"
               "commands:\n";
  for (const auto& c : kCommands) {
    std::string name = c.name;
    name.resize(10, ' ');
    std::cout << "  " << name << c.summary << "\n";
  }
  std::cout << "\n'pbs COMMAND --help' explains one command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) must stop the log, not the match: with SIGXFSZ ignored a write
  // past it fails with EFBIG, which the recorder turns into "logging stopped".
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintHelp();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "pbs " << PBS_VERSION << "\n";
    return 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  std::vector<std::string> names;
  for (const auto& c : kCommands) names.push_back(c.name);
  try {
    for (const auto& c : kCommands)
      if (name == c.name) return c.run(args);
    throw pbs::UsageError("pbs: unknown command '" + name + "'" + pbs::DidYouMean(name, names) +
                          " (see pbs --help)");
  } catch (const pbs::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const pbs::Error& e) {
    // A bad file (config, manifest, situation, log) is the user's to fix, like a bad flag.
    std::cerr << "pbs " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pbs " << name << ": " << e.what() << "\n";
    return 1;
  }
}
