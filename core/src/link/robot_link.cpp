#include "pbs/core/link/robot_link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "pbs/core/error.h"

namespace pbs::link {
namespace {

constexpr std::array<const char*, 7> kSkillNames = {"Move",  "Attack", "Kick",   "Receive",
                                                    "Cover", "Defend", "Control"};

bool SameGains(const SkillGains& a, const SkillGains& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double scale = std::max({1.0, std::abs(a[i]), std::abs(b[i])});
    if (std::abs(a[i] - b[i]) > 1e-6 * scale) return false;
  }
  return true;
}

/// How long a robot may stay silent before its next report is taken whatever its number: the
/// time its sequence numbers need to cover most of the half of their range at 25 Hz, so that
/// "newer" and "older" are still told apart (lar-text: 64 ids, 2.05 s), or the lost timeout
/// when that comes first.
double ResyncAfterS(std::uint64_t modulus, double timeout_s) {
  constexpr double kNominalRateHz = 25;
  return std::min(timeout_s, 0.8 * static_cast<double>(modulus / 2) / kNominalRateHz);
}

}  // namespace

const char* LinkStateName(LinkState s) {
  switch (s) {
    case LinkState::kNeverSeen:
      return "never_seen";
    case LinkState::kConnected:
      return "connected";
    case LinkState::kLost:
      return "lost";
  }
  return "unknown";
}

const char* PidStateName(PidState s) {
  switch (s) {
    case PidState::kIdle:
      return "idle";
    case PidState::kPending:
      return "pending";
    case PidState::kAcknowledged:
      return "acknowledged";
    case PidState::kNoAnswer:
      return "no_answer";
  }
  return "unknown";
}

std::uint64_t RobotLinkStats::drops_total() const {
  return std::accumulate(drops.begin(), drops.end(), std::uint64_t{0});
}

struct RobotLink::Robot {
  explicit Robot(const RobotAddress& a, std::uint64_t modulus)
      : address(a), sequence(SequenceTracker::LimitsFor(modulus)) {}

  RobotAddress address;
  std::unique_ptr<DatagramSocket> report_socket;
  std::unique_ptr<DatagramSocket> command_socket;
  std::unique_ptr<DatagramSocket> debug_socket;
  SequenceTracker sequence;
  CommsQuality quality;
  double last_accepted_s = -1;
  std::deque<double> received_times;   // within the rate window
  std::optional<RobotReport> pending;  // newest accepted in this poll
  Diagnostics last_diagnostics;
  std::optional<sdk::Pose> last_pose;  // the last pose the robot reported
  double next_start_s = 0;             // when the next start datagram is due
  std::uint32_t command_sequence = 0;
  RobotLinkStats counts;
  PidStatus pid;
  std::array<double, 7> set_deadline{};
  double get_deadline = 0;

  bool connected(double now, double timeout) const {
    return last_accepted_s >= 0 && now - last_accepted_s <= timeout;
  }
};

RobotLink::RobotLink(NetworkConfig config, Network& network, Clock clock)
    : config_(std::move(config)),
      network_(&network),
      clock_(std::move(clock)),
      codec_(MakeCodec(config_.codec)) {
  if (!config_.resolved()) ResolveHosts(config_);
  for (const RobotAddress& a : config_.robots) {
    auto r = std::make_unique<Robot>(a, codec_->sequence_modulus());
    r->counts.robot_id = a.id;
    r->report_socket = network.Open(Endpoint{config_.base_station, a.report_port});
    r->command_socket = network.Open(Endpoint{config_.base_station, a.command_source_port});
    r->debug_socket = network.Open(Endpoint{config_.base_station, a.debug_port});
    robots_.push_back(std::move(r));
  }
}

RobotLink::~RobotLink() = default;

RobotLink::Robot& RobotLink::At(int robot_id) const {
  for (const auto& r : robots_)
    if (r->address.id == robot_id) return *r;
  throw Error("no robot " + std::to_string(robot_id) + " in the network config" +
              (config_.file.empty() ? std::string() : " " + config_.file));
}

