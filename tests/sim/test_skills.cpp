// The robot side of each skill, run in the simulator from a constructed start: each reaches
// its goal state within a time limit. Perception is on (noise and misses, fixed seed).
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sim/robot_runner.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Formation Parked() {
  Formation f{};
  for (int t = 0; t < kTeams; ++t)
    for (int i = 0; i < kRobotsPerTeam; ++i)
      f[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)] = {
          -8.0 + 1.0 * (t * kRobotsPerTeam + i), 7.6, -kPi / 2};
  return f;
}

PluginHost& Host() {
  static PluginHost* host = [] {
    auto* h = new PluginHost;
    h->AddStaticPlugins();
    return h;
  }();
  return *host;
}

struct Skills : ::testing::Test {
  Skills()
      : world(SimConfig{}, 5),
        eyes(PerceptionConfig{}, world.config(), 5),
        robots(world, eyes, LoadSkills(Host())) {
    world.Reset(Parked());
  }
  void Command(int team, int id, int skill, std::array<double, 7> args) {
    robots.SetCommand(team, id, {skill, args});
  }
  /// Runs until `done` holds or `limit_s` passes; returns the time it took (or -1).
  template <class Done>
  double RunUntil(double limit_s, Done done) {
    const double start = world.State().time_s;
    while (world.State().time_s - start < limit_s) {
      robots.Advance(world.config().step_s);
      if (done()) return world.State().time_s - start;
    }
    return -1;
  }
  const SimState& S() const { return world.State(); }
  SimWorld world;
  Perception eyes;
  SimRobotRunner robots;
};

TEST_F(Skills, StopBrakesToRest) {
  world.PlaceRobot(0, 2, {0, 0, 0}, {2, 0});
  Command(0, 2, sdk::kSkillStop, {});
  EXPECT_GT(RunUntil(1.0, [&] { return S().robot(0, 2).velocity.Norm() < 1e-9; }), 0);
}

TEST_F(Skills, MoveReachesItsTargetAroundAnObstacleAndStopsFacingThePoint) {
  world.PlaceRobot(0, 2, {-4, 0, 0});
  world.PlaceRobot(1, 3, {-1, 0.05, 0});                  // standing in the way
  Command(0, 2, sdk::kSkillMove, {2, 0, 1, 2, 5, 0, 0});  // face (2, 5): straight up
  double closest = 10;
  const double t = RunUntil(8.0, [&] {
    closest = std::min(
        closest, sdk::Distance(S().robot(0, 2).pose.position(), S().robot(1, 3).pose.position()));
    const SimRobotState& r = S().robot(0, 2);
    return sdk::Distance(r.pose.position(), {2, 0}) < 0.1 && r.velocity.Norm() < 0.05 &&
           std::abs(sdk::WrapAngle(r.pose.theta - kPi / 2)) < 0.1;
  });
  EXPECT_GT(t, 0) << "at " << S().robot(0, 2).pose.x << ", " << S().robot(0, 2).pose.y;
  EXPECT_GT(closest, 2 * world.config().robot_radius_m + 0.05) << "it should go around";
}

TEST_F(Skills, MoveWithFreeOrientationFacesTheBall) {
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({0, -4, 0});
  Command(0, 2, sdk::kSkillMove, {1, 1, 0, 0, 0, 0, 0});
  const double t = RunUntil(5.0, [&] {
    const SimRobotState& r = S().robot(0, 2);
    const double want = std::atan2(-4 - r.pose.y, 0 - r.pose.x);
    return sdk::Distance(r.pose.position(), {1, 1}) < 0.1 &&
           std::abs(sdk::WrapAngle(r.pose.theta - want)) < 0.1;
  });
  EXPECT_GT(t, 0);
}

