// Each built-in base map's value at chosen cells against its formula worked out by hand
// (10 cm grid; points are cell centres, x.x5 m, so distances are exact multiples of the cell).
#include <cmath>

#include "tests/maps/map_fixture.h"

namespace pbs {
namespace {

using test::MapFixture;
constexpr float kEps = 1e-5f;

TEST(BaseMaps, DistanceIsEq77AroundTheRobot) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"distance", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), 1.0f, kEps);
  EXPECT_NEAR(f.At(0, {2.05, 0.05}), 1 - 2.0 / 5, kEps);  // radius 5 m, beta 1
  EXPECT_NEAR(f.At(0, {3.05, 4.05}), 0.0f, kEps);         // d = 5: the rim
  EXPECT_NEAR(f.At(0, {0.05, -4.95}), 1 - 5.0 / 5, kEps);
  EXPECT_NEAR(f.At(0, {5.55, 0.05}), 0.0f, kEps);  // outside the stamp
  EXPECT_NEAR(f.At(0, {-1.45, 2.05}), 1 - std::hypot(1.5, 2.0) / 5, kEps);
  // Weighted, and beta from the parameters.
  const int i = f.engine.IndexOf("distance");
  sdk::Params p = f.engine.params(i);
  p.Set(1, 2.0);
  f.engine.SetParams(i, p);
  f.Weights({{"distance", 0.5}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {2.05, 0.05}), 0.5 * (1 - 2 * 2.0 / 5), kEps);
}

TEST(BaseMaps, ZoneIsCentredOnTheAssignedZoneOnly) {
  MapFixture f;
  f.AddRobot({5.05, 5.05});
  f.Weights({{"zone", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {-3.95, 2.05}), 0.0f, kEps);  // no zone yet: nothing placed
  f.anchors[0].has_zone = true;
  f.anchors[0].zone = {-3.95, 2.05};
  f.Compute();
  EXPECT_NEAR(f.At(0, {-3.95, 2.05}), 1.0f, kEps);
  EXPECT_NEAR(f.At(0, {-0.95, 2.05}), 1 - 3.0 / 6, kEps);  // radius 6 m
  EXPECT_NEAR(f.At(0, {5.05, 5.05}), 0.0f, kEps);
}

TEST(BaseMaps, IdealPassIsTheEq72RingAroundThePartner) {
  MapFixture f;
  f.AddRobot({-5.05, 0.05});
  f.Weights({{"ideal_pass", 1.0}});
  f.anchors[0].has_pass_partner = true;
  f.anchors[0].pass_partner = {0.05, 0.05};
  f.Compute();
  auto ring = [](double d) { return std::exp(-(d - 5) * (d - 5) / (2 * 0.8 * 0.8)); };
  EXPECT_NEAR(f.At(0, {5.05, 0.05}), 1.0f, kEps);
  EXPECT_NEAR(f.At(0, {3.05, 4.05}), 1.0f, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 5.85}), ring(5.8), kEps);
  EXPECT_NEAR(f.At(0, {2.05, 0.05}), ring(2.0), kEps);
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), ring(0.0), kEps);
  EXPECT_NEAR(f.At(0, {8.35, 0.05}), 0.0f, kEps);  // beyond 5 + 4 * 0.8 m
  f.anchors[0].has_pass_partner = false;
  f.Compute();
  EXPECT_NEAR(f.At(0, {5.05, 0.05}), 0.0f, kEps);
}

TEST(BaseMaps, IdealGoalIsEq78AroundTheOpponentGoal) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"ideal_goal", 1.0}});
  f.Compute();
  auto hand = [](double x, double y) {
    const double dx = 11 - x, d = std::hypot(11 - x, y);
    return dx / d * std::exp(-(d - 5) * (d - 5) / (2 * 0.8 * 0.8));
  };
  for (sdk::Vec2 p :
       {sdk::Vec2{6.05, 0.05}, {8.05, 3.95}, {6.55, -2.95}, {0.05, 0.05}, {10.95, 6.95}})
    EXPECT_NEAR(f.At(0, p), hand(p.x, p.y), kEps) << p.x << ", " << p.y;
  EXPECT_LT(f.At(0, {11.55, 4.95}), 0.0f);  // behind the goal line the cosine is negative
}

