// Each built-in condition at the boundaries of its definition (plugins/conditions/*/ *.h), through
// the plugin host as the tree engine uses it, and the real .so files against their manifests.
#include <gtest/gtest.h>

#include <cmath>

#include "pbs/core/plugin_host.h"
#include "pbs/core/trees.h"
#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

using sdk::kGoalNode;
using test::Scene;

ParamOverride Ov(const std::string& name, double value) {
  ParamOverride o;
  o.name = name;
  o.value = value;
  o.is_integer = std::floor(value) == value;
  return o;
}
ParamOverride Flag(const std::string& name, bool value) {
  ParamOverride o;
  o.name = name;
  o.value = value ? 1 : 0;
  o.is_boolean = true;
  return o;
}

/// One condition with resolved parameters; call it on a scene with a robot and a memory.
struct Cond {
  explicit Cond(const std::string& name, std::vector<ParamOverride> overrides = {})
      : plugin(test::StaticHost().Create<sdk::Condition>(name)),
        params(test::StaticHost().ResolveParams(name, overrides)) {}
  bool operator()(const Scene& s, int robot, sdk::NodeMemory& m) const {
    return plugin->Evaluate(s.Ctx(robot), params, m);
  }
  bool operator()(const Scene& s, int robot = -1) const {
    sdk::NodeMemory m;
    return (*this)(s, robot, m);
  }
  std::shared_ptr<const sdk::Condition> plugin;
  sdk::Params params;
};

TEST(ConditionBall, IsOurPossession) {
  Cond ball("ball");
  Scene s;
  EXPECT_FALSE(ball(s));
  s.GiveBall(2);
  EXPECT_TRUE(ball(s));
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(ball(s));
}

TEST(ConditionShoot, GoalEdgeWithHysteresis) {
  Cond shoot("shoot");
  Scene s;
  s.GiveBall(3);
  s.SetEdge(3, kGoalNode, 0.2649);
  EXPECT_FALSE(shoot(s));
  s.SetEdge(3, kGoalNode, 0.2651);
  sdk::NodeMemory m;
  EXPECT_TRUE(shoot(s, -1, m));
  s.SetEdge(3, kGoalNode, 0.1851);
  EXPECT_TRUE(shoot(s, -1, m));
  s.SetEdge(3, kGoalNode, 0.1849);
  EXPECT_FALSE(shoot(s, -1, m));
  s.SetEdge(3, kGoalNode, 0.9);
  s.play.holder = -1;  // nobody holds the ball: no shot
  EXPECT_FALSE(shoot(s));
}

TEST(ConditionGoalAllowed, RulesOnRestartAndPosition) {
  Scene s;
  EXPECT_FALSE(Cond("goal_allowed")(s));  // no holder
  s.GiveBall(3);                          // at x = 2
  EXPECT_TRUE(Cond("goal_allowed")(s));
  s.history.restart_unplayed = true;
  EXPECT_FALSE(Cond("goal_allowed")(s));
  EXPECT_TRUE(Cond("goal_allowed", {Flag("after_restart", false)})(s));
  s.history.restart_unplayed = false;
  EXPECT_TRUE(Cond("goal_allowed", {Ov("min_x_m", 2)})(s));
  EXPECT_FALSE(Cond("goal_allowed", {Ov("min_x_m", 2.01)})(s));
}

TEST(ConditionGoal, NextActionIsAShotWithHysteresis) {
  Cond goal("goal");
  Scene s;
  s.GiveBall(3, {3, kGoalNode});
  s.SetEdge(3, kGoalNode, 0.2649);
  EXPECT_FALSE(goal(s, 3));
  s.SetEdge(3, kGoalNode, 0.2651);
  EXPECT_TRUE(goal(s, 3));
  EXPECT_FALSE(goal(s, 4));  // not the holder
  // A good shot is not the next action when the best play starts with a pass...
  s.play.path = {3, 4, kGoalNode};
  s.SetEdge(3, kGoalNode, 0.5);
  EXPECT_FALSE(goal(s, 3));
  // ...but once on, a path flipping to a pass does not switch it off while the shot holds.
  sdk::NodeMemory m;
  s.play.path = {3, kGoalNode};
  EXPECT_TRUE(goal(s, 3, m));
  s.play.path = {3, 4, kGoalNode};
  s.SetEdge(3, kGoalNode, 0.1851);
  EXPECT_TRUE(goal(s, 3, m));
  s.SetEdge(3, kGoalNode, 0.1849);
  EXPECT_FALSE(goal(s, 3, m));
}