void RobotLink::Drop(Robot& r, PacketEvent::Channel channel, const Datagram& d, DropReason reason,
                     double now) {
  ++r.counts.drops[static_cast<std::size_t>(reason)];
  if (tap_) tap_(PacketEvent{now, r.address.id, channel, false, d.bytes, d.from, reason});
}

void RobotLink::Drain() {
  const double now = clock_();
  for (auto& rp : robots_) {
    DrainReports(*rp, now);
    DrainDebug(*rp, now);
  }
}

void RobotLink::WaitAndDrain(double timeout_s) {
  network_->Wait(timeout_s);
  Drain();
}

void RobotLink::SendStart(Robot& r, double now) {
  const double period = config_.timing.start_period_s;
  if (period <= 0 || now < r.next_start_s || r.connected(now, config_.timing.timeout_s)) return;
  if (!codec_->EncodeStart(scratch_)) return;
  r.next_start_s = now + period;
  const Endpoint to{r.address.address, r.address.command_port};
  bool sent = false;
  try {
    sent = r.command_socket->SendTo(scratch_, to);
  } catch (const Error&) {
    sent = false;  // a loopback-only network refuses a real robot's address: counted below
  }
  if (!sent) {
    ++r.counts.commands_refused;
    return;
  }
  ++r.counts.starts_sent;
  if (tap_)
    tap_(PacketEvent{now, r.address.id, PacketEvent::Channel::kCommand, true, scratch_, to,
                     DropReason::kNone});
}

std::size_t RobotLink::Poll(std::vector<RobotReport>& out) {
  const double now = clock_();
  std::size_t appended = 0;
  for (auto& rp : robots_) {
    Robot& r = *rp;
    DrainReports(r, now);
    DrainDebug(r, now);
    ServicePid(r, now);
    SendStart(r, now);
    while (!r.received_times.empty() &&
           r.received_times.front() < now - config_.timing.rate_window_s)
      r.received_times.pop_front();
    if (r.pending) {
      out.push_back(std::move(*r.pending));
      r.pending.reset();
      ++appended;
    }
  }
  return appended;
}

void RobotLink::DrainReports(Robot& r, double now) {
  Datagram d;
  RobotReport report;
  const RobotAddress& a = r.address;
  std::size_t burst = 0;
  while (true) {
    if (burst == kDrainBudget) {
      ++r.counts.budget_hits;
      break;
    }
    if (!r.report_socket->Receive(d)) break;
    ++burst;
    ++r.counts.received;
    if (d.from.address != a.address ||
        (a.report_source_port != 0 && d.from.port != a.report_source_port)) {
      Drop(r, PacketEvent::Channel::kReport, d, DropReason::kWrongSender, now);
      continue;
    }
    const DecodeResult res = codec_->DecodeReport(d.bytes, report);
    if (!res.ok()) {
      Drop(r, PacketEvent::Channel::kReport, d, res.reason, now);
      continue;
    }
    if (codec_->carries_robot_id() && report.robot_id != a.id) {
      Drop(r, PacketEvent::Channel::kReport, d, DropReason::kWrongRobot, now);
      continue;
    }
    report.robot_id = a.id;
    const double timeout = config_.timing.timeout_s;
    const bool resync = !r.connected(now, timeout) ||
                        now - r.last_accepted_s > ResyncAfterS(codec_->sequence_modulus(), timeout);
    const std::uint64_t late_before = r.sequence.late();
    const SequenceTracker::Verdict v = r.sequence.Observe(report.sequence, resync);
    if (v == SequenceTracker::Verdict::kStale && r.sequence.late() != late_before)
      r.received_times.push_back(now);  // a late report is a report received all the same
    if (v != SequenceTracker::Verdict::kNewer) {
      const DropReason why = v == SequenceTracker::Verdict::kDuplicate ? DropReason::kDuplicate
                             : v == SequenceTracker::Verdict::kJump    ? DropReason::kJump
                                                                       : DropReason::kStale;
      if (why != DropReason::kJump) r.quality.Mark(report.sequence);
      Drop(r, PacketEvent::Channel::kReport, d, why, now);
      continue;
    }
    r.quality.Mark(report.sequence);
    if (r.last_accepted_s >= 0 && now - r.last_accepted_s > timeout) {
      // It was out of the world from its timeout until now.
      r.counts.lost_s += now - (r.last_accepted_s + timeout);
      ++r.counts.times_lost;
    }
    r.quality.Advance(report.sequence);
    if (tap_)
      tap_(PacketEvent{now, a.id, PacketEvent::Channel::kReport, false, d.bytes, d.from,
                       DropReason::kNone});
    report.time_s = now;
    if (report.has_diagnostics)
      r.last_diagnostics = report.diagnostics;
    else
      report.diagnostics = r.last_diagnostics;
    if (report.has_pose) {
      r.last_pose = report.pose;
    } else if (r.last_pose) {
      // As the seed base station does: a robot that lost its localisation is where it last was.
      report.pose = *r.last_pose;
      report.has_pose = true;
    }
    ++r.counts.accepted;
    if (r.pending) ++r.counts.superseded;
    r.pending = std::move(report);
    r.last_accepted_s = now;
    r.received_times.push_back(now);
  }
  r.counts.max_burst = std::max<std::uint64_t>(r.counts.max_burst, burst);
}

