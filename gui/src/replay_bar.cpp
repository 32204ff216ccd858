#include "pbs/gui/replay_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/station.h"
#include "pbs/gui/replay.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {
namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4, 8, 16, 0};

QString Point(const Json& target) {
  if (!target.is_array() || target.size() != 2 || !target[0].is_number()) return "-";
  return QString("(%1, %2)")
      .arg(target[0].get<double>(), 0, 'f', 2)
      .arg(target[1].get<double>(), 0, 'f', 2);
}

QString Text(const Json& entry, const char* key) {
  if (!entry.is_object()) return "-";
  const auto v = entry.find(key);
  if (v == entry.end() || v->is_null()) return "-";
  return v->is_string() ? QString::fromStdString(v->get<std::string>())
                        : QString::fromStdString(v->dump());
}

/// One line for people: what the re-run decides otherwise than the record.
QString Compare(const Frame& f) {
  if (!f.rerun_decision.is_object() || !f.decision.is_object()) return {};
  const DecisionDiff d = DiffDecisions(f.decision.dump(), f.rerun_decision.dump());
  if (d.empty()) return QObject::tr("Re-run: decides as recorded");
  QStringList parts;
  if (d.game_leaf_changed)
    parts << QObject::tr("game leaf %1 -> %2")
                 .arg(QString::fromStdString(d.game_leaf_recorded),
                      QString::fromStdString(d.game_leaf_fresh));
  if (d.play_changed) parts << QObject::tr("play");
  for (const DecisionDiff::Robot& r : d.robots) {
    QStringList what;
    for (const std::string& c : r.changed) {
      if (c == "target")
        what << QObject::tr("target %1 -> %2")
                    .arg(Point(r.recorded.value("target", Json())),
                         Point(r.fresh.value("target", Json())));
      else if (c == "skill" || c == "player_state")
        what << QObject::tr("%1 %2 -> %3")
                    .arg(c == "skill" ? "skill" : "state", Text(r.recorded, c.c_str()),
                         Text(r.fresh, c.c_str()));
      else
        what << QString::fromStdString(c);
    }
    parts << QObject::tr("robot %1: %2").arg(r.id).arg(what.join(", "));
  }
  for (const std::string& k : d.other_keys) parts << QString::fromStdString(k);
  return QObject::tr("Re-run differs: ") + parts.join("; ");
}

}  // namespace

