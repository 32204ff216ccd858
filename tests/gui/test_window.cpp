// The window as a whole: every tab renders a seeded match, F-keys and digits do what Table 8
// says, the RefBox buttons reach the strategy through the protocol (the embedded match, and a
// station's emulator over TCP), the robot boxes turn pink when a robot on real UDP goes quiet
// (and say so), a plugin that fails in the tick is named in the status bar while the match goes
// on, and F6 closes the window with the log saved.
#include <QAction>
#include <QApplication>
#include <QPushButton>
#include <QTest>
#include <QTextToSpeech>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/faulty_config.h"
#include "gui_test_util.h"
#include "pbs/core/recorder.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {
namespace {

using test::SimWindow;

std::string Phase(const Frame& f) {
  return DecisionView(f.decision).phase();
}

QPushButton* Button(MainWindow& w, const QString& name) {
  auto* b = w.findChild<QPushButton*>(name);
  EXPECT_NE(b, nullptr) << name.toStdString();
  return b;
}

TEST(GuiWindow, EveryTabRendersASeededMatch) {
  SimWindow s(7);
  s.Tick(250);  // ten seconds in: kicked off, robots spread
  ASSERT_TRUE(s.runner->frame()->decision.is_object());
  QTabWidget* tabs = s.window->tabs();
  ASSERT_GE(tabs->count(), 4);
  for (int i = 0; i < tabs->count(); ++i) {
    tabs->setCurrentIndex(i);
    s.Refresh();
    QApplication::processEvents();
    const QImage shot = test::Shot(*s.window, "tab-" + std::to_string(i));
    EXPECT_GT(test::DistinctColours(shot), 20) << tabs->tabText(i).toStdString();
  }
}

TEST(GuiWindow, FunctionKeysSwitchTabsAndDigitsSelectRobots) {
  SimWindow s;
  s.Tick(5);
  QTabWidget* tabs = s.window->tabs();
  for (int i = 0; i < tabs->count() && i < 5; ++i) {
    QTest::keyClick(s.window.get(), static_cast<Qt::Key>(Qt::Key_F1 + i));
    EXPECT_EQ(tabs->currentIndex(), i);
  }
  QTest::keyClick(s.window.get(), Qt::Key_F1);
  EXPECT_EQ(tabs->currentIndex(), 0);
  QTest::keyClick(s.window.get(), Qt::Key_4);
  EXPECT_EQ(s.window->controller().selected_robot(), 4);
  s.Tick(1);
  EXPECT_TRUE(s.window->boxes()->box(4)->selected());
  EXPECT_FALSE(s.window->boxes()->box(1)->selected());
  // The mouse does the same: a click on a box selects its robot.
  QTest::mouseClick(s.window->boxes()->box(2), Qt::LeftButton);
  EXPECT_EQ(s.window->controller().selected_robot(), 2);
}

TEST(GuiWindow, RefboxButtonsStopAndRestartTheEmbeddedMatch) {
  SimWindow s(3);
  s.Tick(150);
  ASSERT_EQ(Phase(*s.runner->frame()), "playing");
  QTest::mouseClick(Button(*s.window, "refbox-STOP-both"), Qt::LeftButton);
  s.Tick(2);
  EXPECT_EQ(Phase(*s.runner->frame()), "stopped");
  EXPECT_EQ(s.runner->frame()->refbox_last_command, "STOP");
  s.Tick(100);  // the automatic referee does not restart a game a person stopped
  EXPECT_EQ(Phase(*s.runner->frame()), "stopped");
  QTest::mouseClick(Button(*s.window, "refbox-CORNER-theirs"), Qt::LeftButton);
  s.Tick(2);
  EXPECT_EQ(DecisionView(s.runner->frame()->decision).refbox_team(), "theirs");
  QTest::mouseClick(Button(*s.window, "refbox-GOAL-ours"), Qt::LeftButton);
  s.Tick(2);
  EXPECT_EQ(s.runner->frame()->score[0], 1);
  QTest::mouseClick(Button(*s.window, "refbox-START-both"), Qt::LeftButton);
  s.Tick(2);
  EXPECT_EQ(Phase(*s.runner->frame()), "playing");
}

// A base station on UDP with fake robots 1 and 2 on loopback; robots 3-5 are configured but
// never report.
struct UdpWindow : test::UdpStationWindow {
  UdpWindow() : UdpStationWindow(2, 1400, 900) {}
  // One robots' period: the robots that are on report, the station ticks, the window shows.
  void Period(bool robot2_on = true) {
    robots.Report(1, -3, 0);
    if (robot2_on) robots.Report(2, -1, 2);
    Tick();
  }
};

std::string Describe(const RobotBox& b) {
  std::string out;
  for (const BoxItem& i : b.items) out += i.key + "=" + i.text + "(" + ToString(i.level) + ") ";
  return out;
}

bool HasAlert(const MainWindow& w, const std::string& sentence) {
  for (const Alert& a : w.alerts())
    if (a.sentence == sentence) return true;
  return false;
}

TEST(GuiWindow, BoxOfARobotThatStopsReportingTurnsPinkAndIsSaid) {
  UdpWindow u;
  for (int i = 0; i < 35; ++i) u.Period();  // over a second: the rate window is full
  RobotBoxes& boxes = *u.window->boxes();
  EXPECT_EQ(boxes.box(1)->box().level, Level::kNormal) << Describe(boxes.box(1)->box());
  EXPECT_EQ(boxes.box(2)->box().level, Level::kNormal) << Describe(boxes.box(2)->box());
  EXPECT_EQ(boxes.box(1)->background(), QColor(255, 255, 255));
  for (int id = 3; id <= 5; ++id)
    EXPECT_EQ(boxes.box(id)->background(), LevelColor(Level::kDisconnected)) << id;
  EXPECT_TRUE(HasAlert(*u.window, "Robot number one connected"));
  EXPECT_TRUE(HasAlert(*u.window, "Robot number two connected"));
  // Robot 2 goes quiet for longer than the link's timeout (1 s).
  for (int i = 0; i < 40; ++i) u.Period(/*robot2_on=*/false);
  EXPECT_EQ(boxes.box(2)->box().level, Level::kDisconnected);
  EXPECT_EQ(boxes.box(2)->background(), QColor(255, 150, 200));
  EXPECT_EQ(boxes.box(1)->box().level, Level::kNormal);
  EXPECT_TRUE(HasAlert(*u.window, "Robot number two disconnected"));
  test::Shot(*u.window, "udp-robot-2-lost");
  EXPECT_NE(u.window->status_line()->text().indexOf("network 1/2 robots"), -1)
      << u.window->status_line()->text().toStdString();
}

TEST(GuiWindow, StatusBarNamesAFailingPluginWhileTheMatchGoesOn) {
  // Our strategy (and the opponent's, the same config) on the deliberately faulty test plugins.
  const std::string config =
      test::WriteFaultyConfig(test::FreshDir("gui-faults", "config"), {.formula = 1, .map = 2});
  SimWindow w(test::SimOptions(1, config));
  w.Tick(10);
  const QString before = w.window->status_line()->text();
  EXPECT_NE(before.indexOf("plugin faults "), -1) << before.toStdString();
  auto* label = w.window->status_line()->findChild<QLabel*>("status-plugin-faults");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->isVisible());
  EXPECT_THAT(label->text().toStdString(),
              ::testing::MatchesRegex("plugin faults [0-9]+: plugin 'faulty_(formula|map)' "
                                      "(Probability|Placements): threw .*"));
  const double t = w.frame().game_time_s;
  w.Tick(25);
  EXPECT_GT(w.frame().game_time_s, t + 0.9);  // still playing
  EXPECT_GT(w.frame().plugin_faults, 0u);
  EXPECT_TRUE(w.frame().decision.contains("faults"));
}

