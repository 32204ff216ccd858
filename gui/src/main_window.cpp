#include "pbs/gui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QFileDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QShortcut>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextToSpeech>
#include <QTimer>
#include <QVBoxLayout>

#include "pbs/gui/tabs.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {

Controller::Controller(Runner& runner, QObject* parent) : QObject(parent), runner_(runner) {}

void Controller::SelectRobot(int id) {
  if (id < 1 || id > 5 || id == selected_) return;
  selected_ = id;
  emit selectionChanged(id);
}

MainWindow::MainWindow(Runner& runner, WindowOptions options, QWidget* parent)
    : QMainWindow(parent), controller_(runner), options_(std::move(options)) {
  setWindowTitle("PBS base station");
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->setSpacing(4);
  tabs_ = new QTabWidget(central);
  tabs_->setFocusPolicy(Qt::NoFocus);
  layout->addWidget(tabs_, 1);
  boxes_ = new RobotBoxes(central);
  layout->addWidget(boxes_, 0);
  setCentralWidget(central);

  status_ = new StatusLine(this);
  statusBar()->addWidget(status_, 1);
  mute_ = new QCheckBox(tr("Mute"), this);
  mute_->setToolTip(tr("Spoken alerts off"));
  mute_->setFocusPolicy(Qt::NoFocus);
  statusBar()->addPermanentWidget(mute_);

  AddTab(MakeGameTab(controller_), tr("F1 Game + RefBox"));
  AddTab(MakeStrategyTab(controller_), tr("F2 Strategy"));
  AddTab(MakeHeatMapTab(controller_), tr("F3 Heat Maps"));
  AddTab(MakeSkillsTab(controller_), tr("F4 Skills"));
  AddTab(MakePlotsTab(controller_), tr("F5 Plots"));
  AddTab(MakeVisionTab(controller_), tr("F7 Vision"));  // F6 closes the window (Table 8)

  connect(boxes_, &RobotBoxes::robotClicked, &controller_, &Controller::SelectRobot);
  connect(&controller_, &Controller::selectionChanged, this, [this] {
    UpdateView();
    shown_serial_ = 0;  // redraw with the new selection at once
    Pump();
  });
  connect(&controller_, &Controller::messagePosted, status_, &StatusLine::ShowMessage);
  connect(tabs_, &QTabWidget::currentChanged, this, [this] {
    UpdateView();
    shown_serial_ = 0;
    Pump();
  });

  // Table 8, as window shortcuts: they work whatever widget has the focus (a text field still
  // gets the digits it takes).
  auto shortcut = [this](QKeySequence key, auto fn) {
    auto* s = new QShortcut(key, this);
    s->setContext(Qt::WindowShortcut);
    connect(s, &QShortcut::activated, this, fn);
  };
  for (int i = 0; i < 5; ++i) {
    shortcut(QKeySequence(Qt::Key_F1 + i), [this, i] {
      if (i < tabs_->count()) tabs_->setCurrentIndex(i);
    });
    shortcut(QKeySequence(Qt::Key_1 + i), [this, i] { controller_.SelectRobot(i + 1); });
  }
  shortcut(QKeySequence(Qt::Key_F7), [this] {
    if (Tab* t = tab("Vision")) tabs_->setCurrentWidget(t);
  });
  // The rest of Table 8 as menu actions, so the mouse reaches them too.
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("Open log..."));
  open->setObjectName("open-log");
  connect(open, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Replay a match log"), QString(),
                                                      tr("PBS logs (*.pbslog);;All files (*)"));
    if (!path.isEmpty()) emit openLogRequested(path);
  });
  QAction* quit = file->addAction(tr("Close and save the log"));
  quit->setObjectName("close-save");
  quit->setShortcuts({QKeySequence(Qt::Key_F6), QKeySequence(Qt::Key_Escape)});
  connect(quit, &QAction::triggered, this, [this] { close(); });
  QMenu* station = menuBar()->addMenu(tr("&Station"));
  QAction* reset = station->addAction(tr("Reset communication"));
  reset->setObjectName("reset-communication");
  reset->setShortcut(QKeySequence(Qt::Key_F12));
  connect(reset, &QAction::triggered, this, [this] {
    controller_.Post([](Source& s) { s.ResetCommunication(); });
    status_->ShowMessage(tr("communication reset"));
  });
  for (QAction* a : {quit, reset}) {
    a->setShortcutContext(Qt::WindowShortcut);
    addAction(a);  // the keys work while the menu bar is hidden or a tab has the focus
  }

  if (options_.speech) {
    // The first engine Qt finds (flite, from qt6-speech-flite-plugin). Without one, or without
    // an audio device, nothing is heard; the alerts are still shown in the status bar.
    speech_ = new QTextToSpeech(this);
  }
  UpdateView();
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &MainWindow::Pump);
  timer_->start(1000 / std::max(25, options_.refresh_hz));
}