TEST(ConditionPass, ProposedPassForTheHolderAndTheGame) {
  Cond pass("pass");
  Scene s;
  s.GiveBall(3, {3, 4, kGoalNode});
  s.SetEdge(3, 4, 0.2649);
  EXPECT_FALSE(pass(s));
  EXPECT_FALSE(pass(s, 3));
  s.SetEdge(3, 4, 0.2651);
  EXPECT_TRUE(pass(s));
  EXPECT_TRUE(pass(s, 3));
  // The best play shoots: the alternative's first pass counts.
  s.play.path = {3, kGoalNode};
  s.play.alternative = {3, 2, kGoalNode};
  s.SetEdge(3, 2, 0.3);
  EXPECT_TRUE(pass(s));
  s.play.alternative = {};
  EXPECT_FALSE(pass(s));
}

TEST(ConditionPass, PassIntoTheRobotAlongTheBestPlay) {
  Cond pass("pass");
  Scene s;
  s.GiveBall(3, {3, 4, 2, kGoalNode});
  s.SetEdge(3, 4, 0.3);
  s.SetEdge(4, 2, 0.2);
  EXPECT_TRUE(pass(s, 4));
  EXPECT_FALSE(pass(s, 2));
  s.SetEdge(4, 2, 0.27);
  EXPECT_TRUE(pass(s, 2));
  EXPECT_FALSE(pass(s, 1));  // not on the play
  sdk::NodeMemory m;
  EXPECT_TRUE(pass(s, 2, m));
  s.SetEdge(4, 2, 0.1851);
  EXPECT_TRUE(pass(s, 2, m));
  s.SetEdge(4, 2, 0.1849);
  EXPECT_FALSE(pass(s, 2, m));
}

TEST(ConditionPass, ThresholdAndMarginAreParameters) {
  Scene s;
  s.GiveBall(3, {3, 4, kGoalNode});
  s.SetEdge(3, 4, 0.5);
  EXPECT_FALSE(Cond("pass", {Ov("threshold", 0.5), Ov("margin", 0.01)})(s));
  EXPECT_TRUE(Cond("pass", {Ov("threshold", 0.5), Ov("margin", 0)})(s));
}

TEST(ConditionKnownBall, KnownWithEnoughConfidence) {
  Scene s;
  s.world.ball.confidence = 0.1;
  EXPECT_TRUE(Cond("known_ball")(s));
  s.world.ball.confidence = 0.0999;
  EXPECT_FALSE(Cond("known_ball")(s));
  s.world.ball.confidence = 1;
  s.world.ball.known = false;
  EXPECT_FALSE(Cond("known_ball")(s));
}

TEST(ConditionFree, UnownedLongEnoughOrNobodyNear) {
  Cond free("free");
  Scene s;
  s.world.ball.position = {2, -1.01};  // 0.99 m from robot 3 at (2, -2)
  s.history.last_owned_s = s.time_s - 4.99;
  EXPECT_FALSE(free(s));
  s.history.last_owned_s = s.time_s - 5;
  EXPECT_TRUE(free(s));
  s.history.last_owned_s = s.time_s - 1;
  s.world.ball.position = {2, -0.99};  // 1.01 m
  EXPECT_TRUE(free(s));
  s.world.opponents.push_back({{2.5, -0.99}, {}, 1});  // an opponent 0.5 m away
  EXPECT_FALSE(free(s));
  s.world.opponents.clear();
  EXPECT_FALSE(Cond("free", {Ov("radius_m", 0)})(s));  // distance rule off
  s.GiveBall(3);
  s.history.last_owned_s = s.time_s - 10;
  EXPECT_FALSE(free(s));  // owned
}

TEST(ConditionOurBall, PossessionIncludesOurBallInFlight) {
  Cond ours("our_ball");
  Scene s;
  s.GiveBall(2);
  EXPECT_TRUE(ours(s, 1));
  s.world.ball.owner = sdk::BallOwner::kNone;
  s.history.last_owned_s = s.time_s - 4.99;
  EXPECT_TRUE(ours(s, 1));
  s.history.last_owned_s = s.time_s - 5;
  EXPECT_FALSE(ours(s, 1));
  s.history.last_owned_s = s.time_s - 1;
  s.history.last_owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(ours(s, 1));
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(ours(s, 1));
}

