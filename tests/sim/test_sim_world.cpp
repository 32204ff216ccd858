// The physics of the simulated world: ball flight and bounce, rolling, kicks and lobs, the
// dribbler magnet, robot motion and contacts, walls, goals and out-of-play events.
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/sim/sim_world.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// All robots parked along the side lines, far from the action, so a test uses only the ones
/// it places.
Formation Parked() {
  Formation f{};
  for (int t = 0; t < kTeams; ++t)
    for (int i = 0; i < kRobotsPerTeam; ++i)
      f[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)] = {
          -8.0 + 1.0 * (t * kRobotsPerTeam + i), 7.6, 0};
  return f;
}

struct World : ::testing::Test {
  World() : world(SimConfig{}, 1) { world.Reset(Parked()); }
  void Drive(int team, int id, sdk::Vec2 v, double w = 0, bool dribble = false) {
    sdk::Actuation a;
    a.velocity_m_s = v;
    a.angular_velocity_rad_s = w;
    a.dribble = dribble;
    world.SetActuation(team, id, a);
  }
  const SimState& S() const { return world.State(); }
  SimWorld world;
};

TEST_F(World, DroppedBallBouncesLowerEachTime) {
  world.PlaceBall({0, 0, 1.5});
  EXPECT_EQ(S().ball.mode, BallMode::kSimbody);
  std::vector<double> apexes;
  double prev_vz = 0;
  for (int i = 0; i < 1600; ++i) {  // 8 s
    world.Step(world.config().step_s);
    const double vz = S().ball.velocity.z;
    if (prev_vz > 0 && vz <= 0) apexes.push_back(S().ball.position.z);
    prev_vz = vz;
  }
  ASSERT_GE(apexes.size(), 3u);
  EXPECT_LT(apexes[0], 1.5);
  for (std::size_t i = 1; i < apexes.size(); ++i) EXPECT_LT(apexes[i], apexes[i - 1]);
  EXPECT_GT(apexes[0], 0.3);                      // it really bounces
  EXPECT_NEAR(S().ball.position.z, 0.11, 0.005);  // and comes to lie on the floor
}

TEST_F(World, RollingBallTravelsSlowsAndStops) {
  world.PlaceBall({-10, 3, 0}, {6, 0, 0});
  double last_speed = 6;
  for (int i = 0; i < 10; ++i) {
    world.Step(0.5);
    const double speed = std::hypot(S().ball.velocity.x, S().ball.velocity.y);
    EXPECT_LT(speed, last_speed);
    last_speed = speed;
  }
  EXPECT_GT(S().ball.position.x, 0.0);  // travelled
  world.Step(20);
  EXPECT_EQ(S().ball.mode, BallMode::kRolling);
  EXPECT_DOUBLE_EQ(S().ball.velocity.x, 0);  // stopped
  EXPECT_LT(S().ball.position.x, 10.0);
}

TEST_F(World, SimbodyAndTheRollingModelSlowABallAlike) {
  world.PlaceBall({-3, -7.6, 0}, {3, 0, 0});  // next to the side wall: Simbody's contact
  ASSERT_EQ(S().ball.mode, BallMode::kSimbody);
  world.Step(1.0);
  const Vec3 near_wall = S().ball.velocity;
  const double x_wall = S().ball.position.x;
  EXPECT_EQ(S().ball.mode, BallMode::kSimbody);
  world.PlaceBall({-3, 0, 0}, {3, 0, 0});  // in the open: the analytic rolling model
  ASSERT_EQ(S().ball.mode, BallMode::kRolling);
  world.Step(1.0);
  EXPECT_NEAR(S().ball.velocity.x, near_wall.x, 0.05);
  EXPECT_NEAR(S().ball.position.x, x_wall, 0.05);
  EXPECT_NEAR(near_wall.y, 0, 0.01);
}

