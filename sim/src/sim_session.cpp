#include "pbs/sim/sim_session.h"

#include "pbs/core/error.h"
#include "pbs/sim/camera.h"
#include "pbs/sim/opponents.h"
#include "pbs/sim/perception.h"

namespace pbs::sim {

void BaselineCommands(OpponentKind kind, const SimState& s, const SimConfig& config, int team,
                      bool playing, SimRobotRunner& runner) {
  if (kind != OpponentKind::kBallChaser && kind != OpponentKind::kStatic)
    throw Error(std::string("baseline: '") + ToString(kind) +
                "' is not a stateless baseline (MakeOpponentTeam, opponents.h)");
  const sdk::Vec2 ball = ToTeamFrame(team, s.ball.position.xy());
  const double goal_x = config.field.half_length();
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    sdk::SkillCommand c{};
    if (kind == OpponentKind::kBallChaser && playing) {
      if (s.robot(team, id).holds_ball)
        c = {sdk::kSkillKick, {goal_x, 0, 1, 0, 0, 0, 0}};
      else
        c = {sdk::kSkillAttack, {ball.x, ball.y, 0, 0, 0, 0, 0}};
    }
    const sdk::SkillCommand& now = runner.command(team, id);
    if (c.skill_id != now.skill_id || c.args != now.args) runner.SetCommand(team, id, c);
  }
}

struct SimSession::Impl {
  Impl(const SimSessionOptions& o, TeamSkills skills)
      : options(o),
        world(SimConfig{}, o.seed),
        eyes(Noise(o), world.config(), o.seed * 2654435761u + 1),
        runner(world, eyes, std::move(skills)),
        referee(o.referee_config, world.config()) {
    if (o.opponent == OpponentKind::kPbs)
      throw Error("sim session: the opponent must be ball-chaser or static");
    team = MakeOpponentTeam(o.opponent, o.seed);
  }
  static PerceptionConfig Noise(const SimSessionOptions& o) {
    PerceptionConfig p;
    p.noise = o.perception_noise;
    return p;
  }
  SimSessionOptions options;
  SimWorld world;
  Perception eyes;
  SimRobotRunner runner;
  Referee referee;
  std::vector<RefereeCall> calls;
  std::vector<SimReport> scratch;
  double next_opponent_s = 0;
  std::unique_ptr<OpponentTeam> team;
};

SimSession::SimSession(const SimSessionOptions& options, std::shared_ptr<const SkillRegistry> ours,
                       std::shared_ptr<const SkillRegistry> theirs)
    : impl_(std::make_unique<Impl>(options, TeamSkills{ours, theirs ? theirs : ours})) {}
SimSession::~SimSession() = default;

void SimSession::Advance(double duration_s, std::vector<RobotReport>& reports) {
  Impl& m = *impl_;
  const double step = m.world.config().step_s;
  const long steps = std::max(1L, std::lround(duration_s / step));
  for (long i = 0; i < steps; ++i) {
    if (m.options.referee && !m.referee.finished()) m.referee.Update(m.world, m.calls);
    const bool playing = !m.options.referee || m.referee.playing();
    if (m.world.State().time_s >= m.next_opponent_s - 1e-9) {
      m.team->Command(m.world.State(), m.world.config(), 1, playing, m.runner);
      m.next_opponent_s = m.world.State().time_s + 0.04;
    }
    m.scratch.clear();
    m.runner.Advance(step, &m.scratch);
    for (SimReport& r : m.scratch)
      if (r.team == 0) {
        r.report.time_s = m.world.State().time_s;
        reports.push_back(std::move(r.report));
      }
  }
  if (m.options.cameras) m.options.cameras->Publish(m.world, m.eyes);
}

void SimSession::SetCommand(int id, const sdk::SkillCommand& command) {
  impl_->runner.SetCommand(0, id, command);
}
const SimState& SimSession::state() const {
  return impl_->world.State();
}
double SimSession::now_s() const {
  return impl_->world.State().time_s;
}
std::vector<RefereeCall> SimSession::TakeRefereeCalls() {
  std::vector<RefereeCall> out;
  out.swap(impl_->calls);
  return out;
}

}  // namespace pbs::sim
