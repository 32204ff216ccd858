// The built-in skills: base-station arguments (seed Table 4, 7.10.3) and the robot-side step.
#include <cmath>

#include "pbs/core/plugin_host.h"
#include "pbs/sdk/skill.h"
#include "test_util.h"

namespace pbs {
namespace {

class Skills : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.AddStaticPlugins();
    for (auto [id, pose] : {std::pair{1, sdk::Pose{-10, 0, 0}}, std::pair{2, sdk::Pose{-2, 1, 0}},
                            std::pair{3, sdk::Pose{3, 2, 0}}}) {
      sdk::TeamRobot r;
      r.id = id;
      r.pose = pose;
      world_.team.push_back(r);
    }
    sdk::Opponent o;
    o.position = {1, -1};
    world_.opponents.push_back(o);
    world_.ball.position = {-1.7, 1.0};
    play_.team_size = 3;
    play_.holder = 1;
    play_.path = {1, 2, sdk::kGoalNode};
    ctx_.world = &world_;
    ctx_.field = &field_;
    ctx_.play = &play_;
  }
  sdk::SkillCommand Args(const std::string& name, int robot) {
    auto skill = host_.Create<sdk::Skill>(name);
    sdk::SkillCommand cmd;
    cmd.skill_id = skill->Id();
    ctx_.robot_index = robot;
    skill->Arguments(ctx_, host_.ResolveParams(name), cmd);
    return cmd;
  }
  sdk::Actuation Step(const std::string& name, const sdk::RobotView& me,
                      const sdk::SkillCommand& cmd, sdk::SkillMemory* memory = nullptr) {
    auto skill = host_.Create<sdk::Skill>(name);
    sdk::SkillMemory local;
    sdk::Actuation out;
    skill->Step(me, cmd, host_.ResolveParams(name), memory ? *memory : local, out);
    return out;
  }

  PluginHost host_;
  sdk::World world_;
  sdk::Field field_;
  sdk::PlaySummary play_;
  sdk::SkillContext ctx_;
};

TEST_F(Skills, IdsAreThoseOfTable4) {
  const char* names[] = {"stop", "move", "attack", "kick", "receive", "cover", "defend", "control"};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(host_.Create<sdk::Skill>(names[i])->Id(), i) << names[i];
}

TEST_F(Skills, KickPassesToTheNextNodeAndLimitsTheMoveToThreeMetres) {
  ctx_.has_target = true;
  ctx_.target = {3, 5};  // 5 m away from robot 2 at (-2, 1): clipped to 3 m
  const auto cmd = Args("kick", 1);
  EXPECT_EQ(cmd.skill_id, 3);
  EXPECT_DOUBLE_EQ(cmd.args[0], 3);  // robot 3's position
  EXPECT_DOUBLE_EQ(cmd.args[1], 2);
  EXPECT_DOUBLE_EQ(cmd.args[2], 0);  // pass
  EXPECT_NEAR(std::hypot(cmd.args[3], cmd.args[4]), 3.0, 1e-12);
  EXPECT_NEAR(cmd.args[3] / cmd.args[4], 5.0 / 4.0, 1e-12);
}

TEST_F(Skills, KickShootsWhenTheNextNodeIsTheGoal) {
  const auto cmd = Args("kick", 2);
  EXPECT_DOUBLE_EQ(cmd.args[0], 11);
  EXPECT_DOUBLE_EQ(cmd.args[1], 0);
  EXPECT_DOUBLE_EQ(cmd.args[2], 1);  // shot
  EXPECT_DOUBLE_EQ(cmd.args[3], 0);  // no heat-map target: no move
}

TEST_F(Skills, BallSkillsCarryTheFusedBall) {
  for (const char* name : {"attack", "receive", "defend"}) {
    const auto cmd = Args(name, 1);
    EXPECT_DOUBLE_EQ(cmd.args[0], -1.7) << name;
    EXPECT_DOUBLE_EQ(cmd.args[1], 1.0) << name;
  }
  ctx_.slow_approach = true;
  EXPECT_DOUBLE_EQ(Args("attack", 1).args[2], 1);
}

TEST_F(Skills, MoveTargetsTheHeatMapAndFacesTheBall) {
  ctx_.has_target = true;
  ctx_.target = {0.5, -2};
  const auto cmd = Args("move", 2);
  EXPECT_EQ(cmd.args, (std::array<double, 7>{0.5, -2, 0, -1.7, 1.0, 0, 0}));
}

TEST_F(Skills, CoverCarriesGoalOpponentAndAggressiveness) {
  ctx_.has_cover = true;
  ctx_.cover_a = field_.our_goal();
  ctx_.cover_b = {1, -1};
  ctx_.aggressiveness = 0.6;
  EXPECT_EQ(Args("cover", 2).args, (std::array<double, 7>{-11, 0, 1, -1, 0.6, 0, 0}));
  EXPECT_EQ(Args("stop", 2).args, (std::array<double, 7>{}));
}

sdk::RobotView View(sdk::Pose pose) {
  sdk::RobotView v;
  v.pose = pose;
  return v;
}

