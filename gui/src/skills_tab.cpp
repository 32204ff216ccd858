// F4, Skills (seed 8.1.4, Figure 66; Table 8): the field with the two markers (left click the
// pink first, right click the brown second; each robot keeps its own), the skill buttons and
// their keys q w e r a s d f (g gives the robot back to the strategy), whose press sends the
// chosen skill with arguments from the markers to the selected robot in place of the strategy's
// command until released; the manual commands in force; people driving a robot with the Control
// skill (seed 9.5: keyboard, and gamepads for the opponents of the embedded match); and the PID
// trackbars of one skill over the robot's debug channel, with read and save.
//
// Keys: q Stop, w Move, e Attack, r Kick, a Receive, s Cover, d Defend, f Control (Table 8), and
// g back to the strategy. While Drive is on (from every tab): arrows move the driven robot (up is
// up on the field as drawn), comma / period turn it left / right, space is a weak kick (pass),
// Enter a strong kick (shot). Gamepads: /dev/input/js* in number order drive opponents 1, 2, ...
// (PBS_JOYSTICK_DIR looks elsewhere).
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <optional>
#include <set>

#include "pbs/core/error.h"
#include "pbs/core/skill_registry.h"
#include "pbs/gui/control.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {

constexpr int kStrategy = -1;           // the release button: back to the strategy's command
constexpr double kMaxKickMove_m = 3.0;  // MSL: 3 m with the ball (Kick's D)
constexpr int kDriveTickMs = 40;        // the robots' 25 Hz
constexpr int kGainScale = 1000;        // slider steps per unit of gain (0.001 resolution)
constexpr double kGainRange = 10;       // the sliders' default span 0..10
constexpr std::size_t kGains = std::tuple_size_v<SkillGains>;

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
    {kStrategy, "Strategy", Qt::Key_G, "Release: the strategy commands this robot again."},
};

const char* const kPidSkills[] = {"Move",  "Attack", "Kick",   "Receive",
                                  "Cover", "Defend", "Control"};

/// Keys that drive while Drive is on (none of them is a skill key or a window shortcut).
std::optional<DriveKey> DriveKeyOf(int key) {
  switch (key) {
    case Qt::Key_Up:
      return DriveKey::kUp;
    case Qt::Key_Down:
      return DriveKey::kDown;
    case Qt::Key_Left:
      return DriveKey::kLeft;
    case Qt::Key_Right:
      return DriveKey::kRight;
    case Qt::Key_Comma:
      return DriveKey::kTurnLeft;
    case Qt::Key_Period:
      return DriveKey::kTurnRight;
    case Qt::Key_Space:
      return DriveKey::kWeakKick;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      return DriveKey::kStrongKick;
    default:
      return std::nullopt;
  }
}

QString Num(double v) {
  return QString::number(v, 'f', 2);
}

