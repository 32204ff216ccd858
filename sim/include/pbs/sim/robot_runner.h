// The robot side of every skill (seed 7.3): each simulated robot holds the skill command the
// base station sent it and that skill's memory, builds its RobotView from its own perception,
// runs the Step() of the skill plugin that declares the command's wire id and hands the
// resulting Actuation to the world. The skills come from a SkillRegistry per team (the one its
// strategy hands out, so a team's robots run with its config's parameters). Commands and views
// are in the robot's team frame (pbs/sim/perception.h); the world gets world-frame actuations.
// Not for choosing skills (the strategy tick does that), nor for the wire.
//
// @code
//   pbs::PluginHost host;
//   host.AddStaticPlugins();
//   pbs::sim::SimRobotRunner robots(world, eyes, pbs::sim::LoadSkills(host, config));
//   robots.SetCommand(0, 2, {pbs::sdk::kSkillMove, {3, 1, 0, 0, 0, 0, 0}});
//   robots.Advance(1.0, &reports);  // control, physics and perception for one second
// @endcode
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "pbs/sdk/skill.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

/// The skills of each team's robots.
using TeamSkills = std::array<std::shared_ptr<const SkillRegistry>, kTeams>;
/// How long a robot keeps the memory of the skill it left (SimRobotRunner::SetCommand).
inline constexpr double kMemoryKeep_s = 0.3;

/// Every skill plugin of `host`, with `config`'s parameter overrides (SkillRegistry::Load).
/// Throws pbs::Error when none has the halt role (a robot starts on Stop, skill 0).
std::shared_ptr<const SkillRegistry> LoadSkills(PluginHost& host, const StrategyConfig& config);
/// The same with the manifests' parameters.
std::shared_ptr<const SkillRegistry> LoadSkills(PluginHost& host);

class SimRobotRunner {
 public:
  /// Both teams' robots run `skills`.
  SimRobotRunner(SimWorld& world, Perception& perception,
                 std::shared_ptr<const SkillRegistry> skills);
  SimRobotRunner(SimWorld& world, Perception& perception, TeamSkills skills);

  /// The base station's command for one robot (team frame). The same id with new arguments
  /// keeps the skill's memory; a new skill id starts the skill afresh, unless it is the skill
  /// the robot left at most kMemoryKeep_s ago: then its memory is taken up again (a decision
  /// that flickers for a tick does not restart a Kick's move and timer).
  /// Throws pbs::Error for an unknown robot or a wire id no skill of its team declares.
  void SetCommand(int team, int id, const sdk::SkillCommand& command);
  const sdk::SkillCommand& command(int team, int id) const {
    return robots_[Index(team, id)].command;
  }
  const sdk::SkillMemory& memory(int team, int id) const { return robots_[Index(team, id)].memory; }

  /// Runs every robot's skill once on the current state and sets the world's actuations.
  void Control();
  /// Control, one world step and perception, repeated for `duration_s` (whole steps, at least
  /// one); the reports robots sent on the way are appended to `reports` when it is given.
  void Advance(double duration_s, std::vector<SimReport>* reports = nullptr);

  /// The last actuation robot `id` of `team` chose (team frame).
  const sdk::Actuation& actuation(int team, int id) const {
    return robots_[Index(team, id)].actuation;
  }

 private:
  struct Robot {
    sdk::SkillCommand command;
    const LoadedSkill* skill = nullptr;  ///< the plugin of command.skill_id
    sdk::SkillMemory memory;
    int left_skill = -1;           ///< the skill it ran before this one, or -1
    sdk::SkillMemory left_memory;  ///< that skill's memory when it was left
    double left_at_s = 0;          ///< when it was left
    sdk::Actuation actuation;
    std::vector<sdk::Vec2> obstacles;
  };
  static std::size_t Index(int team, int id) {
    return static_cast<std::size_t>(team * kRobotsPerTeam + id - 1);
  }

  SimWorld& world_;
  Perception& perception_;
  TeamSkills skills_;
  std::array<Robot, kTeams * kRobotsPerTeam> robots_{};
  std::vector<SimReport> scratch_;
};

}  // namespace pbs::sim
