// GoalAllowed (seed Table 6 Goal: "team is allowed by the rules to kick to the goal"). Our
// rule-based definition, with each rule switchable:
//
//   true  <=>  one of ours holds the ball (PlaySummary::holder >= 0)
//         and  (not after_restart or not BallHistory::restart_unplayed)
//                  -- after a restart of ours, a second robot of ours must play the ball first
//         and  holder.x >= min_x_m
//                  -- no shots from behind this line (default -11 m: the whole field; set 0 for
//                     "only from the opponent half")
//
// Parameters: after_restart (default true), min_x_m (default -11, metres along the field axis,
// we attack +x). This is the team's reading of the MSL rules; check it against the rulebook of
// the competition.
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Goal.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class GoalAllowed : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Boolean("after_restart", true,
                   "refuse shots until a second robot of ours played a restart"),
      sdk::Number("min_x_m", -11, -20, 20, "m", "no shots from behind this x (we attack +x)")};
  static constexpr sdk::ParamKey kAfterRestart = kParams.Key("after_restart");
  static constexpr sdk::ParamKey kMinX = kParams.Key("min_x_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    const int h = c.play->holder;
    if (!ValidRobot(*c.world, h)) return false;
    if (p[kAfterRestart] != 0 && c.history->restart_unplayed) return false;
    return c.world->team[static_cast<std::size_t>(h)].pose.x >= p[kMinX];
  }
};

}  // namespace pbs::conditions
