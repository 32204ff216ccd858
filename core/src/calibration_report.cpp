// `pbs calibrate`'s run over the samples: per formula the split, the fit, the scores, the report
// and the calibrated config (pbs/core/calibration.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <sstream>

#include "pbs/core/calibration.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"

namespace pbs {
namespace {

std::vector<double> Recorded(const std::vector<CalibrationSample>& s,
                             const std::vector<std::size_t>& idx) {
  std::vector<double> p;
  for (std::size_t i : idx) p.push_back(s[i].probability);
  return p;
}

std::vector<bool> Outcomes(const std::vector<CalibrationSample>& s,
                           const std::vector<std::size_t>& idx) {
  std::vector<bool> y;
  for (std::size_t i : idx) y.push_back(s[i].success);
  return y;
}

Json ScoresJson(const Scores& s) {
  Json bins = Json::array();
  for (const auto& b : s.bins)
    bins.push_back({{"lo", b.lo},
                    {"hi", b.hi},
                    {"count", b.count},
                    {"predicted", b.predicted},
                    {"observed", b.observed},
                    {"ci", {b.ci_lo, b.ci_hi}}});
  return {{"samples", s.samples}, {"log_loss", s.log_loss},   {"brier", s.brier},
          {"ece", s.ece},         {"base_rate", s.base_rate}, {"bins", bins}};
}

std::string Fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

std::vector<FormulaSamples> GroupByFormula(const SampleSet& set, const std::string& formula) {
  std::vector<FormulaSamples> groups;
  for (const CalibrationSample& s : set.samples) {
    if (formula == "pass" && s.kind != SampleKind::kPass) continue;
    if (formula == "goal" && s.kind != SampleKind::kShot) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const FormulaSamples& g) {
      return g.name == s.formula && g.kind == s.kind;
    });
    if (it == groups.end()) {
      groups.push_back(FormulaSamples{s.formula, s.kind, {}});
      it = std::prev(groups.end());
    }
    it->samples.push_back(s);
  }
  return groups;
}

std::vector<RecordedReliability> RecordedReliabilities(const SampleSet& set, int bins) {
  std::vector<RecordedReliability> out;
  for (const FormulaSamples& g : GroupByFormula(set)) {
    std::vector<std::size_t> all(g.samples.size());
    std::iota(all.begin(), all.end(), 0);
    out.push_back(
        {g.name, g.kind, Evaluate(Recorded(g.samples, all), Outcomes(g.samples, all), bins)});
  }
  return out;
}

