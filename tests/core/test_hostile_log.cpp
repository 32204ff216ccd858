// Hostile and damaged logs, and logging under faults: a flipped bit costs one record, not the rest
// of the match; records no writer makes are skipped and said; a header that claims another
// format, a decision record that is not an object, a time jump of 10^18 us; a full disk stops the
// log, never the recorder's caller; `log stats` counts the dropped datagrams and the time a robot
// was out of the world.
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "pbs/core/crc32.h"
#include "pbs/core/error.h"
#include "pbs/core/log_stats.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_hostile_log", name);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

void PutLe(std::string* s, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

struct Raw {
  std::uint8_t type = 2, direction = 1, channel = 1, reserved = 0;
  std::uint16_t robot = 1, reserved2 = 0;
  std::int64_t time_us = 1000;
  std::string payload = "bytes";
};

// One record laid out as docs/log-format.md says, with a valid CRC: what a crafted file holds.
std::string Record(const Raw& r) {
  std::string body;
  body.push_back(static_cast<char>(r.type));
  body.push_back(static_cast<char>(r.direction));
  body.push_back(static_cast<char>(r.channel));
  body.push_back(static_cast<char>(r.reserved));
  PutLe(&body, r.robot, 2);
  PutLe(&body, r.reserved2, 2);
  PutLe(&body, static_cast<std::uint64_t>(r.time_us), 8);
  body += r.payload;
  std::string rec;
  PutLe(&rec, body.size(), 4);
  rec += body;
  PutLe(&rec, Crc32(rec), 4);
  return rec;
}

// "p<i>", the payload of sample record i (appended: GCC 12 warns falsely, -Wrestrict, on "p" +).
std::string Payload(int i) {
  std::string s(1, 'p');
  s.append(std::to_string(i));
  return s;
}

// A log of a header and `n` packet records "p0", "p1", ... at 0.01 s steps.
std::string SampleLog(const std::string& name, int n, std::vector<std::uint64_t>* starts) {
  const std::string path = Fresh(name);
  {
    Recorder rec({.path = path}, {});
    for (int i = 0; i < n; ++i)
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 1 + i % 3, Payload(i), 0.01 * (i + 1));
  }
  LogReader reader(path);
  for (LogRecord r; reader.Next(&r);) starts->push_back(r.offset);
  return path;
}

std::vector<std::string> Payloads(LogReader& reader) {
  std::vector<std::string> out;
  for (LogRecord r; reader.Next(&r);) out.push_back(r.payload);
  return out;
}

std::vector<std::string> Expected(int n, int without = -1) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    if (i != without) out.push_back(Payload(i));
  return out;
}

// The campaign lost on average 54 % of a match to one flipped bit. Every bit of every record:
// exactly the damaged record is lost, and the reader says where and how much it skipped.
TEST(HostileLog, EveryFlippedBitCostsOnlyItsRecord) {
  std::vector<std::uint64_t> starts;
  const int n = 12;
  const std::string path = SampleLog("flip.pbslog", n, &starts);
  const std::string bytes = ReadAll(path);
  const std::string flipped = Fresh("flipped.pbslog");
  for (std::size_t at = starts.front(); at < bytes.size(); ++at) {
    int record = 0;
    while (record + 1 < n && starts[static_cast<std::size_t>(record) + 1] <= at) ++record;
    const std::uint64_t end =
        record + 1 < n ? starts[static_cast<std::size_t>(record) + 1] : bytes.size();
    for (int bit = 0; bit < 8; ++bit) {
      std::string b = bytes;
      b[at] = static_cast<char>(b[at] ^ (1 << bit));
      WriteAll(flipped, b);
      LogReader reader(flipped);
      ASSERT_EQ(Payloads(reader), Expected(n, record)) << "byte " << at << " bit " << bit;
      if (record + 1 < n) {
        ASSERT_EQ(reader.skipped().size(), 1u);
        EXPECT_EQ(reader.skipped()[0].offset, starts[static_cast<std::size_t>(record)]);
        EXPECT_EQ(reader.skipped()[0].bytes, end - starts[static_cast<std::size_t>(record)]);
        EXPECT_EQ(reader.tail_problem(), "");
      } else {
        // The last record: nothing whole after it, so it is the log's damaged end.
        EXPECT_TRUE(reader.skipped().empty());
        EXPECT_THAT(reader.tail_problem(),
                    ::testing::MatchesRegex("(corrupt|torn) record at byte " +
                                            std::to_string(starts.back()) + " .*"));
        EXPECT_EQ(reader.ignored_bytes(), bytes.size() - starts.back());
      }
    }
  }
}

