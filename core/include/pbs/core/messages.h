// The plain messages that cross the robot link: what a robot reports (seed Table 2 game
// information and Table 3 diagnostics) and what the base station sends back (a skill with seven
// arguments, the PID messages of the debug channel). Codecs turn them into bytes and back; the
// recorder logs them; the simulator produces and consumes them. Not for the fused world model
// (sdk::World) nor for decisions.
//
// Units: metres, radians, seconds. Relative detections are in the reporting robot's frame:
// x forward, y to its left. The absolute position of a detection is
// pose.position() + Rotate(relative, pose.theta).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/skill.h"

namespace pbs {

/// The ball as one robot sees it.
struct BallDetection {
  bool seen = false;
  sdk::Vec2 relative;       ///< robot frame, m
  double confidence = 0;    ///< 0..1 (0 = not seen)
  bool held = false;        ///< the dribbler holds it
  int dribbler_status = 3;  ///< raw dribbler state (lar-text: 1..2 held, 3+ no ball)
};

/// Another robot (teammate or opponent) one robot sees.
struct SeenRobot {
  sdk::Vec2 relative;  ///< robot frame, m
  double confidence = 1;
};

/// Seed Table 3, plus what the lar-text datagram carries beyond it.
struct Diagnostics {
  double battery_pct = 100;     ///< main battery: the 24 V pack that drives the robot
  double battery12_pct = 100;   ///< 12 V pack (the seed's robots: the cameras')
  double qc1_pct = 100;         ///< comms quality ESP32 <-> PC
  double qcomni_pct = 100;      ///< comms quality omni camera
  double capacitor_pct = 0;     ///< kick capacitors charge
  double compass_deg = 0;       ///< CMPS14 bearing, 0..360
  double linear_velocity = 0;   ///< 0..100 applied to the motors
  double angular_velocity = 0;  ///< 0..100
  double direction_deg = 0;     ///< movement direction, 0..360
  double dribbler_velocity_right = 0;
  double dribbler_velocity_left = 0;
  double dribbler_distance_right_mm = 0;
  double dribbler_distance_left_mm = 0;
  double motor_temperature_c = 0;  ///< motor board (OMNI) temperature
  int buttons = 0;                 ///< ESP32 buttons, 0..7
  double cpu_pct = 0;
  double cpu_temperature_c = 0;
  double gpu_pct = 0;
  double gpu_temperature_c = 0;
  double pc_battery_pct = 100;
  bool pc_discharging = false;
  double loop_ms = 0;  ///< main code loop time
  /// The robot's code version as it names it: 7 hex digits from a git checkout; lar-text robots
  /// may send any short text ("2f2fLG" from the seed's Webots controller, "" from a robot started
  /// outside a checkout). Compared as text.
  std::string commit = "0000000";
  /// The seed's dtComms: on their Go robot the time between its last two reports to the base
  /// station (the first report says 9.2e12, Go's saturated time since its zero time).
  double since_command_ms = 0;
};

/// One robot's report (robot -> base station, 25 Hz).
struct RobotReport {
  int robot_id = 0;
  std::uint32_t sequence = 0;  ///< message id (lar-text: 1..127 then 0)
  double time_s = 0;           ///< when the base station received it (set by the link)
  sdk::Pose pose;              ///< self localisation, absolute
  /// False when the robot does not know where it is (lar-text: an empty team group, sent before
  /// its vision runs); the link then fills in the last pose it had from this robot, if any.
  bool has_pose = true;
  BallDetection ball;
  std::vector<SeenRobot> teammates;
  std::vector<SeenRobot> opponents;
  /// False when this datagram left the diagnostics out (the native codec lets a robot send them
  /// at a lower rate than the game information); the link then fills in the last ones it had.
  bool has_diagnostics = true;
  Diagnostics diagnostics;
};

/// A skill command (base station -> robot).
struct RobotCommand {
  int robot_id = 0;
  std::uint32_t sequence = 0;
  sdk::SkillCommand command;
  /// lar-text packs the field side (bit 1) and the shirt colour (bit 0) in its last element.
  int side = 0;
  int shirt = 0;
};

/// Eleven PID gains of one skill (seed 5.2.2).
using SkillGains = std::array<double, 11>;

/// The debug channel (base station <-> robot): read all gains, set one skill's, save, and the
/// robot's answers.
struct PidMessage {
  enum class Type : std::uint8_t { kGet, kSet, kSave, kGains, kAck };
  Type type = Type::kGet;
  int robot_id = 0;
  int skill = 0;                          ///< 1..7 (Move .. Control) for kSet / kAck
  SkillGains gains{};                     ///< kSet, kAck
  std::array<SkillGains, 7> all_gains{};  ///< kGains
};

}  // namespace pbs
