// Skills in the simulator: the robot side runs the Step() of the plugin that declares a command's
// wire id, with the parameters of its team's strategy config; a team's own skill (the tutorial's
// Wave, a real library) is handed out, carried by the native codec, refused by lar-text, and
// moves its robot in a match.
#include <cmath>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"
#include "pbs/sim/match.h"
#include "pbs/sim/robot_runner.h"
#include "test_util.h"
#include "wave_skill_util.h"

namespace pbs::sim {
namespace {

MatchOptions Options(const StrategyConfig& ours, const std::string& codec = "native") {
  MatchOptions o;
  o.seed = 4;
  o.duration_s = 12;
  o.opponent = OpponentKind::kStatic;
  o.codec = codec;
  o.ours = ours;
  o.theirs = ours;
  return o;
}

/// The keeper's mean distance from our goal's centre over the match's seconds 6 to 12.
double KeeperDistance(const StrategyConfig& config) {
  PluginHost host;
  PreparePluginHost(host, config);
  Match match(Options(config), host, host);
  double sum = 0;
  int n = 0;
  while (match.Tick())
    if (match.state().time_s > 6) {
      sum += sdk::Distance(match.state().robot(0, 1).pose.position(), {-11, 0});
      ++n;
    }
  return sum / std::max(1, n);
}

TEST(SkillsInAMatch, OurConfigsSkillParametersReachTheRobots) {
  // Defend's arc radius is read by its robot half only: the keeper stands farther out.
  StrategyConfig config = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  const double shipped = KeeperDistance(config);
  config.plugin_params["defend"] = {
      {"arc_radius_m", 1.5, false, false, "strategy.json", "/plugins/defend/arc_radius_m"}};
  const double wide = KeeperDistance(config);
  EXPECT_NEAR(shipped, 0.6, 0.2);
  EXPECT_NEAR(wide, 1.5, 0.2);
}

TEST(SkillsInAMatch, ATeamsOwnSkillIsHandedOutCarriedAndMovesItsRobot) {
  const StrategyConfig config =
      LoadStrategyConfig(test::WriteWaveConfig({{"wave", {{"turn_rate_rad_s", 2.5}}}}));
  PluginHost host;
  PreparePluginHost(host, config);
  Match match(Options(config), host, host);
  int decided = 0, delivered = 0, turning = 0;
  std::array<double, 6> heading{};
  while (match.Tick()) {
    const Decision* d = match.decision(0);
    ASSERT_NE(d, nullptr);
    for (const RobotDecision& r : d->robots) {
      const sdk::SkillCommand& got = match.command(0, r.id);  // through the link and codec
      const double was = heading[static_cast<std::size_t>(r.id)];
      heading[static_cast<std::size_t>(r.id)] = match.state().robot(0, r.id).pose.theta;
      if (r.skill != "Wave") continue;
      ++decided;
      if (got.skill_id != test::kWaveId) continue;
      ++delivered;
      EXPECT_DOUBLE_EQ(got.args[2], 2.5);  // R, from the config's override
      // Its robot half turns it at R (0.1 rad per tick at 25 Hz, once up to speed).
      turning += std::abs(sdk::WrapAngle(match.state().robot(0, r.id).pose.theta - was)) > 0.05;
    }
  }
  EXPECT_GT(decided, 100);
  EXPECT_GT(delivered, decided / 2);
  EXPECT_GT(turning, delivered / 2);
  for (const auto& s : match.link().AllStats()) EXPECT_EQ(s.commands_refused, 0u) << s.robot_id;
}

TEST(SkillsInAMatch, TheLarTextCodecRefusesATeamsOwnSkill) {
  const StrategyConfig config = LoadStrategyConfig(test::WriteWaveConfig());
  PluginHost host;
  PreparePluginHost(host, config);
  Match match(Options(config, "lar-text"), host, host);
  bool waved = false;
  while (match.Tick()) {
    for (const RobotDecision& r : match.decision(0)->robots) waved = waved || r.skill == "Wave";
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      EXPECT_NE(match.command(0, id).skill_id, test::kWaveId);
  }
  EXPECT_TRUE(waved);
  std::uint64_t refused = 0;
  for (const auto& s : match.link().AllStats()) refused += s.commands_refused;
  EXPECT_GT(refused, 0u);
}

TEST(SkillsInTheRobotSide, TheRunnerFindsEachSkillByWireIdPerTeam) {
  PluginHost host;
  host.ScanDir(test::TestPluginDir("wave"), /*must_exist=*/true);
  host.AddStaticPlugins();
  SimWorld world(SimConfig{}, 3);
  Perception eyes(PerceptionConfig{}, world.config(), 3);
  PluginHost plain;
  plain.AddStaticPlugins();
  SimRobotRunner robots(world, eyes, TeamSkills{LoadSkills(host), LoadSkills(plain)});
  world.PlaceRobot(0, 3, {0, -3, 0});
  robots.SetCommand(0, 3, {test::kWaveId, {2, -2, 2.0, 0, 0, 0, 0}});
  EXPECT_EQ(robots.command(0, 3).skill_id, test::kWaveId);
  robots.Advance(4.0);
  const SimRobotState& r = world.State().robot(0, 3);
  EXPECT_LT(sdk::Distance(r.pose.position(), {2, -2}), 0.1);
  EXPECT_NEAR(r.angular_velocity_rad_s, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(robots.actuation(0, 3).angular_velocity_rad_s, 2.0);
  // The other team's robots have no Wave.
  EXPECT_THROW_MSG(robots.SetCommand(1, 3, {test::kWaveId, {}}), Error,
                   "robot 3 of team 1: no skill with id 8 \\(loaded: 0 Stop, 1 Move, 2 Attack, 3 "
                   "Kick, 4 Receive, 5 Cover, 6 Defend, 7 Control\\)");
}

}  // namespace
}  // namespace pbs::sim
