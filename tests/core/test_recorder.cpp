// The match recorder and its reader: round trip, crash-cut logs, corruption, the header.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "pbs/core/error.h"
#include "pbs/core/recorder.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_recorder", name);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

LogHeader SampleHeader() {
  LogHeader h;
  h.strategy_config_path = "config/strategy.json";
  h.strategy_config_text = "{\"plugin_paths\": []}\n";
  h.network_config_path = "config/network.json";
  h.network_config_text = "{\"codec\": \"pbs\"}";
  h.note = "pbs station";
  return h;
}

// Packets (binary, with NULs), RefBox traffic both ways and decisions, at exact microseconds.
std::vector<LogRecord> WriteSample(const std::string& path) {
  Recorder rec({.path = path}, SampleHeader());
  std::vector<LogRecord> expected;
  auto add = [&](LogRecordType t, LogDirection d, LogChannel c, int robot, double time_s,
                 std::string payload) {
    LogRecord r;
    r.type = t;
    r.direction = d;
    r.channel = c;
    r.robot_id = robot;
    r.time_s = time_s;
    r.payload = std::move(payload);
    expected.push_back(r);
    switch (t) {
      case LogRecordType::kPacket:
        rec.Packet(d, c, robot, r.payload, time_s);
        break;
      case LogRecordType::kRefbox:
        rec.Refbox(d, r.payload, time_s);
        break;
      default:
        rec.Decision(r.payload, time_s);
        break;
    }
  };
  const std::string binary("\x01\x00\xff\x7f\x00 bytes", 11);
  add(LogRecordType::kRefbox, LogDirection::kIn, LogChannel::kNone, 0, 0.001,
      R"({"command":"WELCOME","targetTeam":"224.16.32.127"})");
  for (int i = 0; i < 5; ++i) {
    add(LogRecordType::kPacket, LogDirection::kIn, LogChannel::kGame, i + 1, 0.04 * i + 0.002,
        binary + std::to_string(i));
    add(LogRecordType::kPacket, LogDirection::kOut, LogChannel::kGame, i + 1, 0.04 * i + 0.003,
        "cmd" + std::to_string(i));
  }
  add(LogRecordType::kPacket, LogDirection::kOut, LogChannel::kDebug, 2, 0.25, "pid");
  add(LogRecordType::kRefbox, LogDirection::kOut, LogChannel::kNone, 0, 0.3,
      R"({"type":"worldstate"})");
  add(LogRecordType::kDecision, LogDirection::kNone, LogChannel::kNone, 0, 0.31,
      R"({"play":null,"robots":[]})");
  add(LogRecordType::kPacket, LogDirection::kIn, LogChannel::kGame, 3, 0.35, "");
  add(LogRecordType::kDecision, LogDirection::kNone, LogChannel::kNone, 0, 0.4, "{\"tick\": 2}");
  return expected;
}

// Times are stored in whole microseconds.
bool Same(const LogRecord& a, const LogRecord& b) {
  return a.type == b.type && a.direction == b.direction && a.channel == b.channel &&
         a.robot_id == b.robot_id && std::llround(a.time_s * 1e6) == std::llround(b.time_s * 1e6) &&
         a.payload == b.payload;
}

::testing::AssertionResult SamePrefix(const std::vector<LogRecord>& got,
                                      const std::vector<LogRecord>& expected) {
  if (got.size() > expected.size()) return ::testing::AssertionFailure() << "too many records";
  for (std::size_t i = 0; i < got.size(); ++i)
    if (!Same(got[i], expected[i]))
      return ::testing::AssertionFailure()
             << "record " << i << " differs: type " << int(got[i].type) << " time " << got[i].time_s
             << " payload '" << got[i].payload << "'";
  return ::testing::AssertionSuccess();
}

std::vector<LogRecord> ReadRecords(LogReader& reader) {
  std::vector<LogRecord> out;
  for (LogRecord r; reader.Next(&r);) {
    r.offset = 0;
    out.push_back(r);
  }
  return out;
}

TEST(Recorder, WritesALogThatReadsBackIdentically) {
  const std::string path = Fresh("round_trip.pbslog");
  const auto expected = WriteSample(path);
  LogReader reader(path);
  auto got = ReadRecords(reader);
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(SamePrefix(got, expected));
  EXPECT_EQ(reader.tail_problem(), "");
  EXPECT_EQ(reader.ignored_bytes(), 0u);
  // Rewind reads the same again.
  reader.Rewind();
  got = ReadRecords(reader);
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(SamePrefix(got, expected));
}

