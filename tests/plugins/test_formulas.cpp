// The built-in formula plugins against hand-computed values (seed eq 7.2-7.3, SPEC.md's
// settlement of eq 7.3), and the open-angle goal formula.
#include <cmath>
#include <numbers>

#include "pbs/core/plugin_host.h"
#include "pbs/sdk/formula.h"
#include "plugins/formulas/goal_open_angle/goal_open_angle.h"
#include "test_util.h"

namespace pbs {
namespace {

using sdk::Vec2;

class Formulas : public ::testing::Test {
 protected:
  void SetUp() override { host_.AddStaticPlugins(); }

  double P(const std::string& name, Vec2 from, Vec2 to, std::vector<Vec2> opponents,
           std::vector<ParamOverride> overrides = {},
           std::vector<sdk::Influence>* explain = nullptr) {
    auto f = host_.Create<sdk::Formula>(name);
    const sdk::Params params = host_.ResolveParams(name, overrides);
    sdk::ActionQuery q;
    q.from = from;
    q.to = to;
    q.opponents = opponents;
    q.field = &field_;
    q.shot = name.rfind("goal", 0) == 0;
    return f->Probability(q, params, explain);
  }
  double Pass(Vec2 from, Vec2 to, std::vector<Vec2> opponents = {}) {
    return P("pass_probability", from, to, std::move(opponents));
  }

  PluginHost host_;
  sdk::Field field_;
};

ParamOverride Override(const std::string& name, double value) {
  ParamOverride o;
  o.name = name;
  o.value = value;
  o.file = "test";
  o.pointer = "/" + name;
  return o;
}

TEST_F(Formulas, PassCurvePeaksAtOneAtTheBestDistance) {
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}), 1.0);
  EXPECT_DOUBLE_EQ(Pass({1, 1}, {4, 5}), 1.0);  // 3-4-5: any direction
}

TEST_F(Formulas, PassOneDeviationFromTheBestIsExpMinusHalf) {
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {13, 0}), std::exp(-0.5));  // 5 + 8
  // Below the best distance by 3 m: exp(-9 / 128).
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {2, 0}), std::exp(-9.0 / 128));
  // A deviation override moves the point of exp(-0.5): 5 + 4 m.
  EXPECT_DOUBLE_EQ(P("pass_probability", {0, 0}, {9, 0}, {}, {Override("deviation_m", 4)}),
                   std::exp(-0.5));
}

TEST_F(Formulas, OpponentOnTheLineBlocksThePass) {
  EXPECT_EQ(Pass({0, 0}, {5, 0}, {{2.5, 0}}), 0.0);
  EXPECT_EQ(Pass({0, 0}, {5, 0}, {{2.5, 0.49}}), 0.0);  // delta just under S_robot
}

TEST_F(Formulas, OpponentWithinTheInfluenceRadiusMultipliesByDeltaOverRadius) {
  // delta 0.7 m, radius S * k = 0.5 * 2 = 1 m: factor 0.7.
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{2.0, 0.7}}), 0.7);
  // delta exactly S_robot is not blocked: factor 1/k.
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{3.0, -0.5}}), 0.5);
  // Two opponents multiply; the curve multiplies too (13 m pass).
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {13, 0}, {{2, 0.7}, {9, -0.8}}), std::exp(-0.5) * 0.7 * 0.8);
  // The radius follows influence_factor: k = 4 gives radius 2 m, factor 0.7 / 2.
  EXPECT_DOUBLE_EQ(
      P("pass_probability", {0, 0}, {5, 0}, {{2.0, 0.7}}, {Override("influence_factor", 4)}), 0.35);
}

TEST_F(Formulas, OpponentJustOutsideTheInfluenceRadiusHasNoEffect) {
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{2.0, 1.001}}), 1.0);
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{2.0, -1.0}}), 1.0);  // exactly the radius: not below it
}

TEST_F(Formulas, OpponentWhoseProjectionIsOutsideTheSegmentHasNoEffect) {
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{-0.3, 0.1}}), 1.0);  // behind the passer
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{5.2, 0.0}}), 1.0);   // behind the receiver
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {5, 0}, {{0.0, 0.7}}), 1.0);   // projection exactly at an end
}

TEST_F(Formulas, ExplainListsEachInfluencingOpponent) {
  std::vector<sdk::Influence> why;
  const double p =
      P("pass_probability", {0, 0}, {5, 0}, {{-1, 0}, {2, 0.7}, {4, 0.2}, {3, 3}}, {}, &why);
  EXPECT_EQ(p, 0.0);
  ASSERT_EQ(why.size(), 2u);  // the one behind and the one far away did not count
  EXPECT_EQ(why[0].opponent, 1);
  EXPECT_DOUBLE_EQ(why[0].distance_m, 0.7);
  EXPECT_DOUBLE_EQ(why[0].factor, 0.7);
  EXPECT_EQ(why[1].opponent, 2);
  EXPECT_DOUBLE_EQ(why[1].distance_m, 0.2);
  EXPECT_EQ(why[1].factor, 0.0);
}

TEST_F(Formulas, GoalFormulaUsesTheDistanceToTheGoalCentreAndItsOwnParameters) {
  const Vec2 goal = field_.their_goal();
  EXPECT_DOUBLE_EQ(P("goal_probability", {6, 0}, goal, {}), 1.0);                   // 5 m
  EXPECT_DOUBLE_EQ(P("goal_probability", {3, 0}, goal, {}), std::exp(-9.0 / 128));  // 8 m
  EXPECT_DOUBLE_EQ(P("goal_probability", {11, -13}, goal, {}), std::exp(-0.5));     // 13 m
  EXPECT_DOUBLE_EQ(P("goal_probability", {3, 0}, goal, {}, {Override("best_distance_m", 8)}), 1.0);
  EXPECT_EQ(P("goal_probability", {6, 0}, goal, {{10.5, 0.2}}), 0.0);  // keeper on the line
  EXPECT_DOUBLE_EQ(P("goal_probability", {6, 0}, goal, {{8, 0.9}}), 0.9);
}

