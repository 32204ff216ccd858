// Cover as the seed team's base station sends it reaches, in PBS's simulator, the point their
// Webots controller goes to for the same bytes (RobotControllerV5/Robot.py COVER: a6 / 100 of
// the way from (a1, a2) to (a3, a4)). The bytes are decoded by the lar-text codec, as `pbs sim`
// decodes a datagram.
#include <cmath>

#include "pbs/core/link/codec.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sim/robot_runner.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Robot.COVER on the received packet, in metres.
sdk::Vec2 WebotsCoverTarget(const std::array<int, 8>& packet) {
  const double x1 = packet[1] / 100.0, y1 = packet[2] / 100.0, x2 = packet[3] / 100.0,
               y2 = packet[4] / 100.0, frac = packet[6] / 100.0;
  const double dist = std::hypot(x2 - x1, y2 - y1), ang = std::atan2(x2 - x1, y2 - y1);
  return {x1 + dist * frac * std::sin(ang), y1 + dist * frac * std::cos(ang)};
}

TEST(LarTextCover, LandsWhereTheSeedsBytesPutTheWebotsRobot) {
  PluginHost host;
  host.AddStaticPlugins();
  // strategy.py: [COVER, opponent x, y, -11, 0, 0.5, 0.2, 0], sent as robot.py sendInfo does.
  const std::array<int, 8> packet = {5, 300, 150, -1100, 0, 50, 20, 0};
  std::string text = "[";
  for (std::size_t i = 0; i < packet.size(); ++i) {
    if (i) text += ", ";
    text += std::to_string(packet[i]);
  }
  text += "]";
  const auto codec = link::MakeCodec("lar-text");
  RobotCommand c;
  ASSERT_TRUE(codec->DecodeCommand(std::vector<std::uint8_t>(text.begin(), text.end()), c).ok());

  SimWorld world(SimConfig{}, 5);
  Formation parked{};
  for (int t = 0; t < kTeams; ++t)
    for (int i = 0; i < kRobotsPerTeam; ++i)
      parked[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)] = {
          -8.0 + 1.0 * (t * kRobotsPerTeam + i), 7.6, -kPi / 2};
  world.Reset(parked);
  Perception eyes(PerceptionConfig{}, world.config(), 5);
  SimRobotRunner robots(world, eyes, LoadSkills(host));
  world.PlaceRobot(0, 3, {-2, -3, 0});
  robots.SetCommand(0, 3, c.command);
  for (int i = 0; i < static_cast<int>(8.0 / world.config().step_s); ++i)
    robots.Advance(world.config().step_s);
  const sdk::Vec2 want = WebotsCoverTarget(packet);  // (0.2, 1.2)
  const sdk::Vec2 got = world.State().robot(0, 3).pose.position();
  EXPECT_NEAR(want.x, 0.2, 1e-9);
  EXPECT_NEAR(want.y, 1.2, 1e-9);
  EXPECT_LT(sdk::Distance(got, want), 0.1) << got.x << ", " << got.y;
}

}  // namespace
}  // namespace pbs::sim