TEST(Recorder, HeaderNamesVersionCommitAndConfig) {
  const std::string path = Fresh("header.pbslog");
  WriteSample(path);
  LogReader reader(path);
  const LogHeader& h = reader.header();
  EXPECT_EQ(h.format_version, 1);
  EXPECT_EQ(h.pbs_version, PBS_VERSION);
  EXPECT_EQ(h.git_commit, GitCommit());
  EXPECT_TRUE(std::regex_match(h.git_commit, std::regex("[0-9a-f]{7,40}|unknown"))) << h.git_commit;
  EXPECT_TRUE(std::regex_match(h.started_utc, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << h.started_utc;
  EXPECT_EQ(h.strategy_config_path, "config/strategy.json");
  EXPECT_EQ(h.strategy_config_text, "{\"plugin_paths\": []}\n");
  EXPECT_EQ(h.network_config_path, "config/network.json");
  EXPECT_EQ(h.network_config_text, "{\"codec\": \"pbs\"}");
  EXPECT_EQ(h.note, "pbs station");
  // The header is readable JSON right after the magic, for a reader in another language.
  const std::string bytes = ReadAll(path);
  EXPECT_EQ(bytes.substr(0, 8), std::string("PBSLOG\x01\x00", 8));
  EXPECT_NE(bytes.find("\"git_commit\":\"" + std::string(GitCommit()) + "\""), std::string::npos);
}

TEST(Recorder, ALogCutAnywhereReadsUpToItsLastWholeRecord) {
  const std::string path = Fresh("whole.pbslog");
  const auto expected = WriteSample(path);
  const std::string bytes = ReadAll(path);
  // The offsets where records end.
  LogReader whole(path);
  std::vector<std::uint64_t> ends;
  for (LogRecord r; whole.Next(&r);) ends.push_back(r.offset);
  ends.push_back(bytes.size());
  const std::string cut = Fresh("cut.pbslog");
  for (std::size_t size = ends.front(); size <= bytes.size(); ++size) {
    WriteAll(cut, bytes.substr(0, size));
    LogReader reader(cut);
    const auto got = ReadRecords(reader);
    // Whole records: those whose end is at or before the cut.
    std::size_t n = 0;
    while (n + 1 < ends.size() && ends[n + 1] <= size) ++n;
    ASSERT_EQ(got.size(), n) << "cut at " << size;
    EXPECT_TRUE(SamePrefix(got, expected));
    if (size == ends[n]) {
      EXPECT_EQ(reader.tail_problem(), "") << size;
      EXPECT_EQ(reader.ignored_bytes(), 0u);
    } else {
      EXPECT_THAT(reader.tail_problem(),
                  ::testing::MatchesRegex("torn record at byte " + std::to_string(ends[n]) + " .*"))
          << size;
      EXPECT_EQ(reader.ignored_bytes(), size - ends[n]);
    }
  }
}

TEST(Recorder, ACorruptRecordIsSkippedAndTheRestRead) {
  const std::string path = Fresh("corrupt.pbslog");
  auto expected = WriteSample(path);
  LogReader whole(path);
  std::vector<std::uint64_t> starts;
  for (LogRecord r; whole.Next(&r);) starts.push_back(r.offset);
  std::string bytes = ReadAll(path);
  const std::uint64_t bad_at = starts[6];
  bytes[bad_at + 4 + 16] ^= 0x20;  // one bit of record 6's payload
  const std::string corrupt = Fresh("corrupt2.pbslog");
  WriteAll(corrupt, bytes);
  LogReader reader(corrupt);
  const auto got = ReadRecords(reader);
  auto without = [&](std::size_t i) {
    auto e = expected;
    e.erase(e.begin() + static_cast<std::ptrdiff_t>(i));
    return e;
  };
  ASSERT_EQ(got.size(), expected.size() - 1);
  EXPECT_TRUE(SamePrefix(got, without(6)));
  EXPECT_EQ(reader.tail_problem(), "");
  ASSERT_EQ(reader.skipped().size(), 1u);
  EXPECT_EQ(reader.skipped()[0].offset, bad_at);
  EXPECT_EQ(reader.skipped()[0].bytes, starts[7] - bad_at);
  EXPECT_EQ(reader.skipped()[0].why, "CRC mismatch");
  // An impossible length is corruption too, not a request for gigabytes.
  bytes = ReadAll(path);
  bytes[starts[2] + 3] = '\x7f';
  WriteAll(corrupt, bytes);
  LogReader reader2(corrupt);
  EXPECT_TRUE(SamePrefix(ReadRecords(reader2), without(2)));
  ASSERT_EQ(reader2.skipped().size(), 1u);
  EXPECT_THAT(reader2.skipped()[0].why, ::testing::StartsWith("impossible length "));
  // The last record damaged: nothing whole after it, the log's end.
  bytes = ReadAll(path);
  bytes[starts.back() + 4 + 16] ^= 0x01;
  WriteAll(corrupt, bytes);
  LogReader reader3(corrupt);
  EXPECT_EQ(ReadRecords(reader3).size(), expected.size() - 1);
  EXPECT_EQ(reader3.tail_problem(),
            "corrupt record at byte " + std::to_string(starts.back()) + " (CRC mismatch)");
  EXPECT_EQ(reader3.ignored_bytes(), bytes.size() - starts.back());
}

TEST(Recorder, FilesThatAreNotLogsAreRefusedByName) {
  const std::string path = Fresh("not_a_log.pbslog");
  WriteAll(path, "hello world, not a log");
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "not_a_log.pbslog: not a PBS log \\(it does not start");
  WriteAll(path, std::string("PBSLOG\x09\x00", 8));
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "not_a_log.pbslog: log format version 9 is not supported \\(this build reads "
                   "version 1\\)$");
  WriteAll(path, std::string("PBSLOG\x01\x00", 8));
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "not_a_log.pbslog: not a PBS log: the header record is missing$");
  const std::string good = Fresh("good.pbslog");
  WriteSample(good);
  WriteAll(path, ReadAll(good).substr(0, 30));
  EXPECT_THROW_MSG(LogReader r(path), Error,
                   "not a PBS log: the header record is unreadable \\(torn record at byte 8");
  EXPECT_THROW_MSG(LogReader r(Fresh("missing.pbslog")), Error, "missing.pbslog: cannot open: ");
}