TEST_F(World, MagnetGrabsBallInFrontAndHoldsItThroughAHalfTurn) {
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({0.6, 0, 0});
  Drive(0, 2, {0.5, 0}, 0, true);
  world.Step(0.5);
  ASSERT_TRUE(S().robot(0, 2).holds_ball);
  EXPECT_EQ(S().ball.mode, BallMode::kHeld);
  Drive(0, 2, {0.5, 0.5}, 3.0, true);
  double turned = 0, last = S().robot(0, 2).pose.theta;
  while (turned < kPi) {
    world.Step(world.config().step_s);
    turned += std::abs(sdk::WrapAngle(S().robot(0, 2).pose.theta - last));
    last = S().robot(0, 2).pose.theta;
    const SimRobotState& r = S().robot(0, 2);
    const sdk::Vec2 front = r.pose.position() + sdk::Rotate({0.35, 0}, r.pose.theta);
    ASSERT_NEAR(S().ball.position.x, front.x, 1e-9);
    ASSERT_NEAR(S().ball.position.y, front.y, 1e-9);
  }
  EXPECT_TRUE(S().robot(0, 2).holds_ball);
  // Dribbler off: the ball is let go.
  Drive(0, 2, {0, 0}, 0, false);
  world.Step(0.1);
  EXPECT_FALSE(S().robot(0, 2).holds_ball);
  EXPECT_NE(S().ball.mode, BallMode::kHeld);
}

TEST_F(World, AnOpponentPressingOnTheHeldBallKnocksItLoose) {
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({0.4, 0, 0});
  Drive(0, 2, {0, 0}, 0, true);
  world.Step(0.1);
  ASSERT_TRUE(S().robot(0, 2).holds_ball);
  world.PlaceRobot(1, 2, {0.75, 0.0, kPi});  // face to face, its dribbler on the ball
  Drive(1, 2, {-0.3, 0}, 0, true);
  world.Step(0.3);
  EXPECT_TRUE(S().robot(0, 2).holds_ball);  // not yet
  world.Step(0.5);
  EXPECT_FALSE(S().robot(0, 2).holds_ball);
  EXPECT_EQ(S().ball.last_touch_team, 1);
  // A teammate beside the holder never tackles.
  world.Reset(Parked());
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({0.4, 0, 0});
  Drive(0, 2, {0, 0}, 0, true);
  world.Step(0.1);
  world.PlaceRobot(0, 3, {0.75, 0.0, kPi});
  Drive(0, 3, {-0.3, 0}, 0, true);
  world.Step(1.0);
  EXPECT_TRUE(S().robot(0, 2).holds_ball);
}

TEST_F(World, BallBehindARobotIsNotGrabbed) {
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({-0.45, 0, 0});
  Drive(0, 2, {0, 0}, 0, true);
  world.Step(0.5);
  EXPECT_FALSE(S().robot(0, 2).holds_ball);
}

/// Robot 2 of team 0 at the origin holding the ball, facing +x.
void HoldAtOrigin(World& w) {
  w.world.PlaceRobot(0, 2, {0, 0, 0});
  w.world.PlaceBall({0.4, 0, 0});
  w.Drive(0, 2, {0, 0}, 0, true);
  w.world.Step(0.1);
  ASSERT_TRUE(w.S().robot(0, 2).holds_ball);
}

void Kick(World& w, double strength, bool lob) {
  sdk::Actuation a;
  a.kick_strength = strength;
  a.lob = lob;
  w.world.SetActuation(0, 2, a);
  w.world.Step(w.world.config().step_s);
  w.world.SetActuation(0, 2, sdk::Actuation{});
}

TEST_F(World, KickStrengthSetsBallSpeed) {
  HoldAtOrigin(*this);
  Kick(*this, 0.5, false);
  EXPECT_TRUE(S().robot(0, 2).kicked);
  EXPECT_FALSE(S().robot(0, 2).holds_ball);
  EXPECT_NEAR(S().ball.velocity.x, 0.5 * world.config().max_kick_speed_m_s, 0.05);
  EXPECT_NEAR(S().ball.velocity.y, 0, 1e-9);
  world.Step(1.0);
  EXPECT_GT(S().ball.position.x, 3.5);
}

