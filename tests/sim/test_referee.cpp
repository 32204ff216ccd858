// The automatic referee: restarts by who touched the ball last, goals and the conceding team's
// kickoff, halves, the positioning wait and the set-piece radius, on constructed worlds.
#include "pbs/sim/referee.h"

#include <algorithm>

#include "pbs/core/error.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

using sdk::RefboxCommand;

OutEvent Out(OutLine line, double x, double y, int last_touch_team) {
  OutEvent e;
  e.happened = true;
  e.line = line;
  e.where = {x, y};
  e.last_touch_team = last_touch_team;
  return e;
}

TEST(Referee, ThrowInGoesToTheTeamThatDidNotTouchItLast) {
  Referee ref(RefereeConfig{}, SimConfig{});
  Referee::Restart r = ref.RestartFor(Out(OutLine::kSideLine, 3.0, 7.05, 0));
  EXPECT_EQ(r.command, RefboxCommand::kThrowin);
  EXPECT_EQ(r.team, 1);
  EXPECT_DOUBLE_EQ(r.ball.x, 3.0);
  EXPECT_NEAR(r.ball.y, 7.0 - 0.11, 1e-12);  // on the line, the ball touching it
  r = ref.RestartFor(Out(OutLine::kSideLine, -4.0, -7.05, 1));
  EXPECT_EQ(r.team, 0);
  EXPECT_NEAR(r.ball.y, -7.0 + 0.11, 1e-12);
}

TEST(Referee, GoalLineIsACornerWhenTheDefenderTouchedItLastElseAGoalKick) {
  Referee ref(RefereeConfig{}, SimConfig{});
  // Team 1 defends the goal at positive x.
  Referee::Restart r = ref.RestartFor(Out(OutLine::kGoalLine, 11.05, 3.0, 1));
  EXPECT_EQ(r.command, RefboxCommand::kCorner);
  EXPECT_EQ(r.team, 0);
  EXPECT_NEAR(r.ball.x, 11 - 0.3, 1e-12);
  EXPECT_NEAR(r.ball.y, 7 - 0.3, 1e-12);
  r = ref.RestartFor(Out(OutLine::kGoalLine, 11.05, -3.0, 0));
  EXPECT_EQ(r.command, RefboxCommand::kGoalkick);
  EXPECT_EQ(r.team, 1);
  EXPECT_NEAR(r.ball.x, 10.0, 1e-12);
  r = ref.RestartFor(Out(OutLine::kGoalLine, -11.05, -2.0, 0));
  EXPECT_EQ(r.command, RefboxCommand::kCorner);
  EXPECT_EQ(r.team, 1);
  EXPECT_NEAR(r.ball.y, -7 + 0.3, 1e-12);
  r = ref.RestartFor(Out(OutLine::kGoalLine, -11.05, 1.0, 1));
  EXPECT_EQ(r.command, RefboxCommand::kGoalkick);
  EXPECT_EQ(r.team, 0);
}

TEST(Referee, RefusesBadConfig) {
  RefereeConfig c;
  c.duration_s = 0;
  EXPECT_THROW_MSG(Referee(c, SimConfig{}), Error, "duration must be positive");
  c = RefereeConfig{};
  c.restart_delay_s = -1;
  EXPECT_THROW_MSG(Referee(c, SimConfig{}), Error, "must not be negative");
}

/// Steps the world with the referee looking after every step.
void RunFor(SimWorld& world, Referee& ref, double seconds, std::vector<RefereeCall>& calls) {
  const int steps = static_cast<int>(seconds / world.config().step_s + 0.5);
  for (int i = 0; i < steps; ++i) {
    ref.Update(world, calls);
    world.Step(world.config().step_s);
  }
}

std::vector<RefboxCommand> Commands(const std::vector<RefereeCall>& calls) {
  std::vector<RefboxCommand> out;
  for (const auto& c : calls) out.push_back(c.command);
  return out;
}

/// The shipped referee over a one-robot-a-side world, stepped together.
class RefereeTest : public ::testing::Test {
 protected:
  void Run(double seconds) { RunFor(world, ref, seconds, calls); }
  /// Past the kickoff's positioning wait, with the calls so far forgotten; whether play is on.
  bool StartPlay() {
    Run(2.1);
    calls.clear();
    return ref.playing();
  }

  SimWorld world{SimConfig{}, 1};
  Referee ref{RefereeConfig{}, world.config()};
  std::vector<RefereeCall> calls;
};

