// The native codec, byte by byte in docs/protocol-native.md. Fixed point where the resolution is
// plenty (mm for positions, 1e-4 rad for headings, 0.5 % for percentages), float32 for PID gains.
#include <cmath>
#include <limits>
#include <string>

#include "link/codecs.h"
#include "link/wire.h"
#include "pbs/core/error.h"

namespace pbs::link {
namespace {

constexpr std::uint8_t kMagic0 = 'P';
constexpr std::uint8_t kMagic1 = 'B';
constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 9;
constexpr std::size_t kCrcBytes = 4;
constexpr std::size_t kMaxDatagram = 512;

enum Type : std::uint8_t {
  kTypeReport = 1,
  kTypeCommand = 2,
  kTypePidGet = 16,
  kTypePidSet = 17,
  kTypePidSave = 18,
  kTypePidGains = 19,
  kTypePidAck = 20,
};

enum ReportFlags : std::uint8_t {
  kBallSeen = 1,
  kBallHeld = 2,
  kHasDiagnostics = 4,
  kPcDischarging = 8,
  kNoPose = 16,
  kKnownReportFlags = 31,
};

constexpr std::size_t kReportFixed = 15;
constexpr std::size_t kSeenRobotBytes = 4;
constexpr std::size_t kDiagnosticsBytes = 39;
constexpr std::size_t kGainsBytes = 11 * 4;

constexpr double kMm = 0.001;
constexpr double kHeadingStep = 1e-4;
constexpr double kPi = 3.14159265358979323846;

void RequireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(std::string("native codec: ") + what + " is not finite");
}

void Header(wire::Writer& w, std::uint8_t type, int robot_id, std::uint32_t sequence) {
  if (robot_id < 0 || robot_id > 255)
    throw Error("native codec: robot id " + std::to_string(robot_id) + " is outside 0..255");
  w.U8(kMagic0);
  w.U8(kMagic1);
  w.U8(kVersion);
  w.U8(type);
  w.U8(static_cast<std::uint8_t>(robot_id));
  w.U32(sequence);
}

void Trailer(std::vector<std::uint8_t>& out) {
  const std::uint32_t crc = wire::Crc32(out);
  wire::Writer(out).U32(crc);
}

void Mm(wire::Writer& w, double metres, const char* what) {
  RequireFinite(metres, what);
  w.I16(static_cast<std::int16_t>(wire::Quantise(metres, kMm, -32767, 32767)));
}

void Scaled(wire::Writer& w, double v, double step, bool is_signed, const char* what) {
  RequireFinite(v, what);
  if (is_signed)
    w.I16(static_cast<std::int16_t>(wire::Quantise(v, step, -32767, 32767)));
  else
    w.U16(static_cast<std::uint16_t>(wire::Quantise(v, step, 0, 65535)));
}

void HalfPct(wire::Writer& w, double pct, const char* what) {
  RequireFinite(pct, what);
  w.U8(static_cast<std::uint8_t>(wire::Quantise(pct, 0.5, 0, 255)));
}

void Confidence(wire::Writer& w, double c, const char* what) {
  RequireFinite(c, what);
  w.U8(static_cast<std::uint8_t>(wire::Quantise(c, 1.0 / 255, 0, 255)));
}

int SignExtend12(std::uint32_t v) {
  return v >= 0x800u ? static_cast<int>(v) - 0x1000 : static_cast<int>(v);
}

std::uint32_t CommitValue(const std::string& commit) {
  if (commit.size() != 7) throw Error("native codec: commit '" + commit + "' is not 7 hex digits");
  std::uint32_t v = 0;
  for (char c : commit) {
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    else
      throw Error("native codec: commit '" + commit + "' is not 7 hex digits");
    v = v * 16 + static_cast<std::uint32_t>(d);
  }
  return v;
}

std::string CommitText(std::uint32_t v) {
  static const char* kHex = "0123456789abcdef";
  std::string s(7, '0');
  for (int i = 6; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = kHex[v & 15u];
    v >>= 4;
  }
  return s;
}

void Gains(wire::Writer& w, const SkillGains& g) {
  for (double v : g) {
    RequireFinite(v, "a PID gain");
    if (std::abs(v) > std::numeric_limits<float>::max())
      throw Error("native codec: PID gain " + std::to_string(v) + " does not fit a float32");
    w.F32(static_cast<float>(v));
  }
}

bool ReadGains(wire::Reader& r, SkillGains& g) {
  for (double& v : g) {
    v = r.F32();
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// Checks magic, version, size and CRC; on success `type`, `robot`, `sequence` and the payload
/// reader are set.
DecodeResult Open(std::span<const std::uint8_t> bytes, std::uint8_t& type, int& robot,
                  std::uint32_t& sequence, std::span<const std::uint8_t>& payload) {
  if (bytes.size() > kMaxDatagram) return {DropReason::kOversized, "longer than 512 bytes"};
  if (bytes.size() < 2) return {DropReason::kTruncated, "shorter than the magic number"};
  if (bytes[0] != kMagic0 || bytes[1] != kMagic1) return {DropReason::kBadMagic, "not 'PB'"};
  if (bytes.size() < kHeaderBytes + kCrcBytes)
    return {DropReason::kTruncated, "shorter than header and checksum"};
  if (bytes[2] != kVersion) return {DropReason::kBadVersion, "protocol version is not 1"};
  const std::size_t body = bytes.size() - kCrcBytes;
  wire::Reader crc_reader(bytes.subspan(body));
  const bool crc_ok = crc_reader.U32() == wire::Crc32(bytes.first(body));
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  // (Fuzz builds let bad checksums through so the fuzzer reaches the payload parser.)
  if (!crc_ok) return {DropReason::kBadChecksum, "CRC-32 mismatch"};
#else
  (void)crc_ok;
#endif
  type = bytes[3];
  robot = bytes[4];
  wire::Reader seq(bytes.subspan(5, 4));
  sequence = seq.U32();
  payload = bytes.subspan(kHeaderBytes, body - kHeaderBytes);
  return {};
}

DecodeResult Size(std::size_t have, std::size_t want) {
  if (have < want) return {DropReason::kTruncated, "payload shorter than its type needs"};
  if (have > want) return {DropReason::kMalformed, "bytes after the end of the payload"};
  return {};
}

class NativeCodec final : public Codec {
 public:
  std::string_view name() const override { return "native"; }
  std::size_t max_datagram_bytes() const override { return kMaxDatagram; }
  bool carries_robot_id() const override { return true; }
  std::uint64_t sequence_modulus() const override { return std::uint64_t{1} << 32; }

  void EncodeReport(const RobotReport& r, std::vector<std::uint8_t>& out) const override {
    out.clear();
    if (r.teammates.size() > kMaxSeenRobots || r.opponents.size() > kMaxSeenRobots)
      throw Error("native codec: more than 32 teammates or opponents in one report");
    wire::Writer w(out);
    Header(w, kTypeReport, r.robot_id, r.sequence);
    const Diagnostics& d = r.diagnostics;
    std::uint8_t flags = 0;
    if (r.ball.seen) flags |= kBallSeen;
    if (r.ball.held) flags |= kBallHeld;
    if (r.has_diagnostics) flags |= kHasDiagnostics;
    if (r.has_diagnostics && d.pc_discharging) flags |= kPcDischarging;
    if (!r.has_pose) flags |= kNoPose;
    w.U8(flags);
    Mm(w, r.pose.x, "pose x");
    Mm(w, r.pose.y, "pose y");
    RequireFinite(r.pose.theta, "pose theta");
    w.I16(static_cast<std::int16_t>(
        wire::Quantise(sdk::WrapAngle(r.pose.theta), kHeadingStep, -31416, 31416)));
    if (r.ball.dribbler_status < 0 || r.ball.dribbler_status > 255)
      throw Error("native codec: dribbler status outside 0..255");
    w.U8(static_cast<std::uint8_t>(r.ball.dribbler_status));
    Mm(w, r.ball.relative.x, "ball x");
    Mm(w, r.ball.relative.y, "ball y");
    Confidence(w, r.ball.confidence, "ball confidence");
    w.U8(static_cast<std::uint8_t>(r.teammates.size()));
    w.U8(static_cast<std::uint8_t>(r.opponents.size()));
    for (const auto* list : {&r.teammates, &r.opponents}) {
      for (const SeenRobot& s : *list) {
        // x, y as signed 12-bit cm (+-20.47 m, beyond the cameras' 15 m), confidence in 8 bits.
        RequireFinite(s.relative.x, "seen robot x");
        RequireFinite(s.relative.y, "seen robot y");
        RequireFinite(s.confidence, "seen robot confidence");
        const auto x = static_cast<std::uint32_t>(wire::Quantise(s.relative.x, 0.01, -2047, 2047));
        const auto y = static_cast<std::uint32_t>(wire::Quantise(s.relative.y, 0.01, -2047, 2047));
        const auto c = static_cast<std::uint32_t>(wire::Quantise(s.confidence, 1.0 / 255, 0, 255));
        w.U32((x & 0xFFFu) | ((y & 0xFFFu) << 12) | (c << 24));
      }
    }
    if (r.has_diagnostics) {
      HalfPct(w, d.battery_pct, "battery");
      HalfPct(w, d.battery12_pct, "battery 12 V");
      HalfPct(w, d.qc1_pct, "QC1");
      HalfPct(w, d.qcomni_pct, "QComni");
      HalfPct(w, d.capacitor_pct, "capacitor");
      Scaled(w, d.compass_deg, 0.01, false, "compass");
      Scaled(w, d.linear_velocity, 0.01, true, "linear velocity");
      Scaled(w, d.angular_velocity, 0.01, true, "angular velocity");
      Scaled(w, d.direction_deg, 0.01, false, "direction");
      Scaled(w, d.dribbler_velocity_right, 0.01, true, "dribbler velocity");
      Scaled(w, d.dribbler_velocity_left, 0.01, true, "dribbler velocity");
      Scaled(w, d.dribbler_distance_right_mm, 0.1, false, "dribbler distance");
      Scaled(w, d.dribbler_distance_left_mm, 0.1, false, "dribbler distance");
      Scaled(w, d.motor_temperature_c, 0.01, true, "motor temperature");
      if (d.buttons < 0 || d.buttons > 255) throw Error("native codec: buttons outside 0..255");
      w.U8(static_cast<std::uint8_t>(d.buttons));
      HalfPct(w, d.cpu_pct, "CPU");
      HalfPct(w, d.gpu_pct, "GPU");
      Scaled(w, d.cpu_temperature_c, 0.01, true, "CPU temperature");
      Scaled(w, d.gpu_temperature_c, 0.01, true, "GPU temperature");
      HalfPct(w, d.pc_battery_pct, "PC battery");
      Scaled(w, d.loop_ms, 0.25, false, "loop time");
      w.U32(CommitValue(d.commit));
      Scaled(w, d.since_command_ms, 0.25, false, "time since command");
    }
    Trailer(out);
  }

  DecodeResult DecodeReport(std::span<const std::uint8_t> bytes, RobotReport& out) const override {
    std::uint8_t type;
    int robot;
    std::uint32_t sequence;
    std::span<const std::uint8_t> payload;
    if (DecodeResult res = Open(bytes, type, robot, sequence, payload); !res.ok()) return res;
    if (type != kTypeReport) return {DropReason::kBadType, "not a report"};
    if (payload.size() < kReportFixed) return {DropReason::kTruncated, "report shorter than 15"};
    wire::Reader r(payload);
    const std::uint8_t flags = r.U8();
    if (flags & ~kKnownReportFlags) return {DropReason::kMalformed, "unknown report flags"};
    RobotReport rep;
    rep.robot_id = robot;
    rep.sequence = sequence;
    rep.pose.x = r.I16() * kMm;
    rep.pose.y = r.I16() * kMm;
    rep.pose.theta = r.I16() * kHeadingStep;
    if (std::abs(rep.pose.theta) > kPi + kHeadingStep)
      return {DropReason::kOutOfRange, "heading outside [-pi, pi]"};
    rep.ball.seen = flags & kBallSeen;
    rep.ball.held = flags & kBallHeld;
    rep.ball.dribbler_status = r.U8();
    rep.ball.relative.x = r.I16() * kMm;
    rep.ball.relative.y = r.I16() * kMm;
    rep.ball.confidence = r.U8() / 255.0;
    const std::size_t n_team = r.U8();
    const std::size_t n_opp = r.U8();
    if (n_team > kMaxSeenRobots || n_opp > kMaxSeenRobots)
      return {DropReason::kOutOfRange, "more than 32 seen robots"};
    rep.has_diagnostics = flags & kHasDiagnostics;
    rep.has_pose = !(flags & kNoPose);
    const std::size_t want = kReportFixed + (n_team + n_opp) * kSeenRobotBytes +
                             (rep.has_diagnostics ? kDiagnosticsBytes : 0);
    if (DecodeResult res = Size(payload.size(), want); !res.ok()) return res;
    if (!rep.has_diagnostics && (flags & kPcDischarging))
      return {DropReason::kMalformed, "discharging flag without diagnostics"};
    rep.teammates.resize(n_team);
    rep.opponents.resize(n_opp);
    for (auto* list : {&rep.teammates, &rep.opponents}) {
      for (SeenRobot& s : *list) {
        const std::uint32_t v = r.U32();
        s.relative.x = SignExtend12(v & 0xFFFu) * 0.01;
        s.relative.y = SignExtend12((v >> 12) & 0xFFFu) * 0.01;
        s.confidence = (v >> 24) / 255.0;
      }
    }
    if (rep.has_diagnostics) {
      Diagnostics& d = rep.diagnostics;
      d.battery_pct = r.U8() * 0.5;
      d.battery12_pct = r.U8() * 0.5;
      d.qc1_pct = r.U8() * 0.5;
      d.qcomni_pct = r.U8() * 0.5;
      d.capacitor_pct = r.U8() * 0.5;
      d.compass_deg = r.U16() * 0.01;
      d.linear_velocity = r.I16() * 0.01;
      d.angular_velocity = r.I16() * 0.01;
      d.direction_deg = r.U16() * 0.01;
      d.dribbler_velocity_right = r.I16() * 0.01;
      d.dribbler_velocity_left = r.I16() * 0.01;
      d.dribbler_distance_right_mm = r.U16() * 0.1;
      d.dribbler_distance_left_mm = r.U16() * 0.1;
      d.motor_temperature_c = r.I16() * 0.01;
      d.buttons = r.U8();
      d.cpu_pct = r.U8() * 0.5;
      d.gpu_pct = r.U8() * 0.5;
      d.cpu_temperature_c = r.I16() * 0.01;
      d.gpu_temperature_c = r.I16() * 0.01;
      d.pc_battery_pct = r.U8() * 0.5;
      d.pc_discharging = flags & kPcDischarging;
      d.loop_ms = r.U16() * 0.25;
      const std::uint32_t commit = r.U32();
      if (commit >= (1u << 28)) return {DropReason::kOutOfRange, "commit wider than 7 hex digits"};
      d.commit = CommitText(commit);
      d.since_command_ms = r.U16() * 0.25;
    }
    out = std::move(rep);
    return {};
  }

  void EncodeCommand(const RobotCommand& c, std::vector<std::uint8_t>& out) const override {
    out.clear();
    if (c.command.skill_id < 0 || c.command.skill_id > 255)
      throw Error("native codec: skill id " + std::to_string(c.command.skill_id) +
                  " is outside 0..255");
    if ((c.side != 0 && c.side != 1) || (c.shirt != 0 && c.shirt != 1))
      throw Error("native codec: side and shirt must be 0 or 1");
    wire::Writer w(out);
    Header(w, kTypeCommand, c.robot_id, c.sequence);
    w.U8(static_cast<std::uint8_t>(c.command.skill_id));
    // Trailing zero arguments are left out (most skills use two to five of the seven).
    std::size_t count = c.command.args.size();
    for (double a : c.command.args) {
      RequireFinite(a, "a skill argument");
      if (std::abs(a) > 32.767)
        throw Error("native codec: skill argument " + std::to_string(a) +
                    " is outside [-32.767, 32.767]");
    }
    while (count > 0 && wire::Quantise(c.command.args[count - 1], 0.001, -32767, 32767) == 0)
      --count;
    w.U8(static_cast<std::uint8_t>(c.shirt | (c.side << 1) | (count << 2)));
    for (std::size_t i = 0; i < count; ++i)
      w.I16(static_cast<std::int16_t>(wire::Quantise(c.command.args[i], 0.001, -32767, 32767)));
    Trailer(out);
  }

  DecodeResult DecodeCommand(std::span<const std::uint8_t> bytes,
                             RobotCommand& out) const override {
    std::uint8_t type;
    int robot;
    std::uint32_t sequence;
    std::span<const std::uint8_t> payload;
    if (DecodeResult res = Open(bytes, type, robot, sequence, payload); !res.ok()) return res;
    if (type != kTypeCommand) return {DropReason::kBadType, "not a command"};
    if (payload.size() < 2) return {DropReason::kTruncated, "command shorter than 2"};
    wire::Reader r(payload);
    RobotCommand c;
    c.robot_id = robot;
    c.sequence = sequence;
    c.command.skill_id = r.U8();
    const std::uint8_t packed = r.U8();
    if (packed >> 5) return {DropReason::kOutOfRange, "argument count above 7"};
    c.shirt = packed & 1;
    c.side = (packed >> 1) & 1;
    const std::size_t count = packed >> 2;
    if (DecodeResult res = Size(payload.size(), 2 + 2 * count); !res.ok()) return res;
    for (std::size_t i = 0; i < count; ++i) c.command.args[i] = r.I16() * 0.001;
    out = c;
    return {};
  }

  void EncodePid(const PidMessage& m, std::vector<std::uint8_t>& out) const override {
    out.clear();
    wire::Writer w(out);
    switch (m.type) {
      case PidMessage::Type::kGet:
        Header(w, kTypePidGet, m.robot_id, 0);
        break;
      case PidMessage::Type::kSave:
        Header(w, kTypePidSave, m.robot_id, 0);
        break;
      case PidMessage::Type::kSet:
      case PidMessage::Type::kAck:
        if (m.skill < 1 || m.skill > 7)
          throw Error("native codec: PID skill " + std::to_string(m.skill) + " is outside 1..7");
        Header(w, m.type == PidMessage::Type::kSet ? kTypePidSet : kTypePidAck, m.robot_id, 0);
        w.U8(static_cast<std::uint8_t>(m.skill));
        Gains(w, m.gains);
        break;
      case PidMessage::Type::kGains:
        Header(w, kTypePidGains, m.robot_id, 0);
        for (const SkillGains& g : m.all_gains) Gains(w, g);
        break;
    }
    Trailer(out);
  }

  DecodeResult DecodePid(std::span<const std::uint8_t> bytes, PidDirection direction,
                         PidMessage& out) const override {
    std::uint8_t type;
    int robot;
    std::uint32_t sequence;
    std::span<const std::uint8_t> payload;
    if (DecodeResult res = Open(bytes, type, robot, sequence, payload); !res.ok()) return res;
    const bool to_robot = direction == PidDirection::kToRobot;
    PidMessage m;
    m.robot_id = robot;
    wire::Reader r(payload);
    switch (type) {
      case kTypePidGet:
      case kTypePidSave:
        if (!to_robot) return {DropReason::kBadType, "a request coming from a robot"};
        if (DecodeResult res = Size(payload.size(), 0); !res.ok()) return res;
        m.type = type == kTypePidGet ? PidMessage::Type::kGet : PidMessage::Type::kSave;
        break;
      case kTypePidSet:
      case kTypePidAck: {
        if (to_robot != (type == kTypePidSet))
          return {DropReason::kBadType, "set/ack in the wrong direction"};
        if (DecodeResult res = Size(payload.size(), 1 + kGainsBytes); !res.ok()) return res;
        m.type = type == kTypePidSet ? PidMessage::Type::kSet : PidMessage::Type::kAck;
        m.skill = r.U8();
        if (m.skill < 1 || m.skill > 7) return {DropReason::kOutOfRange, "PID skill outside 1..7"};
        if (!ReadGains(r, m.gains)) return {DropReason::kNotFinite, "a gain is NaN or infinite"};
        break;
      }
      case kTypePidGains:
        if (to_robot) return {DropReason::kBadType, "gains going to a robot"};
        if (DecodeResult res = Size(payload.size(), 7 * kGainsBytes); !res.ok()) return res;
        m.type = PidMessage::Type::kGains;
        for (SkillGains& g : m.all_gains)
          if (!ReadGains(r, g)) return {DropReason::kNotFinite, "a gain is NaN or infinite"};
        break;
      default:
        return {DropReason::kBadType, "not a PID message"};
    }
    out = m;
    return {};
  }
};

}  // namespace

std::unique_ptr<Codec> MakeNativeCodec() {
  return std::make_unique<NativeCodec>();
}

}  // namespace pbs::link
