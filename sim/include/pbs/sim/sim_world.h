// The simulated world (SPEC "Simulator", seed chapter 6): a field with walls and goals, a 3D
// ball and ten hexagonal robots, stepped in fixed time steps and commanded per robot by an
// sdk::Actuation. The ball's flight, bounces and its contact with the floor, the walls and the
// goals are Simbody's; robots are kinematic (commanded velocity with acceleration limits) and
// their contacts with each other, with the walls and with the ball are solved analytically in
// the plane. docs/simulator.md describes the model and why it is split that way.
//
// Not for perception (what robots see and report: pbs/sim/perception.h), nor for running
// skills (pbs/sim/robot_runner.h), nor for refereeing: the world reports goals and balls out
// of play as events; a referee decides what follows and places the ball with PlaceBall().
//
// Everything is in the world frame: team 0 defends the goal at negative x (the seed's Figure
// 39 frame), team 1 the goal at positive x. Metres, radians, seconds; z up, 0 on the floor.
// Simbody never appears in this header (it is linked privately and hidden behind a pimpl).
//
// @code
//   pbs::sim::SimWorld world(pbs::sim::SimConfig{}, /*seed=*/7);
//   world.Reset(pbs::sim::KickoffPositions(world.config(), /*kickoff_team=*/0));
//   pbs::sdk::Actuation a;
//   a.velocity_m_s = {1.0, 0.0};
//   world.SetActuation(0, 3, a);
//   world.Step(1.0);  // one second, in config().step_s steps
//   const pbs::sim::SimState& s = world.State();
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/skill.h"

namespace pbs::sim {

inline constexpr int kTeams = 2;
inline constexpr int kRobotsPerTeam = 5;

/// A 3D point or velocity (the ball's), z up.
struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
  sdk::Vec2 xy() const { return {x, y}; }
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// Every constant of the model, with the value used when nothing else is said.
struct SimConfig {
  sdk::Field field;
  double step_s = 0.005;  ///< fixed internal step of robots, magnet and ball-robot contact

  // Ball (FIFA size 5, as in the MSL).
  double ball_mass_kg = 0.43;
  double ball_radius_m = 0.11;
  /// Hunt-Crossley contact of the ball with floor, walls and goals (Simbody).
  double contact_stiffness_pa = 1e6;
  double contact_dissipation_s_m = 0.2;  ///< restitution about 1 - c v at low impact speed
  double contact_static_friction = 0.8;
  double contact_dynamic_friction = 0.6;
  double friction_transition_m_s = 0.1;  ///< 0.01 makes the system stiff (DEPENDENCIES.md)
  double integrator_accuracy = 1e-2;     ///< Simbody SemiExplicitEuler2's error tolerance
  /// A rolling ball slows by this constant deceleration (carpet rolling resistance) ...
  double rolling_deceleration_m_s2 = 0.6;
  /// ... and by this linear drag, in flight and rolling alike.
  double drag_per_s = 0.15;

  double goal_height_m = 1.0;    ///< underside of the crossbar
  double post_width_m = 0.125;   ///< posts and crossbar, square section
  double net_thickness_m = 0.2;  ///< nets are solid slabs outside the goal (contact geometry)

  // Robots: hexagonal bodies, a flat face at the front (the dribbler).
  double robot_radius_m = 0.26;  ///< centre to corner: 52 cm across the corners
  double robot_height_m = 0.8;
  double robot_mass_kg =
      36;  ///< for the record: robots are kinematic (infinitely heavy to the ball)
  double max_speed_m_s = 3.0;
  double max_acceleration_m_s2 = 3.0;
  double max_turn_rad_s = 6.0;
  double max_angular_acceleration_rad_s2 = 10.0;
  double robot_restitution = 0.4;  ///< ball bouncing off a robot's body

  // Dribbler magnet (seed 6.2.2; seed team: within 0.2 m of a point 0.35 m ahead).
  double grab_point_m = 0.35;
  double grab_radius_m = 0.2;
  double grab_max_height_m = 0.15;  ///< the ball's bottom must be this low to be grabbed
  double regrab_delay_s = 0.3;      ///< after a kick or release the robot cannot grab again
  /// An opponent whose dribbler is on the held ball this long knocks it loose (a tackle);
  /// 0 disables tackles.
  double tackle_time_s = 0.6;

