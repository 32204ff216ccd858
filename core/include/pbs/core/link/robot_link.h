// The base station's end of the robot link: one report socket, one command socket and one debug
// (PID) socket per configured robot, a codec, and the per-robot link state (connected or lost,
// packet rate, loss, duplicates, stale and undecodable datagrams by reason, the seed's comms
// quality). Non-blocking: the station loop is Poll() -> tick -> Send() for each command.
// Not for fusing reports into a world model (the strategy tick) nor for the robots' own end
// (RobotSide). Not thread-safe: one thread polls and sends (the station loop).
//
// Under a flood (thousands of datagrams a second on a robot's port) the sockets must be read
// more often than the strategy ticks, or the kernel's receive buffer overflows and the genuine
// reports are lost with the garbage: WaitAndDrain() reads everything that has arrived while the
// loop waits for its next tick (docs/network.md has the figures).
//
// @code
//   pbs::link::UdpNetwork udp;
//   pbs::link::RobotLink link(pbs::link::LoadNetworkConfigOrDefault(""), udp);
//   std::vector<pbs::RobotReport> reports;
//   while (running) {
//     while (now_s < next_tick_s) link.WaitAndDrain(next_tick_s - now_s);  // keeps up with floods
//     reports.clear();
//     link.Poll(reports);                     // the newest report of each robot, if any came
//     for (const pbs::RobotCommand& c : Tick(reports)) link.Send(c);
//   }
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pbs/core/link/clock.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/sequence_tracker.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/messages.h"

namespace pbs::link {

enum class LinkState : std::uint8_t { kNeverSeen, kConnected, kLost };
const char* LinkStateName(LinkState state);

/// Drop counters by reason (index: DropReason).
using DropCounts = std::array<std::uint64_t, static_cast<std::size_t>(DropReason::kCount)>;

/// One robot's link figures at one moment.
struct RobotLinkStats {
  int robot_id = 0;
  LinkState state = LinkState::kNeverSeen;
  double age_s = -1;              ///< since the last accepted report (-1: never)
  double rate_hz = 0;             ///< distinct reports received (not duplicates, not junk) per
                                  ///< second over the sliding window
  std::uint64_t received = 0;     ///< datagrams that reached this robot's report socket
  std::uint64_t accepted = 0;     ///< reports taken (newest first, per poll)
  std::uint64_t superseded = 0;   ///< accepted but overtaken by a newer one in the same poll
  std::uint64_t lost = 0;         ///< sequence numbers never received
  std::uint64_t late = 0;         ///< arrived after a newer one (dropped as stale)
  double loss_pct = 0;            ///< lost / (lost + distinct received) x 100
  double comms_quality_pct = -1;  ///< the seed's figure (-1 until the first id wrap)
  DropCounts drops{};             ///< every dropped datagram of this robot, by reason
  std::uint64_t commands_sent = 0;
  std::uint64_t commands_refused = 0;  ///< the codec could not carry it, or the socket refused
  std::uint64_t pid_sent = 0;          ///< debug datagrams sent, retries included
  std::uint64_t pid_retries = 0;
  std::uint64_t pid_failures = 0;  ///< requests that exhausted their retries
  std::uint64_t pid_answers = 0;   ///< gains lists and acknowledgements taken
  std::uint64_t starts_sent = 0;   ///< start datagrams sent while the robot was not connected
  std::uint64_t jumps = 0;         ///< reports whose sequence jumped, held until confirmed (kJump)
  std::uint64_t resyncs = 0;       ///< confirmed jumps (the robot restarted while connected)
  std::uint64_t times_lost = 0;    ///< how often it went from connected to lost (ongoing included)
  double lost_s = 0;  ///< time spent lost since it was first seen (out of the world), ongoing too
  std::uint64_t max_burst = 0;    ///< most report datagrams read from its socket in one drain
  std::uint64_t budget_hits = 0;  ///< drains that stopped at the per-drain budget (a flood)

