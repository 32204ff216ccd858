// The stages of the strategy tick (strategy.h lists them), one function each, on a Context that
// holds everything a stage reads and writes: the field, the loaded skills, the game-state
// machine, what the tick remembers between ticks (Memory), its scratch (Work) and the decision
// record it fills. Strategy::Tick() runs them in order; a test runs one alone on a Context it
// built. Not for I/O or timing (the Strategy does both), nor for plugin loading.
//
// @code
//   pbs::tick::Memory memory;
//   pbs::tick::Work work;
//   pbs::Decision decision;
//   pbs::tick::Context c{field, *skills, game, game_params, tick_params, memory, work, decision};
//   pbs::tick::StartDecision(c, world);
//   decision.play = play.Generate(decision.world, field);
//   pbs::tick::EvaluateTrees(c, *game_tree, *player_tree, history);
//   pbs::tick::AssignRoles(c, history);  // c.slot(i).skill, c.out(i).marked_opponent
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "pbs/core/formation.h"
#include "pbs/core/game_state.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/hungarian.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/strategy.h"
#include "pbs/core/trees.h"
#include "pbs/sdk/condition.h"

namespace pbs::tick {

/// What the tick remembers from one tick to the next; Strategy::Reset() forgets it.
struct Memory {
  TreeMemory game_tree;
  std::map<int, TreeMemory> player_trees;  ///< by robot id
  std::map<int, sdk::Vec2> grab_points;    ///< by robot id, while it holds the ball
  /// Per team index, the opponent a marking role assigned it, or -1 (the trees read last tick's
  /// as ConditionContext::covering).
  std::vector<int> marking;
  int first_touch_id = -1;  ///< the robot making the first touch of our restart, or -1
  int ball_chaser_id = -1;  ///< last tick's first nearest-ball robot (its hysteresis), or -1
  bool restart_unplayed = false;
  int restart_first_owner = -1;
  /// Each robot's last command from a skill call that did not fault, and when (the fallback of
  /// a skill fault), by robot id.
  struct GoodCommand {
    sdk::SkillCommand command;
    std::string skill;
    double time_s = 0;
  };
  std::map<int, GoodCommand> last_good;
};

/// One robot's intermediate results in a tick.
struct Slot {
  const TreeLeaf* state = nullptr;  ///< its player state (null for the goalkeeper)
  int skill = -1;                   ///< the wire id handed out; -1 while it is free
  int zone = -1;                    ///< index into the formation's zones, or -1
  sdk::RobotAnchors anchors;
};

/// The tick's scratch, reused from tick to tick (no allocation once warm).
struct Work {
  std::vector<Slot> slots;  ///< per team index
  const TreeLeaf* game_leaf = nullptr;
  const Formation* formation = nullptr;  ///< offensive when we have the ball
  bool stopped = false;                  ///< the game is stopped or over, or nobody plays
  bool parked = false;
  int taker = -1;  ///< team index of our set piece's taker, or -1
  /// The game leaf's skills still to hand out, by role, in the leaf's order.
  std::array<std::vector<int>, sdk::kSkillRoleCount> listed;
  Hungarian hungarian;
  std::vector<double> cost;
  std::vector<int> threats, free_robots;
  // The heat maps: the player leaves' weights (rebuilt when the player tree changes) and one
  // input per field robot with a map, with its team index.
  std::uint64_t weights_serial = 0;
  std::vector<MapWeights> leaf_weights;
  std::vector<RobotMapInput> map_inputs;
  std::vector<int> map_robot;
};

/// Everything a stage reads and writes, with indexed accessors by team index.
struct Context {
  const sdk::Field& field;
  const SkillRegistry& skills;
  GameStateMachine& game;
  const GameStateParams& game_params;
  const TickParams& params;
  Memory& memory;
  Work& work;
  Decision& decision;
  /// Where the faults of skill calls go (the strategy's); null: a fault throws PluginError.
  PluginFaults* faults = nullptr;

