// The Plots tab (F5, issue 10; seed 9.2 Figure 71): the history it keeps of every frame (samples,
// bounding, a replay seeking backwards, rates per robot from the link figures), the charts of a
// base station on real UDP whose robot 2 goes missing for a stretch (collected while the tab was
// hidden, drawn when it is opened), the tick time and battery of the embedded match, the time
// window control, the redraw only while visible, and the PNG export.
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QImage>
#include <QTest>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "gui_test_util.h"
#include "pbs/core/link/codec.h"
#include "pbs/gui/plot_history.h"
#include "pbs/gui/plots_tab.h"

namespace pbs::gui {
namespace {

link::RobotLinkStats Stats(int id, double rate_hz,
                           link::LinkState state = link::LinkState::kConnected) {
  link::RobotLinkStats s;
  s.robot_id = id;
  s.state = state;
  s.rate_hz = rate_hz;
  return s;
}

Frame At(double t, std::vector<link::RobotLinkStats> link = {}) {
  Frame f;
  f.time_s = t;
  f.link = std::move(link);
  return f;
}

// ---------------------------------------------------------------------------------------------
// PlotHistory

TEST(PlotsHistory, SampleCopiesLinkFiguresBatteryAndTickStages) {
  Frame f = At(3.5, {Stats(1, 24.5), Stats(2, 0, link::LinkState::kNeverSeen)});
  f.link[0].loss_pct = 2.5;
  f.link[0].lost = 7;
  f.link[0].late = 2;
  f.link[0].drops[static_cast<std::size_t>(link::DropReason::kDuplicate)] = 4;
  f.link[0].drops[static_cast<std::size_t>(link::DropReason::kStale)] = 2;  // not a duplicate
  RobotReport r;
  r.robot_id = 1;
  r.diagnostics.battery_pct = 81;
  f.reports.push_back(r);
  f.decision = Json::parse(
      R"({"timing_us": {"fusion": 10, "play": 250, "trees": 30, "maps": 400, "assignment": 5,
          "total": 700}})");
  PlotHistory h;
  h.Add(f);
  ASSERT_EQ(h.size(), 1u);
  auto one = [&](PlotSeries s, int i) {
    const auto p = h.Points(s, i);
    EXPECT_EQ(p.size(), 1u) << static_cast<int>(s) << " " << i;
    return p.empty() ? -1.0 : p[0].value;
  };
  EXPECT_DOUBLE_EQ(h.Points(PlotSeries::kRateHz, 0)[0].time_s, 3.5);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kRateHz, 0), 24.5);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kLossPct, 0), 2.5);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kLost, 0), 7);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kLate, 0), 2);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kDuplicates, 0), 4);
  EXPECT_DOUBLE_EQ(one(PlotSeries::kBatteryPct, 0), 81);
  const double stages[] = {10, 250, 30, 400, 5, 700};
  for (int k = 0; k < kPlotStages; ++k)
    EXPECT_DOUBLE_EQ(one(PlotSeries::kTickUs, k), stages[k]) << PlotStageKey(PlotStage(k));
  // Robot 2 is configured but never heard: a rate of 0 (Figure 71's missing bar), no loss.
  EXPECT_DOUBLE_EQ(one(PlotSeries::kRateHz, 1), 0);
  EXPECT_TRUE(h.Points(PlotSeries::kLossPct, 1).empty());
  // Robots 3-5 are not configured: nothing at all.
  EXPECT_TRUE(h.Points(PlotSeries::kRateHz, 2).empty());
  EXPECT_TRUE(h.Points(PlotSeries::kDuplicates, 4).empty());
  EXPECT_TRUE(h.Points(PlotSeries::kRateHz, 5).empty());  // no robot 6
}

