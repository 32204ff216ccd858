// InPath (seed Table 7: "robot is in the ideal ball path").
//
//   true  <=>  the robot is on PlaySummary::path (the holder included)
//          or  (include_alternative and the robot is on PlaySummary::alternative)
//
// False in the game tree (no robot). Parameters: include_alternative (default false).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 InPath.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class InPath : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Boolean("include_alternative", false, "the alternative play counts too")};
  static constexpr sdk::ParamKey kAlternative = kParams.Key("include_alternative");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    if (c.robot_index < 0) return false;
    if (c.play->PathPosition(c.robot_index) >= 0) return true;
    if (p[kAlternative] == 0) return false;
    for (int r : c.play->alternative)
      if (r == c.robot_index) return true;
    return false;
  }
};

}  // namespace pbs::conditions
