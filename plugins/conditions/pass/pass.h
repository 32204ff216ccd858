// Pass (seed Table 6: "team can perform a pass"; Table 7: "a pass can be performed"), with the
// seed team's hysteresis: on at probability 0.265, off below 0.185.
//
//   value, game tree or the holder itself:  the pass the play proposes to the holder,
//            Edge(holder, path[1]) when path[1] is a teammate, else Edge(holder, alternative[1])
//            when that is a teammate, else 0
//   value, any other robot:  the pass into it along the best play, Edge(path[k-1], robot) when
//            the robot is path[k] with k >= 1, else 0
//   off -> on when value >= threshold + margin; on -> off when value < threshold - margin
//
// Parameters: threshold (default 0.225), margin (default 0.04).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Pass and
// Table 7 Pass.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Pass : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("threshold", 0.225, 0, 1, "1",
                  "pass probability at the middle of the hysteresis band"),
      sdk::Number("margin", 0.04, 0, 0.5, "1", "half-width of the hysteresis band")};
  static constexpr sdk::ParamKey kThreshold = kParams.Key("threshold");
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    const sdk::PlaySummary& play = *c.play;
    double value = 0;
    if (c.robot_index < 0 || c.robot_index == play.holder) {
      value = ProposedPassProbability(play);
    } else if (HasHolder(play)) {
      const int k = play.PathPosition(c.robot_index);
      if (k >= 1) value = play.Edge(play.path[static_cast<std::size_t>(k - 1)], c.robot_index);
    }
    return sdk::Hysteresis(m, value, p[kThreshold], p[kMargin], c.time_s);
  }
};

}  // namespace pbs::conditions
