// Calibration: samples from a scripted log with known outcomes, the fit recovering known
// parameters, the scores, the calibrated config, and bad input with clear errors.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/calibration_log.h"
#include "pbs/core/calibration.h"
#include "pbs/core/config.h"
#include "pbs/core/crc32.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/sdk/formula.h"
#include "test_util.h"

namespace pbs {
namespace {

using test::KickJson;
using test::ScriptedLog;
using test::Tick;

TEST(CalibrationSamples, ScriptedLogHasKnownOutcomes) {
  LogReader reader(ScriptedLog());
  SampleSet set;
  std::vector<double> progress;
  ExtractSamples(reader, set, [&](double f) { progress.push_back(f); });
  ASSERT_EQ(set.samples.size(), 6u);
  const std::vector<bool> expected = {true, false, false, false, true, false};
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(set.samples[i].success, expected[i]) << "kick " << i + 1;
  EXPECT_EQ(set.samples[0].kind, SampleKind::kPass);
  EXPECT_EQ(set.samples[4].kind, SampleKind::kShot);
  EXPECT_EQ(set.samples[0].formula, "pass_f");
  EXPECT_DOUBLE_EQ(set.samples[1].probability, 0.6);
  EXPECT_DOUBLE_EQ(set.samples[0].from.x, 1.0);
  EXPECT_DOUBLE_EQ(set.samples[0].to.x, 4.0);
  ASSERT_EQ(set.samples[0].opponents.size(), 1u);
  EXPECT_DOUBLE_EQ(set.samples[0].opponents[0].y, 2.5);
  EXPECT_EQ(set.kick_records, 8);
  EXPECT_EQ(set.unresolved, 1);
  EXPECT_EQ(set.bad_records, 1);
  ASSERT_EQ(set.problems.size(), 1u);
  EXPECT_THAT(set.problems[0], ::testing::HasSubstr("expected \"pass\" or \"shot\", got \"lob\""));
  EXPECT_DOUBLE_EQ(set.recorded_params["pass_f"]["deviation_m"], 6.0);
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

TEST(CalibrationSamples, RecordedReliabilityOfTheScriptedLog) {
  LogReader reader(ScriptedLog());
  SampleSet set;
  ExtractSamples(reader, set);
  const std::vector<RecordedReliability> r = RecordedReliabilities(set);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].name, "pass_f");
  EXPECT_EQ(r[0].kind, SampleKind::kPass);
  EXPECT_EQ(r[1].name, "goal_f");
  EXPECT_EQ(r[0].scores.samples, 4);  // 0.9 completed; 0.6, 0.5, 0.7 not
  EXPECT_EQ(r[1].scores.samples, 2);  // 0.3 scored, 0.2 saved
  const auto& pass = r[0].scores.bins;
  ASSERT_EQ(pass.size(), 10u);
  EXPECT_EQ(pass[9].count, 1);
  EXPECT_DOUBLE_EQ(pass[9].observed, 1.0);
  EXPECT_EQ(pass[5].count, 1);
  EXPECT_DOUBLE_EQ(pass[5].observed, 0.0);
  EXPECT_EQ(pass[0].count, 0);
  EXPECT_NEAR(r[0].scores.ece, (0.1 + 0.6 + 0.5 + 0.7) / 4, 1e-12);
  EXPECT_EQ(r[1].scores.bins[3].count, 1);
  EXPECT_DOUBLE_EQ(r[1].scores.bins[3].observed, 1.0);
}

TEST(CalibrationSamples, LogWithoutKicksSaysSo) {
  const std::string path = test::FreshPath("pbs_calibration", "nokicks.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision(Tick(0.025, true, 0, 2), 0.025);
  }
  LogReader reader(path);
  SampleSet set;
  ExtractSamples(reader, set);
  EXPECT_TRUE(set.samples.empty());
  ASSERT_EQ(set.problems.size(), 1u);
  EXPECT_THAT(set.problems[0], ::testing::HasSubstr("no kick records (nobody of ours passed"));
  PluginHost host;
  EXPECT_THROW_MSG(Calibrate(set, host, StrategyConfig{}, {}), Error,
                   "no pass or shot samples in 1 log\n  .*nokicks.pbslog: no kick records");
}

/// A log as a writer before kick records made it: header without "format_minor".
TEST(CalibrationSamples, OldLogIsReadAndNamedAsOld) {
  const std::string path = test::FreshPath("pbs_calibration", "old.pbslog");
  std::string bytes = std::string("PBSLOG") + '\x01' + '\x00';
  auto record = [&](std::uint8_t type, const std::string& payload) {
    std::string body(16, '\0');
    body[0] = static_cast<char>(type);
    body += payload;
    std::string len(4, '\0');
    const auto n = static_cast<std::uint32_t>(body.size());
    for (int i = 0; i < 4; ++i) len[static_cast<std::size_t>(i)] = static_cast<char>(n >> (8 * i));
    const std::uint32_t crc = Crc32(len + body);
    std::string c(4, '\0');
    for (int i = 0; i < 4; ++i) c[static_cast<std::size_t>(i)] = static_cast<char>(crc >> (8 * i));
    bytes += len + body + c;
  };
  record(1, R"({"format": 1, "pbs_version": "0.1.0", "git_commit": "unknown"})");
  record(4, Tick(0.025, true, 0, 2));
  std::ofstream(path, std::ios::binary) << bytes;
  LogReader reader(path);
  EXPECT_EQ(reader.header().format_minor, 0);
  SampleSet set;
  ExtractSamples(reader, set);
  ASSERT_EQ(set.problems.size(), 1u);
  EXPECT_THAT(set.problems[0], ::testing::HasSubstr("written before logs recorded kicks"));
}

TEST(CalibrationScores, KnownValues) {
  const Scores s = Evaluate({0.2, 0.8, 0.8, 0.8}, {false, true, true, false}, 10);
  EXPECT_EQ(s.samples, 4);
  EXPECT_NEAR(s.log_loss, (-std::log(0.8) * 3 - std::log(0.2)) / 4, 1e-12);
  EXPECT_NEAR(s.brier, (0.04 + 0.04 + 0.04 + 0.64) / 4, 1e-12);
  // Bin [0.2, 0.3): predicted 0.2, observed 0; bin [0.8, 0.9): 0.8 vs 2/3.
  EXPECT_NEAR(s.ece, 0.25 * 0.2 + 0.75 * (0.8 - 2.0 / 3), 1e-12);
  EXPECT_EQ(s.bins[8].count, 3);
  EXPECT_LT(s.bins[8].ci_lo, 2.0 / 3);
  EXPECT_GT(s.bins[8].ci_hi, 2.0 / 3);
  EXPECT_THROW_MSG(Evaluate({}, {}, 10), Error, "no samples to score");
}

/// A formula written outside PBS: peak * the normal curve of eq 7.2 on the action's length.
class Curve : public sdk::Formula {
 public:
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("best_distance_m", 5, 0, 30, "m", ""),
            sdk::Number("deviation_m", 8, 0.1, 50, "m", ""),
            sdk::Integer("unused_count", 3, 0, 10, "1", "an integer: never fitted"),
            sdk::Number("peak", 1, 0.01, 1, "1", "")};
  }
  double Probability(const sdk::ActionQuery& q, const sdk::Params& p,
                     std::vector<sdk::Influence>*) const override {
    const std::vector<double>& v = p.values();
    return v[3] * sdk::IdealDistanceCurve(sdk::ActionLength(q), v[0], v[1]);
  }
};