bool RobotLink::Send(const RobotCommand& command) {
  Robot& r = At(command.robot_id);
  const double now = clock_();
  RobotCommand c = command;
  c.sequence = ++r.command_sequence;
  try {
    codec_->EncodeCommand(c, scratch_);
  } catch (const Error&) {
    ++r.counts.commands_refused;
    return false;
  }
  const Endpoint to{r.address.address, r.address.command_port};
  if (!r.command_socket->SendTo(scratch_, to)) {
    ++r.counts.commands_refused;
    return false;
  }
  ++r.counts.commands_sent;
  if (tap_)
    tap_(PacketEvent{now, r.address.id, PacketEvent::Channel::kCommand, true, scratch_, to,
                     DropReason::kNone});
  return true;
}

void RobotLink::SendPid(Robot& r, const PidMessage& m, double now) {
  PidMessage msg = m;
  msg.robot_id = r.address.id;
  codec_->EncodePid(msg, scratch_);
  const Endpoint to{r.address.address, r.address.debug_robot_port};
  r.debug_socket->SendTo(scratch_, to);
  ++r.counts.pid_sent;
  if (tap_)
    tap_(PacketEvent{now, r.address.id, PacketEvent::Channel::kDebug, true, scratch_, to,
                     DropReason::kNone});
}

void RobotLink::RequestGains(int robot_id) {
  Robot& r = At(robot_id);
  const double now = clock_();
  r.pid.get.state = PidState::kPending;
  r.pid.get.attempts = 1;
  r.get_deadline = now + config_.timing.pid_ack_timeout_s;
  PidMessage m;
  m.type = PidMessage::Type::kGet;
  SendPid(r, m, now);
}

bool RobotLink::SetGains(int robot_id, int skill, const SkillGains& gains) {
  Robot& r = At(robot_id);
  if (skill < 1 || skill > 7)
    throw Error("PID skill " + std::to_string(skill) + " is outside 1..7 (Move .. Control)");
  for (double g : gains)
    if (!std::isfinite(g)) throw Error("PID gains must be finite numbers");
  const std::size_t k = static_cast<std::size_t>(skill - 1);
  PidRequestStatus& s = r.pid.set[k];
  if (s.state == PidState::kPending && SameGains(s.target, gains)) return false;
  if (s.state != PidState::kPending && r.pid.known[k] && SameGains(*r.pid.known[k], gains))
    return false;
  const double now = clock_();
  s.state = PidState::kPending;
  s.target = gains;
  s.attempts = 1;
  r.set_deadline[k] = now + config_.timing.pid_ack_timeout_s;
  PidMessage m;
  m.type = PidMessage::Type::kSet;
  m.skill = skill;
  m.gains = gains;
  SendPid(r, m, now);
  return true;
}

