// TransitionPass (seed Table 6, the Pass under Transition: "the transition is a pass from own
// team"): the last kick of ours was a pass (any kick not aimed at the goal).
//
//   true  <=>  BallHistory::last_kick_s is set (> -1e8) and not BallHistory::kick_was_shot
//
// It does not test that a transition is going on: the tree puts it under Transition.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Pass under
// Transition.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class TransitionPass : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    return c.history->last_kick_s > -1e8 && !c.history->kick_was_shot;
  }
};

}  // namespace pbs::conditions
