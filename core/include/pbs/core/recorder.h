// The match recorder and its reader: every robot packet in and out (the bytes as they crossed
// the wire, with the time, robot id and direction), the RefBox traffic both ways, and each
// tick's decision record, appended to one log file whose header names the PBS version, the git
// commit and the config. The format (docs/log-format.md) is length-prefixed records with a CRC
// each, flushed per tick, so a log cut short by a crash reads up to its last whole record, and a
// damaged record costs only itself: the reader finds the next whole record and says what it
// skipped. A log that cannot be written (a full disk) stops logging, never the match.
// Not for interpreting what is recorded: packets are bytes (the codec decodes them), decisions
// are JSON text (the strategy tick writes them); see log_stats.h and replay.h for consumers.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/crc32.h"
#include "pbs/core/pi_mutex.h"

namespace pbs {

/// The record types of format version 1. Readers skip types they do not know.
enum class LogRecordType : std::uint8_t {
  kHeader = 1,    ///< JSON: version, commit, config (always the first record)
  kPacket = 2,    ///< bytes of one robot-link datagram the link took (dropped ones are counted)
  kRefbox = 3,    ///< text of one RefBox message (without its NUL)
  kDecision = 4,  ///< JSON text of one tick's decision record
  /// JSON object: datagrams of one robot and channel the link dropped since the previous such
  /// record, by reason ({"bad_checksum": 412, "wrong_sender": 3}); names are link::DropReasonName.
  kDrops = 5,
  /// JSON object: one kick of ours as the strategy decided it (calibration.h, KickEventLog): the
  /// kicker, the kind and intended target, the formula, its parameters and inputs, and the
  /// probability it returned. Written from format minor version 1 on.
  kKick = 6,
};

/// The minor format version this build writes into headers: 1 adds kick records. Minor versions
/// only add record types or header keys, so every reader of format 1 reads every minor version.
inline constexpr int kLogFormatMinor = 1;

/// A record time beyond this (about 116 days) is not a match's: the reader refuses it.
inline constexpr double kMaxLogTimeS = 1e7;

enum class LogDirection : std::uint8_t { kNone = 0, kIn = 1, kOut = 2 };

/// Which robot-link socket a packet used.
enum class LogChannel : std::uint8_t { kNone = 0, kGame = 1, kDebug = 2 };

/// One record as read back.
struct LogRecord {
  LogRecordType type = LogRecordType::kHeader;  ///< may hold a value this build does not know
  LogDirection direction = LogDirection::kNone;
  LogChannel channel = LogChannel::kNone;
  int robot_id = 0;          ///< 0 when not about one robot
  double time_s = 0;         ///< seconds since the log started (monotonic clock)
  std::string payload;       ///< bytes or text, as recorded
  std::uint64_t offset = 0;  ///< byte offset of the record in the file
  friend bool operator==(const LogRecord&, const LogRecord&) = default;
};

/// What the header says.
struct LogHeader {
  int format_version = 1;
  /// 0 in logs written before minor versions existed; kLogFormatMinor for this build's logs.
  int format_minor = 0;
  std::string pbs_version;  ///< PBS_VERSION of the writer
  std::string git_commit;   ///< the writer's commit at configure time, or "unknown"
  std::string started_utc;  ///< "2026-12-13T08:30:00Z"
  std::string strategy_config_path, strategy_config_text;  ///< "" when the defaults were used
  std::string network_config_path, network_config_text;
  std::string note;  ///< free text (which command wrote the log)
};

/// A header naming the configs a run used: each path ("" for the defaults) and the file's text as
/// loaded now, so the log replays with the config even after the file changed. Throws pbs::Error
/// naming a file that cannot be read.
LogHeader MakeLogHeader(const std::string& strategy_config_path,
                        const std::string& network_config_path, const std::string& note = "");

/// The PBS version this build writes into headers.
const char* PbsVersion();
/// The git commit this build was configured from ("unknown" outside a git checkout).
const char* GitCommit();
/// "pbs-YYYYMMDD-HHMMSS.pbslog" for the local time `unix_s`.
std::string LogFileName(double unix_s);

/// Where `pbs station` and the GUI put their dated logs without --log or --log-dir: the user's own
/// folder `$XDG_STATE_HOME/pbs/logs`, else `$HOME/.local/state/pbs/logs` ("." without either),
/// created when missing. Throws pbs::Error naming the folder when it cannot be created.
std::string DefaultLogFolder();

struct RecorderOptions {
  /// The log file to create. When empty, a new file LogFileName(now) in `folder`.
  std::string path{};
  std::string folder = ".";
  /// Flushed to the OS after every decision and after this many records in between.
  int flush_every_records = 64;
};

/// Appends records to a new log. Thread-safe: the link, the RefBox client and the tick may
/// write from their own threads. Throws pbs::Error naming the file when it cannot be created;
/// once created it never throws: when a write fails (a full disk, a file-size limit) logging
/// stops, failure() says why, and the records after it are only counted.
///
/// @code
///   Recorder recorder({.folder = "logs"}, header);
///   recorder.Packet(LogDirection::kIn, LogChannel::kGame, 3, bytes, recorder.Now());
///   recorder.Decision(decision_json.dump(), recorder.Now());   // flushes: one tick is safe
/// @endcode
class Recorder {
 public:
  /// Creates the file (never overwrites: "-2", "-3" are appended to a taken name) and writes
  /// the header. pbs_version, git_commit and started_utc of `header` are filled in when empty.
  Recorder(const RecorderOptions& options, LogHeader header);
  ~Recorder();  ///< flushes and closes
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  const std::string& path() const { return path_; }
  const LogHeader& header() const { return header_; }
  /// Seconds since the log started, on the monotonic clock the record times use.
  double Now() const;

