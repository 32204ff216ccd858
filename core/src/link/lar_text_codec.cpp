// The seed team's text datagrams (protocol in docs/protocol-lar-text.md). Their relative frame has
// x to the robot's left and y forward (at heading 0, world dx = yr and world dy = xr), ours has x
// forward and y left, so relative vectors swap components; lengths are cm, angles degrees.
// What their programs write and read was checked against their code: the Go robot
// (Player_YOLO/communication/communication.go, skills/skills.go), the Webots controller
// (RobotControllerV5/Robot.py, comms.py, RobotControllerV5.py) and the base station
// (BaseStation/v15/Code/robot.py, strategy.py); docs/protocol-lar-text.md says field by field.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "link/codecs.h"
#include "pbs/core/error.h"

namespace pbs::link {
namespace {

constexpr std::size_t kMaxDatagram = 1024;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kMaxAbsCm = kMaxAbsPositionM * 100.0;
constexpr double kMaxAbsDeg = 3600.0;
constexpr int kMaxDepth = 3;
constexpr double kMaxAbsCommsPeriodMs = 1e13;

/// One parsed element: a token (number or commit) or a list.
struct Node {
  bool is_list = false;
  std::string_view token;
  std::vector<Node> items;
};

/// Recursive-descent reader of `[a,b,[c,d],]` (spaces already stripped; a comma may trail). An
/// element may be empty (`[1,,2]`: a Go robot outside a git checkout prints an empty commit);
/// only the commit's place accepts one, every number refuses it.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  DecodeResult List(Node& out, int depth) {
    if (depth > kMaxDepth) return {DropReason::kMalformed, "lists nested too deep"};
    if (pos_ >= text_.size() || text_[pos_] != '[') return {DropReason::kMalformed, "expected '['"};
    ++pos_;
    out.is_list = true;
    if (pos_ < text_.size() && text_[pos_] == ']') {
      ++pos_;
      return {};
    }
    while (true) {
      if (pos_ >= text_.size()) return {DropReason::kTruncated, "list not closed"};
      Node item;
      if (text_[pos_] == '[') {
        if (DecodeResult r = List(item, depth + 1); !r.ok()) return r;
      } else {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != ']' &&
               text_[pos_] != '[' && text_[pos_] != ';')
          ++pos_;
        item.token = text_.substr(start, pos_ - start);
      }
      out.items.push_back(std::move(item));
      if (pos_ >= text_.size()) return {DropReason::kTruncated, "list not closed"};
      if (text_[pos_] == ']') {
        ++pos_;
        return {};
      }
      if (text_[pos_] != ',') return {DropReason::kMalformed, "expected ',' or ']'"};
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] == ']') {  // the trailing comma of their lists
        ++pos_;
        return {};
      }
    }
  }

  bool AtEnd() const { return pos_ == text_.size(); }
  bool Consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

/// The text without whitespace (Python prints lists with spaces) and without the NUL bytes that
/// pad a datagram's end (the Go robot echoes its whole 1024-byte receive buffer).
std::string StripSpaces(std::span<const std::uint8_t> bytes) {
  std::size_t n = bytes.size();
  while (n > 0 && bytes[n - 1] == 0) --n;
  std::string s;
  s.reserve(n);
  for (std::uint8_t b : bytes.first(n))
    if (b != ' ' && b != '\t' && b != '\r' && b != '\n') s.push_back(static_cast<char>(b));
  return s;
}

DecodeResult Number(const Node& n, double& out) {
  if (n.is_list) return {DropReason::kNotANumber, "a list where a number belongs"};
  if (n.token.empty()) return {DropReason::kMalformed, "empty element"};
  const char* first = n.token.data();
  const char* last = first + n.token.size();
  const auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec == std::errc::result_out_of_range) return {DropReason::kOutOfRange, "number too large"};
  if (ec != std::errc() || ptr != last) return {DropReason::kNotANumber, "not a number"};
  if (!std::isfinite(out)) return {DropReason::kNotFinite, "NaN or infinity"};
  return {};
}

