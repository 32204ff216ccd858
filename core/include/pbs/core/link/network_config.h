// The network config: which codec the robots speak, where each of our robots is (address and its
// three sockets' ports), the base station's address, the RefBox's and the addresses the RefBox
// calls our team by. Read strictly from JSON (docs/network.md; presets in config/network/).
// Not for strategy settings (StrategyConfig).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pbs/core/json.h"

namespace pbs::link {

/// One of our robots and its three sockets (seed 5.2.2). Port 0 means "any": for a port to
/// bind, a free one (tests); for a source port to check, no check.
struct RobotAddress {
  int id = 0;
  /// IPv4, host order; 0 until ResolveHosts() when the config names the robot by host name.
  std::uint32_t address = 0;
  /// The config's `address`: a dotted quad or host names, tried in order by ResolveHosts().
  std::vector<std::string> hosts;
  std::uint16_t report_port = 0;          ///< the base station listens for this robot's reports
  std::uint16_t report_source_port = 0;   ///< the robot sends reports from (0: not checked)
  std::uint16_t command_port = 0;         ///< the robot listens for commands
  std::uint16_t command_source_port = 0;  ///< the base station sends commands from (0: any)
  std::uint16_t debug_port = 0;           ///< the base station's end of the debug (PID) socket
  std::uint16_t debug_robot_port = 0;     ///< the robot's end of the debug socket
  /// Where the robot serves its cameras (the vision service, docs/vision.md, TCP): 0 when it
  /// does not. The address defaults to the robot's own.
  std::uint32_t vision_address = 0;
  std::uint16_t vision_port = 0;
};

/// Timing of the link.
struct LinkTiming {
  double timeout_s = 1.0;           ///< no accepted report for this long: the robot is lost
  double rate_window_s = 1.0;       ///< sliding window of the packet rate
  double pid_ack_timeout_s = 0.25;  ///< wait this long for a PID answer before retrying
  int pid_retries = 3;              ///< retries after the first try
  /// A robot that is not connected is sent the codec's start datagram this often (lar-text: the
  /// seed's all -1 command, which their Webots controller waits for); 0: never.
  double start_period_s = 0.25;
};

struct NetworkConfig {
  std::string file;  ///< where it was read ("" when built in code)
  std::string codec = "native";
  std::uint32_t base_station = 0x7F000001;  ///< the address the base station binds
  /// The RefBox: `refbox_host` as written (a dotted quad or a host name), `refbox` its IPv4
  /// address (0 until ResolveHosts() for a host name).
  std::string refbox_host = "127.0.0.1";
  std::uint32_t refbox = 0x7F000001;
  std::uint16_t refbox_port = 28097;
  /// `refbox.team_addresses`: every targetTeam the RefBox may call us by. Empty: the default,
  /// TeamAddresses() says which.
  std::vector<std::string> refbox_team_addresses;
  LinkTiming timing;
  std::vector<RobotAddress> robots;
  /// What was added to every port (the file's "port_offset" plus ApplyPortOffset's): two teams
  /// or simulators on one machine each take their own.
  int port_offset = 0;

  /// The robot with this id, or nullptr.
  const RobotAddress* Find(int id) const;
  /// The targetTeam values that mean us: refbox_team_addresses, or by default the league's
  /// address for our base station (the RefBox's /24 rule, protocols/msl-refbox.md) followed by
  /// the seed base station's own list (refBox.py myIPs).
  std::vector<std::string> TeamAddresses() const;
  /// True once every host name has an address.
  bool resolved() const;
};

/// The seed base station's team addresses (refBox.py myIPs), part of the default.
std::vector<std::string> SeedTeamAddresses();

/// Reads a config from parsed JSON; errors are "FILE: /json/pointer: what was expected". Host
/// names are kept, not resolved.
NetworkConfig ParseNetworkConfig(const Json& json, const std::string& file);
/// Reads and parses a file.
NetworkConfig LoadNetworkConfig(const std::string& path);
/// Adds `offset` to every port the config names (the robots' sockets and cameras, the RefBox's;
/// a port 0, "any", stays 0): what `--port-offset N` does. Throws pbs::Error naming the first
/// port the offset moves out of 1..65535.
void ApplyPortOffset(NetworkConfig& config, int offset);
/// ShareDir()/config/network/loopback.json.
std::string DefaultNetworkConfigPath();
/// `path`, or the default preset when `path` is empty.
NetworkConfig LoadNetworkConfigOrDefault(const std::string& path);

/// The network of a simulated match on an in-memory network (`pbs match`, the GUI's embedded
/// match, and the logs they write): the loopback preset's robots 1 to `robots` and their ports,
/// with `codec` (the memory network has no kernel, so the ports are just names). Its text goes
/// into a match log's header, so that a re-run reads the log as a station's.
Json MatchNetworkJson(const std::string& codec, int robots = 5);

/// Gives every robot (and the RefBox) named by host name an address: each of its `address`
/// entries in turn, the first that resolves to IPv4 wins. Throws pbs::Error
/// "FILE: /robots/0/address: none of 'robot1', 'robot1.local' resolves to an IPv4 address
/// (robot1: Name or service not known; ...)". Does nothing for dotted quads. With `offline`,
/// a name that does not resolve gets 127.255.0.N (N: its place in the config) instead of an
/// error: what a replay on an in-memory network needs.
void ResolveHosts(NetworkConfig& config, bool offline = false);

}  // namespace pbs::link
