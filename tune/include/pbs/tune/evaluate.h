// Playing the tuner's matches (docs/tuning.md, "The objective"): a match job names our candidate
// (a vector of spec values), the opponent (a yardstick team of sim/opponents.h, or PBS with
// another vector of values: the incumbent, an earlier best) and the seed; a MatchPlayer plays
// it with the in-process match runner `pbs match` uses (pbs/sim/match.h); a runner plays a
// batch of jobs on N threads (LocalRunner) or on MPI ranks (mpi_runner.h). The results depend on
// the job only, never on where or in which order it was played.
//
// Not for the search (tuner.h).
//
// @code
//   pbs::tune::LocalRunner runner(setup, 2);
//   std::vector<pbs::tune::MatchResult> r = runner.Run(jobs, progress);  // in the jobs' order
//   double f = pbs::tune::Objective(r).fitness;                         // lower is better
// @endcode
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/sim/match.h"
#include "pbs/tune/spec.h"

namespace pbs::tune {

/// One match of a candidate.
struct MatchJob {
  std::string ours_id;  ///< names the candidate: jobs with one id carry the same values
  std::vector<double> ours;
  sim::OpponentKind opponent = sim::OpponentKind::kBallChaser;
  std::string theirs_id;       ///< opponent kPbs: the other vector's name ...
  std::vector<double> theirs;  ///< ... and values
  std::uint32_t seed = 1;
  double duration_s = 300;
};
Json MatchJobToJson(const MatchJob& job);
MatchJob MatchJobFromJson(const Json& json);

struct MatchResult {
  int goals_for = 0, goals_against = 0;
  double cpu_s = 0;   ///< CPU time of the thread that played it
  double wall_s = 0;  ///< its wall time
  int GoalDifference() const { return goals_for - goals_against; }
  /// 3 for a win, 1 for a draw, 0 for a loss.
  int Points() const;
};
Json MatchResultToJson(const MatchResult& result);
MatchResult MatchResultFromJson(const Json& json);

/// The documented objective of a set of matches: the mean goal difference, with the mean points
/// as tie-break: fitness = -(goal_difference + points / 1000), lower is better.
struct Score {
  int matches = 0;
  double goal_difference = 0;  ///< mean per match
  double points = 0;           ///< mean per match
  double fitness = 0;
};
Score Objective(const std::vector<MatchResult>& results);

/// What every player needs to turn values into configs: the spec, the starting config, a folder
/// of its own for the files, and how to fill a plugin host (PreparePluginHost for `pbs tune`,
/// the built-ins in tests).
struct PlayerSetup {
  const TuningSpec* spec = nullptr;
  StrategyConfig start;
  std::string work_dir;
  std::function<void(PluginHost&, const StrategyConfig&)> prepare_host;
};

/// Plays jobs one at a time with its own plugin host (not shared between threads).
class MatchPlayer {
 public:
  /// Prepares the host and loads every plugin (so no library is loaded while matches run).
  MatchPlayer(const PlayerSetup& setup, const std::string& name);
  ~MatchPlayer();
  MatchPlayer(const MatchPlayer&) = delete;
  MatchPlayer& operator=(const MatchPlayer&) = delete;
  /// Throws pbs::Error when a candidate's files cannot be written or the match refuses them.
  MatchResult Play(const MatchJob& job);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Called after every match with the number done so far (from the thread that called Run()).
using Progress = std::function<void(std::size_t done)>;

class Runner {
 public:
  virtual ~Runner() = default;
  /// Plays every job; the results are in the jobs' order. When `stop` becomes true the matches
  /// in flight are finished, no new one starts, and the result is empty. A match that throws
  /// stops the batch and its error is rethrown.
  virtual std::vector<MatchResult> Run(const std::vector<MatchJob>& jobs, const Progress& progress,
                                       const std::atomic<bool>& stop) = 0;
  /// How many matches it plays at once.
  virtual int parallelism() const = 0;
};

/// N threads, each with its own MatchPlayer.
class LocalRunner : public Runner {
 public:
  /// Throws pbs::Error when `threads` < 1.
  LocalRunner(const PlayerSetup& setup, int threads);
  ~LocalRunner() override;
  std::vector<MatchResult> Run(const std::vector<MatchJob>& jobs, const Progress& progress,
                               const std::atomic<bool>& stop) override;
  int parallelism() const override { return static_cast<int>(players_.size()); }

 private:
  std::vector<std::unique_ptr<MatchPlayer>> players_;
};

}  // namespace pbs::tune