  std::uint64_t drop(DropReason r) const { return drops[static_cast<std::size_t>(r)]; }
  std::uint64_t drops_total() const;
};

/// State of one PID request (a skill's set, or the read of all gains).
enum class PidState : std::uint8_t { kIdle, kPending, kAcknowledged, kNoAnswer };
const char* PidStateName(PidState state);

struct PidRequestStatus {
  PidState state = PidState::kIdle;
  int attempts = 0;     ///< sends of the current request
  SkillGains target{};  ///< set: what was asked for
};

/// What the link knows of one robot's PID gains.
struct PidStatus {
  std::array<PidRequestStatus, 7> set;  ///< by skill - 1 (Move .. Control)
  PidRequestStatus get;
  /// The robot's gains as last read or acknowledged, by skill - 1.
  std::array<std::optional<SkillGains>, 7> known;
  std::string last_error;  ///< "robot 3 did not acknowledge the Move gains after 4 tries"
};

/// One datagram in or out, for the recorder.
struct PacketEvent {
  enum class Channel : std::uint8_t { kReport, kCommand, kDebug };
  double time_s = 0;
  int robot_id = 0;
  Channel channel = Channel::kReport;
  bool outgoing = false;
  std::span<const std::uint8_t> bytes;
  Endpoint peer;
  DropReason drop = DropReason::kNone;  ///< incoming: why it was dropped (kNone: taken)
};
using PacketTap = std::function<void(const PacketEvent&)>;

class RobotLink {
 public:
  /// Opens every robot's sockets on `network` (which must outlive the link). Throws pbs::Error
  /// when a socket cannot be bound.
  /// Host names in the config are resolved here (ResolveHosts).
  RobotLink(NetworkConfig config, Network& network, Clock clock = SteadyClock());
  ~RobotLink();
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  /// Reads everything that has arrived, updates the link state, retries PID requests that are
  /// due, sends the codec's start datagram to robots that are not connected (at most every
  /// LinkTiming::start_period_s), and appends to `out` the newest accepted report of each robot
  /// that sent one (in the config's robot order). Reports that left their diagnostics or their
  /// pose out get the last ones received. Returns how many it appended.
  std::size_t Poll(std::vector<RobotReport>& out);

  /// Reads what has arrived on every socket (at most kDrainBudget datagrams a socket) and keeps
  /// the newest report of each robot for the next Poll(); sends nothing.
  void Drain();
  /// Waits up to `timeout_s` for a datagram on any socket of the link's network, then Drain()s.
  void WaitAndDrain(double timeout_s);
  /// Datagrams read from one socket in one drain, at most: enough for a whole tick of a flood at
  /// 25,000 datagrams/s, small enough that a drain never holds the loop up for long.
  static constexpr std::size_t kDrainBudget = 1024;

  /// Sends a command to command.robot_id (its sequence is set by the link). Returns false, and
  /// counts it, when the codec cannot carry it. Throws pbs::Error for a robot not configured.
  bool Send(const RobotCommand& command);

  /// Asks a robot for all its gains (retried until answered or out of retries).
  void RequestGains(int robot_id);
  /// Sets one skill's gains (skill 1..7). Sends nothing and returns false when the robot already
  /// has them (acknowledged or read) or they are already on their way.
  bool SetGains(int robot_id, int skill, const SkillGains& gains);
  /// Asks a robot to save its gains (the protocol has no answer to this).
  void SaveGains(int robot_id);
  const PidStatus& pid(int robot_id) const;

  RobotLinkStats stats(int robot_id) const;
  std::vector<RobotLinkStats> AllStats() const;
  /// A table of AllStats() for people, one robot a line, drops by reason.
  std::string FormatStats() const;
  /// Forgets every robot's link state and counters (the GUI's "reset communications").
  void Reset();

  /// Where the base station listens for a robot's reports / its debug socket is bound.
  Endpoint report_endpoint(int robot_id) const;
  Endpoint debug_endpoint(int robot_id) const;
  Endpoint command_source(int robot_id) const;

  const Codec& codec() const { return *codec_; }
  const NetworkConfig& config() const { return config_; }
  void SetPacketTap(PacketTap tap) { tap_ = std::move(tap); }

  struct Robot;

 private:
  Robot& At(int robot_id) const;
  void DrainReports(Robot& r, double now);
  void DrainDebug(Robot& r, double now);
  void SendStart(Robot& r, double now);
  void ServicePid(Robot& r, double now);
  void SendPid(Robot& r, const PidMessage& m, double now);
  void Drop(Robot& r, PacketEvent::Channel channel, const Datagram& d, DropReason reason,
            double now);

  NetworkConfig config_;
  Network* network_;
  Clock clock_;
  std::unique_ptr<Codec> codec_;
  std::vector<std::unique_ptr<Robot>> robots_;
  PacketTap tap_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace pbs::link
