// The Vision tab (F7) on real gRPC: the embedded match's cameras in all five views at once, a
// robot whose server is down said so and found again when it comes up, a hidden tab asking
// for nothing, `pbs sim` over UDP with a station window, and screenshots at both screen sizes.
#include <QComboBox>
#include <QLabel>
#include <chrono>
#include <csignal>
#include <thread>

#include "gui_test_util.h"
#include "pbs/gui/vision_tab.h"
#ifdef PBS_HAVE_VISION
#include "pbs/sim/camera.h"
#include "pbs/vision/server.h"
#endif

namespace pbs::gui {
namespace {

VisionTab* Vision(MainWindow& w) {
  auto* t = dynamic_cast<VisionTab*>(w.tab("Vision"));
  EXPECT_NE(t, nullptr);
  return t;
}

/// Presses F7 (the Vision tab's key) and returns the tab.
VisionTab* PressF7(MainWindow& w) {
  QTest::keyClick(&w, Qt::Key_F7);
  return Vision(w);
}

#ifdef PBS_HAVE_VISION

// Handles events (and, with `tick`, steps the match so the cameras get new moments) until
// `done` holds or `seconds` pass.
template <class Done, class Tick>
bool Until(Done done, Tick tick, double seconds = 20) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    tick();
    QApplication::processEvents();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

bool AllStreaming(VisionTab& t, int frames = 1) {
  for (int id = 1; id <= 5; ++id) {
    const VisionTab::View v = t.view(id);
    if (!v.streaming || v.image.isNull() || static_cast<int>(v.frames) < frames) return false;
  }
  return true;
}

TEST(VisionTab, F7ShowsEveryRobotsCamerasOfTheEmbeddedMatchAtOnce) {
  test::SimWindow s(5);
  s.Tick(100);
  VisionTab* t = PressF7(*s.window);
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(s.window->tabs()->currentWidget(), t);
  EXPECT_THAT(t->note().toStdString(), ::testing::MatchesRegex("cameras at 127.0.0.1:[0-9]+"));
  // By default every robot streams its first camera with its detections.
  ASSERT_TRUE(Until([&] { return AllStreaming(*t, 2); }, [&] { s.Tick(1); }))
      << t->view(1).status.toStdString() << " / " << t->view(1).error.toStdString();
  for (int id = 1; id <= 5; ++id) {
    const VisionTab::View v = t->view(id);
    EXPECT_EQ(v.camera, "omni");
    EXPECT_EQ(v.overlays, QStringList{"detections"});
    EXPECT_EQ(v.cameras, (QStringList{"omni", "lines", "front_rgb", "front_depth"}));
    EXPECT_EQ(v.image.size(), QSize(480, 480));
    EXPECT_GT(v.fps, 0);
    EXPECT_GE(v.latency_ms, 0);
  }
  // The selectors offer off, each camera, and each camera with each overlay.
  auto* combo = s.window->findChild<QComboBox*>("vision-select-2");
  ASSERT_NE(combo, nullptr);
  QStringList items;
  for (int i = 0; i < combo->count(); ++i) items << combo->itemText(i);
  EXPECT_EQ(items, (QStringList{"off", "omni", "omni + detections", "omni + lines",
                                "omni + detections + lines", "lines", "front_rgb",
                                "front_rgb + detections", "front_depth"}));
  EXPECT_EQ(combo->currentText(), "omni + detections");
  // Choosing from a selector changes that robot's stream only.
  combo->setCurrentIndex(items.indexOf("lines"));
  emit combo->activated(combo->currentIndex());
  t->Choose(3, "front_rgb", {"detections"});
  t->Choose(4, "front_depth");
  t->Choose(5, "");
  ASSERT_TRUE(Until(
      [&] {
        return t->view(2).camera == "lines" && t->view(2).streaming &&
               t->view(3).image.size() == QSize(320, 240) &&
               t->view(4).image.size() == QSize(320, 240) && !t->view(5).streaming &&
               t->view(1).streaming;
      },
      [&] { s.Tick(1); }));
  EXPECT_TRUE(t->view(5).camera.isEmpty());
  t->Poll();
  EXPECT_EQ(combo->currentText(), "lines");
  EXPECT_EQ(s.window->findChild<QComboBox*>("vision-select-5")->currentText(), "off");
  // The lines view is black and white; the depth view is in false colour.
  const QImage lines = t->view(2).image;
  int grey = 0;
  for (int y = 0; y < lines.height(); y += 4)
    for (int x = 0; x < lines.width(); x += 4) {
      const QRgb c = lines.pixel(x, y);
      grey += qRed(c) != 0 && qRed(c) != 255;
    }
  EXPECT_EQ(grey, 0);
  // A click fills the tab with one view; another goes back to all five.
  auto* view3 = s.window->findChild<QWidget*>("vision-view-3");
  ASSERT_NE(view3, nullptr);
  QTest::mouseClick(view3, Qt::LeftButton);
  EXPECT_EQ(t->filled(), 3);
  EXPECT_FALSE(s.window->findChild<QWidget*>("vision-view-1")->isVisible());
  EXPECT_GT(view3->width(), 800);
  QTest::mouseClick(view3, Qt::LeftButton);
  EXPECT_EQ(t->filled(), 0);
  EXPECT_TRUE(s.window->findChild<QWidget*>("vision-view-1")->isVisible());
  // The rate asked for is served (the embedded match ticks at 25 Hz: at most that).
  t->SetRate(5);
  ASSERT_TRUE(
      Until([&] { return t->view(1).streaming && t->view(1).frames > 0; }, [&] { s.Tick(1); }));
  EXPECT_DOUBLE_EQ(t->rate(), 5);
}

// A station whose robot 1 serves on a port nobody listens on, robot 2 on a server the test
// runs, robots 3-5 with no vision_port at all.
struct StationWithCameras {
  StationWithCameras() : robots(5) {
    // Two free TCP ports below the ephemeral range: robot 1's, which the tab keeps trying, can
    // be neither another test's connection nor a connection of the tab's own to itself; it is
    // held (bound, not listening) until its server comes up, so no other test can take it.
    const std::vector<int> ports = test::FreeTcpPorts(2);
    down_port = ports[0];
    down_hold = std::make_unique<test::HeldTcpPort>(static_cast<std::uint16_t>(down_port));
    robots.config.robots[0].vision_port = static_cast<std::uint16_t>(ports[0]);
    robots.config.robots[1].vision_port = static_cast<std::uint16_t>(ports[1]);
    std::ofstream(robots.path) << test::NetworkConfigText(robots.config);
    cameras = std::make_unique<sim::SimCameras>(feed);
    vision::ServerOptions so;
    so.listen = {"127.0.0.1:" + std::to_string(ports[1])};
    server = std::make_unique<vision::Server>(*cameras, so);
    GuiOptions();
  }
  void GuiOptions() {
    StationSourceOptions o;
    o.config_path = test::ShippedConfig();
    o.network_path = robots.path;
    o.record = false;
    runner = std::make_unique<Runner>(MakeStationSource(o));
    window = test::QuietWindow(*runner);
  }
  // A world for the test's own server: each call one moment.
  void Publish() {
    world.Step(world.config().step_s);
    for (int id = 1; id <= 5; ++id) eyes.Look(world.State(), 0, id);
    feed.Publish(world, eyes);
  }
  void Step() {
    Publish();
    runner->Step();
    window->Pump();
  }
  test::UdpRobots robots;
  int down_port = 0;
  std::unique_ptr<test::HeldTcpPort> down_hold;
  sim::SimWorld world{sim::SimConfig{}, 2};
  sim::Perception eyes{sim::PerceptionConfig{}, world.config(), 2};
  sim::CameraFeed feed;
  std::unique_ptr<sim::SimCameras> cameras;
  std::unique_ptr<vision::Server> server;
  std::unique_ptr<Runner> runner;
  std::unique_ptr<MainWindow> window;
};

TEST(VisionTab, AFailingStreamSaysWhyAndReconnectsWhenTheRobotComesUp) {
  StationWithCameras s;
  s.Step();
  VisionTab* t = PressF7(*s.window);
  ASSERT_NE(t, nullptr);
  const std::string down = "127.0.0.1:" + std::to_string(s.down_port);
  ASSERT_TRUE(
      Until([&] { return t->view(1).attempts >= 2 && t->view(2).streaming; }, [&] { s.Step(); }));
  VisionTab::View v = t->view(1);
  EXPECT_TRUE(v.failed);
  EXPECT_THAT(v.error.toStdString(), ::testing::StartsWith(down + ": UNAVAILABLE: "));
  EXPECT_THAT(v.status.toStdString(), ::testing::StartsWith("failed, retrying (attempt "));
  EXPECT_EQ(t->view(2).camera, "omni");
  // No vision_port: no stream, and the note says which robots.
  for (int id = 3; id <= 5; ++id) {
    EXPECT_TRUE(t->view(id).endpoint.isEmpty());
    EXPECT_EQ(t->view(id).status, "no cameras");
    EXPECT_FALSE(t->view(id).streaming);
  }
  EXPECT_NE(t->note().indexOf("no vision_port in " + QString::fromStdString(s.robots.path) +
                              " for robot 3, 4, 5"),
            -1)
      << t->note().toStdString();
  // Robot 1's server comes up: the tab finds it by itself.
  sim::CameraFeed feed1;
  sim::SimCameras cameras1(feed1);
  vision::ServerOptions so;
  so.listen = {down};
  s.down_hold->Release();
  vision::Server up(cameras1, so);
  ASSERT_TRUE(Until([&] { return t->view(1).streaming && !t->view(1).image.isNull(); },
                    [&] {
                      s.Step();
                      feed1.Publish(s.world, s.eyes);
                    }))
      << t->view(1).error.toStdString();
  EXPECT_FALSE(t->view(1).failed);
  EXPECT_EQ(t->view(1).attempts, 0);
  EXPECT_TRUE(t->view(1).error.isEmpty());
  // Hidden, the tab asks for nothing: its streams end and no more frames are made.
  EXPECT_GE(s.server->open_streams(), 1);
  QTest::keyClick(s.window.get(), Qt::Key_F1);
  ASSERT_TRUE(Until([&] { return s.server->open_streams() == 0 && up.open_streams() == 0; },
                    [&] { s.Step(); }, 5));
  const std::uint64_t sent = s.server->frames_sent();
  for (int i = 0; i < 10; ++i) s.Step();
  EXPECT_EQ(s.server->frames_sent(), sent);
}

// `pbs sim` as its own process: the station window drives its robots over UDP and its cameras
// come over gRPC from the same network config.
TEST(VisionTab, WorksWithPbsSimOverUdp) {
  test::UdpRobots probe(5);
  link::NetworkConfig net = probe.config;
  probe.robots.clear();  // their ports become the simulator's
  // The simulator's cameras: ports no connection of a test beside this one can take meanwhile.
  const std::vector<int> vision_ports = test::FreeTcpPorts(5);
  for (std::size_t i = 0; i < 5; ++i)
    net.robots[i].vision_port = static_cast<std::uint16_t>(vision_ports[i]);
  const std::string path = test::FreshPath("gui", "sim-network.json");
  std::ofstream(path) << test::NetworkConfigText(net);
  const std::string cmd = std::string(PBS_BUILD_BIN_DIR) + "/pbs sim --duration 25 --network " +
                          path + " >/dev/null 2>&1 & echo $!";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(pipe, "%d", &pid), 1);
  pclose(pipe);
  StationSourceOptions o;
  o.config_path = test::ShippedConfig();
  o.network_path = path;
  o.record = false;
  Runner runner(MakeStationSource(o));
  auto window = test::QuietWindow(runner);
  VisionTab* t = PressF7(*window);
  ASSERT_NE(t, nullptr);
  t->Choose(2, "front_depth");
  const bool ok = Until([&] { return AllStreaming(*t, 3); },
                        [&] {
                          runner.Step();
                          window->Pump();
                        });
  EXPECT_TRUE(ok) << t->view(1).status.toStdString() << " / " << t->view(1).error.toStdString();
  EXPECT_EQ(t->view(2).camera, "front_depth");
  EXPECT_EQ(t->view(2).image.size(), QSize(320, 240));
  // The station hears the simulated robots too.
  bool heard = false;
  for (const auto& s : runner.frame()->link) heard = heard || s.accepted > 0;
  EXPECT_TRUE(heard);
  window.reset();
  ::kill(pid, SIGTERM);
}

TEST(VisionTab, ScreenshotsAtBothScreenSizes) {
  test::SimWindow s(4);
  s.Tick(300);
  VisionTab* t = PressF7(*s.window);
  ASSERT_NE(t, nullptr);
  // Robot 2 as the seed's Figure 67 shows it: the front camera with its detections; 3 the white
  // lines; 4 the omni camera with its detections; 1 and 5 the other pictures.
  t->Choose(1, "omni", {"detections", "lines"});
  t->Choose(2, "front_rgb", {"detections"});
  t->Choose(3, "lines");
  t->Choose(4, "omni", {"detections"});
  t->Choose(5, "front_depth");
  // The match runs in real time on the runner's worker, as in pbs-gui, so the figures under the
  // pictures are a live window's.
  s.runner->Start();
  ASSERT_TRUE(Until(
      [&] {
        return AllStreaming(*t, 25) && t->view(5).image.size() == QSize(320, 240) &&
               t->view(1).overlays.size() == 2;
      },
      [&] { s.window->Pump(); }, 60));
  for (const auto& [w, h] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    s.window->resize(w, h);
    Until([] { return false; }, [&] { s.window->Pump(); }, 1);
    t->WaitForContent(2000);
    QApplication::processEvents();
    const QImage shot =
        test::Shot(*s.window, "vision-" + std::to_string(w) + "x" + std::to_string(h));
    EXPECT_EQ(shot.size(), QSize(w, h));
    EXPECT_GT(test::DistinctColours(shot), 100);
  }
  s.runner->Stop();
}

#else

TEST(VisionTab, SaysTheBuildHasNoVisionClient) {
  test::SimWindow s(1);
  s.Tick(2);
  VisionTab* t = PressF7(*s.window);
  ASSERT_NE(t, nullptr);
  EXPECT_NE(t->note().indexOf("This build has no vision client"), -1) << t->note().toStdString();
  EXPECT_FALSE(t->view(1).streaming);
}

#endif

}  // namespace
}  // namespace pbs::gui
