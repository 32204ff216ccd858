// Shared by the built-in skill plugins (internal, not SDK): the robot-side motion primitives the
// skills are made of. A real robot runs its own controllers; in PBS these run in the simulator.
#pragma once

#include <algorithm>
#include <cmath>

#include "pbs/sdk/skill.h"

namespace pbs::skills {

inline constexpr double kMaxSpeed_m_s = 2.5;
inline constexpr double kMaxTurn_rad_s = 4.0;
inline constexpr double kRobotRadius_m = 0.26;

/// Turn rate that faces `angle_rad`.
inline double TurnTo(const sdk::RobotView& me, double angle_rad) {
  const double err = sdk::WrapAngle(angle_rad - me.pose.theta);
  return std::clamp(5.0 * err, -kMaxTurn_rad_s, kMaxTurn_rad_s);
}

inline double Heading(sdk::Vec2 from, sdk::Vec2 to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

/// Drives towards `target` at up to `max_speed`, slowing on arrival, bending around obstacles
/// that lie ahead on the way (a lateral push away from each, stronger the closer it is).
inline sdk::Vec2 DriveTo(const sdk::RobotView& me, sdk::Vec2 target, double max_speed,
                         bool avoid = true) {
  const sdk::Vec2 here = me.pose.position();
  sdk::Vec2 to = target - here;
  const double dist = to.Norm();
  if (dist < 0.02) return {};
  const sdk::Vec2 dir = to * (1.0 / dist);
  double speed = std::min(max_speed, 1.8 * dist);  // proportional near the target
  sdk::Vec2 v = dir * speed;
  if (avoid) {
    for (const sdk::Vec2& o : me.obstacles) {
      const sdk::Vec2 rel = o - here;
      const double along = rel.Dot(dir);
      if (along <= 0 || along > std::min(dist, 1.5)) continue;
      const double lateral = rel.Cross(dir);  // > 0: obstacle on our right
      const double clearance = std::abs(lateral) - 2 * kRobotRadius_m - 0.1;
      if (clearance > 0.3) continue;
      const sdk::Vec2 left{-dir.y, dir.x};
      const double push = speed * (1.0 - std::max(0.0, clearance) / 0.3);
      v = v + left * (lateral >= 0 ? push : -push);
    }
    const double n = v.Norm();
    if (n > max_speed) v = v * (max_speed / n);
  }
  return v;
}

/// The point `distance` behind `ball` on the line from `aim` through the ball: where to stand
/// to push the ball towards `aim`.
inline sdk::Vec2 BehindBall(sdk::Vec2 ball, sdk::Vec2 aim, double distance) {
  sdk::Vec2 d = ball - aim;
  const double n = d.Norm();
  if (n < 1e-6) return ball;
  return ball + d * (distance / n);
}

}  // namespace pbs::skills
