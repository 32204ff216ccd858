// Timeout (seed Table 7: "timeout to attack the robot with the ball"): the opponent has held
// the ball for timeout_s while this robot was the one pressing it (the node sits under NearBall,
// and the engine gives it fresh memory whenever the robot stops being NearBall).
//
//   memory.value = the time the opponent's possession was first seen on this branch
//   the opponent does not hold the ball  ->  false, timer cleared
//   otherwise                            ->  true once time_s - memory.value >= timeout_s
//
// Parameters: timeout_s (default 3 s).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 Timeout.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Timeout : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{sdk::Number(
      "timeout_s", 3, 0, 60, "s", "how long we press a holder before the state changes")};
  static constexpr sdk::ParamKey kTimeout = kParams.Key("timeout_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    if (c.world->ball.owner != sdk::BallOwner::kOpponent) {
      m.initialised = false;
      return false;
    }
    if (!m.initialised) {
      m.initialised = true;
      m.value = c.time_s;
      m.changed_at_s = c.time_s;
      m.last = false;
    }
    const bool now = c.time_s - m.value >= p[kTimeout];
    if (now != m.last) m.changed_at_s = c.time_s;
    m.last = now;
    return now;
  }
};

}  // namespace pbs::conditions