void RobotLink::SaveGains(int robot_id) {
  Robot& r = At(robot_id);
  PidMessage m;
  m.type = PidMessage::Type::kSave;
  SendPid(r, m, clock_());
}

const PidStatus& RobotLink::pid(int robot_id) const {
  return At(robot_id).pid;
}

void RobotLink::DrainDebug(Robot& r, double now) {
  Datagram d;
  PidMessage m;
  const RobotAddress& a = r.address;
  for (std::size_t n = 0; n < kDrainBudget && r.debug_socket->Receive(d); ++n) {
    if (d.from.address != a.address ||
        (a.debug_robot_port != 0 && d.from.port != a.debug_robot_port)) {
      Drop(r, PacketEvent::Channel::kDebug, d, DropReason::kWrongSender, now);
      continue;
    }
    const DecodeResult res = codec_->DecodePid(d.bytes, PidDirection::kFromRobot, m);
    if (!res.ok()) {
      Drop(r, PacketEvent::Channel::kDebug, d, res.reason, now);
      continue;
    }
    if (codec_->carries_robot_id() && m.robot_id != a.id) {
      Drop(r, PacketEvent::Channel::kDebug, d, DropReason::kWrongRobot, now);
      continue;
    }
    if (tap_)
      tap_(PacketEvent{now, a.id, PacketEvent::Channel::kDebug, false, d.bytes, d.from,
                       DropReason::kNone});
    ++r.counts.pid_answers;
    if (m.type == PidMessage::Type::kGains) {
      for (std::size_t k = 0; k < 7; ++k) r.pid.known[k] = m.all_gains[k];
      r.pid.get.state = PidState::kAcknowledged;
    } else {
      // The echo of a set: the robot now has these gains; it acknowledges our request only when
      // it echoes what we asked for (otherwise the retry asks again).
      const std::size_t k = static_cast<std::size_t>(m.skill - 1);
      r.pid.known[k] = m.gains;
      PidRequestStatus& s = r.pid.set[k];
      if (s.state == PidState::kPending && SameGains(s.target, m.gains))
        s.state = PidState::kAcknowledged;
    }
  }
}

void RobotLink::ServicePid(Robot& r, double now) {
  const int retries = config_.timing.pid_retries;
  const double timeout = config_.timing.pid_ack_timeout_s;
  auto fail = [&](PidRequestStatus& s, const std::string& what) {
    s.state = PidState::kNoAnswer;
    ++r.counts.pid_failures;
    r.pid.last_error = "robot " + std::to_string(r.address.id) + " did not " + what + " after " +
                       std::to_string(s.attempts) + " tries";
  };
  for (std::size_t k = 0; k < 7; ++k) {
    PidRequestStatus& s = r.pid.set[k];
    if (s.state != PidState::kPending || now < r.set_deadline[k]) continue;
    if (s.attempts > retries) {
      fail(s, std::string("acknowledge the ") + kSkillNames[k] + " gains");
      continue;
    }
    ++s.attempts;
    ++r.counts.pid_retries;
    r.set_deadline[k] = now + timeout;
    PidMessage m;
    m.type = PidMessage::Type::kSet;
    m.skill = static_cast<int>(k + 1);
    m.gains = s.target;
    SendPid(r, m, now);
  }
  PidRequestStatus& g = r.pid.get;
  if (g.state == PidState::kPending && now >= r.get_deadline) {
    if (g.attempts > retries) {
      fail(g, "answer the request for its gains");
    } else {
      ++g.attempts;
      ++r.counts.pid_retries;
      r.get_deadline = now + timeout;
      PidMessage m;
      m.type = PidMessage::Type::kGet;
      SendPid(r, m, now);
    }
  }
}

