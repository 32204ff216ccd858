// LPass (seed Table 7: "there are lines of pass available"), for a robot off the best play.
//
//   any_robot = false:  value = Edge(holder, robot)   (0 when the robot is the holder or nobody
//                       of ours holds the ball)
//   any_robot = true:   value = the best Edge(holder, j) over teammates j != holder
//   off -> on when value >= threshold + margin; on -> off when value < threshold - margin
//
// Parameters: threshold (default 0.225, the seed team's pass threshold), margin (default 0: no
// hysteresis), any_robot (default false).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 LPass.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Lpass : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("threshold", 0.225, 0, 1, "1", "least pass probability of an available line"),
      sdk::Number("margin", 0, 0, 0.5, "1", "half-width of the hysteresis band"),
      sdk::Boolean("any_robot", false, "a line to any teammate counts, not only to this robot")};
  static constexpr sdk::ParamKey kThreshold = kParams.Key("threshold");
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin");
  static constexpr sdk::ParamKey kAny = kParams.Key("any_robot");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    const sdk::PlaySummary& play = *c.play;
    double value = 0;
    if (HasHolder(play)) {
      if (p[kAny] != 0) {
        for (int j = 0; j < play.team_size; ++j)
          if (j != play.holder && play.Edge(play.holder, j) > value)
            value = play.Edge(play.holder, j);
      } else if (c.robot_index >= 0 && c.robot_index < play.team_size &&
                 c.robot_index != play.holder) {
        value = play.Edge(play.holder, c.robot_index);
      }
    }
    return sdk::Hysteresis(m, value, p[kThreshold], p[kMargin], c.time_s);
  }
};

}  // namespace pbs::conditions
