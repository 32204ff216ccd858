// The built-in skills: their declarations (ids and names of seed Table 4, roles, arguments,
// drawings), base-station arguments and intents (7.10.3), and the robot-side step.
#include <cmath>

#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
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
  sdk::SkillCommand Args(const std::string& name, int robot,
                         const std::vector<ParamOverride>& overrides = {}) {
    auto skill = host_.Create<sdk::Skill>(name);
    sdk::SkillCommand cmd;
    cmd.skill_id = skill->Declare().id;
    ctx_.robot_index = robot;
    intent_ = sdk::BallIntent{};
    skill->Arguments(ctx_, host_.ResolveParams(name, overrides), cmd, intent_);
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
  sdk::BallIntent intent_;  ///< of the last Args()
};

TEST_F(Skills, IdsAndNamesAreThoseOfTable4AndEachHasItsRole) {
  const char* plugins[] = {"stop",    "move",  "attack", "kick",
                           "receive", "cover", "defend", "control"};
  const char* names[] = {"Stop", "Move", "Attack", "Kick", "Receive", "Cover", "Defend", "Control"};
  const sdk::SkillRole roles[] = {sdk::SkillRole::kHalt,        sdk::SkillRole::kAnyRobot,
                                  sdk::SkillRole::kNearestBall, sdk::SkillRole::kBallHolder,
                                  sdk::SkillRole::kReceiver,    sdk::SkillRole::kMarker,
                                  sdk::SkillRole::kGoalkeeper,  sdk::SkillRole::kManual};
  for (int i = 0; i < 8; ++i) {
    const sdk::SkillDecl d = host_.Create<sdk::Skill>(plugins[i])->Declare();
    EXPECT_EQ(d.id, i) << plugins[i];
    EXPECT_EQ(d.name, names[i]);
    EXPECT_EQ(d.role, roles[i]) << plugins[i];
    EXPECT_NO_THROW(SkillRegistry::Check(plugins[i], d));
  }
  // Table 4's argument names, in wire order.
  const sdk::SkillDecl kick = host_.Create<sdk::Skill>("kick")->Declare();
  std::vector<std::string> args;
  for (const auto& a : kick.args) args.push_back(a.name);
  EXPECT_EQ(args, (std::vector<std::string>{"T_x", "T_y", "P/K", "D_x", "D_y", "A6", "A7"}));
  EXPECT_EQ(kick.args[0].kind, sdk::SkillArgKind::kPointX);
  EXPECT_EQ(kick.args[2].kind, sdk::SkillArgKind::kFlag);
  EXPECT_EQ(kick.args[3].unit, "m");
  EXPECT_DOUBLE_EQ(kick.args[3].max, 3);
}

TEST_F(Skills, KickReportsItsPassOrShotAsItsIntent) {
  Args("kick", 1);  // robot 2 holds the ball, the play goes on to robot 3
  EXPECT_EQ(intent_.kind, sdk::BallIntent::Kind::kPass);
  EXPECT_EQ(intent_.receiver, 2);
  EXPECT_EQ(intent_.point, (sdk::Vec2{3, 2}));
  Args("kick", 2);  // robot 3 is the play's last robot: a shot
  EXPECT_EQ(intent_.kind, sdk::BallIntent::Kind::kShot);
  EXPECT_EQ(intent_.receiver, -1);
  EXPECT_EQ(intent_.point, field_.their_goal());
  for (const char* name : {"stop", "move", "attack", "receive", "cover", "defend", "control"}) {
    Args(name, 1);
    EXPECT_EQ(intent_.kind, sdk::BallIntent::Kind::kNone) << name;
  }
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
  EXPECT_DOUBLE_EQ(Args("attack", 1).args[2], 0);
  ctx_.restart_first_touch = true;
  EXPECT_DOUBLE_EQ(Args("attack", 1).args[2], 1);
}