TEST(HostileLog, TheReaderSaysWhatItSkippedWhere) {
  std::vector<std::uint64_t> starts;
  const std::string path = SampleLog("said.pbslog", 6, &starts);
  std::string b = ReadAll(path);
  b[starts[2] + 3] = '\x7f';                       // an impossible length
  b[starts[4] + 4 + 16] ^= 0x01;                   // one bit of a payload
  b.insert(starts[1], std::string(1000, '\xa5'));  // garbage between two records
  const std::string damaged = Fresh("damaged.pbslog");
  WriteAll(damaged, b);
  LogReader reader(damaged);
  EXPECT_EQ(Payloads(reader), (std::vector<std::string>{"p0", "p1", "p3", "p5"}));
  const std::uint64_t len2 = starts[3] - starts[2], len4 = starts[5] - starts[4];
  const std::uint64_t length2 = 0x7f000000u + (len2 - 8);
  EXPECT_EQ(reader.SkippedSummary(),
            "skipped 3 damaged records (" + std::to_string(len2 + len4 + 1000) +
                " bytes): 1000 bytes at byte " + std::to_string(starts[1]) +
                " (impossible length 2779096485), " + std::to_string(len2) + " bytes at byte " +
                std::to_string(starts[2] + 1000) + " (impossible length " +
                std::to_string(length2) + "), " + std::to_string(len4) + " bytes at byte " +
                std::to_string(starts[4] + 1000) + " (CRC mismatch)");
  EXPECT_EQ(reader.skipped_bytes(), len2 + len4 + 1000);
  // A rewind reads the same again.
  reader.Rewind();
  EXPECT_EQ(Payloads(reader).size(), 4u);
  EXPECT_EQ(reader.skipped().size(), 3u);
}

// Whole records whose fields no writer makes: skipped, each with what is wrong.
TEST(HostileLog, RecordsNoWriterMakesAreSkippedAndSaid) {
  std::vector<std::uint64_t> starts;
  const std::string path = SampleLog("crafted.pbslog", 2, &starts);
  std::string b = ReadAll(path);
  Raw direction;
  direction.direction = 7;
  Raw channel;
  channel.channel = 9;
  Raw negative;
  negative.time_us = -5;
  Raw jump;  // the campaign's 10^18 us time jump
  jump.time_us = 1000000000000000000;
  Raw reserved;
  reserved.reserved2 = 1;
  Raw good;
  good.payload = "after";
  for (const Raw* r : {&direction, &channel, &negative, &jump, &reserved, &good}) b += Record(*r);
  WriteAll(path, b);
  LogReader reader(path);
  EXPECT_EQ(Payloads(reader), (std::vector<std::string>{"p0", "p1", "after"}));
  ASSERT_EQ(reader.skipped().size(), 5u);
  EXPECT_EQ(reader.skipped()[0].why, "direction 7 (expected 0, 1 or 2)");
  EXPECT_EQ(reader.skipped()[1].why, "channel 9 (expected 0, 1 or 2)");
  EXPECT_EQ(reader.skipped()[2].why, "time -5 us, before the log started");
  EXPECT_EQ(reader.skipped()[3].why, "time 1000000000000000000 us, beyond 1e+07 s");
  EXPECT_EQ(reader.skipped()[4].why, "reserved bytes are not 0");
  EXPECT_EQ(reader.skipped()[0].offset, b.size() - 6 * Record(good).size());
}

TEST(HostileLog, AHeaderThatClaimsAnotherFormatIsRefused) {
  std::string b = "PBSLOG";
  PutLe(&b, 1, 2);
  Raw header;
  header.type = 1;
  header.direction = header.channel = 0;
  header.robot = 0;
  header.time_us = 0;
  header.payload = R"({"format": 99, "pbs_version": "9.9", "git_commit": "x"})";
  b += Record(header);
  const std::string path = Fresh("format99.pbslog");
  WriteAll(path, b);
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "format99\\.pbslog \\(header\\): /format: the header says format 99, the "
                   "preamble says 1 \\(this build reads format 1\\)$");
  header.payload = "{\"format\": 1, \"pbs_version\": " + std::string(100000, '[') + "}";
  b.resize(8);
  b += Record(header);
  WriteAll(path, b);
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "format99\\.pbslog \\(header\\):1:[0-9]+: arrays and objects nested deeper");
  const fs::path dir = test::FreshDir("pbs_hostile_log", "folder.pbslog");
  EXPECT_THROW_MSG(LogReader r(dir.string()), Error,
                   "folder\\.pbslog: is a folder, expected a log");
  EXPECT_THROW_MSG(LogReader r("/dev/zero"), Error,
                   "/dev/zero: not a PBS log \\(not a regular file\\)");
}

