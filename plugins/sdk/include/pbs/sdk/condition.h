// `condition` plugins: the test of one inner node of a decision tree (seed 7.8, Tables 6 and 7).
// Not for the tree itself (core/trees walks it): a condition answers one yes/no question.
//
// @code
//   class BallFar : public pbs::sdk::Condition {
//    public:
//     std::vector<pbs::sdk::ParamDecl> Parameters() const override {
//       return {pbs::sdk::Number("distance_m", 4, 0, 30, "m", "how far is far")};
//     }
//     bool Evaluate(const pbs::sdk::ConditionContext& c, const pbs::sdk::Params& p,
//                   pbs::sdk::NodeMemory&) const override {
//       return pbs::sdk::Distance(c.self().pose.position(), c.world->ball.position) > p[0];
//     }
//   };
//   PBS_REGISTER_PLUGIN(BallFar, "ball_far")
// @endcode
#pragma once

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

/// Memory of one tree node for one robot, owned by the tree engine (plugins stay stateless):
/// the last outcome (for hysteresis) and when it last changed.
struct NodeMemory {
  bool initialised = false;
  bool last = false;
  double changed_at_s = 0;
  double value = 0;  ///< free slot for a condition's own memory (a start time, a count)
};

/// Facts about the ball's history that the fusion stage keeps (kick detection, possession age).
struct BallHistory {
  double last_owned_s = -1e9;      ///< last time anybody held the ball
  double last_kick_s = -1e9;       ///< last time one of ours kicked it
  Vec2 kick_target;                ///< where that kick was aimed
  bool kick_was_shot = false;
  int kicker = -1;                 ///< team index of the kicker
  int receiver = -1;               ///< team index of the intended receiver, or -1
};

struct ConditionContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const PlaySummary* play = nullptr;
  const BallHistory* history = nullptr;
  int robot_index = -1;  ///< index into world->team for the player tree, -1 for the game tree
  double time_s = 0;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
};

class PBS_SDK_API Condition : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kCondition;
  /// The outcome of the test. `memory` belongs to this node and robot and survives between ticks.
  virtual bool Evaluate(const ConditionContext& ctx, const Params& params,
                        NodeMemory& memory) const = 0;
};

}  // namespace pbs::sdk