/// "Kick [3.00, 2.00]": the skill's name (from the frame's skills) and its arguments.
QString Describe(const sdk::SkillCommand& c, const Frame* f) {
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

struct Marks {
  std::optional<sdk::Vec2> m[2];
};

class SkillsTab final : public Tab {
 public:
  explicit SkillsTab(Controller& c) : Tab(c) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    field_ = new FieldWidget(this);
    field_->setObjectName("skills-field");
    field_->SetMarkersEnabled(true);
    field_->setToolTip(tr(
        "Left click: marker 1 (pink). Right click: marker 2 (brown). Each robot keeps its own."));
    layout->addWidget(field_, 1);

    auto* panel = new QWidget(this);
    auto* columns = new QHBoxLayout(panel);
    columns->setContentsMargins(4, 0, 4, 0);
    auto* left = new QVBoxLayout;
    auto* right = new QVBoxLayout;
    columns->addLayout(left);
    columns->addLayout(right);
    BuildSkills(panel, left);
    BuildDrive(panel, left);
    left->addStretch(1);
    BuildPid(panel, right);
    right->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setFocusPolicy(Qt::NoFocus);
    // As wide as the panel wants (the field takes the rest); it scrolls vertically on short
    // screens.
    scroll->setFixedWidth(panel->sizeHint().width() +
                          scroll->verticalScrollBar()->sizeHint().width());
    layout->addWidget(scroll);

    connect(field_, &FieldWidget::markerPlaced, this, [this](int index, double x, double y) {
      marks_[Sel()].m[index] = sdk::Vec2{x, y};
      ShowMarkers();
    });
    connect(&c, &Controller::selectionChanged, this, [this](int id) {
      field_->SetSelectedRobot(id);
      for (int i = 0; i < 2; ++i) field_->SetMarker(i, marks_[Sel()].m[i]);
      ShowMarkers();
      loaded_.reset();  // the other robot's gains
      if (auto f = controller_.frame()) ShowPid(*f);
    });
    drive_timer_ = new QTimer(this);
    drive_timer_->setTimerType(Qt::PreciseTimer);
    connect(drive_timer_, &QTimer::timeout, this, [this] { DriveTick(); });
    ShowMarkers();
  }

  ~SkillsTab() override {
    if (filtering_) qApp->removeEventFilter(this);
  }

  void ShowFrame(const std::shared_ptr<const Frame>& f) override {
    if (f->skills != own_skills_shown_) ShowOwnSkills(f->skills);
    field_->SetFrame(WithManualSkills(f));
    ShowManual(*f);
    ShowPid(*f);
  }

  bool HandleKey(int key) override {
    for (const SkillButton& b : kButtons)
      if (b.key == key) {
        Press(b.skill);
        return true;
      }
    return false;
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::KeyPress && spin_boxes_.count(watched)) {
      // A number field never wants a letter: the skill keys still work while one has the focus.
      auto* k = static_cast<QKeyEvent*>(event);
      if (k->modifiers() == Qt::NoModifier && HandleKey(k->key())) return true;
    }
    if (!driver_) return false;
    if (event->type() == QEvent::WindowDeactivate && watched == window()) {
      // A key released in another window never reaches us: stop rather than run on.
      keys_.Clear();
      DriveTick(0);
      return false;
    }
    if (event->type() != QEvent::KeyPress && event->type() != QEvent::KeyRelease) return false;
    auto* w = qobject_cast<QWidget*>(watched);
    if (!w || w->window() != window()) return false;
    auto* k = static_cast<QKeyEvent*>(event);
    const std::optional<DriveKey> key = DriveKeyOf(k->key());
    if (!key) return false;
    if (!k->isAutoRepeat()) {
      keys_.Set(*key, event->type() == QEvent::KeyPress);
      DriveTick(0);  // at once, not at the next timer tick
    }
    return true;
  }

 private:
  std::size_t Sel() const { return static_cast<std::size_t>(controller_.selected_robot() - 1); }

  /// A number field: only a click gives it the focus (so the window starts with the keys free
  /// for Table 8), and the skill keys typed into it still choose skills.
  void TakeSkillKeys(QAbstractSpinBox* box) {
    box->setFocusPolicy(Qt::ClickFocus);
    box->installEventFilter(this);
    spin_boxes_.insert(box);
  }

  QPushButton* Button(QWidget* parent, const QString& text, const QString& name) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setFocusPolicy(Qt::NoFocus);
    return b;
  }

  void BuildSkills(QWidget* panel, QVBoxLayout* out) {
    auto* box = new QGroupBox(tr("Skills for the selected robot"), panel);
    auto* grid = new QGridLayout(box);
    grid->setSpacing(3);
    int i = 0;
    for (const SkillButton& s : kButtons) {
      const QString key = QChar(static_cast<char16_t>(s.key)).toLower();
      auto* b = Button(box, QString("%1  (%2)").arg(QString(s.name), key),
                       QString("skill-%1").arg(QString(s.name).toLower()));
      b->setToolTip(QString("%1 [%2]: %3").arg(QString(s.name), key, QString(s.help)));
      if (s.skill == kStrategy) b->setStyleSheet("background-color: rgb(220,235,220)");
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
      marks_[Sel()] = {};
      for (int m = 0; m < 2; ++m) field_->SetMarker(m, std::nullopt);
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

    auto* mbox = new QGroupBox(tr("Manual commands in force"), panel);
    auto* ml = new QVBoxLayout(mbox);
    manual_ = new QLabel(mbox);
    manual_->setObjectName("skills-manual");
    manual_->setWordWrap(true);
    manual_->setTextFormat(Qt::PlainText);
    ml->addWidget(manual_);
    out->addWidget(mbox);
  }

  void BuildDrive(QWidget* panel, QVBoxLayout* out) {
    auto* box = new QGroupBox(tr("Control: people drive"), panel);
    auto* g = new QGridLayout(box);
    target_ = new QComboBox(box);
    target_->setObjectName("drive-target");
    target_->setFocusPolicy(Qt::NoFocus);
    target_->addItem(tr("our selected robot"));
    for (int id = 1; id <= 5; ++id) target_->addItem(tr("opponent %1 (simulator)").arg(id));
    g->addWidget(target_, 0, 0);
    drive_ = Button(box, tr("Drive"), "drive-toggle");
    drive_->setCheckable(true);
    drive_->setToolTip(
        tr("While on, the keys drive the chosen robot with the Control skill, from any tab:\n"
           "arrows move (up is up on the field), comma / period turn left / right,\n"
           "space a weak kick (pass), Enter a strong kick (shot). Off: back to its strategy."));
    connect(drive_, &QPushButton::toggled, this,
            [this](bool on) { on ? StartDrive() : StopDrive(); });
    g->addWidget(drive_, 0, 1);
    auto* keys = new QLabel(tr("arrows move   , . turn   space pass   Enter shoot"), box);
    keys->setStyleSheet("color: rgb(90,90,90)");
    g->addWidget(keys, 1, 0, 1, 2);
    driving_ = new QLabel(box);
    driving_->setObjectName("drive-state");
    driving_->setWordWrap(true);
    g->addWidget(driving_, 2, 0, 1, 2);
    gamepads_ = new QCheckBox(tr("Gamepads drive the opponents"), box);
    gamepads_->setObjectName("drive-gamepads");
    gamepads_->setFocusPolicy(Qt::NoFocus);
    gamepads_->setToolTip(
        tr("Linux joystick devices /dev/input/js*, in number order: the first drives opponent 1, "
           "the next opponent 2, ... (embedded simulator only). Left stick moves, right stick "
           "or LB / RB turn, A passes, B shoots."));
    connect(gamepads_, &QCheckBox::toggled, this,
            [this](bool on) { on ? StartPads() : StopPads(); });
    g->addWidget(gamepads_, 3, 0, 1, 2);
    pads_ = new QLabel(box);
    pads_->setObjectName("drive-pads");
    pads_->setWordWrap(true);
    g->addWidget(pads_, 4, 0, 1, 2);
    out->addWidget(box);
  }

  void BuildPid(QWidget* panel, QVBoxLayout* out) {
    auto* box = new QGroupBox(tr("PID gains (debug channel)"), panel);
    auto* g = new QGridLayout(box);
    g->setVerticalSpacing(2);
    pid_skill_ = new QComboBox(box);
    pid_skill_->setObjectName("pid-skill");
    pid_skill_->setFocusPolicy(Qt::NoFocus);
    for (const char* s : kPidSkills) pid_skill_->addItem(s);
    connect(pid_skill_, &QComboBox::currentIndexChanged, this, [this] {
      loaded_.reset();
      if (auto f = controller_.frame()) ShowPid(*f);
    });
    g->addWidget(pid_skill_, 0, 0, 1, 2);
    auto* read = Button(box, tr("Read"), "pid-read");
    read->setToolTip(tr("Ask the selected robot for all its gains."));
    connect(read, &QPushButton::clicked, this, [this] {
      const int id = controller_.selected_robot();
      controller_.Post([id](Source& s) { Link(s).RequestGains(id); });
    });
    g->addWidget(read, 0, 2);
    auto* save = Button(box, tr("Save"), "pid-save");
    save->setToolTip(tr("Ask the selected robot to save its gains to its configuration file."));
    connect(save, &QPushButton::clicked, this, [this] {
      const int id = controller_.selected_robot();
      controller_.Post([id](Source& s) { Link(s).SaveGains(id); });
      Say(tr("robot %1: asked to save its gains (the protocol does not answer this)").arg(id));
    });
    g->addWidget(save, 0, 3);
    for (std::size_t k = 0; k < kGains; ++k) {
      const int row = static_cast<int>(k) + 1;
      g->addWidget(new QLabel(QString("g%1").arg(k), box), row, 0);
      auto* s = new QSlider(Qt::Horizontal, box);
      s->setObjectName(QString("pid-gain-%1").arg(k));
      s->setFocusPolicy(Qt::NoFocus);
      s->setRange(0, static_cast<int>(kGainRange * kGainScale));
      s->setToolTip(
          tr("0 .. %1 in steps of 0.001 (wider when the robot's gain is larger)").arg(kGainRange));
      auto* v = new QDoubleSpinBox(box);
      v->setObjectName(QString("pid-value-%1").arg(k));
      v->setDecimals(3);
      v->setRange(-1e4, 1e4);
      v->setSingleStep(0.01);
      v->setKeyboardTracking(false);
      v->setFixedWidth(72);
      TakeSkillKeys(v);
      connect(s, &QSlider::valueChanged, this, [this, k](int value) {
        QSignalBlocker block(values_[k]);
        values_[k]->setValue(value / static_cast<double>(kGainScale));
        if (!sliders_[k]->isSliderDown()) SendGains();
      });
      connect(s, &QSlider::sliderReleased, this, [this] { SendGains(); });
      connect(v, &QDoubleSpinBox::valueChanged, this, [this, k](double value) {
        SetSlider(k, value);
        SendGains();
      });
      g->addWidget(s, row, 1, 1, 2);
      g->addWidget(v, row, 3);
      sliders_[k] = s;
      values_[k] = v;
    }
    pid_status_ = new QLabel(box);
    pid_status_->setObjectName("pid-status");
    pid_status_->setWordWrap(true);
    g->addWidget(pid_status_, static_cast<int>(kGains) + 1, 0, 1, 4);
    g->setColumnStretch(1, 1);
    out->addWidget(box);
    EnableGains(false);
  }

  static link::RobotLink& Link(Source& s) {
    link::RobotLink* l = s.link();
    if (!l) throw Error("PID: this source has no debug channel to the robots");
    return *l;
  }

  void Say(const QString& text) {
    message_->setText(text);
    controller_.Say(text);
  }

  /// The frame with each manually commanded robot's skill drawn as the command it runs (the
  /// decision record holds the strategy's, which the manual command replaced). A copy only
  /// while some robot is commanded by hand.
  static std::shared_ptr<const Frame> WithManualSkills(const std::shared_ptr<const Frame>& f) {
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

  // --- skills -----------------------------------------------------------------------------

  struct Pose {
    sdk::Vec2 position;
    double theta = 0;
  };
  std::optional<Pose> RobotPose(int team, int id) const {
    const std::shared_ptr<const Frame> f = controller_.frame();
    if (!f) return std::nullopt;
    if (team == 1) {
      for (const TruthRobot& t : f->truth)
        if (t.team == 1 && t.id == id) return Pose{t.pose.position(), t.pose.theta};
      return std::nullopt;
    }
    const DecisionView v(f->decision);
    if (const RobotView* r = v.robot(id)) return Pose{r->position, r->theta};
    for (const RobotReport& r : f->reports)
      if (r.robot_id == id) return Pose{r.pose.position(), r.pose.theta};
    return std::nullopt;
  }

  std::optional<sdk::Vec2> Ball() const {
    const std::shared_ptr<const Frame> f = controller_.frame();
    if (!f) return std::nullopt;
    return DecisionView(f->decision).ball();
  }

  /// The command of `skill` from the selected robot's markers, or why there is none.
  /// A button for each loaded skill beyond Table 4's (a team's own plugins), from its
  /// declaration; rebuilt when the source's skills change.
  void ShowOwnSkills(const std::shared_ptr<const SkillRegistry>& skills) {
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
                        .arg(QString::fromStdString(s.plugin),
                             QString::fromStdString(s.description), args.join(", ")));
      const int id = s.decl.id;
      connect(b, &QPushButton::clicked, this, [this, id] { Press(id); });
      own_skills_->addWidget(b, i / 3, i % 3);
      ++i;
    }
  }

  /// The command of a team's own skill from its declaration: each point from a marker, in
  /// order; every other argument 0, within its range.
  std::optional<sdk::SkillCommand> BuildDeclared(const LoadedSkill& s, int id, QString& why) const {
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

  std::optional<sdk::SkillCommand> Build(int skill, int id, QString& why) const {
    if (skill > sdk::kSkillControl) {
      const std::shared_ptr<const Frame> f = controller_.frame();
      const LoadedSkill* s = f && f->skills ? f->skills->ById(skill) : nullptr;
      if (s) return BuildDeclared(*s, id, why);
      why = tr("unknown skill %1").arg(skill);
      return std::nullopt;
    }
    const Marks& mk = marks_[static_cast<std::size_t>(id - 1)];
    const std::optional<sdk::Vec2>&m1 = mk.m[0], &m2 = mk.m[1];
    sdk::SkillCommand c;
    c.skill_id = skill;
    const QString name = kButtons[skill].name;
    auto need = [&](const char* what) {
      why = tr("%1 for robot %2 needs %3: nothing sent").arg(name).arg(id).arg(QString(what));
      return std::nullopt;
    };
    auto ball = [&]() -> std::optional<sdk::Vec2> {
      if (auto b = Ball()) return b;
      return m1;
    };
    switch (skill) {
      case sdk::kSkillStop:
        return c;
      case sdk::kSkillMove: {
        if (!m1) return need("marker 1 (pink, left click): where to go");
        const std::optional<sdk::Vec2> b = Ball();
        const sdk::Vec2 face = m2 ? *m2 : b ? *b : sdk::Vec2{};
        c.args = {m1->x, m1->y, m2 ? 1.0 : 0.0, face.x, face.y, slow_->isChecked() ? 1.0 : 0.0, 0};
        return c;
      }
      case sdk::kSkillAttack:
      case sdk::kSkillReceive:
      case sdk::kSkillDefend: {
        const std::optional<sdk::Vec2> b = ball();
        if (!b) return need("the ball: no robot sees it, so place marker 1 (pink) where it is");
        c.args = {b->x, b->y, skill == sdk::kSkillAttack && slow_->isChecked() ? 1.0 : 0.0, 0, 0,
                  0,    0};
        return c;
      }
      case sdk::kSkillKick: {
        if (!m1) return need("marker 1 (pink, left click): the target");
        sdk::Vec2 d;
        if (m2) {
          const std::optional<Pose> p = RobotPose(0, id);
          if (!p) return need("its position to move to marker 2 (it has not reported one)");
          d = *m2 - p->position;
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
        const std::optional<Pose> p = RobotPose(0, id);
        if (!p) return need("its position (it has not reported one)");
        const double heading =
            m1 ? std::atan2(m1->y - p->position.y, m1->x - p->position.x) : p->theta;
        return ControlCommand({}, heading, 0);
      }
      default:
        why = tr("unknown skill %1").arg(skill);
        return std::nullopt;
    }
  }

  void Press(int skill) {
    const int id = controller_.selected_robot();
    if (driver_ && driver_->team() == 0 && driver_->robot_id() == id) drive_->setChecked(false);
    if (skill == kStrategy) {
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
            .arg(Describe(cmd, controller_.frame().get())));
  }

  static void Check(const std::string& why) {
    if (!why.empty()) throw Error(why);
  }

  void ShowMarkers() {
    const Marks& mk = marks_[Sel()];
    auto text = [](const std::optional<sdk::Vec2>& m) {
      return m ? QString("(%1, %2)").arg(Num(m->x), Num(m->y)) : QString("-");
    };
    markers_->setText(QString("<span style='color:rgb(255,105,180)'>&#9679;</span> 1 %1 &nbsp; "
                              "<span style='color:rgb(140,90,40)'>&#9679;</span> 2 %2")
                          .arg(text(mk.m[0]), text(mk.m[1])));
  }

  /// After a change of who is driven, at once (not at the next frame).
  void ShowManual() {
    if (auto f = controller_.frame()) ShowManual(*f);
  }

  void ShowManual(const Frame& f) {
    QStringList lines;
    for (int id = 1; id <= 5; ++id)
      if (const auto& m = f.manual[static_cast<std::size_t>(id - 1)])
        lines << tr("robot %1: %2").arg(id).arg(Describe(*m, &f));
    for (int id : driven_opponents_) lines << tr("opponent %1: driven (Control)").arg(id);
    manual_->setText(lines.isEmpty() ? tr("none: the strategy commands every robot")
                                     : lines.join("\n"));
  }

  // --- people driving ----------------------------------------------------------------------

  bool Embedded() const {
    const std::shared_ptr<const Frame> f = controller_.frame();
    return f && f->source == "sim";
  }

  double StartHeading(int team, int id) const {
    if (const std::optional<Pose> p = RobotPose(team, id)) return p->theta;
    return team == 1 ? std::numbers::pi : 0.0;  // as they line up: facing the other goal
  }

  void Send(int team, int id, std::optional<sdk::SkillCommand> cmd) {
    controller_.Post([team, id, cmd](Source& s) { Check(s.SetManualCommand(team, id, cmd)); });
  }

  void StartDrive() {
    const int team = target_->currentIndex() == 0 ? 0 : 1;
    const int id = team == 0 ? controller_.selected_robot() : target_->currentIndex();
    if (team == 1 && !Embedded()) {
      Say(tr("only the embedded simulator has opponent robots to drive"));
      QSignalBlocker block(drive_);
      drive_->setChecked(false);
      return;
    }
    if (team == 1 && pad_of_[static_cast<std::size_t>(id - 1)] >= 0) {
      Say(tr("opponent %1 is driven by a gamepad").arg(id));
      QSignalBlocker block(drive_);
      drive_->setChecked(false);
      return;
    }
    driver_.emplace(team, id, StartHeading(team, id));
    keys_.Clear();
    last_key_command_.reset();
    if (!filtering_) qApp->installEventFilter(this);
    filtering_ = true;
    if (team == 1) driven_opponents_.insert(id);
    ShowManual();
    target_->setEnabled(false);
    driving_->setText(team == 0 ? tr("driving our robot %1").arg(id)
                                : tr("driving opponent %1").arg(id));
    Say(driving_->text());
    clock_.start();
    drive_timer_->start(kDriveTickMs);
    DriveTick(0);
  }

  void StopDrive() {
    if (!driver_) return;
    Send(driver_->team(), driver_->robot_id(), std::nullopt);
    if (driver_->team() == 1) driven_opponents_.erase(driver_->robot_id());
    ShowManual();
    const QString who = driver_->team() == 0 ? tr("robot %1").arg(driver_->robot_id())
                                             : tr("opponent %1").arg(driver_->robot_id());
    driver_.reset();
    keys_.Clear();
    if (filtering_) qApp->removeEventFilter(this);
    filtering_ = false;
    target_->setEnabled(true);
    driving_->clear();
    Say(tr("%1: back to its strategy").arg(who));
    if (pads_list_.empty()) drive_timer_->stop();
  }

  void StartPads() {
    if (!Embedded()) {
      Say(tr("gamepads drive opponent robots, which only the embedded simulator has"));
      QSignalBlocker block(gamepads_);
      gamepads_->setChecked(false);
      return;
    }
    // PBS_JOYSTICK_DIR points the search elsewhere (tests feed FIFOs of js_event records).
    const char* dir = std::getenv("PBS_JOYSTICK_DIR");
    QStringList shown, problems;
    for (const std::string& path : FindJoysticks(dir && *dir ? dir : "/dev/input")) {
      const int id = static_cast<int>(pads_list_.size()) + 1;
      if (id > 5) break;
      if (driver_ && driver_->team() == 1 && driver_->robot_id() == id) drive_->setChecked(false);
      try {
        auto pad = std::make_unique<Joystick>(path);
        pads_list_.push_back(Pad{std::move(pad), ControlDriver(1, id, StartHeading(1, id)), {}});
      } catch (const Error& e) {
        problems << QString::fromStdString(e.what());
        continue;
      }
      pad_of_[static_cast<std::size_t>(id - 1)] = static_cast<int>(pads_list_.size()) - 1;
      driven_opponents_.insert(id);
      ShowManual();
      const Joystick& j = *pads_list_.back().joystick;
      shown << tr("%1 -> opponent %2").arg(QString::fromStdString(j.path())).arg(id) +
                   (j.name().empty() ? QString() : " (" + QString::fromStdString(j.name()) + ")");
    }
    if (pads_list_.empty()) {
      problems.prepend(tr("no gamepad found (%1/js*)").arg(dir && *dir ? dir : "/dev/input"));
      pads_->setText(problems.join("\n"));
      Say(problems.join("; "));
      QSignalBlocker block(gamepads_);
      gamepads_->setChecked(false);
      return;
    }
    pads_->setText((shown + problems).join("\n"));
    Say(tr("%n gamepad(s) drive the opponents", "", static_cast<int>(pads_list_.size())));
    clock_.start();
    drive_timer_->start(kDriveTickMs);
  }

  void StopPads() {
    for (Pad& p : pads_list_) {
      Send(1, p.driver.robot_id(), std::nullopt);
      driven_opponents_.erase(p.driver.robot_id());
      ShowManual();
    }
    pads_list_.clear();
    pad_of_.fill(-1);
    pads_->clear();
    if (!driver_) drive_timer_->stop();
  }

  /// One tick of every person driving: the held keys and the gamepads become Control commands;
  /// a command goes out only when it changed (it stays in force until replaced).
  void DriveTick(std::optional<double> dt = std::nullopt) {
    const double dt_s = dt ? *dt : clock_.restart() / 1000.0;
    if (driver_) {
      const sdk::SkillCommand c = driver_->Step(keys_.Input(), dt_s);
      if (c != last_key_command_) {
        last_key_command_ = c;
        Send(driver_->team(), driver_->robot_id(), c);
      }
    }
    for (Pad& p : pads_list_) {
      if (!p.joystick->connected()) continue;
      p.joystick->Poll();
      if (!p.joystick->connected()) {
        Send(1, p.driver.robot_id(), std::nullopt);
        driven_opponents_.erase(p.driver.robot_id());
        pad_of_[static_cast<std::size_t>(p.driver.robot_id() - 1)] = -1;
        ShowManual();
        Say(tr("%1; opponent %2 back to its strategy")
                .arg(QString::fromStdString(p.joystick->error()))
                .arg(p.driver.robot_id()));
        continue;
      }
      const sdk::SkillCommand c = p.driver.Step(GamepadInput(p.joystick->state()), dt_s);
      if (c != p.last) {
        p.last = c;
        Send(1, p.driver.robot_id(), c);
      }
    }
  }

  // --- PID -------------------------------------------------------------------------------

  int PidSkill() const { return pid_skill_->currentIndex() + 1; }

  void EnableGains(bool on) {
    for (std::size_t k = 0; k < kGains; ++k) {
      sliders_[k]->setEnabled(on);
      values_[k]->setEnabled(on);
    }
  }

  void SetSlider(std::size_t k, double value) {
    QSlider* s = sliders_[k];
    // Widen the span to hold a gain beyond it (the robot's, or one typed in).
    const int v = static_cast<int>(std::lround(value * kGainScale));
    if (v > s->maximum()) s->setMaximum(static_cast<int>(std::ceil(2 * value)) * kGainScale);
    if (v < s->minimum()) s->setMinimum(static_cast<int>(std::floor(2 * value)) * kGainScale);
    QSignalBlocker block(s);
    s->setValue(v);
  }

  void SendGains() {
    if (!loaded_) return;  // nothing to change before the robot's gains are known
    SkillGains gains{};
    for (std::size_t k = 0; k < kGains; ++k) gains[k] = values_[k]->value();
    const int id = controller_.selected_robot(), skill = PidSkill();
    controller_.Post([id, skill, gains](Source& s) { Link(s).SetGains(id, skill, gains); });
  }

  void ShowPid(const Frame& f) {
    const int id = controller_.selected_robot(), skill = PidSkill();
    const link::PidStatus& st = f.pid[static_cast<std::size_t>(id - 1)];
    const std::optional<SkillGains>& known = st.known[static_cast<std::size_t>(skill - 1)];
    bool dragging = false;
    for (QSlider* s : sliders_) dragging = dragging || s->isSliderDown();
    // Load the robot's gains when they change (a read, an acknowledged set), never while a
    // person holds a slider.
    if (known && !dragging && (!loaded_ || *loaded_ != *known)) {
      loaded_ = known;
      for (std::size_t k = 0; k < kGains; ++k) {
        QSignalBlocker block(values_[k]);
        values_[k]->setValue((*known)[k]);
        SetSlider(k, (*known)[k]);
      }
    }
    if (!loaded_) {  // not another robot's or skill's gains under this one's name
      for (std::size_t k = 0; k < kGains; ++k) {
        QSignalBlocker block(values_[k]);
        values_[k]->setValue(0);
        SetSlider(k, 0);
      }
    }
    EnableGains(loaded_.has_value());
    const link::PidRequestStatus& set = st.set[static_cast<std::size_t>(skill - 1)];
    auto state = [](const link::PidRequestStatus& r) {
      QString s = QString(link::PidStateName(r.state)).replace('_', ' ');
      if (r.state == link::PidState::kPending) s += QString(" (try %1)").arg(r.attempts);
      return s;
    };
    QString text = tr("robot %1 read: %2; %3 set: %4")
                       .arg(id)
                       .arg(state(st.get))
                       .arg(kPidSkills[skill - 1])
                       .arg(state(set));
    if (!loaded_) text += tr("\nthe gains are unknown: press Read");
    if (!st.last_error.empty()) text += "\n" + QString::fromStdString(st.last_error);
    pid_status_->setText(text);
  }

  struct Pad {
    std::unique_ptr<Joystick> joystick;
    ControlDriver driver;
    std::optional<sdk::SkillCommand> last;
  };

  FieldWidget* field_;
  QCheckBox *slow_, *shoot_, *lob_, *gamepads_;
  QDoubleSpinBox* cover_a_;
  QLabel *markers_, *message_, *manual_, *driving_, *pads_, *pid_status_;
  QComboBox *target_, *pid_skill_;
  QPushButton* drive_;
  QGridLayout* own_skills_;
  std::shared_ptr<const SkillRegistry> own_skills_shown_;
  std::array<QSlider*, kGains> sliders_{};
  std::array<QDoubleSpinBox*, kGains> values_{};
  std::array<Marks, 5> marks_{};
  std::optional<SkillGains> loaded_;  // the gains shown, as the robot last had them

  QTimer* drive_timer_;
  QElapsedTimer clock_;
  bool filtering_ = false;
  DriveKeys keys_;
  std::optional<ControlDriver> driver_;
  std::optional<sdk::SkillCommand> last_key_command_;
  std::vector<Pad> pads_list_;
  std::array<int, 5> pad_of_{-1, -1, -1, -1, -1};  // opponent id - 1 -> index into pads_list_
  std::set<int> driven_opponents_;
  std::set<const QObject*> spin_boxes_;  // opponent ids people drive
};

}  // namespace

Tab* MakeSkillsTab(Controller& controller) {
  return new SkillsTab(controller);
}

}  // namespace pbs::gui
