// What the RefBox link and the recorder cost per message: framing and parsing a RefBox command,
// building and validating a 5 v 5 world state, appending a 100-byte packet to a log, reading it.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "pbs/core/recorder.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/world_state.h"

namespace {

using namespace pbs;

void BM_RefboxFrameAndParse(benchmark::State& state) {
  const std::string bytes =
      std::string(R"({ "robotID": 3, "command": "SUBSTITUTION", "targetTeam": "224.16.32.49" })") +
      '\0';
  refbox::Framer framer;
  refbox::Parser parser("224.16.32.49");
  std::vector<std::string> messages;
  for (auto _ : state) {
    messages.clear();
    framer.Feed(bytes, &messages);
    auto event = parser.Parse(messages.front());
    benchmark::DoNotOptimize(event);
  }
}
BENCHMARK(BM_RefboxFrameAndParse);

refbox::WorldStateInput FiveVersusFive() {
  refbox::WorldStateInput in;
  for (int i = 1; i <= 5; ++i) {
    sdk::TeamRobot r;
    r.id = i;
    r.pose = {-8.0 + 2.1 * i, 0.37 * i, 0.1 * i};
    r.velocity = {0.5, -0.25};
    in.world.team.push_back(r);
    in.robots.push_back({i, {1.0 * i, -0.5 * i, 0.0}, "Move", 0.1, 80});
    sdk::Opponent o;
    o.position = {1.0 + i, -1.3 * i};
    in.world.opponents.push_back(o);
  }
  return in;
}

void BM_WorldStateBuild5v5(benchmark::State& state) {
  const auto in = FiveVersusFive();
  for (auto _ : state) benchmark::DoNotOptimize(refbox::BuildWorldStateMessage(in, 12));
  state.counters["bytes"] = static_cast<double>(refbox::BuildWorldStateMessage(in, 12).size());
}
BENCHMARK(BM_WorldStateBuild5v5);

void BM_WorldStateValidate5v5(benchmark::State& state) {
  const std::string text = refbox::BuildWorldStateMessage(FiveVersusFive(), 12);
  for (auto _ : state) benchmark::DoNotOptimize(refbox::ValidateWorldState(text));
}
BENCHMARK(BM_WorldStateValidate5v5);

std::string BenchLog() {
  return (std::filesystem::temp_directory_path() / "pbs_bench.pbslog").string();
}

void BM_RecorderPacket100B(benchmark::State& state) {
  std::filesystem::remove(BenchLog());
  Recorder rec({.path = BenchLog()}, {});
  const std::string packet(100, 'x');
  double t = 0;
  for (auto _ : state) rec.Packet(LogDirection::kIn, LogChannel::kGame, 3, packet, t += 0.04);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 124);
}
BENCHMARK(BM_RecorderPacket100B);

void BM_LogReaderPacket100B(benchmark::State& state) {
  std::filesystem::remove(BenchLog());
  {
    Recorder rec({.path = BenchLog()}, {});
    const std::string packet(100, 'x');
    for (int i = 0; i < 100000; ++i)
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 3, packet, i * 0.04);
  }
  LogReader reader(BenchLog());
  LogRecord r;
  for (auto _ : state) {
    if (!reader.Next(&r)) reader.Rewind();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LogReaderPacket100B);

}  // namespace

BENCHMARK_MAIN();
