// Skills drawn and sent from their plugins' declarations: in the embedded match with the
// tutorial's Wave (a real library, named in a game-tree copy), the field draws a waving robot
// with Wave's own marks (a teal ring and arrow), and the Skills tab has a Wave button that sends
// it with marker 1 as its point.
#include <QPushButton>
#include <QTest>
#include <cmath>

#include "gui_test_util.h"
#include "pbs/core/skill_registry.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/widgets.h"
#include "wave_skill_util.h"

namespace pbs::gui {
namespace {

bool Teal(const QColor& c) {
  return c.red() < 60 && c.green() > 170 && c.blue() > 130 && c.blue() < 190;
}

/// How many of 24 points on a circle of `radius_m` around `at` are drawn teal.
int TealOnCircle(const QImage& picture, const FieldWidget& field, sdk::Vec2 at, double radius_m) {
  int n = 0;
  for (int k = 0; k < 24; ++k) {
    const double a = k * 2 * M_PI / 24;
    const QPoint p = field.ToWidget(at + sdk::Vec2{std::cos(a), std::sin(a)} * radius_m).toPoint();
    n += Teal(picture.pixelColor(p));
  }
  return n;
}

struct WaveWindow : test::SimWindow {
  WaveWindow() : test::SimWindow(test::SimOptions(2, test::WriteWaveConfig(), "static")) {}
  /// Ticks until a robot waves; its id, or 0.
  int TickUntilAWave() {
    for (int i = 0; i < 500; ++i) {
      Tick(1);
      const DecisionView view(frame().decision);
      for (const RobotView& r : view.team())
        if (r.skill_id == test::kWaveId) return r.id;
    }
    return 0;
  }
};

TEST(FieldSkills, ATeamsOwnSkillIsDrawnWithTheMarksItsPluginDeclares) {
  WaveWindow w;
  const int id = w.TickUntilAWave();
  ASSERT_GT(id, 0) << "nobody waved";
  ASSERT_TRUE(w.frame().skills);
  const LoadedSkill* wave = w.frame().skills->ById(test::kWaveId);
  ASSERT_NE(wave, nullptr);
  ASSERT_EQ(wave->decl.marks.size(), 2u);
  auto* field = w.window->tabs()->widget(0)->findChild<FieldWidget*>();
  ASSERT_NE(field, nullptr);
  const DecisionView view(w.frame().decision);
  const RobotView* r = view.robot(id);
  ASSERT_NE(r, nullptr);
  const QImage picture = field->grab().toImage();
  // The ring of radius 0.4 m around the robot, in Wave's teal (its arrow crosses it once).
  EXPECT_GE(TealOnCircle(picture, *field, r->position, 0.4), 16);
  // Robots on Move have no ring.
  for (const RobotView& o : view.team())
    if (o.skill == "Move") {
      EXPECT_LE(TealOnCircle(picture, *field, o.position, 0.4), 2) << o.id;
    }
  EXPECT_EQ(w.window->boxes()->box(id)->box().skill, "Wave");
}

TEST(FieldSkills, TheSkillsTabSendsATeamsOwnSkillFromItsDeclaration) {
  WaveWindow w;
  QTest::keyClick(w.window.get(), Qt::Key_F4);
  w.Tick(2);
  auto* field = w.window->findChild<FieldWidget*>("skills-field");
  ASSERT_NE(field, nullptr);
  auto* button = w.window->findChild<QPushButton*>("skill-wave");
  ASSERT_NE(button, nullptr) << "no button for the loaded Wave";
  EXPECT_TRUE(button->toolTip().contains("Wave (skill 8, plugin 'wave')"))
      << button->toolTip().toStdString();
  QTest::mouseClick(button, Qt::LeftButton);  // no marker yet: says what it needs
  w.Tick(1);
  EXPECT_FALSE(w.frame().manual[0].has_value());
  QTest::mouseClick(field, Qt::LeftButton, {}, field->ToWidget({-6, 2}).toPoint());
  const std::optional<sdk::Vec2> m1 = field->marker(0);
  ASSERT_TRUE(m1);
  QTest::mouseClick(button, Qt::LeftButton);
  w.Tick(2);
  ASSERT_TRUE(w.frame().manual[0].has_value());
  const sdk::SkillCommand& c = *w.frame().manual[0];
  EXPECT_EQ(c.skill_id, test::kWaveId);
  EXPECT_EQ(c.args, (std::array<double, 7>{m1->x, m1->y, 0, 0, 0, 0, 0}));
  EXPECT_EQ(w.window->boxes()->box(1)->box().skill, "Wave (manual)");
}

}  // namespace
}  // namespace pbs::gui