TEST(ConditionOurBall, ClosestMeansUnownedAndOursNearest) {
  Cond closest("our_ball", {Flag("closest", true)});
  Scene s;
  s.world.ball.position = {2, -3};                   // robot 3 at 1 m
  s.world.opponents.push_back({{2, -4.01}, {}, 1});  // 1.01 m
  EXPECT_TRUE(closest(s));
  s.world.opponents[0].position = {2, -4};  // a tie is not ours
  EXPECT_FALSE(closest(s));
  s.world.opponents[0].position = {2, -3.5};
  EXPECT_FALSE(closest(s));
  // The goalkeeper does not count.
  s.world.ball.position = {-10, 0};
  s.world.opponents[0].position = {-7, 0};
  EXPECT_FALSE(closest(s));
  s.world.opponents.clear();
  EXPECT_TRUE(closest(s));
  s.GiveBall(3);
  EXPECT_FALSE(closest(s));
}

TEST(ConditionOurBall, ClosestWithAMarginAndAHoldDoesNotFlickerOnAContestedBall) {
  Cond closest("our_ball", {Flag("closest", true), Ov("margin_m", 0.3), Ov("hold_s", 0.08)});
  Scene s;
  s.world.ball.position = {2, -3};                  // robot 3 at 1 m
  s.world.opponents.push_back({{2, -4.2}, {}, 1});  // 1.2 m: nearer by 0.2 m, not by the margin
  sdk::NodeMemory m;
  EXPECT_FALSE(closest(s, -1, m));
  s.world.opponents[0].position = {2, -4.4};  // by 0.4 m: taken once it held 0.08 s
  EXPECT_FALSE(closest(s, -1, m));
  s.time_s += 0.04;
  EXPECT_FALSE(closest(s, -1, m));
  s.time_s += 0.04;
  EXPECT_TRUE(closest(s, -1, m));
  s.time_s += 0.04;
  s.world.opponents[0].position = {2, -3.9};  // theirs nearer by 0.1 m: within the margin
  EXPECT_TRUE(closest(s, -1, m));
  s.time_s += 0.04;
  s.world.ball.owner = sdk::BallOwner::kOpponent;  // an ownership seen for one tick
  EXPECT_TRUE(closest(s, -1, m));
  s.time_s += 0.04;
  s.world.ball.owner = sdk::BallOwner::kNone;
  EXPECT_TRUE(closest(s, -1, m));
  s.world.opponents[0].position = {2, -3.6};  // theirs nearer by 0.4 m, for good
  for (int k = 0; k < 2; ++k) {
    s.time_s += 0.04;
    EXPECT_TRUE(closest(s, -1, m)) << k;
  }
  s.time_s += 0.04;
  EXPECT_FALSE(closest(s, -1, m));
  // The defaults are the seed's definition: strictly nearer, at once.
  Cond strict("our_ball", {Flag("closest", true)});
  sdk::NodeMemory sm;
  s.world.opponents[0].position = {2, -4.01};
  EXPECT_TRUE(strict(s, -1, sm));
  s.world.opponents[0].position = {2, -3.99};
  EXPECT_FALSE(strict(s, -1, sm));
}

TEST(ConditionTransition, WindowAfterTheKickThenHeading) {
  Cond transition("transition");
  Scene s;
  EXPECT_FALSE(transition(s));  // no kick yet
  s.Kicked(3, {6, -2}, 0.49, {3, -2}, {0, 0});
  EXPECT_TRUE(transition(s));
  s.Kicked(3, {6, -2}, 0.5, {3, -2}, {0, 0});
  EXPECT_FALSE(transition(s));
  const double deg = 3.14159265358979323846 / 180;
  s.Kicked(3, {6, -2}, 1, {3, -2}, {std::cos(9.9 * deg) * 4, std::sin(9.9 * deg) * 4});
  EXPECT_TRUE(transition(s));
  s.Kicked(3, {6, -2}, 1, {3, -2}, {std::cos(10.1 * deg) * 4, std::sin(10.1 * deg) * 4});
  EXPECT_FALSE(transition(s));
  s.Kicked(3, {6, -2}, 1, {3, -2}, {0.29, 0});
  EXPECT_FALSE(transition(s));  // too slow
  s.Kicked(3, {6, -2}, 1, {7, -2}, {3, 0});
  EXPECT_FALSE(transition(s));  // rolled past the target
  s.Kicked(3, {6, -2}, 0.2, {3, -2}, {3, 0});
  s.history.last_owned_s = s.time_s - 0.1;  // somebody had it after the kick
  EXPECT_FALSE(transition(s));
  s.Kicked(3, {6, -2}, 0.2, {3, -2}, {3, 0});
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(transition(s));
}