TEST(PlotsHistory, LostRobotHasNoBatteryAndBadTimingHasNoPoints) {
  Frame f = At(1, {Stats(1, 0, link::LinkState::kLost)});
  RobotReport r;
  r.robot_id = 1;  // the frame keeps a quiet robot's last report
  r.diagnostics.battery_pct = 50;
  f.reports.push_back(r);
  f.decision = Json::parse(R"({"timing_us": {"fusion": "slow", "total": null}})");
  PlotHistory h;
  h.Add(f);
  EXPECT_TRUE(h.Points(PlotSeries::kBatteryPct, 0).empty());
  for (int k = 0; k < kPlotStages; ++k) EXPECT_TRUE(h.Points(PlotSeries::kTickUs, k).empty()) << k;
  EXPECT_TRUE(std::isnan(h.Mean(PlotSeries::kTickUs, 0)));
  EXPECT_TRUE(std::isnan(h.Last(PlotSeries::kBatteryPct, 0)));
  // A replay without link figures: the report's battery counts.
  Frame g = At(2);
  g.reports.push_back(r);
  h.Add(g);
  EXPECT_DOUBLE_EQ(h.Last(PlotSeries::kBatteryPct, 0), 50);
  // The lost sample's rate 0 is still the newest rate: the second frame had no link figures.
  EXPECT_DOUBLE_EQ(h.Last(PlotSeries::kRateHz, 0), 0);
  EXPECT_EQ(h.Points(PlotSeries::kRateHz, 0).size(), 1u);
}

TEST(PlotsHistory, BoundedKeepsTheNewestSamples) {
  PlotHistory h(100);
  for (int i = 0; i < 250; ++i) h.Add(At(i * 0.04, {Stats(1, i)}));
  EXPECT_EQ(h.size(), 100u);
  EXPECT_DOUBLE_EQ(h.first_time_s(), 150 * 0.04);
  EXPECT_DOUBLE_EQ(h.last_time_s(), 249 * 0.04);
  EXPECT_DOUBLE_EQ(h.Points(PlotSeries::kRateHz, 0).front().value, 150);
  // The default holds ten minutes at 25 Hz.
  EXPECT_EQ(PlotHistory().max_samples(), 15000u);
}

TEST(PlotsHistory, SeekingBackDropsTheSamplesAfterIt) {
  PlotHistory h;
  for (int i = 0; i < 10; ++i) h.Add(At(i, {Stats(1, 20 + i)}));
  h.Add(At(4.5, {Stats(1, 99)}));
  ASSERT_EQ(h.size(), 6u);  // 0..4 and 4.5
  EXPECT_DOUBLE_EQ(h.last_time_s(), 4.5);
  EXPECT_DOUBLE_EQ(h.Last(PlotSeries::kRateHz, 0), 99);
  // The same moment again (a view change re-shows a tick) replaces it, not doubles it.
  h.Add(At(4.5, {Stats(1, 98)}));
  EXPECT_EQ(h.size(), 6u);
  EXPECT_DOUBLE_EQ(h.Last(PlotSeries::kRateHz, 0), 98);
  // Another source (a log opened while live): its clock starts a new history.
  Frame replay = At(50, {Stats(1, 7)});
  replay.source = "replay";
  h.Add(replay);
  EXPECT_EQ(h.size(), 1u);
  h.Add(replay);  // the same moment again
  EXPECT_EQ(h.size(), 1u);
  h.Clear();
  EXPECT_TRUE(h.empty());
  for (int i = 0; i < 5; ++i) h.Add(At(i, {Stats(1, 20 + i)}));
  // Back before the first sample: a fresh start.
  h.Add(At(-1, {Stats(1, 5)}));
  EXPECT_EQ(h.size(), 1u);
  h.Add(At(0, {Stats(1, 6)}));
  const auto p = h.Points(PlotSeries::kRateHz, 0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].time_s, -1);
  EXPECT_DOUBLE_EQ(p[1].value, 6);
}