TEST(BaseMaps, ForwardAndCentreField) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"forward_field", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.05, 3.05}), (0.05 + 11) / 22, kEps);
  EXPECT_NEAR(f.At(0, {-10.95, 3.05}), (-10.95 + 11) / 22, kEps);
  EXPECT_NEAR(f.At(0, {11.55, 3.05}), 1.0f, kEps);
  f.Weights({{"centre_field", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {4.05, 3.55}), 1 - 3.55 / 7, kEps);
  EXPECT_NEAR(f.At(0, {4.05, -7.55}), 0.0f, kEps);
}

TEST(BaseMaps, OpponentsCircleIsEq79PerOpponentAndAddsUp) {
  MapFixture f;
  f.AddRobot({-8.05, 0.05});
  f.AddOpponent({0.05, 0.05});
  f.Weights({{"opponents_circle", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {1.55, 0.05}), 0.25 - 1, kEps);
  EXPECT_NEAR(f.At(0, {1.85, 2.45}), (3.0 / 3) * (3.0 / 3) - 1, kEps);  // d = 3: 0 at the rim
  EXPECT_NEAR(f.At(0, {3.15, 0.05}), 0.0f, kEps);
  // Two overlapping opponents add (and the sum is clipped to -1); halved by the weight.
  f.AddOpponent({1.05, 0.05});
  const double each = std::pow(0.5 / 3, 2) - 1;
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.55, 0.05}), -1.0f, kEps);
  f.Weights({{"opponents_circle", 0.5}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.55, 0.05}), 0.5 * 2 * each, kEps);
}

TEST(BaseMaps, TeammatesLeaveOutTheRobotItself) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.AddRobot({2.05, 0.05});
  f.Weights({{"teammates", 1.0}});
  f.Compute();
  // Robot 0 sees only robot 1's circle: at its own cell (d = 2 from robot 1) ...
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), std::pow(2.0 / 3, 2) - 1, kEps);
  EXPECT_NEAR(f.At(0, {2.05, 0.05}), -1.0f, kEps);
  // ... and robot 1 only robot 0's.
  EXPECT_NEAR(f.At(1, {0.05, 0.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(1, {3.05, 0.05}), 0.0f, kEps);
}

TEST(BaseMaps, OpponentsConeIsEq710WarmOnTheBallSide) {
  MapFixture f;
  f.AddRobot({-8.05, 0.05});
  f.AddOpponent({0.05, 0.05});
  f.world.ball.position = {5.05, 0.05};  // ball along +x of the opponent
  f.Weights({{"opponents_cone", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {1.05, 0.05}), (3 - 1.0) / 3, kEps);
  EXPECT_NEAR(f.At(0, {-0.95, 0.05}), -(3 - 1.0) / 3, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 1.05}), 0.0f, kEps);
  EXPECT_NEAR(f.At(0, {1.05, 1.05}), std::cos(M_PI / 4) * (3 - std::sqrt(2.0)) / 3, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), 0.0f, kEps);
  EXPECT_NEAR(f.At(0, {3.25, 0.05}), 0.0f, kEps);
  // Ball at 30 degrees: eps of the cell at offset (2, 1) m is atan2(1, 2) - 30 degrees.
  f.world.ball.position =
      sdk::Vec2{0.05, 0.05} + 4.0 * sdk::Vec2{std::cos(M_PI / 6), std::sin(M_PI / 6)};
  f.Compute();
  EXPECT_NEAR(f.At(0, {2.05, 1.05}),
              std::cos(std::atan2(1.0, 2.0) - M_PI / 6) * (3 - std::sqrt(5.0)) / 3, kEps);
  f.world.ball.known = false;  // no ball, no cone
  f.Compute();
  EXPECT_NEAR(f.At(0, {1.05, 0.05}), 0.0f, kEps);
}