DecodeResult Bounded(const Node& n, double limit, double& out) {
  if (DecodeResult r = Number(n, out); !r.ok()) return r;
  if (std::abs(out) > limit) return {DropReason::kOutOfRange, "value beyond any robot's reach"};
  return {};
}

DecodeResult Integer(const Node& n, int lo, int hi, int& out) {
  double v;
  if (DecodeResult r = Number(n, v); !r.ok()) return r;
  if (v != std::floor(v)) return {DropReason::kNotANumber, "not an integer"};
  if (v < lo || v > hi) return {DropReason::kOutOfRange, "integer out of its range"};
  out = static_cast<int>(v);
  return {};
}

DecodeResult Confidence(const Node& n, double& out) {
  if (DecodeResult r = Number(n, out); !r.ok()) return r;
  if (out < 0 || out > 100) return {DropReason::kOutOfRange, "confidence outside [0, 100]"};
  out /= 100.0;
  return {};
}

/// Their relative (xr left, yr forward) in cm -> ours (x forward, y left) in m.
sdk::Vec2 FromTheirFrame(double xr_cm, double yr_cm) {
  return {yr_cm / 100.0, xr_cm / 100.0};
}

/// A teammate or opponent: 6 numbers from the Go robot, 7 from the Webots controller (its
/// convertAbsoluteToRelative returns a list of 7; the 7th is 0 and not used).
DecodeResult SeenEntry(const Node& e, SeenRobot& out) {
  if (!e.is_list || (e.items.size() != 6 && e.items.size() != 7))
    return {DropReason::kMalformed, "a robot entry is not a list of 6 or 7"};
  double x, y, conf, orientation, angle, dist, extra;
  if (e.items.size() == 7)
    if (DecodeResult r = Bounded(e.items[6], kMaxAbsCm, extra); !r.ok()) return r;
  if (DecodeResult r = Bounded(e.items[0], kMaxAbsCm, x); !r.ok()) return r;
  if (DecodeResult r = Bounded(e.items[1], kMaxAbsCm, y); !r.ok()) return r;
  if (DecodeResult r = Confidence(e.items[2], conf); !r.ok()) return r;
  if (DecodeResult r = Bounded(e.items[3], kMaxAbsDeg, orientation); !r.ok()) return r;
  if (DecodeResult r = Bounded(e.items[4], kMaxAbsDeg, angle); !r.ok()) return r;
  if (DecodeResult r = Bounded(e.items[5], kMaxAbsCm, dist); !r.ok()) return r;
  out.relative = FromTheirFrame(x, y);
  out.confidence = conf;
  return {};
}

DecodeResult SeenList(const Node& group, std::size_t first, std::vector<SeenRobot>& out) {
  if (group.items.size() > kMaxSeenRobots + first)
    return {DropReason::kOutOfRange, "more than 32 seen robots"};
  out.resize(group.items.size() - first);
  for (std::size_t i = first; i < group.items.size(); ++i)
    if (DecodeResult r = SeenEntry(group.items[i], out[i - first]); !r.ok()) return r;
  return {};
}

DecodeResult Flat(const Node& group, std::size_t count, double* out) {
  if (group.items.size() != count) return {DropReason::kMalformed, "wrong number of values"};
  for (std::size_t i = 0; i < count; ++i)
    if (DecodeResult r = Bounded(group.items[i], kMaxAbsDiagnostic, out[i]); !r.ok()) return r;
  return {};
}

constexpr std::size_t kMaxCommit = 40;  // a whole SHA-1 in hex

/// A commit the text format can carry: short, printable, none of its separators or quotes.
bool IsCommitText(std::string_view s) {
  return s.size() <= kMaxCommit && std::all_of(s.begin(), s.end(), [](char c) {
           return c > ' ' && c < 0x7F && c != ',' && c != ';' && c != '[' && c != ']' &&
                  c != '\'' && c != '"';
         });
}