class NoParams : public sdk::Formula {
 public:
  double Probability(const sdk::ActionQuery&, const sdk::Params&,
                     std::vector<sdk::Influence>*) const override {
    return 0.5;
  }
};

sdk::Params ParamsOf(const sdk::Formula& f) {
  std::vector<double> v;
  for (const auto& d : f.Parameters()) v.push_back(d.default_value);
  return {f.Parameters(), v};
}

TEST(CalibrationFit, RecoversKnownParametersFromSyntheticSamples) {
  const Curve curve;
  const sdk::Params truth(curve.Parameters(), {3.0, 4.0, 3, 0.7});
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> length(0.5, 12), u(0, 1);
  std::vector<CalibrationSample> samples;
  const sdk::Field field;
  for (int i = 0; i < 6000; ++i) {
    CalibrationSample s;
    s.from = {0, 0};
    s.to = {length(rng), 0};
    s.success = u(rng) < Rescore(curve, truth, s, field);
    samples.push_back(s);
  }
  const FitResult r = FitFormula("curve", curve, ParamsOf(curve), samples, field);
  ASSERT_EQ(r.params.size(), 4u);
  EXPECT_NEAR(r.params[0].after, 3.0, 0.3);
  EXPECT_NEAR(r.params[1].after, 4.0, 0.3);
  EXPECT_FALSE(r.params[2].fitted);
  EXPECT_EQ(r.params[2].after, 3);
  EXPECT_NEAR(r.params[3].after, 0.7, 0.04);
  EXPECT_LT(r.train_log_loss_after, r.train_log_loss_before);
  EXPECT_EQ(r.algorithm, "NLopt LN_SBPLX");
  for (const auto& p : r.params) {
    EXPECT_GE(p.after, p.min);
    EXPECT_LE(p.after, p.max);
  }
}

