// Calibration of the probability formulae against what happened (`pbs calibrate LOG...`):
//  - KickEventLog watches a strategy's ticks and, when the fusion sees one of ours kick, makes a
//    kick event from the tick before (the last one the kicker held the ball in): the formula's
//    name and parameters, its inputs (`sdk::ActionQuery`: from, to, opponents), the probability
//    it returned and the intended target. The recorder writes it as a kick record.
//  - ExtractSamples() turns each kick record of a log into a sample with its outcome, read from
//    the decision records after it (the fused world's ball owner, the RefBox score): a pass is
//    completed when the intended receiver is the next holder before play stops; a shot succeeds
//    when the score of ours goes up before anybody holds the ball again or play stops otherwise.
//    So real-robot logs (`pbs station --log`) and simulated ones read the same way.
//  - FitFormula() fits a formula's declared number parameters within their declared ranges by
//    maximum likelihood (NLopt), and Evaluate() scores probabilities: log-loss, Brier, expected
//    calibration error, a reliability table.
// Not for playing: nothing here runs in the tick but KickEventLog's bookkeeping.
//
// @code
//   pbs::KickEventLog kicks;
//   const pbs::Decision& d = strategy.Tick(input);
//   for (const pbs::Json& k : kicks.Observe(d, strategy)) recorder.Kick(k["kicker"], k.dump(), t);
//
//   pbs::LogReader reader("match.pbslog");
//   pbs::SampleSet set;
//   pbs::ExtractSamples(reader, set);
// @endcode
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/json.h"
#include "pbs/core/recorder.h"
#include "pbs/sdk/formula.h"
#include "pbs/sdk/world.h"

namespace pbs {

struct Decision;
class Strategy;

/// Makes kick events from a strategy's ticks (see above). One per strategy.
class KickEventLog {
 public:
  /// Call after each Strategy::Tick() with its decision. Returns the kick events the fusion saw
  /// this tick (usually none, at most one), each a JSON object as docs/log-format.md describes.
  std::vector<Json> Observe(const Decision& decision, Strategy& strategy);

 private:
  /// What one kicker's formula saw and said in the last tick it held the ball. Kept as plain
  /// values (reused tick to tick); the JSON is made only when the kick happens.
  struct Armed {
    bool shot = false;
    int receiver_id = -1;
    double decided_s = 0;
    sdk::Vec2 intent_point, from, to;
    std::string formula;
    sdk::Params params;
    std::vector<sdk::Vec2> opponents;
    double probability = 0;
  };
  static Json ToJson(int kicker_id, const Armed& a, double kick_s);

