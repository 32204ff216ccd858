// The yardstick teams (zone, press) and the match figures they are read by: who goes for a
// loose ball, standing still when play is stopped, passes and shots in a match, the same match
// for the same seed, interceptions, and an own goal counted for the team that scored it.
#include "pbs/sim/opponents.h"

#include <cstring>

#include "match_test_util.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sim/perception.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

class OpponentsTest : public ::testing::Test {
 protected:
  void SetUp() override { host_.AddStaticPlugins(); }
  /// Team 1's skills after one decision on a loose ball at (2, 1) (world frame).
  std::vector<int> SkillsOnALooseBall(OpponentKind kind, bool playing) {
    SimWorld world(SimConfig{}, 1);
    Perception eyes(PerceptionConfig{}, world.config(), 1);
    SimRobotRunner runner(world, eyes, LoadSkills(host_));
    world.PlaceBall({2, 1, 0});
    auto team = MakeOpponentTeam(kind, 7);
    team->Command(world.State(), world.config(), 1, playing, runner);
    std::vector<int> skills;
    for (int id = 1; id <= kRobotsPerTeam; ++id) skills.push_back(runner.command(1, id).skill_id);
    return skills;
  }
  PluginHost host_;
};

int Count(const std::vector<int>& v, int x) {
  return static_cast<int>(std::count(v.begin(), v.end(), x));
}

TEST_F(OpponentsTest, AZoneSendsOneRobotToALooseBallAPressTwoAndBothKeepAKeeper) {
  const std::vector<int> zone = SkillsOnALooseBall(OpponentKind::kZone, true);
  EXPECT_EQ(zone[0], sdk::kSkillDefend);
  EXPECT_EQ(Count(zone, sdk::kSkillAttack), 1);
  EXPECT_EQ(Count(zone, sdk::kSkillMove), 3);  // the others hold their zones
  const std::vector<int> press = SkillsOnALooseBall(OpponentKind::kPress, true);
  EXPECT_EQ(press[0], sdk::kSkillDefend);
  EXPECT_EQ(Count(press, sdk::kSkillAttack), 2);
  EXPECT_EQ(Count(press, sdk::kSkillCover), 2);  // in the lanes to our robots nearest the ball
  for (OpponentKind k : {OpponentKind::kZone, OpponentKind::kPress})
    EXPECT_EQ(Count(SkillsOnALooseBall(k, false), sdk::kSkillStop), kRobotsPerTeam);
}

TEST_F(OpponentsTest, NamesAndTheStrategyIsNotAYardstick) {
  EXPECT_EQ(OpponentKindFromName("zone"), OpponentKind::kZone);
  EXPECT_EQ(OpponentKindFromName("press"), OpponentKind::kPress);
  EXPECT_EQ(OpponentKindFromName("ball-chaser"), OpponentKind::kBallChaser);
  EXPECT_FALSE(OpponentKindFromName("pressing").has_value());
  for (const std::string& n : OpponentKindNames()) EXPECT_EQ(ToString(*OpponentKindFromName(n)), n);
  EXPECT_THROW_MSG(MakeOpponentTeam(OpponentKind::kPbs, 1), Error, "'pbs' is a strategy");
}

TEST_F(OpponentsTest, ZoneAndPressPassShootAndAreInterceptedInAMatch) {
  for (OpponentKind k : {OpponentKind::kZone, OpponentKind::kPress}) {
    Match match(test::ShippedMatch(1001, 180, k), host_, host_);
    match.Run();
    const MatchStats& s = match.stats();
    const TeamStats& them = s.teams[1];
    EXPECT_GT(them.passes_tried, 0) << ToString(k);
    EXPECT_GT(them.passes_completed, 0) << ToString(k);
    EXPECT_LE(them.passes_completed, them.passes_tried) << ToString(k);
    EXPECT_GT(them.shots, 0) << ToString(k);
    EXPECT_GT(them.possession_s, 0) << ToString(k);
    EXPECT_GT(s.teams[0].interceptions + them.interceptions, 0) << ToString(k);
    EXPECT_LE(s.teams[0].interceptions, them.kicks) << ToString(k);
    const Json j = MatchStatsToJson(s, match.options());
    EXPECT_EQ(j["teams"][1]["player"], ToString(k));
    EXPECT_EQ(j["teams"][0]["interceptions"], s.teams[0].interceptions);
    EXPECT_TRUE(j["teams"][1].contains("own_goals"));
  }
}

TEST_F(OpponentsTest, TheSameSeedPlaysTheSameMatchAnotherSeedAnother) {
  auto play = [&](std::uint32_t seed) {
    Match match(test::ShippedMatch(seed, 40, OpponentKind::kPress), host_, host_);
    match.Run();
    return std::make_pair(match.stats(), match.state());
  };
  const auto a = play(1002), b = play(1002), c = play(1003);
  EXPECT_EQ(a.first.teams[1].kicks, b.first.teams[1].kicks);
  EXPECT_EQ(a.first.teams[1].possession_s, b.first.teams[1].possession_s);
  EXPECT_EQ(0, std::memcmp(&a.second.ball.position, &b.second.ball.position, sizeof(Vec3)));
  EXPECT_NE(0, std::memcmp(&a.second.ball.position, &c.second.ball.position, sizeof(Vec3)));
}

TEST_F(OpponentsTest, AKickIntoOurOwnGoalIsAnOwnGoalAndTheirGoal) {
  Match match(test::ShippedMatch(1, 30, OpponentKind::kStatic), host_, host_);
  for (int i = 0; i < 200 && !match.referee().playing(); ++i) match.Tick();
  ASSERT_TRUE(match.referee().playing());
  // Our keeper and the others step out of the way, our kicker takes the ball and turns on our
  // goal.
  for (int id = 1; id <= 4; ++id)
    match.SetManualCommand(0, id,
                           sdk::SkillCommand{sdk::kSkillMove, {-2.0 * id, 5.5, 0, 0, 0, 0, 0}});
  match.SetManualCommand(0, 5, sdk::SkillCommand{sdk::kSkillAttack, {0, 0, 0, 0, 0, 0, 0}});
  for (int i = 0; i < 100; ++i) match.Tick();
  ASSERT_EQ(match.state().ball.holder_team, 0);
  const double x = match.state().robot(0, 5).pose.x;  // turn with the ball, then shoot
  match.SetManualCommand(0, 5, sdk::SkillCommand{sdk::kSkillMove, {x, 0, 1, -11, 0, 0, 0}});
  for (int i = 0; i < 50; ++i) match.Tick();
  match.SetManualCommand(0, 5, sdk::SkillCommand{sdk::kSkillKick, {-11, 0, 1, 0, 0, 0, 0}});
  for (int i = 0; i < 150 && match.referee().score()[1] == 0; ++i) match.Tick();
  EXPECT_EQ(match.referee().score()[1], 1);
  EXPECT_EQ(match.stats().teams[0].own_goals, 1);
  EXPECT_EQ(match.stats().teams[1].own_goals, 0);
}

}  // namespace
}  // namespace pbs::sim
