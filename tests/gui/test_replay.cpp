// Replay with re-run (issue 10): a seeded embedded match's log opened in a ReplaySource and a
// window with the replay bar. Seeking shows each tick's recorded decision in every tab, the
// strategy re-run with the log's config decides as recorded, a changed weight moves a target,
// next-event jumps land on the RefBox commands, the runner steps one tick while paused and ticks
// again after a seek back from the end, and bad logs say what is wrong with them.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "gui_test_util.h"
#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/recorder.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/replay.h"
#include "pbs/core/station.h"
#include "pbs/core/station_rerun.h"
#include "pbs/core/tree_edit.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/replay.h"
#include "pbs/gui/replay_bar.h"
#include "pbs/gui/tabs.h"
#include "pbs/gui/widgets.h"
#include "pbs/sim/match.h"

namespace pbs::gui {
namespace {

std::string Config() {
  return std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
}

/// Records a seeded embedded match (the GUI's own source) of `duration_s` simulated seconds.
std::string RecordLog(std::uint32_t seed = 3, double duration_s = 30) {
  SimSourceOptions o;
  o.seed = seed;
  o.duration_s = duration_s;
  o.config_path = Config();
  o.record = true;
  const std::filesystem::path dir = test::FreshDir("replay", "logs");
  o.log_folder = dir.string();
  auto source = MakeSimSource(o);
  while (source->Step()) {
  }
  return source->CloseLog();
}

/// The log as the core reads it: every tick's inputs and recorded decision.
std::vector<RecordedTick> Ticks(const std::string& path) {
  LogReader reader(path);
  std::vector<RecordedTick> out;
  ForEachTickInput(reader, {}, [&](const RecordedTick& t) { out.push_back(t); });
  return out;
}

ReplaySourceOptions Options(const std::string& path) {
  ReplaySourceOptions o;
  o.log_path = path;
  return o;
}

/// A replay in a window with its bar; the test steps the runner (no worker).
struct ReplayWindow {
  explicit ReplayWindow(const std::string& path) {
    auto s = std::make_unique<ReplaySource>(Options(path));
    source = s.get();
    WindowOptions wo;
    wo.speech = false;
    host = std::make_unique<WindowHost>(std::move(s), wo);
    host->window().resize(1600, 1000);
    test::Show(host->window());
    bar = static_cast<ReplayBar*>(host->window().replay_bar());
  }
  void Refresh() {
    host->runner().Refresh();
    host->window().Pump();
    QApplication::processEvents();
  }
  const Frame& frame() { return *host->runner().frame(); }
  ReplaySource* source = nullptr;
  std::unique_ptr<WindowHost> host;
  ReplayBar* bar = nullptr;
};

std::string Recorded(const std::vector<RecordedTick>& ticks, std::int64_t i) {
  return ticks[static_cast<std::size_t>(i)].recorded_decision;
}

TEST(ReplaySource, IndexesTheLogsTicksAndItsEvents) {
  const std::string log = RecordLog();
  const auto ticks = Ticks(log);
  ReplaySource r(Options(log));
  ASSERT_EQ(r.tick_count(), static_cast<std::int64_t>(ticks.size()));
  EXPECT_GT(r.tick_count(), 700);  // 30 s at 25 Hz
  EXPECT_EQ(r.position(), -1);
  EXPECT_NEAR(r.period_s(), 0.04, 1e-6);
  EXPECT_DOUBLE_EQ(r.TimeOf(100), ticks[100].time_s);
  EXPECT_EQ(r.TickAt(ticks[100].time_s + 0.001), 100);
  // The RefBox events are the ticks whose inputs hold a RefBox command (kickoff, start, ...).
  std::set<std::int64_t> refbox_ticks;
  refbox::Parser parser;
  for (const RecordedTick& t : ticks)
    for (const LogRecord& m : t.refbox)
      if (auto e = parser.Parse(m.payload); e && e->command != sdk::RefboxCommand::kIsAlive)
        refbox_ticks.insert(static_cast<std::int64_t>(t.index));
  ASSERT_GE(refbox_ticks.size(), 2u);
  std::set<std::int64_t> events;
  for (const ReplayEvent& e : r.events())
    if (e.kind == ReplayEvent::Kind::kRefbox) {
      events.insert(e.tick);
      EXPECT_EQ(e.text.rfind("RefBox ", 0), 0u) << e.text;
      EXPECT_DOUBLE_EQ(e.time_s, ticks[static_cast<std::size_t>(e.tick)].time_s);
    }
  EXPECT_EQ(events, refbox_ticks);
  EXPECT_EQ(r.NextEvent(-1), *refbox_ticks.begin());
  EXPECT_EQ(r.PreviousEvent(*refbox_ticks.begin()), -1);
  EXPECT_EQ(r.NextEvent(r.tick_count()), -1);
  // A match log names the network config its packets went through.
  EXPECT_NE(r.header().network_config_text.find("\"codec\": \"native\""), std::string::npos);
}

TEST(ReplaySource, TheRerunWithTheLogsConfigDecidesAsRecorded) {
  const std::string log = RecordLog();
  const auto ticks = Ticks(log);
  ReplaySource r(Options(log));
  r.SetRerun(true);
  std::int64_t n = 0;
  while (r.Step()) {
    const DecisionDiff d = DiffDecisions(r.recorded_decision(), r.fresh_decision());
    EXPECT_TRUE(d.empty()) << "tick " << r.position() << ": " << DiffToJson(d).dump();
    if (!d.empty()) break;
    ++n;
  }
  EXPECT_EQ(n, r.tick_count());
  // The same holds for the core's own comparison (`pbs replay --config` on a match log).
  LogReader reader(log);
  PluginHost host;
  const StrategyConfig config = LoadStrategyConfig(Config());
  PreparePluginHost(host, config);
  Strategy strategy(config, host);
  StationRerun rerun(reader.header(), strategy);
  const RerunSummary s =
      RerunTicks(reader, {}, [&](const RecordedTick& in) { return rerun.Tick(in); });
  EXPECT_EQ(s.different, 0u);
  EXPECT_EQ(s.same, ticks.size());
}

TEST(ReplayWindow, ASeekShowsThatTicksRecordedMomentInEveryTab) {
  const std::string log = RecordLog();
  const auto ticks = Ticks(log);
  ReplayWindow w(log);
  ASSERT_NE(w.bar, nullptr);
  for (std::int64_t at : {400, 650, 120}) {  // forward, forward, back (re-runs from the start)
    w.bar->SeekTo(at);
    w.Refresh();
    const std::shared_ptr<const Frame> shown = w.host->runner().frame();
    const Frame& f = *shown;
    ASSERT_TRUE(f.replay);
    EXPECT_EQ(f.replay->tick, at);
    EXPECT_EQ(f.decision, Json::parse(Recorded(ticks, at))) << at;
    EXPECT_EQ(f.source, "replay");
    EXPECT_DOUBLE_EQ(f.time_s, ticks[static_cast<std::size_t>(at)].time_s);
    // The link figures and reports come from the recorded packets, decoded again.
    ASSERT_FALSE(f.reports.empty());
    ASSERT_FALSE(f.link.empty());
    for (const auto& s : f.link) EXPECT_EQ(s.state, link::LinkState::kConnected) << s.robot_id;
    // Game tab: the score and the RefBox command of the record.
    const Json& rb = f.decision["world"]["refbox"];
    w.host->window().tabs()->setCurrentIndex(0);
    w.Refresh();
    auto* score = w.host->window().findChild<QLabel*>("score");
    ASSERT_NE(score, nullptr);
    EXPECT_EQ(score->text().toStdString(), std::to_string(rb["score_ours"].get<int>()) + " : " +
                                               std::to_string(rb["score_theirs"].get<int>()));
    bool refbox_shown = false;
    for (QLabel* l : w.host->window().tabs()->widget(0)->findChildren<QLabel*>())
      refbox_shown |= l->text().contains(
          QString("RefBox %1")
              .arg(QString::fromStdString(DecisionView(f.decision).refbox_command())));
    EXPECT_TRUE(refbox_shown);
    // The boxes show the recorded robots' diagnostics.
    for (const RobotReport& rep : w.frame().reports) {
      const RobotBox& box = w.host->window().boxes()->box(rep.robot_id)->box();
      EXPECT_EQ(box.link_state, link::LinkState::kConnected);
      bool battery = false;
      for (const BoxItem& i : box.items) battery |= i.key == "battery";
      EXPECT_TRUE(battery) << rep.robot_id;
    }
    // Heat Maps (F3, robot 3): the re-run strategy's map of that moment, and the weights of
    // the robot's state to tune for the next re-run.
    w.host->window().controller().SelectRobot(3);
    w.host->window().tabs()->setCurrentIndex(2);
    w.Refresh();
    EXPECT_TRUE(w.frame().has_map) << at;
    EXPECT_EQ(w.frame().map_robot, 3);
    EXPECT_FALSE(w.frame().map.values.empty());
    EXPECT_EQ(w.frame().map.player_state, DecisionView(f.decision).robot(3)->player_state);
    EXPECT_TRUE(w.frame().tuning.available) << w.frame().tuning.error;
    EXPECT_EQ(w.frame().tuning.shown_state, w.frame().map.player_state);
    EXPECT_FALSE(w.frame().tuning.shown_weights.empty());
    EXPECT_EQ(w.source->fresh_decision().empty(), false);
    EXPECT_TRUE(DiffDecisions(Recorded(ticks, at), w.source->fresh_decision()).empty());
  }
  w.host->window().tabs()->setCurrentIndex(0);
  w.Refresh();
  QLabel* position = w.host->window().findChild<QLabel*>("replay-position");
  ASSERT_NE(position, nullptr);
  EXPECT_TRUE(position->text().startsWith("tick 120 / ")) << position->text().toStdString();
}

TEST(ReplayWindow, NextEventJumpsLandOnTheRefboxCommandTicks) {
  const std::string log = RecordLog();
  ReplayWindow w(log);
  std::vector<std::int64_t> expected;
  for (const ReplayEvent& e : w.source->events())
    if (expected.empty() || expected.back() != e.tick) expected.push_back(e.tick);
  ASSERT_GE(expected.size(), 2u);
  std::vector<std::int64_t> landed;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    w.bar->JumpToNextEvent();
    w.Refresh();
    landed.push_back(w.frame().replay->tick);
    // The record there says that command was taken.
    EXPECT_FALSE(w.frame().refbox_last_command.empty());
  }
  EXPECT_EQ(landed, expected);
  w.bar->JumpToNextEvent();  // none left: said, not done
  w.Refresh();
  EXPECT_EQ(w.frame().replay->tick, expected.back());
  EXPECT_NE(w.host->window().status_line()->findChild<QLabel*>(), nullptr);
  w.bar->JumpToPreviousEvent();
  w.Refresh();
  EXPECT_EQ(w.frame().replay->tick, expected[expected.size() - 2]);
}

TEST(ReplayWindow, ARerunWithAChangedWeightMovesTheRobotsTarget) {
  const std::string log = RecordLog();
  const auto ticks = Ticks(log);
  ReplayWindow w(log);
  const std::int64_t at = 500;
  w.bar->SeekTo(at);
  w.Refresh();
  // No change: the re-run decides as recorded, and the bar says so.
  w.bar->SetRerun(true);
  w.Refresh();
  ASSERT_TRUE(w.frame().rerun_decision.is_object());
  EXPECT_TRUE(DiffDecisions(Recorded(ticks, at), w.frame().rerun_decision.dump()).empty());
  EXPECT_EQ(w.bar->comparison().toStdString(), "Re-run: decides as recorded");
  // A field robot with a heat-map target, and the leaf (player state) that placed it.
  const DecisionView v(w.frame().decision);
  const RobotView* robot = nullptr;
  for (const RobotView& r : v.team())
    if (!r.goalkeeper && r.target && !r.player_state.empty()) robot = &r;
  ASSERT_NE(robot, nullptr);
  TreeWeightEditor* editor = w.source->weights();
  ASSERT_NE(editor, nullptr);
  const auto weights = editor->Weights(robot->player_state);
  ASSERT_FALSE(weights.empty());
  // Weight the leaf's maps so that another one dominates: the maximum moves.
  bool moved = false;
  for (std::size_t k = 0; k < weights.size() && !moved; ++k) {
    w.host->window().controller().Post([&, k](Source& s) {
      for (std::size_t j = 0; j < weights.size(); ++j)
        s.weights()->SetWeight(robot->player_state, weights[j].first, j == k ? 1.0 : 0.0);
    });
    w.Refresh();
    EXPECT_TRUE(w.frame().replay->rerun_stale);
    w.bar->SetRerun(true);  // pressed again: the re-run restarts with the new weights
    w.Refresh();
    EXPECT_FALSE(w.frame().replay->rerun_stale);
    const DecisionDiff d = DiffDecisions(Recorded(ticks, at), w.frame().rerun_decision.dump());
    for (const auto& r : d.robots)
      if (r.id == robot->id &&
          std::find(r.changed.begin(), r.changed.end(), "target") != r.changed.end())
        moved = true;
  }
  EXPECT_TRUE(moved) << "robot " << robot->id << " in " << robot->player_state;
  EXPECT_TRUE(w.bar->comparison().contains(QString("robot %1: ").arg(robot->id)))
      << w.bar->comparison().toStdString();
  EXPECT_TRUE(w.bar->comparison().contains("target (")) << w.bar->comparison().toStdString();
  // The field draws the re-run's target of that robot (an orange cross) beside the recorded.
  w.host->window().tabs()->setCurrentIndex(0);
  w.Refresh();
  auto* field = w.host->window().tabs()->widget(0)->findChild<FieldWidget*>();
  ASSERT_NE(field, nullptr);
  const DecisionView fresh_view(w.frame().rerun_decision);
  const RobotView* fresh = fresh_view.robot(robot->id);
  ASSERT_TRUE(fresh && fresh->target);
  const QImage picture = field->grab().toImage();
  const QPointF at_px = field->ToWidget(*fresh->target) * picture.devicePixelRatio();
  int orange = 0;
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx) {
      const QColor c =
          picture.pixelColor(static_cast<int>(at_px.x()) + dx, static_cast<int>(at_px.y()) + dy);
      orange += c.red() > 200 && c.green() > 90 && c.green() < 190 && c.blue() < 80;
    }
  EXPECT_GT(orange, 3) << fresh->target->x << ", " << fresh->target->y << " at " << at_px.x() << ","
                       << at_px.y() << " of " << picture.width() << "x" << picture.height();
  // What was decided is still what the tabs draw.
  EXPECT_EQ(w.frame().decision, Json::parse(Recorded(ticks, at)));
  test::Shot(w.host->window(), "replay-rerun");
  // Off: no comparison.
  w.bar->SetRerun(false);
  w.Refresh();
  EXPECT_TRUE(w.frame().rerun_decision.is_null());
  EXPECT_TRUE(w.bar->comparison().isEmpty());
}

