// A whole simulated match, headless and as fast as the machine allows (SPEC "Simulator",
// `pbs match`, seed chapter 6): the world, both teams' perception and robot-side skills, our
// strategy (team 0) behind the robot link's codec over the in-memory transport (reports encoded
// by the simulated robots and decoded by the base station's RobotLink, commands the other way),
// the opponent (team 1: PBS with its own config, the ball chaser or a static team) in-process,
// the automatic referee whose calls reach each team as RefBox protocol messages, an optional
// recorder, and the statistics. Time is simulated: nothing sleeps. The GUI drives it tick by
// tick with Tick(); `pbs match` calls Run().
//
// Not for real time or UDP (`pbs sim` runs the world against a base station over the network),
// nor for the physics (sim_world.h) or the referee's rules (referee.h).
//
// @code
//   pbs::PluginHost ours, theirs;  // prepared for each config (PreparePluginHost)
//   pbs::sim::MatchOptions o;
//   o.ours = o.theirs = pbs::LoadStrategyConfigOrDefault("");
//   pbs::sim::Match match(o, ours, theirs);
//   match.Run();
//   std::cout << match.stats().goals[0] << ":" << match.stats().goals[1];
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/json.h"
#include "pbs/sim/referee.h"
#include "pbs/sim/sim_world.h"

namespace pbs {
namespace link {
class RobotLink;
}
struct RobotReport;
class PluginHost;
class Recorder;
class Strategy;
struct Decision;
}  // namespace pbs

namespace pbs::sim {

class CameraFeed;

/// Who plays team 1.
enum class OpponentKind : std::uint8_t {
  kPbs,         ///< a second Strategy with MatchOptions::theirs
  kBallChaser,  ///< every robot Attacks the ball; the holder shoots at the goal
  kStatic,      ///< every robot Stops: it stands where the referee put it (kickoff formation)
  kZone,        ///< a keeper and a 2-2 block that keeps its shape and passes (opponents.h)
  kPress,       ///< a keeper, two robots on the ball, two in the passing lanes (opponents.h)
};
/// "pbs", "ball-chaser", "static", "zone", "press".
const char* ToString(OpponentKind kind);

struct MatchOptions {
  std::uint32_t seed = 1;
  double duration_s = 1200;      ///< simulated, both halves
  double half_s = 0;             ///< 0: duration_s / 2
  double tick_hz = 25;           ///< both strategies
  std::string codec = "native";  ///< between our robots and our strategy: "native", "lar-text"
  OpponentKind opponent = OpponentKind::kPbs;
  StrategyConfig ours;
  StrategyConfig theirs;  ///< used when opponent == kPbs
  /// What the output calls each team ("" : "pbs" for ours, the opponent's kind for theirs);
  /// `pbs match` names a PBS team by its config (StrategyConfigName).
  std::array<std::string, 2> names;
  bool perception_noise = true;
  RefereeConfig referee;  ///< duration and half are taken from above
  /// Records team 0's packets (codec bytes), the RefBox messages of both teams and team 0's
  /// decisions, with simulated time. Not owned; may be null.
  Recorder* recorder = nullptr;
  /// Team 0's simulated cameras (camera.h) get every tick's moment. Not owned; may be null
  /// (nothing is copied then).
  CameraFeed* cameras = nullptr;
  /// In self-play, team 1's strategy ticks on a second thread while team 0's ticks on the
  /// caller's: the same match bit for bit (the two strategies share nothing), in less wall time
  /// when two cores are free. Off where matches already run in parallel (`pbs tune`).
  bool team_threads = false;
};

/// Figures of one team. Definitions in docs/simulator.md ("Match statistics").
struct TeamStats {
  int goals = 0;
  double possession_s = 0;   ///< in play with one of its robots holding the ball
  int kicks = 0;             ///< every kick a robot of the team made
  int shots = 0;             ///< kicks under a Kick command with P/K = 1
  int passes_tried = 0;      ///< kicks under a Kick command with P/K = 0 (a pass)
  int passes_completed = 0;  ///< ... after which the intended receiver is the next holder
  int interceptions = 0;  ///< kicks of the other team (pass, shot, clearance) it was next to hold
  int own_goals = 0;      ///< goals it conceded after holding or kicking the ball last
};

struct MatchStats {
  std::array<TeamStats, kTeams> teams{};
  double sim_s = 0;
  double wall_s = 0;
  /// CPU time of the match's threads over its ticks (the caller's and, with team_threads, the
  /// second team's): what a batch of matches on every core costs, whatever the threads.
  double cpu_s = 0;
  double in_play_s = 0;  ///< between START and STOP
  std::uint64_t ticks = 0;
  /// Team 0's time per game phase (the tick's GamePhase) and per game-tree leaf, in seconds.
  std::map<std::string, double> phase_s, leaf_s;
  /// Strategy tick wall time of the PBS teams, microseconds.
  double tick_mean_us = 0, tick_p99_us = 0, tick_max_us = 0;
  /// The largest CPU time of one tick (its thread's): far below tick_max_us, the slowest tick
  /// was preempted rather than slow.
  double tick_max_cpu_us = 0;
  int throw_ins = 0, corners = 0, goal_kicks = 0, drop_balls = 0;
  std::uint64_t refbox_messages = 0;  ///< framed and parsed, both teams
  std::uint64_t refbox_rejected = 0;
  std::uint64_t link_drops = 0;  ///< datagrams either end of the link refused
  std::uint64_t reports_delivered = 0, commands_delivered = 0;
  double real_time_factor() const { return wall_s > 0 ? sim_s / wall_s : 0; }
  double cpu_real_time_factor() const { return cpu_s > 0 ? sim_s / cpu_s : 0; }
  /// Possession of team t in percent of the time either team held the ball (50/50 if never).
  double possession_pct(int team) const;
};

/// The statistics as JSON (key names in docs/simulator.md).
/// The name the output gives team `team` (0 ours, 1 theirs): MatchOptions::names, or the default.
std::string TeamName(const MatchOptions& o, int team);
Json MatchStatsToJson(const MatchStats& stats, const MatchOptions& options);
/// The human summary `pbs match` prints.
std::string FormatMatchStats(const MatchStats& stats, const MatchOptions& options);

class Match {
 public:
  /// `ours` and `theirs` must hold the plugins of the configs (PreparePluginHost, or
  /// AddStaticPlugins in tests) and outlive the match; `theirs` may be `ours`.
  /// Throws pbs::Error for a bad option or a config the strategy refuses.
  Match(const MatchOptions& options, PluginHost& ours, PluginHost& theirs);
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  /// One strategy period (1 / tick_hz of simulated time): physics steps with the referee,
  /// reports through the link, both teams' ticks, commands back. False once the match is over.
  bool Tick();
  /// Ticks to the end.
  void Run();

