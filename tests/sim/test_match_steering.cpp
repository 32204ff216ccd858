// The match as the GUI steers it: RefBox commands from a person reach both teams through the
// protocol and hold the game until START, manual commands replace the strategy's for one robot
// (ours through the robot link, theirs directly), and the link and reports are there to show.
#include <optional>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/messages.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"
#include "pbs/sim/match.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

class MatchSteering : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.AddStaticPlugins();
    options_.seed = 5;
    options_.duration_s = 600;
    options_.ours = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
    options_.theirs = options_.ours;
  }
  void TickUntilPlaying(Match& match) {
    for (int i = 0; i < 200 && !match.referee().playing(); ++i) match.Tick();
    ASSERT_TRUE(match.referee().playing());
  }
  PluginHost host_;
  MatchOptions options_;
};

TEST_F(MatchSteering, ManualStopReachesBothTeamsAndHoldsTheGameUntilStart) {
  Match match(options_, host_, host_);
  TickUntilPlaying(match);
  match.SendRefbox(sdk::RefboxCommand::kStop, -1);
  match.Tick();
  EXPECT_TRUE(match.referee().manual());
  EXPECT_FALSE(match.referee().playing());
  ASSERT_NE(match.decision(0), nullptr);
  EXPECT_EQ(match.decision(0)->phase, GamePhase::kStopped);
  EXPECT_EQ(match.decision(1)->phase, GamePhase::kStopped);
  // Long past the automatic referee's restart delay: still stopped, every robot told to Stop.
  for (int i = 0; i < 150; ++i) match.Tick();
  EXPECT_TRUE(match.referee().manual());
  for (int id = 1; id <= 5; ++id) EXPECT_EQ(match.command(0, id).skill_id, sdk::kSkillStop);
  // A set piece for them, then START: play resumes under the automatic referee.
  match.SendRefbox(sdk::RefboxCommand::kFreekick, 1);
  match.Tick();
  EXPECT_EQ(match.decision(0)->phase, GamePhase::kSetPiece);
  match.SendRefbox(sdk::RefboxCommand::kStart, -1);
  match.Tick();
  EXPECT_TRUE(match.referee().playing());
  EXPECT_FALSE(match.referee().manual());
  EXPECT_EQ(match.decision(0)->phase, GamePhase::kPlaying);
}

TEST_F(MatchSteering, ManualGoalCountsAndManualKickoffCentresTheBall) {
  Match match(options_, host_, host_);
  TickUntilPlaying(match);
  match.SendRefbox(sdk::RefboxCommand::kStop, -1);
  match.SendRefbox(sdk::RefboxCommand::kGoal, 1);
  match.SendRefbox(sdk::RefboxCommand::kKickoff, 0);
  match.Tick();
  EXPECT_EQ(match.referee().score()[1], 1);
  EXPECT_EQ(match.referee().score()[0], 0);
  EXPECT_NEAR(match.state().ball.position.xy().Norm(), 0, 0.3);
  match.SendRefbox(sdk::RefboxCommand::kEndGame, -1);
  match.Tick();
  EXPECT_TRUE(match.finished());
}

TEST_F(MatchSteering, ManualCommandReplacesTheStrategysForOneRobotOfEitherTeam) {
  Match match(options_, host_, host_);
  TickUntilPlaying(match);
  sdk::SkillCommand control;
  control.skill_id = sdk::kSkillControl;
  control.args = {0.5, 0, 0, 0, 0, 0, 0};
  match.SetManualCommand(0, 3, control);
  match.SetManualCommand(1, 2, control);
  match.Tick();
  match.Tick();
  EXPECT_EQ(match.command(0, 3).skill_id, sdk::kSkillControl);  // came through the link
  EXPECT_DOUBLE_EQ(match.command(0, 3).args[0], 0.5);
  EXPECT_EQ(match.command(1, 2).skill_id, sdk::kSkillControl);
  EXPECT_NE(match.command(0, 4).skill_id, sdk::kSkillControl);  // the others keep the strategy's
  match.SetManualCommand(0, 3, std::nullopt);
  match.Tick();
  match.Tick();
  EXPECT_NE(match.command(0, 3).skill_id, sdk::kSkillControl);
  EXPECT_THROW_MSG(match.SetManualCommand(2, 1, control), Error, "no robot 1 in team 2");
  EXPECT_THROW_MSG(match.SetManualCommand(0, 6, control), Error, "no robot 6 in team 0");
}

TEST_F(MatchSteering, ReportsLinkAndStrategiesAreThereToShow) {
  options_.opponent = OpponentKind::kBallChaser;
  Match match(options_, host_, host_);
  for (int i = 0; i < 10; ++i) match.Tick();
  EXPECT_EQ(match.reports().size(), 5u);
  for (const RobotReport& r : match.reports()) EXPECT_TRUE(r.has_diagnostics);
  EXPECT_EQ(match.link().stats(1).state, link::LinkState::kConnected);
  EXPECT_GT(match.link().stats(1).accepted, 5u);
  EXPECT_NE(match.strategy(0), nullptr);
  EXPECT_EQ(match.strategy(1), nullptr);  // the ball chaser is no strategy
  EXPECT_EQ(match.strategy(2), nullptr);
}

TEST_F(MatchSteering, SimulatedRobotsAnswerTheDebugChannel) {
  Match match(options_, host_, host_);
  match.Tick();
  match.link().RequestGains(2);
  for (int i = 0; i < 3; ++i) match.Tick();
  ASSERT_TRUE(match.link().pid(2).known[0].has_value()) << match.link().pid(2).last_error;
  SkillGains g{};
  g[0] = 1.25;
  EXPECT_TRUE(match.link().SetGains(2, 1, g));
  for (int i = 0; i < 3; ++i) match.Tick();
  EXPECT_EQ(match.link().pid(2).set[0].state, link::PidState::kAcknowledged);
  EXPECT_DOUBLE_EQ((*match.link().pid(2).known[0])[0], 1.25);
}

}  // namespace
}  // namespace pbs::sim
