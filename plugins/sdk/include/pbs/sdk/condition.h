// `condition` plugins: the test of one inner node of a decision tree (seed 7.8, Tables 6 and 7).
// Not for the tree itself (core/trees walks it): a condition answers one yes/no question about
// the situation the strategy tick hands it (world, best play, ball history, one robot).
//
// @code
//   constexpr pbs::sdk::ParamTable kParams{
//       pbs::sdk::Number("distance_m", 4, 0, 30, "m", "how far is far")};
//   constexpr pbs::sdk::ParamKey kDistance = kParams.Key("distance_m");
//
//   class BallFar : public pbs::sdk::Condition {
//    public:
//     std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
//     bool Evaluate(const pbs::sdk::ConditionContext& c, const pbs::sdk::Params& p,
//                   pbs::sdk::NodeMemory&) const override {
//       return pbs::sdk::Distance(c.self().pose.position(), c.world->ball.position) >
//              p[kDistance];
//     }
//   };
//   PBS_REGISTER_PLUGIN(BallFar, "ball_far")
// @endcode
#pragma once

#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

/// Memory of one tree node for one robot, owned by the tree engine (plugins stay stateless):
/// the last outcome (for hysteresis) and when it last changed. The engine hands a node fresh
/// memory (initialised == false) whenever the node was not visited on the previous evaluation
/// of the same tree for the same robot, so held states and timers never outlive the branch
/// that needed them.
struct NodeMemory {
  bool initialised = false;
  bool last = false;
  double changed_at_s = 0;
  double value = 0;  ///< free slot for a condition's own memory (a start time, a count)
};

/// Facts about the ball's history that the fusion stage keeps (kick detection, possession age).
/// The tick fills every field; conditions only read them.
struct BallHistory {
  double last_owned_s = -1e9;               ///< last time anybody (either team) held it
  BallOwner last_owner = BallOwner::kNone;  ///< who held it then (kNone: nobody yet)
  double last_kick_s = -1e9;                ///< last time one of ours kicked it
  Vec2 kick_from;                           ///< where the ball was when that kick was made
  Vec2 kick_target;                         ///< where that kick was aimed
  bool kick_was_shot = false;               ///< the kick was at the opponent goal (else a pass)
  int kicker = -1;                          ///< team index of the kicker
  int receiver = -1;                        ///< team index of the intended receiver, or -1
  /// A restart of ours (kick-off, free kick, goal kick, throw-in, corner) was taken and no
  /// second robot of ours has touched the ball since: a shot at goal is not allowed yet.
  bool restart_unplayed = false;
};

/// Everything a condition may read. Pointers are never null when a tree is evaluated, except
/// `covering`, which is optional.
struct ConditionContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const PlaySummary* play = nullptr;
  const BallHistory* history = nullptr;
  int robot_index = -1;  ///< index into world->team for the player tree, -1 for the game tree
  double time_s = 0;
  /// Per team index, the opponent index that robot was assigned to Cover on the previous tick,
  /// or -1; null when the caller does not track it.
  const std::vector<int>* covering = nullptr;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
  bool has_robot() const {
    return robot_index >= 0 && static_cast<std::size_t>(robot_index) < world->team.size();
  }
};

/// A decision with hysteresis on `value`: once on it stays on until `value` falls below
/// `threshold - margin`; once off it stays off until `value` reaches `threshold + margin`.
/// Fresh memory starts off. Conditions that need hysteresis call this with their node memory.
inline bool Hysteresis(NodeMemory& memory, double value, double threshold, double margin,
                       double time_s) {
  const bool was = memory.initialised && memory.last;
  const bool now = was ? !(value < threshold - margin) : value >= threshold + margin;
  if (!memory.initialised || now != memory.last) memory.changed_at_s = time_s;
  memory.initialised = true;
  memory.last = now;
  return now;
}

class PBS_SDK_API Condition : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kCondition;
  /// The outcome of the test. `memory` belongs to this node and robot and survives between ticks.
  /// A throw is a fault of this plugin that the host contains: the test does not hold, and
  /// `memory` is put back as it was before the call (docs/plugins.md).
  virtual bool Evaluate(const ConditionContext& ctx, const Params& params,
                        NodeMemory& memory) const = 0;
};

}  // namespace pbs::sdk
