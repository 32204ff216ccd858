// `pbs calibrate LOG...`: fits the pass and goal formulae's declared parameters to the outcomes of
// the kicks the logs recorded, and reports how well calibrated they were before and after on a
// held-out part (pbs/core/calibration.h, docs/calibration.md).
#include <unistd.h>

#include <fstream>
#include <iostream>

#include "commands.h"
#include "pbs/core/calibration.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"

namespace pbs::app {
namespace {

/// A progress bar on stderr while logs are read: redrawn in place on a terminal, one line per
/// log otherwise (so a redirected stderr stays readable).
class Progress {
 public:
  explicit Progress(std::size_t logs) : logs_(logs), tty_(isatty(2) != 0) {}
  void Update(std::size_t index, double fraction, const std::string& path) {
    if (!tty_) return;
    const double total = (static_cast<double>(index) + fraction) / static_cast<double>(logs_);
    const int filled = static_cast<int>(total * kWidth);
    std::cerr << "\rreading logs [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << index + 1
              << "/" << logs_ << " " << path << "\033[K" << std::flush;
  }
  void Done(std::size_t index, const std::string& path, std::size_t samples) {
    if (tty_) {
      Update(index, 1.0, path);
      if (index + 1 == logs_) std::cerr << "\n";
    } else {
      std::cerr << "read " << index + 1 << "/" << logs_ << " " << path << " (" << samples
                << " samples so far)\n";
    }
  }

 private:
  static constexpr int kWidth = 30;
  std::size_t logs_;
  bool tty_;
};

}  // namespace

int RunCalibrate(const Args& args) {
  ArgParser p("pbs calibrate",
              "Fit the pass and goal formulae's declared parameters to what happened: every pass "
              "and shot the logs recorded, scored before and after on a held-out part.",
              "LOG... [--formula pass|goal|all] [--holdout F] [--seed N] [--config FILE] "
              "[--out FILE] [--png FILE] [--json]");
  p.Option("--formula", "pass|goal|all", "which formulae to fit (default all)")
      .Option("--holdout", "F", "the fraction of each formula's samples held out (default 0.3)")
      .Option("--seed", "N", "of the random split into training and held-out parts (default 1)")
      .Option("--config", "FILE",
              "the strategy config the fitted values go into (default the shipped one)")
      .Option("--out", "FILE", "write that config with the fitted parameters (loads with --config)")
      .Option("--png", "FILE",
              "the reliability diagram (held out; red before, blue after; one per formula: "
              "FILE's name gets -FORMULA before .png)")
      .Switch("--json", "print the report as JSON for machines")
      .Positionals(1, 100000)
      .Epilog(
          "Samples come from the logs' kick records (pbs match --log, pbs station --log): the\n"
          "formula's inputs and probability when the kick was decided, the outcome from the\n"
          "decision records after it. The fit is maximum likelihood with NLopt (Subplex) within\n"
          "each parameter's declared range. Exit status: 0 when every formula was fitted;\n"
          "3 when --formula all skipped one with too few samples (the others are reported and\n"
          "written, the skipped one is named on stderr); 2 for bad input (no samples at all, a\n"
          "log that is not one, a formula without parameters). docs/calibration.md.");
  if (!p.Parse(args)) return 0;
  CalibrationOptions options;
  options.formula = p.Value("--formula", "all");
  if (options.formula != "pass" && options.formula != "goal" && options.formula != "all")
    throw UsageError("--formula: expected pass, goal or all, not '" + options.formula + "'" +
                     DidYouMean(options.formula, {"pass", "goal", "all"}));
  options.holdout = p.Number("--holdout", 0.3, 0.05, 0.95, "a fraction");
  options.seed = static_cast<unsigned>(p.Integer("--seed", 1, 0, 4294967295L));

  const std::string config_path = p.Has("--config") ? p.Value("--config") : DefaultConfigPath();
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);

  SampleSet set;
  const auto& logs = p.positionals();
  Progress progress(logs.size());
  for (std::size_t i = 0; i < logs.size(); ++i) {
    LogReader reader(logs[i]);
    ExtractSamples(reader, set, [&](double f) { progress.Update(i, f, logs[i]); });
    progress.Done(i, logs[i], set.samples.size());
  }
  const CalibrationReport report = Calibrate(set, host, config, options);

  if (p.Has("--out")) {
    const std::string out = p.Value("--out");
    std::ofstream f(out);
    f << CalibratedConfig(config_path, report).dump(2) << "\n";
    if (!f) throw Error(out + ": cannot write the calibrated config");
  }
  if (p.Has("--png")) {
    std::string base = p.Value("--png");
    if (base.size() > 4 && base.substr(base.size() - 4) == ".png")
      base = base.substr(0, base.size() - 4);
    for (const auto& f : report.formulas)
      WriteReliabilityPng(f.before, f.after, base + "-" + f.name + ".png");
  }
  if (p.Has("--json"))
    std::cout << CalibrationToJson(report).dump() << "\n";
  else
    std::cout << FormatCalibration(report);
  // A formula left out (--formula all, too few samples): the others are reported and written,
  // the status says the result is partial.
  for (const SkippedFormula& s : report.skipped)
    std::cerr << "pbs calibrate: skipped " << s.reason << "\n";
  return report.skipped.empty() ? 0 : 3;
}

}  // namespace pbs::app