// The re-run of a log whose decision records are an array, not JSON, or nested 100,000 deep:
// a clear line with the file and the byte, and the other ticks still compared.
TEST(HostileLog, ADecisionRecordThatIsNotAnObjectIsNamedWithItsByte) {
  const std::string path = Fresh("decisions.pbslog");
  std::vector<std::uint64_t> offsets;
  {
    Recorder rec({.path = path}, {});
    rec.Decision("{\"robots\": []}", 0.04);
    rec.Decision("[]", 0.08);
    rec.Decision(std::string(100000, '[') + std::string(100000, ']'), 0.12);
    rec.Decision("{\"robots\": []}", 0.16);
  }
  LogReader reader(path);
  for (LogRecord r; reader.Next(&r);) offsets.push_back(r.offset);
  const RerunSummary s =
      RerunTicks(reader, {}, [](const RecordedTick&) { return std::string("{\"robots\": []}"); });
  EXPECT_EQ(s.same, 2u);
  EXPECT_EQ(s.different, 0u);
  EXPECT_EQ(s.unreadable, 2u);
  EXPECT_EQ(s.first_unreadable, path + ": byte " + std::to_string(offsets[1]) +
                                    ": the decision record of tick 1 is a JSON array, expected "
                                    "an object");
  reader.Rewind();
  const LogStats stats = ComputeLogStats(reader);
  EXPECT_EQ(stats.unreadable_decisions, 2u);
  EXPECT_EQ(stats.decisions, 4u);
}

// The command on the campaign's logs: a re-run whose decision records are an array or name a robot
// the re-run does not have (nlohmann's "cannot use value() with null" ended it), and a replay at
// the match's pace of a log with a 10^18 us time jump (it slept for ever).
TEST(HostileLog, PbsReplayNamesBadDecisionsAndDoesNotSleepForATimeJump) {
  const std::string path = Fresh("cli.pbslog");
  std::vector<std::uint64_t> offsets;
  {
    LogHeader header;
    header.network_config_path = std::string(PBS_SOURCE_DIR) + "/config/network/loopback.json";
    header.network_config_text = ReadAll(header.network_config_path);
    Recorder rec({.path = path}, header);
    rec.Decision(R"({"time": 0.04, "robots": [{"id": 3, "skill": "Move"}]})", 0.04);
    rec.Decision("[]", 0.08);
  }
  LogReader reader(path);
  for (LogRecord r; reader.Next(&r);) offsets.push_back(r.offset);
  test::CliRun r = test::RunPbs("replay " + path + " --config " + std::string(PBS_SOURCE_DIR) +
                                "/config/strategy.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, ::testing::HasSubstr("robot 3: skill Move -> -"));
  EXPECT_EQ(r.err, "pbs replay: " + path + ": byte " + std::to_string(offsets[1]) +
                       ": the decision record of tick 1 is a JSON array, expected an object (not "
                       "compared)\n");

  std::string b = ReadAll(path);
  Raw jump;
  jump.type = 4;
  jump.direction = jump.channel = 0;
  jump.time_us = 1000000000000000000;
  jump.payload = "{}";
  const std::uint64_t at = b.size();
  b += Record(jump);
  Raw after = jump;
  after.time_us = 200000;
  b += Record(after);
  WriteAll(path, b);
  r = test::RunPbs("replay " + path + " --speed 1");
  EXPECT_EQ(r.status, 1);  // the array is still not a decision
  EXPECT_THAT(r.err, ::testing::HasSubstr(
                         ": skipped 1 damaged record (" + std::to_string(Record(jump).size()) +
                         " bytes): " + std::to_string(Record(jump).size()) + " bytes at byte " +
                         std::to_string(at) + " (time 1000000000000000000 us, beyond 1e+07 s)"));
  EXPECT_EQ(test::CliRun::Lines(r.out).size(), 2u);  // the first decision and the last
}

// Pacing a log with a clock that jumped: not waited for, counted.
TEST(HostileLog, AReplayDoesNotWaitForATimeJump) {
  const std::string path = Fresh("jump.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision("{}", 1.0);
    rec.Decision("{}", 2.0);
    rec.Decision("{}", 900000.0);  // ten days later
    rec.Decision("{}", 900001.0);
  }
  LogReader reader(path);
  double now = 0, slept = 0;
  ReplayOptions o;
  o.speed = 1;
  o.now_s = [&] { return now; };
  o.sleep_s = [&](double s) {
    slept += s;
    now += s;
  };
  const ReplaySummary s = Replay(reader, o, [](const LogRecord&) {});
  EXPECT_EQ(s.records, 4u);
  EXPECT_EQ(s.time_jumps, 1u);
  EXPECT_DOUBLE_EQ(slept, 2.0);  // the two one-second steps, not the ten days
}

// A full disk, as a file-size limit (SIGXFSZ ignored, so a write past it fails with EFBIG): the
// recorder stops logging and says why; its callers go on.
TEST(HostileLog, AFullDiskStopsTheLogNotTheRecorder) {
  const std::string path = Fresh("full.pbslog");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::uint64_t written = 0;
  {
    Recorder rec({.path = path}, {});
    for (int i = 0; i < 2000; ++i) {
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, std::string(100, 'x'), 0.001 * i);
      if (i % 25 == 0) rec.Decision("{}", 0.001 * i);
    }
    EXPECT_TRUE(rec.failed());
    EXPECT_THAT(rec.failure(), ::testing::MatchesRegex(".*full\\.pbslog: cannot write the log: "
                                                       "File too large \\(logging stopped at "
                                                       "record [0-9]+\\)"));
    EXPECT_GT(rec.records_not_written(), 0u);
    written = rec.records();
    rec.Flush();  // no throw, no second failure
  }
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
  signal(SIGXFSZ, old_handler);
  // What reached the disk reads: whole records up to the limit, at most one torn at the end.
  EXPECT_LE(fs::file_size(path), 64u * 1024);
  LogReader reader(path);
  std::uint64_t n = 0;
  for (LogRecord r; reader.Next(&r);) ++n;
  EXPECT_GT(n, 100u);
  EXPECT_LE(n + 1, written);
  EXPECT_TRUE(reader.skipped().empty());
}

