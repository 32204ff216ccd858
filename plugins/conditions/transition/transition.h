// Transition (seed Tables 6 and 7: "the ball is between actions, moving after a kick"), after a
// kick of ours, with the seed team's figures (0.5 s, 10 degrees):
//
//   true  <=>  world.ball.owner == kNone
//         and  nobody held the ball since the kick (BallHistory::last_owned_s <= last_kick_s)
//         and  ( 0 <= time_s - last_kick_s < window_s
//             or ( |ball.velocity| >= min_speed_m_s and the angle between ball.velocity and
//                  (kick_target - ball.position) <= max_angle_rad ) )
//
// A ball that rolled past its target points away from it, so the transition ends there.
// Parameters: window_s (0.5 s), max_angle_rad (10 degrees), min_speed_m_s (0.3 m/s).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Transition
// and Table 7 Transition.
#pragma once

#include <cmath>

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Transition : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("window_s", 0.5, 0, 5, "s", "always a transition this soon after the kick"),
      sdk::Number("max_angle_rad", 0.17453292519943295, 0, 3.14159265358979, "rad",
                  "ball heading this close to the kick target: still in transition"),
      sdk::Number("min_speed_m_s", 0.3, 0, 20, "m/s",
                  "slower than this, the ball is no longer travelling")};
  static constexpr sdk::ParamKey kWindow = kParams.Key("window_s");
  static constexpr sdk::ParamKey kMaxAngle = kParams.Key("max_angle_rad");
  static constexpr sdk::ParamKey kMinSpeed = kParams.Key("min_speed_m_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    const sdk::World& w = *c.world;
    const sdk::BallHistory& h = *c.history;
    if (w.ball.owner != sdk::BallOwner::kNone) return false;
    if (h.last_owned_s > h.last_kick_s) return false;
    const double age = c.time_s - h.last_kick_s;
    if (age < 0) return false;
    if (age < p[kWindow]) return true;
    const sdk::Vec2 v = w.ball.velocity, to_target = h.kick_target - w.ball.position;
    const double speed = v.Norm(), distance = to_target.Norm();
    if (speed < p[kMinSpeed] || speed <= 0 || distance <= 0) return false;
    const double cos_angle = v.Dot(to_target) / (speed * distance);
    return cos_angle >= std::cos(p[kMaxAngle]);
  }
};

}  // namespace pbs::conditions