TEST(GuiWindow, RefboxButtonGoesOverTcpThroughTheEmulatorToTheStation) {
  UdpWindow u;
  auto connected = [&] {
    const auto f = u.runner->frame();
    return f && f->refbox_state == "connected";
  };
  for (int i = 0; i < 100 && !connected(); ++i) u.Period();
  ASSERT_EQ(u.runner->frame()->refbox_state, "connected");
  QTest::mouseClick(Button(*u.window, "refbox-KICKOFF-ours"), Qt::LeftButton);
  std::string command, team;
  for (int i = 0; i < 50 && command != "KICKOFF"; ++i) {
    u.Period();
    const DecisionView v(u.runner->frame()->decision);
    command = v.refbox_command();
    team = v.refbox_team();
  }
  EXPECT_EQ(command, "KICKOFF");
  EXPECT_EQ(team, "ours");
  EXPECT_NE(u.window->status_line()->text().indexOf("RefBox connected KICKOFF"), -1)
      << u.window->status_line()->text().toStdString();
}

TEST(GuiWindow, ResetCommunicationFromTheMenuOrF12ForgetsTheLinkCounters) {
  SimWindow s;
  s.Tick(50);
  ASSERT_GT(s.runner->frame()->link[0].accepted, 40u);
  auto* reset = s.window->findChild<QAction*>("reset-communication");
  ASSERT_NE(reset, nullptr);
  EXPECT_EQ(reset->shortcut(), QKeySequence(Qt::Key_F12));
  reset->trigger();  // what the menu item does
  s.Tick(1);
  EXPECT_LE(s.runner->frame()->link[0].accepted, 1u);
  s.Tick(20);
  QTest::keyClick(s.window.get(), Qt::Key_F12);
  s.Tick(1);
  EXPECT_LE(s.runner->frame()->link[0].accepted, 1u);
  EXPECT_NE(s.window->status_line()->text().indexOf("communication reset"), -1);
}