ReplayBar::ReplayBar(Controller& controller, const ReplaySource& source, QWidget* parent)
    : Tab(controller, parent), source_(source) {
  setObjectName("replay-bar");
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(2);
  auto* row = new QHBoxLayout;
  outer->addLayout(row);
  auto button = [this, row](const QString& text, const char* name, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(name);
    b->setToolTip(tip);
    b->setFocusPolicy(Qt::NoFocus);
    row->addWidget(b);
    return b;
  };
  previous_ = button(tr("|< Event"), "replay-previous-event", tr("Jump to the previous event"));
  play_ = button(tr("Play"), "replay-play", tr("Play / pause the log"));
  step_ = button(tr("Step"), "replay-step", tr("Pause and show the next tick"));
  next_ = button(tr("Event >|"), "replay-next-event",
                 tr("Jump to the next event (goal, RefBox command, robot lost)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("replay-slider");
  slider_->setRange(0, static_cast<int>(source.tick_count() - 1));
  slider_->setFocusPolicy(Qt::NoFocus);
  row->addWidget(slider_, 1);
  position_ = new QLabel(this);
  position_->setObjectName("replay-position");
  position_->setMinimumWidth(
      position_->fontMetrics().horizontalAdvance("tick 000000 / 000000  "
                                                 "0000.00 s / 0000.00 s"));
  row->addWidget(position_);
  entry_ = new QLineEdit(this);
  entry_->setObjectName("replay-seek");
  entry_->setPlaceholderText(tr("tick or 12.5s"));
  entry_->setToolTip(tr("Seek: a tick number, or a log time with an s (Enter)"));
  entry_->setMaximumWidth(110);
  row->addWidget(entry_);
  speed_ = new QComboBox(this);
  speed_->setObjectName("replay-speed");
  speed_->setFocusPolicy(Qt::NoFocus);
  for (double s : kSpeeds) speed_->addItem(s > 0 ? QString("%1x").arg(s) : tr("max"), s);
  speed_->setCurrentIndex(2);
  row->addWidget(speed_);
  rerun_ =
      button(tr("Re-run strategy"), "replay-rerun",
             tr("Re-run the strategy from the start with the weights and trees as they are "
                "now, and compare with what was decided (press again after changing weights)"));
  rerun_->setCheckable(true);

  auto* row2 = new QHBoxLayout;
  outer->addLayout(row2);
  events_ = new QComboBox(this);
  events_->setObjectName("replay-events");
  events_->setFocusPolicy(Qt::NoFocus);
  events_->addItem(tr("%1 events").arg(source.events().size()), -1);
  for (const ReplayEvent& e : source.events())
    events_->addItem(
        QString("%1 s  %2").arg(e.time_s, 0, 'f', 2).arg(QString::fromStdString(e.text)),
        QVariant::fromValue<qlonglong>(e.tick));
  row2->addWidget(events_);
  comparison_ = new QLabel(this);
  comparison_->setObjectName("replay-comparison");
  comparison_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  comparison_->setWordWrap(true);
  row2->addWidget(comparison_, 1);
  note_ = new QLabel(this);
  note_->setObjectName("replay-note");
  note_->setStyleSheet("color: #b05000");
  note_->setWordWrap(true);
  outer->addWidget(note_);
  note_->hide();

  connect(play_, &QPushButton::clicked, this, [this] { SetPlaying(!playing_); });
  connect(step_, &QPushButton::clicked, this, &ReplayBar::StepOnce);
  connect(next_, &QPushButton::clicked, this, &ReplayBar::JumpToNextEvent);
  connect(previous_, &QPushButton::clicked, this, &ReplayBar::JumpToPreviousEvent);
  connect(rerun_, &QPushButton::clicked, this, [this](bool on) { SetRerun(on); });
  connect(speed_, &QComboBox::activated, this,
          [this](int i) { SetSpeed(speed_->itemData(i).toDouble()); });
  connect(events_, &QComboBox::activated, this, [this](int i) {
    const qlonglong tick = events_->itemData(i).toLongLong();
    if (tick >= 0) SeekTo(tick);
  });
  connect(slider_, &QSlider::sliderReleased, this, [this] { SeekTo(slider_->value()); });
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    // Clicks on the groove and keys (not the drag, which seeks on release).
    if (action != QAbstractSlider::SliderMove) SeekTo(slider_->sliderPosition());
  });
  connect(entry_, &QLineEdit::returnPressed, this, &ReplayBar::SeekFromEntry);
  for (int i = 0; i < speed_->count(); ++i)
    if (speed_->itemData(i).toDouble() == controller_.runner().speed()) speed_->setCurrentIndex(i);
  playing_ = !controller_.runner().paused();
  play_->setText(playing_ ? tr("Pause") : tr("Play"));
}

void ReplayBar::SetPlaying(bool playing) {
  playing_ = playing;
  controller_.runner().SetPaused(!playing);
  play_->setText(playing ? tr("Pause") : tr("Play"));
}

void ReplayBar::StepOnce() {
  SetPlaying(false);
  controller_.runner().StepOnce();
}

void ReplayBar::SeekTo(std::int64_t tick) {
  controller_.runner().PostRewind([tick](Source& s) { static_cast<ReplaySource&>(s).Seek(tick); });
}

void ReplayBar::SeekToTime(double time_s) {
  SeekTo(source_.TickAt(time_s));
}

void ReplayBar::SeekFromEntry() {
  QString t = entry_->text().trimmed();
  bool ok = false;
  if (t.endsWith('s')) {
    t.chop(1);
    const double s = t.trimmed().toDouble(&ok);
    if (ok && std::isfinite(s)) {
      SeekToTime(s);
      return;
    }
  } else {
    const qlonglong tick = t.toLongLong(&ok);
    if (ok && tick >= 0 && tick < source_.tick_count()) {
      SeekTo(tick);
      return;
    }
  }
  controller_.Say(tr("seek: expected a tick 0 .. %1 or a log time such as 12.5s, not '%2'")
                      .arg(source_.tick_count() - 1)
                      .arg(entry_->text()));
}

