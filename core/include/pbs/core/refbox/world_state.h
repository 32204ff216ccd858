// The world state a base station sends back to the RefBox (protocols/msl-refbox.md: type
// "worldstate", at 10 Hz or more, floats with 3 decimals): building it from the world model plus
// what the strategy intends per robot, checking one (what the emulator does with every message
// it receives), and the send schedule the client keeps. Not for the RefBox's commands
// (refbox/protocol.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "pbs/sdk/world.h"

namespace pbs::refbox {

/// What the strategy intends for one robot, beyond what the world model knows.
struct RobotIntent {
  int id = 0;
  sdk::Pose target;        ///< where it is going (targetPose); its pose when absent
  std::string intention;   ///< a few words: "Kick", "Cover 3", ...
  double omega_rad_s = 0;  ///< angular velocity (the world model keeps only linear velocity)
  double battery_pct = 0;  ///< batteryLevel; 0 when the robot has not reported it
};

/// Everything one world-state message says.
struct WorldStateInput {
  std::string team_name = "PBS";
  std::string intention;            ///< the team's intention (the active play, the game state)
  sdk::World world;                 ///< robots, ball (sent when known), opponents (as obstacles)
  std::vector<RobotIntent> robots;  ///< by id; a robot of world.team without one has target = pose
  double obstacle_radius_m = 0.25;  ///< MSL robots are at most 52 cm wide
};

/// The message's JSON text (no NUL), every float with exactly three decimals. `age_ms` is the
/// age of the data when sent.
std::string BuildWorldStateMessage(const WorldStateInput& input, double age_ms);

/// "" when `text` is a valid world state with every required field of the right type; else the
/// first problem: "/robots/0/pose: expected an array of 3 numbers, got an array of 2".
std::string ValidateWorldState(std::string_view text);

/// When the next world state is due. Runs on any clock (seconds), so it can be tested without
/// waiting: the client drives it with the steady clock.
///
/// @code
///   SendSchedule schedule(0.08);
///   if (schedule.Due(now_s)) Send(...);  // at most one send per period, none skipped
/// @endcode
class SendSchedule {
 public:
  explicit SendSchedule(double period_s) : period_s_(period_s) {}

  /// True when a message is due at `now_s` (the first call always is); moves the deadline one
  /// period on. A caller that woke late catches up with one message, not a burst.
  bool Due(double now_s);
  /// When the next message is due (valid after the first Due()).
  double next_s() const { return next_s_; }
  double period_s() const { return period_s_; }
  /// The next call of Due() is due whatever the time (a new connection).
  void Restart() { started_ = false; }

 private:
  double period_s_;
  double next_s_ = 0;
  bool started_ = false;
};

}  // namespace pbs::refbox
