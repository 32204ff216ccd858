// Robots as the base station sees them: each simulated robot looks at the world 25 times a
// second like a camera would (15 m range, distance-dependent Gaussian noise, occasional misses,
// a confidence) and produces the pbs::RobotReport of the robot link (seed Tables 2 and 3, with
// simulated diagnostics), plus the sdk::RobotView its own skills run on.
//
// Frames: each team sees the field in its own frame, where it defends the goal at negative x
// (team 0's frame is the world frame, team 1's is turned by pi). So the same strategy can play
// either side unchanged. Relative detections are in the robot frame (x forward, y left), as in
// messages.h. Not for the physics (pbs/sim/sim_world.h) nor for encoding (the codecs in core).
//
// @code
//   pbs::sim::Perception eyes(pbs::sim::PerceptionConfig{}, world.config(), /*seed=*/7);
//   std::vector<pbs::sim::SimReport> reports;
//   world.Step(world.config().step_s);
//   eyes.Update(world.State(), reports);  // reports of the robots whose frame was due
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "pbs/core/messages.h"
#include "pbs/sdk/world.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

/// The camera and diagnostics model. Distances in metres, probabilities in [0, 1].
struct PerceptionConfig {
  double range_m = 15;              ///< nothing farther is seen
  double rate_hz = 25;              ///< reports per second per robot
  bool noise = true;                ///< false: exact detections, no misses, no jitter (tests)
  double sigma_base_m = 0.02;       ///< standard deviation of a detection at 0 m, per axis
  double sigma_per_m = 0.01;        ///< growth of that standard deviation per metre of distance
  double miss_probability = 0.05;   ///< a visible object is not detected in one frame
  double confidence_falloff = 0.6;  ///< confidence = 1 - falloff * distance / range (x jitter)
  double pose_sigma_m = 0.01;       ///< self-localisation error, per axis
  double pose_sigma_rad = 0.005;
  double ball_velocity_sigma_m_s = 0.05;  ///< the robot's own ball tracker, per axis
  // Diagnostics.
  double battery_drain_pct_per_s = 100.0 / 1800;  ///< a full pack lasts half an hour
  double loop_ms = 12;                            ///< mean main-loop time
  double loop_jitter_ms = 1.5;                    ///< its standard deviation
  double cpu_pct = 40;
  double cpu_temperature_c = 55;
  std::string commit = "0000000";  ///< the simulated robots' code version
};

/// A report and the team of the robot that sent it.
struct SimReport {
  int team = 0;
  RobotReport report;
};

/// A pose or a point turned into `team`'s own frame and back (team 1: rotated by pi).
sdk::Pose ToTeamFrame(int team, const sdk::Pose& pose);
sdk::Vec2 ToTeamFrame(int team, sdk::Vec2 p);
sdk::Pose FromTeamFrame(int team, const sdk::Pose& pose);
sdk::Vec2 FromTeamFrame(int team, sdk::Vec2 p);

/// The true world as `team` would know it with perfect sensors, in its own frame: its robots
/// (id 1 the goalkeeper), the opponents, the ball with its owner. For referees, tests and
/// debugging views; strategies get reports, not this.
sdk::World GroundTruth(const SimState& state, const SimConfig& config, int team);

/// What one robot made of its last frame (robot frame, true relative geometry plus noise).
struct Detection {
  bool ball_seen = false;
  sdk::Vec2 ball_relative;
  double ball_confidence = 0;
  sdk::Vec2 ball_velocity;  ///< the robot's own tracker, team frame
  std::vector<SeenRobot> teammates, opponents;
  sdk::Pose pose;  ///< own localisation, team frame
  double time_s = -1;
};

class Perception {
 public:
  /// Throws pbs::Error for a non-positive range or rate, or a probability outside [0, 1].
  Perception(const PerceptionConfig& config, const SimConfig& world, std::uint32_t seed);

  const PerceptionConfig& config() const { return cfg_; }

  /// Call after every world step: each robot whose 25 Hz frame is due looks, and its report is
  /// appended to `out` (a team's robots are staggered over the period, in id order; robot k of
  /// each team looks in the same step, team 0's report first).
  void Update(const SimState& state, std::vector<SimReport>& out);
  /// One frame for one robot now, off the schedule (tests, a snapshot).
  RobotReport Look(const SimState& state, int team, int id);

  /// What robot `id` of `team` knows when it runs a skill: its last frame turned absolute, in
  /// the team's frame. `obstacles` is filled and the view's span points into it.
  sdk::RobotView View(const SimState& state, int team, int id,
                      std::vector<sdk::Vec2>& obstacles) const;

  const Detection& last(int team, int id) const { return frames_[Index(team, id)]; }

 private:
  static std::size_t Index(int team, int id) {
    return static_cast<std::size_t>(team * kRobotsPerTeam + id - 1);
  }
  double Gauss(double sigma);
  Diagnostics MakeDiagnostics(const SimState& state, const SimRobotState& r);

  PerceptionConfig cfg_;
  SimConfig world_;
  std::mt19937 rng_;
  std::array<Detection, kTeams * kRobotsPerTeam> frames_{};
  std::array<std::uint32_t, kTeams * kRobotsPerTeam> sequence_{};
  std::array<double, kTeams * kRobotsPerTeam> next_frame_s_{};
  std::array<double, kTeams * kRobotsPerTeam> battery_start_{};
};

}  // namespace pbs::sim