TEST(PlotsHistory, WindowMeanAndThinningKeepAShortDrop) {
  PlotHistory h;
  for (int i = 0; i < 1000; ++i) h.Add(At(i * 0.04, {Stats(1, i == 537 ? 0 : 25)}));
  EXPECT_NEAR(h.Mean(PlotSeries::kRateHz, 0), 25 * 0.999, 1e-9);
  EXPECT_DOUBLE_EQ(h.Mean(PlotSeries::kRateHz, 0, 30.0), 25);  // from t = 30 s on
  EXPECT_EQ(h.Points(PlotSeries::kRateHz, 0, 30.0).size(), 250u);
  const auto thin = h.Points(PlotSeries::kRateHz, 0, -1e300, 100);
  EXPECT_LE(thin.size(), 100u);
  EXPECT_GE(thin.size(), 50u);
  bool dip = false;
  for (std::size_t i = 0; i < thin.size(); ++i) {
    dip = dip || (thin[i].value == 0 && std::abs(thin[i].time_s - 537 * 0.04) < 1e-9);
    if (i > 0) {
      EXPECT_LT(thin[i - 1].time_s, thin[i].time_s);
    }
  }
  EXPECT_TRUE(dip);
}

// ---------------------------------------------------------------------------------------------
// The tab in the window

PlotsTab* Plots(MainWindow& w) {
  auto* t = dynamic_cast<PlotsTab*>(w.tab("Plots"));
  EXPECT_NE(t, nullptr);
  return t;
}

// A screenshot of the window with the charts drawn now (the legends lay out in the event loop).
QImage ShotOfPlots(MainWindow& window, PlotsTab& plots, const std::string& name) {
  QApplication::processEvents();
  plots.Render();
  QApplication::processEvents();
  return test::Shot(window, name);
}

// A base station on UDP with fake robots 1 and 2 on loopback (robots 3-5 never report).
struct UdpPlots : test::UdpStationWindow {
  UdpPlots() : UdpStationWindow(2, 1400, 900) {}
  /// One robots' period; robot 1 reports through the fixture unless the test sends its own.
  void Period(bool robot2_on, double battery2 = 70, bool robot1_on = true) {
    if (robot1_on) robots.Report(1, -3, 0, 90);
    if (robot2_on) robots.Report(2, -1, 2, battery2);
    Tick();
  }
  double now() const { return runner->frame()->time_s; }
};

