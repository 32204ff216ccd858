// The Skills tab's manual skills (skills_panels.h): Table 8's buttons and keys, what each marker
// means to each skill, and the manual commands in force.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/skill_registry.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/skills_panels.h"

namespace pbs::gui {
namespace {

constexpr double kMaxKickMove_m = 3.0;  // MSL: 3 m with the ball (Kick's D)

struct SkillButton {
  int skill;
  const char* name;
  Qt::Key key;
  const char* help;
};

// Table 8's keys in keyboard order, and what each marker means to each skill.
const SkillButton kButtons[] = {
    {sdk::kSkillStop, "Stop", Qt::Key_Q, "Stop every moving part. No marker."},
    {sdk::kSkillMove, "Move", Qt::Key_W,
     "Go to marker 1 (pink, needed). Face marker 2 (brown) when placed, else face the ball. "
     "'slow' sets the slow flag."},
    {sdk::kSkillAttack, "Attack", Qt::Key_E,
     "Grab the ball: B is the fused ball, or marker 1 when no robot sees it (the robot uses its "
     "own sight first). 'slow' sets P (slow approach)."},
    {sdk::kSkillKick, "Kick", Qt::Key_R,
     "Pass to marker 1 (needed), or shoot at it with 'shoot'. With marker 2 the robot first "
     "moves with the ball to it (at most 3 m). 'lob' lobs the ball."},
    {sdk::kSkillReceive, "Receive", Qt::Key_A,
     "Meet the ball: B is the fused ball, or marker 1 when no robot sees it."},
    {sdk::kSkillCover, "Cover", Qt::Key_S,
     "Stand on the line from marker 1 to marker 2 (both needed) at fraction A of the way, "
     "facing marker 2."},
    {sdk::kSkillDefend, "Defend", Qt::Key_D,
     "Keep goal: B is the fused ball, or marker 1 when no robot sees it."},
    {sdk::kSkillControl, "Control", Qt::Key_F,
     "Hold still (no displacement), facing marker 1 when placed, else as it stands. To drive a "
     "robot use Drive below."},
    {kStrategySkill, "Strategy", Qt::Key_G, "Release: the strategy commands this robot again."},
};

QString Num(double v) {
  return QString::number(v, 'f', 2);
}

void Check(const std::string& why) {
  if (!why.empty()) throw Error(why);
}

QPushButton* Button(QWidget* parent, const QString& text, const QString& name) {
  auto* b = new QPushButton(text, parent);
  b->setObjectName(name);
  b->setFocusPolicy(Qt::NoFocus);
  return b;
}

struct Pose {
  sdk::Vec2 position;
  double theta = 0;
};

std::optional<Pose> OurPose(const Frame& f, int id) {
  const DecisionView v(f.decision);
  if (const RobotView* r = v.robot(id)) return Pose{r->position, r->theta};
  for (const RobotReport& r : f.reports)
    if (r.robot_id == id) return Pose{r.pose.position(), r.pose.theta};
  return std::nullopt;
}

}  // namespace

QString DescribeCommand(const sdk::SkillCommand& c, const Frame* f) {
  QString s = QString::fromStdString(f && f->skills ? f->skills->NameOf(c.skill_id)
                                                    : "skill " + std::to_string(c.skill_id));
  int n = 7;
  while (n > 0 && c.args[static_cast<std::size_t>(n - 1)] == 0) --n;
  if (n > 0) {
    QStringList a;
    for (int i = 0; i < n; ++i) a << Num(c.args[static_cast<std::size_t>(i)]);
    s += " [" + a.join(", ") + "]";
  }
  return s;
}

std::shared_ptr<const Frame> WithManualSkills(const std::shared_ptr<const Frame>& f) {
  bool any = false;
  for (const auto& m : f->manual) any = any || m.has_value();
  if (!any || !f->decision.is_object() || !f->decision.contains("robots") ||
      !f->decision["robots"].is_array())
    return f;
  auto g = std::make_shared<Frame>(*f);
  for (Json& r : g->decision["robots"]) {
    if (!r.is_object() || !r.contains("id") || !r["id"].is_number()) continue;
    const int id = r["id"].get<int>();
    if (id < 1 || id > 5) continue;
    const auto& m = f->manual[static_cast<std::size_t>(id - 1)];
    if (!m) continue;
    if (f->skills) r["skill"] = f->skills->NameOf(m->skill_id);
    r["skill_id"] = m->skill_id;
    r["args"] = m->args;
  }
  return g;
}

ManualSkillsPanel::ManualSkillsPanel(Controller& c, QWidget* parent)
    : QWidget(parent), controller_(c) {
  auto* out = new QVBoxLayout(this);
  out->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox(tr("Skills for the selected robot"), this);
  auto* grid = new QGridLayout(box);
  grid->setSpacing(3);
  int i = 0;
  for (const SkillButton& s : kButtons) {
    const QString key = QChar(static_cast<char16_t>(s.key)).toLower();
    auto* b = Button(box, QString("%1  (%2)").arg(QString(s.name), key),
                     QString("skill-%1").arg(QString(s.name).toLower()));
    b->setToolTip(QString("%1 [%2]: %3").arg(QString(s.name), key, QString(s.help)));
    if (s.skill == kStrategySkill) b->setStyleSheet("background-color: rgb(220,235,220)");
    const int skill = s.skill;
    connect(b, &QPushButton::clicked, this, [this, skill] { Press(skill); });
    grid->addWidget(b, i / 3, i % 3);
    ++i;
  }
  auto* options = new QHBoxLayout;
  slow_ = new QCheckBox(tr("slow"), box);
  slow_->setToolTip(tr("Move: slow flag (A6). Attack: P, the slow approach of a set piece."));
  shoot_ = new QCheckBox(tr("shoot"), box);
  shoot_->setToolTip(tr("Kick: shoot at marker 1 (P/K 1) instead of passing to it (P/K 0)."));
  lob_ = new QCheckBox(tr("lob"), box);
  lob_->setToolTip(tr("Kick: lob the ball (A6 = 1)."));
  for (QCheckBox* cb : {slow_, shoot_, lob_}) {
    cb->setObjectName("skills-" + cb->text());
    cb->setFocusPolicy(Qt::NoFocus);
    options->addWidget(cb);
  }
  options->addWidget(new QLabel(tr("Cover A"), box));
  cover_a_ = new QDoubleSpinBox(box);
  cover_a_->setObjectName("skills-cover-a");
  cover_a_->setRange(0, 1);
  cover_a_->setSingleStep(0.05);
  cover_a_->setValue(0.5);
  cover_a_->setToolTip(tr("Cover: where on the line, 0 at marker 1 .. 1 at marker 2."));
  TakeSkillKeys(cover_a_);
  options->addWidget(cover_a_);
  options->addStretch(1);
  grid->addLayout(options, 3, 0, 1, 3);

  markers_ = new QLabel(box);
  markers_->setObjectName("skills-markers");
  markers_->setTextFormat(Qt::RichText);
  grid->addWidget(markers_, 4, 0, 1, 2);
  auto* clear = Button(box, tr("Clear markers"), "skills-clear-markers");
  connect(clear, &QPushButton::clicked, this, [this] {
    const int id = controller_.selected_robot();
    marks_[static_cast<std::size_t>(id - 1)] = {};
    if (on_markers_cleared) on_markers_cleared(id);
    ShowMarkers();
  });
  grid->addWidget(clear, 4, 2);
  message_ = new QLabel(box);
  message_->setObjectName("skills-message");
  message_->setWordWrap(true);
  grid->addWidget(message_, 5, 0, 1, 3);
  own_skills_ = new QGridLayout;
  own_skills_->setSpacing(3);
  grid->addLayout(own_skills_, 6, 0, 1, 3);
  out->addWidget(box);

  auto* mbox = new QGroupBox(tr("Manual commands in force"), this);
  auto* ml = new QVBoxLayout(mbox);
  manual_ = new QLabel(mbox);
  manual_->setObjectName("skills-manual");
  manual_->setWordWrap(true);
  manual_->setTextFormat(Qt::PlainText);
  ml->addWidget(manual_);
  out->addWidget(mbox);
  ShowMarkers();
}

void ManualSkillsPanel::TakeSkillKeys(QAbstractSpinBox* box) {
  box->setFocusPolicy(Qt::ClickFocus);
  box->installEventFilter(this);
  spin_boxes_.insert(box);
}

bool ManualSkillsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress && spin_boxes_.count(watched)) {
    // A number field never wants a letter: the skill keys still work while one has the focus.
    auto* k = static_cast<QKeyEvent*>(event);
    if (k->modifiers() == Qt::NoModifier && HandleKey(k->key())) return true;
  }
  return false;
}

