// The strategy tick (seed chapter 7): one function from what the robots report, the RefBox
// commands and the time, to a command for every robot and a decision record holding every
// intermediate result (fused world, play, tree paths, heat-map targets, assignments, stage
// timings). Deterministic for the same inputs. `pbs eval`, `pbs station`, the simulator's teams
// and the GUI all run this one object.
//
// The stages, in order (one function each, pbs/core/tick_stages.h):
//  1. fusion (7.4) — skipped by Decide(), which takes an already fused world (a situation);
//  2. the game state: the RefBox's commands into the game-state machine (7.11), possession
//     book-keeping (grab points, our unplayed restart);
//  3. the play generator (7.5-7.7);
//  4. the game tree and each robot's player tree (7.8);
//  5. zones and cover: formation zones by the Hungarian algorithm (7.9.1), then the game leaf's
//     skills handed out by their plugins' roles (7.10, sdk::SkillRole): the goalkeeper's skill
//     (Defend) to the goalkeeper; the ball holder's (Kick) to the holder and the receiver's
//     (Receive) to the next robot of the play; the nearest-ball skill (Attack) to the field robot
//     nearest the ball (also when the opponent has it, 7.10.2); markers (Cover) to opponents by
//     the Hungarian algorithm; the rest Move. The RefBox situation then: the halt skill (Stop)
//     for everyone when stopped; at a set piece nobody is on a ball role before START;
//  6. maps and targets: each field robot's heat map and target (7.9), then the RefBox's
//     constraints (the distance at the opponent's restart, our taker behind the ball);
//  7. skills and arguments: each skill plugin computes its robot's arguments and says where a
//     kick is meant to go (7.10.3); the first touch of our restart is marked for it (slow).
// Every call into a plugin is contained (plugin_faults.h): a fault is named, counted, listed in
// the decision record and falls back (docs/plugins.md, "Faults"); the tick always completes.
// Not for I/O: reports come in and commands go out as plain messages (robot link, simulator).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/formation.h"
#include "pbs/core/fusion.h"
#include "pbs/core/game_state.h"
#include "pbs/core/json.h"
#include "pbs/core/messages.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/sdk/base_map.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/world.h"

namespace pbs {

class PlayGenerator;
class HeatMapEngine;
class TreeSource;
class PluginHost;
class SkillRegistry;

/// One RefBox command as the tick consumes it.
struct RefboxInput {
  sdk::RefboxCommand command = sdk::RefboxCommand::kStart;
  sdk::TeamSide team = sdk::TeamSide::kBoth;
  int robot_id = -1;
};

/// Everything one tick consumes.
struct TickInput {
  double time_s = 0;
  std::vector<RobotReport> reports;  ///< what arrived since the last tick (newest wins)
  std::vector<RefboxInput> refbox;   ///< commands since the last tick, in order
};

/// What the tick decided for one robot.
struct RobotDecision {
  int id = 0;
  std::string player_state;              ///< the player tree's leaf ("" for the goalkeeper)
  std::vector<std::string> player_path;  ///< branch labels taken
  std::string skill;                     ///< its tree name: "Kick", ...
  sdk::SkillCommand command;
  sdk::BallIntent intent;  ///< where its skill means the ball to go (receiver: team index)
  bool has_target = false;
  sdk::Vec2 target;                  ///< the heat map's target
  std::string zone;                  ///< formation zone assigned ("" for none)
  int marked_opponent = -1;          ///< index into world.opponents a marking role assigned, or -1
  bool ball_outlier = false;         ///< its ball detection disagreed with the fusion
  bool restart_first_touch = false;  ///< it makes the first touch of our restart (slowly)
  /// Its skill's Arguments() failed this tick: `command` is its last good one (or the halt).
  bool skill_fault = false;
};

/// Microseconds per stage of the last tick: fusion (1, with the game state), play (3), trees
/// (4), assignment (5: zones and roles), maps (6: maps and targets), skills (7: arguments).
struct StageTimes {
  double fusion = 0, play = 0, trees = 0, maps = 0, assignment = 0, skills = 0, total = 0;
};

/// The decision record of one tick.
struct Decision {
  double time_s = 0;
  GamePhase phase = GamePhase::kPlaying;
  sdk::World world;
  sdk::PlaySummary play;
  /// The opponents' most probable play to our goal (PlayGenerator::GenerateOpponents; indices
  /// into world.opponents); no path while the ball is ours or TickParams::cut_opponent_play is
  /// off.
  sdk::PlaySummary opponent_play;
  std::string game_leaf;
  std::vector<std::string> game_path;
  std::vector<std::string> game_skills;
  std::vector<RobotDecision> robots;  ///< in world.team order
  std::vector<int> ball_outliers;     ///< robot ids
  std::vector<PluginFault> faults;    ///< the plugin faults of this tick (usually none)
  StageTimes timing;

