// The Skills tab's driving (skills_panels.h): a person drives one robot with the keyboard, and
// gamepads drive opponents of the embedded match; every 40 ms what they hold becomes a Control
// command (control.h), sent when it changed.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QGridLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <cstdlib>
#include <numbers>

#include "pbs/core/error.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/skills_panels.h"

namespace pbs::gui {
namespace {

constexpr int kDriveTickMs = 40;  // the robots' 25 Hz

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

QPushButton* Button(QWidget* parent, const QString& text, const QString& name) {
  auto* b = new QPushButton(text, parent);
  b->setObjectName(name);
  b->setFocusPolicy(Qt::NoFocus);
  return b;
}

bool Embedded(const Controller& c) {
  const std::shared_ptr<const Frame> f = c.frame();
  return f && f->source == "sim";
}

// Where a robot faces now (our frame); the simulator's truth for an opponent.
double StartHeading(const Controller& c, int team, int id) {
  if (const std::shared_ptr<const Frame> f = c.frame()) {
    if (team == 1) {
      for (const TruthRobot& t : f->truth)
        if (t.team == 1 && t.id == id) return t.pose.theta;
    } else {
      if (const RobotView* r = DecisionView(f->decision).robot(id)) return r->theta;
      for (const RobotReport& r : f->reports)
        if (r.robot_id == id) return r.pose.theta;
    }
  }
  return team == 1 ? std::numbers::pi : 0.0;  // as they line up: facing the other goal
}

}  // namespace

DrivePanel::DrivePanel(Controller& c, QWidget* parent)
    : QWidget(parent), controller_(c), clock_(std::make_unique<QElapsedTimer>()) {
  auto* out = new QVBoxLayout(this);
  out->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox(tr("Control: people drive"), this);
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
  connect(gamepads_, &QCheckBox::toggled, this, [this](bool on) { on ? StartPads() : StopPads(); });
  g->addWidget(gamepads_, 3, 0, 1, 2);
  pads_ = new QLabel(box);
  pads_->setObjectName("drive-pads");
  pads_->setWordWrap(true);
  g->addWidget(pads_, 4, 0, 1, 2);
  out->addWidget(box);
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, [this] { DriveTick(); });
}

DrivePanel::~DrivePanel() {
  if (filtering_) qApp->removeEventFilter(this);
}

bool DrivePanel::eventFilter(QObject* watched, QEvent* event) {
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

void DrivePanel::StopDrivingOurRobot(int robot_id) {
  if (driver_ && driver_->team() == 0 && driver_->robot_id() == robot_id) drive_->setChecked(false);
}

void DrivePanel::Tell(const QString& text) {
  if (say)
    say(text);
  else
    controller_.Say(text);
}

void DrivePanel::Changed() {
  if (on_driven_changed) on_driven_changed(driven_opponents_);
}

void DrivePanel::Send(int team, int id, std::optional<sdk::SkillCommand> cmd) {
  controller_.Post([team, id, cmd](Source& s) {
    const std::string why = s.SetManualCommand(team, id, cmd);
    if (!why.empty()) throw Error(why);
  });
}

void DrivePanel::StartDrive() {
  const int team = target_->currentIndex() == 0 ? 0 : 1;
  const int id = team == 0 ? controller_.selected_robot() : target_->currentIndex();
  if (team == 1 && !Embedded(controller_)) {
    Tell(tr("only the embedded simulator has opponent robots to drive"));
    QSignalBlocker block(drive_);
    drive_->setChecked(false);
    return;
  }
  if (team == 1 && pad_of_[static_cast<std::size_t>(id - 1)] >= 0) {
    Tell(tr("opponent %1 is driven by a gamepad").arg(id));
    QSignalBlocker block(drive_);
    drive_->setChecked(false);
    return;
  }
  driver_.emplace(team, id, StartHeading(controller_, team, id));
  keys_.Clear();
  last_key_command_.reset();
  if (!filtering_) qApp->installEventFilter(this);
  filtering_ = true;
  if (team == 1) driven_opponents_.insert(id);
  Changed();
  target_->setEnabled(false);
  driving_->setText(team == 0 ? tr("driving our robot %1").arg(id)
                              : tr("driving opponent %1").arg(id));
  Tell(driving_->text());
  clock_->start();
  timer_->start(kDriveTickMs);
  DriveTick(0);
}

void DrivePanel::StopDrive() {
  if (!driver_) return;
  Send(driver_->team(), driver_->robot_id(), std::nullopt);
  if (driver_->team() == 1) driven_opponents_.erase(driver_->robot_id());
  Changed();
  const QString who = driver_->team() == 0 ? tr("robot %1").arg(driver_->robot_id())
                                           : tr("opponent %1").arg(driver_->robot_id());
  driver_.reset();
  keys_.Clear();
  if (filtering_) qApp->removeEventFilter(this);
  filtering_ = false;
  target_->setEnabled(true);
  driving_->clear();
  Tell(tr("%1: back to its strategy").arg(who));
  if (pads_list_.empty()) timer_->stop();
}

void DrivePanel::StartPads() {
  if (!Embedded(controller_)) {
    Tell(tr("gamepads drive opponent robots, which only the embedded simulator has"));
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
      pads_list_.push_back(
          Pad{std::move(pad), ControlDriver(1, id, StartHeading(controller_, 1, id)), {}});
    } catch (const Error& e) {
      problems << QString::fromStdString(e.what());
      continue;
    }
    pad_of_[static_cast<std::size_t>(id - 1)] = static_cast<int>(pads_list_.size()) - 1;
    driven_opponents_.insert(id);
    Changed();
    const Joystick& j = *pads_list_.back().joystick;
    shown << tr("%1 -> opponent %2").arg(QString::fromStdString(j.path())).arg(id) +
                 (j.name().empty() ? QString() : " (" + QString::fromStdString(j.name()) + ")");
  }
  if (pads_list_.empty()) {
    problems.prepend(tr("no gamepad found (%1/js*)").arg(dir && *dir ? dir : "/dev/input"));
    pads_->setText(problems.join("\n"));
    Tell(problems.join("; "));
    QSignalBlocker block(gamepads_);
    gamepads_->setChecked(false);
    return;
  }
  pads_->setText((shown + problems).join("\n"));
  Tell(tr("%n gamepad(s) drive the opponents", "", static_cast<int>(pads_list_.size())));
  clock_->start();
  timer_->start(kDriveTickMs);
}

void DrivePanel::StopPads() {
  for (Pad& p : pads_list_) {
    Send(1, p.driver.robot_id(), std::nullopt);
    driven_opponents_.erase(p.driver.robot_id());
    Changed();
  }
  pads_list_.clear();
  pad_of_.fill(-1);
  pads_->clear();
  if (!driver_) timer_->stop();
}

void DrivePanel::DriveTick(std::optional<double> dt) {
  const double dt_s = dt ? *dt : clock_->restart() / 1000.0;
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
      Changed();
      Tell(tr("%1; opponent %2 back to its strategy")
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

}  // namespace pbs::gui
