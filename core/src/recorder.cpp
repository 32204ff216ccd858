#include "pbs/core/recorder.h"

#include <fcntl.h>
#include <stdio_ext.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <mutex>

#include "pbs/core/error.h"
#include "pbs/core/json.h"

namespace pbs {

const char* ConfiguredGitCommit();  // generated: core/src/git_commit.cpp.in

namespace {

constexpr char kMagic[6] = {'P', 'B', 'S', 'L', 'O', 'G'};
constexpr std::uint16_t kFormatVersion = 1;
constexpr std::uint32_t kBodyHeaderBytes = 16;
constexpr std::uint32_t kMaxBodyBytes = 64u << 20;  // a bigger length is a corrupt length field
constexpr std::size_t kRecordHeadBytes = 4 + kBodyHeaderBytes;  // length + body header
constexpr std::size_t kWindowBytes = 1u << 20;                  // what the reader reads at once
constexpr std::int64_t kMaxTimeUs = static_cast<std::int64_t>(kMaxLogTimeS * 1e6);

double MonotonicS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void PutU16(std::string* s, std::uint16_t v) {
  s->push_back(static_cast<char>(v & 0xff));
  s->push_back(static_cast<char>(v >> 8));
}
void PutU32(std::string* s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void PutI64(std::string* s, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) s->push_back(static_cast<char>((u >> (8 * i)) & 0xff));
}
std::uint32_t GetU32(const unsigned char* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t GetU16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::int64_t GetI64(const unsigned char* p) {
  std::uint64_t u = 0;
  for (int i = 7; i >= 0; --i) u = (u << 8) | p[i];
  return static_cast<std::int64_t>(u);
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Json HeaderToJson(const LogHeader& h) {
  return Json{
      {"format", h.format_version},
      {"format_minor", h.format_minor},
      {"pbs_version", h.pbs_version},
      {"git_commit", h.git_commit},
      {"started_utc", h.started_utc},
      {"strategy_config", {{"path", h.strategy_config_path}, {"text", h.strategy_config_text}}},
      {"network_config", {{"path", h.network_config_path}, {"text", h.network_config_text}}},
      {"note", h.note}};
}

LogHeader HeaderFromJson(const std::string& text, const std::string& file) {
  const Json j = ParseJson(text, file + " (header)");
  JsonObject o(j, file + " (header)", "");
  LogHeader h;
  h.format_version = o.Integer("format", 1, 0, 65535);
  if (h.format_version != kFormatVersion)
    o.Fail("format", "the header says format " + std::to_string(h.format_version) +
                         ", the preamble says " + std::to_string(kFormatVersion) +
                         " (this build reads format " + std::to_string(kFormatVersion) + ")");
  h.format_minor = o.Integer("format_minor", 0, 0, 65535);
  h.pbs_version = o.String("pbs_version");
  h.git_commit = o.String("git_commit");
  h.started_utc = o.String("started_utc", "");
  if (o.Has("strategy_config")) {
    JsonObject c = o.Object("strategy_config");
    h.strategy_config_path = c.String("path", "");
    h.strategy_config_text = c.String("text", "");
  }
  if (o.Has("network_config")) {
    JsonObject c = o.Object("network_config");
    h.network_config_path = c.String("path", "");
    h.network_config_text = c.String("text", "");
  }
  h.note = o.String("note", "");
  // Later writers may add keys; an old reader keeps reading.
  for (const auto& key : o.Keys()) o.Allow(key);
  return h;
}

}  // namespace

LogHeader MakeLogHeader(const std::string& strategy_config_path,
                        const std::string& network_config_path, const std::string& note) {
  LogHeader h;
  h.strategy_config_path = strategy_config_path;
  if (!strategy_config_path.empty()) h.strategy_config_text = ReadTextFile(strategy_config_path);
  h.network_config_path = network_config_path;
  if (!network_config_path.empty()) h.network_config_text = ReadTextFile(network_config_path);
  h.note = note;
  return h;
}

const char* PbsVersion() {
  return PBS_VERSION;
}
const char* GitCommit() {
  return ConfiguredGitCommit();
}

std::string LogFileName(double unix_s) {
  const auto t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "pbs-%Y%m%d-%H%M%S.pbslog", &tm);
  return buf;
}

std::string DefaultLogFolder() {
  std::filesystem::path folder;
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (state && *state == '/')
    folder = std::filesystem::path(state) / "pbs" / "logs";
  else if (home && *home == '/')
    folder = std::filesystem::path(home) / ".local" / "state" / "pbs" / "logs";
  else
    return ".";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(folder.string() + ": cannot create the log folder: " + ec.message());
  return folder.string();
}

Recorder::Recorder(const RecorderOptions& options, LogHeader header)
    : header_(std::move(header)), flush_every_(std::max(1, options.flush_every_records)) {
  header_.format_minor = kLogFormatMinor;
  if (header_.pbs_version.empty()) header_.pbs_version = PbsVersion();
  if (header_.git_commit.empty()) header_.git_commit = GitCommit();
  if (header_.started_utc.empty()) header_.started_utc = UtcNow();
  std::filesystem::path base = options.path;
  if (base.empty()) {
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    base = std::filesystem::path(options.folder) / LogFileName(now);
  }
  // "x": never overwrite an existing log. A taken name, given or dated, gets -2, -3, ... before
  // its extension; creating with O_EXCL and trying the next name is race-free between two
  // recorders starting in the same second.
  path_ = base.string();
  int error = 0;
  for (int k = 2;; ++k) {
    file_ = std::fopen(path_.c_str(), "wbx");
    error = errno;
    if (file_ || error != EEXIST || k > 9999) break;
    path_ = (base.parent_path() /
             (base.stem().string() + "-" + std::to_string(k) + base.extension().string()))
                .string();
  }
  if (!file_) throw Error(path_ + ": cannot create the log: " + std::strerror(error));
  std::string magic(kMagic, sizeof kMagic);
  PutU16(&magic, kFormatVersion);
  if (std::fwrite(magic.data(), 1, magic.size(), file_) != magic.size()) {
    std::lock_guard lock(mu_);
    Fail(errno);
  }
  bytes_ = magic.size();
  start_monotonic_s_ = MonotonicS();
  Append(LogRecordType::kHeader, LogDirection::kNone, LogChannel::kNone, 0, 0,
         HeaderToJson(header_).dump(), true);
}

Recorder::~Recorder() {
  std::lock_guard lock(mu_);
  if (!file_) return;
  if (std::fflush(file_) != 0) {
    Fail(errno);
    return;
  }
  std::fclose(file_);
}

void Recorder::Fail(int error) {
  failure_ = path_ + ": cannot write the log: " + std::strerror(error) +
             " (logging stopped at record " + std::to_string(records_) + ")";
  // What is still buffered would land behind a torn record: drop it, so that the file ends with
  // at most one torn record after its last whole one, as after a crash.
  __fpurge(file_);
  std::fclose(file_);
  file_ = nullptr;
}

std::string Recorder::failure() const {
  std::lock_guard lock(mu_);
  return failure_;
}

bool Recorder::failed() const {
  std::lock_guard lock(mu_);
  return !failure_.empty();
}

std::uint64_t Recorder::records_not_written() const {
  std::lock_guard lock(mu_);
  return not_written_;
}

double Recorder::Now() const {
  return MonotonicS() - start_monotonic_s_;
}

void Recorder::Packet(LogDirection direction, LogChannel channel, int robot_id,
                      std::string_view bytes, double time_s) {
  Append(LogRecordType::kPacket, direction, channel, robot_id, time_s, bytes, false);
}

void Recorder::Refbox(LogDirection direction, std::string_view text, double time_s) {
  Append(LogRecordType::kRefbox, direction, LogChannel::kNone, 0, time_s, text, false);
}

void Recorder::Decision(std::string_view json_text, double time_s) {
  Append(LogRecordType::kDecision, LogDirection::kNone, LogChannel::kNone, 0, time_s, json_text,
         true);
}

void Recorder::Drops(LogChannel channel, int robot_id, std::string_view json_counts,
                     double time_s) {
  Append(LogRecordType::kDrops, LogDirection::kIn, channel, robot_id, time_s, json_counts, false);
}

void Recorder::Kick(int robot_id, std::string_view json_event, double time_s) {
  Append(LogRecordType::kKick, LogDirection::kNone, LogChannel::kNone, robot_id, time_s, json_event,
         false);
}

void Recorder::Flush() {
  std::lock_guard lock(mu_);
  if (!file_) return;
  if (std::fflush(file_) != 0) Fail(errno);
  since_flush_ = 0;
}

std::uint64_t Recorder::records() const {
  std::lock_guard lock(mu_);
  return records_;
}

std::uint64_t Recorder::bytes_written() const {
  std::lock_guard lock(mu_);
  return bytes_;
}

void Recorder::Append(LogRecordType type, LogDirection direction, LogChannel channel, int robot_id,
                      double time_s, std::string_view payload, bool flush) {
  if (payload.size() > kMaxBodyBytes - kBodyHeaderBytes) {
    // Nothing PBS records comes near 64 MiB; what does is not worth stopping a match for.
    std::lock_guard lock(mu_);
    ++not_written_;
    return;
  }
  const auto body_size = static_cast<std::uint32_t>(kBodyHeaderBytes + payload.size());
  std::string rec;
  rec.reserve(body_size + 8);
  PutU32(&rec, body_size);
  rec.push_back(static_cast<char>(type));
  rec.push_back(static_cast<char>(direction));
  rec.push_back(static_cast<char>(channel));
  rec.push_back(0);
  PutU16(&rec, static_cast<std::uint16_t>(std::clamp(robot_id, 0, 65535)));
  PutU16(&rec, 0);
  // Times a reader refuses are not written as such: a clock gone wrong is clamped to the range.
  const double t = std::isfinite(time_s) ? std::clamp(time_s, 0.0, kMaxLogTimeS) : 0.0;
  PutI64(&rec, std::llround(t * 1e6));
  rec.append(payload);
  PutU32(&rec, Crc32(rec));
  std::lock_guard lock(mu_);
  if (!file_) {
    ++not_written_;
    return;
  }
  // One fwrite per record: a crash tears at most the record being written.
  if (std::fwrite(rec.data(), 1, rec.size(), file_) != rec.size()) {
    Fail(errno);
    ++not_written_;
    return;
  }
  ++records_;
  bytes_ += rec.size();
  if (flush || ++since_flush_ >= flush_every_) {
    if (std::fflush(file_) != 0) {
      Fail(errno);
      return;
    }
    since_flush_ = 0;
  }
}

namespace {

// A body header no writer makes, or "" when it is one.
std::string InvalidHead(const unsigned char* p) {
  if (p[4] == 0) return "record type 0";
  if (p[5] > static_cast<unsigned>(LogDirection::kOut))
    return "direction " + std::to_string(p[5]) + " (expected 0, 1 or 2)";
  if (p[6] > static_cast<unsigned>(LogChannel::kDebug))
    return "channel " + std::to_string(p[6]) + " (expected 0, 1 or 2)";
  if (p[7] != 0 || p[10] != 0 || p[11] != 0) return "reserved bytes are not 0";
  const std::int64_t t = GetI64(p + 12);
  if (t < 0) return "time " + std::to_string(t) + " us, before the log started";
  if (t > kMaxTimeUs)
    return "time " + std::to_string(t) + " us, beyond " + FormatNumber(kMaxLogTimeS) + " s";
  return std::string();
}

}  // namespace

LogReader::LogReader(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw Error(path + (S_ISDIR(st.st_mode) ? ": is a folder, expected a log file"
                                            : ": not a PBS log (not a regular file)"));
  }
  file_size_ = static_cast<std::uint64_t>(st.st_size);
  try {
    const std::string_view magic = Bytes(0, 8);
    if (magic.size() != 8 || std::memcmp(magic.data(), kMagic, sizeof kMagic) != 0)
      throw Error(path + ": not a PBS log (it does not start with \"PBSLOG\")");
    const std::uint16_t version = GetU16(reinterpret_cast<const unsigned char*>(magic.data()) + 6);
    if (version != kFormatVersion)
      throw Error(path + ": log format version " + std::to_string(version) +
                  " is not supported (this build reads version " + std::to_string(kFormatVersion) +
                  ")");
    LogRecord first;
    std::string why;
    std::uint64_t size = 0;
    switch (ReadAt(8, &first, &why, &size)) {
      case Read::kOk:
        break;
      case Read::kEnd:
        throw Error(path + ": not a PBS log: the header record is missing");
      case Read::kTorn:
        throw Error(path + ": not a PBS log: the header record is unreadable (" + why + ")");
      case Read::kCorrupt:
      case Read::kInvalid:
        throw Error(path +
                    ": not a PBS log: the header record is unreadable (corrupt record at "
                    "byte 8 (" +
                    why + "))");
    }
    if (first.type != LogRecordType::kHeader)
      throw Error(path + ": not a PBS log: the first record is not a header");
    header_ = HeaderFromJson(first.payload, path);
    first_record_offset_ = offset_ = 8 + size;
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

LogReader::~LogReader() {
  if (fd_ >= 0) ::close(fd_);
}

std::string_view LogReader::Bytes(std::uint64_t at, std::size_t n) {
  if (at < window_at_ || at + n > window_at_ + window_size_) {
    // A window that ended short at the end of the file is read again: the file may have grown.
    // It covers what is asked and, up to kWindowBytes, what the file holds after it.
    window_at_ = at;
    const std::uint64_t left = file_size_ > at ? file_size_ - at : 0;
    const std::size_t want = std::max<std::size_t>(
        n, static_cast<std::size_t>(std::min<std::uint64_t>(left, kWindowBytes)));
    if (want > window_capacity_) {
      window_ = std::make_unique_for_overwrite<char[]>(want);
      window_capacity_ = want;
    }
    std::size_t got = 0;
    while (got < want) {
      const ssize_t r = ::pread(fd_, window_.get() + got, want - got, static_cast<off_t>(at + got));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      got += static_cast<std::size_t>(r);
    }
    window_size_ = got;
    file_size_ = std::max(file_size_, at + got);
  }
  const std::size_t from = static_cast<std::size_t>(at - window_at_);
  return std::string_view(window_.get() + from, std::min(n, window_size_ - from));
}

LogReader::Read LogReader::ReadAt(std::uint64_t at, LogRecord* record, std::string* why,
                                  std::uint64_t* size) {
  const std::string_view len = Bytes(at, 4);
  if (len.empty()) return Read::kEnd;
  if (len.size() < 4) {
    *why = "torn record at byte " + std::to_string(at) + " (its length is cut short)";
    *size = len.size();
    return Read::kTorn;
  }
  const std::uint32_t body_size = GetU32(reinterpret_cast<const unsigned char*>(len.data()));
  if (body_size < kBodyHeaderBytes || body_size > kMaxBodyBytes) {
    *why = "impossible length " + std::to_string(body_size);
    return Read::kCorrupt;
  }
  const std::size_t total = std::size_t{body_size} + 8;
  const std::string_view rec = Bytes(at, total);
  if (rec.size() < total) {
    *why = "torn record at byte " + std::to_string(at) + " (needs " + std::to_string(total) +
           " bytes, " + std::to_string(rec.size()) + " left)";
    *size = rec.size();
    return Read::kTorn;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(rec.data());
  if (Crc32(rec.substr(0, 4 + body_size)) != GetU32(p + 4 + body_size)) {
    *why = "CRC mismatch";
    return Read::kCorrupt;
  }
  *size = total;
  if (std::string bad = InvalidHead(p); !bad.empty()) {
    *why = std::move(bad);
    return Read::kInvalid;
  }
  record->type = static_cast<LogRecordType>(p[4]);
  record->direction = static_cast<LogDirection>(p[5]);
  record->channel = static_cast<LogChannel>(p[6]);
  record->robot_id = GetU16(p + 8);
  record->time_s = static_cast<double>(GetI64(p + 12)) / 1e6;
  record->payload.assign(rec.data() + 4 + kBodyHeaderBytes, body_size - kBodyHeaderBytes);
  record->offset = at;
  return Read::kOk;
}

std::uint64_t LogReader::FindNextRecord(std::uint64_t after) {
  // Candidates are cheap to test (a plausible length and body header, about one in 2^30 for
  // random bytes); only they are read whole and checked against their CRC.
  for (std::uint64_t base = after + 1;;) {
    // Ask for no more than the file holds: Bytes() would allocate what is asked.
    const auto ask = [&] {
      return static_cast<std::size_t>(std::clamp<std::uint64_t>(
          file_size_ > base ? file_size_ - base : 0, kRecordHeadBytes, kWindowBytes));
    };
    std::string_view w = Bytes(base, ask());
    if (w.size() < kRecordHeadBytes) return std::numeric_limits<std::uint64_t>::max();
    const std::size_t last = w.size() - kRecordHeadBytes;
    for (std::size_t i = 0; i <= last; ++i) {
      const auto* q = reinterpret_cast<const unsigned char*>(w.data()) + i;
      const std::uint32_t n = GetU32(q);
      if (n < kBodyHeaderBytes || n > kMaxBodyBytes || !InvalidHead(q).empty()) continue;
      LogRecord r;
      std::string why;
      std::uint64_t size = 0;
      if (ReadAt(base + i, &r, &why, &size) == Read::kOk) return base + i;
      w = Bytes(base, ask());  // the read may have moved the window
    }
    base += last + 1;
  }
}

bool LogReader::Next(LogRecord* record) {
  while (!done_) {
    std::string why;
    std::uint64_t size = 0;
    const Read r = ReadAt(offset_, record, &why, &size);
    switch (r) {
      case Read::kOk:
        offset_ += size;
        return true;
      case Read::kEnd:
        done_ = true;
        return false;
      case Read::kInvalid:
        skipped_.push_back({offset_, size, why});
        offset_ += size;
        continue;
      case Read::kTorn:
      case Read::kCorrupt:
        break;
    }
    const std::uint64_t next = FindNextRecord(offset_);
    if (next != std::numeric_limits<std::uint64_t>::max()) {
      // A damaged record (a flipped bit, a torn write in the middle): only it is lost.
      skipped_.push_back(
          {offset_, next - offset_, r == Read::kTorn ? "torn, with whole records after it" : why});
      offset_ = next;
      continue;
    }
    tail_problem_ = r == Read::kTorn
                        ? why
                        : "corrupt record at byte " + std::to_string(offset_) + " (" + why + ")";
    ignored_bytes_ = file_size_ > offset_ ? file_size_ - offset_ : 0;
    done_ = true;
  }
  return false;
}

void LogReader::Rewind() {
  offset_ = first_record_offset_;
  done_ = false;
  tail_problem_.clear();
  ignored_bytes_ = 0;
  skipped_.clear();
}

std::uint64_t LogReader::skipped_bytes() const {
  std::uint64_t n = 0;
  for (const LogSkip& s : skipped_) n += s.bytes;
  return n;
}

std::string LogReader::SkippedSummary() const {
  if (skipped_.empty()) return std::string();
  std::string out = "skipped " + std::to_string(skipped_.size()) + " damaged record" +
                    (skipped_.size() == 1 ? "" : "s") + " (" + std::to_string(skipped_bytes()) +
                    " bytes): ";
  constexpr std::size_t kShown = 5;
  for (std::size_t i = 0; i < skipped_.size() && i < kShown; ++i)
    out += (i ? ", " : "") + std::to_string(skipped_[i].bytes) + " bytes at byte " +
           std::to_string(skipped_[i].offset) + " (" + skipped_[i].why + ")";
  if (skipped_.size() > kShown) out += ", ...";
  return out;
}

}  // namespace pbs
