// Runs the robot-side halves of the skill plugins against the simulated world.
#include "pbs/sim/robot_runner.h"

#include <sstream>

#include "pbs/core/error.h"

namespace pbs::sim {
namespace {

std::shared_ptr<const SkillRegistry> Checked(std::shared_ptr<const SkillRegistry> skills) {
  if (!skills || !skills->First(sdk::SkillRole::kHalt))
    throw Error(
        "no skill plugin with the role 'halt' (Stop among the built-ins): a robot starts on it");
  return skills;
}

}  // namespace

std::shared_ptr<const SkillRegistry> LoadSkills(PluginHost& host, const StrategyConfig& config) {
  return Checked(SkillRegistry::Load(host, config));
}

std::shared_ptr<const SkillRegistry> LoadSkills(PluginHost& host) {
  return Checked(SkillRegistry::Load(host));
}

SimRobotRunner::SimRobotRunner(SimWorld& world, Perception& perception,
                               std::shared_ptr<const SkillRegistry> skills)
    : SimRobotRunner(world, perception, TeamSkills{skills, skills}) {}

SimRobotRunner::SimRobotRunner(SimWorld& world, Perception& perception, TeamSkills skills)
    : world_(world), perception_(perception), skills_(std::move(skills)) {
  for (int team = 0; team < kTeams; ++team) {
    const auto& set = skills_[static_cast<std::size_t>(team)];
    Checked(set);
    const LoadedSkill* halt = set->First(sdk::SkillRole::kHalt);
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      Robot& r = robots_[Index(team, id)];
      r.command = sdk::SkillCommand{halt->decl.id, {}};
      r.skill = halt;
    }
  }
}

void SimRobotRunner::SetCommand(int team, int id, const sdk::SkillCommand& command) {
  if (team < 0 || team >= kTeams || id < 1 || id > kRobotsPerTeam) {
    std::ostringstream os;
    os << "SimRobotRunner: no robot " << id << " in team " << team;
    throw Error(os.str());
  }
  const LoadedSkill* skill = skills_[static_cast<std::size_t>(team)]->ById(command.skill_id);
  if (!skill) {
    std::ostringstream os;
    os << "SimRobotRunner: robot " << id << " of team " << team << ": no skill with id "
       << command.skill_id << " (loaded:";
    const char* sep = " ";
    for (const LoadedSkill& s : skills_[static_cast<std::size_t>(team)]->skills()) {
      os << sep << s.decl.id << " " << s.decl.name;
      sep = ", ";
    }
    os << ")";
    throw Error(os.str());
  }
  Robot& r = robots_[Index(team, id)];
  if (command.skill_id != r.command.skill_id) {
    // The skill being left keeps its memory for a moment: a skill that comes back within
    // kMemoryKeep_s (a decision that flickered for a tick or two) carries on where it was (Kick's
    // move and its timer, say) instead of starting over.
    const double now = world_.State().time_s;
    const bool back = r.left_skill == command.skill_id && now - r.left_at_s <= kMemoryKeep_s;
    const sdk::SkillMemory left = r.memory;
    if (back) {
      r.memory = r.left_memory;
    } else {
      r.memory = sdk::SkillMemory{};
      r.memory.started_s = now;
    }
    r.left_skill = r.command.skill_id;
    r.left_memory = left;
    r.left_at_s = now;
  }
  r.command = command;
  r.skill = skill;
}

void SimRobotRunner::Control() {
  const SimState& state = world_.State();
  for (int team = 0; team < kTeams; ++team)
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      Robot& r = robots_[Index(team, id)];
      sdk::Actuation out;
      const sdk::RobotView view = perception_.View(state, team, id, r.obstacles);
      r.skill->skill->Step(view, r.command, r.skill->params, r.memory, out);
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
