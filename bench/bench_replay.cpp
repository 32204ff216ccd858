// The GUI's replay of a match log (docs/benchmarks.md, "GUI replay"): opening a 10-minute log
// (reading it into the index of ticks), a seek from the start to its end (the strategy re-run on
// every recorded tick, as a seek backwards does: it restarts from the start), and a seek back to
// the middle from the end. The log is recorded once per run: a seeded 10-minute embedded match
// with the shipped config, PBS against PBS, in the temp folder.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "pbs/core/config.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/gui/replay.h"
#include "pbs/sim/match.h"

namespace {

std::string Config() {
  return std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
}

/// The 10-minute log (recorded on first use).
const std::string& TenMinuteLog() {
  static const std::string path = [] {
    const auto p = std::filesystem::temp_directory_path() / "pbs-bench-replay-10min.pbslog";
    std::filesystem::remove(p);
    pbs::sim::MatchOptions o;
    o.seed = 5;
    o.duration_s = 600;
    o.ours = o.theirs = pbs::LoadStrategyConfig(Config());
    pbs::PluginHost host;
    pbs::PreparePluginHost(host, o.ours);
    pbs::LogHeader h = pbs::MakeLogHeader(Config(), "", "bench_replay");
    h.network_config_text = pbs::link::MatchNetworkJson(o.codec).dump(2);
    pbs::RecorderOptions ro;
    ro.path = p.string();
    pbs::Recorder recorder(ro, h);
    o.recorder = &recorder;
    pbs::sim::Match match(o, host, host);
    match.Run();
    return p.string();
  }();
  return path;
}

pbs::gui::ReplaySourceOptions Options() {
  pbs::gui::ReplaySourceOptions o;
  o.log_path = TenMinuteLog();
  return o;
}

void BM_ReplayOpenTenMinuteLog(benchmark::State& state) {
  TenMinuteLog();
  for (auto _ : state) {
    pbs::gui::ReplaySource source(Options());
    state.counters["ticks"] = static_cast<double>(source.tick_count());
    state.counters["log_mb"] =
        static_cast<double>(std::filesystem::file_size(TenMinuteLog())) / 1e6;
  }
}
BENCHMARK(BM_ReplayOpenTenMinuteLog)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ReplaySeekStartToEnd(benchmark::State& state) {
  pbs::gui::ReplaySource source(Options());
  const std::int64_t end = source.tick_count() - 1;
  for (auto _ : state) {
    state.PauseTiming();
    source.Seek(0);  // a restart: the next seek runs every tick
    state.ResumeTiming();
    source.Seek(end);
  }
  state.counters["ticks"] = static_cast<double>(end);
  state.counters["us_per_tick"] = source.last_seek_ms() * 1000 / static_cast<double>(end);
}
BENCHMARK(BM_ReplaySeekStartToEnd)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReplaySeekEndBackToMiddle(benchmark::State& state) {
  pbs::gui::ReplaySource source(Options());
  const std::int64_t end = source.tick_count() - 1;
  for (auto _ : state) {
    state.PauseTiming();
    source.Seek(end);
    state.ResumeTiming();
    source.Seek(end / 2);  // backwards: restart and re-run half the log
  }
}
BENCHMARK(BM_ReplaySeekEndBackToMiddle)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
