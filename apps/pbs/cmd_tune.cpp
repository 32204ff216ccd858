// `pbs tune`: CMA-ES over a tuning spec by self-play (docs/tuning.md). Everything but the command
// line is in pbs::tune (tune/), so the command moves with the other match-playing commands.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"

#ifndef PBS_TUNE_MISSING
#include "pbs/sim/opponents.h"
#include "pbs/tune/evaluate.h"
#include "pbs/tune/spec.h"
#include "pbs/tune/tuner.h"
#ifdef PBS_TUNE_MPI
#include "pbs/tune/mpi_runner.h"
#endif
#endif

namespace pbs::app {

#ifndef PBS_TUNE_MISSING
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnInterrupt(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
  std::signal(SIGTERM, SIG_DFL);
}

/// "3600", "90s", "30m", "1h", "1h30m" -> seconds.
double ParseDuration(const std::string& flag, const std::string& text) {
  double total = 0;
  std::size_t i = 0;
  bool any = false;
  while (i < text.size()) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text.substr(i), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || v < 0) break;
    i += used;
    double unit = 1;
    if (i < text.size()) {
      const char u = text[i];
      if (u == 'h')
        unit = 3600;
      else if (u == 'm')
        unit = 60;
      else if (u == 's')
        unit = 1;
      else
        break;
      ++i;
    }
    total += v * unit;
    any = true;
  }
  if (!any || i != text.size() || !(total > 0))
    throw UsageError(flag + ": expected a duration such as 3600, 90s, 30m, 1h or 1h30m, not '" +
                     text + "'");
  return total;
}

}  // namespace
#endif