TEST_F(Skills, AttackGrabsTheBallAndTheSlowApproachDoesNotPushItAway) {
  for (const double slow : {0.0, 1.0}) {
    world.Reset(Parked());
    world.PlaceRobot(0, 2, {-3, -1, kPi / 2});
    world.PlaceBall({0, 1, 0});
    Command(0, 2, sdk::kSkillAttack, {0, 1, slow, 0, 0, 0, 0});
    const double t = RunUntil(12.0, [&] { return S().robot(0, 2).holds_ball; });
    EXPECT_GT(t, 0) << "slow " << slow;
    EXPECT_LT(sdk::Distance(S().ball.position.xy(), {0, 1}), 0.4) << "slow " << slow;
    if (slow == 0) {
      EXPECT_LT(t, 4.0);
    } else {
      EXPECT_GT(t, 4.0);  // really slower
    }
  }
}

TEST_F(Skills, AttackUsesTheBaseStationsBallWhenItCannotSeeIt) {
  PerceptionConfig blind;
  blind.range_m = 0.5;  // sees nothing farther
  Perception short_eyes(blind, world.config(), 1);
  SimRobotRunner r(world, short_eyes, LoadSkills(Host()));
  world.PlaceRobot(0, 2, {-3, 0, 0});
  world.PlaceBall({1, 0, 0});
  r.SetCommand(0, 2, {sdk::kSkillAttack, {1, 0, 0, 0, 0, 0, 0}});
  const double start = S().time_s;
  while (S().time_s - start < 5 && !S().robot(0, 2).holds_ball) r.Advance(world.config().step_s);
  EXPECT_TRUE(S().robot(0, 2).holds_ball);
}

/// Robot 2 of team 0 holding the ball at `pose`.
void Hold(Skills& s, sdk::Pose pose) {
  s.world.PlaceRobot(0, 2, pose);
  s.world.PlaceBall({pose.x + 0.4 * std::cos(pose.theta), pose.y + 0.4 * std::sin(pose.theta), 0});
  s.Command(0, 2, sdk::kSkillAttack, {});
  ASSERT_GT(s.RunUntil(1.0, [&] { return s.S().robot(0, 2).holds_ball; }), 0);
}

TEST_F(Skills, KickShootsAtTheGoalAndScores) {
  Hold(*this, {5, 2, kPi / 2});  // facing away from the goal's direction
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 0, 0, 0, 0});
  EXPECT_GT(RunUntil(5.0, [&] { return S().last_goal.happened; }), 0);
  EXPECT_EQ(S().last_goal.scoring_team, 0);
}

TEST_F(Skills, KickMovesWithTheBallFirstThenPassesToAReceiver) {
  Hold(*this, {-4, 0, 0});
  world.PlaceRobot(0, 3, {1, 3, kPi});
  Command(0, 2, sdk::kSkillKick, {1, 3, 0, 1.0, 0.5, 0, 0});  // move by (1, 0.5) first
  Command(0, 3, sdk::kSkillReceive, {-4, 0, 0, 0, 0, 0, 0});
  sdk::Vec2 kicked_at;
  bool kicked = false;
  const double t = RunUntil(10.0, [&] {
    if (!kicked && S().robot(0, 2).kicked) {
      kicked = true;
      kicked_at = S().robot(0, 2).pose.position();
    }
    return S().robot(0, 3).holds_ball;
  });
  EXPECT_GT(t, 0);
  ASSERT_TRUE(kicked);
  EXPECT_LT(sdk::Distance(kicked_at, {-3.0, 0.5}), 0.3);
}

TEST_F(Skills, KickMoveIsLimitedToThreeMetres) {
  Hold(*this, {-4, 0, 0});
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 5, 0, 0, 0});  // asks for 5 m
  sdk::Vec2 kicked_at;
  EXPECT_GT(RunUntil(8.0,
                     [&] {
                       kicked_at = S().robot(0, 2).pose.position();
                       return S().robot(0, 2).kicked;
                     }),
            0);
  EXPECT_LT(sdk::Distance(kicked_at, {-4, 0}), 3.0 + 0.2);
}

