// Robots as the base station sees them: range, the robot frame, noise, misses, reports at
// 25 Hz with diagnostics, team frames, and the robot-side view.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/sim/perception.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A known line-up: team 0's robot 1 at (-5, 0) facing +y, everything else placed exactly.
Formation Known() {
  Formation f{};
  for (int t = 0; t < kTeams; ++t)
    for (int i = 0; i < kRobotsPerTeam; ++i)
      f[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)] = {-10.0 + 4.5 * i,
                                                                     t == 0 ? -6.0 : 6.0, 0};
  f[0][0] = {-5, 0, kPi / 2};
  f[0][1] = {-3, 1, 0};    // a teammate 2 m ahead-right... in robot 1's frame (x fwd = +y)
  f[1][0] = {8, 0, kPi};   // an opponent 13 m away: seen
  f[1][1] = {11, 0, kPi};  // 16 m away: not seen
  return f;
}

PerceptionConfig Exact() {
  PerceptionConfig c;
  c.noise = false;
  return c;
}

TEST(Perception, ExactRelativeFrameWithNoiseOff) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(Known());
  world.PlaceBall({-5, 3, 0});  // 3 m straight ahead of robot 1
  Perception eyes(Exact(), world.config(), 1);
  const RobotReport r = eyes.Look(world.State(), 0, 1);
  EXPECT_EQ(r.robot_id, 1);
  EXPECT_EQ(r.sequence, 1u);
  EXPECT_EQ(r.pose, (sdk::Pose{-5, 0, kPi / 2}));
  ASSERT_TRUE(r.ball.seen);
  EXPECT_NEAR(r.ball.relative.x, 3.0, 1e-12);  // forward
  EXPECT_NEAR(r.ball.relative.y, 0.0, 1e-12);
  EXPECT_NEAR(r.ball.confidence, 1 - 0.6 * 3.0 / 15.0, 1e-12);
  EXPECT_FALSE(r.ball.held);
  // Teammate 2 at (-3, 1): 1 m forward, 2 m to the right (negative y).
  bool found = false;
  for (const SeenRobot& s : r.teammates)
    if (std::abs(s.relative.x - 1.0) < 1e-12 && std::abs(s.relative.y + 2.0) < 1e-12) found = true;
  EXPECT_TRUE(found);
  // The base station's way back to absolute (messages.h) gives the teammate's position.
  const sdk::Vec2 abs = r.pose.position() + sdk::Rotate(r.teammates[0].relative, r.pose.theta);
  EXPECT_NEAR(abs.x, -3.0, 1e-12);
  EXPECT_NEAR(abs.y, 1.0, 1e-12);
}

TEST(Perception, OnlyWithinFifteenMetres) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(Known());
  Perception eyes(Exact(), world.config(), 1);
  const RobotReport r = eyes.Look(world.State(), 0, 1);
  const SimState& s = world.State();
  std::size_t visible_team = 0, visible_opp = 0;
  for (int t = 0; t < kTeams; ++t)
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      if (t == 0 && id == 1) continue;
      const double d = sdk::Distance(s.robot(t, id).pose.position(), {-5, 0});
      if (d <= 15) ++(t == 0 ? visible_team : visible_opp);
    }
  EXPECT_EQ(r.teammates.size(), visible_team);
  EXPECT_EQ(r.opponents.size(), visible_opp);
  for (const auto* list : {&r.teammates, &r.opponents})
    for (const SeenRobot& o : *list) EXPECT_LE(o.relative.Norm(), 15.0);
  // Robot 2 of team 1 at 16 m is not among them, robot 1 at 13 m is.
  bool near = false, far = false;
  for (const SeenRobot& o : r.opponents) {
    if (std::abs(o.relative.Norm() - 13.0) < 1e-9) near = true;
    if (std::abs(o.relative.Norm() - 16.0) < 1e-9) far = true;
  }
  EXPECT_TRUE(near);
  EXPECT_FALSE(far);
}

TEST(Perception, MissesHappenAtTheConfiguredRate) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(Known());
  world.PlaceBall({-5, 3, 0});
  PerceptionConfig c;
  c.miss_probability = 0.2;
  Perception eyes(c, world.config(), 42);
  int misses = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i)
    if (!eyes.Look(world.State(), 0, 1).ball.seen) ++misses;
  EXPECT_NEAR(static_cast<double>(misses) / n, 0.2, 0.02);
  // Same seed, same misses.
  Perception again(c, world.config(), 42);
  int misses_again = 0;
  for (int i = 0; i < n; ++i)
    if (!again.Look(world.State(), 0, 1).ball.seen) ++misses_again;
  EXPECT_EQ(misses, misses_again);
}

