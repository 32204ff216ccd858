// The robots' end of the link: what a robot (the simulator's robots, fake robots in tests and
// benchmarks) does with its three sockets: sends reports, takes commands, answers the debug
// channel like the seed's robots (echo a set, answer a get with all 77 gains, count saves; with
// lar-text a set of Cover's gains is a save too, as on the seed's Go robots).
// Same codec and config as the base station's RobotLink. Not for robot behaviour.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "pbs/core/link/codec.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/messages.h"

namespace pbs::link {

class RobotSide {
 public:
  /// Opens robot `robot_id`'s sockets on its configured address (ports 0: free ones). Reports go
  /// to the base station's configured report port unless set_report_target() says otherwise.
  RobotSide(const NetworkConfig& config, int robot_id, Network& network);

  /// Sends a report; its robot_id and sequence (1, 2, ... wrapping like the codec's ids) are set
  /// here.
  void SendReport(const RobotReport& report);
  /// Sends the diagnostics with every `n`th report only (n >= 1; the native codec can leave
  /// them out, lar-text always carries them). The base station keeps the last ones.
  void set_diagnostics_every(int n) { diagnostics_every_ = n < 1 ? 1 : n; }
  /// Appends the commands that arrived and decoded; returns how many. Start datagrams (the seed
  /// base station's all -1 command) carry none: counted in start_commands(), not appended.
  std::size_t PollCommands(std::vector<RobotCommand>& out);
  /// Answers every debug request that arrived; returns how many it handled.
  std::size_t ServicePid();

  /// Where reports / debug answers go (a base station bound to free ports tells us).
  void set_report_target(const Endpoint& e) { report_target_ = e; }
  void set_debug_target(const Endpoint& e) { debug_target_ = e; }
  Endpoint command_endpoint() const { return command_socket_->local(); }
  Endpoint debug_endpoint() const { return debug_socket_->local(); }
  Endpoint report_source() const { return report_socket_->local(); }

  std::array<SkillGains, 7>& gains() { return gains_; }
  int saves() const { return saves_; }
  std::uint64_t start_commands() const { return start_commands_; }
  /// Undecodable datagrams this robot received, by reason.
  const DropCounts& drops() const { return drops_; }
  const Codec& codec() const { return *codec_; }

 private:
  int id_;
  std::unique_ptr<Codec> codec_;
  std::unique_ptr<DatagramSocket> report_socket_;
  std::unique_ptr<DatagramSocket> command_socket_;
  std::unique_ptr<DatagramSocket> debug_socket_;
  Endpoint report_target_;
  Endpoint debug_target_;
  std::uint32_t sequence_ = 0;
  std::uint64_t reports_sent_ = 0;
  int diagnostics_every_ = 1;
  std::array<SkillGains, 7> gains_{};
  int saves_ = 0;
  std::uint64_t start_commands_ = 0;
  DropCounts drops_{};
  std::vector<std::uint8_t> scratch_;
};

}  // namespace pbs::link
