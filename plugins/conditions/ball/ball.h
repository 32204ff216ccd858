// Ball (seed Table 6: "team ball possession"): one of our robots holds the ball.
//
//   true  <=>  world.ball.owner == kOurs
//
// No parameters. Reads only the fused ball's owner.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Ball;
// Table 7 OurBall in its narrow sense.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Ball : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    return c.world->ball.owner == sdk::BallOwner::kOurs;
  }
};

}  // namespace pbs::conditions