TEST_F(Skills, KickCanLobOverARobot) {
  Hold(*this, {-4, 0, 0});
  world.PlaceRobot(1, 3, {-2, 0, kPi});
  world.PlaceRobot(0, 3, {2, 0, kPi});
  Command(0, 2, sdk::kSkillKick, {2, 0, 0, 0, 0, 1, 0});  // A6 = 1: lob
  double max_z = 0;
  Command(0, 3, sdk::kSkillReceive, {});
  bool touched_by_opponent = false;
  const double t = RunUntil(6.0, [&] {
    if (S().ball.last_touch_team == 1) touched_by_opponent = true;
    max_z = std::max(max_z, S().ball.position.z);
    return S().robot(0, 3).holds_ball;
  });
  EXPECT_FALSE(touched_by_opponent);
  EXPECT_GT(max_z, 0.11 + 0.8);
  EXPECT_GT(t, 0) << "the receiver should get the lob";
}

TEST_F(Skills, ReceiveMeetsABallRollingPastIt) {
  world.PlaceRobot(0, 3, {2, 1.0, kPi});
  world.PlaceBall({-4, 0, 0}, {4.5, 0, 0});  // passes 1 m beside the robot
  Command(0, 3, sdk::kSkillReceive, {-4, 0, 0, 0, 0, 0, 0});
  EXPECT_GT(RunUntil(4.0, [&] { return S().robot(0, 3).holds_ball; }), 0);
}

TEST_F(Skills, CoverStandsOnTheLineByTheAggressivenessFacingTheSecondPoint) {
  world.PlaceRobot(0, 4, {0, -4, 0});
  Command(0, 4, sdk::kSkillCover, {-11, 0, -3, 4, 0.5, 0, 0});
  const sdk::Vec2 a{-11, 0}, b{-3, 4};
  const sdk::Vec2 want = a + (b - a) * 0.5;
  const double t = RunUntil(8.0, [&] {
    const SimRobotState& r = S().robot(0, 4);
    const double face = std::atan2(b.y - r.pose.y, b.x - r.pose.x);
    return sdk::Distance(r.pose.position(), want) < 0.1 &&
           std::abs(sdk::WrapAngle(r.pose.theta - face)) < 0.1 && r.velocity.Norm() < 0.05;
  });
  EXPECT_GT(t, 0);
}

TEST_F(Skills, DefendKeepsTheKeeperBetweenBallAndGoal) {
  world.PlaceRobot(0, 1, {-10.6, 0, 0});
  world.PlaceBall({-6, 3, 0});
  Command(0, 1, sdk::kSkillDefend, {-6, 3, 0, 0, 0, 0, 0});
  RunUntil(3.0, [] { return false; });
  const SimRobotState& k = S().robot(0, 1);
  // On the segment from the goal centre to the ball, near the goal.
  const sdk::Vec2 g{-11, 0}, ball{-6, 3};
  const sdk::Vec2 d = (ball - g) * (1.0 / sdk::Distance(ball, g));
  const double off_line = std::abs((k.pose.position() - g).Cross(d));
  EXPECT_LT(off_line, 0.25);
  EXPECT_LT(k.pose.x, -9.5);
}

TEST_F(Skills, DefendStopsAShotAtTheGoal) {
  world.PlaceRobot(0, 1, {-10.6, 0, 0});
  world.PlaceBall({-5, 2, 0});
  Command(0, 1, sdk::kSkillDefend, {-5, 2, 0, 0, 0, 0, 0});
  RunUntil(2.0, [] { return false; });
  // A shot aimed inside the far post.
  const sdk::Vec2 aim{-11, -0.7};
  const sdk::Vec2 v = (aim - sdk::Vec2{-5, 2}) * (7.0 / sdk::Distance(aim, {-5, 2}));
  world.PlaceBall({-5, 2, 0}, {v.x, v.y, 0});
  RunUntil(3.0, [&] { return S().last_goal.happened; });
  EXPECT_FALSE(S().last_goal.happened);
  EXPECT_EQ(S().ball.last_touch_team, 0);
}