TEST(PlotsTab, RatesOfARobotMissingForAStretchCollectedWhileHiddenAndDrawn) {
  UdpPlots u;
  PlotsTab* plots = Plots(*u.window);
  ASSERT_NE(plots, nullptr);
  ASSERT_NE(u.window->tabs()->currentWidget(), plots);  // the Game tab shows: Plots is hidden
  const int renders_before = plots->renders();
  for (int i = 0; i < 40; ++i) u.Period(true);
  const double gap_start = u.now();
  for (int i = 0; i < 50; ++i) u.Period(false);  // two seconds without robot 2
  const double gap_end = u.now();
  for (int i = 0; i < 45; ++i) u.Period(true);
  const double end = u.now();
  EXPECT_EQ(plots->renders(), renders_before);  // hidden: collected, never drawn

  const PlotHistory& h = plots->history();
  EXPECT_GE(h.size(), 130u);
  // Robot 2: ~25 Hz before, ~0 once the link's 1 s rate window is past the gap's start, back
  // after the gap.
  double in_gap_max = 0, before_min = 1e9, after_min = 1e9, r1_min = 1e9;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const PlotSample& s = h.at(i);
    const double r2 = s.rate_hz[1], r1 = s.rate_hz[0];
    if (s.time_s > h.first_time_s() + 1.1 && s.time_s < gap_start)
      before_min = std::min(before_min, r2);
    if (s.time_s > gap_start + 1.1 && s.time_s <= gap_end) in_gap_max = std::max(in_gap_max, r2);
    if (s.time_s > gap_end + 1.1) after_min = std::min(after_min, r2);
    if (s.time_s > h.first_time_s() + 1.1) r1_min = std::min(r1_min, r1);
  }
  EXPECT_GE(before_min, 15);
  EXPECT_EQ(in_gap_max, 0);
  EXPECT_GE(after_min, 15);
  EXPECT_GE(r1_min, 15);  // robot 1 never stopped
  EXPECT_LE(h.Last(PlotSeries::kRateHz, 0), 27);
  EXPECT_NEAR(h.Last(PlotSeries::kBatteryPct, 1), 70, 1e-3);
  // The battery of robot 2 is not plotted while it is lost.
  bool battery_in_gap = false;
  for (const PlotPoint& p : h.Points(PlotSeries::kBatteryPct, 1))
    battery_in_gap = battery_in_gap || (p.time_s > gap_start + 1.1 && p.time_s <= gap_end);
  EXPECT_FALSE(battery_in_gap);

  // F5 opens the tab: the chart draws the whole history (60 s window) at once.
  QTest::keyClick(u.window.get(), Qt::Key_F5);
  ASSERT_EQ(u.window->tabs()->currentWidget(), plots);
  EXPECT_GT(plots->renders(), renders_before);
  const QList<QPointF> r2 = plots->DrawnPoints(PlotsTab::kRateChart, 1);
  EXPECT_EQ(static_cast<std::size_t>(r2.size()), h.Points(PlotSeries::kRateHz, 1).size());
  double drawn_gap_max = 0, drawn_after = 0;
  for (const QPointF& p : r2) {
    if (p.x() > gap_start + 1.1 && p.x() <= gap_end) drawn_gap_max = std::max(drawn_gap_max, p.y());
    if (p.x() <= end) drawn_after = p.y();
  }
  EXPECT_EQ(drawn_gap_max, 0);
  EXPECT_GE(drawn_after, 15);
  EXPECT_EQ(plots->DrawnPoints(PlotsTab::kRateChart, 0).size(), r2.size());
  // Robots 3-5 are not in the network config: no link figures, nothing drawn.
  for (int r = 2; r < kPlotRobots; ++r)
    EXPECT_TRUE(plots->DrawnPoints(PlotsTab::kRateChart, r).isEmpty()) << r;
  // The legend gives each robot's mean over the window (Figure 71's bar).
  EXPECT_TRUE(plots->SeriesName(PlotsTab::kRateChart, 0).startsWith("R1  2"))
      << plots->SeriesName(PlotsTab::kRateChart, 0).toStdString();
  EXPECT_EQ(plots->SeriesName(PlotsTab::kRateChart, 4).toStdString(), "R5  - Hz");
  const auto [lo, hi] = plots->TimeRange(PlotsTab::kRateChart);
  EXPECT_NEAR(lo, h.first_time_s(), 1e-6);
  EXPECT_NEAR(hi - lo, 60, 1e-6);

  plots->SetWindow(10);  // the whole run, closer
  EXPECT_EQ(static_cast<std::size_t>(plots->DrawnPoints(PlotsTab::kRateChart, 1).size()),
            h.Points(PlotSeries::kRateHz, 1, plots->TimeRange(PlotsTab::kRateChart).first).size());
  for (const auto& [w, hgt] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    u.window->resize(w, hgt);
    const QImage shot =
        ShotOfPlots(*u.window, *plots,
                    "plots-udp-robot-2-gap-" + std::to_string(w) + "x" + std::to_string(hgt));
    EXPECT_GT(test::DistinctColours(shot), 20);
  }
}

