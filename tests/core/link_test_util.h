// Helpers shared by the robot-link tests (and the station's and the GUI's): sample messages and
// raw datagrams, free loopback ports, network configs as files.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/messages.h"

namespace pbs::test {

/// Free UDP ports on loopback (bound and released; with `keep`, released when the caller clears
/// it, so that sockets it binds to port 0 meanwhile cannot be given one of them).
inline std::vector<std::uint16_t> FreeUdpPorts(
    std::size_t n, std::vector<std::unique_ptr<link::DatagramSocket>>* keep = nullptr) {
  // A socket unregisters itself from its network when it closes: sockets handed to `keep`
  // must not outlive theirs, so that one lives as long as the test program.
  static link::UdpNetwork udp(/*loopback_only=*/true);
  std::vector<std::unique_ptr<link::DatagramSocket>> held;
  std::vector<std::uint16_t> ports;
  for (std::size_t i = 0; i < n; ++i) {
    held.push_back(udp.Open({0x7F000001, 0}));
    ports.push_back(held.back()->local().port);
  }
  if (keep) *keep = std::move(held);
  return ports;
}

/// The kernel's range of ports for connections' own ends (ip_local_port_range; Linux's default
/// when it cannot be read).
inline std::pair<int, int> EphemeralPorts() {
  std::ifstream in("/proc/sys/net/ipv4/ip_local_port_range");
  int lo = 32768, hi = 60999;
  if (!(in >> lo >> hi)) return {32768, 60999};
  return {lo, hi};
}

/// A TCP socket bound to 127.0.0.1:`port` (not listening), or -1 when the port is taken.
inline int BindLoopbackTcp(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) return fd;
  ::close(fd);
  return -1;
}

/// A loopback port that a TCP listener can bind now. Drawn from 11000-19999 outside the kernel's
/// ephemeral range (32768-60999 by default) and away from the fixed ports the tests use, so that
/// no connection opened meanwhile by a test running beside this one can be given it (a UDP port
/// number from FreeUdpPorts can be in use by TCP: the two are allocated apart).
inline std::uint16_t FreeTcpPort() {
  static std::mt19937 rng(std::random_device{}() ^ static_cast<unsigned>(::getpid()));
  std::uniform_int_distribution<int> pick(11000, 19999);
  const auto [lo, hi] = EphemeralPorts();
  for (int attempt = 0; attempt < 500; ++attempt) {
    const int candidate = pick(rng);
    if (candidate >= lo && candidate <= hi) continue;
    const auto port = static_cast<std::uint16_t>(candidate);
    const int fd = BindLoopbackTcp(port);
    if (fd < 0) continue;
    ::close(fd);  // never connected: nothing is left in TIME_WAIT
    return port;
  }
  throw std::runtime_error("no loopback TCP port in 11000-19999 outside the ephemeral range " +
                           std::to_string(lo) + "-" + std::to_string(hi) + " could be bound");
}

/// A loopback TCP port bound but not listening, until released: a connection to it is refused,
/// as to a robot that is down, and nobody else can bind it meanwhile.
class HeldTcpPort {
 public:
  explicit HeldTcpPort(std::uint16_t port) : fd_(BindLoopbackTcp(port)) {
    if (fd_ < 0) throw std::runtime_error("cannot hold loopback TCP port " + std::to_string(port));
  }
  ~HeldTcpPort() { Release(); }
  HeldTcpPort(const HeldTcpPort&) = delete;
  HeldTcpPort& operator=(const HeldTcpPort&) = delete;
  void Release() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

/// `n` different ports of FreeTcpPort's.
inline std::vector<int> FreeTcpPorts(std::size_t n) {
  std::vector<int> ports;
  while (ports.size() < n) {
    const int port = FreeTcpPort();
    if (std::find(ports.begin(), ports.end(), port) == ports.end()) ports.push_back(port);
  }
  return ports;
}

/// A network config as the JSON text of a config file (the RefBox on loopback).
inline std::string NetworkConfigText(const link::NetworkConfig& c) {
  Json robots = Json::array();
  for (const auto& a : c.robots) {
    robots.push_back({{"id", a.id},
                      {"address", link::FormatIpv4(a.address)},
                      {"report_port", a.report_port},
                      {"command_port", a.command_port},
                      {"debug_port", a.debug_port},
                      {"debug_robot_port", a.debug_robot_port}});
    if (a.vision_port != 0) {
      robots.back()["vision_port"] = a.vision_port;
      if (a.vision_address != 0 && a.vision_address != a.address)
        robots.back()["vision_address"] = link::FormatIpv4(a.vision_address);
    }
  }
  const Json j{{"codec", c.codec},
               {"base_station", {{"address", link::FormatIpv4(c.base_station)}}},
               {"refbox", {{"address", "127.0.0.1"}, {"port", c.refbox_port}}},
               {"robots", robots}};
  return j.dump(2);
}

/// A report whose every value sits on the native codec's grid (so a round trip is exact to
/// floating-point noise) and within lar-text's 0.01 cm / 0.01 degree printing.
inline RobotReport SampleReport(int robot_id = 2, std::uint32_t sequence = 17) {
  RobotReport r;
  r.robot_id = robot_id;
  r.sequence = sequence;
  r.pose = {-4.203, 1.1, 1.5};
  r.ball.seen = true;
  r.ball.relative = {1.525, -0.3};
  r.ball.confidence = 0.6;
  r.ball.held = false;
  r.ball.dribbler_status = 3;
  r.teammates = {{{2.3, -0.85}, 0.6}, {{-1.2, 3.4}, 0.2}};
  r.opponents = {{{4.0, 1.0}, 1.0}};
  Diagnostics& d = r.diagnostics;
  d.battery_pct = 24;
  d.battery12_pct = 23.5;
  d.qc1_pct = 90;
  d.qcomni_pct = 88;
  d.capacitor_pct = 97;
  d.compass_deg = 182.25;
  d.linear_velocity = 40;
  d.angular_velocity = -5;
  d.direction_deg = 270;
  d.dribbler_velocity_right = 120;
  d.dribbler_velocity_left = 118;
  d.dribbler_distance_right_mm = 3.5;
  d.dribbler_distance_left_mm = 4;
  d.motor_temperature_c = 35.25;
  d.buttons = 5;
  d.cpu_pct = 23;
  d.cpu_temperature_c = 51;
  d.gpu_pct = 17;
  d.gpu_temperature_c = 48;
  d.pc_battery_pct = 63;
  d.pc_discharging = true;
  d.loop_ms = 33.25;
  d.commit = "a1b2c3d";
  d.since_command_ms = 40;
  return r;
}

inline std::vector<std::uint8_t> Bytes(const std::string& s) {
  return {s.begin(), s.end()};
}
inline std::string Text(const std::vector<std::uint8_t>& b) {
  return {b.begin(), b.end()};
}

}  // namespace pbs::test