TEST_F(Skills, ControlFollowsDisplacementOrientationAndKick) {
  Hold(*this, {0, 0, 0});
  Command(0, 2, sdk::kSkillControl, {1, 0, kPi / 2, 0, 0, 0, 0});
  RunUntil(2.0, [] { return false; });
  EXPECT_GT(S().robot(0, 2).pose.x, 1.0);  // drove along +x
  EXPECT_NEAR(sdk::WrapAngle(S().robot(0, 2).pose.theta - kPi / 2), 0, 0.1);
  EXPECT_TRUE(S().robot(0, 2).holds_ball);
  Command(0, 2, sdk::kSkillControl, {0, 0, kPi / 2, 2, 0, 0, 0});  // strong kick
  RunUntil(0.2, [] { return false; });
  EXPECT_FALSE(S().robot(0, 2).holds_ball);
  EXPECT_GT(S().ball.velocity.y, 5.0);
}

TEST_F(Skills, ANewSkillIdResetsTheMemoryTheSameIdKeepsIt) {
  Hold(*this, {-4, 0, 0});
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 2, 0, 0, 0});
  robots.Advance(0.1);
  EXPECT_EQ(robots.memory(0, 2).phase, 1);
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 2, 0.5, 0, 0});
  EXPECT_EQ(robots.memory(0, 2).phase, 1);
  Command(0, 2, sdk::kSkillMove, {0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(robots.memory(0, 2).phase, 0);
}

TEST_F(Skills, ASkillLeftForAMomentTakesUpItsMemoryAgain) {
  Hold(*this, {-4, 0, 0});
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 2, 0, 0, 0});
  robots.Advance(0.5);
  const sdk::SkillMemory kick = robots.memory(0, 2);
  ASSERT_EQ(kick.phase, 1);
  // One tick of Move, then Kick again: the same move and timer, not a fresh start.
  Command(0, 2, sdk::kSkillMove, {0, 0, 0, 0, 0, 0, 0});
  robots.Advance(0.05);
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 2, 0, 0, 0});
  EXPECT_EQ(robots.memory(0, 2).phase, 1);
  EXPECT_DOUBLE_EQ(robots.memory(0, 2).started_s, kick.started_s);
  EXPECT_DOUBLE_EQ(robots.memory(0, 2).point.x, kick.point.x);
  // Left for longer than kMemoryKeep_s, it starts afresh.
  Command(0, 2, sdk::kSkillMove, {0, 0, 0, 0, 0, 0, 0});
  robots.Advance(kMemoryKeep_s + 0.1);
  Command(0, 2, sdk::kSkillKick, {11, 0, 1, 2, 0, 0, 0});
  EXPECT_EQ(robots.memory(0, 2).phase, 0);
  EXPECT_GT(robots.memory(0, 2).started_s, kick.started_s);
}

TEST_F(Skills, AClearanceGoesStraightAtItsPointAtFullStrength) {
  Hold(*this, {-8, 0, kPi / 2});
  Command(0, 2, sdk::kSkillKick, {4, 5, 1, 0, 0, 0, 1});  // A7: a clearance to (4, 5)
  ASSERT_GT(RunUntil(3.0, [&] { return S().robot(0, 2).kicked; }), 0);
  robots.Advance(0.05);
  const sdk::Vec2 v{S().ball.velocity.x, S().ball.velocity.y};
  EXPECT_GT(v.Norm(), 6.0);
  const sdk::Vec2 to = sdk::Vec2{4, 5} - sdk::Vec2{-8, 0};
  // Within clear_aim_tolerance_rad (0.35): a clearance need not be precise.
  EXPECT_LT(std::abs(sdk::WrapAngle(std::atan2(v.y, v.x) - std::atan2(to.y, to.x))), 0.4);
}