CalibrationReport Calibrate(const SampleSet& set, PluginHost& host, const StrategyConfig& config,
                            const CalibrationOptions& options) {
  CalibrationReport report;
  report.logs = set.logs;
  report.kick_records = set.kick_records;
  report.unresolved = set.unresolved;
  report.bad_records = set.bad_records;
  report.problems = set.problems;
  if (options.formula != "all" && options.formula != "pass" && options.formula != "goal")
    throw Error("--formula: expected pass, goal or all, not '" + options.formula + "'");
  const std::vector<FormulaSamples> groups = GroupByFormula(set, options.formula);
  if (groups.empty()) {
    std::string why = "no " +
                      std::string(options.formula == "pass"   ? "pass "
                                  : options.formula == "goal" ? "shot "
                                                              : "pass or shot ") +
                      "samples in " + std::to_string(set.logs) + (set.logs == 1 ? " log" : " logs");
    for (const std::string& p : set.problems) why += "\n  " + p;
    throw Error(why);
  }
  for (const FormulaSamples& group : groups) {
    const std::vector<CalibrationSample>& samples = group.samples;
    FormulaCalibration f;
    f.name = group.name;
    f.kind = group.kind;
    f.samples = static_cast<int>(samples.size());
    std::vector<std::size_t> train, test;
    SplitSamples(samples.size(), options.holdout, options.seed, train, test);
    if (train.size() < 2 || test.size() < 2) {
      const int needed = SamplesNeeded(options.holdout);
      const std::string why = f.name + ": " + std::to_string(samples.size()) + " " +
                              ToString(f.kind) + " samples are too few to hold " +
                              Fixed(options.holdout * 100, 0) + " % out (" +
                              std::to_string(needed) + " needed, each part at least 2)";
      if (options.formula != "all") throw Error(why);
      report.skipped.push_back({f.name, f.kind, f.samples, needed, why});
      continue;
    }
    f.train = static_cast<int>(train.size());
    f.test = static_cast<int>(test.size());
    for (const auto& s : samples) f.success_rate += s.success ? 1 : 0;
    f.success_rate /= static_cast<double>(samples.size());

    const std::string where = config.file.empty() ? "(built-in strategy config)" : config.file;
    host.Require(f.name, sdk::PluginKind::kFormula, where, "/formulas");
    const auto formula = host.Create<sdk::Formula>(f.name);
    sdk::Params start = host.ResolveParams(f.name, config.OverridesFor(f.name));
    if (const auto rec = set.recorded_params.find(f.name); rec != set.recorded_params.end())
      for (std::size_t i = 0; i < start.size(); ++i)
        if (const auto v = rec->second.find(start.decls()[i].name); v != rec->second.end())
          start.Set(i, v->second);
    std::vector<CalibrationSample> training;
    for (std::size_t i : train) training.push_back(samples[i]);
    f.fit = FitFormula(f.name, *formula, start, training, set.field);
    const sdk::Params fitted(start.decls(), f.fit.values);
    f.before = Evaluate(Recorded(samples, test), Outcomes(samples, test), options.bins);
    std::vector<double> after;
    for (std::size_t i : test) after.push_back(Rescore(*formula, fitted, samples[i], set.field));
    f.after = Evaluate(after, Outcomes(samples, test), options.bins);
    report.formulas.push_back(std::move(f));
  }
  if (report.formulas.empty()) {
    std::string why = "no formula has enough samples to calibrate";
    for (const SkippedFormula& s : report.skipped) why += "\n  " + s.reason;
    throw Error(why);
  }
  return report;
}

Json CalibrationToJson(const CalibrationReport& r) {
  Json formulas = Json::array();
  for (const auto& f : r.formulas) {
    Json params = Json::array();
    for (const auto& p : f.fit.params)
      params.push_back({{"name", p.name},
                        {"before", p.before},
                        {"after", p.after},
                        {"min", p.min},
                        {"max", p.max},
                        {"fitted", p.fitted}});
    formulas.push_back({{"formula", f.name},
                        {"kind", ToString(f.kind)},
                        {"samples", f.samples},
                        {"train", f.train},
                        {"test", f.test},
                        {"success_rate", f.success_rate},
                        {"before", ScoresJson(f.before)},
                        {"after", ScoresJson(f.after)},
                        {"parameters", params},
                        {"fit",
                         {{"algorithm", f.fit.algorithm},
                          {"evaluations", f.fit.evaluations},
                          {"train_log_loss_before", f.fit.train_log_loss_before},
                          {"train_log_loss_after", f.fit.train_log_loss_after}}}});
  }
  Json skipped = Json::array();
  for (const SkippedFormula& s : r.skipped)
    skipped.push_back({{"formula", s.name},
                       {"kind", ToString(s.kind)},
                       {"samples", s.samples},
                       {"needed", s.needed},
                       {"reason", s.reason}});
  return {{"logs", r.logs},
          {"kick_records", r.kick_records},
          {"unresolved", r.unresolved},
          {"bad_records", r.bad_records},
          {"problems", r.problems},
          {"formulas", formulas},
          {"skipped", skipped}};
}