TEST(ConditionTransitionKind, PassOrShot) {
  Scene s;
  EXPECT_FALSE(Cond("transition_pass")(s));
  EXPECT_FALSE(Cond("transition_goal")(s));
  s.Kicked(3, {4, 3}, 0.2, {3, 0}, {1, 3}, false);
  EXPECT_TRUE(Cond("transition_pass")(s));
  EXPECT_FALSE(Cond("transition_goal")(s));
  s.history.kick_was_shot = true;
  EXPECT_FALSE(Cond("transition_pass")(s));
  EXPECT_TRUE(Cond("transition_goal")(s));
}

TEST(ConditionOpponent, OpponentBallOrNearer) {
  Cond opponent("opponent");
  Scene s;
  s.world.ball.position = {2, -3};  // robot 3 at 1 m
  EXPECT_FALSE(opponent(s));        // no opponents
  s.world.opponents.push_back({{2, -3.99}, {}, 1});
  EXPECT_TRUE(opponent(s));
  s.world.opponents[0].position = {2, -4};  // a tie is not theirs either
  EXPECT_FALSE(opponent(s));
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_TRUE(opponent(s));
  s.GiveBall(3);
  EXPECT_FALSE(opponent(s));
  Scene alone(std::vector<sdk::Vec2>{});
  alone.world.opponents.push_back({{5, 5}, {}, 1});
  EXPECT_TRUE(opponent(alone));  // only a goalkeeper of ours
}

TEST(ConditionInPath, OnTheBestPlayOrTheAlternative) {
  Cond in_path("in_path");
  Scene s;
  s.GiveBall(3, {3, 4, kGoalNode}, {3, 2, kGoalNode});
  EXPECT_TRUE(in_path(s, 3));
  EXPECT_TRUE(in_path(s, 4));
  EXPECT_FALSE(in_path(s, 2));
  EXPECT_TRUE(Cond("in_path", {Flag("include_alternative", true)})(s, 2));
  EXPECT_FALSE(Cond("in_path", {Flag("include_alternative", true)})(s, 1));
  EXPECT_FALSE(in_path(s, -1));
}

TEST(ConditionMyAndFriendBall, WhoOfOursHoldsIt) {
  Scene s;
  EXPECT_FALSE(Cond("my_ball")(s, 3));
  EXPECT_FALSE(Cond("friend_ball")(s, 3));
  s.GiveBall(3);
  EXPECT_TRUE(Cond("my_ball")(s, 3));
  EXPECT_FALSE(Cond("friend_ball")(s, 3));
  EXPECT_FALSE(Cond("my_ball")(s, 4));
  EXPECT_TRUE(Cond("friend_ball")(s, 4));
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(Cond("my_ball")(s, 3));
  EXPECT_FALSE(Cond("friend_ball")(s, 4));
}

TEST(ConditionLPass, LineOfPassFromTheHolder) {
  Cond lpass("lpass");
  Scene s;
  EXPECT_FALSE(lpass(s, 2));  // nobody holds the ball
  s.GiveBall(3, {3, 4, kGoalNode});
  s.SetEdge(3, 2, 0.225);
  EXPECT_TRUE(lpass(s, 2));
  s.SetEdge(3, 2, 0.2249);
  EXPECT_FALSE(lpass(s, 2));
  EXPECT_FALSE(lpass(s, 3));  // the holder has no line to itself
  s.SetEdge(3, 1, 0.5);
  EXPECT_FALSE(lpass(s, 2));
  EXPECT_TRUE(Cond("lpass", {Flag("any_robot", true)})(s, 2));
}