TEST(PlotsTab, LossAndDuplicatesOfARobotOnUdp) {
  UdpPlots u;
  QTest::keyClick(u.window.get(), Qt::Key_F5);
  PlotsTab* plots = Plots(*u.window);
  ASSERT_NE(plots, nullptr);
  // Robot 1's reports by hand: every fifth sequence number never sent (lost), every seventh
  // sent twice (a duplicate).
  const auto codec = link::MakeCodec("native");
  const auto socket = u.robots.udp.Open({0x7F000001, 0});
  const link::Endpoint station{0x7F000001, u.robots.config.robots[0].report_port};
  std::vector<std::uint8_t> bytes;
  int sent_lost = 0, sent_twice = 0;
  for (std::uint32_t seq = 1; seq <= 70; ++seq) {
    if (seq % 5 == 0) {
      ++sent_lost;
    } else {
      RobotReport r;
      r.robot_id = 1;
      r.sequence = seq;
      r.pose = {-3, 0, 0};
      r.diagnostics.battery_pct = 88;
      r.diagnostics.commit = "3f95dad";  // the fixture's robots' version
      codec->EncodeReport(r, bytes);
      ASSERT_TRUE(socket->SendTo(bytes, station));
      if (seq % 7 == 0) {
        ASSERT_TRUE(socket->SendTo(bytes, station));
        ++sent_twice;
      }
    }
    u.Period(true, 70, /*robot1_on=*/false);
  }
  const Frame& f = *u.runner->frame();
  ASSERT_FALSE(f.link.empty());
  const link::RobotLinkStats& s1 = f.link[0];
  ASSERT_EQ(s1.robot_id, 1);
  EXPECT_EQ(s1.lost, static_cast<std::uint64_t>(sent_lost - 1));  // 70 itself is not yet known lost
  EXPECT_EQ(s1.drop(link::DropReason::kDuplicate), static_cast<std::uint64_t>(sent_twice));
  plots->Render();
  const QList<QPointF> loss = plots->DrawnPoints(PlotsTab::kLossChart, 0);
  const QList<QPointF> dup = plots->DrawnPoints(PlotsTab::kLossChart, kPlotRobots + 0);
  ASSERT_FALSE(loss.isEmpty());
  ASSERT_FALSE(dup.isEmpty());
  EXPECT_NEAR(loss.back().y(), s1.loss_pct, 1e-4);
  EXPECT_GT(loss.back().y(), 10);
  EXPECT_EQ(dup.back().y(), static_cast<double>(s1.drop(link::DropReason::kDuplicate)));
  EXPECT_EQ(dup.front().y(), 0);  // the count grows over the run
  EXPECT_GE(plots->YTop(PlotsTab::kLossChart), loss.back().y());
  EXPECT_EQ(plots->SeriesName(PlotsTab::kLossChart, 0).toStdString(),
            QString("R1  %1%  dup %2  late 0")
                .arg(s1.loss_pct, 0, 'f', 1)
                .arg(s1.drop(link::DropReason::kDuplicate))
                .toStdString());
  // Robot 2 (the fixture's own reports) loses nothing.
  EXPECT_EQ(plots->DrawnPoints(PlotsTab::kLossChart, 1).back().y(), 0);
  ShotOfPlots(*u.window, *plots, "plots-udp-loss-duplicates");
}

TEST(PlotsTab, TickTimePerStageAndBatteryOfTheEmbeddedMatch) {
  test::SimWindow s(3);
  QTest::keyClick(s.window.get(), Qt::Key_F5);
  PlotsTab* plots = Plots(*s.window);
  ASSERT_NE(plots, nullptr);
  for (int i = 0; i < 500; ++i) s.Tick(1);  // 20 s of match, every frame shown
  plots->Render();
  const Frame& f = *s.runner->frame();
  const QList<QPointF> total =
      plots->DrawnPoints(PlotsTab::kTickChart, static_cast<int>(PlotStage::kTotal));
  ASSERT_FALSE(total.isEmpty());
  EXPECT_DOUBLE_EQ(total.back().x(), f.time_s);
  EXPECT_NEAR(total.back().y(), f.decision["timing_us"]["total"].get<double>(), 1e-3);
  for (int k = 0; k < kPlotStages; ++k)
    EXPECT_EQ(plots->DrawnPoints(PlotsTab::kTickChart, k).size(), total.size()) << k;
  EXPECT_TRUE(plots->SeriesName(PlotsTab::kTickChart, 1).startsWith("play  "))
      << plots->SeriesName(PlotsTab::kTickChart, 1).toStdString();
  ASSERT_FALSE(f.reports.empty());
  for (const RobotReport& r : f.reports) {
    const QList<QPointF> b = plots->DrawnPoints(PlotsTab::kBatteryChart, r.robot_id - 1);
    ASSERT_FALSE(b.isEmpty()) << r.robot_id;
    EXPECT_NEAR(b.back().y(), r.diagnostics.battery_pct, 1e-3) << r.robot_id;
  }
  EXPECT_FALSE(plots->DrawnPoints(PlotsTab::kRateChart, 0).isEmpty());
  EXPECT_FALSE(plots->DrawnPoints(PlotsTab::kLossChart, 0).isEmpty());
  EXPECT_FALSE(plots->DrawnPoints(PlotsTab::kLossChart, 5).isEmpty());  // R1 duplicates
  for (const auto& [w, hgt] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    s.window->resize(w, hgt);
    ShotOfPlots(*s.window, *plots, "plots-sim-" + std::to_string(w) + "x" + std::to_string(hgt));
  }
}

