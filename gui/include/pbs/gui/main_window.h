// The base station window (seed chapter 8): the tabs (F1 Game + RefBox, F2 Strategy, F3 Heat
// Maps, F4 Skills, F5 Plots, F7 Vision), one information box per robot below them, the status bar,
// and the spoken alerts. It takes the newest Frame from the Runner on its own timer (at least the
// robots' 25 Hz) and hands it to the visible tab only; what the user does goes back to the
// Source as Runner actions. Keyboard (Table 8): F1-F5 and F7 tabs, 1-5 select a robot, F12 resets
// communication, F6 or Esc closes and saves the log; the Skills tab adds q w e r a s d f.
#pragma once

#include <QMainWindow>
#include <memory>
#include <string>
#include <vector>

#include "pbs/gui/diagnostics.h"
#include "pbs/gui/runner.h"

class QTabWidget;
class QLabel;
class QCheckBox;
class QTimer;
class QTextToSpeech;

namespace pbs::gui {

class RobotBoxes;
class StatusLine;

/// What every tab shares: the runner, the selected robot, the newest frame.
class Controller : public QObject {
  Q_OBJECT
 public:
  explicit Controller(Runner& runner, QObject* parent = nullptr);
  Runner& runner() { return runner_; }
  int selected_robot() const { return selected_; }
  void SelectRobot(int id);
  /// Queues an action for the source; an error it throws is shown in the status bar.
  void Post(Runner::Action action) { runner_.Post(std::move(action)); }
  std::shared_ptr<const Frame> frame() const { return frame_; }
  void SetFrame(std::shared_ptr<const Frame> frame) { frame_ = std::move(frame); }
  /// Shows a message in the status bar (errors of actions, results of saves).
  void Say(const QString& message) { emit messagePosted(message); }

 signals:
  void selectionChanged(int robot_id);
  void messagePosted(const QString& message);

 private:
  Runner& runner_;
  int selected_ = 1;
  std::shared_ptr<const Frame> frame_;
};

/// One tab: draws the frames it is given while visible.
class Tab : public QWidget {
  Q_OBJECT
 public:
  Tab(Controller& controller, QWidget* parent = nullptr)
      : QWidget(parent), controller_(controller) {}
  /// The newest frame, while this tab is the visible one.
  virtual void ShowFrame(const std::shared_ptr<const Frame>& frame) = 0;
  /// Every new frame, whether the tab is visible or not (the Plots tab keeps its history so).
  /// Keep it cheap: it runs at the frame rate for every tab.
  virtual void Collect(const Frame& frame) { (void)frame; }
  /// What the tab needs computed (the Heat Maps tab asks for the map).
  virtual void AdjustView(ViewRequest& view) const { (void)view; }
  /// Waits, handling events, up to `timeout_ms` for what the tab shows that arrives on its
  /// own (the Vision tab's pictures); screenshots call it. Most tabs have nothing to wait for.
  virtual void WaitForContent(int timeout_ms) { (void)timeout_ms; }
  /// A key the window did not take (the Skills tab's q w e r a s d f). True when used.
  virtual bool HandleKey(int key) {
    (void)key;
    return false;
  }

 protected:
  Controller& controller_;
};

struct WindowOptions {
  std::string expected_commit;  ///< the robots' code version ("" : the robots' majority)
  bool speech = true;           ///< spoken alerts (a mute switch is in the window)
  int refresh_hz = 30;          ///< repaint rate (>= the robots' 25 Hz)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(Runner& runner, WindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Takes the newest frame and shows it now (the timer does this; tests call it).
  void Pump();
  QTabWidget* tabs() const { return tabs_; }
  Tab* tab(const QString& name) const;
  RobotBoxes* boxes() const { return boxes_; }
  StatusLine* status_line() const { return status_; }
  Controller& controller() { return controller_; }
  /// The alerts said (or, muted, only shown) so far, oldest first.
  const std::vector<Alert>& alerts() const { return alerts_; }
  /// The sentences handed to the speech engine (not muted), oldest first.
  const std::vector<std::string>& spoken() const { return spoken_; }
  /// The speech engine in use ("" without speech).
  QString speech_engine() const;
  bool muted() const;
  void SetMuted(bool muted);
  /// Replay mode: `bar` (replay_bar.h) goes above the tabs and is shown every frame.
  void SetReplayBar(Tab* bar);
  Tab* replay_bar() const { return bar_; }

 signals:
  /// File > Open log...: the user chose a log to replay in place of the running source.
  void openLogRequested(const QString& path);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void AddTab(Tab* tab, const QString& title);
  void UpdateView();
  void SpeakAlerts(const std::vector<RobotBox>& boxes, const Frame& frame);

  Controller controller_;
  WindowOptions options_;
  QTabWidget* tabs_ = nullptr;
  Tab* bar_ = nullptr;
  RobotBoxes* boxes_ = nullptr;
  StatusLine* status_ = nullptr;
  QCheckBox* mute_ = nullptr;
  QTimer* timer_ = nullptr;
  QTextToSpeech* speech_ = nullptr;
  AlertTracker tracker_;
  std::vector<Alert> alerts_;
  std::vector<std::string> spoken_;
  std::uint64_t shown_serial_ = 0;
  bool closing_ = false;
};

}  // namespace pbs::gui