// The campaign's flood: robot 2's genuine reports were lost for 9 s while 1,927 datagrams a
// second arrived for it, and `log stats` called it healthy. Its decisions say otherwise.
TEST(HostileLog, StatsCountDropsAndTheTimeARobotWasOutOfTheWorld) {
  const std::string path = Fresh("flood.pbslog");
  {
    Recorder rec({.path = path}, {});
    for (int tick = 0; tick < 25 * 20; ++tick) {
      const double t = 0.04 * tick;
      const bool lost = tick >= 125 && tick < 350;  // 5 s to 14 s
      // An old log's copies of the flood: packets in for robot 2 all the time.
      for (int k = 0; k < 77; ++k)
        rec.Packet(LogDirection::kIn, LogChannel::kGame, 2, "junk", t + 0.0005 * k);
      rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, "report", t);
      if (lost) rec.Drops(LogChannel::kGame, 2, R"({"bad_magic": 400, "wrong_sender": 3})", t);
      rec.Decision(lost ? R"({"robots": [{"id": 1}]})" : R"({"robots": [{"id": 1}, {"id": 2}]})",
                   t + 0.001);
    }
  }
  LogReader reader(path);
  const LogStats s = ComputeLogStats(reader);
  ASSERT_EQ(s.robots.size(), 2u);
  const RobotLinkStats& two = s.robots[1];
  EXPECT_EQ(two.robot_id, 2);
  EXPECT_GT(two.mean_rate_hz, 1000.0);  // what made it look healthy
  ASSERT_TRUE(two.out_of_world_s.has_value());
  EXPECT_NEAR(*two.out_of_world_s, 9.0, 0.05);
  EXPECT_NEAR(two.longest_out_of_world_s, 9.0, 0.05);
  EXPECT_NEAR(two.longest_out_of_world_start_s, 5.0, 0.05);
  EXPECT_EQ(two.dropped, 225u * 403);
  EXPECT_EQ(two.dropped_by_reason.at("bad_magic"), 225u * 400);
  EXPECT_NEAR(*s.robots[0].out_of_world_s, 0.0, 1e-9);
  const std::string table = FormatLogStats(s, {});
  EXPECT_THAT(table, ::testing::HasSubstr("robot 2 was out of the world for 9.0 s from 5.0 s "
                                          "(90675 datagrams dropped)"));
  const Json j = LogStatsToJson(s, {});
  EXPECT_NEAR(j["robots"][1]["out_of_world_s"].get<double>(), 9.0, 0.05);
  EXPECT_EQ(j["robots"][1]["dropped_by_reason"]["wrong_sender"], 225 * 3);
}

}  // namespace
}  // namespace pbs
