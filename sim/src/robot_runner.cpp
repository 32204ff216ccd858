// Runs the robot-side halves of the skill plugins against the simulated world.
#include "pbs/sim/robot_runner.h"

#include <sstream>

#include "pbs/core/error.h"

namespace pbs::sim {

SkillSet LoadSkills(PluginHost& host) {
  static const std::array<const char*, kSkillCount> kNames = {
      "stop", "move", "attack", "kick", "receive", "cover", "defend", "control"};
  SkillSet set;
  for (int i = 0; i < kSkillCount; ++i) {
    const std::string name = kNames[static_cast<std::size_t>(i)];
    auto skill = host.Create<sdk::Skill>(name);
    if (skill->Id() != i) {
      std::ostringstream os;
      os << "skill plugin '" << name << "' has id " << skill->Id() << ", expected " << i
         << " (seed Table 4)";
      throw Error(os.str());
    }
    set.skills[static_cast<std::size_t>(i)] = std::move(skill);
    set.params[static_cast<std::size_t>(i)] = host.ResolveParams(name);
  }
  return set;
}

SimRobotRunner::SimRobotRunner(SimWorld& world, Perception& perception, SkillSet skills)
    : world_(world), perception_(perception), skills_(std::move(skills)) {}

void SimRobotRunner::SetCommand(int team, int id, const sdk::SkillCommand& command) {
  if (team < 0 || team >= kTeams || id < 1 || id > kRobotsPerTeam) {
    std::ostringstream os;
    os << "SimRobotRunner: no robot " << id << " in team " << team;
    throw Error(os.str());
  }
  if (command.skill_id < 0 || command.skill_id >= kSkillCount ||
      !skills_.skills[static_cast<std::size_t>(command.skill_id)]) {
    std::ostringstream os;
    os << "SimRobotRunner: robot " << id << " of team " << team << ": no skill with id "
       << command.skill_id;
    throw Error(os.str());
  }
  Robot& r = robots_[Index(team, id)];
  if (command.skill_id != r.command.skill_id) {
    r.memory = sdk::SkillMemory{};
    r.memory.started_s = world_.State().time_s;
  }
  r.command = command;
}

void SimRobotRunner::Control() {
  const SimState& state = world_.State();
  for (int team = 0; team < kTeams; ++team)
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      Robot& r = robots_[Index(team, id)];
      const auto& skill = skills_.skills[static_cast<std::size_t>(r.command.skill_id)];
      sdk::Actuation out;
      if (skill) {
        const sdk::RobotView view = perception_.View(state, team, id, r.obstacles);
        skill->Step(view, r.command, skills_.params[static_cast<std::size_t>(r.command.skill_id)],
                    r.memory, out);
      }
      r.actuation = out;
      sdk::Actuation world_frame = out;
      world_frame.velocity_m_s = FromTeamFrame(team, out.velocity_m_s);
      world_.SetActuation(team, id, world_frame);
    }
}

void SimRobotRunner::Advance(double duration_s, std::vector<SimReport>* reports) {
  const double step = world_.config().step_s;
  const long steps = std::max(1L, static_cast<long>(std::round(duration_s / step)));
  std::vector<SimReport>& out = reports ? *reports : scratch_;
  for (long i = 0; i < steps; ++i) {
    Control();
    world_.Step(step);
    perception_.Update(world_.State(), out);
    if (!reports) scratch_.clear();
  }
}

}  // namespace pbs::sim