TEST(CalibrationFit, StaysWithinDeclaredRanges) {
  // Every action succeeds: the likelihood wants a peak above 1, the range stops it at 1.
  const Curve curve;
  std::vector<CalibrationSample> samples(50);
  for (auto& s : samples) {
    s.to = {5, 0};
    s.success = true;
  }
  const FitResult r = FitFormula("curve", curve, ParamsOf(curve), samples, {});
  EXPECT_LE(r.params[3].after, 1.0);
  EXPECT_GT(r.params[3].after, 0.99);
}

TEST(CalibrationFit, BadInputHasClearErrors) {
  const Curve curve;
  EXPECT_THROW_MSG(FitFormula("curve", curve, ParamsOf(curve), {}, {}), Error,
                   "curve: no samples to fit");
  const NoParams none;
  std::vector<CalibrationSample> samples(3);
  EXPECT_THROW_MSG(FitFormula("constant", none, {}, samples, {}), Error,
                   "constant: the formula declares no number parameter to fit \\(0 declared\\)");
}

TEST(CalibrationSplit, DeterministicAndDisjoint) {
  std::vector<std::size_t> a, b, c, d;
  SplitSamples(100, 0.3, 7, a, b);
  SplitSamples(100, 0.3, 7, c, d);
  EXPECT_EQ(a, c);
  EXPECT_EQ(b, d);
  EXPECT_EQ(a.size(), 70u);
  EXPECT_EQ(b.size(), 30u);
  std::vector<int> seen(100, 0);
  for (auto i : a) ++seen[i];
  for (auto i : b) ++seen[i];
  for (int s : seen) EXPECT_EQ(s, 1);
}

/// `count` passes of 1-12 m scored by the shipped pass curve, of which only `rate` times that
/// probability succeeds (the curve is optimistic by 1 / rate).
SampleSet PassSamplesOfTheShippedCurve(int count, double rate, unsigned seed) {
  SampleSet set;
  set.logs = 1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(1, 12), u(0, 1);
  for (int i = 0; i < count; ++i) {
    CalibrationSample s;
    s.formula = "pass_probability";
    s.to = {length(rng), 0};
    s.probability = std::exp(-(s.to.x - 5) * (s.to.x - 5) / 128);  // the shipped curve
    s.success = u(rng) < rate * s.probability;
    set.samples.push_back(s);
  }
  return set;
}