void ReplayBar::JumpToNextEvent() {
  controller_.runner().PostRewind([](Source& s) {
    auto& r = static_cast<ReplaySource&>(s);
    const std::int64_t n = r.NextEvent(r.position());
    if (n < 0) throw Error("no event after this tick");
    r.Seek(n);
  });
}

void ReplayBar::JumpToPreviousEvent() {
  controller_.runner().PostRewind([](Source& s) {
    auto& r = static_cast<ReplaySource&>(s);
    const std::int64_t n = r.PreviousEvent(r.position());
    if (n < 0) throw Error("no event before this tick");
    r.Seek(n);
  });
}

void ReplayBar::SetSpeed(double speed) {
  controller_.runner().SetSpeed(speed);
  for (int i = 0; i < speed_->count(); ++i)
    if (speed_->itemData(i).toDouble() == speed) speed_->setCurrentIndex(i);
}

void ReplayBar::SetRerun(bool on) {
  rerun_->setChecked(on);
  controller_.runner().Post([on](Source& s) { static_cast<ReplaySource&>(s).SetRerun(on); });
}

QString ReplayBar::comparison() const {
  return comparison_->text();
}

void ReplayBar::ShowFrame(const std::shared_ptr<const Frame>& f) {
  if (!f->replay) return;
  const ReplayPosition& p = *f->replay;
  if (!slider_->isSliderDown()) {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(std::max<std::int64_t>(0, p.tick)));
  }
  position_->setText(tr("tick %1 / %2  %3 s / %4 s")
                         .arg(p.tick)
                         .arg(p.tick_count - 1)
                         .arg(f->time_s, 0, 'f', 2)
                         .arg(p.end_s, 0, 'f', 2));
  if (f->finished && playing_) SetPlaying(false);  // the end: paused (a seek back plays on)
  QString c = p.rerun ? Compare(*f) : QString();
  if (p.rerun_stale) c = tr("(weights changed: press Re-run again) ") + c;
  comparison_->setText(c);
  note_->setVisible(!p.note.empty());
  note_->setText(QString::fromStdString(p.note));
}

// --- WindowHost ----------------------------------------------------------------------------

WindowHost::WindowHost(std::unique_ptr<Source> source, WindowOptions options)
    : options_(std::move(options)) {
  Install(std::move(source));
}

WindowHost::~WindowHost() {
  window_.reset();  // before its runner
  runner_.reset();
}

void WindowHost::Install(std::unique_ptr<Source> source) {
  auto* replay = dynamic_cast<ReplaySource*>(source.get());
  runner_ = std::make_unique<Runner>(std::move(source));
  window_ = std::make_unique<MainWindow>(*runner_, options_);
  if (replay) {
    window_->setWindowTitle(
        QObject::tr("PBS base station - replay of %1").arg(QString::fromStdString(replay->path())));
    window_->SetReplayBar(new ReplayBar(window_->controller(), *replay));
  }
  connect(window_.get(), &MainWindow::openLogRequested, this, [this](const QString& path) {
    const std::string error = OpenLog(path.toStdString());
    if (!error.empty()) window_->controller().Say(QString::fromStdString(error));
  });
}

std::string WindowHost::OpenLog(const std::string& path) {
  std::unique_ptr<Source> source;
  try {
    ReplaySourceOptions o;
    o.log_path = path;
    source = std::make_unique<ReplaySource>(o);
  } catch (const std::exception& e) {
    return e.what();
  }
  // The old window closes as F6 does (its worker stops, its log is saved); it and its runner go
  // once the event that asked for this is over.
  const QSize size = window_->size();
  const bool visible = window_->isVisible();
  window_->close();
  MainWindow* old_window = window_.release();
  Runner* old_runner = runner_.release();
  QObject::connect(old_window, &QObject::destroyed, [old_runner] { delete old_runner; });
  old_window->deleteLater();
  Install(std::move(source));
  window_->resize(size);
  if (visible) window_->show();
  runner_->Start();
  return "";
}

}  // namespace pbs::gui
