// FriendBall (seed Table 7: "a teammate has the ball").
//
//   true  <=>  world.ball.owner == kOurs and world.ball.owner_id != the robot's id
//
// No parameters. In the game tree (no robot) it is plain team possession.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7
// FriendBall.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class FriendBall : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    if (c.world->ball.owner != sdk::BallOwner::kOurs) return false;
    return !c.has_robot() || c.world->ball.owner_id != c.self().id;
  }
};

}  // namespace pbs::conditions
