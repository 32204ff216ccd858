// The Plots tab's reliability diagram: a scripted log whose kicks have known outcomes, replayed in
// the window, shows per formula the bins the calibration code makes of it (counts, observed
// fractions, Wilson intervals); a log opened in the panel replaces it; a log without kick records
// says so.
#include <QApplication>
#include <QTableWidget>
#include <QTest>

#include "core/calibration_log.h"
#include "gui_test_util.h"
#include "pbs/core/calibration.h"
#include "pbs/gui/plots_reliability.h"
#include "pbs/gui/plots_tab.h"
#include "pbs/gui/replay.h"
#include "pbs/gui/replay_bar.h"

namespace pbs::gui {
namespace {

TEST(PlotsReliability, TheReplayedLogsKicksPerFormula) {
  const std::string log = test::ScriptedLog();
  ReplaySourceOptions ro;
  ro.log_path = log;
  WindowOptions wo;
  wo.speech = false;
  WindowHost host(std::make_unique<ReplaySource>(ro), wo);
  MainWindow& window = host.window();
  window.resize(1600, 1100);
  test::Show(window);
  QTest::keyClick(&window, Qt::Key_F5);
  auto* plots = dynamic_cast<PlotsTab*>(window.tab("Plots"));
  ASSERT_NE(plots, nullptr);
  ASSERT_EQ(window.tabs()->currentWidget(), plots);
  host.runner().Step();
  window.Pump();
  plots->WaitForContent(10000);
  ReliabilityPanel& panel = plots->reliability();
  EXPECT_EQ(panel.path().toStdString(), log);
  ASSERT_FALSE(panel.loading()) << panel.status().toStdString();
  EXPECT_THAT(
      panel.status().toStdString(),
      ::testing::HasSubstr(": 8 kick records, 6 samples (1 without an outcome, 1 dropped)"));
  ASSERT_EQ(panel.formulas(), (QStringList{"pass_f (pass)", "goal_f (shot)"}));

  // Passes decided at 0.5, 0.6, 0.7 failed and the one at 0.9 was completed: four bins of one.
  EXPECT_EQ(panel.formula(), 0);
  const QList<QPointF> pass = panel.points();
  ASSERT_EQ(pass.size(), 4);
  const double predicted[] = {0.5, 0.6, 0.7, 0.9}, observed[] = {0, 0, 0, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(pass[i].x(), predicted[i], 1e-12) << i;
    EXPECT_DOUBLE_EQ(pass[i].y(), observed[i]) << i;
  }
  EXPECT_EQ(panel.counts(), (QList<int>{1, 1, 1, 1}));
  // The intervals are the calibration code's (Wilson 95 %), not the panel's own.
  LogReader reader(log);
  SampleSet set;
  ExtractSamples(reader, set);
  const Scores scores = RecordedReliabilities(set)[0].scores;
  EXPECT_DOUBLE_EQ(panel.intervals()[3].first, scores.bins[9].ci_lo);
  EXPECT_DOUBLE_EQ(panel.intervals()[3].second, scores.bins[9].ci_hi);
  EXPECT_LT(panel.intervals()[0].second, 1.0);
  EXPECT_GT(panel.intervals()[0].second, 0.5);  // one failure says little
  EXPECT_THAT(panel.title().toStdString(),
              ::testing::HasSubstr("pass_f (pass): 4 samples, 25.0 % succeeded, ECE 0.475"));
  auto* table = panel.findChild<QTableWidget*>("plots-reliability-table");
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), 4);
  EXPECT_EQ(table->item(3, 0)->text(), "[0.9, 1.0)");
  EXPECT_EQ(table->item(3, 1)->text(), "1");
  EXPECT_EQ(table->item(3, 3)->text(), "1.000");

  // The shots: 0.2 saved, 0.3 scored.
  panel.SelectFormula(1);
  const QList<QPointF> shots = panel.points();
  ASSERT_EQ(shots.size(), 2);
  EXPECT_DOUBLE_EQ(shots[0].y(), 0.0);
  EXPECT_DOUBLE_EQ(shots[1].y(), 1.0);
  EXPECT_EQ(table->rowCount(), 2);
  QApplication::processEvents();  // the chart lays its new title out in the event loop
  test::Shot(window, "plots-reliability-scripted");

  // A log chosen in the panel replaces the replayed one while the replay goes on.
  const std::string other =
      test::PassesAndShotsLog("gui-other.pbslog", 10, 0, "pass_probability", "goal_open_angle");
  panel.Open(QString::fromStdString(other));
  plots->WaitForContent(10000);
  ASSERT_EQ(panel.formulas(), (QStringList{"pass_probability (pass)"}));
  EXPECT_EQ(panel.counts(), (QList<int>{5, 5}));  // decided at 0.2 (failed) and 0.8 (completed)
  host.runner().Step();
  window.Pump();
  // Showing the replay again does not take it back: the panel follows a replay that changes log.
  EXPECT_EQ(panel.path().toStdString(), other);
}

TEST(PlotsReliability, ALogWithoutKickRecordsSaysSo) {
  const std::string path = test::FreshPath("pbs_calibration", "gui-nokicks.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision(test::Tick(0.025, true, 0, 2), 0.025);
  }
  ReliabilityPanel panel;
  panel.resize(900, 400);
  test::Show(panel);
  panel.Open(QString::fromStdString(path));
  for (int i = 0; i < 200 && panel.loading(); ++i) {
    QTest::qWait(20);
    panel.Poll();
  }
  ASSERT_FALSE(panel.loading());
  EXPECT_THAT(panel.status().toStdString(), ::testing::HasSubstr("no pass or shot samples in"));
  EXPECT_THAT(panel.status().toStdString(), ::testing::HasSubstr("no kick records"));
  EXPECT_TRUE(panel.formulas().isEmpty());
  EXPECT_TRUE(panel.points().isEmpty());
  EXPECT_EQ(panel.title(), "Reliability: no samples");
  panel.Open("/nonexistent/x.pbslog");
  for (int i = 0; i < 200 && panel.loading(); ++i) {
    QTest::qWait(20);
    panel.Poll();
  }
  EXPECT_THAT(panel.status().toStdString(), ::testing::HasSubstr("/nonexistent/x.pbslog"));
}

}  // namespace
}  // namespace pbs::gui
