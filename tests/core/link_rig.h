// A base station and fake robots wired over one Network, every port chosen by the network
// (free ports), for the robot-link tests and benchmarks.
#pragma once

#include <memory>
#include <vector>

#include "pbs/core/link/clock.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"

namespace pbs::test {

/// `n` robots (ids 1..n) on `robot_address`, the base station on 127.0.0.1, all ports free.
inline link::NetworkConfig RigConfig(const std::string& codec, int n,
                                     std::uint32_t robot_address = 0x7F000001) {
  link::NetworkConfig c;
  c.codec = codec;
  for (int id = 1; id <= n; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = robot_address;
    c.robots.push_back(a);
  }
  return c;
}

/// Opens the robots first (their command and debug ports go into the config), then the link,
/// then points the robots at the link's report and debug ports. `link_network` may wrap
/// `robot_network` (a fault layer on the base station's side).
struct Rig {
  Rig(link::NetworkConfig config, link::Network& robot_network, link::Network& link_network,
      link::Clock clock) {
    for (const link::RobotAddress& a : config.robots)
      robots.push_back(std::make_unique<link::RobotSide>(config, a.id, robot_network));
    for (std::size_t i = 0; i < robots.size(); ++i) {
      config.robots[i].command_port = robots[i]->command_endpoint().port;
      config.robots[i].debug_robot_port = robots[i]->debug_endpoint().port;
    }
    link = std::make_unique<link::RobotLink>(config, link_network, std::move(clock));
    for (std::size_t i = 0; i < robots.size(); ++i) {
      robots[i]->set_report_target(link->report_endpoint(config.robots[i].id));
      robots[i]->set_debug_target(link->debug_endpoint(config.robots[i].id));
    }
  }
  link::RobotSide& robot(int id) { return *robots[static_cast<std::size_t>(id - 1)]; }

  std::vector<std::unique_ptr<link::RobotSide>> robots;
  std::unique_ptr<link::RobotLink> link;
};

/// A Rig over a memory network on a manual clock (at 100 s), for the link tests' fixtures.
struct MemoryRig {
  void Wire(link::NetworkConfig config) {
    rig = std::make_unique<Rig>(std::move(config), net, net, clock.clock());
  }
  link::RobotLink& link() { return *rig->link; }
  std::vector<RobotReport> Poll() {
    std::vector<RobotReport> out;
    link().Poll(out);
    return out;
  }
  /// Sends `bytes` to robot `id`'s report port from a fresh socket on `from`.
  void SendBytes(int id, const std::vector<std::uint8_t>& bytes, std::uint32_t from = 0x7F000001) {
    auto s = net.Open(link::Endpoint{from, 0});
    s->SendTo(bytes, link().report_endpoint(id));
  }

  link::MemoryNetwork net;
  link::ManualClock clock{100.0};
  std::unique_ptr<Rig> rig;
};

}  // namespace pbs::test