TEST(PlotsTab, TimeWindowControlSetsTheAxisAndThePointsDrawn) {
  test::SimWindow s(2, "static");
  QTest::keyClick(s.window.get(), Qt::Key_F5);
  PlotsTab* plots = Plots(*s.window);
  ASSERT_NE(plots, nullptr);
  s.Tick(400);                              // 16 s of match, Pumped once at the end
  for (int i = 0; i < 40; ++i) s.Tick(10);  // 16 s more, 40 frames shown
  auto* box = plots->findChild<QComboBox*>("plots-window");
  ASSERT_NE(box, nullptr);
  box->setCurrentIndex(box->findData(10));
  EXPECT_DOUBLE_EQ(plots->window_s(), 10);
  const auto [lo, hi] = plots->TimeRange(PlotsTab::kRateChart);
  const double last = plots->history().last_time_s();
  EXPECT_NEAR(hi, last, 1e-6);
  EXPECT_NEAR(lo, last - 10, 1e-6);
  const QList<QPointF> p = plots->DrawnPoints(PlotsTab::kRateChart, 0);
  ASSERT_FALSE(p.isEmpty());
  EXPECT_GE(p.front().x(), lo);
  EXPECT_LT(p.size(), 40);  // only the last ten seconds of the 41 frames
  plots->SetWindow(60);
  EXPECT_EQ(plots->DrawnPoints(PlotsTab::kRateChart, 0).size(),
            static_cast<qsizetype>(plots->history().size()));
}

TEST(PlotsTab, RedrawsAFewTimesASecondOnlyWhileVisible) {
  test::SimWindow s(4, "static");
  PlotsTab* plots = Plots(*s.window);
  ASSERT_NE(plots, nullptr);
  const int hidden = plots->renders();
  for (int i = 0; i < 20; ++i) s.Tick(1);
  EXPECT_EQ(plots->renders(), hidden);
  EXPECT_EQ(plots->history().size(), 20u);
  QTest::keyClick(s.window.get(), Qt::Key_F5);
  const int shown = plots->renders();
  EXPECT_EQ(shown, hidden + 1);  // opening the tab draws at once
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < 10; ++i) s.Tick(1);
  // Ten frames shown, at most one redraw per quarter of a second.
  EXPECT_LE(plots->renders(), shown + 1 + static_cast<int>(clock.elapsed() / 250));
  EXPECT_EQ(plots->history().size(), 30u);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  s.Tick(1);
  EXPECT_GT(plots->renders(), shown);
  EXPECT_EQ(plots->DrawnPoints(PlotsTab::kRateChart, 0).size(), 31);
}

// A source that plays a script of moments, as a replay does: the test sets the next frame's time
// (a seek) and its tick time.
class ScriptedSource : public Source {
 public:
  bool Step() override {
    time_s_ = next_time_s;
    next_time_s += 0.04;
    return true;
  }
  void Fill(Frame& f, const ViewRequest&) override {
    f.source = "replay";
    f.time_s = time_s_;
    f.decision = Json{{"timing_us",
                       {{"fusion", 20},
                        {"play", 30},
                        {"trees", 10},
                        {"maps", 100},
                        {"assignment", 5},
                        {"total", tick_us}}}};
    f.tick_us = tick_us;
    link::RobotLinkStats l;
    l.robot_id = 1;
    l.state = link::LinkState::kConnected;
    l.rate_hz = 25;
    f.link = {l};
  }
  Strategy* strategy() override { return nullptr; }
  std::string SendRefbox(sdk::RefboxCommand, int) override { return "no RefBox in a script"; }
  std::string SetManualCommand(int, int, std::optional<sdk::SkillCommand>) override {
    return "no robots in a script";
  }
  double next_time_s = 100;
  double tick_us = 200;