TEST(Perception, NoiseGrowsWithDistance) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(Known());
  PerceptionConfig c;
  c.miss_probability = 0;
  auto spread = [&](double dist) {
    world.PlaceBall({-5, dist, 0});
    Perception eyes(c, world.config(), 3);
    double sum2 = 0;
    for (int i = 0; i < 2000; ++i) {
      const RobotReport r = eyes.Look(world.State(), 0, 1);
      sum2 += std::pow(r.ball.relative.x - dist, 2);
    }
    return std::sqrt(sum2 / 2000);
  };
  const double near = spread(1), far = spread(7);
  EXPECT_NEAR(near, 0.02 + 0.01 * 1, 0.004);
  EXPECT_NEAR(far, 0.02 + 0.01 * 7, 0.01);
}

TEST(Perception, ReportsAtTwentyFiveHzWithIncreasingSequenceAndDrainingBattery) {
  SimWorld world(SimConfig{}, 1);
  Perception eyes(PerceptionConfig{}, world.config(), 1);
  std::vector<SimReport> out;
  for (int i = 0; i < 200; ++i) {  // 1 s
    world.Step(world.config().step_s);
    eyes.Update(world.State(), out);
  }
  EXPECT_EQ(out.size(), 250u);  // 10 robots x 25
  std::uint32_t last = 0;
  double first_battery = -1, last_battery = 0;
  for (const SimReport& r : out)
    if (r.team == 1 && r.report.robot_id == 3) {
      EXPECT_EQ(r.report.sequence, last + 1);
      last = r.report.sequence;
      if (first_battery < 0) first_battery = r.report.diagnostics.battery_pct;
      last_battery = r.report.diagnostics.battery_pct;
      EXPECT_GT(r.report.diagnostics.loop_ms, 0);
      EXPECT_GE(r.report.diagnostics.cpu_pct, 0);
      EXPECT_LE(r.report.diagnostics.cpu_pct, 100);
      EXPECT_GT(r.report.diagnostics.cpu_temperature_c, 20);
      EXPECT_EQ(r.report.diagnostics.commit.size(), 7u);
    }
  EXPECT_EQ(last, 25u);
  EXPECT_LT(last_battery, first_battery);
}

// Each strategy tick reads the reports of the period before it: a team whose robots looked later
// in the period plays on a fresher world. Robot k of both teams looks in the same step, so
// neither seat has it; a team's five robots are spread over the period.
TEST(Perception, BothTeamsLookAtTheSameMomentsOfThePeriod) {
  SimWorld world(SimConfig{}, 1);
  Perception eyes(PerceptionConfig{}, world.config(), 1);
  std::vector<SimReport> out;
  std::array<std::array<std::vector<double>, kRobotsPerTeam>, kTeams> at{};
  for (int i = 0; i < 200; ++i) {  // 1 s: 25 frames each
    world.Step(world.config().step_s);
    out.clear();
    eyes.Update(world.State(), out);
    for (const SimReport& r : out)
      at[static_cast<std::size_t>(r.team)][static_cast<std::size_t>(r.report.robot_id - 1)]
          .push_back(r.report.time_s);
  }
  std::vector<double> first;
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    const auto k = static_cast<std::size_t>(id - 1);
    ASSERT_EQ(at[0][k].size(), 25u) << id;
    EXPECT_EQ(at[0][k], at[1][k]) << "robot " << id << " of each team";
    first.push_back(at[0][k].front());
  }
  std::sort(first.begin(), first.end());
  EXPECT_EQ(std::unique(first.begin(), first.end()), first.end()) << "one step per robot id";
  EXPECT_LT(first.back() - first.front(), 0.04);
  EXPECT_GE(first.back() - first.front(), 0.025);  // spread over most of the period
}