TEST(ReplayWindow, SeeksToATypedTickOrTimeAndRefusesAnythingElse) {
  const std::string log = RecordLog(3, 8);
  ReplayWindow w(log);
  auto* entry = w.host->window().findChild<QLineEdit*>("replay-seek");
  ASSERT_NE(entry, nullptr);
  QSignalSpy said(&w.host->window().controller(), &Controller::messagePosted);
  auto type = [&](const QString& text) {
    entry->setText(text);
    QTest::keyClick(entry, Qt::Key_Return);
    w.Refresh();
  };
  type("42");
  EXPECT_EQ(w.frame().replay->tick, 42);
  type("6.5s");
  EXPECT_EQ(w.frame().replay->tick, w.source->TickAt(6.5));
  EXPECT_LE(w.frame().time_s, 6.5);
  EXPECT_GT(w.frame().time_s, 6.4);
  type("soon");
  EXPECT_EQ(w.frame().replay->tick, w.source->TickAt(6.5));  // not moved
  ASSERT_EQ(said.count(), 1);
  EXPECT_EQ(said.at(0).at(0).toString().toStdString(),
            "seek: expected a tick 0 .. " + std::to_string(w.source->tick_count() - 1) +
                " or a log time such as 12.5s, not 'soon'");
  // The speed box sets the runner's speed; "max" is as fast as it goes.
  auto* speed = w.host->window().findChild<QComboBox*>("replay-speed");
  ASSERT_NE(speed, nullptr);
  ASSERT_EQ(speed->count(), 8);
  EXPECT_EQ(speed->itemText(0), "0.25x");
  EXPECT_EQ(speed->itemText(6), "16x");
  w.bar->SetSpeed(0);
  EXPECT_EQ(w.host->runner().speed(), 0);
  EXPECT_EQ(speed->currentText(), "max");
}