TEST_F(Skills, MoveTargetsTheHeatMapAndFacesTheBall) {
  ctx_.has_target = true;
  ctx_.target = {0.5, -2};
  const auto cmd = Args("move", 2);
  EXPECT_EQ(cmd.args, (std::array<double, 7>{0.5, -2, 0, -1.7, 1.0, 0, 0}));
}

TEST_F(Skills, CoverCarriesGoalTheMarkedOpponentAndItsAggressiveness) {
  ctx_.opponent = 0;  // at (1, -1)
  EXPECT_EQ(Args("cover", 2).args, (std::array<double, 7>{-11, 0, 1, -1, 0.75, 0, 0}));
  const ParamOverride aggressive{"aggressiveness", 0.6, false, false, "test.json", "/cover"};
  EXPECT_EQ(Args("cover", 2, {aggressive}).args, (std::array<double, 7>{-11, 0, 1, -1, 0.6, 0, 0}));
  ctx_.opponent = -1;  // nobody to mark: the line to the ball
  EXPECT_EQ(Args("cover", 2).args, (std::array<double, 7>{-11, 0, -1.7, 1.0, 0.75, 0, 0}));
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
  // Holding it, facing the field, it keeps it for the base station to distribute (Kick); left
  // with it for hold_s it kicks it out itself.
  sdk::SkillMemory mem;
  v.holds_ball = true;
  out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}}, &mem);
  EXPECT_DOUBLE_EQ(out.kick_strength, 0);
  EXPECT_TRUE(out.dribble);
  v.time_s = 1.1;
  out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}}, &mem);
  EXPECT_DOUBLE_EQ(out.kick_strength, 1.0);
  v.pose.theta = 1.2;  // facing along its goal line: turns first, never kicks across it
  out = Step("defend", v, {6, {-9.6, 0.5, 0, 0, 0, 0, 0}}, &mem);
  EXPECT_DOUBLE_EQ(out.kick_strength, 0);
  EXPECT_LT(out.angular_velocity_rad_s, 0);
  // A ball an opponent holds (P = 1) is not gone for.
  v.holds_ball = false;
  v.pose.theta = 0;
  out = Step("defend", v, {6, {-9.6, 0.5, 1, 0, 0, 0, 0}});
  EXPECT_FALSE(out.dribble);
}

TEST_F(Skills, KickClearsWhenPressedInOurOwnThirdAndNeverMovesThere) {
  world_.team[1].pose = {-8, 1, 0};            // robot 2, the holder, in our own third
  world_.opponents[0].position = {-7.4, 1.3};  // pressing it
  ctx_.has_target = true;
  ctx_.target = {-6, 2};
  auto cmd = Args("kick", 1);
  EXPECT_DOUBLE_EQ(cmd.args[6], 1) << "a clearance";
  EXPECT_DOUBLE_EQ(cmd.args[3], 0) << "no move with the ball";
  EXPECT_DOUBLE_EQ(cmd.args[4], 0);
  EXPECT_GE(cmd.args[0], 0.5) << "out of our half";
  EXPECT_EQ(intent_.kind, sdk::BallIntent::Kind::kPoint);
  // Not pressed, the play's pass goes on, still without a move in our own third.
  world_.opponents[0].position = {1, -1};
  play_.edge_probability.assign(16, 0.9);
  cmd = Args("kick", 1);
  EXPECT_DOUBLE_EQ(cmd.args[6], 0);
  EXPECT_DOUBLE_EQ(cmd.args[2], 0) << "the pass";
  EXPECT_DOUBLE_EQ(cmd.args[3], 0);
  EXPECT_EQ(intent_.kind, sdk::BallIntent::Kind::kPass);
}

TEST_F(Skills, ControlFollowsDisplacementAndKicks) {
  const auto out = Step("control", View({0, 0, 0}), {7, {1, 0, 0, 2, 0, 0, 0}});
  EXPECT_GT(out.velocity_m_s.x, 1);
  EXPECT_DOUBLE_EQ(out.kick_strength, 1.0);
}

}  // namespace
}  // namespace pbs