TEST(ConditionNearBall, NearestFieldRobotWithDistanceHysteresis) {
  Cond near("near_ball");
  Scene s({{0, 0}, {0, 3}});  // robots 1 and 2
  s.world.ball.position = {0, 1.4};
  EXPECT_TRUE(near(s, 1));
  EXPECT_FALSE(near(s, 2));
  s.world.ball.position = {0, 1.5};  // a tie: the lower index
  EXPECT_TRUE(near(s, 1));
  EXPECT_FALSE(near(s, 2));
  EXPECT_FALSE(near(s, 0));  // the goalkeeper
  // Held: robot 1 was nearest; robot 2 becomes nearer by 0.19 m, then by 0.21 m.
  sdk::NodeMemory m1, m2;
  s.world.ball.position = {0, 1.4};
  EXPECT_TRUE(near(s, 1, m1));
  EXPECT_FALSE(near(s, 2, m2));
  s.world.ball.position = {0, 1.595};  // d1 1.595, d2 1.405
  EXPECT_TRUE(near(s, 1, m1));
  EXPECT_FALSE(near(s, 2, m2));
  s.world.ball.position = {0, 1.605};  // d1 1.605, d2 1.395
  EXPECT_FALSE(near(s, 1, m1));
  EXPECT_TRUE(near(s, 2, m2));
  Scene k({{3, 0}});
  k.world.ball.position = {-10, 0};
  EXPECT_FALSE(near(k, 0));
  EXPECT_TRUE(Cond("near_ball", {Flag("include_goalkeeper", true)})(k, 0));
}

TEST(ConditionTimeout, OpponentHeldTheBallLongEnough) {
  Cond timeout("timeout");
  Scene s;
  s.OpponentBall({2, -4});
  sdk::NodeMemory m;
  EXPECT_FALSE(timeout(s, 3, m));
  s.Advance(2.99);
  EXPECT_FALSE(timeout(s, 3, m));
  s.Advance(0.01);
  EXPECT_TRUE(timeout(s, 3, m));
  s.world.ball.owner = sdk::BallOwner::kNone;  // lost it: the timer clears
  EXPECT_FALSE(timeout(s, 3, m));
  s.world.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(timeout(s, 3, m));
  s.Advance(1);
  EXPECT_FALSE(Cond("timeout", {Ov("timeout_s", 1.5)})(s, 3, m));
  s.Advance(0.5);
  EXPECT_TRUE(Cond("timeout", {Ov("timeout_s", 1.5)})(s, 3, m));
}

TEST(ConditionDefending, CoveringOrNearestToANearbyOpponent) {
  Cond defending("defending");
  Scene s;                                          // robot 2 at (0, 2)
  s.world.opponents.push_back({{0, 4.99}, {}, 1});  // 2.99 m from robot 2, nearest to it
  EXPECT_TRUE(defending(s, 2));
  s.world.opponents[0].position = {0, 5.01};
  EXPECT_FALSE(defending(s, 2));
  s.world.opponents[0].position = {3.5, 3};  // within 3 m of robot 2 but nearer robot 4
  EXPECT_FALSE(defending(s, 2));
  EXPECT_TRUE(defending(s, 4));
  s.covering[1] = 0;  // robot 1 covered opponent 0 on the last tick
  EXPECT_TRUE(defending(s, 1));
  EXPECT_FALSE(Cond("defending", {Flag("use_assignment", false)})(s, 1));
  EXPECT_FALSE(Cond("defending", {Ov("radius_m", 0)})(s, 4));
  s.covering[0] = 0;
  EXPECT_FALSE(defending(s, 0));  // the goalkeeper never is
}

TEST(ConditionPlugins, RealLibrariesMatchTheirManifestsAndRunTheTrees) {
  PluginHost host;
  host.ScanDir(PBS_BUILD_PLUGIN_DIR, true);
  const std::vector<std::string> expected = {
      "ball",           "defending",  "free",  "friend_ball", "goal",       "goal_allowed",
      "in_path",        "known_ball", "lpass", "my_ball",     "near_ball",  "opponent",
      "our_ball",       "pass",       "shoot", "timeout",     "transition", "transition_goal",
      "transition_pass"};
  EXPECT_EQ(host.Names(sdk::PluginKind::kCondition), expected);
  for (const auto& name : expected) {
    const PluginInfo& info = host.Load(name);
    EXPECT_EQ(info.implementation, name);
    EXPECT_FALSE(info.manifest.description.empty()) << name;
  }
  TreeOptions options{&host, test::BuiltinMapNames(), nullptr, nullptr};
  auto game = Tree::Load(test::SourceTree("game.json"), TreeKind::kGame, options);
  auto player = Tree::Load(test::SourceTree("player.json"), TreeKind::kPlayer, options);
  Scene s;
  s.GiveBall(3, {3, 4, kGoalNode});
  s.SetEdge(3, 4, 0.5);
  TreeMemory gm, pm;
  EXPECT_EQ(game->Evaluate(s.Ctx(), gm).name, "Ball/!Shoot/Pass");
  EXPECT_EQ(player->Evaluate(s.Ctx(4), pm).name, "OurBall/InPath/FriendBall/Pass");
}

}  // namespace
}  // namespace pbs
