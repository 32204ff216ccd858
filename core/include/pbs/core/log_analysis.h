// The study of how a team plays, read from its match logs (`pbs log analyse LOG...`): goals
// scored and conceded with where the last kick came from and how the ball was won or lost before
// them, possessions, passes by receiver and outcome, the goalkeeper's clearances, shots, loose
// balls nobody contested, and how often the decisions flicker (game-tree leaf changes, one-tick
// flips, skills changed back within a moment, Kick restarted during one hold).
//
// It reads only what a log of a real match holds too: each tick's decision record (the fused
// world with the ball's owner, every robot's skill and arguments, the game-tree leaf, the phase,
// the score). So the figures are what the base station believed, at the tick rate; a simulated
// match's own statistics (`pbs match`) count from the true state and may differ slightly.
// Definitions in docs/strategy-strength.md ("pbs log analyse"). Not for link statistics
// (log_stats.h) nor for re-running a strategy (replay.h).
//
// @code
//   pbs::LogAnalysis a;
//   for (const auto& path : logs) {
//     pbs::LogReader reader(path);
//     pbs::AnalyseLog(reader, {}, a);
//   }
//   std::cout << pbs::FormatLogAnalysis(a);
//   pbs::WriteGoalMapPng(a, "goals.png");
// @endcode
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/recorder.h"
#include "pbs/sdk/geometry.h"

namespace pbs {

struct LogAnalysisOptions {
  /// A ball leaving its holder at least this fast within `kick_window_s` was kicked; slower, it
  /// was knocked loose (a tackle) or let go.
  double kick_speed_m_s = 1.5;
  double kick_window_s = 0.2;
  /// A skill changed and changed back within this is a flip.
  double flip_window_s = 0.08;
};

/// One goal, either way.
struct GoalRecord {
  std::string log;        ///< the log's path
  double time_s = 0;      ///< of the first tick with the new score
  bool scored = false;    ///< true: ours; false: conceded
  sdk::Vec2 origin;       ///< where the ball was when the scorer last let it go (the last kick)
  double distance_m = 0;  ///< from origin to the centre of the goal it went into
  /// Conceded: seconds since our last hold ended (negative when we never held it); scored:
  /// seconds since the scoring possession began.
  double since_s = 0;
  /// How the ball was lost (conceded) or won (scored): see docs/strategy-strength.md.
  std::string how;
  bool last_touch_ours = false;  ///< conceded with no opponent hold after our last one
};

/// Passes to one receiver and how they ended.
struct PassOutcomes {
  int tried = 0;
  int completed = 0;       ///< the receiver was the next holder
  int other_teammate = 0;  ///< another of ours was
  int intercepted = 0;     ///< an opponent was
  int no_holder = 0;       ///< nobody held it before play stopped (out, goal, stoppage)
};

/// How one team's possession (holds of that team, loose balls between them) ended.
struct PossessionFigures {
  int count = 0;
  double held_s = 0;                 ///< time one of its robots held the ball
  std::map<std::string, int> ended;  ///< by cause
};

struct LogAnalysis {
  int logs = 0;
  std::vector<std::string> problems;  ///< torn tails, decision records that did not parse
  std::uint64_t ticks = 0;
  double duration_s = 0, in_play_s = 0;
  int goals_for = 0, goals_against = 0;
  std::vector<GoalRecord> goals;
  PossessionFigures ours, theirs;
  std::map<int, PassOutcomes> passes_by_receiver;  ///< our passes, by receiver id
  int passes_to_keeper = 0;                        ///< of which aimed at our goalkeeper
  int shots = 0;                                   ///< our Kick commands with P/K = 1 that kicked
  /// Our goalkeeper's kicks (Defend's clearance or a Kick), by who held the ball next:
  /// "ours", "opponent", "nobody".
  int clearances = 0;
  std::map<std::string, int> clearance_next;
  double loose_s = 0;              ///< in play, ball known and nobody holding it
  double loose_uncontested_s = 0;  ///< ... with none of our robots on Attack or Receive
  int leaf_changes = 0;            ///< game-tree leaf changes in play
  int leaf_flips = 0;              ///< a leaf that lasted one tick between two equal ones
  std::map<std::string, int> leaf_flip_pairs;  ///< "A<->B" (A < B) -> one-tick flips
  int skill_flips = 0;           ///< a field robot's skill changed and back within flip_window_s
  int holds = 0;                 ///< holds of our field robots
  int holds_kick_restarted = 0;  ///< ... during which Kick was started twice or more
};

/// Adds one log to `out`. Throws pbs::Error for a file that is not a log; a torn tail or a
/// decision record that is not JSON is counted in `out.problems`, not thrown.
void AnalyseLog(LogReader& reader, const LogAnalysisOptions& options, LogAnalysis& out);

Json LogAnalysisToJson(const LogAnalysis& analysis);
/// The table `pbs log analyse` prints.
std::string FormatLogAnalysis(const LogAnalysis& analysis);
/// A picture of the field (our goal on the left) with a dot where each goal's last kick came
/// from and a line to the goal it went into: red conceded, blue scored. Throws pbs::Error
/// naming the file when it cannot be written.
void WriteGoalMapPng(const LogAnalysis& analysis, const std::string& path,
                     const sdk::Field& field = {});

}  // namespace pbs