TEST(GuiWindow, AlertsAreSpokenUnlessMuted) {
  EXPECT_TRUE(QTextToSpeech::availableEngines().contains("flite"))
      << "qt6-speech-flite-plugin gives Qt TextToSpeech its engine";
  SimSourceOptions o;
  o.config_path = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
  Runner runner(MakeSimSource(o));
  WindowOptions wo;
  wo.speech = true;
  MainWindow window(runner, wo);
  EXPECT_FALSE(window.speech_engine().isEmpty());
  // The robots' alerts only: a first tick slowed by a loaded machine may add the base
  // station's own "slow" alert, which this test is not about.
  auto robots_alerts = [](const MainWindow& w) {
    std::vector<std::string> out;
    for (const Alert& a : w.alerts())
      if (a.robot_id != 0) out.push_back(a.sentence);
    return out;
  };
  auto robots_spoken = [](const MainWindow& w) {
    std::vector<std::string> out;
    for (const std::string& s : w.spoken())
      if (s.rfind("Robot number ", 0) == 0) out.push_back(s);
    return out;
  };
  window.SetMuted(true);
  runner.Step();
  window.Pump();  // the five robots connect: shown, not said
  EXPECT_EQ(robots_alerts(window).size(), 5u);
  EXPECT_TRUE(window.spoken().empty());
  // Not muted, the same moments are said.
  MainWindow loud(runner, wo);
  runner.Step();
  loud.Pump();
  const std::vector<std::string> said = robots_spoken(loud);
  ASSERT_EQ(said.size(), 5u);
  EXPECT_EQ(said.front(), "Robot number one connected");
  EXPECT_EQ(said.back(), "Robot number five connected");
}

TEST(GuiWindow, F6ClosesTheWindowAndSavesTheLog) {
  const std::string dir = test::FreshDir("gui", "logs").string();
  SimSourceOptions o;
  o.config_path = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
  o.record = true;
  o.log_folder = dir;
  Runner runner(MakeSimSource(o));
  WindowOptions wo;
  wo.speech = false;
  MainWindow window(runner, wo);
  test::Show(window);
  for (int i = 0; i < 30; ++i) runner.Step();
  window.Pump();
  const std::string log = runner.frame()->log_path;
  ASSERT_FALSE(log.empty());
  QTest::keyClick(&window, Qt::Key_F6);
  EXPECT_FALSE(window.isVisible());
  LogReader reader(log);
  int decisions = 0;
  for (LogRecord r; reader.Next(&r);) decisions += r.type == LogRecordType::kDecision;
  EXPECT_EQ(decisions, 30);
  EXPECT_TRUE(reader.tail_problem().empty());
}

}  // namespace
}  // namespace pbs::gui
