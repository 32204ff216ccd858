// Determinism: one seed gives the same states and reports bit for bit; another seed differs.
#include <cstring>

#include "pbs/core/plugin_host.h"
#include "pbs/sim/robot_runner.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

struct Played {
  SimState state;
  std::vector<SimReport> reports;
};

/// Ten robots running skills for a few seconds, the ball kicked (with kick noise), seen with
/// noise.
Played Play(std::uint32_t seed) {
  PluginHost host;
  host.AddStaticPlugins();
  SimConfig cfg;
  cfg.kick_direction_noise_rad = 0.02;
  SimWorld world(cfg, seed);
  Perception eyes(PerceptionConfig{}, world.config(), seed);
  SimRobotRunner robots(world, eyes, LoadSkills(host));
  for (int team = 0; team < kTeams; ++team) {
    robots.SetCommand(team, 1, {sdk::kSkillDefend, {}});
    robots.SetCommand(team, 2, {sdk::kSkillAttack, {}});
    robots.SetCommand(team, 3, {sdk::kSkillMove, {-2, 3, 0, 0, 0, 0, 0}});
    robots.SetCommand(team, 4, {sdk::kSkillCover, {-11, 0, 2, -2, 0.5, 0, 0}});
    robots.SetCommand(team, 5, {sdk::kSkillMove, {3, -3, 0, 0, 0, 0, 0}});
  }
  Played run;
  for (int i = 0; i < 100; ++i) {  // 4 s
    for (int team = 0; team < kTeams; ++team)
      if (world.State().robot(team, 2).holds_ball)
        robots.SetCommand(team, 2, {sdk::kSkillKick, {11, 0, 1, 0, 0, 0, 0}});
    robots.Advance(0.04, &run.reports);
  }
  run.state = world.State();
  return run;
}

bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool SameState(const SimState& a, const SimState& b) {
  bool same = SameBits(a.time_s, b.time_s) && a.steps == b.steps;
  for (int t = 0; t < kTeams; ++t)
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      const SimRobotState &x = a.robot(t, id), &y = b.robot(t, id);
      same = same && SameBits(x.pose.x, y.pose.x) && SameBits(x.pose.y, y.pose.y) &&
             SameBits(x.pose.theta, y.pose.theta) && SameBits(x.velocity.x, y.velocity.x) &&
             x.holds_ball == y.holds_ball;
    }
  return same && SameBits(a.ball.position.x, b.ball.position.x) &&
         SameBits(a.ball.position.y, b.ball.position.y) &&
         SameBits(a.ball.position.z, b.ball.position.z) &&
         SameBits(a.ball.velocity.x, b.ball.velocity.x) && a.ball.mode == b.ball.mode;
}

bool SameReports(const std::vector<SimReport>& a, const std::vector<SimReport>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const RobotReport &x = a[i].report, &y = b[i].report;
    if (a[i].team != b[i].team || x.robot_id != y.robot_id || x.sequence != y.sequence ||
        x.ball.seen != y.ball.seen || !SameBits(x.ball.relative.x, y.ball.relative.x) ||
        !SameBits(x.pose.x, y.pose.x) || x.opponents.size() != y.opponents.size() ||
        !SameBits(x.diagnostics.cpu_pct, y.diagnostics.cpu_pct))
      return false;
  }
  return true;
}

TEST(Determinism, SameSeedSameStatesBitForBit) {
  const Played a = Play(11), b = Play(11);
  EXPECT_TRUE(SameState(a.state, b.state));
  EXPECT_TRUE(SameReports(a.reports, b.reports));
  EXPECT_EQ(a.reports.size(), 1000u);
}

TEST(Determinism, OtherSeedDiffers) {
  const Played a = Play(11), b = Play(12);
  EXPECT_FALSE(SameReports(a.reports, b.reports));
  EXPECT_FALSE(SameState(a.state, b.state));
}

}  // namespace
}  // namespace pbs::sim