TEST(Perception, TeamOneSeesTheFieldInItsOwnFrame) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(KickoffPositions(world.config(), 0));
  Perception eyes(Exact(), world.config(), 1);
  const RobotReport r = eyes.Look(world.State(), 1, 1);  // the keeper at world x = +10.5
  EXPECT_NEAR(r.pose.x, -10.5, 1e-12);                   // defends negative x in its frame
  EXPECT_NEAR(r.pose.theta, 0.0, 1e-12);
  ASSERT_TRUE(r.ball.seen);
  EXPECT_NEAR(r.ball.relative.x, 10.5, 1e-12);  // the ball at the centre, straight ahead
}

TEST(Perception, HeldBallIsReportedHeldAndTheViewIsAbsolute) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(Known());
  world.PlaceRobot(0, 2, {0, 0, 0});
  world.PlaceBall({0.4, 0, 0});
  sdk::Actuation a;
  a.dribble = true;
  world.SetActuation(0, 2, a);
  world.Step(0.1);
  ASSERT_TRUE(world.State().robot(0, 2).holds_ball);
  Perception eyes(Exact(), world.config(), 1);
  const RobotReport r = eyes.Look(world.State(), 0, 2);
  EXPECT_TRUE(r.ball.held);
  EXPECT_EQ(r.ball.dribbler_status, 1);
  EXPECT_NEAR(r.ball.relative.x, 0.35, 1e-9);
  std::vector<sdk::Vec2> obstacles;
  const sdk::RobotView v = eyes.View(world.State(), 0, 2, obstacles);
  EXPECT_TRUE(v.holds_ball);
  EXPECT_TRUE(v.sees_ball);
  EXPECT_NEAR(v.ball.x, 0.35, 1e-9);
  EXPECT_EQ(v.obstacles.size(), r.teammates.size() + r.opponents.size());
  ASSERT_FALSE(v.obstacles.empty());
  // Each obstacle is where a robot really is.
  for (const sdk::Vec2& o : v.obstacles) {
    double best = 1e9;
    for (int t = 0; t < kTeams; ++t)
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        best = std::min(best, sdk::Distance(o, world.State().robot(t, id).pose.position()));
    EXPECT_LT(best, 1e-9);
  }
}

TEST(GroundTruth, EachTeamInItsOwnFrameWithTheBallsOwner) {
  SimWorld world(SimConfig{}, 1);
  world.Reset(KickoffPositions(world.config(), 1));
  world.PlaceRobot(1, 5, {0.4, 0, kPi});
  world.PlaceBall({0.0, 0, 0});
  sdk::Actuation a;
  a.dribble = true;
  world.SetActuation(1, 5, a);
  world.Step(0.1);
  ASSERT_TRUE(world.State().robot(1, 5).holds_ball);
  const sdk::World theirs = GroundTruth(world.State(), world.config(), 1);
  ASSERT_EQ(theirs.team.size(), 5u);
  EXPECT_TRUE(theirs.team[0].goalkeeper);
  EXPECT_NEAR(theirs.team[0].pose.x, -10.5, 1e-12);  // their keeper, in their frame
  EXPECT_EQ(theirs.ball.owner, sdk::BallOwner::kOurs);
  EXPECT_EQ(theirs.ball.owner_id, 5);
  EXPECT_NEAR(theirs.ball.position.x, -0.4 + 0.35, 1e-9);
  const sdk::World ours = GroundTruth(world.State(), world.config(), 0);
  EXPECT_EQ(ours.ball.owner, sdk::BallOwner::kOpponent);
  EXPECT_EQ(ours.ball.owner_id, -1);
  ASSERT_EQ(ours.opponents.size(), 5u);
  EXPECT_NEAR(ours.opponents[0].position.x, 10.5, 1e-12);
}

TEST(Perception, BadConfigIsRefusedByName) {
  PerceptionConfig c;
  c.range_m = 0;
  EXPECT_THROW_MSG(Perception(c, SimConfig{}, 1), Error,
                   "range_m must be positive \\(range_m=0\\)");
  c = PerceptionConfig{};
  c.miss_probability = 1.5;
  EXPECT_THROW_MSG(Perception(c, SimConfig{}, 1), Error, "miss_probability must be in \\[0, 1\\]");
  SimWorld world(SimConfig{}, 1);
  Perception eyes(PerceptionConfig{}, world.config(), 1);
  EXPECT_THROW_MSG(eyes.Look(world.State(), 0, 0), Error, "no robot 0 in team 0");
}

}  // namespace
}  // namespace pbs::sim