TEST(Recorder, NamesLogsByDateAndTimeAndNeverOverwrites) {
  const char* tz = std::getenv("TZ");
  const std::string saved = tz ? tz : "";
  setenv("TZ", "UTC", 1);
  tzset();
  EXPECT_EQ(LogFileName(0), "pbs-19700101-000000.pbslog");
  EXPECT_EQ(LogFileName(1797150896.5), "pbs-20261213-083456.pbslog");
  if (tz)
    setenv("TZ", saved.c_str(), 1);
  else
    unsetenv("TZ");
  tzset();

  const fs::path dir = fs::path(::testing::TempDir()) / "pbs_recorder_folder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string first, second;
  {
    Recorder a({.folder = dir.string()}, {});
    Recorder b({.folder = dir.string()}, {});
    first = a.path();
    second = b.path();
  }
  const std::regex name(R"(pbs-\d{8}-\d{6}(-\d+)?\.pbslog)");
  EXPECT_TRUE(std::regex_match(fs::path(first).filename().string(), name)) << first;
  EXPECT_TRUE(std::regex_match(fs::path(second).filename().string(), name)) << second;
  EXPECT_NE(first, second);
  // A taken name, given with --log or dated, gets -2, -3, ...; the taken file is left alone.
  const std::string given = (dir / "final.pbslog").string();
  { Recorder taken({.path = given}, {}); }
  const auto size = fs::file_size(given);
  {
    Recorder again({.path = given}, {});
    Recorder third({.path = given}, {});
    EXPECT_EQ(again.path(), (dir / "final-2.pbslog").string());
    EXPECT_EQ(third.path(), (dir / "final-3.pbslog").string());
  }
  EXPECT_EQ(fs::file_size(given), size);
  EXPECT_THROW_MSG(Recorder r({.path = (dir / "no" / "such.pbslog").string()}, {}), Error,
                   "such.pbslog: cannot create the log: No such file or directory");
}

