// The replay bar of the window in replay mode (above the tabs): play / pause, one tick, seek
// (slider, or a tick or time typed in), speed (0.25x .. 16x, or as fast as possible), jump to the
// previous / next event (goal, RefBox command, robot lost), and "Re-run strategy" with a compact
// comparison of what the strategy decides now against what was decided. It only posts Runner
// actions to the ReplaySource (replay.h) and draws the frames; the worker does the work.
//
// WindowHost is what `pbs-gui` shows: one window on one source, replaced by a replay window when
// File > Open log... is chosen (the old window closes as F6 does, saving its own log).
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <string>

#include "pbs/gui/main_window.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;

namespace pbs::gui {

class ReplaySource;

class ReplayBar : public Tab {
  Q_OBJECT
 public:
  /// `source` is the runner's source (the bar reads its constant index: ticks, events).
  ReplayBar(Controller& controller, const ReplaySource& source, QWidget* parent = nullptr);

  void ShowFrame(const std::shared_ptr<const Frame>& frame) override;

  // What the buttons do (tests call them too).
  void SetPlaying(bool playing);
  void StepOnce();
  void SeekTo(std::int64_t tick);
  void SeekToTime(double time_s);
  void JumpToNextEvent();
  void JumpToPreviousEvent();
  /// 0: as fast as possible.
  void SetSpeed(double speed);
  void SetRerun(bool on);
  /// The comparison line as shown ("" while re-run is off).
  QString comparison() const;

 private:
  void SeekFromEntry();

  const ReplaySource& source_;
  QPushButton *play_, *step_, *previous_, *next_, *rerun_;
  QSlider* slider_;
  QLineEdit* entry_;
  QLabel *position_, *comparison_, *note_;
  QComboBox *speed_, *events_;
  bool playing_ = false;
};

/// The one window `pbs-gui` shows, and its runner.
class WindowHost : public QObject {
  Q_OBJECT
 public:
  WindowHost(std::unique_ptr<Source> source, WindowOptions options);
  ~WindowHost() override;
  MainWindow& window() { return *window_; }
  Runner& runner() { return *runner_; }
  /// Replaces the window by a replay of `path` (started, playing at 1x). Returns "" or why the
  /// log cannot be opened; then the running window stays as it was.
  std::string OpenLog(const std::string& path);

 private:
  void Install(std::unique_ptr<Source> source);

  WindowOptions options_;
  std::unique_ptr<Runner> runner_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pbs::gui
