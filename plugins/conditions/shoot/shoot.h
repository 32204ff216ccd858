// Shoot (seed Table 6: "team can perform a kick"): our ball holder has a shot at the opponent
// goal good enough to take, with hysteresis so the decision does not flicker.
//
//   value = PlaySummary::Edge(holder, kGoalNode)     (0 when nobody of ours holds the ball)
//   on  when value >= threshold + margin; stays on until value < threshold - margin
//
// Parameters: threshold (default 0.225, the seed team's pass threshold, for want of a published
// shot threshold) and margin (default 0.04, their hysteresis).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Shoot.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Shoot : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("threshold", 0.225, 0, 1, "1",
                  "shot probability at the middle of the hysteresis band"),
      sdk::Number("margin", 0.04, 0, 0.5, "1", "half-width of the hysteresis band")};
  static constexpr sdk::ParamKey kThreshold = kParams.Key("threshold");
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    const double value = HasHolder(*c.play) ? c.play->Edge(c.play->holder, sdk::kGoalNode) : 0.0;
    return sdk::Hysteresis(m, value, p[kThreshold], p[kMargin], c.time_s);
  }
};

}  // namespace pbs::conditions
