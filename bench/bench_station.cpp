// The base station loop's latency (pbs::Station over real UDP on loopback): five fake robots send
// their reports, the station steps once (poll, strategy tick, a command to every robot, world
// state, decision record), and the time runs until every robot has received its command.
// Target: p99 <= 2 ms (docs/benchmarks.md, "Station").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/percentile.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/station.h"
#include "pbs/core/strategy.h"

namespace {

using namespace pbs;

RobotReport ReportOf(int id) {
  RobotReport r;
  const double x = -4.5 + 1.4 * (id - 1), y = (id % 2 == 0 ? 1.2 : -1.0);
  r.pose = {x, y, 0};
  r.ball.seen = true;
  r.ball.relative = {0.8 - x, 0.3 - y};
  r.ball.confidence = 0.9;
  r.opponents.push_back({{2.5 - x, -0.5 - y}, 0.8});
  r.opponents.push_back({{-1.0 - x, 1.5 - y}, 0.8});
  return r;
}

// `pace_ms` > 0 sleeps that long between steps (outside the timing), as the real loop sleeps
// between its ticks: a loop that never sleeps is preempted by the scheduler every time slice on a
// shared machine, and its tail then measures the other processes, not the station.
void BM_StationPacketToCommand(benchmark::State& state, const char* codec, bool record,
                               int pace_ms) {
  link::UdpNetwork station_udp(/*loopback_only=*/true);
  link::UdpNetwork robot_udp(/*loopback_only=*/true);
  link::NetworkConfig config;
  config.codec = codec;
  std::vector<std::unique_ptr<link::RobotSide>> robots;
  for (int id = 1; id <= 5; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = 0x7F000001;
    config.robots.push_back(a);
  }
  for (auto& a : config.robots) {
    robots.push_back(std::make_unique<link::RobotSide>(config, a.id, robot_udp));
    a.command_port = robots.back()->command_endpoint().port;
    a.debug_robot_port = robots.back()->debug_endpoint().port;
  }
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json"),
                    host);
  StationOptions options;
  options.use_refbox = false;
  options.record = record;
  const auto log = std::filesystem::temp_directory_path() / "bench_station.pbslog";
  std::filesystem::remove(log);
  options.log_path = log.string();
  Station station(options, config, strategy, station_udp);
  for (std::size_t i = 0; i < robots.size(); ++i)
    robots[i]->set_report_target(station.link().report_endpoint(config.robots[i].id));

  std::vector<double> latencies_us;
  latencies_us.reserve(1 << 14);
  std::vector<RobotCommand> commands;
  for (auto _ : state) {
    if (pace_ms > 0) {
      state.PauseTiming();
      std::this_thread::sleep_for(std::chrono::milliseconds(pace_ms));
      state.ResumeTiming();
    }
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < robots.size(); ++i)
      robots[i]->SendReport(ReportOf(static_cast<int>(i) + 1));
    station_udp.Wait(0.1);
    station.Step();
    for (auto& robot : robots) {
      commands.clear();
      for (int tries = 0; commands.empty(); ++tries) {
        if (tries > 1000) return state.SkipWithError("a command never arrived");
        robot_udp.Wait(0.1);
        robot->PollCommands(commands);
      }
    }
    latencies_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  state.counters["p50_us"] = Percentile(latencies_us, 0.50);
  state.counters["p99_us"] = Percentile(latencies_us, 0.99);
  state.counters["max_us"] = *std::max_element(latencies_us.begin(), latencies_us.end());
  state.counters["tick_us"] = strategy.last().timing.total;
  std::filesystem::remove(log);
}

BENCHMARK_CAPTURE(BM_StationPacketToCommand, native, "native", false, 0)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StationPacketToCommand, native_recording, "native", true, 0)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StationPacketToCommand, lar_text, "lar-text", false, 0)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StationPacketToCommand, lar_text_recording, "lar-text", true, 0)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StationPacketToCommand, native_recording_paced, "native", true, 5)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StationPacketToCommand, lar_text_recording_paced, "lar-text", true, 5)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
