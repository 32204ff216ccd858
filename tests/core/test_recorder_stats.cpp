// Consumers of match logs: link statistics (`pbs log stats`) and replay (`pbs replay`).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pbs/core/json.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/log_stats.h"
#include "pbs/core/messages.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "test_util.h"

namespace pbs {
namespace {

using test::RunPbs;

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_log_stats", name);
}

// Ten seconds at 25 Hz: robot 1 always there, robot 2 away from 3 s to 5 s (its sequence
// numbers, the first byte, go on counting as a real robot's would), robot 3 only commanded.
// A decision every 50 ms; robot 1 repeats one packet (a duplicate) at 6 s.
std::string MatchLog() {
  const std::string path = Fresh("match.pbslog");
  Recorder rec({.path = path}, {});
  for (int k = 0; k < 250; ++k) {
    const double t = k * 0.04;
    const std::string seq(1, static_cast<char>(k % 128));
    rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, seq + "r1", t);
    if (k == 150) rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, seq + "r1", t + 0.001);
    if (t < 3.0 - 1e-9 || t >= 5.0 - 1e-9)
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 2, seq + "r2", t + 0.002);
    rec.Packet(LogDirection::kOut, LogChannel::kGame, 3, "cmd", t + 0.003);
    if (k % 2 == 0) rec.Decision("{\"tick\":" + std::to_string(k / 2) + "}", t + 0.01);
  }
  rec.Refbox(LogDirection::kIn, R"({"command":"START","targetTeam":""})", 0.5);
  rec.Refbox(LogDirection::kOut, R"({"type":"worldstate"})", 0.6);
  rec.Decision("{\"tick\":\"last\"}", 10.0);
  return path;
}

TEST(LogStats, ARobotMissingForAStretchShowsAsAGap) {
  const std::string path = MatchLog();
  LogReader reader(path);
  const LogStats s = ComputeLogStats(reader);
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.decisions, 126u);
  EXPECT_EQ(s.refbox_in, 1u);
  EXPECT_EQ(s.refbox_out, 1u);
  ASSERT_EQ(s.robots.size(), 3u);
  const RobotLinkStats& r1 = s.robots[0];
  const RobotLinkStats& r2 = s.robots[1];
  const RobotLinkStats& r3 = s.robots[2];
  EXPECT_EQ(r1.robot_id, 1);
  EXPECT_EQ(r1.packets_in, 251u);
  EXPECT_EQ(r1.gaps_over_threshold, 0);
  EXPECT_NEAR(r1.longest_gap_s, 0.04, 1e-6);
  EXPECT_NEAR(r1.mean_rate_hz, 25.1, 1e-9);
  EXPECT_DOUBLE_EQ(r1.loss_from_rate, 0.0);

  EXPECT_EQ(r2.packets_in, 200u);
  EXPECT_EQ(r2.gaps_over_threshold, 1);
  EXPECT_NEAR(r2.longest_gap_s, 2.04, 1e-6);  // last packet at 2.962 s, next at 5.002 s
  EXPECT_NEAR(r2.longest_gap_start_s, 2.962, 1e-6);
  EXPECT_NEAR(r2.time_in_gaps_s, 2.04, 1e-6);
  EXPECT_NEAR(r2.mean_rate_hz, 20.0, 1e-9);
  EXPECT_NEAR(r2.loss_from_rate, 0.2, 1e-9);
  EXPECT_FALSE(r2.loss_from_sequence);  // no decoder given

  EXPECT_EQ(r3.packets_in, 0u);
  EXPECT_EQ(r3.packets_out, 250u);
  EXPECT_DOUBLE_EQ(r3.longest_gap_s, 10.0);
  EXPECT_DOUBLE_EQ(r3.loss_from_rate, 1.0);

  const std::string table = FormatLogStats(s, {});
  EXPECT_THAT(table, ::testing::HasSubstr(
                         "robot       in      out   rate Hz longest gap s  gaps>100ms    loss"));
  EXPECT_THAT(table, ::testing::HasSubstr(
                         "    2      200        0     20.00         2.040           1   20.0%"));
}

TEST(LogStats, SequenceNumbersCountLossWhenADecoderIsGiven) {
  const std::string path = MatchLog();
  LogReader reader(path);
  LogStatsOptions o;
  o.decode_sequence = [](std::string_view bytes) -> std::optional<std::uint32_t> {
    if (bytes.size() < 2 || bytes[1] != 'r') return std::nullopt;
    return static_cast<unsigned char>(bytes[0]);
  };
  o.sequence_modulus = 128;
  const LogStats s = ComputeLogStats(reader, o);
  ASSERT_EQ(s.robots.size(), 3u);
  ASSERT_TRUE(s.robots[1].loss_from_sequence);
  EXPECT_EQ(s.robots[1].sequence_lost, 50u);  // 3.00 .. 4.96 s
  EXPECT_NEAR(*s.robots[1].loss_from_sequence, 50.0 / 250.0, 1e-9);
  EXPECT_EQ(s.robots[0].sequence_lost, 0u);
  EXPECT_EQ(s.robots[0].sequence_duplicates, 1u);
  EXPECT_DOUBLE_EQ(*s.robots[0].loss_from_sequence, 0.0);
  EXPECT_FALSE(s.robots[2].loss_from_sequence);  // nothing received
  const Json j = LogStatsToJson(s, o);
  EXPECT_EQ(j["robots"][1]["sequence_lost"], 50);
  EXPECT_THAT(FormatLogStats(s, o), ::testing::HasSubstr("20.0%  20.0%"));
}

