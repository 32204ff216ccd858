// MyBall (seed Table 7: "robot has the ball").
//
//   true  <=>  world.ball.owner == kOurs and world.ball.owner_id == the robot's id
//
// No parameters; false in the game tree.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 MyBall.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class MyBall : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    if (!c.has_robot()) return false;
    return c.world->ball.owner == sdk::BallOwner::kOurs && c.world->ball.owner_id == c.self().id;
  }
};

}  // namespace pbs::conditions
