// The robot side of every skill (seed 7.3): each simulated robot holds the skill command the
// base station sent it and that skill's memory, builds its RobotView from its own perception,
// runs the skill plugin's Step() and hands the resulting Actuation to the world. Commands and
// views are in the robot's team frame (pbs/sim/perception.h); the world gets world-frame
// actuations. Not for choosing skills (the strategy tick does that), nor for the wire.
//
// @code
//   pbs::PluginHost host;
//   host.AddStaticPlugins();
//   pbs::sim::SimRobotRunner robots(world, eyes, pbs::sim::LoadSkills(host));
//   robots.SetCommand(0, 2, {pbs::sdk::kSkillMove, {3, 1, 0, 0, 0, 0, 0}});
//   robots.Advance(1.0, &reports);  // control, physics and perception for one second
// @endcode
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "pbs/core/plugin_host.h"
#include "pbs/sdk/skill.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

inline constexpr int kSkillCount = 8;

/// The skill plugins by id (Table 4), with their resolved parameters.
struct SkillSet {
  std::array<std::shared_ptr<const sdk::Skill>, kSkillCount> skills{};
  std::array<sdk::Params, kSkillCount> params{};
};

/// The eight built-in skills ("stop", "move", ..., "control") from `host`, each checked to
/// carry the id of its Table 4 row; throws pbs::Error naming a missing or mismatched skill.
SkillSet LoadSkills(PluginHost& host);

class SimRobotRunner {
 public:
  SimRobotRunner(SimWorld& world, Perception& perception, SkillSet skills);

  /// The base station's command for one robot (team frame). A new skill id starts the skill
  /// afresh (its memory is reset); the same id with new arguments keeps the memory.
  /// Throws pbs::Error for an unknown robot or a skill id without a plugin.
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
    sdk::SkillMemory memory;
    sdk::Actuation actuation;
    std::vector<sdk::Vec2> obstacles;
  };
  static std::size_t Index(int team, int id) {
    return static_cast<std::size_t>(team * kRobotsPerTeam + id - 1);
  }

  SimWorld& world_;
  Perception& perception_;
  SkillSet skills_;
  std::array<Robot, kTeams * kRobotsPerTeam> robots_{};
  std::vector<SimReport> scratch_;
};

}  // namespace pbs::sim