// Without --log or --log-dir the station and the GUI record into the user's own folder.
TEST(Recorder, DefaultLogFolderIsTheUsersOwn) {
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  const std::string saved_state = state ? state : "", saved_home = home ? home : "";
  const fs::path dir = fs::path(::testing::TempDir()) / "pbs_default_log_folder";
  fs::remove_all(dir);
  setenv("XDG_STATE_HOME", (dir / "state").c_str(), 1);
  EXPECT_EQ(DefaultLogFolder(), (dir / "state" / "pbs" / "logs").string());
  EXPECT_TRUE(fs::is_directory(dir / "state" / "pbs" / "logs"));
  unsetenv("XDG_STATE_HOME");
  setenv("HOME", (dir / "home").c_str(), 1);
  EXPECT_EQ(DefaultLogFolder(), (dir / "home" / ".local" / "state" / "pbs" / "logs").string());
  std::ofstream(dir / "file") << "x";
  setenv("HOME", (dir / "file").c_str(), 1);
  EXPECT_THROW_MSG(DefaultLogFolder(), Error,
                   "/file/.local/state/pbs/logs: cannot create the log "
                   "folder: ");
  if (state) setenv("XDG_STATE_HOME", saved_state.c_str(), 1);
  if (home)
    setenv("HOME", saved_home.c_str(), 1);
  else
    unsetenv("HOME");
}

TEST(Recorder, EveryTickIsOnDiskBeforeTheNextOneStarts) {
  const std::string path = Fresh("flush.pbslog");
  Recorder rec({.path = path, .flush_every_records = 1000}, {});
  rec.Packet(LogDirection::kIn, LogChannel::kGame, 1, "p", 0.01);
  rec.Decision("{}", 0.02);
  // A second reader sees the tick while the recorder is still open (as after a crash).
  LogReader reader(path);
  EXPECT_EQ(ReadRecords(reader).size(), 2u);
  EXPECT_EQ(reader.tail_problem(), "");
  // Between ticks, every N records.
  Recorder rec2({.path = Fresh("flush2.pbslog"), .flush_every_records = 2}, {});
  rec2.Packet(LogDirection::kIn, LogChannel::kGame, 1, "a", 0.01);
  rec2.Packet(LogDirection::kIn, LogChannel::kGame, 1, "b", 0.02);
  LogReader reader2(rec2.path());
  EXPECT_EQ(ReadRecords(reader2).size(), 2u);
  EXPECT_GT(rec.Now(), 0.0);
}

TEST(Recorder, ThreadsWritingAtOnceProduceWholeRecords) {
  const std::string path = Fresh("threads.pbslog");
  {
    Recorder rec({.path = path}, {});
    std::vector<std::thread> threads;
    for (int t = 1; t <= 4; ++t)
      threads.emplace_back([&rec, t] {
        for (int i = 0; i < 500; ++i)
          rec.Packet(LogDirection::kIn, LogChannel::kGame, t, std::string(i % 50, 'a' + t),
                     i * 0.04);
      });
    for (auto& th : threads) th.join();
    EXPECT_EQ(rec.records(), 2001u);  // and the header
  }
  LogReader reader(path);
  const auto got = ReadRecords(reader);
  EXPECT_EQ(got.size(), 2000u);
  EXPECT_EQ(reader.tail_problem(), "");
  for (const auto& r : got)
    EXPECT_EQ(r.payload, std::string(r.payload.size(), static_cast<char>('a' + r.robot_id)));
}

TEST(Recorder, Crc32IsTheIeeeOne) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("56789", Crc32("1234")), 0xCBF43926u);
}

}  // namespace
}  // namespace pbs

namespace pbs {
namespace {

TEST(Recorder, MakeLogHeaderKeepsTheConfigTextsAsLoaded) {
  const std::string strategy = Fresh("strategy.json");
  std::ofstream(strategy) << "{\"field\": {}}\n";
  const LogHeader h = MakeLogHeader(strategy, "", "pbs match");
  EXPECT_EQ(h.strategy_config_path, strategy);
  EXPECT_EQ(h.strategy_config_text, "{\"field\": {}}\n");
  EXPECT_EQ(h.network_config_path, "");
  EXPECT_EQ(h.network_config_text, "");
  EXPECT_EQ(h.note, "pbs match");
  EXPECT_THROW_MSG(MakeLogHeader(Fresh("gone.json"), ""), Error, "gone.json: cannot open");
}

}  // namespace
}  // namespace pbs