std::string FormatCalibration(const CalibrationReport& r) {
  std::ostringstream o;
  o << r.logs << (r.logs == 1 ? " log, " : " logs, ") << r.kick_records << " kick records ("
    << r.unresolved << " without an outcome before the log ended, " << r.bad_records
    << " dropped)\n";
  for (const auto& p : r.problems) o << "  note: " << p << "\n";
  for (const auto& s : r.skipped) o << "  skipped " << s.reason << "\n";
  for (const auto& f : r.formulas) {
    o << "\n"
      << f.name << " (" << ToString(f.kind) << "): " << f.samples << " samples, "
      << Fixed(f.success_rate * 100, 1) << " % succeeded; fitted on " << f.train
      << ", scored on the " << f.test << " held out\n";
    o << "  held out      log-loss   Brier     ECE\n";
    o << "  before        " << Fixed(f.before.log_loss, 4) << "     " << Fixed(f.before.brier, 4)
      << "    " << Fixed(f.before.ece, 4) << "\n";
    o << "  after         " << Fixed(f.after.log_loss, 4) << "     " << Fixed(f.after.brier, 4)
      << "    " << Fixed(f.after.ece, 4) << "\n";
    o << "  parameter            before      after       range\n";
    for (const auto& p : f.fit.params) {
      o << "  " << std::left << std::setw(20) << p.name << std::right << " " << std::setw(10)
        << Fixed(p.before, 4) << "  " << std::setw(10) << Fixed(p.after, 4) << "  ["
        << Fixed(p.min, 2) << ", " << Fixed(p.max, 2) << "]" << (p.fitted ? "" : " (not fitted)")
        << "\n";
    }
    o << "  reliability (held out, after): bin  count  predicted  observed  95 % interval\n";
    for (const auto& b : f.after.bins) {
      if (b.count == 0) continue;
      o << "    [" << Fixed(b.lo, 1) << ", " << Fixed(b.hi, 1) << ")  " << std::setw(5) << b.count
        << "  " << std::setw(9) << Fixed(b.predicted, 3) << "  " << std::setw(8)
        << Fixed(b.observed, 3) << "  [" << Fixed(b.ci_lo, 3) << ", " << Fixed(b.ci_hi, 3) << "]\n";
    }
    o << "  (" << f.fit.algorithm << ", " << f.fit.evaluations << " evaluations; training log-loss "
      << Fixed(f.fit.train_log_loss_before, 4) << " -> " << Fixed(f.fit.train_log_loss_after, 4)
      << ")\n";
  }
  return o.str();
}

Json CalibratedConfig(const std::string& base_path, const CalibrationReport& report) {
  namespace fs = std::filesystem;
  std::ifstream in(base_path);
  if (!in) throw Error(base_path + ": cannot read the strategy config to calibrate");
  std::stringstream text;
  text << in.rdbuf();
  Json c = ParseJson(text.str(), base_path);
  if (!c.is_object()) throw Error(base_path + ": expected a JSON object (a strategy config)");
  const fs::path folder = fs::absolute(fs::path(base_path)).parent_path();
  auto absolute = [&](const Json& p) {
    if (!p.is_string()) return p;
    const fs::path path(p.get<std::string>());
    return Json(path.is_absolute() ? path.string() : (folder / path).lexically_normal().string());
  };
  if (c.contains("trees") && c["trees"].is_object())
    for (auto& [key, value] : c["trees"].items()) value = absolute(value);
  if (c.contains("formations")) c["formations"] = absolute(c["formations"]);
  if (c.contains("plugin_paths") && c["plugin_paths"].is_array())
    for (auto& p : c["plugin_paths"]) p = absolute(p);
  if (!c.contains("plugins") || !c["plugins"].is_object()) c["plugins"] = Json::object();
  for (const auto& f : report.formulas) {
    if (!c.contains("formulas") || !c["formulas"].is_object()) c["formulas"] = Json::object();
    c["formulas"][f.kind == SampleKind::kShot ? "goal" : "pass"] = f.name;
    for (const auto& p : f.fit.params)
      if (p.fitted) c["plugins"][f.name][p.name] = p.after;
  }
  return c;
}

}  // namespace pbs
