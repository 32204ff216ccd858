// `pbs log SUBCOMMAND`: looking into match logs. `stats` prints the per-robot link statistics.
#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/log_stats.h"
#include "pbs/core/recorder.h"

namespace pbs::app {

namespace {

int RunLogStats(const Args& args) {
  ArgParser p("pbs log stats",
              "Per-robot link statistics of a match log: packets, rate, longest gap, gaps, loss.",
              "LOG [--json] [--rate HZ] [--gap-ms MS]");
  p.Switch("--json", "print JSON for machines")
      .Option("--rate", "HZ", "the rate robots send at, for the loss estimate (default 25)")
      .Option("--gap-ms", "MS", "a silence longer than this is a gap (default 100)")
      .Positionals(1, 1)
      .Epilog(
          "Loss is estimated from the received rate; counting it from sequence numbers needs\n"
          "the codec that decodes the packets (not in this build yet). 'dropped' counts the\n"
          "datagrams the link refused (the log's drops records); 'out of world' is the time a\n"
          "robot was missing from the strategy's world (its decision records).");
  if (!p.Parse(args)) return 0;
  LogStatsOptions options;
  options.expected_rate_hz = p.Number("--rate", 25, 0.1, 1000, "a rate in Hz");
  options.gap_threshold_s = p.Number("--gap-ms", 100, 1, 1e6, "milliseconds") / 1000.0;
  LogReader reader(p.positionals()[0]);
  const LogStats stats = ComputeLogStats(reader, options);
  if (p.Has("--json"))
    std::cout << LogStatsToJson(stats, options).dump() << "\n";
  else
    std::cout << FormatLogStats(stats, options);
  return 0;
}

struct Sub {
  const char* name;
  const char* summary;
  int (*run)(const Args&);
};

const Sub kSubs[] = {
    {"stats", "per-robot packets, rate, longest gap, gaps and loss of a log", RunLogStats},
};

}  // namespace

int RunLog(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: pbs log SUBCOMMAND LOG [FLAGS...]\n\nLooks into match logs.\n\n"
                 "subcommands:\n";
    for (const auto& s : kSubs) std::cout << "  " << s.name << "     " << s.summary << "\n";
    return args.empty() ? 2 : 0;
  }
  std::vector<std::string> names;
  for (const auto& s : kSubs) {
    names.push_back(s.name);
    if (args[0] == s.name) return s.run(Args(args.begin() + 1, args.end()));
  }
  throw UsageError("pbs log: unknown subcommand '" + args[0] + "'" + DidYouMean(args[0], names) +
                   " (see pbs log --help)");
}

}  // namespace pbs::app