  void Packet(LogDirection direction, LogChannel channel, int robot_id, std::string_view bytes,
              double time_s);
  void Refbox(LogDirection direction, std::string_view text, double time_s);
  /// Appends a decision record and flushes (the end of a tick).
  void Decision(std::string_view json_text, double time_s);
  /// Appends a drop-count record (LogRecordType::kDrops): `json_counts` is the JSON object.
  void Drops(LogChannel channel, int robot_id, std::string_view json_counts, double time_s);
  /// Appends a kick record (LogRecordType::kKick): `json_event` is the JSON object.
  void Kick(int robot_id, std::string_view json_event, double time_s);
  void Flush();

  std::uint64_t records() const;
  std::uint64_t bytes_written() const;
  /// "" while the log is being written; after a failed write, why logging stopped:
  /// "FILE: cannot write the log: No space left on device (logging stopped after 1234 records)".
  std::string failure() const;
  bool failed() const;
  /// Records that came after the failure and were not written.
  std::uint64_t records_not_written() const;

 private:
  void Append(LogRecordType type, LogDirection direction, LogChannel channel, int robot_id,
              double time_s, std::string_view payload, bool flush);
  void Fail(int error);  // with mu_ held

  std::string path_;
  LogHeader header_;
  int flush_every_ = 64;
  mutable PiMutex mu_;  // the tick (real-time with --realtime) shares it with ordinary threads
  std::FILE* file_ = nullptr;
  double start_monotonic_s_ = 0;
  std::uint64_t records_ = 0, bytes_ = 0, not_written_ = 0;
  int since_flush_ = 0;
  std::string failure_;
};

/// A stretch of a log the reader did not hand over: a damaged record (the reader found the next
/// whole record after it) or a whole record whose fields no writer makes.
struct LogSkip {
  std::uint64_t offset = 0;  ///< where the stretch starts
  std::uint64_t bytes = 0;   ///< how long it is
  std::string why;           ///< "CRC mismatch", "impossible length 2147483647", "direction 7"
};

/// Reads a log record by record. A damaged record is skipped: the reader looks for the next
/// whole record after it (a valid length, body fields and CRC) and goes on from there, noting
/// the stretch in skipped(). A record whose fields no writer makes (a direction or channel out
/// of range, a time before the log's start or beyond kMaxLogTimeS, reserved bytes set) is
/// skipped and noted too. A torn or corrupt tail with no whole record after it ends the log:
/// Next() returns false and tail_problem() says where and why.
///
/// @code
///   LogReader reader("match.pbslog");
///   for (LogRecord r; reader.Next(&r);) ...;
///   if (!reader.SkippedSummary().empty()) warn(reader.SkippedSummary());
///   if (!reader.tail_problem().empty()) warn(reader.tail_problem());
/// @endcode
class LogReader {
 public:
  /// Opens the log and reads its header. Throws pbs::Error "FILE: not a PBS log ..." for a wrong
  /// magic, an unsupported format version (in the preamble or the header's "format"), or a
  /// missing or unreadable header.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  const std::string& path() const { return path_; }
  const LogHeader& header() const { return header_; }
  /// The next record after the header; false at the end of the log (whole or torn).
  bool Next(LogRecord* record);
  /// Back to the first record after the header.
  void Rewind();

  /// "" while the log reads whole; else e.g. "torn record at byte 1234 (needs 60 bytes, 17
  /// left)" or "corrupt record at byte 1234 (CRC mismatch)".
  const std::string& tail_problem() const { return tail_problem_; }
  /// Bytes after the last whole record that were not read (0 for a whole log).
  std::uint64_t ignored_bytes() const { return ignored_bytes_; }
  std::uint64_t file_size() const { return file_size_; }
  /// The stretches skipped so far, in file order (a Rewind() forgets them).
  const std::vector<LogSkip>& skipped() const { return skipped_; }
  std::uint64_t skipped_bytes() const;
  /// "" when nothing was skipped; else one line: "skipped 2 damaged records (300 bytes): 140
  /// bytes at byte 5120 (CRC mismatch), 160 bytes at byte 9000 (direction 7)".
  std::string SkippedSummary() const;

 private:
  enum class Read : std::uint8_t { kOk, kEnd, kTorn, kCorrupt, kInvalid };
  Read ReadAt(std::uint64_t at, LogRecord* record, std::string* why, std::uint64_t* size);
  std::uint64_t FindNextRecord(std::uint64_t after);
  /// `n` bytes at `at` (fewer at the end of the file), from a window over the file.
  std::string_view Bytes(std::uint64_t at, std::size_t n);

  std::string path_;
  LogHeader header_;
  int fd_ = -1;
  std::uint64_t file_size_ = 0, offset_ = 0, first_record_offset_ = 0;
  std::unique_ptr<char[]> window_;  // not a string: growing one would zero what is read over
  std::size_t window_capacity_ = 0, window_size_ = 0;
  std::uint64_t window_at_ = 0;
  std::string tail_problem_;
  std::uint64_t ignored_bytes_ = 0;
  std::vector<LogSkip> skipped_;
  bool done_ = false;
};

}  // namespace pbs