  const sdk::World& world() const { return decision.world; }
  int team_size() const { return static_cast<int>(decision.world.team.size()); }
  /// Team robot, its decision record and its scratch, by team index.
  const sdk::TeamRobot& robot(int i) const { return decision.world.team[Index(i)]; }
  RobotDecision& out(int i) { return decision.robots[Index(i)]; }
  Slot& slot(int i) { return work.slots[Index(i)]; }
  const Slot& slot(int i) const { return work.slots[Index(i)]; }
  int& marking(int i) { return memory.marking[Index(i)]; }
  /// The game leaf's skills of `role` still to hand out (Work::listed).
  std::vector<int>& listed(sdk::SkillRole role) {
    return work.listed[static_cast<std::size_t>(role)];
  }
  bool field_robot(int i) const { return !robot(i).goalkeeper; }
  /// The role of wire id `skill`; kManual for an id no plugin declares (never handed out).
  sdk::SkillRole RoleOf(int skill) const {
    const LoadedSkill* s = skills.ById(skill);
    return s ? s->decl.role : sdk::SkillRole::kManual;
  }
  /// The id of the role's first skill (lowest id), or -1 when no skill has the role.
  int FirstOf(sdk::SkillRole role) const {
    const LoadedSkill* s = skills.First(role);
    return s ? s->decl.id : -1;
  }
  /// The free field robot nearest `p` (team order breaks ties), or -1.
  int NearestFree(sdk::Vec2 p) const;

 private:
  static std::size_t Index(int i) { return static_cast<std::size_t>(i); }
};

// --- 2. game state (7.11) ---------------------------------------------------------------------

/// Starts the decision record on `world`: the phase, one robot record per team robot (with its
/// ball-outlier flag from decision.ball_outliers), fresh scratch, the stopped and parked flags.
void StartDecision(Context& c, const sdk::World& world);
/// Possession book-keeping: where each holder grabbed the ball, and whether our restart is
/// still unplayed (no second robot of ours touched the ball); returns the trees' ball history.
sdk::BallHistory TrackPossession(Context& c, const sdk::BallHistory& fused);

// --- 4. trees (7.8) ---------------------------------------------------------------------------

/// The game tree for the team, the player tree for each field robot (c.slot(i).state), with the
/// memories of Memory; forgets the memories of robots no longer in the world.
void EvaluateTrees(Context& c, const Tree& game_tree, const Tree& player_tree,
                   const sdk::BallHistory& history);

// --- 5. zones and cover (7.9.1, 7.10) ---------------------------------------------------------

/// Formation zones for the field robots by the Hungarian algorithm on distance (offensive
/// formation when we have the ball).
void AssignZones(Context& c, const Formations& formations);
/// Hands the game leaf's skills out by role (SkillRole's order; the markers' opponents by the
/// Hungarian algorithm), then applies the RefBox situation: nobody on a ball role at a set
/// piece (our taker is chosen), the halt skill when stopped, the filler when parked.
void AssignRoles(Context& c, const sdk::BallHistory& history);

// --- 6. maps and targets (7.9) ----------------------------------------------------------------

/// Each field robot's heat map and target, from its player state's weights and its anchors
/// (pass partner, zone, grab point); none while stopped or parked.
/// A player-tree leaf's base-map weights as the heat-map engine takes them; every leaf's, in
/// the tree's order.
MapWeights LeafMapWeights(const TreeLeaf& leaf);
std::vector<MapWeights> LeafMapWeights(const Tree& player_tree);

void ComputeTargets(Context& c, HeatMapEngine& maps, const Tree& player_tree);
/// The RefBox's constraints on the targets: parked robots along our side line, our taker
/// behind the ball, the distance to the ball at their restart and our half at a kick-off.
void ConstrainTargets(Context& c);

// --- 7. skills and arguments (7.10.3) ---------------------------------------------------------

/// Marks the first touch of our restart, then asks each robot's skill plugin for its
/// arguments and intent (RobotDecision::command, ::intent, ::skill). A call that throws, or
/// arguments that are not finite or outside the skill's declared ranges, or an intent that is
/// not a finite point (a pass to no teammate), is a fault of that skill plugin (c.faults): the
/// robot keeps its last good command for TickParams::skill_fault_hold_s, then gets the halt
/// skill, with no intent (RobotDecision::skill_fault).
void ComputeArguments(Context& c);

}  // namespace pbs::tick