  std::map<int, Armed> armed_;  // by robot id
  double last_kick_s_ = -1e9;
};

enum class SampleKind { kPass, kShot };
const char* ToString(SampleKind kind);

/// One pass or shot attempt.
struct CalibrationSample {
  SampleKind kind = SampleKind::kPass;
  std::string formula;  ///< the manifest name the strategy used
  sdk::Vec2 from, to;
  std::vector<sdk::Vec2> opponents;
  double probability = 0;  ///< what the formula returned at the decision
  bool success = false;
  std::string log;  ///< where it came from
  double time_s = 0;
};

/// Samples of several logs, with what could not be used.
struct SampleSet {
  std::vector<CalibrationSample> samples;
  sdk::Field field;                   ///< of the first log's strategy config
  int logs = 0;                       ///< logs read
  int kick_records = 0;               ///< kick records read
  int unresolved = 0;                 ///< kicks whose outcome the log does not tell (it ends first)
  int bad_records = 0;                ///< kick records that did not parse (dropped and counted)
  std::vector<std::string> problems;  ///< per log: no kick records, torn tails, bad records
  /// Formula name -> the parameter values the log's kicks were decided with (the last seen).
  std::map<std::string, std::map<std::string, double>> recorded_params;
};

/// Adds one log's samples to `out`. Throws pbs::Error for a file that is not a log. A log whose
/// header predates kick records (format minor 0) adds a problem naming it, as does a log that
/// has them but no kick; `progress` (may be empty) is told the fraction of the file read.
void ExtractSamples(LogReader& reader, SampleSet& out,
                    const std::function<void(double)>& progress = {});

/// The scores of one set of probabilities against outcomes.
struct ReliabilityBin {
  double lo = 0, hi = 0;        ///< predicted probability range [lo, hi)
  int count = 0;                ///< samples in it
  double predicted = 0;         ///< their mean predicted probability
  double observed = 0;          ///< the fraction that succeeded
  double ci_lo = 0, ci_hi = 0;  ///< Wilson 95 % interval of `observed`
};
struct Scores {
  int samples = 0;
  double log_loss = 0;   ///< mean -ln p(outcome), p clamped to [1e-6, 1 - 1e-6]
  double brier = 0;      ///< mean (p - outcome)^2
  double ece = 0;        ///< sum over bins of count / samples * |predicted - observed|
  double base_rate = 0;  ///< the fraction of successes
  std::vector<ReliabilityBin> bins;
};
/// Scores `p` against `y` with `bins` equal-width bins. Throws pbs::Error when empty.
Scores Evaluate(const std::vector<double>& p, const std::vector<bool>& y, int bins = 10);

/// One declared parameter and what the fit made of it.
struct FittedParam {
  std::string name;
  double before = 0, after = 0, min = 0, max = 0;
  bool fitted = false;  ///< false for integers and booleans (kept at their value)
};

struct FitResult {
  std::vector<FittedParam> params;
  std::vector<double> values;  ///< after, in declaration order
  double train_log_loss_before = 0, train_log_loss_after = 0;
  int evaluations = 0;
  std::string algorithm;  ///< the NLopt algorithm that found it
};

/// Fits `formula`'s declared number parameters within their declared ranges to maximise the
/// likelihood of `samples` (their inputs re-scored with candidate values), starting from
/// `start`. Throws pbs::Error "FORMULA: ..." when there are no samples or the formula declares no
/// number parameter.
FitResult FitFormula(const std::string& name, const sdk::Formula& formula, const sdk::Params& start,
                     const std::vector<CalibrationSample>& samples, const sdk::Field& field);

/// The formula's probability of one sample with `params` (clamped to [0, 1], NaN as 0).
double Rescore(const sdk::Formula& formula, const sdk::Params& params,
               const CalibrationSample& sample, const sdk::Field& field);

/// Splits sample indices into training and held-out parts: a deterministic shuffle by `seed`,
/// the last round(holdout * n) held out.
void SplitSamples(std::size_t n, double holdout, unsigned seed, std::vector<std::size_t>& train,
                  std::vector<std::size_t>& test);
/// The fewest samples SplitSamples() splits into two parts of at least `min_part` each.
int SamplesNeeded(double holdout, int min_part = 2);

struct CalibrationOptions {
  std::string formula = "all";  ///< "pass", "goal" or "all"
  double holdout = 0.3;         ///< the held-out fraction of each formula's samples
  unsigned seed = 1;            ///< of the split
  int bins = 10;                ///< reliability bins
};

/// One formula's calibration: its samples, the fit on the training part and the scores on the
/// held-out part, before (the probabilities the logs recorded) and after (the fitted values).
struct FormulaCalibration {
  std::string name;  ///< the manifest name
  SampleKind kind = SampleKind::kPass;
  int samples = 0, train = 0, test = 0;
  double success_rate = 0;
  Scores before, after;
  FitResult fit;
};

/// A formula `--formula all` left out because it had too few samples to split.
struct SkippedFormula {
  std::string name;  ///< the manifest name
  SampleKind kind = SampleKind::kPass;
  int samples = 0;     ///< it had
  int needed = 0;      ///< the fewest that hold options.holdout out with 2 in each part
  std::string reason;  ///< one line: the name, the counts and why
};

struct CalibrationReport {
  std::vector<FormulaCalibration> formulas;
  std::vector<SkippedFormula> skipped;  ///< only with options.formula == "all"
  int logs = 0, kick_records = 0, unresolved = 0, bad_records = 0;
  std::vector<std::string> problems;
};

/// Fits every formula the samples name (filtered by options.formula), creating each from `host`
/// with `config`'s overrides and the recorded values as the start. A formula with too few samples
/// to hold some out is an error when it was asked for by kind ("pass", "goal"); with "all" it is
/// skipped (CalibrationReport::skipped says why) and the others are fitted, unless none is left.
/// Throws pbs::Error when there is no sample at all (naming each log's problem), when no formula
/// has enough samples, or when a formula declares no number parameter.
CalibrationReport Calibrate(const SampleSet& set, PluginHost& host, const StrategyConfig& config,
                            const CalibrationOptions& options);

/// The samples of one formula (and kind), as Calibrate() groups them.
struct FormulaSamples {
  std::string name;  ///< the manifest name
  SampleKind kind = SampleKind::kPass;
  std::vector<CalibrationSample> samples;
};
/// `set`'s samples by formula and kind, in the order first seen; `formula` as
/// CalibrationOptions::formula ("pass" keeps passes, "goal" shots, "all" both).
std::vector<FormulaSamples> GroupByFormula(const SampleSet& set,
                                           const std::string& formula = "all");

/// How well the probabilities a log's kicks were decided with match what happened, per formula:
/// every sample scored as recorded, no split and no fit (the GUI's Plots tab shows it).
struct RecordedReliability {
  std::string name;
  SampleKind kind = SampleKind::kPass;
  Scores scores;
};
std::vector<RecordedReliability> RecordedReliabilities(const SampleSet& set, int bins = 10);

Json CalibrationToJson(const CalibrationReport& report);
/// The table `pbs calibrate` prints.
std::string FormatCalibration(const CalibrationReport& report);

/// The strategy config at `base_path` (a JSON file) with the fitted parameters in its
/// "plugins" section and its relative paths made absolute, so it loads with --config from
/// anywhere. Throws pbs::Error naming the file when it cannot be read.
Json CalibratedConfig(const std::string& base_path, const CalibrationReport& report);

/// A reliability diagram (predicted on x, observed on y, both 0..1): the diagonal, one dot per
/// bin with its Wilson interval as a vertical bar, bins' counts as grey bars along the bottom
/// (scaled to the fullest bin); `before` in red, `after` in blue (either may have no bins).
/// Throws pbs::Error naming the file when it cannot be written.
void WriteReliabilityPng(const Scores& before, const Scores& after, const std::string& path,
                         int size_px = 480);

}  // namespace pbs