TEST_F(Skills, DefendLeavesABallAnOpponentHolds) {
  world.PlaceRobot(0, 1, {-10.4, 0, 0});
  world.PlaceBall({-9.6, 0.4, 0});
  Command(0, 1, sdk::kSkillDefend, {-9.6, 0.4, 1, 0, 0, 0, 0});  // P = 1: theirs
  RunUntil(1.0, [] { return false; });
  EXPECT_FALSE(S().robot(0, 1).holds_ball);
  Command(0, 1, sdk::kSkillDefend, {-9.6, 0.4, 0, 0, 0, 0, 0});  // loose: it takes it
  EXPECT_GT(RunUntil(2.0, [&] { return S().robot(0, 1).holds_ball; }), 0);
}

TEST_F(Skills, DefendHoldingTheBallNeverKicksAcrossItsGoalMouth) {
  world.PlaceRobot(0, 1, {-10.4, 0.3, kPi / 2});  // facing along the goal line
  world.PlaceBall({-10.4, 0.7, 0});
  Command(0, 1, sdk::kSkillDefend, {-10.4, 0.7, 0, 0, 0, 0, 0});
  double kicked_heading = 99;
  RunUntil(4.0, [&] {
    if (S().robot(0, 1).kicked) kicked_heading = S().robot(0, 1).pose.theta;
    return S().robot(0, 1).kicked;
  });
  ASSERT_NE(kicked_heading, 99) << "left with the ball, the keeper kicks it out itself";
  EXPECT_LT(std::abs(sdk::WrapAngle(kicked_heading)), 0.6) << "straight out of the goal";
}

TEST_F(Skills, BadCommandsAreRefused) {
  EXPECT_THROW_MSG(robots.SetCommand(0, 2, {9, {}}), Error,
                   "robot 2 of team 0: no skill with id 9");
  EXPECT_THROW_MSG(robots.SetCommand(3, 2, {0, {}}), Error, "no robot 2 in team 3");
}

TEST_F(Skills, TeamOneRunsSkillsInItsOwnFrame) {
  // In team 1's frame its robot 2 stands at (-3, 0) and goes to (-1, 2); in the world that is
  // from (3, 0) to (1, -2).
  world.PlaceRobot(1, 2, {3, 0, kPi});
  Command(1, 2, sdk::kSkillMove, {-1, 2, 1, 5, 2, 0, 0});
  EXPECT_GT(RunUntil(5.0,
                     [&] {
                       return sdk::Distance(S().robot(1, 2).pose.position(), {1, -2}) < 0.1;
                     }),
            0);
}

}  // namespace
}  // namespace pbs::sim

namespace pbs::sim {
namespace {

TEST(SkillsFromSharedLibraries, TheRealPluginsDriveTheRobots) {
  PluginHost host;
  host.ScanDir(PBS_BUILD_PLUGIN_DIR, /*must_exist=*/true);
  SimWorld world(SimConfig{}, 2);
  Perception eyes(PerceptionConfig{}, world.config(), 2);
  SimRobotRunner robots(world, eyes, LoadSkills(host));
  ASSERT_FALSE(host.Find("move")->manifest.library.empty());  // a .so, not a static built-in
  world.PlaceRobot(0, 4, {0, -3, 0});
  robots.SetCommand(0, 4, {sdk::kSkillMove, {2, -2, 1, 5, -2, 0, 0}});
  robots.Advance(4.0);
  EXPECT_LT(sdk::Distance(world.State().robot(0, 4).pose.position(), {2, -2}), 0.1);
}

TEST(SkillsFromSharedLibraries, AMissingSkillIsNamed) {
  PluginHost host;  // nothing found
  EXPECT_THROW_MSG(LoadSkills(host), Error,
                   "no skill plugin with the role .halt. \\(Stop among the built-ins\\)");
}

}  // namespace
}  // namespace pbs::sim