TEST(CalibrationRun, FitsTheBuiltInPassFormulaAndWritesAConfigThatLoads) {
  PluginHost host;
  host.AddStaticPlugins();
  SampleSet set = PassSamplesOfTheShippedCurve(400, 0.6, 5);
  const CalibrationReport r = Calibrate(set, host, StrategyConfig{}, {});
  ASSERT_EQ(r.formulas.size(), 1u);
  const FormulaCalibration& f = r.formulas[0];
  EXPECT_EQ(f.test, 120);
  EXPECT_LT(f.after.log_loss, f.before.log_loss);
  EXPECT_LT(f.after.ece, f.before.ece);
  const Json j = CalibrationToJson(r);
  EXPECT_EQ(j["formulas"][0]["formula"], "pass_probability");
  EXPECT_TRUE(j["formulas"][0]["before"].contains("ece"));

  const std::string base = test::FreshPath("pbs_calibration", "base.json");
  std::ofstream(base)
      << R"({"formulas": {"pass": "pass_probability"}, "trees": {"game": "g.json"}})";
  const Json c = CalibratedConfig(base, r);
  EXPECT_TRUE(c["trees"]["game"].get<std::string>().starts_with("/"));
  double peak = 0;
  for (const auto& p : f.fit.params)
    if (p.name == "peak") peak = p.after;
  EXPECT_DOUBLE_EQ(c["plugins"]["pass_probability"]["peak"].get<double>(), peak);
  EXPECT_LT(peak, 0.9);  // 60 % of the shipped curve happens: the top comes down
  Json loadable = c;
  loadable.erase("trees");
  const std::string out = test::FreshPath("pbs_calibration", "calibrated.json");
  std::ofstream(out) << loadable.dump(2);
  const StrategyConfig loaded = LoadStrategyConfig(out);
  bool found = false;
  for (const auto& o : loaded.OverridesFor("pass_probability"))
    if (o.name == "peak") found = o.value == peak;
  EXPECT_TRUE(found);

  SampleSet few = set;
  few.samples.resize(3);
  EXPECT_THROW_MSG(Calibrate(few, host, StrategyConfig{}, {}), Error,
                   "pass_probability: 3 pass samples are too few to hold 30 % out");
}

TEST(CalibrationRun, AllSkipsAFormulaShortOfSamplesAndNamesIt) {
  PluginHost host;
  host.AddStaticPlugins();
  SampleSet set = PassSamplesOfTheShippedCurve(200, 0.5, 9);
  for (int i = 0; i < 3; ++i) {
    CalibrationSample s;
    s.kind = SampleKind::kShot;
    s.formula = "goal_open_angle";
    s.from = {5, 0};
    s.to = {9, 0};
    s.probability = 0.3;
    set.samples.push_back(s);
  }
  const CalibrationReport r = Calibrate(set, host, StrategyConfig{}, {});
  ASSERT_EQ(r.formulas.size(), 1u);
  EXPECT_EQ(r.formulas[0].name, "pass_probability");
  ASSERT_EQ(r.skipped.size(), 1u);
  const SkippedFormula& s = r.skipped[0];
  EXPECT_EQ(s.name, "goal_open_angle");
  EXPECT_EQ(s.kind, SampleKind::kShot);
  EXPECT_EQ(s.samples, 3);
  EXPECT_EQ(s.needed, 5);  // 30 % of 5 rounds to 2 held out, 3 to train
  const std::string why =
      "goal_open_angle: 3 shot samples are too few to hold 30 % out (5 needed, each part at "
      "least 2)";
  EXPECT_EQ(s.reason, why);
  EXPECT_THAT(FormatCalibration(r), ::testing::HasSubstr("  skipped " + why + "\n"));
  const Json j = CalibrationToJson(r);
  ASSERT_EQ(j["skipped"].size(), 1u);
  EXPECT_EQ(j["skipped"][0]["formula"], "goal_open_angle");
  EXPECT_EQ(j["skipped"][0]["kind"], "shot");
  EXPECT_EQ(j["skipped"][0]["samples"], 3);
  EXPECT_EQ(j["skipped"][0]["needed"], 5);
  // Asked for by kind, the same shortage is an error.
  CalibrationOptions goal;
  goal.formula = "goal";
  EXPECT_THROW_MSG(Calibrate(set, host, StrategyConfig{}, goal), Error,
                   "goal_open_angle: 3 shot samples are too few to hold 30 % out \\(5 needed");
  // With every formula short, "all" is an error naming each.
  SampleSet few = set;
  few.samples.erase(few.samples.begin(), few.samples.begin() + 197);
  EXPECT_THROW_MSG(Calibrate(few, host, StrategyConfig{}, {}), Error,
                   "no formula has enough samples to calibrate\n  pass_probability: 3 pass "
                   "samples are too few.*\n  goal_open_angle: 3 shot samples");
}