TEST_F(Formulas, PassIsSymmetricAndTheGoalFormulaeSayTheyAreNot) {
  EXPECT_TRUE(host_.Create<sdk::Formula>("pass_probability")->IsSymmetric());
  EXPECT_FALSE(host_.Create<sdk::Formula>("goal_probability")->IsSymmetric());
  EXPECT_FALSE(host_.Create<sdk::Formula>("goal_open_angle")->IsSymmetric());
  EXPECT_DOUBLE_EQ(Pass({0, 0}, {7, 1}, {{3, 1.0}}), Pass({7, 1}, {0, 0}, {{3, 1.0}}));
}

TEST_F(Formulas, OpenAngleFullyOpenGoalIsTheCurveAlone) {
  const Vec2 goal = field_.their_goal();
  EXPECT_DOUBLE_EQ(P("goal_open_angle", {6, 0}, goal, {}), 1.0);
  EXPECT_DOUBLE_EQ(P("goal_open_angle", {3, 0}, goal, {}), std::exp(-9.0 / 128));
  // Opponents behind the shooter, behind the goal line or beside the mouth cover nothing.
  EXPECT_DOUBLE_EQ(P("goal_open_angle", {6, 0}, goal, {{4, 0}, {11.3, 0}, {9, 4}}), 1.0);
}

TEST_F(Formulas, OpenAngleHalfCoveredGoalHalvesTheProbability) {
  // Shooter 5 m in front of the centre: the mouth spans [-atan(1/5), atan(1/5)]. An opponent
  // disc (r = 0.5) at 2 m whose shadow starts exactly at angle 0 covers [0, 2 asin(1/4)], more
  // than the upper half of the mouth: half is left open.
  const double half = std::asin(0.25);
  const Vec2 opp{6 + 2 * std::cos(half), 2 * std::sin(half)};
  EXPECT_NEAR(P("goal_open_angle", {6, 0}, field_.their_goal(), {opp}), 0.5, 1e-12);
  // A second opponent in the same shadow changes nothing (the union, not the sum).
  EXPECT_NEAR(P("goal_open_angle", {6, 0}, field_.their_goal(), {opp, opp * 1.0}), 0.5, 1e-12);
  // Its mirror image covers the other half.
  const Vec2 mirror{opp.x, -opp.y};
  EXPECT_NEAR(P("goal_open_angle", {6, 0}, field_.their_goal(), {opp, mirror}), 0.0, 1e-12);
  // Where the line influence of goal_probability blocks (keeper on the centre line), the open
  // angle still sees both posts.
  const double keeper = P("goal_open_angle", {6, 0}, field_.their_goal(), {{10.8, 0}});
  const double edge = std::atan(1.0 / 5), shadow = std::asin(0.5 / 4.8);
  EXPECT_NEAR(keeper, 1 - shadow / edge, 1e-12);
  EXPECT_GT(keeper, 0.0);
}

TEST_F(Formulas, OpenAngleFullyCoveredGoalIsZero) {
  EXPECT_EQ(P("goal_open_angle", {6, 0}, field_.their_goal(), {{7, 0}}), 0.0);
  EXPECT_EQ(P("goal_open_angle", {6, 0}, field_.their_goal(), {{6.3, 0.2}}),
            0.0);                                                            // disc on the shooter
  EXPECT_EQ(P("goal_open_angle", {11.2, 0}, field_.their_goal(), {}), 0.0);  // behind the goal line
}

TEST_F(Formulas, OpenAngleExplainsShadowsAndCopesWithACrowd) {
  sdk::ActionQuery q;
  q.from = {6, 0};
  q.to = field_.their_goal();
  q.field = &field_;
  std::vector<Vec2> crowd;
  for (int i = 0; i < 40; ++i) crowd.push_back({8.0 + 0.05 * i, -3.0 + 0.15 * i});
  q.opponents = crowd;
  std::vector<sdk::Influence> why;
  EXPECT_EQ(formulas::GoalOpenAngle::OpenFraction(q, 0.5, &why), 0.0);
  EXPECT_FALSE(why.empty());
  for (const auto& i : why) {
    EXPECT_GE(i.opponent, 0);
    EXPECT_LT(i.factor, 1.0);
  }
}

// Every shipped formula manifest loads from the build's plugin folder, and the manifest-only
// variant reuses the pass library with its narrower deviation.
TEST(FormulaPlugins, ShippedManifestsLoadAsRealLibraries) {
  PluginHost host;
  host.ScanDir(PBS_BUILD_PLUGIN_DIR, true);
  for (const char* name :
       {"pass_probability", "goal_probability", "goal_open_angle", "pass_probability_precision"}) {
    const PluginInfo& info = host.Require(name, sdk::PluginKind::kFormula, "test", "/");
    EXPECT_THAT(info.manifest.library, ::testing::EndsWith(".so")) << name;
  }
  const PluginInfo& precision = host.Load("pass_probability_precision");
  EXPECT_EQ(precision.implementation, "pass_probability");
  EXPECT_DOUBLE_EQ(precision.defaults.Get("deviation_m"), 4.0);
  EXPECT_DOUBLE_EQ(host.Load("pass_probability").defaults.Get("deviation_m"), 8.0);
}

}  // namespace
}  // namespace pbs
