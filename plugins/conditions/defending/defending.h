// Defending (seed Table 7: "robot is defending an opponent").
//
//   true  <=>  use_assignment and ConditionContext::covering says the robot covered an opponent
//              on the previous tick
//          or  radius_m > 0 and some opponent is within radius_m of the robot and the robot is our
//              field robot nearest to that opponent (ties to the lower index)
//
// The goalkeeper never is. Parameters: radius_m (default 3 m; 0 turns the distance rule off),
// use_assignment (default true).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 Defending.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Defending : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3, 0, 20, "m",
                  "an opponent this close whom we are nearest to is ours to defend"),
      sdk::Boolean("use_assignment", true, "the previous tick's Cover assignment counts")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  static constexpr sdk::ParamKey kUseAssignment = kParams.Key("use_assignment");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    if (!c.has_robot() || c.self().goalkeeper) return false;
    if (p[kUseAssignment] != 0 && c.covering &&
        static_cast<std::size_t>(c.robot_index) < c.covering->size() &&
        (*c.covering)[static_cast<std::size_t>(c.robot_index)] >= 0)
      return true;
    if (p[kRadius] <= 0) return false;
    const sdk::Vec2 me = c.self().pose.position();
    for (const auto& o : c.world->opponents) {
      if (sdk::Distance(me, o.position) > p[kRadius]) continue;
      if (NearestTeammate(*c.world, o.position, false).index == c.robot_index) return true;
    }
    return false;
  }
};

}  // namespace pbs::conditions
