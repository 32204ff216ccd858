// The simulated world as a team of robots for someone else's base station: the world, both
// teams' perception and robot-side skills, the opponent team driven in-process (a baseline),
// and optionally the automatic referee. Our team's (team 0's) reports come out as plain
// RobotReports and its commands go in as SkillCommands; the `sim` backend plugin puts a codec
// around them, `pbs sim` puts UDP sockets (RobotSide) around them. Not for a whole match with
// our strategy in the loop (match.h).
#pragma once

#include <memory>
#include <vector>

#include "pbs/core/messages.h"
#include "pbs/sim/match.h"
#include "pbs/sim/referee.h"
#include "pbs/sim/robot_runner.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

class CameraFeed;

/// The baselines' commands for `team` on the true state (they are yardsticks, not strategies):
/// the ball chaser Attacks with everyone and shoots at the goal when holding; the static team
/// Stops. With `playing` false (play stopped by the referee) both stand still. kPbs is refused;
/// the rule teams (zone, press) keep memory and are objects (opponents.h).
void BaselineCommands(OpponentKind kind, const SimState& state, const SimConfig& config, int team,
                      bool playing, SimRobotRunner& runner);

struct SimSessionOptions {
  std::uint32_t seed = 1;
  OpponentKind opponent = OpponentKind::kBallChaser;  ///< any but kPbs
  bool referee = false;  ///< the automatic referee restarts play (its calls go to referee_calls)
  RefereeConfig referee_config;
  bool perception_noise = true;
  /// Our team's simulated cameras (camera.h) get the moment after every Advance(). Not owned;
  /// may be null.
  CameraFeed* cameras = nullptr;
};

class SimSession {
 public:
  /// Our robots run `ours` (pbs/sim/robot_runner.h's LoadSkills, with the strategy config's
  /// parameters), the opponent's `theirs` (null: `ours`). Throws pbs::Error for opponent kPbs (a
  /// strategy cannot run inside the robots' side).
  SimSession(const SimSessionOptions& options, std::shared_ptr<const SkillRegistry> ours,
             std::shared_ptr<const SkillRegistry> theirs = nullptr);
  ~SimSession();

  /// Runs the world for `duration_s` (whole physics steps, the opponent re-commanded at 25 Hz);
  /// team 0's reports sent on the way are appended to `reports` (report.time_s: sim time).
  void Advance(double duration_s, std::vector<RobotReport>& reports);
  /// A command for our robot `id` (1..5), in our team's frame. Throws for an unknown robot.
  void SetCommand(int id, const sdk::SkillCommand& command);

  const SimState& state() const;
  double now_s() const;
  /// What the referee called since the last call of this (empty without a referee).
  std::vector<RefereeCall> TakeRefereeCalls();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::sim
