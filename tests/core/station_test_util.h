// Helpers of the station's tests (the loop in process and `pbs station` as a process): fake
// robots on loopback UDP that report a plausible situation and collect their commands, free
// ports for the station's sockets, and a whole team on free ports with its network config file.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "link_test_util.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/messages.h"

namespace pbs::test {

/// Robot `id`'s report in a plausible situation: five robots spread over our half and the
/// centre, the ball ahead of robot 4, every robot seeing it.
inline RobotReport ReportOf(int id) {
  RobotReport r;
  const double x = -4.5 + 1.4 * (id - 1), y = (id % 2 == 0 ? 1.2 : -1.0);
  r.pose = {x, y, 0};
  const sdk::Vec2 ball{0.8, 0.3};
  r.ball.seen = true;
  r.ball.relative = {ball.x - x, ball.y - y};
  r.ball.confidence = 0.9;
  r.opponents.push_back({{2.5 - x, -0.5 - y}, 0.8});
  r.diagnostics.battery_pct = 80 + id;
  return r;
}

/// The robots of a network config, each with its own sockets (RobotSide).
class FakeTeam {
 public:
  FakeTeam(const link::NetworkConfig& config, link::Network& network) {
    for (const link::RobotAddress& a : config.robots)
      robots_.push_back(std::make_unique<link::RobotSide>(config, a.id, network));
    ids_.reserve(config.robots.size());
    for (const link::RobotAddress& a : config.robots) ids_.push_back(a.id);
  }
  /// Every robot sends ReportOf(its id).
  void Report() {
    for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i]->SendReport(ReportOf(ids_[i]));
  }
  /// The commands each robot received since the last call (decoded by its codec).
  std::map<int, std::vector<RobotCommand>> Commands() {
    std::map<int, std::vector<RobotCommand>> out;
    for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i]->PollCommands(out[ids_[i]]);
    return out;
  }
  link::RobotSide& robot(std::size_t i) { return *robots_[i]; }
  std::size_t size() const { return robots_.size(); }

 private:
  std::vector<std::unique_ptr<link::RobotSide>> robots_;
  std::vector<int> ids_;
};

/// Gives every base-station port of `c` that is 0 a free one.
inline void FillStationPorts(link::NetworkConfig& c) {
  const auto ports = FreeUdpPorts(2 * c.robots.size());
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    if (c.robots[i].report_port == 0) c.robots[i].report_port = ports[2 * i];
    if (c.robots[i].debug_port == 0) c.robots[i].debug_port = ports[2 * i + 1];
  }
}

/// Robots 1..`count` on loopback: they bind free ports first, the station's ports are free ones
/// too, and the whole config is written to `path` (read back into `config`). Reports go to the
/// config's report ports; AimAt() points them at a station bound elsewhere.
struct FreePortTeam {
  FreePortTeam(const std::string& codec, link::Network& network, std::uint16_t refbox_port,
               const std::string& path_in, int count = 5)
      : path(path_in) {
    link::NetworkConfig c;
    c.codec = codec;
    c.refbox_port = refbox_port;
    for (int id = 1; id <= count; ++id) {
      link::RobotAddress a;
      a.id = id;
      a.address = 0x7F000001;
      c.robots.push_back(a);
    }
    team = std::make_unique<FakeTeam>(c, network);
    for (std::size_t i = 0; i < c.robots.size(); ++i) {
      c.robots[i].command_port = team->robot(i).command_endpoint().port;
      c.robots[i].debug_robot_port = team->robot(i).debug_endpoint().port;
    }
    FillStationPorts(c);
    std::ofstream(path) << NetworkConfigText(c);
    config = link::LoadNetworkConfig(path);
    for (std::size_t i = 0; i < config.robots.size(); ++i) {
      team->robot(i).set_report_target({0x7F000001, config.robots[i].report_port});
      team->robot(i).set_debug_target({0x7F000001, config.robots[i].debug_port});
    }
  }
  /// Points the robots at a station in this process, bound to free ports of its own.
  template <class Station>
  void Aim(Station& station) {
    for (std::size_t i = 0; i < config.robots.size(); ++i) {
      const int id = config.robots[i].id;
      team->robot(i).set_report_target(station.link().report_endpoint(id));
      team->robot(i).set_debug_target(station.link().debug_endpoint(id));
    }
  }
  std::string path;
  link::NetworkConfig config;
  std::unique_ptr<FakeTeam> team;
};

}  // namespace pbs::test
