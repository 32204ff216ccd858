#include "pbs/core/recorder.h"

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "pbs/core/error.h"
#include "pbs/core/json.h"

namespace pbs {

const char* ConfiguredGitCommit();  // generated: core/src/git_commit.cpp.in

namespace {

constexpr char kMagic[6] = {'P', 'B', 'S', 'L', 'O', 'G'};
constexpr std::uint16_t kFormatVersion = 1;
constexpr std::uint32_t kBodyHeaderBytes = 16;
constexpr std::uint32_t kMaxBodyBytes = 64u << 20;  // a bigger length is a corrupt length field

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
  h.format_version = o.Integer("format", 1, 1, 1000);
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

Recorder::Recorder(const RecorderOptions& options, LogHeader header)
    : header_(std::move(header)), flush_every_(std::max(1, options.flush_every_records)) {
  if (header_.pbs_version.empty()) header_.pbs_version = PbsVersion();
  if (header_.git_commit.empty()) header_.git_commit = GitCommit();
  if (header_.started_utc.empty()) header_.started_utc = UtcNow();
  std::string path = options.path;
  if (path.empty()) {
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    std::filesystem::path base = std::filesystem::path(options.folder) / LogFileName(now);
    path = base.string();
    for (int k = 2; std::filesystem::exists(path); ++k)
      path = (base.parent_path() / (base.stem().string() + "-" + std::to_string(k) + ".pbslog"))
                 .string();
  }
  path_ = path;
  // "x": never overwrite an existing log.
  file_ = std::fopen(path_.c_str(), "wbx");
  if (!file_) throw Error(path_ + ": cannot create the log: " + std::strerror(errno));
  std::string magic(kMagic, sizeof kMagic);
  PutU16(&magic, kFormatVersion);
  if (std::fwrite(magic.data(), 1, magic.size(), file_) != magic.size())
    throw Error(path_ + ": cannot write the log: " + std::strerror(errno));
  bytes_ = magic.size();
  start_monotonic_s_ = MonotonicS();
  Append(LogRecordType::kHeader, LogDirection::kNone, LogChannel::kNone, 0, 0,
         HeaderToJson(header_).dump(), true);
}

Recorder::~Recorder() {
  if (file_) std::fclose(file_);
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

void Recorder::Flush() {
  std::lock_guard lock(mu_);
  if (std::fflush(file_) != 0)
    throw Error(path_ + ": cannot write the log: " + std::strerror(errno));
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
  if (payload.size() > kMaxBodyBytes - kBodyHeaderBytes)
    throw Error(path_ + ": a record of " + std::to_string(payload.size()) +
                " bytes is larger than the format allows");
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
  PutI64(&rec, std::llround(time_s * 1e6));
  rec.append(payload);
  PutU32(&rec, Crc32(rec));
  std::lock_guard lock(mu_);
  // One fwrite per record: a crash tears at most the record being written.
  if (std::fwrite(rec.data(), 1, rec.size(), file_) != rec.size())
    throw Error(path_ + ": cannot write the log: " + std::strerror(errno));
  ++records_;
  bytes_ += rec.size();
  if (flush || ++since_flush_ >= flush_every_) {
    if (std::fflush(file_) != 0)
      throw Error(path_ + ": cannot write the log: " + std::strerror(errno));
    since_flush_ = 0;
  }
}

LogReader::LogReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw Error(path + ": cannot open: " + std::strerror(errno));
  std::error_code ec;
  file_size_ = std::filesystem::file_size(path, ec);
  unsigned char magic[8];
  if (std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw Error(path + ": not a PBS log (it does not start with \"PBSLOG\")");
  const std::uint16_t version = GetU16(magic + 6);
  if (version != kFormatVersion)
    throw Error(path + ": log format version " + std::to_string(version) +
                " is not supported (this build reads version " + std::to_string(kFormatVersion) +
                ")");
  offset_ = 8;
  LogRecord first;
  if (!ReadRecord(&first))
    throw Error(path + ": not a PBS log: the header record is " +
                (tail_problem_.empty() ? "missing" : "unreadable (" + tail_problem_ + ")"));
  if (first.type != LogRecordType::kHeader)
    throw Error(path + ": not a PBS log: the first record is not a header");
  header_ = HeaderFromJson(first.payload, path);
  first_record_offset_ = offset_;
}

LogReader::~LogReader() {
  if (file_) std::fclose(file_);
}

bool LogReader::Next(LogRecord* record) {
  if (done_) return false;
  if (ReadRecord(record)) return true;
  done_ = true;
  return false;
}

void LogReader::Rewind() {
  std::fseek(file_, static_cast<long>(first_record_offset_), SEEK_SET);
  offset_ = first_record_offset_;
  done_ = false;
  tail_problem_.clear();
  ignored_bytes_ = 0;
}

bool LogReader::ReadRecord(LogRecord* record) {
  const std::uint64_t at = offset_;
  auto stop = [&](const std::string& why, std::uint64_t available) {
    tail_problem_ = why;
    // What is left from this record on: what the file holds, at least what was read.
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path_, ec);
    ignored_bytes_ =
        (!ec && size >= at) ? std::max<std::uint64_t>(size - at, available) : available;
    return false;
  };
  unsigned char len_bytes[4];
  const std::size_t got = std::fread(len_bytes, 1, 4, file_);
  if (got == 0) return false;  // a clean end
  if (got < 4)
    return stop("torn record at byte " + std::to_string(at) + " (its length is cut short)", got);
  const std::uint32_t body_size = GetU32(len_bytes);
  if (body_size < kBodyHeaderBytes || body_size > kMaxBodyBytes)
    return stop("corrupt record at byte " + std::to_string(at) + " (impossible length " +
                    std::to_string(body_size) + ")",
                4);
  std::string rec(4 + body_size + 4, '\0');
  std::memcpy(rec.data(), len_bytes, 4);
  const std::size_t rest = std::fread(rec.data() + 4, 1, body_size + 4, file_);
  if (rest < body_size + 4)
    return stop("torn record at byte " + std::to_string(at) + " (needs " +
                    std::to_string(body_size + 8) + " bytes, " + std::to_string(rest + 4) +
                    " left)",
                rest + 4);
  const auto* p = reinterpret_cast<const unsigned char*>(rec.data());
  const std::uint32_t crc = GetU32(p + 4 + body_size);
  if (Crc32(std::string_view(rec.data(), 4 + body_size)) != crc)
    return stop("corrupt record at byte " + std::to_string(at) + " (CRC mismatch)", rec.size());
  record->type = static_cast<LogRecordType>(p[4]);
  record->direction = static_cast<LogDirection>(p[5]);
  record->channel = static_cast<LogChannel>(p[6]);
  record->robot_id = GetU16(p + 8);
  record->time_s = static_cast<double>(GetI64(p + 12)) / 1e6;
  record->payload.assign(rec.data() + 4 + kBodyHeaderBytes, body_size - kBodyHeaderBytes);
  record->offset = at;
  offset_ += rec.size();
  return true;
}

}  // namespace pbs
