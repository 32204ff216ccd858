// The Plots tab in a replay (issue 10): a station log on real UDP in which robot 2 goes quiet
// for two seconds, played back in the window, shows robot 2's packet rate falling to zero over
// the gap and coming back, at the log's own times, while robot 1 stays at the robots' rate.
#include <QApplication>
#include <chrono>
#include <filesystem>
#include <thread>

#include "gui_test_util.h"
#include "pbs/gui/plot_history.h"
#include "pbs/gui/plots_tab.h"
#include "pbs/gui/replay.h"
#include "pbs/gui/replay_bar.h"

namespace pbs::gui {
namespace {

// Records a station run: robots 1 and 2 report, robot 2 stops for 50 periods in the middle.
// Returns the log and the log times at which the gap started and ended.
struct GapLog {
  std::string path;
  double gap_start_s = 0, gap_end_s = 0;
};

GapLog RecordGap() {
  test::UdpRobots robots(2);
  const std::string dir = test::FreshDir("gui", "gap-log").string();
  StationSourceOptions o;
  o.config_path = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
  o.network_path = robots.path;
  o.record = true;
  o.log_folder = dir;
  Runner runner(MakeStationSource(o));
  GapLog g;
  auto period = [&](bool robot2_on) {
    robots.Report(1, -3, 0, 90);
    if (robot2_on) robots.Report(2, -1, 2, 70);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    runner.Step();
  };
  for (int i = 0; i < 40; ++i) period(true);
  g.gap_start_s = runner.frame()->time_s;
  for (int i = 0; i < 50; ++i) period(false);
  g.gap_end_s = runner.frame()->time_s;
  for (int i = 0; i < 45; ++i) period(true);
  g.path = runner.frame()->log_path;
  runner.source().CloseLog();
  return g;
}

TEST(PlotsReplay, PacketRatesOfALogWithARobotMissingForAStretch) {
  const GapLog log = RecordGap();
  ASSERT_FALSE(log.path.empty());
  ReplaySourceOptions ro;
  ro.log_path = log.path;
  auto source = std::make_unique<ReplaySource>(ro);
  const std::int64_t ticks = source->tick_count();
  ASSERT_GE(ticks, 130);
  WindowOptions wo;
  wo.speech = false;
  WindowHost host(std::move(source), wo);
  MainWindow& window = host.window();
  window.resize(1600, 1000);
  test::Show(window);
  // Played through, every frame shown (the Game tab is visible: Plots collects while hidden).
  for (std::int64_t i = 0; i < ticks; ++i) {
    host.runner().Step();
    window.Pump();
  }
  auto* plots = dynamic_cast<PlotsTab*>(window.tab("Plots"));
  ASSERT_NE(plots, nullptr);
  const PlotHistory& h = plots->history();
  ASSERT_GE(h.size(), 130u);
  double before_min = 1e9, gap_max = 0, after_min = 1e9, robot1_min = 1e9;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const PlotSample& s = h.at(i);
    if (s.time_s > h.first_time_s() + 1.1 && s.time_s < log.gap_start_s)
      before_min = std::min<double>(before_min, s.rate_hz[1]);
    if (s.time_s > log.gap_start_s + 1.1 && s.time_s <= log.gap_end_s)
      gap_max = std::max<double>(gap_max, s.rate_hz[1]);
    if (s.time_s > log.gap_end_s + 1.1) after_min = std::min<double>(after_min, s.rate_hz[1]);
    if (s.time_s > h.first_time_s() + 1.1) robot1_min = std::min<double>(robot1_min, s.rate_hz[0]);
  }
  EXPECT_GE(before_min, 15);
  EXPECT_EQ(gap_max, 0);
  EXPECT_GE(after_min, 15);
  EXPECT_GE(robot1_min, 15);
  // The tab draws it: robot 2's drawn series has the zeros of the gap.
  QTest::keyClick(&window, Qt::Key_F5);
  ASSERT_EQ(window.tabs()->currentWidget(), plots);
  double drawn_gap_max = -1;
  for (const QPointF& p : plots->DrawnPoints(PlotsTab::kRateChart, 1))
    if (p.x() > log.gap_start_s + 1.1 && p.x() <= log.gap_end_s)
      drawn_gap_max = std::max(drawn_gap_max, p.y());
  EXPECT_EQ(drawn_gap_max, 0);
  plots->Render();
  QApplication::processEvents();
  test::Shot(window, "replay-plots-robot-2-gap");
}

}  // namespace
}  // namespace pbs::gui