int RunTune(const Args& args) {
  ArgParser p("pbs tune",
              "Tunes a strategy config's heat-map weights and thresholds by self-play: CMA-ES "
              "over a tuning spec, each candidate playing simulated matches against a panel "
              "of opponents on common seeds.",
              "[--spec FILE] [--config FILE] [--out DIR] [--jobs N] [--budget MATCHES] "
              "[--time DURATION] [--matches K] [--duration SECONDS] [--panel LIST] "
              "[--population N] [--sigma X] [--seed N] [--generations N] [--validate N] "
              "[--validation-seed N] [--resume] [--mpi [--worker-timeout SECONDS]]");
  p.Option("--spec", "FILE", "the tuning spec (default: config/tuning/default.json)")
      .Option("--config", "FILE", "the starting strategy config (default: the shipped one)")
      .Option("--out", "DIR", "checkpoint, report and tuned config (default: tune-out)")
      .Option("--jobs", "N", "matches played at once on this machine (default: all cores)")
      .Option("--budget", "MATCHES", "stop before a generation would pass this many matches")
      .Option("--time", "DURATION", "stop before a generation would end past this (90m, 1h)")
      .Option("--matches", "K", "matches per panel opponent per candidate (default 1)")
      .Option("--duration", "SECONDS", "simulated time of one match (default 300)")
      .Option("--panel", "LIST",
              "comma-separated opponents: ball-chaser, static, zone, press, incumbent "
              "(with the earlier bests); default all")
      .Option("--population", "N", "candidates per generation (default 4 + 3 ln parameters)")
      .Option("--sigma", "X", "CMA-ES initial step in the unit box of the bounds (default 0.1)")
      .Option("--seed", "N", "seed of the search: CMA-ES and the match seeds (default 1)")
      .Option("--generations", "N", "stop after N generations")
      .Option("--validate", "N",
              "held-out matches per validation series (default 40; 0 skips the validation)")
      .Option("--validation-seed", "N", "first held-out seed (default 900000)")
      .Option("--worker-timeout", "SECONDS",
              "MPI: a match not answered in this wall time is played elsewhere (default 300)")
      .Switch("--resume", "continue from DIR/checkpoint.json")
      .Switch("--mpi",
              "rank 0 searches, the other ranks play (under mpirun or srun; implied when "
              "started by either)")
      .Epilog(
          "Ctrl-C finishes the matches in flight and writes the outputs of the last whole "
          "generation. See docs/tuning.md.");
  if (!p.Parse(args)) return 0;
#ifdef PBS_TUNE_MISSING
  throw Error(PBS_TUNE_MISSING);
#else
  tune::TuneOptions o;
  o.out_dir = p.Value("--out", "tune-out");
  o.matches_per_opponent = static_cast<int>(p.Integer("--matches", 1, 1, 1000));
  o.duration_s = p.Number("--duration", 300, 1, 1e5, "simulated seconds");
  o.population = static_cast<int>(p.Integer("--population", 0, 5, 10000));
  o.sigma0 = p.Number("--sigma", 0.1, 1e-4, 1, "in the unit box");
  o.seed = static_cast<std::uint32_t>(p.Integer("--seed", 1, 0, 0x7FFFFFFFL));
  o.budget_matches = p.Integer("--budget", 0, 1, 100000000);
  if (p.Has("--time")) o.time_s = ParseDuration("--time", p.Value("--time"));
  o.max_generations = static_cast<int>(p.Integer("--generations", 0, 1, 1000000));
  o.validation_matches = static_cast<int>(p.Integer("--validate", 40, 0, 100000));
  o.validation_seed =
      static_cast<std::uint32_t>(p.Integer("--validation-seed", 900000, 2, 0x7FFFFFFFL));
  o.resume = p.Has("--resume");
  if (p.Has("--panel")) {
    o.yardsticks.clear();
    o.play_incumbent = false;
    std::vector<std::string> known = sim::OpponentKindNames();
    known.push_back("incumbent");
    std::string list = p.Value("--panel");
    std::size_t at = 0;
    while (at <= list.size()) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      const std::string name = list.substr(at, comma - at);
      at = comma + 1;
      if (name == "incumbent") {
        o.play_incumbent = true;
        continue;
      }
      const auto kind = sim::OpponentKindFromName(name);
      if (!kind || *kind == sim::OpponentKind::kPbs)
        throw UsageError("--panel: unknown opponent '" + name +
                         "' (expected ball-chaser, static, zone, press or incumbent)" +
                         DidYouMean(name, known));
      o.yardsticks.push_back(*kind);
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = static_cast<int>(p.Integer("--jobs", cores, 1, 4096));

  const StrategyConfig start = LoadStrategyConfigOrDefault(p.Value("--config"));
  const std::string spec_path = p.Value("--spec", ShareDir() + "/config/tuning/default.json");
  PluginHost host;
  PreparePluginHost(host, start);
  const tune::TuningSpec spec = tune::LoadTuningSpec(spec_path, start, host);

  tune::PlayerSetup setup;
  setup.spec = &spec;
  setup.start = start;
  setup.work_dir = (std::filesystem::path(o.out_dir) / "candidates").string();
  setup.prepare_host = [](PluginHost& h, const StrategyConfig& c) { PreparePluginHost(h, c); };

  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
#ifdef PBS_TUNE_MPI
  if (p.Has("--mpi") || tune::StartedByMpiLauncher()) {
    return tune::RunMpiTune(spec, start, o, setup,
                            p.Number("--worker-timeout", 300, 0.1, 1e6, "seconds"), g_stop,
                            std::cerr);
  }
#else
  if (p.Has("--mpi"))
    throw Error(
        "this pbs was built without MPI (OpenMPI: libopenmpi-dev, openmpi-bin); "
        "use --jobs N on one machine");
#endif
  tune::LocalRunner runner(setup, jobs);
  std::cerr << "pbs tune: " << spec.params.size() << " parameters from " << spec_path << ", "
            << jobs << " matches at once\n";
  const tune::TuneResult r = tune::RunTuner(spec, start, o, runner, g_stop, std::cerr);
  return r.interrupted ? 130 : 0;
#endif
}

}  // namespace pbs::app