TEST(BaseMaps, CircleFieldAndRadiusWithBall) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"circle_field", 0.5}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {2.05, 0.05}), 0.5f, kEps);
  EXPECT_NEAR(f.At(0, {3.05, 0.05}), 0.5f, kEps);  // the rim belongs to the disc
  EXPECT_NEAR(f.At(0, {4.05, 0.05}), -0.5f, kEps);
  EXPECT_NEAR(f.At(0, {-11.95, -7.95}), -0.5f, kEps);  // far from the stamp: the background
  f.Weights({{"radius_with_ball", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {1.55, 0.05}), 1 - 0.25, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), 1.0f, kEps);
  EXPECT_NEAR(f.At(0, {3.55, 0.05}), 0.0f, kEps);
}

TEST(BaseMaps, DribbleRadiusExcludesEverythingBeyondThreeMetresOfTheGrabPoint) {
  MapFixture f;
  const int r = f.AddRobot({0.05, 0.05});
  f.world.team[0].holds_ball = true;
  f.Weights({{"distance", 1.0}, {"dribble_radius", 1.0}});
  f.anchors[0].has_grab_point = true;
  f.anchors[0].grab_point = {1.05, 0.05};
  f.Compute();
  EXPECT_NEAR(f.At(r, {3.05, 0.05}), 1 - 3.0 / 5, kEps);  // 2 m from the grab point: kept
  EXPECT_NEAR(f.At(r, {-2.55, 0.05}), -1.0f, kEps);       // 3.6 m from it: excluded
  ASSERT_NE(f.engine.rules(0), nullptr);
  const sdk::GridSpec& g = f.engine.grid();
  EXPECT_EQ(f.engine.rules(0)[g.Index(g.Col(-2.55), g.Row(0.05))], 0.0f);
  // A partial weight only scales outside the circle: 1 - w (1 - 0).
  f.Weights({{"distance", 1.0}, {"dribble_radius", 0.5}});
  f.Compute();
  EXPECT_NEAR(f.At(r, {-2.55, 0.05}), 0.5 * (1 - 2.6 / 5), kEps);
  // Without the ball the rule does not apply.
  f.Weights({{"distance", 1.0}, {"dribble_radius", 1.0}});
  f.world.team[0].holds_ball = false;
  f.Compute();
  EXPECT_NEAR(f.At(r, {-2.55, 0.05}), 1 - 2.6 / 5, kEps);
  EXPECT_EQ(f.engine.rules(0), nullptr);
}

TEST(BaseMaps, OutsideFieldExcludesTheBorder) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"forward_field", 1.0}, {"outside_field", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {10.95, 0.05}), (10.95 + 11) / 22, kEps);
  EXPECT_NEAR(f.At(0, {11.05, 0.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 7.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 6.95}), (0.05 + 11) / 22, kEps);
  // The forward field is warmest beyond the goal line, but the target stays inside.
  const TargetResult& t = f.engine.target(0);
  ASSERT_TRUE(t.found);
  EXPECT_NEAR(t.target.x, 10.95, 1e-9);
  EXPECT_NEAR(t.target.y, 0.0, 1e-9);
  EXPECT_EQ(t.region_cells, 140);  // the last column inside, y from -6.95 to 6.95
}

TEST(BaseMaps, StampsAreClippedAtTheGridEdge) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.AddOpponent({-11.95, -7.95});  // the corner cell
  f.AddOpponent({-12.95, 2.05});   // outside the grid: part of its stamp overlaps
  f.AddOpponent({-30.0, 0.0});     // entirely outside: nothing
  f.Weights({{"opponents_circle", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {-11.95, -7.95}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {-10.95, -7.95}), std::pow(1.0 / 3, 2) - 1, kEps);
  EXPECT_NEAR(f.At(0, {-11.95, -5.95}), std::pow(2.0 / 3, 2) - 1, kEps);
  EXPECT_NEAR(f.At(0, {-11.95, 2.05}), std::pow(1.0 / 3, 2) - 1, kEps);
  EXPECT_NEAR(f.At(0, {-10.05, 2.05}), std::pow(2.9 / 3, 2) - 1, kEps);
  EXPECT_NEAR(f.At(0, {-9.85, 2.05}), 0.0f, kEps);
  // The rows below the grid's first row do not wrap around to its last.
  EXPECT_NEAR(f.At(0, {-11.95, 7.95}), 0.0f, kEps);
  EXPECT_NEAR(f.At(0, {11.95, -7.95}), 0.0f, kEps);
}

}  // namespace
}  // namespace pbs
