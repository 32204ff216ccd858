// The Skills tab's three panels (skills_panels.h), each on its own: a Controller on the embedded
// match's runner, no window, no tab. The tab's tests (test_skills_tab.cpp) check them together
// in the window.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include "gui_test_util.h"
#include "pbs/gui/skills_panels.h"

namespace pbs::gui {
namespace {

// A runner on the embedded match stepped by the test, and a controller on it.
struct Panels {
  Panels() : runner(MakeSimSource(test::SimOptions())), controller(runner) { Step(); }
  void Step() {
    runner.Step();
    controller.SetFrame(runner.frame());
  }
  QString Text(QWidget& w, const char* name) {
    auto* l = w.findChild<QLabel*>(name);
    EXPECT_NE(l, nullptr) << name;
    return l ? l->text() : QString();
  }
  Runner runner;
  Controller controller;
};

TEST(SkillsPanels, TheManualPanelAloneSendsASkillFromTheMarkersUntilReleased) {
  Panels p;
  ManualSkillsPanel panel(p.controller);
  int presses = 0;
  panel.on_press = [&](int id) { presses += id == 1; };
  panel.Press(sdk::kSkillMove);  // no marker yet
  EXPECT_NE(p.Text(panel, "skills-message").indexOf("Move for robot 1 needs marker 1"), -1);
  p.Step();
  EXPECT_FALSE(p.runner.frame()->manual[0].has_value());

  panel.SetMarker(1, 0, sdk::Vec2{2, 1});
  EXPECT_EQ(panel.marker(1, 0), (sdk::Vec2{2, 1}));
  EXPECT_NE(p.Text(panel, "skills-markers").indexOf("(2.00, 1.00)"), -1);
  ASSERT_TRUE(panel.HandleKey(Qt::Key_W));
  p.Step();
  ASSERT_TRUE(p.runner.frame()->manual[0].has_value());
  EXPECT_EQ(p.runner.frame()->manual[0]->skill_id, sdk::kSkillMove);
  EXPECT_EQ(p.runner.frame()->manual[0]->args[0], 2.0);
  EXPECT_EQ(p.runner.frame()->manual[0]->args[1], 1.0);
  panel.ShowFrame(*p.runner.frame());
  EXPECT_NE(p.Text(panel, "skills-manual").indexOf("robot 1: Move [2.00, 1.00"), -1)
      << p.Text(panel, "skills-manual").toStdString();

  ASSERT_TRUE(panel.HandleKey(Qt::Key_G));
  p.Step();
  EXPECT_FALSE(p.runner.frame()->manual[0].has_value());
  EXPECT_EQ(presses, 3);
  EXPECT_FALSE(panel.HandleKey(Qt::Key_Z));
}

TEST(SkillsPanels, TheDrivePanelAloneDrivesAnOpponentOfTheEmbeddedMatch) {
  Panels p;
  DrivePanel panel(p.controller);
  std::set<int> driven;
  panel.on_driven_changed = [&](const std::set<int>& ids) { driven = ids; };
  QString said;
  panel.say = [&](const QString& text) { said = text; };
  panel.findChild<QComboBox*>("drive-target")->setCurrentIndex(2);  // opponent 2
  panel.findChild<QPushButton*>("drive-toggle")->click();
  EXPECT_EQ(said, "driving opponent 2");
  EXPECT_EQ(driven, (std::set<int>{2}));
  EXPECT_EQ(panel.driven_opponents(), (std::set<int>{2}));
  p.Step();  // the Control command went to the simulator's opponent 2
  panel.findChild<QPushButton*>("drive-toggle")->click();
  EXPECT_EQ(said, "opponent 2: back to its strategy");
  EXPECT_TRUE(driven.empty());
  EXPECT_TRUE(p.runner.TakeErrors().empty());
}

TEST(SkillsPanels, ThePidPanelAloneSaysTheGainsAreUnknownUntilRead) {
  Panels p;
  int boxes = 0;
  PidPanel panel(p.controller, [&](QAbstractSpinBox*) { ++boxes; });
  EXPECT_EQ(boxes, static_cast<int>(std::tuple_size_v<SkillGains>));  // every number field
  panel.ShowFrame(*p.runner.frame());
  EXPECT_NE(p.Text(panel, "pid-status").indexOf("robot 1 read: "), -1);
  EXPECT_NE(p.Text(panel, "pid-status").indexOf("the gains are unknown: press Read"), -1);
  EXPECT_FALSE(panel.findChild<QSlider*>("pid-gain-0")->isEnabled());
  QString said;
  panel.say = [&](const QString& text) { said = text; };
  panel.findChild<QPushButton*>("pid-save")->click();
  EXPECT_EQ(said, "robot 1: asked to save its gains (the protocol does not answer this)");
}

}  // namespace
}  // namespace pbs::gui