TEST_F(World, LobClearsARobotThatAFlatKickHits) {
  for (const bool lob : {false, true}) {
    world.Reset(Parked());
    world.PlaceRobot(1, 3, {2.5, 0, kPi});  // in the way, 2.5 m ahead
    HoldAtOrigin(*this);
    Kick(*this, 1.0, lob);
    double max_z = 0;
    bool passed = false, touched = false;
    for (int i = 0; i < 400; ++i) {
      world.Step(world.config().step_s);
      max_z = std::max(max_z, S().ball.position.z);
      if (S().ball.position.x > 3.0) passed = true;
      if (S().ball.last_touch_team == 1) touched = true;
    }
    if (lob) {
      EXPECT_TRUE(passed) << "the lob should fly over the robot";
      EXPECT_GT(max_z, 0.11 + 0.8);
      EXPECT_FALSE(touched);
    } else {
      EXPECT_FALSE(passed) << "the flat kick should bounce off the robot";
      EXPECT_TRUE(touched);
    }
  }
}

TEST_F(World, RobotRespectsSpeedAndAccelerationLimits) {
  world.PlaceRobot(0, 3, {0, 0, 0});
  Drive(0, 3, {10, 0}, 100);
  world.Step(0.1);
  EXPECT_NEAR(S().robot(0, 3).velocity.x, 0.3, 1e-9);              // 3 m/s^2 for 0.1 s
  EXPECT_NEAR(S().robot(0, 3).angular_velocity_rad_s, 1.0, 1e-9);  // 10 rad/s^2
  world.Step(2.0);
  EXPECT_NEAR(S().robot(0, 3).velocity.x, 3.0, 1e-9);
  EXPECT_NEAR(S().robot(0, 3).angular_velocity_rad_s, 6.0, 1e-9);
}

TEST_F(World, RobotsDoNotInterpenetrateWhenDrivenIntoEachOther) {
  world.PlaceRobot(0, 2, {-2, 0, 0});
  world.PlaceRobot(1, 2, {2, 0.1, kPi});
  world.PlaceRobot(1, 3, {2, -1.0, kPi});
  Drive(0, 2, {3, 0});
  Drive(1, 2, {-3, 0});
  Drive(1, 3, {-3, 1});
  double min_d = 10;
  for (int i = 0; i < 600; ++i) {
    world.Step(world.config().step_s);
    for (int t = 0; t < kTeams; ++t)
      for (int a = 1; a <= kRobotsPerTeam; ++a)
        for (int u = 0; u < kTeams; ++u)
          for (int b = 1; b <= kRobotsPerTeam; ++b) {
            if (t * 5 + a >= u * 5 + b) continue;
            min_d = std::min(min_d, sdk::Distance(S().robot(t, a).pose.position(),
                                                  S().robot(u, b).pose.position()));
          }
  }
  // Circumscribed circles never overlap, so neither do the hexagons.
  EXPECT_GE(min_d, 2 * world.config().robot_radius_m - 1e-6);
  EXPECT_LT(min_d, 2 * world.config().robot_radius_m + 0.01);  // they did meet
}

TEST_F(World, BallStaysInsideTheWalls) {
  const double wx = 12.0, wy = 8.0;
  const std::vector<Vec3> shots = {{9, 5, 0}, {-9, -4, 0}, {0, 7, 0}, {8, -6, 3}, {-9, 6, 4}};
  for (const Vec3& v : shots) {
    world.PlaceBall({0, 2.5, 0}, v);
    for (int i = 0; i < 2000; ++i) {
      world.Step(world.config().step_s);
      ASSERT_LT(std::abs(S().ball.position.x), wx) << "shot " << v.x << "," << v.y;
      ASSERT_LT(std::abs(S().ball.position.y), wy) << "shot " << v.x << "," << v.y;
      ASSERT_GT(S().ball.position.z, 0.0);
    }
  }
}

