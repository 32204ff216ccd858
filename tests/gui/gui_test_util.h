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
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/link_test_util.h"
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

/// The shipped strategy config.
inline std::string ShippedConfig() {
  return std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
}

/// A window on `runner` as the tests want it: no speech, the given size, shown and active.
inline std::unique_ptr<gui::MainWindow> QuietWindow(gui::Runner& runner, int width = 1600,
                                                    int height = 1000) {
  gui::WindowOptions wo;
  wo.speech = false;
  auto window = std::make_unique<gui::MainWindow>(runner, wo);
  window->resize(width, height);
  Show(*window);
  return window;
}

/// The embedded match's options: seeded, no log, `config` (default the shipped one).
inline gui::SimSourceOptions SimOptions(std::uint32_t seed = 1, const std::string& config = "",
                                        const std::string& opponent = "pbs") {
  gui::SimSourceOptions o;
  o.seed = seed;
  o.opponent = opponent;
  o.config_path = config.empty() ? ShippedConfig() : config;
  return o;
}

/// A window on the embedded match, with no speech and no log; the runner is stepped by the test
/// (no worker thread).
struct SimWindow {
  explicit SimWindow(std::uint32_t seed = 1, const std::string& opponent = "pbs")
      : SimWindow(SimOptions(seed, "", opponent)) {}
  explicit SimWindow(const gui::SimSourceOptions& options)
      : runner(std::make_unique<gui::Runner>(gui::MakeSimSource(options))),
        window(QuietWindow(*runner)) {}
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
  const gui::Frame& frame() const { return *runner->frame(); }
  std::unique_ptr<gui::Runner> runner;
  std::unique_ptr<gui::MainWindow> window;
};

/// A strategy config like the shipped one whose player tree is this test's own copy of
/// trees/player.json, so a test can edit it (never the shipped file).
struct TreeCopy {
  explicit TreeCopy(const std::string& folder = "gui-trees") {
    namespace fs = std::filesystem;
    const fs::path src(PBS_SOURCE_DIR);
    dir = FreshDir(folder, "trees");
    player = (dir / "player.json").string();
    fs::copy_file(src / "trees/player.json", player);
    fs::copy_file(src / "trees/schema.json", dir / "schema.json");
    Json config = LoadJsonFile((src / "config/strategy.json").string());
    config["trees"]["game"] = (src / "trees/game.json").string();
    config["trees"]["player"] = player;
    config["formations"] = (src / "config/formations.json").string();
    config_path = (dir / "strategy.json").string();
    std::ofstream(config_path) << config.dump(2);
  }
  /// Writes `text` as the player tree, with a modification time a reload cannot miss.
  void Write(const std::string& text) const {
    namespace fs = std::filesystem;
    const auto before = fs::last_write_time(player);
    std::ofstream(player) << text;
    fs::last_write_time(player, before + std::chrono::seconds(2));
  }
  std::filesystem::path dir;
  std::string player, config_path;
};

/// Fake robots 1..n on loopback UDP and a network config file naming their ports and free ones
/// for the base station and its RefBox emulator.
struct UdpRobots {
  explicit UdpRobots(int n) : udp(/*loopback_only=*/true) {
    config.codec = "native";
    std::vector<std::unique_ptr<link::DatagramSocket>> held;
    const auto ports = FreeUdpPorts(static_cast<std::size_t>(2 * n), &held);
    for (int id = 1; id <= n; ++id) {
      link::RobotAddress a;
      a.id = id;
      a.address = 0x7F000001;
      a.report_port = ports[static_cast<std::size_t>(2 * (id - 1))];
      a.debug_port = ports[static_cast<std::size_t>(2 * (id - 1) + 1)];
      config.robots.push_back(a);
    }
    config.refbox_port = FreeTcpPort();  // the window's RefBox emulator listens there
    for (auto& a : config.robots) {
      robots.push_back(std::make_unique<link::RobotSide>(config, a.id, udp));
      a.command_port = robots.back()->command_endpoint().port;
      a.debug_robot_port = robots.back()->debug_endpoint().port;
    }
    held.clear();  // the robots' own sockets are bound: the base station's ports may go now
    path = FreshPath("gui", "network.json");
    std::ofstream(path) << NetworkConfigText(config);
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

/// A base station on UDP (the station source, no log) with fake robots 1..n on loopback, in a
/// window. The test sends the robots' reports, then calls Tick().
struct UdpStationWindow {
  explicit UdpStationWindow(int robots_n = 2, int width = 1600, int height = 1000,
                            const std::string& config = "")
      : robots(robots_n) {
    gui::StationSourceOptions o;
    o.config_path = config.empty() ? ShippedConfig() : config;
    o.network_path = robots.path;
    o.record = false;
    runner = std::make_unique<gui::Runner>(gui::MakeStationSource(o));
    window = QuietWindow(*runner, width, height);
  }
  /// One robots' period after the reports went out: they arrive (Wait), the station ticks and
  /// the window shows (Step).
  void Tick() {
    Wait();
    Step();
  }
  void Wait() { std::this_thread::sleep_for(std::chrono::milliseconds(40)); }
  void Step() {
    runner->Step();
    window->Pump();
  }
  UdpRobots robots;
  std::unique_ptr<gui::Runner> runner;
  std::unique_ptr<gui::MainWindow> window;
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
