// `pbs tune`'s search (docs/tuning.md): CMA-ES (pagmo2's cmaes) over a tuning spec's unit box.
// Every generation, each candidate, the incumbent and the challenger play the same matches —
// the same panel of opponents (yardstick teams, the incumbent, earlier bests) on the same seeds.
// The generation's best candidate, if it beat the incumbent, becomes the challenger; it
// replaces the incumbent only by beating it again on the next generation's fresh seeds. A
// checkpoint is written after every generation; a run resumes from it. At the end the incumbent is
// validated on held-out seeds against the starting config, and the tuned config, the report (JSON
// and PNG) and the checkpoint are in the output folder.
//
// Not for playing the matches (evaluate.h) nor for reading the spec (spec.h). The pagmo headers
// stay in tuner.cpp.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/sim/match.h"
#include "pbs/tune/evaluate.h"
#include "pbs/tune/spec.h"

namespace pbs::tune {

struct TuneOptions {
  std::string out_dir = "tune-out";
  /// Matches per panel opponent per candidate and generation.
  int matches_per_opponent = 1;
  double duration_s = 300;
  /// Yardstick opponents of the panel; the incumbent and up to `earlier_bests` earlier
  /// incumbents are added when `play_incumbent` is set.
  std::vector<sim::OpponentKind> yardsticks = {sim::OpponentKind::kBallChaser,
                                               sim::OpponentKind::kStatic, sim::OpponentKind::kZone,
                                               sim::OpponentKind::kPress};
  bool play_incumbent = true;
  int earlier_bests = 2;
  int population = 0;   ///< candidates per generation; 0: 4 + 3 ln(parameters), at least 5
  double sigma0 = 0.1;  ///< initial step, in the unit box
  std::uint32_t seed = 1;
  /// Stop before a generation that would take the search past this many matches (0: none).
  long budget_matches = 0;
  /// Stop before a generation that would end past this many seconds of wall time (0: none).
  double time_s = 0;
  int max_generations = 0;  ///< 0: none
  /// Held-out matches of the final validation per opponent (the ball-chaser, and the start
  /// config head to head); 0 skips it.
  int validation_matches = 40;
  std::uint32_t validation_seed = 900000;  ///< the search's seeds are all below it
  bool resume = false;
};

/// One generation's record (the report's "generations").
struct GenerationRecord {
  int generation = 0;
  long matches_total = 0;        ///< matches played by the search so far, this one included
  std::vector<double> fitness;   ///< each candidate's
  double incumbent_fitness = 0;  ///< the incumbent's that played, on this generation's seeds
  bool incumbent_replaced = false;
  double best_fitness = 0;  ///< the incumbent's after this generation, on its seeds
  /// The challenger's, when one played (last generation's best candidate that beat the
  /// incumbent: it replaces the incumbent when it beats it again here).
  std::optional<double> challenger_fitness;
  std::string challenger;         ///< the challenger of the next generation ("" for none)
  std::vector<double> incumbent;  ///< values (spec units) after this generation
  double wall_s = 0, cpu_s = 0;   ///< of this generation's matches
};
Json GenerationRecordToJson(const GenerationRecord& g);

struct TuneResult {
  std::vector<GenerationRecord> generations;
  std::vector<double> best;  ///< the incumbent at the end (spec units, as written)
  long matches = 0;          ///< the search's, validation excluded
  bool interrupted = false;
  Json validation;  ///< null when skipped
};

/// The seed of match `k` against panel opponent `opponent` in generation `generation`: the
/// same for every candidate, different per generation, always below `validation_seed`.
std::uint32_t SearchSeed(std::uint32_t seed, int generation, int opponent, int k,
                         std::uint32_t validation_seed);

/// Runs the search with `runner`, writing to options.out_dir: checkpoint.json after every
/// generation, and at the end (or when `stop` is set: Ctrl-C) tuned/strategy.json and
/// tuned/player.json, report.json and report.png. `log` gets a progress bar (matches done,
/// matches/s, ETA) and one line per generation. Throws pbs::Error for a checkpoint that does not
/// fit the spec, or a file it cannot write.
TuneResult RunTuner(const TuningSpec& spec, const StrategyConfig& start, const TuneOptions& options,
                    Runner& runner, const std::atomic<bool>& stop, std::ostream& log);

/// The mean of `x` and its 95 % confidence interval (normal approximation).
struct Interval {
  double mean = 0, low = 0, high = 0, sd = 0;
  int n = 0;
};
Interval MeanInterval(const std::vector<double>& x);

}  // namespace pbs::tune
