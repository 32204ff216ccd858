// The parts of the window below the tabs: one information box per robot (seed 8.2.2) and the
// status bar (8.2.3). They draw what diagnostics.h makes of a Frame.
#pragma once

#include <QLabel>
#include <QWidget>
#include <array>
#include <memory>

#include "pbs/gui/diagnostics.h"
#include "pbs/gui/source.h"

namespace pbs::gui {

/// One robot's box: colour-coded by its worst item, the selected one highlighted.
class RobotBoxWidget : public QWidget {
  Q_OBJECT
 public:
  explicit RobotBoxWidget(int robot_id, QWidget* parent = nullptr);
  void SetBox(const RobotBox& box, bool selected);
  const RobotBox& box() const { return box_; }
  bool selected() const { return selected_; }
  /// The background the box is painted with now (tests check the colour code).
  QColor background() const;
  QSize sizeHint() const override { return {300, 150}; }

 signals:
  void clicked(int robot_id);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;

 private:
  int robot_id_;
  RobotBox box_;
  bool selected_ = false;
};

/// The colour of a level: white, orange, red, pink.
QColor LevelColor(Level level);

class RobotBoxes : public QWidget {
  Q_OBJECT
 public:
  explicit RobotBoxes(QWidget* parent = nullptr);
  /// Boxes from the frame; returns them (the window turns them into alerts).
  std::vector<RobotBox> Update(const Frame& frame, int selected, const std::string& commit);
  RobotBoxWidget* box(int robot_id) const;

 signals:
  void robotClicked(int robot_id);

 private:
  std::array<RobotBoxWidget*, 5> boxes_{};
};

/// The status bar's contents: tick and loop time, base station CPU and memory, RefBox, network,
/// packet rates, the log, plugin faults (shown, in red, once there is one), date and time.
class StatusLine : public QWidget {
  Q_OBJECT
 public:
  explicit StatusLine(QWidget* parent = nullptr);
  void Update(const Frame& frame);
  void ShowMessage(const QString& message);
  QString text() const;  ///< everything it shows, for tests

 private:
  QLabel* loop_;
  QLabel* machine_;
  QLabel* refbox_;
  QLabel* network_;
  QLabel* log_;
  QLabel* message_;
  QLabel* faults_;
  QLabel* clock_;
  double last_cpu_s_ = -1, last_wall_s_ = 0;
  double cpu_pct_ = 0;
};

}  // namespace pbs::gui