/// A number written as an integer, the way their robots print ints (Go %v of an int, Python
/// str of an int): rounded to the nearest, no "-0".
void PutInt(std::string& s, double v) {
  if (!(std::abs(v) <= kMaxAbsCommsPeriodMs))
    throw Error("lar-text codec: " + std::to_string(v) + " cannot be written as an integer");
  const long n = std::lround(v);
  s += std::to_string(n);
}

/// Shortest text of a value rounded to 1e-2 (their robots print shortest floats: 152.5, -30).
void Put(std::string& s, double v) {
  v = std::round(v * 100.0) / 100.0;
  if (v == 0) v = 0;  // no "-0"
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, res.ptr);
}

/// Shortest text that reads back to exactly `v` (PID gains must echo unchanged).
void PutExact(std::string& s, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, res.ptr);
}

void RequireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(std::string("lar-text codec: ") + what + " is not finite");
}

/// A seen robot as the Go robot prints its Robot_st: X, Y floats; Conf, Orientation, Angle and
/// Distance ints (communication.go).
void PutEntry(std::string& s, sdk::Vec2 ours, double conf) {
  RequireFinite(ours.x, "a seen robot");
  RequireFinite(ours.y, "a seen robot");
  RequireFinite(conf, "a confidence");
  const double xr = ours.y * 100, yr = ours.x * 100;
  s += '[';
  Put(s, xr);
  s += ',';
  Put(s, yr);
  s += ',';
  PutInt(s, conf * 100);
  s += ",0,";
  PutInt(s, std::atan2(yr, xr) * kDegPerRad);
  s += ',';
  PutInt(s, std::hypot(xr, yr));
  s += "],";
}

/// The ESP32 group: 15 ints, as the Go robot's EspToMsi / MsiToEsp fields are.
/// A diagnostics value lar-text can print: finite and not absurdly large.
void RequireDiagnostic(double v) {
  RequireFinite(v, "a diagnostics value");
  if (std::abs(v) > kMaxAbsDiagnostic) throw Error("lar-text codec: a diagnostics value is absurd");
}

void PutInts(std::string& s, std::initializer_list<double> values) {
  s += '[';
  bool first = true;
  for (double v : values) {
    RequireDiagnostic(v);
    if (!first) s += ',';
    first = false;
    PutInt(s, v);
  }
  s += ']';
}

std::vector<std::uint8_t> Bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

/// cm (or degrees, or a percentage) truncated toward zero exactly as their base station's int()
/// does on the product it computed (robot.py sendInfo: `packetTemp[i] *= 100`, then `int(x)`):
/// 0.29 m is 0.29 * 100 = 28.999999999999996, so 28 cm.
int Truncate(double v) {
  return static_cast<int>(std::trunc(v));
}

class LarTextCodec final : public Codec {
 public:
  std::string_view name() const override { return "lar-text"; }
  std::size_t max_datagram_bytes() const override { return kMaxDatagram; }
  bool carries_robot_id() const override { return false; }
  std::uint64_t sequence_modulus() const override { return 128; }

