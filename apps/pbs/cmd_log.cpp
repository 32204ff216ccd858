// `pbs log SUBCOMMAND`: looking into match logs. `stats` prints the per-robot link statistics,
// `analyse` the study of how the team played (pbs/core/log_analysis.h).
#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/log_analysis.h"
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
          "'loss' is estimated from the received rate. 'seq loss' counts the sequence numbers\n"
          "never received, from the reports decoded with the codec the log's header names (its\n"
          "network config); a log without one (written by hand, or by a build before headers\n"
          "kept it) has the rate estimate only. 'dropped' counts the datagrams the link refused\n"
          "(the log's drops records); 'out of world' is the time a robot was missing from the\n"
          "strategy's world (its decision records).");
  if (!p.Parse(args)) return 0;
  LogStatsOptions options;
  options.expected_rate_hz = p.Number("--rate", 25, 0.1, 1000, "a rate in Hz");
  options.gap_threshold_s = p.Number("--gap-ms", 100, 1, 1e6, "milliseconds") / 1000.0;
  LogReader reader(p.positionals()[0]);
  UseHeaderCodec(reader.header(), options);
  const LogStats stats = ComputeLogStats(reader, options);
  if (p.Has("--json"))
    std::cout << LogStatsToJson(stats, options).dump() << "\n";
  else
    std::cout << FormatLogStats(stats, options);
  return 0;
}

int RunLogAnalyse(const Args& args) {
  ArgParser p("pbs log analyse",
              "How the team played, from its match logs: goals with where and how the ball was "
              "won or lost, possessions, passes, clearances, shots, loose balls, oscillation.",
              "LOG... [--json] [--png FILE] [--kick-speed M_S] [--flip-ms MS]");
  p.Switch("--json", "print JSON for machines")
      .Option("--png", "FILE", "also draw where the goals came from (red conceded, blue scored)")
      .Option("--kick-speed", "M_S",
              "a ball leaving its holder this fast was kicked, slower it was lost (default 1.5)")
      .Option("--flip-ms", "MS", "a skill changed back within this is a flip (default 80)")
      .Positionals(1, 100000)
      .Epilog(
          "Several logs add up (a series of matches). Figures are what the base station's\n"
          "decision records hold, per tick; definitions in docs/strategy-strength.md.");
  if (!p.Parse(args)) return 0;
  LogAnalysisOptions options;
  options.kick_speed_m_s = p.Number("--kick-speed", options.kick_speed_m_s);
  options.flip_window_s = p.Number("--flip-ms", options.flip_window_s * 1000) / 1000.0;
  if (!(options.kick_speed_m_s > 0))
    throw UsageError("pbs log analyse: --kick-speed expects a speed > 0 m/s");
  if (!(options.flip_window_s > 0))
    throw UsageError("pbs log analyse: --flip-ms expects a time > 0 ms");
  LogAnalysis analysis;
  for (const std::string& path : p.positionals()) {
    LogReader reader(path);
    AnalyseLog(reader, options, analysis);
  }
  if (p.Has("--png")) WriteGoalMapPng(analysis, p.Value("--png"));
  if (p.Has("--json"))
    std::cout << LogAnalysisToJson(analysis).dump(2) << "\n";
  else
    std::cout << FormatLogAnalysis(analysis);
  return 0;
}

struct Sub {
  const char* name;
  const char* summary;
  int (*run)(const Args&);
};

const Sub kSubs[] = {
    {"stats", "per-robot packets, rate, longest gap, gaps and loss of a log", RunLogStats},
    {"analyse", "goals, possessions, passes, clearances and oscillation of logs", RunLogAnalyse},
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