TEST_F(Skills, MoveDrivesTowardsTargetAndStopsThere) {
  sdk::SkillCommand cmd{1, {4, 0, 1, 4, 5, 0, 0}};
  auto out = Step("move", View({0, 0, 0}), cmd);
  EXPECT_GT(out.velocity_m_s.x, 2.0);
  EXPECT_NEAR(out.velocity_m_s.y, 0, 1e-9);
  EXPECT_GT(out.angular_velocity_rad_s, 0);  // turns towards (4, 5)
  out = Step("move", View({4, 0, 0}), cmd);
  EXPECT_NEAR(out.velocity_m_s.Norm(), 0, 1e-9);
}

TEST_F(Skills, MoveKeepsTheDribblerOnOnlyWhileHoldingTheBall) {
  sdk::SkillCommand cmd{1, {4, 0, 1, 4, 5, 0, 0}};
  sdk::RobotView me = View({0, 0, 0});
  EXPECT_FALSE(Step("move", me, cmd).dribble);
  me.holds_ball = true;
  EXPECT_TRUE(Step("move", me, cmd).dribble);
}

TEST_F(Skills, MoveBendsAroundAnObstacleOnTheWay) {
  const sdk::Vec2 obstacle{1.0, 0.05};
  sdk::RobotView v = View({0, 0, 0});
  v.obstacles = std::span<const sdk::Vec2>(&obstacle, 1);
  const auto out = Step("move", v, {1, {4, 0, 1, 4, 0, 0, 0}});
  EXPECT_LT(out.velocity_m_s.y, -0.5);  // obstacle a little to the left: go right
}

TEST_F(Skills, KickMovesFirstThenKicksWhenAimed) {
  sdk::SkillMemory mem;
  sdk::RobotView v = View({0, 0, 0});
  v.holds_ball = true;
  sdk::SkillCommand cmd{3, {5, 0, 0, 1.0, 0, 0, 0}};
  auto out = Step("kick", v, cmd, &mem);
  EXPECT_GT(out.velocity_m_s.x, 0.5);
  EXPECT_EQ(out.kick_strength, 0);
  v.pose = {1.0, 0, 0};
  v.time_s = 1;
  out = Step("kick", v, cmd, &mem);
  EXPECT_GT(out.kick_strength, 0.1);
  EXPECT_LT(out.kick_strength, 1.0);  // a pass is not a shot
  cmd.args[2] = 1;
  out = Step("kick", v, cmd, &mem);
  EXPECT_DOUBLE_EQ(out.kick_strength, 1.0);
}

TEST_F(Skills, CoverStandsOnTheLineByAggressiveness) {
  const sdk::SkillCommand cmd{5, {-11, 0, -1, 0, 0.5, 0, 0}};
  auto out = Step("cover", View({-6, 0, 0}), cmd);
  EXPECT_NEAR(out.velocity_m_s.Norm(), 0, 1e-9);  // halfway between (-11,0) and (-1,0)
  out = Step("cover", View({-6, 2, 0}), cmd);
  EXPECT_LT(out.velocity_m_s.y, -1);
}

TEST_F(Skills, DefendStaysBetweenBallAndGoalAndPredictsShots) {
  sdk::RobotView v = View({-10.6, 0, 0});
  v.field = &field_;
  v.sees_ball = true;
  v.ball = {-5, 0.4};
  v.ball_velocity = {-6, -1.2};  // crosses x = -10.6 at y = 0.4 - 1.2 * 5.6 / 6 = -0.72
  const auto out = Step("defend", v, {6, {-5, 0.4, 0, 0, 0, 0, 0}});
  EXPECT_LT(out.velocity_m_s.y, -0.5);
}

TEST_F(Skills, DefendClearsALooseBallNearTheGoalAndKicksItAwayFacingTheField) {
  sdk::RobotView v = View({-10.4, 0, 0});
  v.field = &field_;
  v.sees_ball = true;
  v.ball = {-9.6, 0.5};  // loose, 1.5 m from the goal's centre, 0.9 m from the keeper
  sdk::Actuation out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}});
  EXPECT_GT(out.velocity_m_s.x, 1.0);  // goes for it
  EXPECT_TRUE(out.dribble);
  EXPECT_DOUBLE_EQ(out.kick_strength, 0);
  v.ball = {-6, 0.5};  // far out: stays on its arc
  out = Step("defend", v, {6, {-6, 0.5, 0, 0, 0, 0, 0}});
  EXPECT_FALSE(out.dribble);
  v.holds_ball = true;  // holding it, facing the field: kicks
  out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(out.kick_strength, 1.0);
  v.pose.theta = 3.0;  // facing its own goal: turns first, no kick
  out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(out.kick_strength, 0);
  EXPECT_NE(out.angular_velocity_rad_s, 0);
}

TEST_F(Skills, ControlFollowsDisplacementAndKicks) {
  const auto out = Step("control", View({0, 0, 0}), {7, {1, 0, 0, 2, 0, 0, 0}});
  EXPECT_GT(out.velocity_m_s.x, 1);
  EXPECT_DOUBLE_EQ(out.kick_strength, 1.0);
}

}  // namespace
}  // namespace pbs
