// What the GUI tests share: the embedded match in a window, a base station on real UDP with
// fake robots on loopback (free ports, a RefBox emulator port of its own), and screenshots.
// The window runs under QT_QPA_PLATFORM=offscreen (set by main_gui_tests.cpp unless the
// environment says otherwise: the Xvfb run sets xcb).
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QString>
#include <QTabWidget>
#include <QTest>
#include <QWidget>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/messages.h"
#include "pbs/gui/main_window.h"
#include "pbs/gui/runner.h"
#include "pbs/gui/source.h"
#include "test_util.h"

namespace pbs::test {

/// Shows a window and makes it the active one (window shortcuts need that).
inline void Show(QWidget& w) {
  w.show();
  w.activateWindow();
  QApplication::setActiveWindow(&w);
  EXPECT_TRUE(QTest::qWaitForWindowActive(&w, 2000));
}

/// A window on the embedded match (seeded), with no speech and no log; the runner is stepped by
/// the test (no worker thread).
struct SimWindow {
  explicit SimWindow(std::uint32_t seed = 1, const std::string& opponent = "pbs") {
    gui::SimSourceOptions o;
    o.seed = seed;
    o.opponent = opponent;
    o.config_path = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
    runner = std::make_unique<gui::Runner>(gui::MakeSimSource(o));
    gui::WindowOptions wo;
    wo.speech = false;
    window = std::make_unique<gui::MainWindow>(*runner, wo);
    window->resize(1600, 1000);
    Show(*window);
  }
  /// Ticks the match `n` times and shows the last frame.
  void Tick(int n) {
    for (int i = 0; i < n; ++i) runner->Step();
    window->Pump();
  }
  /// The view changed (tab, robot): recompute the frame without a tick and show it.
  void Refresh() {
    runner->Refresh();
    window->Pump();
  }
  std::unique_ptr<gui::Runner> runner;
  std::unique_ptr<gui::MainWindow> window;
};

/// Free UDP ports on loopback (bound and released; with `keep`, released when the caller clears
/// it, so that sockets it binds to port 0 meanwhile cannot be given one of them).
inline std::vector<std::uint16_t> FreeUdpPorts(
    std::size_t n, std::vector<std::unique_ptr<link::DatagramSocket>>* keep = nullptr) {
  link::UdpNetwork udp(/*loopback_only=*/true);
  std::vector<std::unique_ptr<link::DatagramSocket>> held;
  std::vector<std::uint16_t> ports;
  for (std::size_t i = 0; i < n; ++i) {
    held.push_back(udp.Open({0x7F000001, 0}));
    ports.push_back(held.back()->local().port);
  }
  if (keep) *keep = std::move(held);
  return ports;
}

/// Fake robots 1..n on loopback UDP and a network config file naming their ports and free ones
/// for the base station and its RefBox emulator.
struct UdpRobots {
  explicit UdpRobots(int n) : udp(/*loopback_only=*/true) {
    config.codec = "native";
    std::vector<std::unique_ptr<link::DatagramSocket>> held;
    const auto ports = FreeUdpPorts(static_cast<std::size_t>(2 * n + 1), &held);
    for (int id = 1; id <= n; ++id) {
      link::RobotAddress a;
      a.id = id;
      a.address = 0x7F000001;
      a.report_port = ports[static_cast<std::size_t>(2 * (id - 1))];
      a.debug_port = ports[static_cast<std::size_t>(2 * (id - 1) + 1)];
      config.robots.push_back(a);
    }
    // A TCP port for the emulator: any free UDP number is very likely free for TCP too.
    config.refbox_port = ports.back();
    for (auto& a : config.robots) {
      robots.push_back(std::make_unique<link::RobotSide>(config, a.id, udp));
      a.command_port = robots.back()->command_endpoint().port;
      a.debug_robot_port = robots.back()->debug_endpoint().port;
    }
    held.clear();  // the robots' own sockets are bound: the base station's ports may go now
    Json list = Json::array();
    for (const auto& a : config.robots)
      list.push_back({{"id", a.id},
                      {"address", "127.0.0.1"},
                      {"report_port", a.report_port},
                      {"command_port", a.command_port},
                      {"debug_port", a.debug_port},
                      {"debug_robot_port", a.debug_robot_port}});
    const Json j{{"codec", "native"},
                 {"base_station", {{"address", "127.0.0.1"}}},
                 {"refbox", {{"address", "127.0.0.1"}, {"port", config.refbox_port}}},
                 {"robots", list}};
    path = FreshPath("gui", "network.json");
    std::ofstream(path) << j.dump(2);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      robots[i]->set_report_target({0x7F000001, config.robots[i].report_port});
      robots[i]->set_debug_target({0x7F000001, config.robots[i].debug_port});
    }
  }
  /// Robot `id` reports standing at (x, y) with `battery` percent.
  void Report(int id, double x, double y, double battery = 90) {
    RobotReport r;
    r.robot_id = id;
    r.pose = {x, y, 0};
    r.diagnostics.battery_pct = battery;
    r.diagnostics.capacitor_pct = 90;
    r.diagnostics.pc_discharging = false;
    r.diagnostics.loop_ms = 20;
    r.diagnostics.commit = "3f95dad";
    robots[static_cast<std::size_t>(id - 1)]->SendReport(r);
  }
  link::UdpNetwork udp;
  link::NetworkConfig config;
  std::vector<std::unique_ptr<link::RobotSide>> robots;
  std::string path;
};

/// Saves a widget's picture under the build tree's gui-screenshots/ (and returns it).
inline QImage Shot(QWidget& w, const std::string& name) {
  const QImage image = w.grab().toImage();
  const std::filesystem::path dir = std::filesystem::path(PBS_BUILD_BIN_DIR) / "gui-screenshots";
  std::filesystem::create_directories(dir);
  image.save(QString::fromStdString((dir / (name + ".png")).string()));
  return image;
}

/// How many distinct colours a picture has (a blank tab has one or two).
inline int DistinctColours(const QImage& image, int step = 3) {
  std::vector<QRgb> seen;
  for (int y = 0; y < image.height(); y += step)
    for (int x = 0; x < image.width(); x += step) {
      const QRgb c = image.pixel(x, y);
      if (std::find(seen.begin(), seen.end(), c) == seen.end()) {
        seen.push_back(c);
        if (seen.size() > 400) return static_cast<int>(seen.size());
      }
    }
  return static_cast<int>(seen.size());
}

}  // namespace pbs::test