  bool finished() const;
  const SimState& state() const;
  const MatchStats& stats() const;
  const Referee& referee() const;
  /// The last decision of a PBS team (null for a baseline or before the first tick).
  const Decision* decision(int team) const;
  const MatchOptions& options() const;

  // --- for the GUI (a base station watching and steering the match) ---------------------
  /// The strategy of a PBS team (null for a baseline).
  Strategy* strategy(int team);
  /// Team 0's end of the robot link: per-robot link figures and the PID debug channel.
  link::RobotLink& link();
  /// Team 0's reports the last tick took (decoded from the link, diagnostics included).
  const std::vector<RobotReport>& reports() const;
  /// A RefBox command from a person (the GUI's buttons) for `team` (0, 1; -1 both): on the next
  /// Tick it reaches both teams as a RefBox protocol message, like the referee's own calls, and
  /// the referee hands the game to the person until START (Referee::Manual).
  void SendRefbox(sdk::RefboxCommand command, int team);
  /// Replaces robot `id` of `team`'s command from the next Tick on, until cleared with nullopt:
  /// the Skills tab and people playing with the Control skill. Team 0's goes out through the
  /// robot link in place of the strategy's command; team 1's goes to its robot directly.
  /// Throws pbs::Error for a team or id that does not exist.
  void SetManualCommand(int team, int id, std::optional<sdk::SkillCommand> command);
  /// The command robot `id` of `team` is executing now (whoever decided it).
  const sdk::SkillCommand& command(int team, int id) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::sim
