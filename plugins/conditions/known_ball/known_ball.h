// KnownBall (seed Table 6: "team knows where the ball is").
//
//   true  <=>  world.ball.known and world.ball.confidence >= min_confidence
//
// Parameters: min_confidence (default 0.1: below it the fused ball is a guess).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 KnownBall.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class KnownBall : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("min_confidence", 0.1, 0, 1, "1", "least fused confidence of a known ball")};
  static constexpr sdk::ParamKey kMinConfidence = kParams.Key("min_confidence");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    return c.world->ball.known && c.world->ball.confidence >= p[kMinConfidence];
  }
};

}  // namespace pbs::conditions