// The real `pbs` executable; returns the exit status, fills stdout and stderr.
TEST(PbsLogStats, TableAndJson) {
  const std::string path = MatchLog();
  std::string out, err;
  ASSERT_EQ(RunPbs("log stats " + path, &out, &err), 0) << err;
  // The decision records here list no robots: the time out of the world is not known ("-").
  EXPECT_THAT(out, ::testing::HasSubstr("    2      200        0     20.00         2.040           "
                                        "1   20.0%         0               -\n"));
  ASSERT_EQ(RunPbs("log stats " + path + " --json --gap-ms 50", &out, &err), 0) << err;
  const Json j = Json::parse(out);
  EXPECT_EQ(j["robots"][1]["robot"], 2);
  EXPECT_EQ(j["robots"][1]["gaps_over_threshold"], 1);
  EXPECT_DOUBLE_EQ(j["gap_threshold_s"].get<double>(), 0.05);
  EXPECT_EQ(RunPbs("log stats /nonexistent.pbslog", &out, &err), 2);
  EXPECT_EQ(err, "pbs log: /nonexistent.pbslog: cannot open: No such file or directory\n");
  EXPECT_EQ(RunPbs("log stat " + path, &out, &err), 2);
  EXPECT_EQ(err,
            "pbs log: unknown subcommand 'stat' (did you mean 'stats'?) (see pbs log --help)\n");
}

TEST(Replay, PlaysRecordsInOrderWithTheirTimes) {
  const std::string path = Fresh("replay.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, "a", 1.0);
    rec.Decision("{\"n\":1}", 1.5);
    rec.Packet(LogDirection::kIn, LogChannel::kGame, 2, "b", 2.0);
    rec.Refbox(LogDirection::kIn, "{}", 2.5);
    rec.Decision("{\"n\":2}", 3.0);
    rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, "c", 5.0);
  }
  LogReader reader(path);
  // A fake clock: sleeping moves it on.
  double now = 100;
  std::vector<double> wall;
  ReplayOptions o;
  o.speed = 2;
  o.now_s = [&] { return now; };
  o.sleep_s = [&](double s) { now += s; };
  std::vector<double> times;
  ReplaySummary s = Replay(reader, o, [&](const LogRecord& r) {
    times.push_back(r.time_s);
    wall.push_back(now);
  });
  EXPECT_EQ(times, (std::vector<double>{1.0, 1.5, 2.0, 2.5, 3.0, 5.0}));
  EXPECT_EQ(wall, (std::vector<double>{100, 100.25, 100.5, 100.75, 101, 102}));
  EXPECT_EQ(s.records, 6u);
  EXPECT_EQ(s.ticks, 2u);
  // A time window; speed 0 never sleeps.
  o.speed = 0;
  o.from_s = 1.6;
  o.to_s = 3.0;
  times.clear();
  s = Replay(reader, o, [&](const LogRecord& r) { times.push_back(r.time_s); });
  EXPECT_EQ(times, (std::vector<double>{2.0, 2.5, 3.0}));
  EXPECT_EQ(s.skipped, 3u);

  // Tick inputs: what came in since the last decision, and the decision.
  std::vector<RecordedTick> ticks;
  s = ForEachTickInput(reader, ReplayOptions{}, [&](const RecordedTick& t) { ticks.push_back(t); });
  ASSERT_EQ(ticks.size(), 2u);
  EXPECT_EQ(s.ticks, 2u);
  EXPECT_EQ(ticks[0].index, 0u);
  EXPECT_EQ(ticks[0].packets.size(), 1u);
  EXPECT_EQ(ticks[0].recorded_decision, "{\"n\":1}");
  EXPECT_DOUBLE_EQ(ticks[1].time_s, 3.0);
  ASSERT_EQ(ticks[1].packets.size(), 1u);
  EXPECT_EQ(ticks[1].packets[0].payload, "b");
  ASSERT_EQ(ticks[1].refbox.size(), 1u);
}

