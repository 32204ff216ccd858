// Opponent (seed Table 6: "opponent team has the ball or is closer").
//
//   true  <=>  world.ball.owner == kOpponent
//          or  ( world.ball.owner == kNone and an opponent is strictly nearer the ball than our
//                nearest field robot (goalkeeper excluded; none counts as infinitely far) )
//
// No parameters. With OurBall (closest) it splits an unowned ball by who is nearer; an exact tie
// is neither.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Opponent.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Opponent : public sdk::Condition {
 public:
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)p;
    (void)m;
    const sdk::World& w = *c.world;
    if (w.ball.owner == sdk::BallOwner::kOpponent) return true;
    if (w.ball.owner != sdk::BallOwner::kNone) return false;
    const double theirs = NearestOpponentDistance(w, w.ball.position);
    return theirs < kInf && theirs < NearestTeammate(w, w.ball.position, false).distance_m;
  }
};

}  // namespace pbs::conditions