RobotLinkStats RobotLink::stats(int robot_id) const {
  const Robot& r = At(robot_id);
  const double now = clock_();
  RobotLinkStats s = r.counts;
  if (r.last_accepted_s >= 0) {
    s.age_s = now - r.last_accepted_s;
    s.state = r.connected(now, config_.timing.timeout_s) ? LinkState::kConnected : LinkState::kLost;
  }
  const double window = config_.timing.rate_window_s;
  s.rate_hz = static_cast<double>(std::count_if(r.received_times.begin(), r.received_times.end(),
                                                [&](double t) { return t >= now - window; })) /
              window;
  s.lost = r.sequence.lost();
  s.late = r.sequence.late();
  s.jumps = r.sequence.jumps();
  s.resyncs = r.sequence.resyncs();
  if (s.state == LinkState::kLost) {
    s.lost_s += now - (r.last_accepted_s + config_.timing.timeout_s);
    ++s.times_lost;
  }
  s.loss_pct = r.sequence.loss_ratio() * 100.0;
  s.comms_quality_pct = r.quality.percent();
  return s;
}

std::vector<RobotLinkStats> RobotLink::AllStats() const {
  std::vector<RobotLinkStats> all;
  for (const auto& r : robots_) all.push_back(stats(r->address.id));
  return all;
}

std::string RobotLink::FormatStats() const {
  std::string s;
  char line[256];
  for (const RobotLinkStats& st : AllStats()) {
    std::snprintf(
        line, sizeof line,
        "robot %d: %s, age %.2f s, %.1f Hz, %llu accepted, %.1f %% lost, quality %s, "
        "%llu commands",
        st.robot_id, LinkStateName(st.state), st.age_s, st.rate_hz,
        static_cast<unsigned long long>(st.accepted), st.loss_pct,
        st.comms_quality_pct < 0
            ? "-"
            : (std::to_string(static_cast<int>(std::lround(st.comms_quality_pct))) + " %").c_str(),
        static_cast<unsigned long long>(st.commands_sent));
    s += line;
    if (st.starts_sent > 0) s += ", " + std::to_string(st.starts_sent) + " starts";
    if (st.times_lost > 0) {
      std::snprintf(line, sizeof line, ", lost %llu times (%.1f s)",
                    static_cast<unsigned long long>(st.times_lost), st.lost_s);
      s += line;
    }
    if (st.resyncs > 0) s += ", " + std::to_string(st.resyncs) + " restarts";
    if (st.budget_hits > 0)
      s += ", " + std::to_string(st.budget_hits) + " drains cut at " +
           std::to_string(kDrainBudget) + " datagrams (a flood)";
    std::string drops;
    for (std::size_t i = 1; i < st.drops.size(); ++i) {
      if (st.drops[i] == 0) continue;
      drops += (drops.empty() ? "" : ", ") +
               std::string(DropReasonName(static_cast<DropReason>(i))) + " " +
               std::to_string(st.drops[i]);
    }
    s += drops.empty() ? "; no drops\n" : "; dropped: " + drops + "\n";
  }
  return s;
}

void RobotLink::Reset() {
  for (auto& rp : robots_) {
    Robot& r = *rp;
    const RobotAddress a = r.address;
    auto report = std::move(r.report_socket);
    auto command = std::move(r.command_socket);
    auto debug = std::move(r.debug_socket);
    r = Robot(a, codec_->sequence_modulus());
    r.counts.robot_id = a.id;
    r.report_socket = std::move(report);
    r.command_socket = std::move(command);
    r.debug_socket = std::move(debug);
  }
}

Endpoint RobotLink::report_endpoint(int id) const {
  return At(id).report_socket->local();
}
Endpoint RobotLink::debug_endpoint(int id) const {
  return At(id).debug_socket->local();
}
Endpoint RobotLink::command_source(int id) const {
  return At(id).command_socket->local();
}

}  // namespace pbs::link
