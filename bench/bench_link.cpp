// Robot link: codec costs per message, the team's traffic at 25 Hz in each codec, and the
// robot packet in -> command out round trip over loopback UDP. Figures in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "pbs/core/link/robot_link.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/percentile.h"

namespace {

using namespace pbs;
using namespace pbs::link;

/// A full 5 v 5 report: the ball, four teammates, five opponents, every diagnostic.
RobotReport FullReport() {
  RobotReport r;
  r.robot_id = 3;
  r.sequence = 77;
  r.pose = {-3.25, 1.75, 0.5};
  r.ball = {true, {2.5, -0.75}, 0.8, false, 3};
  for (int i = 0; i < 4; ++i) r.teammates.push_back({{1.0 + i, -2.0 + i}, 0.7});
  for (int i = 0; i < 5; ++i) r.opponents.push_back({{3.0 + i, 1.5 - i}, 0.6});
  Diagnostics& d = r.diagnostics;
  d = {88.5, 90.5,  97, 95,   100,  181.25, 42,    -7, 271.5, 55.5, 54.5,      12.5,
       11.5, 41.25, 2,  37.5, 63.5, 22,     55.25, 71, false, 33.5, "a1b2c3d", 41.25};
  return r;
}

RobotCommand Command() {
  RobotCommand c;
  c.robot_id = 3;
  c.command.skill_id = sdk::kSkillKick;
  c.command.args = {10.25, -1.5, 1, 0.75, -0.25, 0, 0};
  return c;
}

void BM_EncodeReport(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  const RobotReport r = FullReport();
  std::vector<std::uint8_t> b;
  for (auto _ : state) {
    codec->EncodeReport(r, b);
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["bytes"] = static_cast<double>(b.size());
}

void BM_DecodeReport(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  std::vector<std::uint8_t> b;
  codec->EncodeReport(FullReport(), b);
  RobotReport out;
  for (auto _ : state) {
    const DecodeResult res = codec->DecodeReport(b, out);
    benchmark::DoNotOptimize(res);
    if (!res.ok()) state.SkipWithError("decode failed");
  }
}

void BM_EncodeCommand(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  const RobotCommand c = Command();
  std::vector<std::uint8_t> b;
  for (auto _ : state) {
    codec->EncodeCommand(c, b);
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["bytes"] = static_cast<double>(b.size());
}

void BM_DecodeCommand(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  std::vector<std::uint8_t> b;
  codec->EncodeCommand(Command(), b);
  RobotCommand out;
  for (auto _ : state) {
    const DecodeResult res = codec->DecodeCommand(b, out);
    benchmark::DoNotOptimize(res);
  }
}

PidMessage GainsSet() {
  PidMessage m;
  m.type = PidMessage::Type::kSet;
  m.robot_id = 3;
  m.skill = 1;
  m.gains = {1.25, 0.5, 0.0625, 2, 0, 0, 0, 0, 0.75, 0.125, 3};
  return m;
}

void BM_EncodePid(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  const PidMessage m = GainsSet();
  std::vector<std::uint8_t> b;
  for (auto _ : state) {
    codec->EncodePid(m, b);
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["bytes"] = static_cast<double>(b.size());
}

void BM_DecodePid(benchmark::State& state, const char* codec_name) {
  const auto codec = MakeCodec(codec_name);
  std::vector<std::uint8_t> b;
  codec->EncodePid(GainsSet(), b);
  PidMessage out;
  for (auto _ : state) {
    const DecodeResult res = codec->DecodePid(b, PidDirection::kToRobot, out);
    benchmark::DoNotOptimize(res);
  }
}

/// The team's traffic: five robots, a report up and a command down each, 25 times a second.
/// `diagnostics_every`: native robots may send the diagnostics with every Nth report only.
void BM_TeamTraffic(benchmark::State& state, const char* codec_name, int diagnostics_every) {
  const auto codec = MakeCodec(codec_name);
  std::vector<std::uint8_t> b;
  RobotReport full = FullReport();
  RobotReport light = full;
  light.has_diagnostics = false;
  codec->EncodeReport(full, b);
  const double full_bytes = static_cast<double>(b.size());
  codec->EncodeReport(light, b);
  const double light_bytes = static_cast<double>(b.size());  // lar-text: always the full text
  codec->EncodeCommand(Command(), b);
  const double command_bytes = static_cast<double>(b.size());
  const double report_bytes =
      (full_bytes + (diagnostics_every - 1) * light_bytes) / diagnostics_every;
  constexpr double kUdpIpHeader = 28;  // IPv4 20 + UDP 8
  constexpr double kRobots = 5, kRateHz = 25, kLimitBitS = 2.2e6;
  double payload_bit_s = 0, wire_bit_s = 0;
  for (auto _ : state) {
    payload_bit_s = kRobots * kRateHz * (report_bytes + command_bytes) * 8;
    wire_bit_s = kRobots * kRateHz * (report_bytes + command_bytes + 2 * kUdpIpHeader) * 8;
    benchmark::DoNotOptimize(wire_bit_s);
  }
  state.counters["report_B"] = report_bytes;
  state.counters["command_B"] = command_bytes;
  state.counters["payload_kbit_s"] = payload_bit_s / 1000;
  state.counters["payload_pct"] = payload_bit_s / kLimitBitS * 100;
  state.counters["with_udp_ip_kbit_s"] = wire_bit_s / 1000;
  state.counters["pct_of_2.2Mbit"] = wire_bit_s / kLimitBitS * 100;
}

/// A fake robot sends a report; the link polls it, a stand-in for the tick answers with a
/// command; the robot receives it. Real UDP sockets on 127.0.0.1.
void BM_LoopbackRoundTrip(benchmark::State& state, const char* codec_name) {
  UdpNetwork udp(/*loopback_only=*/true);
  NetworkConfig config;
  config.codec = codec_name;
  RobotAddress a;
  a.id = 1;
  a.address = 0x7F000001;
  config.robots.push_back(a);
  RobotSide robot(config, 1, udp);
  config.robots[0].command_port = robot.command_endpoint().port;
  config.robots[0].debug_robot_port = robot.debug_endpoint().port;
  RobotLink link(config, udp);
  robot.set_report_target(link.report_endpoint(1));
  const RobotReport report = FullReport();
  std::vector<RobotReport> reports;
  std::vector<RobotCommand> commands;
  std::vector<double> latencies_us;
  latencies_us.reserve(1 << 16);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    robot.SendReport(report);
    reports.clear();
    for (int tries = 0; reports.empty(); ++tries) {
      if (tries > 1000) return state.SkipWithError("the report never arrived");
      udp.Wait(0.1);
      link.Poll(reports);
    }
    RobotCommand c = Command();  // the tick's stand-in: answer the robot that reported
    c.robot_id = reports[0].robot_id;
    link.Send(c);
    commands.clear();
    for (int tries = 0; commands.empty(); ++tries) {
      if (tries > 1000) return state.SkipWithError("the command never arrived");
      udp.Wait(0.1);
      robot.PollCommands(commands);
    }
    latencies_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  state.counters["p50_us"] = Percentile(latencies_us, 0.50);
  state.counters["p99_us"] = Percentile(latencies_us, 0.99);
  state.counters["max_us"] = *std::max_element(latencies_us.begin(), latencies_us.end());
}

BENCHMARK_CAPTURE(BM_EncodeReport, native, "native");
BENCHMARK_CAPTURE(BM_EncodeReport, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_DecodeReport, native, "native");
BENCHMARK_CAPTURE(BM_DecodeReport, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_EncodeCommand, native, "native");
BENCHMARK_CAPTURE(BM_EncodeCommand, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_DecodeCommand, native, "native");
BENCHMARK_CAPTURE(BM_DecodeCommand, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_EncodePid, native, "native");
BENCHMARK_CAPTURE(BM_EncodePid, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_DecodePid, native, "native");
BENCHMARK_CAPTURE(BM_DecodePid, lar_text, "lar-text");
BENCHMARK_CAPTURE(BM_TeamTraffic, native, "native", 1)->Iterations(1);
BENCHMARK_CAPTURE(BM_TeamTraffic, native_diagnostics_5Hz, "native", 5)->Iterations(1);
BENCHMARK_CAPTURE(BM_TeamTraffic, lar_text, "lar-text", 1)->Iterations(1);
BENCHMARK_CAPTURE(BM_LoopbackRoundTrip, native, "native")->Iterations(20000);
BENCHMARK_CAPTURE(BM_LoopbackRoundTrip, lar_text, "lar-text")->Iterations(20000);

}  // namespace
BENCHMARK_MAIN();