TEST_F(RefereeTest, KickoffWaitStartThenGoalAndTheConcedingTeamKicksOff) {
  Run(1.0);
  EXPECT_EQ(Commands(calls),
            (std::vector<RefboxCommand>{RefboxCommand::kFirstHalf, RefboxCommand::kKickoff}));
  EXPECT_EQ(calls[1].team, 0);
  EXPECT_FALSE(ref.playing());
  Run(1.1);  // the 2 s positioning wait is over
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[2].command, RefboxCommand::kStart);
  EXPECT_NEAR(calls[2].time_s, 2.0, 0.01);
  EXPECT_TRUE(ref.playing());

  // Team 0 scores: the keeper of team 1 steps aside and the ball rolls into its goal.
  calls.clear();
  world.PlaceRobot(1, 1, {10.5, 4.0, 0});
  world.PlaceBall({9.5, 0.3, 0}, {4.0, 0, 0});
  Run(2.0);
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls[0].command, RefboxCommand::kStop);
  EXPECT_EQ(calls[1].command, RefboxCommand::kGoal);
  EXPECT_EQ(calls[1].team, 0);
  EXPECT_EQ(ref.score()[0], 1);
  EXPECT_EQ(ref.score()[1], 0);
  // After the goal pause, the team that conceded kicks off from the centre.
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[2].command, RefboxCommand::kKickoff);
  EXPECT_EQ(calls[2].team, 1);
  EXPECT_NEAR(world.State().ball.position.x, 0, 0.05);
  EXPECT_NEAR(world.State().robot(1, 5).pose.x, 0.5, 1e-9);  // its kicker at the ball
}

TEST_F(RefereeTest, BallOverTheSideLineIsAThrowInOnTheLineAndOpponentsAreMovedOut) {
  ASSERT_TRUE(StartPlay());
  world.PlaceBall({2.0, 6.5, 0}, {0, 3.0, 0});  // nobody touched it: their half's... x > 0
  Run(1.0);
  ASSERT_EQ(Commands(calls),
            (std::vector<RefboxCommand>{RefboxCommand::kStop, RefboxCommand::kThrowin}));
  EXPECT_EQ(calls[1].team, 1);  // untouched, on team 1's half: team 1 throws in
  EXPECT_EQ(ref.throw_ins(), 1);
  const sdk::Vec2 ball = world.State().ball.position.xy();
  EXPECT_NEAR(ball.y, 7.0 - 0.11, 0.02);
  EXPECT_TRUE(world.State().ball_in_field);
  // A team-0 robot parks next to the ball; at START it is moved out to 3 m.
  world.PlaceRobot(0, 3, {ball.x - 0.5, ball.y - 0.5, 0});
  Run(1.5);
  ASSERT_EQ(calls.back().command, RefboxCommand::kStart);
  EXPECT_NEAR(sdk::Distance(world.State().robot(0, 3).pose.position(), ball), 3.0, 0.05);
}

TEST_F(RefereeTest, BallPushedIntoAGoalDuringTheWaitIsPutBackOnItsSpotNotCounted) {
  Run(0.5);  // the kickoff's positioning wait
  ASSERT_FALSE(ref.playing());
  calls.clear();
  world.PlaceRobot(1, 1, {10.5, 4.0, 0});
  world.PlaceBall({9.5, 0.3, 0}, {5.0, 0, 0});  // a robot pushed the placed ball away
  Run(1.0);
  EXPECT_TRUE(calls.empty()) << "no STOP, no GOAL while play waits to restart";
  EXPECT_EQ(ref.score()[0], 0);
  EXPECT_TRUE(world.State().ball_in_field);
  EXPECT_NEAR(world.State().ball.position.x, 0, 0.05);  // back on the centre spot
  EXPECT_NEAR(world.State().ball.position.y, 0, 0.05);
  Run(1.0);
  ASSERT_EQ(Commands(calls), (std::vector<RefboxCommand>{RefboxCommand::kStart}));
  EXPECT_TRUE(ref.playing());
  EXPECT_NEAR(world.State().ball.position.x, 0, 0.05);
}

TEST_F(RefereeTest, AnUntouchedBallIsDroppedInsideTheFieldLines) {
  ASSERT_TRUE(StartPlay());
  world.PlaceBall({10.8, 6.8, 0});  // at rest in a corner, nobody near
  Run(20.5);
  ASSERT_EQ(Commands(calls),
            (std::vector<RefboxCommand>{RefboxCommand::kStop, RefboxCommand::kDropBall}));
  EXPECT_EQ(ref.drop_balls(), 1);
  EXPECT_NEAR(world.State().ball.position.x, 11.0 - 0.5, 0.02);
  EXPECT_NEAR(world.State().ball.position.y, 7.0 - 0.5, 0.02);
}

TEST(Referee, HalvesAndTheEnd) {
  SimWorld world(SimConfig{}, 1);
  RefereeConfig c;
  c.duration_s = 10;
  Referee ref(c, world.config());
  std::vector<RefereeCall> calls;
  RunFor(world, ref, 6.0, calls);
  const std::vector<RefboxCommand> seen = Commands(calls);
  EXPECT_EQ(ref.half(), 2);
  EXPECT_NE(std::find(seen.begin(), seen.end(), RefboxCommand::kHalfTime), seen.end());
  EXPECT_EQ(calls.back().command, RefboxCommand::kKickoff);
  EXPECT_EQ(calls.back().team, 1);  // the other team kicks off the second half
  RunFor(world, ref, 5.0, calls);
  EXPECT_TRUE(ref.finished());
  EXPECT_EQ(calls.back().command, RefboxCommand::kEndGame);
}

}  // namespace
}  // namespace pbs::sim