TEST(CalibrationSplit, SamplesNeededIsTheSmallestThatSplits) {
  for (double holdout : {0.05, 0.3, 0.5, 0.95}) {
    const int n = SamplesNeeded(holdout);
    std::vector<std::size_t> train, test;
    SplitSamples(static_cast<std::size_t>(n), holdout, 1, train, test);
    EXPECT_GE(train.size(), 2u) << holdout;
    EXPECT_GE(test.size(), 2u) << holdout;
    SplitSamples(static_cast<std::size_t>(n - 1), holdout, 1, train, test);
    EXPECT_TRUE(train.size() < 2 || test.size() < 2) << holdout;
  }
}

TEST(CalibrationCli, AllWithAFormulaShortOfSamplesReportsTheOthersAndExits3) {
  const std::string log =
      test::PassesAndShotsLog("cli-skip.pbslog", 20, 2, "pass_probability", "goal_open_angle");
  const std::string out = test::FreshPath("pbs_calibration", "cli-skip.json");
  const test::CliRun r = test::RunPbs("calibrate " + log + " --json --out " + out);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("pbs calibrate: skipped goal_open_angle: 2 shot samples "
                                          "are too few to hold 30 % out (5 needed"));
  const Json j = ParseJson(r.out, "stdout");
  ASSERT_EQ(j["formulas"].size(), 1u);
  EXPECT_EQ(j["formulas"][0]["formula"], "pass_probability");
  EXPECT_EQ(j["formulas"][0]["samples"], 20);
  ASSERT_EQ(j["skipped"].size(), 1u);
  EXPECT_EQ(j["skipped"][0]["samples"], 2);
  std::ifstream f(out);
  std::stringstream text;
  text << f.rdbuf();
  const Json c = ParseJson(text.str(), out);
  EXPECT_TRUE(c["plugins"].contains("pass_probability"));
  EXPECT_FALSE(c["plugins"].contains("goal_open_angle"));  // skipped: its values unchanged
  // Only the formula that has enough: a full result.
  EXPECT_EQ(test::RunPbs("calibrate " + log + " --formula pass").status, 0);
  // Nothing has enough: an error.
  const std::string tiny =
      test::PassesAndShotsLog("cli-tiny.pbslog", 2, 2, "pass_probability", "goal_open_angle");
  const test::CliRun none = test::RunPbs("calibrate " + tiny);
  EXPECT_EQ(none.status, 2);
  EXPECT_THAT(none.err, ::testing::HasSubstr("no formula has enough samples to calibrate"));
}

TEST(CalibrationCli, LogWithoutKicksIsOneClearLine) {
  const std::string path = test::FreshPath("pbs_calibration", "cli-nokicks.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision(Tick(0.025, true, 0, 2), 0.025);
  }
  const test::CliRun r = test::RunPbs("calibrate " + path);
  EXPECT_EQ(r.status, 2);  // a bad file is the user's to fix, like a bad flag
  EXPECT_THAT(r.err, ::testing::HasSubstr("no pass or shot samples in 1 log"));
  EXPECT_THAT(r.err, ::testing::HasSubstr("no kick records (nobody of ours passed or shot)"));
  const test::CliRun bad = test::RunPbs("calibrate " + path + " --formula kick");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, ::testing::HasSubstr("--formula: expected pass, goal or all, not 'kick'"));
}

}  // namespace
}  // namespace pbs
