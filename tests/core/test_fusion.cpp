#include <cmath>

#include "pbs/core/fusion.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs {
namespace {

RobotReport Report(int id, double t, sdk::Pose pose) {
  RobotReport r;
  r.robot_id = id;
  r.time_s = t;
  r.pose = pose;
  return r;
}

void SeeBall(RobotReport& r, sdk::Vec2 world, double conf) {
  // Relative in the robot frame: rotate the world offset by -theta.
  r.ball.seen = true;
  r.ball.confidence = conf;
  r.ball.relative = sdk::Rotate(world - r.pose.position(), -r.pose.theta);
}

void SeeOpponent(RobotReport& r, sdk::Vec2 world, double conf = 1) {
  r.opponents.push_back({sdk::Rotate(world - r.pose.position(), -r.pose.theta), conf});
}

TEST(Fusion, BallIsConfidenceAndDistanceWeightedAverage) {
  Fusion f;
  auto a = Report(2, 0, {0, 0, 0.3});
  auto b = Report(3, 0, {4, 0, -1.2});
  SeeBall(a, {2.0, 0.1}, 0.9);   // distance ~2.0: weight 0.9/2.0 = 0.45
  SeeBall(b, {2.2, -0.1}, 0.5);  // distance ~1.8: weight 0.5/1.8
  const auto& w = f.Update({a, b}, 0.0).world;
  const double wa = 0.9 / std::hypot(2.0, 0.1), wb = 0.5 / std::hypot(1.8, 0.1);
  EXPECT_NEAR(w.ball.position.x, (2.0 * wa + 2.2 * wb) / (wa + wb), 1e-9);
  EXPECT_NEAR(w.ball.position.y, (0.1 * wa - 0.1 * wb) / (wa + wb), 1e-9);
  EXPECT_TRUE(w.ball.known);
  EXPECT_TRUE(f.last().ball_outliers.empty());
}

TEST(Fusion, CloseDetectionsCountFullyWithinOneMetre) {
  Fusion f;
  auto a = Report(2, 0, {0, 0, 0});
  auto b = Report(3, 0, {0.5, 0.5, 0});
  SeeBall(a, {0.6, 0}, 0.4);  // within 1 m: weight = confidence
  SeeBall(b, {0.8, 0}, 0.8);
  const auto& w = f.Update({a, b}, 0.0).world;
  EXPECT_NEAR(w.ball.position.x, (0.6 * 0.4 + 0.8 * 0.8) / 1.2, 1e-9);
}

TEST(Fusion, OutlierIsDroppedAndItsRobotFlagged) {
  Fusion f;
  auto a = Report(2, 0, {0, 0, 0}), b = Report(3, 0, {1, 2, 0}), c = Report(4, 0, {2, -2, 0});
  SeeBall(a, {1.0, 0.0}, 0.9);
  SeeBall(b, {1.1, 0.1}, 0.9);
  SeeBall(c, {6.0, 3.0}, 0.9);  // sees something else
  const FusedWorld& fw = f.Update({a, b, c}, 0.0);
  EXPECT_NEAR(fw.world.ball.position.x, 1.05, 0.06);
  ASSERT_EQ(fw.ball_outliers.size(), 1u);
  EXPECT_EQ(fw.ball_outliers[0], 4);
}

TEST(Fusion, HolderDecidesPositionAndOwner) {
  Fusion f;
  auto a = Report(5, 0, {3, 1, M_PI / 2});
  a.ball.held = true;
  auto b = Report(2, 0, {0, 0, 0});
  SeeBall(b, {3.0, 1.3}, 0.9);
  const auto& w = f.Update({a, b}, 0.0).world;
  EXPECT_EQ(w.ball.owner, sdk::BallOwner::kOurs);
  EXPECT_EQ(w.ball.owner_id, 5);
  EXPECT_NEAR(w.ball.position.x, 3.0, 1e-9);
  EXPECT_NEAR(w.ball.position.y, 1.35, 1e-9);
  EXPECT_TRUE(w.team[w.IndexOf(5)].holds_ball);
}

TEST(Fusion, VelocityAndPredictionFromSuccessiveTicks) {
  Fusion f(FusionParams{.velocity_smoothing = 1.0});
  for (int i = 0; i < 3; ++i) {
    auto a = Report(2, i * 0.04, {0, 0, 0});
    SeeBall(a, {1.0 + 0.1 * i, 0}, 0.9);  // 2.5 m/s along +x
    f.Update({a}, i * 0.04);
  }
  EXPECT_NEAR(f.last().world.ball.velocity.x, 2.5, 1e-6);
  EXPECT_NEAR(f.last().ball_prediction.x, 1.2 + 2.5 * 0.5, 1e-6);
}

// A detection that jumps within the track gate over one short tick is not a 25 m/s robot: the
// fused speeds stay inside the situation format's bounds, so the world reads back as a situation.
TEST(Fusion, JumpsWithinTheGateDoNotMakeImpossibleSpeeds) {
  Fusion f(FusionParams{.velocity_smoothing = 1.0, .track_gate_m = 1.0});
  auto a = Report(2, 0, {0, 0, 0});
  SeeOpponent(a, {3.0, 0.0});
  SeeBall(a, {1.0, 0}, 0.9);
  f.Update({a}, 0.0);
  a = Report(2, 0.01, {0, 0, 0});
  SeeOpponent(a, {3.0, 0.9});  // 0.9 m in 10 ms: 90 m/s as a difference
  SeeBall(a, {2.0, 0}, 0.9);   // 1 m in 10 ms: 100 m/s
  const sdk::World& w = f.Update({a}, 0.01).world;
  ASSERT_EQ(w.opponents.size(), 1u);
  EXPECT_NEAR(w.opponents[0].velocity.Norm(), 10.0, 1e-9);
  EXPECT_GT(w.opponents[0].velocity.y, 0);
  EXPECT_NEAR(w.ball.velocity.Norm(), 50.0, 1e-9);
  EXPECT_NO_THROW(WorldFromSituation(SituationToJson(w), "fused"));
}

TEST(Fusion, UnseenBallIsPredictedThenForgotten) {
  Fusion f(FusionParams{.ball_memory_s = 1.0, .velocity_smoothing = 1.0});
  auto a = Report(2, 0, {0, 0, 0});
  SeeBall(a, {1.0, 0}, 0.9);
  f.Update({a}, 0.0);
  a.time_s = 0.1;
  SeeBall(a, {1.1, 0}, 0.9);
  f.Update({a}, 0.1);
  a.ball.seen = false;
  a.time_s = 0.5;
  const auto& w = f.Update({a}, 0.5).world;
  EXPECT_TRUE(w.ball.known);
  EXPECT_NEAR(w.ball.position.x, 1.1 + 1.0 * 0.4, 1e-6);
  EXPECT_NEAR(w.ball.confidence, 0.6, 1e-6);
  a.time_s = 1.2;
  EXPECT_FALSE(f.Update({a}, 1.2).world.ball.known);
}

TEST(Fusion, OpponentsMergedOwnRobotsRemovedTracksAge) {
  Fusion f(FusionParams{.track_timeout_s = 0.5});
  auto a = Report(2, 0, {0, 0, 0.7}), b = Report(3, 0, {4, 3, -2.0});
  SeeOpponent(a, {5.0, 0.0}, 0.8);
  SeeOpponent(b, {5.2, 0.1}, 0.8);  // the same opponent seen twice
  SeeOpponent(a, {4.05, 2.95});     // robot 3 seen as an opponent by robot 2
  SeeOpponent(b, {-2.0, 1.0});
  auto w = f.Update({a, b}, 0.0).world;
  ASSERT_EQ(w.opponents.size(), 2u);
  EXPECT_NEAR(w.opponents[0].position.x, 5.1, 1e-6);
  EXPECT_NEAR(w.opponents[1].position.x, -2.0, 1e-6);
  // Only robot 2 keeps reporting, and sees only the first opponent: the second ages out.
  for (double t = 0.1; t <= 0.71; t += 0.1) {
    auto a2 = Report(2, t, {0, 0, 0.7});
    auto b2 = Report(3, t, {4, 3, -2.0});
    SeeOpponent(a2, {5.1, 0.0});
    w = f.Update({a2, b2}, t).world;
  }
  ASSERT_EQ(w.opponents.size(), 1u);
  EXPECT_NEAR(w.opponents[0].position.x, 5.1, 1e-6);
}

TEST(Fusion, SilentRobotDropsOutDownToOne) {
  Fusion f(FusionParams{.robot_timeout_s = 0.5});
  f.Update({Report(1, 0, {-10, 0, 0}), Report(2, 0, {0, 0, 0})}, 0.0);
  EXPECT_EQ(f.last().world.team.size(), 2u);
  const auto& fw = f.Update({Report(2, 0.6, {0, 0, 0})}, 0.6);
  ASSERT_EQ(fw.world.team.size(), 1u);
  EXPECT_EQ(fw.world.team[0].id, 2);
  ASSERT_EQ(fw.dropped_robots.size(), 1u);
  EXPECT_EQ(fw.dropped_robots[0], 1);
  EXPECT_TRUE(f.Update({}, 1.2).world.team.empty());
}

TEST(Fusion, NewestReportWins) {
  Fusion f;
  auto old_r = Report(2, 0.10, {1, 1, 0});
  auto new_r = Report(2, 0.14, {2, 2, 0});
  f.Update({new_r, old_r}, 0.15);
  EXPECT_EQ(f.last().world.team[0].pose.x, 2);
}

TEST(Fusion, KickIsDetectedWithItsIntent) {
  Fusion f(FusionParams{.velocity_smoothing = 1.0});
  auto a = Report(4, 0, {0, 0, 0});
  a.ball.held = true;
  f.Update({a, Report(5, 0, {5, 0, M_PI})}, 0.0);
  f.NoteKickCommand(4, {5, 0}, false, 5);
  a.ball.held = false;
  a.time_s = 0.04;
  SeeBall(a, {0.6, 0}, 0.9);  // 0.25 m in 40 ms: 6 m/s
  const auto& h = f.Update({a, Report(5, 0.04, {5, 0, M_PI})}, 0.04).history;
  EXPECT_DOUBLE_EQ(h.last_kick_s, 0.04);
  EXPECT_EQ(h.kicker, 0);
  EXPECT_EQ(h.receiver, 1);
  EXPECT_FALSE(h.kick_was_shot);
  EXPECT_EQ(h.kick_target, (sdk::Vec2{5, 0}));
}

TEST(Fusion, OpponentNextToSlowBallOwnsIt) {
  Fusion f;
  auto a = Report(2, 0, {0, 0, 0});
  SeeBall(a, {3, 0}, 0.9);
  SeeOpponent(a, {3.3, 0});
  EXPECT_EQ(f.Update({a}, 0.5).world.ball.owner, sdk::BallOwner::kOpponent);
  EXPECT_EQ(f.last().history.last_owner, sdk::BallOwner::kOpponent);
  EXPECT_DOUBLE_EQ(f.last().history.last_owned_s, 0.5);
}

}  // namespace
}  // namespace pbs