TEST(ReplayRunner, StepsOneTickWhilePausedAndTicksAgainAfterASeekBackFromTheEnd) {
  const std::string log = RecordLog(3, 4);
  ReplayWindow w(log);
  Runner& runner = w.host->runner();
  runner.SetPaused(true);
  runner.Start();
  auto wait_for = [&](auto done) {
    for (int i = 0; i < 400 && !done(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return done();
  };
  auto tick = [&] {
    auto f = runner.frame();
    return f && f->replay ? f->replay->tick : std::int64_t{-2};
  };
  w.bar->StepOnce();
  EXPECT_TRUE(wait_for([&] { return tick() == 0; }));
  w.bar->StepOnce();
  EXPECT_TRUE(wait_for([&] { return tick() == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(tick(), 1);  // paused: no more ticks
  // To the end as fast as it goes: the runner is over ...
  w.bar->SetSpeed(0);
  w.bar->SetPlaying(true);
  EXPECT_TRUE(wait_for([&] { return runner.frame()->finished; }));
  EXPECT_EQ(tick(), w.source->tick_count() - 1);
  // ... and a seek back makes it tick again.
  w.bar->SetPlaying(false);
  w.bar->SeekTo(10);
  EXPECT_TRUE(wait_for([&] { return tick() == 10; }));
  w.bar->StepOnce();
  EXPECT_TRUE(wait_for([&] { return tick() == 11; }));
  runner.Stop();
}

/// `log` rewritten: its records kept but those `keep` refuses, and its header as `edit` says.
std::string Rewrite(const std::string& log, const std::function<bool(LogRecord&)>& keep,
                    const std::function<void(LogHeader&)>& edit = nullptr) {
  LogReader reader(log);
  LogHeader h = reader.header();
  if (edit) edit(h);
  RecorderOptions o;
  o.path = test::FreshPath("replay", "rewritten.pbslog");
  {
    Recorder out(o, h);
    for (LogRecord r; reader.Next(&r);) {
      if (!keep(r)) continue;
      if (r.type == LogRecordType::kPacket)
        out.Packet(r.direction, r.channel, r.robot_id, r.payload, r.time_s);
      if (r.type == LogRecordType::kRefbox) out.Refbox(r.direction, r.payload, r.time_s);
      if (r.type == LogRecordType::kDecision) out.Decision(r.payload, r.time_s);
    }
  }
  return o.path;
}

TEST(ReplayLog, ARobotSilentForAStretchIsALostEvent) {
  const std::string log = RecordLog(3, 12);
  const std::string gap = Rewrite(log, [](LogRecord& r) {
    return !(r.type == LogRecordType::kPacket && r.robot_id == 3 && r.time_s > 5 && r.time_s < 8);
  });
  ReplaySource r(Options(gap));
  std::vector<ReplayEvent> lost;
  for (const ReplayEvent& e : r.events())
    if (e.kind == ReplayEvent::Kind::kRobotLost) lost.push_back(e);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].text, "robot 3 lost");
  EXPECT_GT(lost[0].time_s, 6.0);  // the link's 1 s timeout after the last report
  EXPECT_LT(lost[0].time_s, 6.2);
  // The re-run's link says so at that tick: the box turns pink.
  r.Seek(lost[0].tick + 1);
  Frame f;
  r.Fill(f, {});
  for (const auto& s : f.link)
    if (s.robot_id == 3) {
      EXPECT_EQ(s.state, link::LinkState::kLost);
    }
}

TEST(ReplayLog, AScoreChangeInTheRecordsIsAGoalEvent) {
  const std::string log = RecordLog(3, 8);
  // The records from 5.02 s on say we scored (the referee's GOAL is a RefBox event of its own).
  const std::string scored = Rewrite(log, [](LogRecord& r) {
    if (r.type == LogRecordType::kDecision && r.time_s >= 5.02) {
      Json d = Json::parse(r.payload);
      d["world"]["refbox"]["score_ours"] = 1;
      r.payload = d.dump();
    }
    return true;
  });
  ReplaySource r(Options(scored));
  std::vector<ReplayEvent> goals;
  for (const ReplayEvent& e : r.events())
    if (e.kind == ReplayEvent::Kind::kGoal) goals.push_back(e);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].text, "goal: 1 : 0");
  const auto ticks = Ticks(log);
  std::int64_t first = 0;
  while (ticks[static_cast<std::size_t>(first)].time_s < 5.02) ++first;
  EXPECT_EQ(goals[0].tick, first);
  r.Seek(goals[0].tick);
  Frame f;
  r.Fill(f, {});
  EXPECT_EQ(f.score[0], 1);
  EXPECT_EQ(f.score[1], 0);
}

TEST(ReplayLog, BadLogsSayWhatIsWrong) {
  // Not a log at all.
  const std::string text = test::FreshPath("replay", "notes.pbslog");
  std::ofstream(text) << "these are notes, not a match log\n";
  EXPECT_THROW_MSG(ReplaySource{Options(text)}, Error, "notes.pbslog: not a PBS log");
  EXPECT_THROW_MSG(ReplaySource{Options(text + ".gone")}, Error, "gone");
  // A log without a tick.
  const std::string log = RecordLog(3, 3);
  const std::string empty =
      Rewrite(log, [](LogRecord& r) { return r.type != LogRecordType::kDecision; });
  EXPECT_THROW_MSG(ReplaySource{Options(empty)}, Error,
                   "rewritten.pbslog: the log holds no decision records, so there is nothing to "
                   "replay \\(no strategy tick was recorded\\)");
  // Torn: cut in the middle of a record. It replays up to its last whole record, and says so.
  const std::string torn = test::FreshPath("replay", "torn.pbslog");
  std::filesystem::copy_file(log, torn);
  std::filesystem::resize_file(torn, std::filesystem::file_size(log) * 2 / 3 + 7);
  {
    ReplaySource r(Options(torn));
    EXPECT_LT(r.tick_count(), static_cast<std::int64_t>(Ticks(log).size()));
    Frame f;
    r.Step();
    r.Fill(f, {});
    ASSERT_TRUE(f.replay);
    EXPECT_NE(f.replay->note.find("the log ends early (torn record at byte"), std::string::npos)
        << f.replay->note;
  }
  // Torn before its first tick.
  LogRecord first;
  LogReader(log).Next(&first);
  std::filesystem::resize_file(torn, first.offset + 5);
  EXPECT_THROW_MSG(ReplaySource{Options(torn)}, Error, "holds no decision records.*ends early");
  // The window keeps running when File > Open log... names a bad file, and says why.
  ReplayWindow w(log);
  const std::string error = w.host->OpenLog(text);
  EXPECT_NE(error.find("not a PBS log"), std::string::npos) << error;
  EXPECT_EQ(w.host->window().replay_bar(), w.bar);
}

TEST(ReplayLog, AMatchLogWithoutANetworkConfigReplaysThroughTheMatchsLinkWithANote) {
  const std::string log = RecordLog(3, 6);
  const std::string old = Rewrite(
      log, [](LogRecord&) { return true; }, [](LogHeader& h) { h.network_config_text.clear(); });
  ReplaySource r(Options(old));
  r.SetRerun(true);
  while (r.Step())
    ASSERT_TRUE(DiffDecisions(r.recorded_decision(), r.fresh_decision()).empty()) << r.position();
  Frame f;
  r.Fill(f, {});
  EXPECT_NE(f.replay->note.find("the log names no network config: its packets are decoded as the "
                                "embedded match's (native codec)"),
            std::string::npos);
  EXPECT_FALSE(f.reports.empty());
}

TEST(ReplayLog, APbsMatchLogReplaysAndReRunsAsRecorded) {
  const std::string log = test::FreshPath("replay", "match.pbslog");
  const test::CliRun run =
      test::RunPbs("match --seed 2 --duration 4 --config " + Config() + " --log " + log);
  ASSERT_EQ(run.status, 0) << run.err;
  ReplaySource r(Options(log));
  EXPECT_EQ(r.tick_count(), 100);
  r.SetRerun(true);
  while (r.Step())
    ASSERT_TRUE(DiffDecisions(r.recorded_decision(), r.fresh_decision()).empty()) << r.position();
  Frame f;
  r.Fill(f, {});
  EXPECT_EQ(f.replay->note, "");
  // `pbs replay --config` agrees: no tick decides otherwise.
  const test::CliRun rerun = test::RunPbs("replay " + log + " --config " + Config());
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(rerun.out_lines().at(0).rfind("0 of 100 ticks decide otherwise", 0), 0u) << rerun.out;
}

TEST(ReplayLog, AStationsLogOnRealUdpReplaysItsRobotsRefboxAndLoss) {
  test::UdpRobots robots(2);
  StationSourceOptions o;
  o.config_path = Config();
  o.network_path = robots.path;
  o.record = true;
  const std::filesystem::path dir = test::FreshDir("replay", "station");
  o.log_folder = dir.string();
  std::string log;
  {
    auto station = MakeStationSource(o);
    auto period = [&](bool robot2_on) {
      robots.Report(1, -3, 0);
      if (robot2_on) robots.Report(2, -1, 2);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
      station->Step();
    };
    std::string refused = "not yet";
    for (int i = 0; i < 100 && !refused.empty(); ++i) {
      period(true);
      refused = station->SendRefbox(sdk::RefboxCommand::kKickoff, 0);
    }
    ASSERT_EQ(refused, "");
    for (int i = 0; i < 20; ++i) period(true);
    for (int i = 0; i < 40; ++i) period(false);  // robot 2 quiet for 1.6 s
    log = station->CloseLog();
  }
  ReplaySource r(Options(log));
  bool kickoff = false, lost = false;
  for (const ReplayEvent& e : r.events()) {
    kickoff |= e.text == "RefBox KICKOFF ours";
    lost |= e.text == "robot 2 lost";
  }
  EXPECT_TRUE(kickoff);
  EXPECT_TRUE(lost);
  r.SetRerun(true);
  while (r.Step())
    ASSERT_TRUE(DiffDecisions(r.recorded_decision(), r.fresh_decision()).empty()) << r.position();
  Frame f;
  r.Fill(f, {});
  EXPECT_EQ(f.replay->note, "");
  ASSERT_EQ(f.reports.size(), 2u);
  EXPECT_NEAR(f.reports[0].pose.x, -3, 1e-6);
  ASSERT_EQ(f.link.size(), 2u);
  EXPECT_EQ(f.link[0].state, link::LinkState::kConnected);
  EXPECT_EQ(f.link[1].state, link::LinkState::kLost);
}

TEST(ReplayWindow, OpenLogReplacesTheRunningSourceWithTheReplay) {
  const std::string log = RecordLog(3, 4);
  SimSourceOptions o;
  o.config_path = Config();
  WindowOptions wo;
  wo.speech = false;
  WindowHost host(MakeSimSource(o), wo);
  test::Show(host.window());
  EXPECT_EQ(host.window().replay_bar(), nullptr);
  ASSERT_EQ(host.OpenLog(log), "");
  QApplication::processEvents();
  ASSERT_NE(host.window().replay_bar(), nullptr);
  EXPECT_TRUE(host.runner().running());
  std::shared_ptr<const Frame> f;
  for (int i = 0; i < 400 && !(f = host.runner().frame()); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->source, "replay");
  host.runner().Stop();
}

TEST(ReplayWindow, Screenshots) {
  const std::string log = RecordLog();
  ReplayWindow w(log);
  w.bar->SeekTo(520);
  w.bar->SetRerun(true);
  w.Refresh();
  for (auto [width, height] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    w.host->window().resize(width, height);
    for (int tab : {0, 2}) {
      w.host->window().tabs()->setCurrentIndex(tab);
      w.Refresh();
      const QImage shot =
          test::Shot(w.host->window(), "replay-" + std::to_string(tab) + "-" +
                                           std::to_string(width) + "x" + std::to_string(height));
      EXPECT_GT(test::DistinctColours(shot), 20);
    }
  }
}

}  // namespace
}  // namespace pbs::gui
