// The three parts of the Skills tab (F4, seed 8.1.4, Figure 66; Table 8), each a panel that works
// on a Controller by itself (the tab only lays them out beside its field and passes frames,
// keys and markers on):
//   - ManualSkillsPanel: the skill buttons and their keys q w e r a s d f (g gives the robot back
//     to the strategy); a press sends the chosen skill, with arguments from the two markers the
//     selected robot has on the field, in place of the strategy's command until released; and
//     the list of manual commands in force;
//   - DrivePanel: people driving a robot with the Control skill (seed 9.5): the keyboard drives
//     our selected robot or an opponent of the embedded match (arrows move, comma / period
//     turn, space a weak kick, Enter a strong one, from every tab while Drive is on), gamepads
//     (/dev/input/js*, PBS_JOYSTICK_DIR elsewhere) drive opponents 1, 2, ...;
//   - PidPanel: the PID gains of one skill of the selected robot over its debug channel, read,
//     set with trackbars or numbers, and saved on the robot.
// Not for deciding anything: every command simply replaces the strategy's
// (Source::SetManualCommand), and the gains are the robot's.
#pragma once

#include <QWidget>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>

#include "pbs/gui/control.h"
#include "pbs/gui/main_window.h"
#include "pbs/gui/source.h"

class QCheckBox;
class QGridLayout;
class QComboBox;
class QDoubleSpinBox;
class QElapsedTimer;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;
class QAbstractSpinBox;

namespace pbs {
struct LoadedSkill;
}

namespace pbs::gui {

/// The skill id of the release button (g): back to the strategy's command.
inline constexpr int kStrategySkill = -1;

/// The frame with each manually commanded robot's skill drawn as the command it runs (the
/// decision record holds the strategy's, which the manual command replaced). A copy only while
/// some robot is commanded by hand.
std::shared_ptr<const Frame> WithManualSkills(const std::shared_ptr<const Frame>& frame);

/// "Move [2.00, 1.00, 1.00]": a command for people, its skill named by the frame's skills.
QString DescribeCommand(const sdk::SkillCommand& command, const Frame* frame);

class ManualSkillsPanel : public QWidget {
 public:
  ManualSkillsPanel(Controller& controller, QWidget* parent = nullptr);

  /// Marker `index` (0 pink, 1 brown) of robot `robot_id` moved (nullopt: cleared).
  void SetMarker(int robot_id, int index, std::optional<sdk::Vec2> at);
  std::optional<sdk::Vec2> marker(int robot_id, int index) const;
  /// The selected robot changed: show its markers.
  void ShowMarkers();
  /// q w e r a s d f g: true when `key` is one of them (and it was pressed).
  bool HandleKey(int key);
  /// Sends `skill` (or kStrategySkill) to the selected robot, or says why it cannot.
  void Press(int skill);
  /// The manual commands in force (and who people drive).
  void ShowFrame(const Frame& frame);
  void SetDrivenOpponents(const std::set<int>& ids);
  /// A line for people in the panel and the status bar.
  void Say(const QString& text);

  /// Called with our robot's id before a skill button sends it a command (the tab stops
  /// driving that robot then).
  std::function<void(int robot_id)> on_press;
  /// Called when "Clear markers" cleared robot `robot_id`'s markers.
  std::function<void(int robot_id)> on_markers_cleared;
  /// Number fields that take the skill keys (the PID panel's too): only a click gives them the
  /// focus, and a skill key typed into one still chooses the skill.
  void TakeSkillKeys(QAbstractSpinBox* box);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Marks {
    std::optional<sdk::Vec2> m[2];
  };
  std::optional<sdk::SkillCommand> Build(int skill, int id, QString& why) const;
  /// The command of a team's own skill from its declaration: each point from a marker, in
  /// order; every other argument 0, within its range.
  std::optional<sdk::SkillCommand> BuildDeclared(const LoadedSkill& skill, int id,
                                                 QString& why) const;
  /// A button for each loaded skill beyond Table 4's (a team's own plugins), from its
  /// declaration; rebuilt when the source's skills change.
  void ShowOwnSkills(const std::shared_ptr<const SkillRegistry>& skills);
  void ShowManual();

  Controller& controller_;
  QCheckBox *slow_, *shoot_, *lob_;
  QDoubleSpinBox* cover_a_;
  QLabel *markers_, *message_, *manual_;
  QGridLayout* own_skills_;
  std::shared_ptr<const SkillRegistry> own_skills_shown_;
  std::array<Marks, 5> marks_{};
  std::set<int> driven_opponents_;
  std::set<const QObject*> spin_boxes_;
};

class DrivePanel : public QWidget {
 public:
  DrivePanel(Controller& controller, QWidget* parent = nullptr);
  ~DrivePanel() override;

  /// Stops a person driving our robot `robot_id` (a skill button sent it something else).
  void StopDrivingOurRobot(int robot_id);
  /// Who people drive now: opponents' ids.
  const std::set<int>& driven_opponents() const { return driven_opponents_; }

  /// Called whenever driven_opponents() changes, and with each line for people.
  std::function<void(const std::set<int>&)> on_driven_changed;
  std::function<void(const QString&)> say;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Pad {
    std::unique_ptr<Joystick> joystick;
    ControlDriver driver;
    std::optional<sdk::SkillCommand> last;
  };
  void StartDrive();
  void StopDrive();
  void StartPads();
  void StopPads();
  /// One tick of every person driving: the held keys and the gamepads become Control commands;
  /// a command goes out only when it changed (it stays in force until replaced).
  void DriveTick(std::optional<double> dt = std::nullopt);
  void Send(int team, int id, std::optional<sdk::SkillCommand> command);
  void Changed();
  void Tell(const QString& text);

  Controller& controller_;
  QComboBox* target_;
  QPushButton* drive_;
  QCheckBox* gamepads_;
  QLabel *driving_, *pads_;
  QTimer* timer_;
  std::unique_ptr<QElapsedTimer> clock_;
  bool filtering_ = false;
  DriveKeys keys_;
  std::optional<ControlDriver> driver_;
  std::optional<sdk::SkillCommand> last_key_command_;
  std::vector<Pad> pads_list_;
  std::array<int, 5> pad_of_{-1, -1, -1, -1, -1};  // opponent id - 1 -> index into pads_list_
  std::set<int> driven_opponents_;
};

class PidPanel : public QWidget {
 public:
  /// `skill_keys` makes its number fields take the skill keys (ManualSkillsPanel::TakeSkillKeys).
  PidPanel(Controller& controller, std::function<void(QAbstractSpinBox*)> skill_keys,
           QWidget* parent = nullptr);

  /// The robot's gains and requests as the frame has them.
  void ShowFrame(const Frame& frame);
  /// The selected robot changed: its gains are not the shown ones.
  void Forget();

  /// Called with each line for people.
  std::function<void(const QString&)> say;

 private:
  static constexpr std::size_t kGains = std::tuple_size_v<SkillGains>;
  int Skill() const;
  void EnableGains(bool on);
  void SetSlider(std::size_t k, double value);
  void SendGains();

  Controller& controller_;
  QComboBox* skill_;
  QLabel* status_;
  std::array<QSlider*, kGains> sliders_{};
  std::array<QDoubleSpinBox*, kGains> values_{};
  std::optional<SkillGains> loaded_;  // the gains shown, as the robot last had them
};

}  // namespace pbs::gui