TEST(Replay, RerunFeedsEachTickAndComparesItsDecision) {
  const std::string path = Fresh("rerun.pbslog");
  {
    Recorder rec({.path = path}, {});
    for (int k = 0; k < 4; ++k) {
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, std::to_string(k), k * 0.1);
      rec.Decision("{\"skill\": \"Move\", \"k\": " + std::to_string(k) + "}", k * 0.1 + 0.01);
    }
  }
  LogReader reader(path);
  // A stand-in for the strategy tick: decides from the packet it was given, and differently
  // from the recorded run on the third tick.
  std::vector<bool> results;
  const RerunSummary s = RerunTicks(
      reader, {},
      [](const RecordedTick& in) {
        const std::string k = in.packets.at(0).payload;
        return std::string("{\"k\":") + k + ",\"skill\":\"" + (k == "2" ? "Kick" : "Move") + "\"}";
      },
      [&](const RecordedTick&, const std::string&, bool same) { results.push_back(same); });
  EXPECT_EQ(s.same, 3u);
  EXPECT_EQ(s.different, 1u);
  EXPECT_EQ(results, (std::vector<bool>{true, true, false, true}));
}

TEST(PbsReplay, PrintsOneDecisionLinePerTickAndNeedsAReadableConfigToRerun) {
  const std::string path = Fresh("cli_replay.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision(R"({"play": null, "robots": [{"id": 2, "skill": "Move"}]})", 0.05);
    rec.Packet(LogDirection::kIn, LogChannel::kGame, 2, std::string("\0\x01", 2), 0.06);
    rec.Decision(R"({"play": {"path": [2, "goal"]}})", 0.1);
    rec.Decision("not json", 0.15);
  }
  std::string out, err;
  EXPECT_EQ(RunPbs("replay " + path, &out, &err), 1);  // a bad decision record is an error
  EXPECT_EQ(
      out,
      "{\"time_s\":0.05,\"decision\":{\"play\":null,\"robots\":[{\"id\":2,\"skill\":\"Move\"}]}}\n"
      "{\"time_s\":0.1,\"decision\":{\"play\":{\"path\":[2,\"goal\"]}}}\n");
  EXPECT_THAT(err,
              ::testing::MatchesRegex(
                  "pbs replay: .*cli_replay.pbslog: byte [0-9]+: the decision record is not "
                  "JSON \\(parsing value - invalid literal; last read: '.*'\\) \\(skipped\\)\n"));
  EXPECT_EQ(RunPbs("replay " + path + " --records --to 0.07", &out, &err), 0);
  EXPECT_THAT(
      out,
      ::testing::HasSubstr(
          R"({"time_s":0.06,"type":"packet","direction":"in","channel":"game","robot":2,"bytes_hex":"0001"})"));
  EXPECT_EQ(RunPbs("replay " + path + " --config x.json", &out, &err), 2);
  EXPECT_THAT(err, ::testing::StartsWith("pbs replay: x.json"));

  // A log cut short by a crash replays up to its last whole record and says so.
  std::ifstream in(path, std::ios::binary);
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::string cut = Fresh("cli_cut.pbslog");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 20);
  EXPECT_EQ(RunPbs("replay " + cut, &out, &err), 0);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  EXPECT_THAT(err, ::testing::MatchesRegex(
                       "pbs replay: .*cli_cut.pbslog: the log ends early: torn record at byte "
                       "[0-9]+ .*; [0-9]+ bytes ignored\n"));
}

// A station's log names its network config in the header: `pbs log stats` decodes the reports
// with that config's codec and counts loss from their sequence numbers as well. Robot 1 (lar-text,
// ids 0..127) skips 30 ids once and wraps twice in 300 reports.
TEST(PbsLogStats, SequenceLossFromTheHeadersCodec) {
  const std::string path = Fresh("lar.pbslog");
  {
    LogHeader h;
    h.network_config_text = R"({"codec": "lar-text", "robots": [{"id": 1, "address": "127.0.0.1",
        "report_port": 23010, "command_port": 23110, "debug_port": 23201,
        "debug_robot_port": 23211}]})";
    Recorder rec({.path = path}, h);
    auto codec = link::MakeCodec("lar-text");
    std::vector<std::uint8_t> bytes;
    std::uint32_t id = 0;
    for (int k = 0; k < 300; ++k) {
      RobotReport r;
      r.robot_id = 1;
      id = (id + (k == 100 ? 31 : 1)) % 128;
      r.sequence = id;
      codec->EncodeReport(r, bytes);
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, std::string(bytes.begin(), bytes.end()),
                 k * 0.04);
    }
  }
  std::string out, err;
  ASSERT_EQ(RunPbs("log stats " + path, &out, &err), 0) << err;
  EXPECT_THAT(out, ::testing::HasSubstr("  seq loss "));
  EXPECT_THAT(out, ::testing::HasSubstr("  9.1% "));  // 30 / (30 + 300)
  ASSERT_EQ(RunPbs("log stats " + path + " --json", &out, &err), 0) << err;
  const Json j = Json::parse(out);
  EXPECT_EQ(j["robots"][0]["sequence_lost"], 30);
  EXPECT_NEAR(j["robots"][0]["loss_from_sequence"].get<double>(), 30.0 / 330.0, 1e-9);
  // The match log of the tests above has no network config: the rate estimate only.
  ASSERT_EQ(RunPbs("log stats " + MatchLog(), &out, &err), 0) << err;
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("seq loss")));
  ASSERT_EQ(RunPbs("log stats --help", &out, &err), 0);
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("not in this build")));
}

}  // namespace
}  // namespace pbs
