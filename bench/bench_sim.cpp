// Real-time factor of the simulator's physics with ten robots and a ball (docs/benchmarks.md,
// "Simulator physics"): `rtf` is simulated seconds per second of CPU time; `simbody_share` the
// fraction of steps in which the ball was a Simbody body (flight, bounces, walls, goals).
#include <benchmark/benchmark.h>

#include <cmath>

#include "pbs/core/plugin_host.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/robot_runner.h"
#include "pbs/sim/sim_world.h"

namespace {

using pbs::sim::kRobotsPerTeam;
using pbs::sim::kTeams;

constexpr double kSimSecondsPerIteration = 10;

void Report(benchmark::State& state, const pbs::sim::SimWorld& world, double sim_s) {
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["simbody_share"] =
      static_cast<double>(world.simbody_steps()) / static_cast<double>(world.State().steps);
}

/// (a) Every robot drives its own circle in its half; the ball lies still, untouched.
void BM_RobotsMovingBallUntouched(benchmark::State& state) {
  pbs::sim::SimWorld world(pbs::sim::SimConfig{}, 1);
  world.PlaceBall({0, -6.5, 0});
  double sim_s = 0;
  for (auto _ : state) {
    for (int tick = 0; tick < static_cast<int>(kSimSecondsPerIteration * 25); ++tick) {
      const double t = world.State().time_s;
      for (int team = 0; team < kTeams; ++team)
        for (int id = 1; id <= kRobotsPerTeam; ++id) {
          const double phase = t * 0.8 + id + 3 * team;
          pbs::sdk::Actuation a;
          a.velocity_m_s = {2.0 * std::cos(phase), 2.0 * std::sin(phase)};
          a.angular_velocity_rad_s = 1.5;
          world.SetActuation(team, id, a);
        }
      world.Step(0.04);
    }
    sim_s += kSimSecondsPerIteration;
  }
  Report(state, world, sim_s);
}
BENCHMARK(BM_RobotsMovingBallUntouched)->Unit(benchmark::kMillisecond);

/// (b) All ten drive at the ball flat out (no dribbler): a scrum, the ball knocked about,
/// often against the walls.
void BM_AllTenFightForTheBall(benchmark::State& state) {
  pbs::sim::SimWorld world(pbs::sim::SimConfig{}, 1);
  double sim_s = 0;
  for (auto _ : state) {
    for (int tick = 0; tick < static_cast<int>(kSimSecondsPerIteration * 25); ++tick) {
      const pbs::sim::SimState& s = world.State();
      for (int team = 0; team < kTeams; ++team)
        for (int id = 1; id <= kRobotsPerTeam; ++id) {
          const pbs::sdk::Pose& p = s.robot(team, id).pose;
          pbs::sdk::Vec2 d = s.ball.position.xy() - p.position();
          const double n = std::max(d.Norm(), 1e-6);
          pbs::sdk::Actuation a;
          a.velocity_m_s = d * (3.0 / n);
          a.angular_velocity_rad_s = 4 * pbs::sdk::WrapAngle(std::atan2(d.y, d.x) - p.theta);
          world.SetActuation(team, id, a);
        }
      world.Step(0.04);
      if (!world.State().ball_in_field) world.PlaceBall({0, 0, 0});
    }
    sim_s += kSimSecondsPerIteration;
  }
  Report(state, world, sim_s);
}
BENCHMARK(BM_AllTenFightForTheBall)->Unit(benchmark::kMillisecond);

/// (c) The robots run their skills (robot side, with perception at 25 Hz), with a simple
/// base station at 25 Hz: per team the keeper defends, robots 2 and 3 attack the ball and
/// shoot (robot 3 lobs) once they hold it, robots 4 and 5 move to places that change every
/// 5 s. Goals and balls out are put back at the centre spot.
void BM_RobotsRunningSkills(benchmark::State& state) {
  pbs::PluginHost host;
  host.AddStaticPlugins();
  pbs::sim::SimWorld world(pbs::sim::SimConfig{}, 1);
  pbs::sim::Perception eyes(pbs::sim::PerceptionConfig{}, world.config(), 1);
  pbs::sim::SimRobotRunner robots(world, eyes, pbs::sim::LoadSkills(host));
  std::vector<pbs::sim::SimReport> reports;
  double sim_s = 0;
  for (auto _ : state) {
    for (int tick = 0; tick < static_cast<int>(kSimSecondsPerIteration * 25); ++tick) {
      const pbs::sim::SimState& s = world.State();
      const double side = (static_cast<int>(s.time_s / 5) % 2) ? 1.0 : -1.0;
      for (int team = 0; team < kTeams; ++team) {
        const pbs::sdk::Vec2 ball = pbs::sim::ToTeamFrame(team, s.ball.position.xy());
        robots.SetCommand(team, 1, {pbs::sdk::kSkillDefend, {ball.x, ball.y, 0, 0, 0, 0, 0}});
        for (int id = 2; id <= 3; ++id) {
          if (s.robot(team, id).holds_ball)
            robots.SetCommand(team, id,
                              {pbs::sdk::kSkillKick, {11, 0, 1, 1.0, 0.5, id == 3 ? 1.0 : 0, 0}});
          else
            robots.SetCommand(team, id, {pbs::sdk::kSkillAttack, {ball.x, ball.y, 0, 0, 0, 0, 0}});
        }
        robots.SetCommand(team, 4, {pbs::sdk::kSkillMove, {-4 * side, 4, 0, ball.x, ball.y, 0, 0}});
        robots.SetCommand(team, 5, {pbs::sdk::kSkillMove, {3 * side, -4, 0, ball.x, ball.y, 0, 0}});
      }
      robots.Advance(0.04, &reports);
      reports.clear();
      if (!world.State().ball_in_field) world.PlaceBall({0, 0, 0});
    }
    sim_s += kSimSecondsPerIteration;
  }
  Report(state, world, sim_s);
  state.counters["goals"] = world.State().last_goal.count;
}
BENCHMARK(BM_RobotsRunningSkills)->Unit(benchmark::kMillisecond);

/// (d) The Simbody share alone: the ball is lobbed again and again towards a corner, so it is
/// always in flight, bouncing or against the walls; robots stand still.
void BM_BallAlwaysInSimbody(benchmark::State& state) {
  pbs::sim::SimWorld world(pbs::sim::SimConfig{}, 1);
  double sim_s = 0;
  int shot = 0;
  for (auto _ : state) {
    for (int i = 0; i < 5; ++i, ++shot) {
      const double s = shot % 2 ? 1.0 : -1.0;
      world.PlaceBall({0, 3 * s, 0.5}, {7 * s, 3 * s, 5});
      world.Step(kSimSecondsPerIteration / 5);
    }
    sim_s += kSimSecondsPerIteration;
  }
  Report(state, world, sim_s);
}
BENCHMARK(BM_BallAlwaysInSimbody)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
