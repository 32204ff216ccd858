// Goal (seed Table 7: "the next action is a kick to the goal"), for one robot, with hysteresis.
//
//   value = Edge(robot, kGoalNode) when the robot is the holder, else 0
//   off -> on   when the best play is [robot, kGoalNode] and value >= threshold + margin
//   on  -> off  when value < threshold - margin (a best play that now starts with a pass does not
//               switch it off while the shot stays good: that is the point of the hysteresis)
//
// Parameters: threshold (default 0.225), margin (default 0.04), the seed team's pass figures.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 Goal.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Goal : public sdk::Condition {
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
    const sdk::PlaySummary& play = *c.play;
    const bool holder = HasHolder(play) && play.holder == c.robot_index;
    const double shot = holder ? play.Edge(c.robot_index, sdk::kGoalNode) : 0.0;
    const bool next_is_goal = holder && play.path.size() >= 2 && play.path[0] == c.robot_index &&
                              play.path[1] == sdk::kGoalNode;
    const bool was_on = m.initialised && m.last;
    return sdk::Hysteresis(m, (was_on || next_is_goal) ? shot : 0.0, p[kThreshold], p[kMargin],
                           c.time_s);
  }
};

}  // namespace pbs::conditions
