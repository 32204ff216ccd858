// TransitionGoal (seed Table 6, the Goal under Transition: "the transition is a goal kick"): the
// last kick of ours was a shot at the opponent goal.
//
//   true  <=>  BallHistory::last_kick_s is set (> -1e8) and BallHistory::kick_was_shot
//
// It does not test that a transition is going on: the tree puts it under Transition.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Goal under
// Transition.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class TransitionGoal : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    return c.history->last_kick_s > -1e8 && c.history->kick_was_shot;
  }
};

}  // namespace pbs::conditions