MainWindow::~MainWindow() = default;

void MainWindow::AddTab(Tab* tab, const QString& title) {
  tab->setParent(tabs_);
  tabs_->addTab(tab, title);
}

Tab* MainWindow::tab(const QString& name) const {
  for (int i = 0; i < tabs_->count(); ++i)
    if (tabs_->tabText(i).contains(name)) return static_cast<Tab*>(tabs_->widget(i));
  return nullptr;
}

void MainWindow::SetReplayBar(Tab* bar) {
  bar_ = bar;
  static_cast<QVBoxLayout*>(centralWidget()->layout())->insertWidget(0, bar, 0);
  shown_serial_ = 0;
}

QString MainWindow::speech_engine() const {
  return speech_ ? speech_->engine() : QString();
}

bool MainWindow::muted() const {
  return mute_->isChecked();
}

void MainWindow::SetMuted(bool muted) {
  mute_->setChecked(muted);
}

void MainWindow::UpdateView() {
  ViewRequest v;
  v.selected_robot = controller_.selected_robot();
  if (auto* t = static_cast<Tab*>(tabs_->currentWidget())) t->AdjustView(v);
  controller_.runner().SetView(v);
}

void MainWindow::Pump() {
  for (const std::string& e : controller_.runner().TakeErrors())
    status_->ShowMessage(QString::fromStdString(e));
  std::shared_ptr<const Frame> f = controller_.runner().frame();
  if (!f || f->serial == shown_serial_) return;
  shown_serial_ = f->serial;
  controller_.SetFrame(f);
  for (int i = 0; i < tabs_->count(); ++i) static_cast<Tab*>(tabs_->widget(i))->Collect(*f);
  if (auto* t = static_cast<Tab*>(tabs_->currentWidget())) t->ShowFrame(f);
  if (bar_) bar_->ShowFrame(f);
  const std::vector<RobotBox> boxes =
      boxes_->Update(*f, controller_.selected_robot(), options_.expected_commit);
  status_->Update(*f);
  SpeakAlerts(boxes, *f);
}

void MainWindow::SpeakAlerts(const std::vector<RobotBox>& boxes, const Frame& frame) {
  // The base station is slow when its tick takes longer than the robots' period.
  const bool slow = frame.source != "replay" && frame.tick_us > 40000;
  for (Alert& a : tracker_.Update(boxes, slow)) {
    status_->ShowMessage(QString::fromStdString(a.sentence));
    if (speech_ && !mute_->isChecked()) {
      speech_->say(QString::fromStdString(a.sentence));
      spoken_.push_back(a.sentence);
    }
    alerts_.push_back(std::move(a));
  }
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
  // Keys no shortcut took go to the visible tab (the Skills tab's q w e r a s d f).
  if (auto* t = static_cast<Tab*>(tabs_->currentWidget()); t && t->HandleKey(event->key())) return;
  QMainWindow::keyPressEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!closing_) {
    closing_ = true;
    // The worker stops before the log is flushed, so the last tick is in it.
    Runner& runner = controller_.runner();
    runner.Stop();
    const std::string path = runner.source().CloseLog();
    if (!path.empty()) std::fprintf(stderr, "pbs-gui: log saved to %s\n", path.c_str());
  }
  event->accept();
}

}  // namespace pbs::gui
