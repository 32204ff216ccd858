#include "dispatch.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"

namespace pbs::app {
namespace {

void PrintHelp(const std::vector<Command>& commands, const char* program) {
  std::cout << "usage: " << program
            << " COMMAND [FLAGS...]\n\n"
               "PBS, the Probability-Based Strategy base station for RoboCup MSL robots.\n\n"
               "commands:\n";
  for (const auto& c : commands) {
    std::string name = c.name;
    name.resize(10, ' ');
    std::cout << "  " << name << c.summary << "\n";
  }
  std::cout << "\n'" << program << " COMMAND --help' explains one command.\n";
}

}  // namespace

void RunInSimulator(const std::string& command, const Args& args) {
  const std::string path = ExecutableDir() + "/" + kSimulatorProgram;
  std::vector<std::string> words{path, command};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(path.c_str(), argv.data());
  throw std::runtime_error("cannot run the simulator " + path + ": " + std::strerror(errno));
}

int Dispatch(const std::vector<Command>& commands, const char* program, int argc, char** argv) {
  // A file-size limit (ulimit -f) must stop the log, not the match: with SIGXFSZ ignored a write
  // past it fails with EFBIG, which the recorder turns into "logging stopped".
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintHelp(commands, program);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << program << " " << PBS_VERSION << "\n";
    return 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.name);
  try {
    for (const auto& c : commands)
      if (name == c.name) {
        if (!c.run) RunInSimulator(name, args);
        return c.run(args);
      }
    throw UsageError(std::string(program) + ": unknown command '" + name + "'" +
                     DidYouMean(name, names) + " (see " + program + " --help)");
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const Error& e) {
    // A bad file (config, manifest, situation, log) is the user's to fix, like a bad flag.
    std::cerr << program << " " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << " " << name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace pbs::app