TEST_F(World, ShotIntoTheGoalIsAGoalAndStaysInTheNet) {
  world.PlaceBall({8, 0.3, 0}, {9, 0, 0});
  double max_x = 0;
  for (int i = 0; i < 400; ++i) {
    world.Step(world.config().step_s);
    max_x = std::max(max_x, S().ball.position.x);
  }
  EXPECT_TRUE(S().last_goal.happened);
  EXPECT_EQ(S().last_goal.scoring_team, 0);
  EXPECT_EQ(S().last_goal.count, 1);
  EXPECT_FALSE(S().ball_in_field);
  EXPECT_FALSE(S().last_out.happened);
  // The back net (inner face 0.6 m behind the line) stopped it.
  EXPECT_GT(max_x, 11.0 + 0.11);
  EXPECT_LT(max_x, 11.0 + 0.6 - 0.11 + 0.03);
  world.PlaceBall({0, 0, 0});
  EXPECT_TRUE(S().ball_in_field);
}

TEST_F(World, ShotAtThePostBouncesBack) {
  world.PlaceBall({8, 1.06, 0}, {8, 0, 0});  // at the left post (inner edge at y = 1)
  world.Step(1.0);
  EXPECT_FALSE(S().last_goal.happened);
  EXPECT_LT(S().ball.velocity.x, 0);
}

TEST_F(World, ShotOverTheCrossbarIsOutOverTheGoalLine) {
  world.PlaceRobot(1, 4, {3, -2, 0});
  world.PlaceBall({9, 0, 2.2}, {6, 0, 0.5});
  world.Step(2.0);
  EXPECT_FALSE(S().last_goal.happened);
  EXPECT_TRUE(S().last_out.happened);
  EXPECT_EQ(S().last_out.line, OutLine::kGoalLine);
  EXPECT_DOUBLE_EQ(S().last_out.where.x, 11.0);
}

TEST_F(World, BallOverTheSideLineReportsWhereAndWhoTouchedItLast) {
  world.PlaceRobot(1, 4, {3, 5.4, kPi / 2});  // pushes the ball out
  world.PlaceBall({3, 6, 0});
  Drive(1, 4, {0, 2.5});
  world.Step(0.4);
  Drive(1, 4, {0, 0});
  world.Step(6.0);
  ASSERT_TRUE(S().last_out.happened);
  EXPECT_EQ(S().last_out.line, OutLine::kSideLine);
  EXPECT_DOUBLE_EQ(S().last_out.where.y, 7.0);
  EXPECT_EQ(S().last_out.last_touch_team, 1);
  EXPECT_EQ(S().last_out.last_touch_id, 4);
}

TEST(SimWorldConfig, BadValuesAreRefusedByName) {
  SimConfig c;
  c.step_s = 0;
  EXPECT_THROW_MSG(SimWorld(c, 1), Error, "step_s must be in \\(0, 0.02\\] \\(step_s=0\\)");
  c = SimConfig{};
  c.contact_dynamic_friction = 2;
  EXPECT_THROW_MSG(SimWorld(c, 1), Error, "contact_dynamic_friction must be");
  SimWorld w(SimConfig{}, 1);
  EXPECT_THROW_MSG(w.SetActuation(2, 1, {}), Error, "no robot 1 in team 2");
  EXPECT_THROW_MSG(w.PlaceRobot(0, 6, {}), Error, "no robot 6 in team 0");
}

TEST(SimWorldKickoff, TeamsStartInTheirOwnHalves) {
  SimWorld w(SimConfig{}, 1);
  w.Reset(KickoffPositions(w.config(), 1));
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    EXPECT_LT(w.State().robot(0, id).pose.x, 0);
    EXPECT_GT(w.State().robot(1, id).pose.x, 0);
  }
  EXPECT_NEAR(w.State().robot(1, 5).pose.x, 0.5, 1e-12);
}

}  // namespace
}  // namespace pbs::sim
