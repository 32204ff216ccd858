// The Skills tab (F4): markers placed with the mouse and a skill key or button send that skill
// with the markers' arguments to the selected robot (seen by a fake robot on loopback UDP), the
// release gives it back to the strategy, a skill missing its marker says so and sends nothing,
// the PID trackbars read, set and save a robot's gains over the debug channel (and say when it
// does not answer), and people drive robots with the Control skill: our robot on UDP from the
// keyboard, and an opponent of the embedded match from the keyboard and from a gamepad (a FIFO
// of js_event records: no real gamepad here).
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "gui_test_util.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {
namespace {

template <typename T>
T* Find(QWidget& w, const QString& name) {
  T* c = w.findChild<T*>(name);
  EXPECT_NE(c, nullptr) << name.toStdString();
  return c;
}

QString Text(QWidget& w, const QString& label) {
  QLabel* l = Find<QLabel>(w, label);
  return l ? l->text() : QString();
}

void Click(QWidget& w, const QString& button) {
  QPushButton* b = Find<QPushButton>(w, button);
  ASSERT_NE(b, nullptr);
  QTest::mouseClick(b, Qt::LeftButton);
}

void PlaceMarker(FieldWidget& field, int index, sdk::Vec2 at) {
  QTest::mouseClick(&field, index == 0 ? Qt::LeftButton : Qt::RightButton, {},
                    field.ToWidget(at).toPoint());
}

// A base station on UDP with fake robots 1 and 2 on loopback; the Skills tab shown. Robot 1
// answers the debug channel, robot 2 never does.
struct UdpSkills : test::UdpStationWindow {
  UdpSkills() {
    QTest::keyClick(window.get(), Qt::Key_F4);
    field = Find<FieldWidget>(*window, "skills-field");
    for (int i = 0; i < 10; ++i) Period();
  }
  // One robots' period: both robots report, robot 1 answers PID, the station ticks and sends,
  // the window shows; the commands robot 1 got are kept.
  void Period() {
    robots.Report(1, -3, 0);
    robots.Report(2, -1, 2);
    Wait();
    robots.robots[0]->ServicePid();
    Step();
    robots.robots[0]->PollCommands(commands);
  }
  void Periods(int n) {
    for (int i = 0; i < n; ++i) Period();
  }
  const sdk::SkillCommand& last() const { return commands.back().command; }
  FieldWidget* field = nullptr;
  std::vector<RobotCommand> commands;
};

TEST(SkillsTab, MoveKeySendsTheMarkersToTheSelectedRobotUntilReleased) {
  UdpSkills u;
  ASSERT_NE(u.field, nullptr);
  PlaceMarker(*u.field, 0, {2.0, 1.0});
  PlaceMarker(*u.field, 1, {-1.0, -2.0});
  const auto m1 = u.field->marker(0), m2 = u.field->marker(1);
  ASSERT_TRUE(m1 && m2);
  // A click lands on a pixel: within one pixel of the point.
  const double pixel_m = 1.0 / (u.field->ToWidget({1, 0}).x() - u.field->ToWidget({0, 0}).x());
  EXPECT_NEAR(m1->x, 2.0, pixel_m);
  EXPECT_NEAR(m1->y, 1.0, pixel_m);
  EXPECT_NEAR(m2->x, -1.0, pixel_m);
  EXPECT_NEAR(m2->y, -2.0, pixel_m);
  const QString shown = QString("(%1, %2)").arg(m2->x, 0, 'f', 2).arg(m2->y, 0, 'f', 2);
  EXPECT_NE(Text(*u.window, "skills-markers").indexOf(shown), -1)
      << Text(*u.window, "skills-markers").toStdString();

  QTest::keyClick(u.window.get(), Qt::Key_W);
  u.commands.clear();
  u.Periods(3);
  ASSERT_FALSE(u.commands.empty());
  const sdk::SkillCommand& c = u.last();
  EXPECT_EQ(c.skill_id, sdk::kSkillMove);
  EXPECT_NEAR(c.args[0], m1->x, 0.001);  // the codec carries mm
  EXPECT_NEAR(c.args[1], m1->y, 0.001);
  EXPECT_EQ(c.args[2], 1);  // face marker 2
  EXPECT_NEAR(c.args[3], m2->x, 0.001);
  EXPECT_NEAR(c.args[4], m2->y, 0.001);
  EXPECT_EQ(c.args[5], 0);
  const auto f = u.runner->frame();
  ASSERT_TRUE(f->manual[0].has_value());
  EXPECT_EQ(f->manual[0]->skill_id, sdk::kSkillMove);
  EXPECT_NE(Text(*u.window, "skills-manual").indexOf("robot 1: Move [2.0"), -1)
      << Text(*u.window, "skills-manual").toStdString();
  // The box and the field show what robot 1 runs (the decision record still holds the
  // strategy's Defend): Move, and its yellow arrow from the robot to marker 1.
  EXPECT_EQ(u.window->boxes()->box(1)->box().skill, "Move (manual)");
  const QImage picture = u.field->grab().toImage();
  int yellow = 0;
  for (double t = 0.3; t <= 0.7; t += 0.05) {
    const sdk::Vec2 p = sdk::Vec2{-3, 0} + (*m1 - sdk::Vec2{-3, 0}) * t;
    const QColor c = picture.pixelColor(u.field->ToWidget(p).toPoint());
    yellow += c.red() > 200 && c.green() > 180 && c.blue() < 80;
  }
  EXPECT_GE(yellow, 7);
  EXPECT_FALSE(f->manual[1].has_value());  // robot 2 still plays the strategy

  // The release: the strategy's command again (what the decision record says for robot 1).
  Click(*u.window, "skill-strategy");
  u.commands.clear();
  u.Periods(3);
  ASSERT_FALSE(u.commands.empty());
  const auto g = u.runner->frame();
  EXPECT_FALSE(g->manual[0].has_value());
  const RobotView* r = DecisionView(g->decision).robot(1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(u.last().skill_id, r->skill_id);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(u.last().args[i], r->args[i], 0.002) << i;
  EXPECT_NE(Text(*u.window, "skills-manual").indexOf("none"), -1);
  EXPECT_EQ(u.window->boxes()->box(1)->box().skill.find("(manual)"), std::string::npos);
}

TEST(SkillsTab, EveryButtonSendsItsSkillWithTheDocumentedArguments) {
  UdpSkills u;
  PlaceMarker(*u.field, 0, {3.0, -1.0});
  PlaceMarker(*u.field, 1, {-3.0, 2.0});
  const sdk::Vec2 m1 = *u.field->marker(0), m2 = *u.field->marker(1);
  auto press = [&](const char* button) {
    Click(*u.window, button);
    u.commands.clear();
    u.Periods(2);
    EXPECT_FALSE(u.commands.empty()) << button;
    return u.commands.empty() ? sdk::SkillCommand{} : u.last();
  };
  // Cover: the line from marker 1 to marker 2 at fraction A.
  Find<QDoubleSpinBox>(*u.window, "skills-cover-a")->setValue(0.25);
  sdk::SkillCommand c = press("skill-cover");
  EXPECT_EQ(c.skill_id, sdk::kSkillCover);
  EXPECT_NEAR(c.args[0], m1.x, 0.001);
  EXPECT_NEAR(c.args[1], m1.y, 0.001);
  EXPECT_NEAR(c.args[2], m2.x, 0.001);
  EXPECT_NEAR(c.args[3], m2.y, 0.001);
  EXPECT_NEAR(c.args[4], 0.25, 0.001);
  // Kick: target marker 1, pass; move with the ball towards marker 2, at most 3 m (the robot
  // reports standing at (-3, 0)).
  c = press("skill-kick");
  EXPECT_EQ(c.skill_id, sdk::kSkillKick);
  EXPECT_NEAR(c.args[0], m1.x, 0.001);
  EXPECT_NEAR(c.args[1], m1.y, 0.001);
  EXPECT_EQ(c.args[2], 0);
  const sdk::Vec2 d{c.args[3], c.args[4]};
  EXPECT_NEAR(d.Norm(), std::min(3.0, (m2 - sdk::Vec2{-3, 0}).Norm()), 0.01);
  EXPECT_GT(d.y, 0);
  // Shoot and lob are flags.
  QTest::mouseClick(Find<QCheckBox>(*u.window, "skills-shoot"), Qt::LeftButton);
  QTest::mouseClick(Find<QCheckBox>(*u.window, "skills-lob"), Qt::LeftButton);
  c = press("skill-kick");
  EXPECT_EQ(c.args[2], 1);
  EXPECT_EQ(c.args[5], 1);
  // Move without marker 2 faces the ball (Ori 0); slow is A6.
  QTest::mouseClick(Find<QCheckBox>(*u.window, "skills-slow"), Qt::LeftButton);
  Click(*u.window, "skills-clear-markers");
  PlaceMarker(*u.field, 0, {3.0, -1.0});
  c = press("skill-move");
  EXPECT_EQ(c.skill_id, sdk::kSkillMove);
  EXPECT_EQ(c.args[2], 0);
  EXPECT_EQ(c.args[5], 1);
  PlaceMarker(*u.field, 1, {-3.0, 2.0});
  // Stop: no arguments.
  c = press("skill-stop");
  EXPECT_EQ(c.skill_id, sdk::kSkillStop);
  for (double a : c.args) EXPECT_EQ(a, 0);
  // Control from the button: hold still facing marker 1.
  c = press("skill-control");
  EXPECT_EQ(c.skill_id, sdk::kSkillControl);
  EXPECT_EQ(c.args[0], 0);
  EXPECT_EQ(c.args[1], 0);
  EXPECT_NEAR(c.args[2], std::atan2(m1.y - 0, m1.x + 3), 0.01);
  // Key e: Attack with the ball where it is known (the fused ball, or marker 1: nobody here
  // reports a ball).
  QTest::keyClick(u.window.get(), Qt::Key_E);
  u.commands.clear();
  u.Periods(2);
  ASSERT_FALSE(u.commands.empty());
  EXPECT_EQ(u.last().skill_id, sdk::kSkillAttack);
  const auto ball = DecisionView(u.runner->frame()->decision).ball();
  const sdk::Vec2 b = ball ? *ball : m1;
  EXPECT_NEAR(u.last().args[0], b.x, 0.01);
  EXPECT_NEAR(u.last().args[1], b.y, 0.01);
}

TEST(SkillsTab, SkillWithoutItsMarkerSaysSoAndSendsNothing) {
  UdpSkills u;
  Click(*u.window, "skill-move");
  u.Periods(2);
  const QString want = "Move for robot 1 needs marker 1 (pink, left click): where to go";
  EXPECT_NE(Text(*u.window, "skills-message").indexOf(want), -1)
      << Text(*u.window, "skills-message").toStdString();
  EXPECT_NE(u.window->status_line()->text().indexOf(want), -1);
  EXPECT_FALSE(u.runner->frame()->manual[0].has_value());
  // Cover needs both markers.
  PlaceMarker(*u.field, 0, {1, 1});
  QTest::keyClick(u.window.get(), Qt::Key_S);
  u.Periods(2);
  EXPECT_NE(Text(*u.window, "skills-message")
                .indexOf("Cover for robot 1 needs marker 1 (pink) and marker 2 (brown)"),
            -1)
      << Text(*u.window, "skills-message").toStdString();
  EXPECT_FALSE(u.runner->frame()->manual[0].has_value());
  // A skill key typed into a number field still chooses the skill.
  QDoubleSpinBox* a = Find<QDoubleSpinBox>(*u.window, "skills-cover-a");
  a->setFocus();
  Find<QLabel>(*u.window, "skills-message")->clear();
  QTest::keyClick(a, Qt::Key_S);
  EXPECT_NE(Text(*u.window, "skills-message").indexOf("Cover for robot 1 needs"), -1)
      << Text(*u.window, "skills-message").toStdString();
  EXPECT_DOUBLE_EQ(a->value(), 0.5);
  // Markers belong to a robot: robot 2 has none of robot 1's.
  QTest::keyClick(u.window.get(), Qt::Key_2);
  EXPECT_FALSE(u.field->marker(0).has_value());
  QTest::keyClick(u.window.get(), Qt::Key_W);
  EXPECT_NE(Text(*u.window, "skills-message").indexOf("Move for robot 2 needs marker 1"), -1);
  QTest::keyClick(u.window.get(), Qt::Key_1);
  EXPECT_TRUE(u.field->marker(0).has_value());
  // The skill keys only act in the Skills tab.
  QTest::keyClick(u.window.get(), Qt::Key_F1);
  QTest::keyClick(u.window.get(), Qt::Key_W);
  u.Periods(2);
  EXPECT_FALSE(u.runner->frame()->manual[0].has_value());
}

TEST(SkillsTab, PidTrackbarsReadSetAndSaveTheRobotsGains) {
  UdpSkills u;
  SkillGains kick{};
  for (std::size_t k = 0; k < kick.size(); ++k) kick[k] = 0.5 + 0.25 * static_cast<double>(k);
  kick[10] = 25;  // beyond the sliders' 0..10
  u.robots.robots[0]->gains()[2] = kick;
  QComboBox* skill = Find<QComboBox>(*u.window, "pid-skill");
  skill->setCurrentIndex(2);  // Kick
  QSlider* g1 = Find<QSlider>(*u.window, "pid-gain-1");
  EXPECT_FALSE(g1->isEnabled());  // unknown gains cannot be changed
  u.Period();
  EXPECT_NE(Text(*u.window, "pid-status").indexOf("press Read"), -1);

  Click(*u.window, "pid-read");
  for (int i = 0; i < 20 && Text(*u.window, "pid-status").indexOf("read: acknowledged") < 0; ++i)
    u.Period();
  EXPECT_NE(Text(*u.window, "pid-status").indexOf("robot 1 read: acknowledged"), -1)
      << Text(*u.window, "pid-status").toStdString();
  EXPECT_TRUE(g1->isEnabled());
  EXPECT_NEAR(Find<QDoubleSpinBox>(*u.window, "pid-value-1")->value(), kick[1], 1e-6);
  EXPECT_EQ(g1->value(), 750);  // 0.75 at 0.001 a step
  // A gain beyond the span widens it.
  EXPECT_GE(Find<QSlider>(*u.window, "pid-gain-10")->maximum(), 25000);
  EXPECT_EQ(Find<QSlider>(*u.window, "pid-gain-10")->value(), 25000);
  EXPECT_EQ(Find<QSlider>(*u.window, "pid-gain-9")->maximum(), 10000);

  g1->setValue(2500);  // 2.5
  for (int i = 0; i < 20 && Text(*u.window, "pid-status").indexOf("Kick set: acknowledged") < 0;
       ++i)
    u.Period();
  EXPECT_NE(Text(*u.window, "pid-status").indexOf("Kick set: acknowledged"), -1)
      << Text(*u.window, "pid-status").toStdString();
  EXPECT_NEAR(u.robots.robots[0]->gains()[2][1], 2.5, 1e-6);
  EXPECT_NEAR(u.robots.robots[0]->gains()[2][0], kick[0], 1e-6);  // the others unchanged
  EXPECT_NEAR(u.robots.robots[0]->gains()[0][1], 0, 1e-9);        // and the other skills'
  // The spin box sets the same gain exactly.
  Find<QDoubleSpinBox>(*u.window, "pid-value-3")->setValue(1.234);
  u.Periods(3);
  EXPECT_NEAR(u.robots.robots[0]->gains()[2][3], 1.234, 1e-6);
  EXPECT_EQ(Find<QSlider>(*u.window, "pid-gain-3")->value(), 1234);

  EXPECT_EQ(u.robots.robots[0]->saves(), 0);
  Click(*u.window, "pid-save");
  u.Periods(2);
  EXPECT_EQ(u.robots.robots[0]->saves(), 1);
  // Robot 2's gains are unknown: robot 1's are not shown under its name.
  QTest::keyClick(u.window.get(), Qt::Key_2);
  EXPECT_FALSE(g1->isEnabled());
  EXPECT_EQ(g1->value(), 0);
  QTest::keyClick(u.window.get(), Qt::Key_1);
  EXPECT_EQ(g1->value(), 2500);
  u.window->resize(1280, 720);
  u.Period();
  test::Shot(*u.window, "skills-pid-udp-1280x720");
}

TEST(SkillsTab, PidOfARobotThatDoesNotAnswerSaysSo) {
  UdpSkills u;
  QTest::keyClick(u.window.get(), Qt::Key_2);
  Click(*u.window, "pid-read");
  u.Period();
  EXPECT_NE(Text(*u.window, "pid-status").indexOf("robot 2 read: pending"), -1)
      << Text(*u.window, "pid-status").toStdString();
  for (int i = 0; i < 60 && Text(*u.window, "pid-status").indexOf("no answer") < 0; ++i) u.Period();
  const std::string s = Text(*u.window, "pid-status").toStdString();
  EXPECT_NE(s.find("robot 2 read: no answer"), std::string::npos) << s;
  EXPECT_NE(s.find("robot 2 did not"), std::string::npos) << s;
  EXPECT_FALSE(Find<QSlider>(*u.window, "pid-gain-0")->isEnabled());
}

TEST(SkillsTab, ArrowKeysDriveOurRobotUnderControl) {
  UdpSkills u;
  Click(*u.window, "drive-toggle");
  EXPECT_EQ(Text(*u.window, "drive-state"), "driving our robot 1");
  u.commands.clear();
  u.Periods(2);
  ASSERT_FALSE(u.commands.empty());
  EXPECT_EQ(u.last().skill_id, sdk::kSkillControl);
  EXPECT_EQ(u.last().args[0], 0);  // nothing held: stand still
  EXPECT_EQ(u.last().args[1], 0);
  EXPECT_NEAR(u.last().args[2], 0, 0.01);  // the heading it reports

  QTest::keyPress(u.window.get(), Qt::Key_Up);
  u.commands.clear();
  u.Periods(2);
  ASSERT_FALSE(u.commands.empty());
  EXPECT_EQ(u.last().skill_id, sdk::kSkillControl);
  EXPECT_NEAR(u.last().args[0], 0, 0.001);
  EXPECT_NEAR(u.last().args[1], 1.0, 0.001);
  QTest::keyPress(u.window.get(), Qt::Key_Space);
  u.Periods(2);
  EXPECT_EQ(u.last().args[3], 1);  // a weak kick while space is held
  QTest::keyRelease(u.window.get(), Qt::Key_Space);
  QTest::keyRelease(u.window.get(), Qt::Key_Up);
  QTest::keyPress(u.window.get(), Qt::Key_Left);
  u.Periods(2);
  EXPECT_NEAR(u.last().args[0], -1.0, 0.001);
  EXPECT_NEAR(u.last().args[1], 0, 0.001);
  EXPECT_EQ(u.last().args[3], 0);
  QTest::keyRelease(u.window.get(), Qt::Key_Left);
  u.Periods(2);
  EXPECT_EQ(u.last().args[0], 0);
  // The robot boxes and the tab say it is driven by hand.
  EXPECT_TRUE(u.runner->frame()->manual[0].has_value());
  EXPECT_NE(Text(*u.window, "skills-manual").indexOf("robot 1: Control"), -1);

  // Off: the strategy's command again.
  Click(*u.window, "drive-toggle");
  u.Periods(3);
  EXPECT_FALSE(u.runner->frame()->manual[0].has_value());
  const RobotView* r = DecisionView(u.runner->frame()->decision).robot(1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(u.last().skill_id, r->skill_id);
  // Keys no longer drive.
  QTest::keyPress(u.window.get(), Qt::Key_Up);
  u.Periods(2);
  EXPECT_FALSE(u.runner->frame()->manual[0].has_value());
  QTest::keyRelease(u.window.get(), Qt::Key_Up);

  // There are no opponents to drive on UDP, nor gamepads for them.
  Find<QComboBox>(*u.window, "drive-target")->setCurrentIndex(2);
  Click(*u.window, "drive-toggle");
  EXPECT_NE(Text(*u.window, "skills-message")
                .indexOf("only the embedded simulator has opponent robots to drive"),
            -1);
  EXPECT_FALSE(Find<QPushButton>(*u.window, "drive-toggle")->isChecked());
  QTest::mouseClick(Find<QCheckBox>(*u.window, "drive-gamepads"), Qt::LeftButton);
  EXPECT_FALSE(Find<QCheckBox>(*u.window, "drive-gamepads")->isChecked());
  EXPECT_NE(Text(*u.window, "skills-message").indexOf("only the embedded simulator has"), -1);
}

const TruthRobot* Opponent(const Frame& f, int id) {
  for (const TruthRobot& t : f.truth)
    if (t.team == 1 && t.id == id) return &t;
  return nullptr;
}

TEST(SkillsTab, KeyboardDrivesAnOpponentOfTheEmbeddedMatch) {
  test::SimWindow s(3, "static");  // a static opponent moves only when driven
  QTest::keyClick(s.window.get(), Qt::Key_F4);
  s.Tick(25);
  const TruthRobot* o = Opponent(*s.runner->frame(), 2);
  ASSERT_NE(o, nullptr);
  const sdk::Pose start = o->pose;
  Find<QComboBox>(*s.window, "drive-target")->setCurrentIndex(2);  // opponent 2
  Click(*s.window, "drive-toggle");
  EXPECT_EQ(Text(*s.window, "drive-state"), "driving opponent 2");
  s.Tick(25);
  o = Opponent(*s.runner->frame(), 2);
  EXPECT_LT(sdk::Distance(o->pose.position(), start.position()), 0.1);  // held still
  EXPECT_NE(Text(*s.window, "skills-manual").indexOf("opponent 2: driven"), -1);
  // Down on the screen for 2 s: the robot goes to -y in our frame, whatever its own frame.
  QTest::keyPress(s.window.get(), Qt::Key_Down);
  s.Tick(50);
  o = Opponent(*s.runner->frame(), 2);
  EXPECT_LT(o->pose.y, start.y - 1.0) << o->pose.x << " " << o->pose.y;
  EXPECT_LT(std::abs(o->pose.x - start.x), 0.5);
  QTest::keyRelease(s.window.get(), Qt::Key_Down);
  s.Tick(25);  // it brakes (the simulator's acceleration limit) ...
  const sdk::Pose stopped = Opponent(*s.runner->frame(), 2)->pose;
  s.Tick(25);
  o = Opponent(*s.runner->frame(), 2);
  EXPECT_LT(sdk::Distance(o->pose.position(), stopped.position()), 0.05);  // ... and stays
  // Our robots are untouched by it.
  for (const auto& m : s.runner->frame()->manual) EXPECT_FALSE(m.has_value());
  Click(*s.window, "drive-toggle");
  EXPECT_EQ(Text(*s.window, "skills-manual").indexOf("opponent 2"), -1);
}

TEST(SkillsTab, GamepadOnTheJoystickInterfaceDrivesAnOpponent) {
  // A FIFO stands in for /dev/input/js0: the tab reads it like the device.
  const std::filesystem::path dir = test::FreshDir("gui", "input");
  const std::string fifo = (dir / "js0").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int writer = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);  // keeps the FIFO open
  ASSERT_GE(writer, 0);
  ::setenv("PBS_JOYSTICK_DIR", dir.c_str(), 1);
  test::SimWindow s(3, "static");
  QTest::keyClick(s.window.get(), Qt::Key_F4);
  s.Tick(25);
  const sdk::Pose start = Opponent(*s.runner->frame(), 1)->pose;
  QCheckBox* pads = Find<QCheckBox>(*s.window, "drive-gamepads");
  QTest::mouseClick(pads, Qt::LeftButton);
  EXPECT_TRUE(pads->isChecked());
  EXPECT_NE(Text(*s.window, "drive-pads").indexOf("js0 -> opponent 1"), -1)
      << Text(*s.window, "drive-pads").toStdString();
  // Left stick pushed left (axis 0 full; opponent 1 keeps their goal at +x), as the kernel
  // writes it.
  js_event e{};
  e.type = JS_EVENT_AXIS;
  e.number = 0;
  e.value = -32767;
  ASSERT_EQ(::write(writer, &e, sizeof e), static_cast<ssize_t>(sizeof e));
  QTest::qWait(150);  // the tab's 25 Hz timer reads the pad
  s.Tick(50);
  const TruthRobot* o = Opponent(*s.runner->frame(), 1);
  EXPECT_LT(o->pose.x, start.x - 1.0) << o->pose.x << " " << start.x;
  EXPECT_LT(std::abs(o->pose.y - start.y), 0.5);
  // Unplugged: the opponent goes back to its own (static) commands, and the tab says so.
  ::close(writer);
  QTest::qWait(150);
  EXPECT_NE(Text(*s.window, "skills-message").indexOf("closed"), -1)
      << Text(*s.window, "skills-message").toStdString();
  EXPECT_EQ(Text(*s.window, "skills-manual").indexOf("opponent 1"), -1);
  QTest::mouseClick(pads, Qt::LeftButton);
  ::unsetenv("PBS_JOYSTICK_DIR");
  // No gamepad at all: said, and the box unticks itself.
  ::setenv("PBS_JOYSTICK_DIR", (dir / "empty").c_str(), 1);
  QTest::mouseClick(pads, Qt::LeftButton);
  EXPECT_FALSE(pads->isChecked());
  EXPECT_NE(Text(*s.window, "skills-message").indexOf("no gamepad found"), -1);
  ::unsetenv("PBS_JOYSTICK_DIR");
}

TEST(SkillsTab, ScreenshotsAtBothScreenSizes) {
  test::SimWindow s(7);
  s.Tick(250);
  QTest::keyClick(s.window.get(), Qt::Key_F4);
  FieldWidget* field = Find<FieldWidget>(*s.window, "skills-field");
  QTest::keyClick(s.window.get(), Qt::Key_3);
  PlaceMarker(*field, 0, {-4.0, 2.5});
  PlaceMarker(*field, 1, {1.0, -1.0});
  QTest::keyClick(s.window.get(), Qt::Key_S);  // robot 3 covers the markers' line
  QTest::keyClick(s.window.get(), Qt::Key_1);
  QTest::keyClick(s.window.get(), Qt::Key_Q);  // robot 1 stops
  QTest::keyClick(s.window.get(), Qt::Key_3);
  Find<QComboBox>(*s.window, "pid-skill")->setCurrentIndex(0);
  Click(*s.window, "pid-read");
  s.Tick(25);
  QApplication::processEvents();
  for (const auto& [w, h] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    s.window->resize(w, h);
    s.Refresh();
    QApplication::processEvents();
    const QImage shot =
        test::Shot(*s.window, "skills-" + std::to_string(w) + "x" + std::to_string(h));
    EXPECT_GT(test::DistinctColours(shot), 20);
  }
  EXPECT_TRUE(s.runner->frame()->manual[2].has_value());
  EXPECT_TRUE(s.runner->frame()->manual[0].has_value());
}

}  // namespace
}  // namespace pbs::gui
