// The Skills tab's PID gains (skills_panels.h): one skill's gains of the selected robot over its
// debug channel (seed 5.2.3), as trackbars and numbers; read, set on change, save on the robot.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/gui/skills_panels.h"

namespace pbs::gui {
namespace {

constexpr int kGainScale = 1000;   // slider steps per unit of gain (0.001 resolution)
constexpr double kGainRange = 10;  // the sliders' default span 0..10

const char* const kPidSkills[] = {"Move",  "Attack", "Kick",   "Receive",
                                  "Cover", "Defend", "Control"};

link::RobotLink& Link(Source& s) {
  link::RobotLink* l = s.link();
  if (!l) throw Error("PID: this source has no debug channel to the robots");
  return *l;
}

QPushButton* Button(QWidget* parent, const QString& text, const QString& name) {
  auto* b = new QPushButton(text, parent);
  b->setObjectName(name);
  b->setFocusPolicy(Qt::NoFocus);
  return b;
}

}  // namespace

PidPanel::PidPanel(Controller& c, std::function<void(QAbstractSpinBox*)> skill_keys,
                   QWidget* parent)
    : QWidget(parent), controller_(c) {
  auto* out = new QVBoxLayout(this);
  out->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox(tr("PID gains (debug channel)"), this);
  auto* g = new QGridLayout(box);
  g->setVerticalSpacing(2);
  skill_ = new QComboBox(box);
  skill_->setObjectName("pid-skill");
  skill_->setFocusPolicy(Qt::NoFocus);
  for (const char* s : kPidSkills) skill_->addItem(s);
  connect(skill_, &QComboBox::currentIndexChanged, this, [this] {
    loaded_.reset();
    if (auto f = controller_.frame()) ShowFrame(*f);
  });
  g->addWidget(skill_, 0, 0, 1, 2);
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
    const QString text =
        tr("robot %1: asked to save its gains (the protocol does not answer this)").arg(id);
    if (say)
      say(text);
    else
      controller_.Say(text);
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
    if (skill_keys) skill_keys(v);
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
  status_ = new QLabel(box);
  status_->setObjectName("pid-status");
  status_->setWordWrap(true);
  g->addWidget(status_, static_cast<int>(kGains) + 1, 0, 1, 4);
  g->setColumnStretch(1, 1);
  out->addWidget(box);
  EnableGains(false);
}

void PidPanel::Forget() {
  loaded_.reset();
  if (auto f = controller_.frame()) ShowFrame(*f);
}

int PidPanel::Skill() const {
  return skill_->currentIndex() + 1;
}

void PidPanel::EnableGains(bool on) {
  for (std::size_t k = 0; k < kGains; ++k) {
    sliders_[k]->setEnabled(on);
    values_[k]->setEnabled(on);
  }
}

void PidPanel::SetSlider(std::size_t k, double value) {
  QSlider* s = sliders_[k];
  // Widen the span to hold a gain beyond it (the robot's, or one typed in).
  const int v = static_cast<int>(std::lround(value * kGainScale));
  if (v > s->maximum()) s->setMaximum(static_cast<int>(std::ceil(2 * value)) * kGainScale);
  if (v < s->minimum()) s->setMinimum(static_cast<int>(std::floor(2 * value)) * kGainScale);
  QSignalBlocker block(s);
  s->setValue(v);
}

void PidPanel::SendGains() {
  if (!loaded_) return;  // nothing to change before the robot's gains are known
  SkillGains gains{};
  for (std::size_t k = 0; k < kGains; ++k) gains[k] = values_[k]->value();
  const int id = controller_.selected_robot(), skill = Skill();
  controller_.Post([id, skill, gains](Source& s) { Link(s).SetGains(id, skill, gains); });
}

void PidPanel::ShowFrame(const Frame& f) {
  const int id = controller_.selected_robot(), skill = Skill();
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
  status_->setText(text);
}

}  // namespace pbs::gui