  // Kick (seed Table 4: a shot is full strength, a pass is weaker).
  double max_kick_speed_m_s = 9.0;
  double lob_angle_rad = 0.87;          ///< 50 degrees above the floor: clears a robot 2 m away
  double kick_recharge_s = 0.5;         ///< capacitors: no second kick sooner
  double kick_direction_noise_rad = 0;  ///< standard deviation, drawn from the seeded generator
};

/// One robot of the world.
struct SimRobotState {
  int team = 0;
  int id = 0;  ///< 1..5
  sdk::Pose pose;
  sdk::Vec2 velocity;  ///< m/s, world frame
  double angular_velocity_rad_s = 0;
  bool holds_ball = false;
  bool dribble = false;  ///< its dribbler is on
  bool kicked = false;   ///< it kicked during the last Step()
  double capacitor = 1;  ///< kick charge, 0..1
};

/// A goal: the ball fully crossed the goal line between the posts, under the crossbar.
struct GoalEvent {
  bool happened = false;
  double time_s = 0;
  int scoring_team = 0;  ///< the team that attacks that goal
  int count = 0;         ///< goals so far; grows by one for each new goal
};

/// Where a line a ball left the field (not a goal) lies.
enum class OutLine : std::uint8_t { kNone, kSideLine, kGoalLine };

/// The ball fully crossed a field line (a throw-in, a corner or a goal kick for the referee).
struct OutEvent {
  bool happened = false;
  double time_s = 0;
  OutLine line = OutLine::kNone;
  sdk::Vec2 where;           ///< the point of the line it crossed
  int last_touch_team = -1;  ///< the team that touched it last, -1 if nobody yet
  int last_touch_id = 0;
  int count = 0;
};

/// How the ball is being simulated at the moment (docs/simulator.md).
enum class BallMode : std::uint8_t {
  kRolling,  ///< on the floor in the open: analytic rolling with resistance and drag
  kSimbody,  ///< in flight, bouncing, or near walls and goals: a Simbody free body
  kHeld,     ///< held by a dribbler: carried at the holder's front
};

struct SimBallState {
  Vec3 position;  ///< centre
  Vec3 velocity;
  BallMode mode = BallMode::kRolling;
  int holder_team = -1;  ///< -1 when not held
  int holder_id = 0;
  int last_touch_team = -1;
  int last_touch_id = 0;
};

/// The whole state, plain data: what a referee, a GUI or a test reads.
struct SimState {
  double time_s = 0;
  std::uint64_t steps = 0;
  std::array<std::array<SimRobotState, kRobotsPerTeam>, kTeams> robots{};
  SimBallState ball;
  GoalEvent last_goal;
  OutEvent last_out;
  bool ball_in_field = true;  ///< false from an OutEvent or a goal until PlaceBall()

  const SimRobotState& robot(int team, int id) const {
    return robots[static_cast<std::size_t>(team)][static_cast<std::size_t>(id - 1)];
  }
};

/// Where each robot starts: poses per team, ids 1..5.
using Formation = std::array<std::array<sdk::Pose, kRobotsPerTeam>, kTeams>;

/// A kickoff line-up: each team in its own half, `kickoff_team`'s robot 5 at the centre spot.
Formation KickoffPositions(const SimConfig& config, int kickoff_team);

/// The physics world. Deterministic: the same seed and the same calls give the same states,
/// bit for bit. Not thread-safe; one world per thread.
class SimWorld {
 public:
  /// Builds the Simbody system; throws pbs::Error naming the parameter for a bad config.
  SimWorld(const SimConfig& config, std::uint32_t seed);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  const SimConfig& config() const;

  /// Places every robot (at rest), the ball at rest on the centre spot, clears events and
  /// actuations. Time and the score counters keep running.
  void Reset(const Formation& formation);
  /// What robot `id` (1..5) of `team` (0, 1) does from now on, in the world frame.
  /// Throws pbs::Error for a robot that does not exist.
  void SetActuation(int team, int id, const sdk::Actuation& actuation);
  /// Advances by `duration_s`, rounded to a whole number of config().step_s steps (at least one).
  void Step(double duration_s);
  const SimState& State() const;

  /// Puts the ball at `position` (z = 0 means lying on the floor) with `velocity`; it is
  /// released by any holder and the field counts as in play again.
  void PlaceBall(const Vec3& position, const Vec3& velocity = {});
  /// Moves a robot (at rest unless told otherwise); it drops a ball it held.
  void PlaceRobot(int team, int id, const sdk::Pose& pose, sdk::Vec2 velocity = {});

  /// How many steps so far ran the ball in Simbody (BallMode::kSimbody), for the benchmark.
  std::uint64_t simbody_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::sim