  void EncodeReport(const RobotReport& r, std::vector<std::uint8_t>& out) const override {
    // Every field in the type the Go robot prints it (communication.go encodeBstationMsg):
    // positions float64, everything else int. Their base station calls int() on the loop time,
    // the message id and the time since the last command (robot.py getInfo), so those must be
    // integers; the rest it reads with float().
    std::string s;
    s.reserve(256);
    const BallDetection& b = r.ball;
    RequireFinite(b.relative.x, "ball x");
    RequireFinite(b.relative.y, "ball y");
    RequireFinite(b.confidence, "ball confidence");
    const double bx = b.relative.y * 100, by = b.relative.x * 100;
    s += '[';
    Put(s, bx);
    s += ',';
    Put(s, by);
    s += ',';
    PutInt(s, b.seen ? b.confidence * 100 : 0);
    s += ',';
    PutInt(s, std::atan2(by, bx) * kDegPerRad);
    s += ',';
    PutInt(s, std::hypot(bx, by));
    s += ',';
    s += std::to_string(b.dribbler_status);
    s += "];[";
    if (r.has_pose) {
      RequireFinite(r.pose.x, "pose x");
      RequireFinite(r.pose.y, "pose y");
      RequireFinite(r.pose.theta, "pose theta");
      // Entry 0 is the robot itself: absolute cm and heading (an int, in (-180, 180]).
      s += '[';
      Put(s, r.pose.x * 100);
      s += ',';
      Put(s, r.pose.y * 100);
      s += ",0,";
      long heading = std::lround(sdk::WrapAngle(r.pose.theta) * kDegPerRad);
      if (heading <= -180) heading += 360;
      s += std::to_string(heading);
      s += ",0,0],";
      for (const SeenRobot& t : r.teammates) PutEntry(s, t.relative, t.confidence);
    }
    s += "];[";
    for (const SeenRobot& o : r.opponents) PutEntry(s, o.relative, o.confidence);
    s += "];";
    const Diagnostics& d = r.diagnostics;
    // The Go robot's EspToMsi order: Battery_12v, Battery_24v, QC1, QComni, Cap, ...
    PutInts(
        s, {d.battery12_pct, d.battery_pct, d.qc1_pct, d.qcomni_pct, d.capacitor_pct, d.compass_deg,
            d.linear_velocity, d.angular_velocity, d.direction_deg, d.dribbler_velocity_right,
            d.dribbler_velocity_left, d.dribbler_distance_right_mm, d.dribbler_distance_left_mm,
            d.motor_temperature_c, static_cast<double>(d.buttons)});
    s += ";[";
    for (double v : {d.cpu_pct, d.cpu_temperature_c, d.gpu_pct, d.gpu_temperature_c,
                     d.pc_battery_pct, d.loop_ms}) {
      RequireDiagnostic(v);
    }
    for (double v : {d.cpu_pct, d.cpu_temperature_c, d.gpu_pct, d.gpu_temperature_c}) {
      PutInt(s, v);
      s += ',';
    }
    if (d.pc_discharging) s += '-';
    PutInt(s, std::abs(d.pc_battery_pct));
    s += ',';
    PutInt(s, d.loop_ms);
    s += ',';
    if (!IsCommitText(d.commit))
      throw Error("lar-text codec: commit '" + d.commit +
                  "' is not short printable text without , ; [ ] or quotes");
    s += d.commit;
    s += ',';
    s += std::to_string(r.sequence % 128);
    s += ',';
    RequireFinite(d.since_command_ms, "time since command");
    PutInt(s, d.since_command_ms);
    s += ']';
    if (s.size() > kMaxDatagram) throw Error("lar-text codec: report longer than 1024 bytes");
    out = Bytes(s);
  }

  DecodeResult DecodeReport(std::span<const std::uint8_t> bytes, RobotReport& out) const override {
    if (bytes.size() > kMaxDatagram) return {DropReason::kOversized, "longer than 1024 bytes"};
    const std::string text = StripSpaces(bytes);
    if (text.empty()) return {DropReason::kTruncated, "empty datagram"};
    Parser p(text);
    std::array<Node, 5> g;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (i > 0 && !p.Consume(';')) {
        if (p.AtEnd()) return {DropReason::kTruncated, "fewer than five groups"};
        return {DropReason::kMalformed, "groups not separated by ';'"};
      }
      if (p.AtEnd()) return {DropReason::kTruncated, "fewer than five groups"};
      if (DecodeResult r = p.List(g[i], 1); !r.ok()) return r;
    }
    if (!p.AtEnd()) return {DropReason::kMalformed, "text after the fifth group"};

