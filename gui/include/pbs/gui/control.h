// People driving robots with the Control skill (skill 7; seed 9.5 "Against Humans"): what a
// person holds down (keys, or a gamepad's sticks and buttons) becomes, every GUI tick, one
// Control command (D_x, D_y displacement, Ori heading, P/K kick) for the robot they drive, ours or
// an opponent in the embedded simulator. The Linux joystick interface (/dev/input/js*, struct
// js_event) is read here too, non-blocking, so the Skills tab only polls.
// No Qt: the key codes are the tab's business; this is the state -> command mapping and the
// js_event parser, tested without a window or a gamepad. Not for deciding anything for the
// strategy: a driven robot's command simply replaces the strategy's (Source::SetManualCommand).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pbs/sdk/skill.h"

namespace pbs::gui {

/// What a person asks of the robot they drive, now. Directions are those of the field as drawn
/// (our frame: +x towards their goal, to the right; +y up), whatever team the robot is in.
struct ControlInput {
  double move_x = 0;  ///< -1..1
  double move_y = 0;  ///< -1..1
  double turn = 0;    ///< -1..1, positive counter-clockwise
  int kick = 0;       ///< 0 none, 1 weak (a pass), 2 strong (a shot): the Control skill's P/K
  friend bool operator==(const ControlInput&, const ControlInput&) = default;
};

/// How strongly input drives the robot.
struct ControlTuning {
  /// D of a full stick or a held arrow key. The skill drives at min(2 |D|, max_speed_m_s)
  /// (2 m/s by default), so 1 m asks for the skill's top speed.
  double displacement_m = 1.0;
  /// How fast the heading the robot is asked to hold turns with a full turn input.
  double turn_rate_rad_s = 3.0;
  /// Stick deflections below this (of full scale) count as zero (worn sticks do not rest at 0).
  double deadzone = 0.15;
};

/// The Control command for `input` with the robot asked to hold `heading_rad` (our frame).
/// Team 1 plays in its own frame (turned by pi), so its command is turned too: the robot still
/// moves the way the person pushed on the screen.
sdk::SkillCommand ControlCommand(const ControlInput& input, double heading_rad, int team,
                                 const ControlTuning& tuning = {});

/// One driven robot: the heading it is asked to hold (integrated from the turn input) and the
/// command of each tick.
class ControlDriver {
 public:
  /// `heading_rad`: where the robot faces now (our frame), so starting to drive does not spin it.
  ControlDriver(int team, int robot_id, double heading_rad, ControlTuning tuning = {});
  /// The command after `dt_s` seconds of `input` (dt_s is clamped to 0..0.2 s, so a stalled
  /// GUI does not make the heading jump).
  sdk::SkillCommand Step(const ControlInput& input, double dt_s);
  int team() const { return team_; }
  int robot_id() const { return robot_id_; }
  double heading_rad() const { return heading_rad_; }

 private:
  int team_, robot_id_;
  double heading_rad_;
  ControlTuning tuning_;
};

/// The keys a person drives with (the tab maps key codes onto these; see skills_tab.cpp for
/// which key is which). Two opposite keys held cancel.
enum class DriveKey : std::uint8_t {
  kUp,
  kDown,
  kLeft,
  kRight,
  kTurnLeft,
  kTurnRight,
  kWeakKick,
  kStrongKick
};

/// Which drive keys are held.
class DriveKeys {
 public:
  void Set(DriveKey key, bool down);
  bool down(DriveKey key) const;
  void Clear() { bits_ = 0; }
  bool any() const { return bits_ != 0; }
  /// Held keys as input: a diagonal is as fast as a straight line (the move is normalised).
  ControlInput Input() const;

 private:
  std::uint16_t bits_ = 0;
};

/// A gamepad's state as the joystick interface reports it: axes scaled to -1..1 (the driver's
/// -32767..32767), buttons held or not.
struct JoystickState {
  std::vector<double> axes;
  std::vector<bool> buttons;
  double axis(std::size_t i) const { return i < axes.size() ? axes[i] : 0; }
  bool button(std::size_t i) const { return i < buttons.size() && buttons[i]; }
};

/// Which axis and button does what. The defaults fit the Linux xpad and hid-sony drivers (and most
/// pads in XInput mode): left stick moves, right stick x turns, shoulder buttons turn too,
/// A / cross passes, B / circle shoots.
struct GamepadMapping {
  std::size_t move_x_axis = 0;
  std::size_t move_y_axis = 1;  ///< the joystick interface's y grows downwards
  std::size_t turn_axis = 3;
  std::size_t turn_left_button = 4;
  std::size_t turn_right_button = 5;
  std::size_t weak_kick_button = 0;
  std::size_t strong_kick_button = 1;
};

/// A gamepad's state as input (deadzone applied; the stick's y turned to the field's up).
ControlInput GamepadInput(const JoystickState& state, const GamepadMapping& mapping = {},
                          double deadzone = ControlTuning{}.deadzone);

/// Parses the byte stream of the joystick interface: 8-byte js_event records (time, value,
/// type, number; the host's byte order). Records may arrive split across reads; a record of an
/// unknown type, or with an axis number beyond the interface's limit, is dropped and counted
/// (never a crash).
class JsEventParser {
 public:
  static constexpr std::size_t kRecordBytes = 8;
  static constexpr std::size_t kMaxAxes = 64;  ///< ABS_CNT (a record's number is 8 bits)
  /// Takes bytes; returns how many whole records it applied.
  std::size_t Feed(std::span<const std::uint8_t> bytes);
  const JoystickState& state() const { return state_; }
  std::uint64_t records() const { return records_; }
  std::uint64_t dropped() const { return dropped_; }
  /// Why the last record was dropped ("" when none was).
  const std::string& last_drop() const { return last_drop_; }

 private:
  void Apply(const std::uint8_t* record);
  JoystickState state_;
  std::uint8_t pending_[kRecordBytes] = {};
  std::size_t pending_size_ = 0;
  std::uint64_t records_ = 0, dropped_ = 0;
  std::string last_drop_;
};

/// One gamepad on the joystick interface, read without blocking.
class Joystick {
 public:
  /// Opens `path` (/dev/input/jsN, or any file or FIFO of js_event records) read-only and
  /// non-blocking. Throws pbs::Error "cannot open PATH: REASON".
  explicit Joystick(std::string path);
  /// Takes an open descriptor (a pipe in tests); made non-blocking. `name` says what it is.
  Joystick(int fd, std::string name);
  ~Joystick();
  Joystick(const Joystick&) = delete;
  Joystick& operator=(const Joystick&) = delete;

  /// Reads everything that has arrived; returns how many records it applied. An unplugged pad
  /// (ENODEV) or a closed stream (end of file) leaves it disconnected with error() saying so.
  std::size_t Poll();
  const JoystickState& state() const { return parser_.state(); }
  const JsEventParser& parser() const { return parser_; }
  bool connected() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  /// The device's name (JSIOCGNAME), or "" when it is not a joystick device.
  const std::string& name() const { return name_; }
  const std::string& error() const { return error_; }
  int fd() const { return fd_; }

 private:
  void Close(const std::string& why);
  std::string path_, name_, error_;
  int fd_ = -1;
  JsEventParser parser_;
};

/// The joystick devices in `dir` (js0, js1, ... in number order): the order gamepads are given
/// to the opponent robots.
std::vector<std::string> FindJoysticks(const std::string& dir = "/dev/input");

}  // namespace pbs::gui