  /// The robot at team index `index` (the tick's indices are ints).
  RobotDecision& robot(int index) { return robots[static_cast<std::size_t>(index)]; }
  const RobotDecision& robot(int index) const { return robots[static_cast<std::size_t>(index)]; }
};

/// One robot's heat map as the GUI draws it.
struct MapSnapshot {
  sdk::GridSpec grid;  ///< of the engine (pbs/sdk/base_map.h)
  std::vector<float>
      values;  ///< grid cells in the engine's layout (rows x cols), values in [-1, 1]
  bool has_target = false;
  sdk::Vec2 target;
  std::string player_state;  ///< the state whose weights made it
};

class Strategy {
 public:
  /// Loads everything the config names: formulae, base maps, skills (every skill plugin of
  /// `host`, pbs/core/skill_registry.h), trees, formations. Throws pbs::Error naming the file and
  /// JSON pointer of the first problem, or the skill plugin; a strategy needs a skill with the
  /// halt role (Stop) and one with the any-robot role (Move).
  Strategy(const StrategyConfig& config, PluginHost& host);
  ~Strategy();
  Strategy(const Strategy&) = delete;
  Strategy& operator=(const Strategy&) = delete;

  /// One tick from raw reports: fusion, then Decide().
  const Decision& Tick(const TickInput& input);
  /// One tick from a fused world (a situation): `world.game` is applied as the RefBox state when
  /// `apply_world_refbox` is true.
  const Decision& Decide(const sdk::World& world, bool apply_world_refbox = true);
  /// The commands of the last decision, one per robot.
  std::vector<RobotCommand> Commands() const;
  const Decision& last() const { return decision_; }

  /// Forgets everything remembered between ticks: fusion tracks, tree memories (hysteresis,
  /// timers), the RefBox state, grab points. The next tick decides as the first one would.
  void Reset();

  /// Writes the last decision's heat maps into `dir`: per field robot `robot-<id>.csv`, `.json`
  /// (sidecar: robot, player_state, origin_m, cell_m, rows, cols, rows_run) and `.png` (eq 8.1,
  /// with the world's robots, ball and the robot's target drawn over it and a legend); with
  /// `detail` also `robot-<id>-<map>.*`, each base map's weighted contribution, marked alike.
  void WriteMaps(const std::string& dir, bool detail);

  /// One robot's heat map, for the GUI. `state` empty: a copy of the map robot `robot_id` had in
  /// the last tick, with the tick's target (as WriteMaps exports it: after the set-piece and park
  /// constraints). Otherwise: the map it would have now in player state `state` (that leaf's
  /// weights in the current player tree), with the same world and anchors the last tick gave it
  /// (zone, pass partner, grab point) and the heat map's own target. Returns false when the robot
  /// had no map in the last tick (goalkeeper, stopped, parked, unknown id). Throws pbs::Error
  /// "TREE: unknown player state 'X' (did you mean 'Y'?)" for an unknown state.
  ///
  /// Does not change the last decision. An override reuses the engine, so the next call without
  /// a state (or WriteMaps) composes the tick's maps again first, with the engine's parameters
  /// as they are then; nothing of this runs in a tick. Not to be called during Tick() from
  /// another thread.
  bool MapOf(int robot_id, const std::string& state, MapSnapshot& out);

  /// Reloads the trees if their files changed (for a running base station and the GUI). Returns
  /// "" or the refusal of a file (the old tree is kept).
  std::string ReloadTreesIfChanged();

  const StrategyConfig& config() const { return config_; }
  PlayGenerator& play_generator() { return *play_; }
  HeatMapEngine& heat_maps() { return *maps_; }
  TreeSource& game_tree() { return *game_tree_; }
  TreeSource& player_tree() { return *player_tree_; }
  const GameStateMachine& game_state() const { return game_; }
  Fusion& fusion() { return fusion_; }
  /// The skills this strategy hands out, shared with whoever draws or runs them.
  const std::shared_ptr<const SkillRegistry>& skills() const { return skills_; }
  /// The plugin faults: this tick's and the counts since the start (Reset() keeps them).
  const PluginFaults& faults() const { return faults_; }

 private:
  struct Impl;
  void DecideFused(const sdk::World& world, const sdk::BallHistory& history);
  /// Composes the last tick's maps again when an override of MapOf() has replaced them.
  void RestoreTickMaps();

  /// Tells the fusion where each kick of this decision is meant to go.
  void NoteKickIntents();

  StrategyConfig config_;
  PluginHost& host_;
  PluginFaults faults_;  // before the parts that report into it
  std::shared_ptr<const SkillRegistry> skills_;
  std::unique_ptr<PlayGenerator> play_;
  std::unique_ptr<PlayGenerator> opponent_play_;
  std::unique_ptr<HeatMapEngine> maps_;
  std::unique_ptr<TreeSource> game_tree_, player_tree_;
  Formations formations_;
  Fusion fusion_;
  GameStateMachine game_;
  GameStateParams game_params_;
  TickParams tick_;
  std::unique_ptr<Impl> impl_;
  Decision decision_;
};

/// The decision record as JSON, with the key names of SPEC.md ("play", "edges", "game_tree",
/// "robots", "cover", "parameters", "timing_us", ...). `explain` adds per-edge influences.
Json DecisionToJson(const Decision& decision, Strategy& strategy, bool explain = false);

}  // namespace pbs