    RobotReport rep;
    // Group 1: ball X, Y, Conf, Angle, Dist, Status; the Webots controller adds a 7th (0).
    const Node& ball = g[0];
    if (ball.items.size() != 6 && ball.items.size() != 7)
      return {DropReason::kMalformed, "ball group is not 6 or 7 values"};
    double bx, by, conf, angle, dist, extra;
    if (DecodeResult r = Bounded(ball.items[0], kMaxAbsCm, bx); !r.ok()) return r;
    if (DecodeResult r = Bounded(ball.items[1], kMaxAbsCm, by); !r.ok()) return r;
    if (DecodeResult r = Confidence(ball.items[2], conf); !r.ok()) return r;
    if (DecodeResult r = Bounded(ball.items[3], kMaxAbsDeg, angle); !r.ok()) return r;
    if (DecodeResult r = Bounded(ball.items[4], kMaxAbsCm, dist); !r.ok()) return r;
    if (DecodeResult r = Integer(ball.items[5], 0, 255, rep.ball.dribbler_status); !r.ok())
      return r;
    if (ball.items.size() == 7)
      if (DecodeResult r = Bounded(ball.items[6], kMaxAbsCm, extra); !r.ok()) return r;
    rep.ball.relative = FromTheirFrame(bx, by);
    rep.ball.confidence = conf;
    rep.ball.seen = conf > 0;
    rep.ball.held = rep.ball.dribbler_status == 1 || rep.ball.dribbler_status == 2;

    // Group 2: entry 0 the robot itself (absolute cm, heading deg), then seen teammates. Empty
    // before the robot's vision runs: the seed base station keeps the position it had and reads
    // the rest (robot.py getInfo), so the pose is unknown here and the link fills in the last.
    const Node& team = g[1];
    if (team.items.empty()) {
      rep.has_pose = false;
    } else {
      const Node& self = team.items[0];
      if (!self.is_list || self.items.size() != 6)
        return {DropReason::kMalformed, "the robot's own entry is not a list of 6"};
      double sx, sy, heading, unused;
      if (DecodeResult r = Bounded(self.items[0], kMaxAbsCm, sx); !r.ok()) return r;
      if (DecodeResult r = Bounded(self.items[1], kMaxAbsCm, sy); !r.ok()) return r;
      if (DecodeResult r = Confidence(self.items[2], unused); !r.ok()) return r;
      if (DecodeResult r = Bounded(self.items[3], kMaxAbsDeg, heading); !r.ok()) return r;
      if (DecodeResult r = Bounded(self.items[4], kMaxAbsDeg, unused); !r.ok()) return r;
      if (DecodeResult r = Bounded(self.items[5], kMaxAbsCm, unused); !r.ok()) return r;
      rep.pose = {sx / 100.0, sy / 100.0, sdk::WrapAngle(heading / kDegPerRad)};
      if (DecodeResult r = SeenList(team, 1, rep.teammates); !r.ok()) return r;
    }
    // Group 3: opponents, all relative.
    if (DecodeResult r = SeenList(g[2], 0, rep.opponents); !r.ok()) return r;

    // Group 4: the ESP32's 15 values. The first is the 12 V pack, the second the 24 V one, which
    // their base station shows as the robot's battery (robot.py: battery12 = [0], battery = [1]).
    std::array<double, 15> low;
    if (DecodeResult r = Flat(g[3], low.size(), low.data()); !r.ok()) return r;
    Diagnostics& d = rep.diagnostics;
    d.battery12_pct = low[0];
    d.battery_pct = low[1];
    d.qc1_pct = low[2];
    d.qcomni_pct = low[3];
    d.capacitor_pct = low[4];
    d.compass_deg = low[5];
    d.linear_velocity = low[6];
    d.angular_velocity = low[7];
    d.direction_deg = low[8];
    d.dribbler_velocity_right = low[9];
    d.dribbler_velocity_left = low[10];
    d.dribbler_distance_right_mm = low[11];
    d.dribbler_distance_left_mm = low[12];
    d.motor_temperature_c = low[13];
    if (DecodeResult r = Integer(g[3].items[14], 0, 255, d.buttons); !r.ok()) return r;

