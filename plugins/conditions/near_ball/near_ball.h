// NearBall (seed Table 7: "robot is the closest to the ball"): the robot is our field robot
// nearest the ball, with a distance hysteresis so two robots at about the same distance do not
// swap every tick.
//
//   d = robot's distance to the ball, o = the nearest other field robot's (infinity if none)
//   fresh memory:  d < o, or d == o and the robot has the lower team index
//   was nearest:   stays while d <= o + margin_m
//   was not:       becomes nearest when d + margin_m < o
//
// The goalkeeper is never NearBall unless include_goalkeeper. Parameters: margin_m (default
// 0.2 m), include_goalkeeper (default false).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 NearBall.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class NearBall : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("margin_m", 0.2, 0, 5, "m", "how much nearer another robot must be to take over"),
      sdk::Boolean("include_goalkeeper", false, "the goalkeeper may be the nearest")};
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin_m");
  static constexpr sdk::ParamKey kGoalkeeper = kParams.Key("include_goalkeeper");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    if (!c.has_robot()) return false;
    const sdk::World& w = *c.world;
    const bool keeper = p[kGoalkeeper] != 0;
    const bool now = [&] {
      if (c.self().goalkeeper && !keeper) return false;
      const double d = sdk::Distance(c.self().pose.position(), w.ball.position);
      const Nearest other = NearestTeammate(w, w.ball.position, keeper, c.robot_index);
      if (!m.initialised)
        return d < other.distance_m || (d == other.distance_m && c.robot_index < other.index);
      if (m.last) return d <= other.distance_m + p[kMargin];
      return d + p[kMargin] < other.distance_m;
    }();
    if (!m.initialised || now != m.last) m.changed_at_s = c.time_s;
    m.initialised = true;
    m.last = now;
    return now;
  }
};

}  // namespace pbs::conditions
