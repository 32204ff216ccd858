#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/sim/match.h"
#include "pbs/sim/opponents.h"

namespace pbs::app {

namespace {

/// A yardstick team's name (sim/include/pbs/sim/opponents.h), "pbs" (self-play with our config)
/// or a strategy config file.
sim::OpponentKind ParseOpponent(const std::string& v, std::string* config_path) {
  if (v.empty()) return sim::OpponentKind::kPbs;
  if (const auto kind = sim::OpponentKindFromName(v)) return *kind;
  if (std::filesystem::exists(v)) {
    *config_path = v;
    return sim::OpponentKind::kPbs;
  }
  throw UsageError("--opponent: '" + v +
                   "' is neither ball-chaser, static, zone, press, pbs nor a strategy config file" +
                   DidYouMean(v, sim::OpponentKindNames()));
}

// The two-sided 95 % quantile of Student's t with `df` degrees of freedom (1.96 from 30 on).
double T95(long df) {
  static const double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                              2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                              2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045};
  return df >= 1 && df <= 29 ? kT[df - 1] : 1.96;
}

}  // namespace

int RunMatch(const Args& args) {
  ArgParser p("pbs match",
              "Plays a headless simulated match (5 v 5, two halves, automatic referee) as fast "
              "as the machine allows, and prints the score and statistics.",
              "[--config FILE] [--opponent pbs|ball-chaser|static|zone|press|CONFIG] [--seed N] "
              "[--duration SECONDS] [--half SECONDS] [--matches N] [--codec native|lar-text] "
              "[--threads 1|2] [--log FILE] [--json]");
  p.Option("--config", "FILE", "our strategy config (default: the shipped one)")
      .Option("--opponent", "KIND",
              "pbs (the shipped strategy config, default), ball-chaser, static, zone, press, or "
              "a strategy config file")
      .Option("--seed", "N", "random seed (default 1); --matches plays seed, seed+1, ...")
      .Option("--duration", "SECONDS", "simulated time of the whole match (default 1200)")
      .Option("--half", "SECONDS", "one half (default: half the duration)")
      .Option("--matches", "N", "play N seeded matches and print the totals (default 1)")
      .Option("--codec", "NAME", "robot-link codec between our robots and our strategy")
      .Option("--threads", "N",
              "1 or 2: in self-play, 2 ticks the two teams' strategies side by side, the same "
              "match in less wall time (default: 2 on a machine with two cores or more)")
      .Option("--log", "FILE", "record the match (one match only)")
      .Switch("--json", "print JSON for machines")
      .Epilog(
          "A PBS team is named by its config: the config's \"name\" key, else its file name\n"
          "without .json ('shipped' for the shipped config). So 'pbs match --config mine.json'\n"
          "plays mine against shipped: an A/B comparison in one command; with --matches N the\n"
          "totals end with the mean goal difference per match and its 95% confidence\n"
          "interval over the N seeds ('pbs match --config A.json --opponent B.json --matches\n"
          "20'). Statistics are defined in docs/simulator.md (\"Match statistics\").");
  if (!p.Parse(args)) return 0;

  sim::MatchOptions o;
  o.seed = static_cast<std::uint32_t>(p.Integer("--seed", 1, 0, 0xFFFFFFFFL));
  o.duration_s = p.Number("--duration", 1200, 1, 1e6, "simulated seconds");
  o.half_s = p.Number("--half", 0, 0, o.duration_s, "seconds (at most the duration)");
  o.codec = p.Value("--codec", "native");
  if (o.codec != "native" && o.codec != "lar-text")
    throw UsageError("--codec: expected native or lar-text, not '" + o.codec + "'" +
                     DidYouMean(o.codec, {"native", "lar-text"}));
  const long matches = p.Integer("--matches", 1, 1, 100000);
  o.team_threads =
      p.Integer("--threads", std::thread::hardware_concurrency() >= 2 ? 2 : 1, 1, 2) == 2;
  if (p.Has("--log") && matches != 1) throw UsageError("--log records one match: drop --matches");
  std::string opponent_config;
  o.opponent = ParseOpponent(p.Value("--opponent"), &opponent_config);

  o.ours = LoadStrategyConfigOrDefault(p.Value("--config"));
  // The opponent "pbs" plays the shipped config, whatever --config gives ours: a user's config
  // is measured against the defaults, not against itself.
  const bool self_play = opponent_config.empty() && !p.Has("--config");
  o.theirs = self_play                 ? o.ours
             : opponent_config.empty() ? LoadStrategyConfigOrDefault("")
                                       : LoadStrategyConfigOrDefault(opponent_config);
  o.names[0] = StrategyConfigName(o.ours);
  if (o.opponent == sim::OpponentKind::kPbs) o.names[1] = StrategyConfigName(o.theirs);
  PluginHost ours, theirs_host;
  PreparePluginHost(ours, o.ours);
  PluginHost* theirs = &ours;
  if (!self_play && o.opponent == sim::OpponentKind::kPbs) {
    PreparePluginHost(theirs_host, o.theirs);
    theirs = &theirs_host;
  }

  std::unique_ptr<Recorder> recorder;
  if (p.Has("--log")) {
    RecorderOptions ro;
    ro.path = p.Value("--log");
    LogHeader header =
        MakeLogHeader(p.Value("--config"), "", "pbs match --seed " + std::to_string(o.seed));
    // The match's in-memory link config, so that `pbs replay --config` and the GUI's replay
    // decode the recorded packets through the same link and codec.
    header.network_config_text = link::MatchNetworkJson(o.codec).dump(2);
    recorder = std::make_unique<Recorder>(ro, header);
    o.recorder = recorder.get();
  }

  const bool json = p.Has("--json");
  Json all = Json::array();
  int wins = 0, draws = 0, losses = 0, goals_for = 0, goals_against = 0;
  std::vector<double> differences;  // per match, ours minus theirs
  double wall_s = 0, sim_s = 0;
  for (long m = 0; m < matches; ++m) {
    sim::MatchOptions om = o;
    om.seed = o.seed + static_cast<std::uint32_t>(m);
    sim::Match match(om, ours, *theirs);
    match.Run();
    const sim::MatchStats& s = match.stats();
    const int gf = s.teams[0].goals, ga = s.teams[1].goals;
    goals_for += gf;
    goals_against += ga;
    wins += gf > ga;
    draws += gf == ga;
    losses += gf < ga;
    differences.push_back(gf - ga);
    wall_s += s.wall_s;
    sim_s += s.sim_s;
    if (json)
      all.push_back(sim::MatchStatsToJson(s, om));
    else if (matches == 1)
      std::cout << sim::FormatMatchStats(s, om);
    else
      std::cout << "seed " << om.seed << ": " << sim::TeamName(om, 0) << " " << gf << " : " << ga
                << " " << sim::TeamName(om, 1) << "\n"
                << std::flush;
  }
  if (recorder) {
    recorder->Flush();
    // A taken name gets -2, -3, ...: say which file the match went to.
    std::cerr << "pbs match: recorded " << recorder->path() << "\n";
  }
  const double rtf = wall_s > 0 ? sim_s / wall_s : 0;
  // The mean goal difference per match and its 95 % confidence interval over the seeds (Student's
  // t on the per-match differences): whether A beats B, or the difference is noise.
  double mean = 0, var = 0;
  for (double d : differences) mean += d / static_cast<double>(matches);
  for (double d : differences) var += (d - mean) * (d - mean);
  const double half = matches > 1
                          ? T95(matches - 1) * std::sqrt(var / static_cast<double>(matches - 1) /
                                                         static_cast<double>(matches))
                          : 0;
  if (json) {
    if (matches == 1) {
      std::cout << all[0].dump(2) << "\n";
    } else {
      Json out = {{"matches", all},
                  {"totals",
                   {{"matches", matches},
                    {"wins", wins},
                    {"draws", draws},
                    {"losses", losses},
                    {"goals_for", goals_for},
                    {"goals_against", goals_against},
                    {"goal_difference", goals_for - goals_against},
                    {"goal_difference_per_match", mean},
                    {"goal_difference_ci95", {mean - half, mean + half}},
                    {"real_time_factor", rtf}}},
                  {"names", {sim::TeamName(o, 0), sim::TeamName(o, 1)}}};
      std::cout << out.dump(2) << "\n";
    }
  } else if (matches > 1) {
    std::cout << matches << " matches, " << sim::TeamName(o, 0) << " against "
              << sim::TeamName(o, 1) << ": " << wins << " won, " << draws << " drawn, " << losses
              << " lost; goals " << goals_for << ":" << goals_against << " (difference "
              << (goals_for - goals_against) << "); real-time factor " << rtf << "x\n";
    char ci[160];
    std::snprintf(ci, sizeof ci,
                  "goal difference per match %+.2f, 95%% confidence interval %+.2f .. %+.2f%s\n",
                  mean, mean - half, mean + half,
                  mean - half > 0   ? ": the first is stronger"
                  : mean + half < 0 ? ": the second is stronger"
                                    : ": no difference shown (play more seeds)");
    std::cout << ci;
  }
  return 0;
}

}  // namespace pbs::app