void ManualSkillsPanel::SetMarker(int robot_id, int index, std::optional<sdk::Vec2> at) {
  if (robot_id < 1 || robot_id > 5 || index < 0 || index > 1) return;
  marks_[static_cast<std::size_t>(robot_id - 1)].m[index] = at;
  ShowMarkers();
}

std::optional<sdk::Vec2> ManualSkillsPanel::marker(int robot_id, int index) const {
  if (robot_id < 1 || robot_id > 5 || index < 0 || index > 1) return std::nullopt;
  return marks_[static_cast<std::size_t>(robot_id - 1)].m[index];
}

bool ManualSkillsPanel::HandleKey(int key) {
  for (const SkillButton& b : kButtons)
    if (b.key == key) {
      Press(b.skill);
      return true;
    }
  return false;
}

void ManualSkillsPanel::Say(const QString& text) {
  message_->setText(text);
  controller_.Say(text);
}

void ManualSkillsPanel::ShowOwnSkills(const std::shared_ptr<const SkillRegistry>& skills) {
  own_skills_shown_ = skills;
  while (QLayoutItem* item = own_skills_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  if (!skills) return;
  int i = 0;
  for (const LoadedSkill& s : skills->skills()) {
    if (s.decl.id <= sdk::kSkillControl) continue;  // the buttons above
    const QString name = QString::fromStdString(s.decl.name);
    auto* b = Button(own_skills_->parentWidget(), name, "skill-" + name.toLower());
    QStringList args;
    for (const sdk::SkillArg& a : s.decl.args) args << QString::fromStdString(a.name);
    b->setToolTip(tr("%1 (skill %2, plugin '%3'): %4\nArguments %5: its points from marker 1 "
                     "then marker 2, the rest 0.")
                      .arg(name)
                      .arg(s.decl.id)
                      .arg(QString::fromStdString(s.plugin), QString::fromStdString(s.description),
                           args.join(", ")));
    const int id = s.decl.id;
    connect(b, &QPushButton::clicked, this, [this, id] { Press(id); });
    own_skills_->addWidget(b, i / 3, i % 3);
    ++i;
  }
}

std::optional<sdk::SkillCommand> ManualSkillsPanel::BuildDeclared(const LoadedSkill& s, int id,
                                                                  QString& why) const {
  const Marks& mk = marks_[static_cast<std::size_t>(id - 1)];
  sdk::SkillCommand c;
  c.skill_id = s.decl.id;
  std::size_t marker = 0;
  for (std::size_t a = 0; a < s.decl.args.size(); ++a) {
    const sdk::SkillArg& arg = s.decl.args[a];
    if (arg.kind == sdk::SkillArgKind::kPointX) {
      if (marker > 1 || !mk.m[marker]) {
        why = tr("%1 for robot %2 needs marker %3 for its point (%4, %5): nothing sent")
                  .arg(QString::fromStdString(s.decl.name))
                  .arg(id)
                  .arg(marker + 1)
                  .arg(QString::fromStdString(arg.name),
                       QString::fromStdString(s.decl.args[a + 1].name));
        return std::nullopt;
      }
      c.args[a] = mk.m[marker]->x;
      c.args[a + 1] = mk.m[marker]->y;
      ++marker;
      ++a;
    } else {
      c.args[a] = std::clamp(0.0, arg.min, arg.max);
    }
  }
  return c;
}

std::optional<sdk::SkillCommand> ManualSkillsPanel::Build(int skill, int id, QString& why) const {
  if (skill > sdk::kSkillControl) {
    const std::shared_ptr<const Frame> f = controller_.frame();
    const LoadedSkill* s = f && f->skills ? f->skills->ById(skill) : nullptr;
    if (s) return BuildDeclared(*s, id, why);
    why = tr("unknown skill %1").arg(skill);
    return std::nullopt;
  }
  const Marks& mk = marks_[static_cast<std::size_t>(id - 1)];
  const std::optional<sdk::Vec2>&m1 = mk.m[0], &m2 = mk.m[1];
  const std::shared_ptr<const Frame> frame = controller_.frame();
  sdk::SkillCommand c;
  c.skill_id = skill;
  const QString name = kButtons[skill].name;
  auto need = [&](const char* what) {
    why = tr("%1 for robot %2 needs %3: nothing sent").arg(name).arg(id).arg(QString(what));
    return std::nullopt;
  };
  const std::optional<sdk::Vec2> fused =
      frame ? DecisionView(frame->decision).ball() : std::optional<sdk::Vec2>{};
  const std::optional<sdk::Vec2> ball = fused ? fused : m1;
  const std::optional<Pose> pose = frame ? OurPose(*frame, id) : std::nullopt;
  switch (skill) {
    case sdk::kSkillStop:
      return c;
    case sdk::kSkillMove: {
      if (!m1) return need("marker 1 (pink, left click): where to go");
      const sdk::Vec2 face = m2 ? *m2 : fused ? *fused : sdk::Vec2{};
      c.args = {m1->x, m1->y, m2 ? 1.0 : 0.0, face.x, face.y, slow_->isChecked() ? 1.0 : 0.0, 0};
      return c;
    }
    case sdk::kSkillAttack:
    case sdk::kSkillReceive:
    case sdk::kSkillDefend: {
      if (!ball) return need("the ball: no robot sees it, so place marker 1 (pink) where it is");
      c.args = {ball->x, ball->y, skill == sdk::kSkillAttack && slow_->isChecked() ? 1.0 : 0.0,
                0,       0,       0,
                0};
      return c;
    }
    case sdk::kSkillKick: {
      if (!m1) return need("marker 1 (pink, left click): the target");
      sdk::Vec2 d;
      if (m2) {
        if (!pose) return need("its position to move to marker 2 (it has not reported one)");
        d = *m2 - pose->position;
        if (d.Norm() > kMaxKickMove_m) d = d * (kMaxKickMove_m / d.Norm());
      }
      c.args = {m1->x, m1->y, shoot_->isChecked() ? 1.0 : 0.0,
                d.x,   d.y,   lob_->isChecked() ? 1.0 : 0.0,
                0};
      return c;
    }
    case sdk::kSkillCover:
      if (!m1 || !m2) return need("marker 1 (pink) and marker 2 (brown): the line to stand on");
      c.args = {m1->x, m1->y, m2->x, m2->y, cover_a_->value(), 0, 0};
      return c;
    case sdk::kSkillControl: {
      if (!pose) return need("its position (it has not reported one)");
      const double heading =
          m1 ? std::atan2(m1->y - pose->position.y, m1->x - pose->position.x) : pose->theta;
      return ControlCommand({}, heading, 0);
    }
    default:
      why = tr("unknown skill %1").arg(skill);
      return std::nullopt;
  }
}

void ManualSkillsPanel::Press(int skill) {
  const int id = controller_.selected_robot();
  if (on_press) on_press(id);
  if (skill == kStrategySkill) {
    controller_.Post([id](Source& s) { Check(s.SetManualCommand(0, id, std::nullopt)); });
    Say(tr("robot %1: back to the strategy").arg(id));
    return;
  }
  QString why;
  const std::optional<sdk::SkillCommand> c = Build(skill, id, why);
  if (!c) {
    Say(why);
    return;
  }
  const sdk::SkillCommand cmd = *c;
  controller_.Post([id, cmd](Source& s) { Check(s.SetManualCommand(0, id, cmd)); });
  Say(tr("robot %1: %2 until released (g)")
          .arg(id)
          .arg(DescribeCommand(cmd, controller_.frame().get())));
}

void ManualSkillsPanel::ShowMarkers() {
  const Marks& mk = marks_[static_cast<std::size_t>(controller_.selected_robot() - 1)];
  auto text = [](const std::optional<sdk::Vec2>& m) {
    return m ? QString("(%1, %2)").arg(Num(m->x), Num(m->y)) : QString("-");
  };
  markers_->setText(QString("<span style='color:rgb(255,105,180)'>&#9679;</span> 1 %1 &nbsp; "
                            "<span style='color:rgb(140,90,40)'>&#9679;</span> 2 %2")
                        .arg(text(mk.m[0]), text(mk.m[1])));
}

void ManualSkillsPanel::SetDrivenOpponents(const std::set<int>& ids) {
  driven_opponents_ = ids;
  ShowManual();
}

void ManualSkillsPanel::ShowManual() {
  if (auto f = controller_.frame()) ShowFrame(*f);
}

void ManualSkillsPanel::ShowFrame(const Frame& f) {
  if (f.skills != own_skills_shown_) ShowOwnSkills(f.skills);
  QStringList lines;
  for (int id = 1; id <= 5; ++id)
    if (const auto& m = f.manual[static_cast<std::size_t>(id - 1)])
      lines << tr("robot %1: %2").arg(id).arg(DescribeCommand(*m, &f));
  for (int id : driven_opponents_) lines << tr("opponent %1: driven (Control)").arg(id);
  manual_->setText(lines.isEmpty() ? tr("none: the strategy commands every robot")
                                   : lines.join("\n"));
}

}  // namespace pbs::gui
