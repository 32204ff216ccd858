#include <filesystem>
#include <iostream>
#include <memory>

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

}  // namespace

int RunMatch(const Args& args) {
  ArgParser p("pbs match",
              "Plays a headless simulated match (5 v 5, two halves, automatic referee) as fast "
              "as the machine allows, and prints the score and statistics.",
              "[--config FILE] [--opponent pbs|ball-chaser|static|zone|press|CONFIG] [--seed N] "
              "[--duration SECONDS] [--half SECONDS] [--matches N] [--codec native|lar-text] "
              "[--log FILE] [--json]");
  p.Option("--config", "FILE", "our strategy config (default: the built-in one)")
      .Option("--opponent", "KIND",
              "pbs (self-play, default), ball-chaser, static, zone, press, or a strategy "
              "config file")
      .Option("--seed", "N", "random seed (default 1); --matches plays seed, seed+1, ...")
      .Option("--duration", "SECONDS", "simulated time of the whole match (default 1200)")
      .Option("--half", "SECONDS", "one half (default: half the duration)")
      .Option("--matches", "N", "play N seeded matches and print the totals (default 1)")
      .Option("--codec", "NAME", "robot-link codec between our robots and our strategy")
      .Option("--log", "FILE", "record the match (one match only)")
      .Switch("--json", "print JSON for machines")
      .Epilog("Statistics are defined in docs/simulator.md (\"Match statistics\").");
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
  if (p.Has("--log") && matches != 1) throw UsageError("--log records one match: drop --matches");
  std::string opponent_config;
  o.opponent = ParseOpponent(p.Value("--opponent"), &opponent_config);

  o.ours = LoadStrategyConfigOrDefault(p.Value("--config"));
  o.theirs = opponent_config.empty() ? o.ours : LoadStrategyConfig(opponent_config);
  PluginHost ours, theirs_host;
  PreparePluginHost(ours, o.ours);
  PluginHost* theirs = &ours;
  if (!opponent_config.empty()) {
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
    wall_s += s.wall_s;
    sim_s += s.sim_s;
    if (json)
      all.push_back(sim::MatchStatsToJson(s, om));
    else if (matches == 1)
      std::cout << sim::FormatMatchStats(s, om);
    else
      std::cout << "seed " << om.seed << ": PBS " << gf << " : " << ga << " "
                << sim::ToString(om.opponent) << "\n"
                << std::flush;
  }
  if (recorder) recorder->Flush();
  const double rtf = wall_s > 0 ? sim_s / wall_s : 0;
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
                    {"real_time_factor", rtf}}}};
      std::cout << out.dump(2) << "\n";
    }
  } else if (matches > 1) {
    std::cout << matches << " matches against " << sim::ToString(o.opponent) << ": " << wins
              << " won, " << draws << " drawn, " << losses << " lost; goals " << goals_for << ":"
              << goals_against << " (difference " << (goals_for - goals_against)
              << "); real-time factor " << rtf << "x\n";
  }
  return 0;
}

}  // namespace pbs::app