    // Group 5: the computer's 9 values; the commit is text, the id 0..127.
    const Node& pc = g[4];
    if (pc.items.size() != 9) return {DropReason::kMalformed, "computer group is not 9 values"};
    std::array<double, 6> v;
    const std::array<std::size_t, 6> numeric = {0, 1, 2, 3, 4, 5};
    for (std::size_t i : numeric)
      if (DecodeResult r = Bounded(pc.items[i], kMaxAbsDiagnostic, v[i]); !r.ok()) return r;
    d.cpu_pct = v[0];
    d.cpu_temperature_c = v[1];
    d.gpu_pct = v[2];
    d.gpu_temperature_c = v[3];
    d.pc_discharging = std::signbit(v[4]);
    d.pc_battery_pct = std::abs(v[4]);
    d.loop_ms = v[5];
    const Node& commit = pc.items[6];
    std::string_view version = commit.token;
    // Python prints a string in a list with quotes ('2f2fLG'); the Go robots print it bare, and
    // empty outside a git checkout.
    if (version.size() >= 2 && (version.front() == '\'' || version.front() == '"') &&
        version.back() == version.front())
      version = version.substr(1, version.size() - 2);
    if (commit.is_list || !IsCommitText(version))
      return {DropReason::kMalformed, "commit is not short printable text"};
    d.commit.assign(version);
    int id;
    if (DecodeResult r = Integer(pc.items[7], 0, 127, id); !r.ok()) return r;
    rep.sequence = static_cast<std::uint32_t>(id);
    // The Go robot's comms period; its first report says 9.223372036854e+12 (the time since Go's
    // zero time, which time.Sub saturates).
    if (DecodeResult r = Bounded(pc.items[8], kMaxAbsCommsPeriodMs, d.since_command_ms); !r.ok())
      return r;
    out = std::move(rep);
    return {};
  }

  bool EncodeStart(std::vector<std::uint8_t>& out) const override {
    // robot.py: every Robot starts with packet = [-1] * 8 and sendInfo(force=True) sends it to
    // robots it has not heard from; the Webots controller answers a command with its status.
    out = Bytes("[-1, -1, -1, -1, -1, -1, -1, -1]");
    return true;
  }

  void EncodeCommand(const RobotCommand& c, std::vector<std::uint8_t>& out) const override {
    const int skill = c.command.skill_id;
    if (skill < 0 || skill > 7)
      throw Error("lar-text codec: skill id " + std::to_string(skill) +
                  " has no lar-text number: the seed team's robots know skills 0..7 (Stop .. "
                  "Control) only; a team's own skill needs the native codec");
    if ((c.side != 0 && c.side != 1) || (c.shirt != 0 && c.shirt != 1))
      throw Error("lar-text codec: side and shirt must be 0 or 1");
    for (double a : c.command.args) {
      RequireFinite(a, "a skill argument");
      if (std::abs(a) > kMaxAbsSkillArgument)
        throw Error("lar-text codec: skill argument " + std::to_string(a) + " is absurd");
    }
    const auto& a = c.command.args;
    auto cm = [&](std::size_t i) { return Truncate(a[i] * 100); };
    auto flag = [&](std::size_t i) { return Truncate(a[i]); };
    std::array<int, 6> w{};
    switch (skill) {
      case sdk::kSkillStop:
        break;
      case sdk::kSkillMove:
        w = {cm(0), cm(1), flag(2), cm(3), cm(4), flag(5)};
        break;
      case sdk::kSkillAttack:
        w = {cm(0), cm(1), 0, 0, 0, flag(2)};
        break;
      case sdk::kSkillKick:
        w = {cm(0), cm(1), flag(2), cm(3), cm(4), 0};
        break;
      case sdk::kSkillReceive:
        w = {cm(0), cm(1), 0, 0, 0, 0};
        break;
      case sdk::kSkillCover: {
        // strategy.py sends [COVER, X1, Y1, X2, Y2, E, A, 0] with the fraction along A->B in
        // both E and A (0.5, 0.5 most often), sendInfo scales both by 100; the Webots controller
        // goes to A + (B - A) * a6 / 100 (Robot.py COVER), the Go robot's Cover.go names them
        // "E" and "A". PBS's A (args[4]) is that fraction: it goes out in both.
        const int pct = Truncate(a[4] * 100);
        w = {cm(0), cm(1), cm(2), cm(3), pct, pct};
        break;
      }
      case sdk::kSkillDefend:
        w = {cm(0), cm(1), 0, 0, 0, flag(2)};
        break;
      case sdk::kSkillControl:
        w = {cm(0), cm(1), Truncate(a[2] * kDegPerRad), flag(3), 0, 0};
        break;
    }
    std::string s;
    s.reserve(64);
    s += '[';
    s += std::to_string(skill);
    for (int v : w) {
      s += ", ";
      s += std::to_string(v);
    }
    s += ", ";
    s += std::to_string(c.side * 2 + c.shirt);
    s += ']';
    out = Bytes(s);
  }

  DecodeResult DecodeCommand(std::span<const std::uint8_t> bytes,
                             RobotCommand& out) const override {
    if (bytes.size() > kMaxDatagram) return {DropReason::kOversized, "longer than 1024 bytes"};
    const std::string text = StripSpaces(bytes);
    if (text.empty()) return {DropReason::kTruncated, "empty datagram"};
    Parser p(text);
    Node list;
    if (DecodeResult r = p.List(list, 1); !r.ok()) return r;
    if (!p.AtEnd()) return {DropReason::kMalformed, "text after the command"};
    // 8 integers; the seed base station's corner branch (strategy.py positionRobotsRefBox,
    // their corner: [DEFEND, x, y, 0, 0, 0, 0]) sends 7, which the Webots controller reads
    // like any other: the side/shirt element is then 0.
    if (list.items.size() != 8 && list.items.size() != 7)
      return {DropReason::kMalformed, "a command is 8 integers"};
    std::array<int, 8> v{};
    for (std::size_t i = 0; i < list.items.size(); ++i)
      if (DecodeResult r = Integer(list.items[i], -1000000, 1000000, v[i]); !r.ok()) return r;
    // The start command: the Webots controller treats a skill of -1 as no new command
    // (RobotControllerV5.py keeps the previous packet), the Go robot prints and ignores it.
    if (v[0] == -1) return {DropReason::kNoCommand, "the start command carries no skill"};
    if (v[0] < 0 || v[0] > 7) return {DropReason::kOutOfRange, "skill outside 0..7"};
    if (v[7] < 0 || v[7] > 3) return {DropReason::kOutOfRange, "side/shirt outside 0..3"};
    RobotCommand c;
    c.command.skill_id = v[0];
    c.side = v[7] >> 1;
    c.shirt = v[7] & 1;
    auto& a = c.command.args;
    auto m = [&](int i) { return v[static_cast<std::size_t>(i)] / 100.0; };
    auto f = [&](int i) { return static_cast<double>(v[static_cast<std::size_t>(i)]); };
    switch (v[0]) {
      case sdk::kSkillStop:
        break;
      case sdk::kSkillMove:
        a = {m(1), m(2), f(3), m(4), m(5), f(6), 0};
        break;
      case sdk::kSkillAttack:
        a = {m(1), m(2), f(6), 0, 0, 0, 0};
        break;
      case sdk::kSkillKick:
        a = {m(1), m(2), f(3), m(4), m(5), 0, 0};
        break;
      case sdk::kSkillReceive:
        a = {m(1), m(2), 0, 0, 0, 0, 0};
        break;
      case sdk::kSkillCover:
        // The fraction along A->B is the 6th argument, in % (Robot.py COVER: args[5] / 100).
        a = {m(1), m(2), m(3), m(4), m(6), 0, 0};
        break;
      case sdk::kSkillDefend:
        a = {m(1), m(2), f(6), 0, 0, 0, 0};
        break;
      case sdk::kSkillControl:
        a = {m(1), m(2), f(3) / kDegPerRad, f(4), 0, 0, 0};
        break;
    }
    out = c;
    return {};
  }

  void EncodePid(const PidMessage& m, std::vector<std::uint8_t>& out) const override {
    std::string s;
    auto gains = [&](const SkillGains& g) {
      s += '[';
      for (std::size_t i = 0; i < g.size(); ++i) {
        RequireFinite(g[i], "a PID gain");
        if (i) s += ", ";
        PutExact(s, g[i]);
      }
      s += ']';
    };
    switch (m.type) {
      case PidMessage::Type::kGet:
        s = "68";
        break;
      case PidMessage::Type::kSave:
        s = "69";
        break;
      case PidMessage::Type::kSet:
      case PidMessage::Type::kAck:
        if (m.skill < 1 || m.skill > 7)
          throw Error("lar-text codec: PID skill " + std::to_string(m.skill) + " is outside 1..7");
        s = std::to_string(m.skill);
        gains(m.gains);
        break;
      case PidMessage::Type::kGains:
        s = "[";
        for (std::size_t k = 0; k < m.all_gains.size(); ++k) {
          for (std::size_t i = 0; i < m.all_gains[k].size(); ++i) {
            RequireFinite(m.all_gains[k][i], "a PID gain");
            if (k || i) s += ", ";
            PutExact(s, m.all_gains[k][i]);
          }
        }
        s += ']';
        break;
    }
    out = Bytes(s);
  }

  DecodeResult DecodePid(std::span<const std::uint8_t> bytes, PidDirection direction,
                         PidMessage& out) const override {
    if (bytes.size() > kMaxDatagram) return {DropReason::kOversized, "longer than 1024 bytes"};
    const std::string text = StripSpaces(bytes);
    if (text.empty()) return {DropReason::kTruncated, "empty datagram"};
    const bool to_robot = direction == PidDirection::kToRobot;
    PidMessage m;
    if (text == "68" || text == "69") {
      if (!to_robot) return {DropReason::kBadType, "a request coming from a robot"};
      m.type = text == "68" ? PidMessage::Type::kGet : PidMessage::Type::kSave;
      out = m;
      return {};
    }
    const std::size_t bracket = text.find('[');
    if (bracket == std::string::npos) return {DropReason::kMalformed, "not 68, 69 or a list"};
    Parser p(std::string_view(text).substr(bracket));
    Node list;
    if (DecodeResult r = p.List(list, 1); !r.ok()) return r;
    if (!p.AtEnd()) return {DropReason::kMalformed, "text after the list"};
    auto read = [&](std::size_t first, SkillGains& g) -> DecodeResult {
      for (std::size_t i = 0; i < g.size(); ++i)
        if (DecodeResult r = Number(list.items[first + i], g[i]); !r.ok()) return r;
      return {};
    };
    if (bracket == 0) {  // the robot's 77 gains
      if (to_robot) return {DropReason::kBadType, "gains going to a robot"};
      if (list.items.size() != 77) return {DropReason::kMalformed, "gains are not 77 numbers"};
      m.type = PidMessage::Type::kGains;
      for (std::size_t k = 0; k < 7; ++k)
        if (DecodeResult r = read(k * 11, m.all_gains[k]); !r.ok()) return r;
      out = m;
      return {};
    }
    Node skill;
    skill.token = std::string_view(text).substr(0, bracket);
    if (DecodeResult r = Integer(skill, 1, 7, m.skill); !r.ok()) return r;
    if (list.items.size() != 11) return {DropReason::kMalformed, "a skill's gains are not 11"};
    m.type = to_robot ? PidMessage::Type::kSet : PidMessage::Type::kAck;
    if (DecodeResult r = read(0, m.gains); !r.ok()) return r;
    out = m;
    return {};
  }
};

}  // namespace

std::unique_ptr<Codec> MakeLarTextCodec() {
  return std::make_unique<LarTextCodec>();
}

}  // namespace pbs::link