 private:
  double time_s_ = 0;
};

TEST(PlotsTab, ReplaySeekingBackRedrawsFromThereAndASlowTickIsNamedOffScale) {
  auto owned = std::make_unique<ScriptedSource>();
  ScriptedSource& script = *owned;
  Runner runner(std::move(owned));
  WindowOptions wo;
  wo.speech = false;
  MainWindow window(runner, wo);
  window.resize(1280, 720);
  test::Show(window);
  QTest::keyClick(&window, Qt::Key_F5);
  PlotsTab* plots = Plots(window);
  ASSERT_NE(plots, nullptr);
  auto tick = [&](int n) {
    for (int i = 0; i < n; ++i) {
      runner.Step();
      window.Pump();
    }
  };
  tick(100);               // 100 .. 103.96 s
  script.tick_us = 50000;  // one slow tick
  tick(1);
  script.tick_us = 200;
  tick(99);
  plots->Render();
  EXPECT_EQ(plots->history().size(), 200u);
  EXPECT_LT(plots->YTop(PlotsTab::kTickChart), 50000);
  EXPECT_EQ(plots->Title(PlotsTab::kTickChart).toStdString(),
            "Strategy tick time per stage (off scale: 50000 us at 104.0 s)");
  // Seek back to 102 s: the samples after it go, the charts end there.
  script.next_time_s = 102;
  tick(1);
  plots->Render();
  EXPECT_EQ(plots->history().size(), 51u);
  EXPECT_NEAR(plots->history().last_time_s(), 102, 1e-9);
  const QList<QPointF> rate = plots->DrawnPoints(PlotsTab::kRateChart, 0);
  ASSERT_EQ(rate.size(), 51);
  EXPECT_NEAR(rate.back().x(), 102, 1e-9);
  EXPECT_EQ(plots->Title(PlotsTab::kTickChart).toStdString(), "Strategy tick time per stage");
  EXPECT_EQ(plots->DrawnPoints(PlotsTab::kTickChart, static_cast<int>(PlotStage::kMaps)).back().y(),
            100);
}

TEST(PlotsTab, ExportWritesThePngOfTheChartAndSaysWhyNot) {
  test::SimWindow s(5);
  s.window->resize(1280, 720);
  QTest::keyClick(s.window.get(), Qt::Key_F5);
  PlotsTab* plots = Plots(*s.window);
  ASSERT_NE(plots, nullptr);
  s.Tick(50);
  QApplication::processEvents();
  for (int c = 0; c < PlotsTab::kChartCount; ++c) {
    const auto chart = static_cast<PlotsTab::Chart>(c);
    const std::string path = test::FreshPath("gui", "chart-" + std::to_string(c) + ".png");
    EXPECT_EQ(plots->ExportPng(chart, QString::fromStdString(path)).toStdString(), "");
    ASSERT_TRUE(std::filesystem::exists(path));
    EXPECT_GT(std::filesystem::file_size(path), 1000u);
    QImage back(QString::fromStdString(path));
    ASSERT_FALSE(back.isNull());
    EXPECT_EQ(back.size(), plots->ChartSize(chart) * plots->devicePixelRatio());
    EXPECT_GT(back.width(), 300);
    EXPECT_GT(test::DistinctColours(back), 10);
  }
  const std::string nowhere =
      (std::filesystem::path(::testing::TempDir()) / "no-such-folder" / "x" / "chart.png").string();
  EXPECT_EQ(plots->ExportPng(PlotsTab::kRateChart, QString::fromStdString(nowhere)).toStdString(),
            "cannot write " + nowhere);
}

}  // namespace
}  // namespace pbs::gui
