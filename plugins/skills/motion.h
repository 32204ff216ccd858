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
inline constexpr double kPi = 3.14159265358979323846;

/// Turn rate that faces `angle_rad`.
inline double TurnTo(const sdk::RobotView& me, double angle_rad) {
  const double err = sdk::WrapAngle(angle_rad - me.pose.theta);
  return std::clamp(5.0 * err, -kMaxTurn_rad_s, kMaxTurn_rad_s);
}

inline double Heading(sdk::Vec2 from, sdk::Vec2 to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

/// Drives towards `target` at up to `max_speed`, slowing on arrival (proportional, gentle
/// enough for the robot's acceleration), and goes around obstacles: the nearest robot that
/// blocks the straight way is passed on its freer side through a point `kClearance_m` beside
/// it, and any robot closer than that pushes this one away.
inline constexpr double kClearance_m = 2 * kRobotRadius_m + 0.25;

inline sdk::Vec2 DriveTo(const sdk::RobotView& me, sdk::Vec2 target, double max_speed,
                         bool avoid = true) {
  const sdk::Vec2 here = me.pose.position();
  sdk::Vec2 to = target - here;
  const double dist = to.Norm();
  if (dist < 0.02) return {};
  sdk::Vec2 dir = to * (1.0 / dist);
  const double speed = std::min(max_speed, 1.8 * dist);  // proportional near the target
  if (!avoid) return dir * speed;
  // The nearest obstacle in the corridor towards the target.
  const sdk::Vec2* block = nullptr;
  double block_along = 1e9, block_lateral = 0;
  for (const sdk::Vec2& o : me.obstacles) {
    const sdk::Vec2 rel = o - here;
    const double along = rel.Dot(dir);
    const double lateral = dir.Cross(rel);  // > 0: obstacle on our left
    if (along <= 0 || along > dist + kRobotRadius_m || std::abs(lateral) >= kClearance_m) continue;
    if (sdk::Distance(o, target) < kRobotRadius_m) continue;  // someone stands on the target
    if (along < block_along) {
      block = &o;
      block_along = along;
      block_lateral = lateral;
    }
  }
  if (block) {
    const sdk::Vec2 left{-dir.y, dir.x};
    const double side = block_lateral > 0 ? -1.0 : 1.0;  // pass on the other side
    const sdk::Vec2 waypoint = *block + left * (side * kClearance_m);
    const sdk::Vec2 w = waypoint - here;
    if (w.Norm() > 1e-6) dir = w * (1.0 / w.Norm());
  }
  sdk::Vec2 v = dir * speed;
  for (const sdk::Vec2& o : me.obstacles) {  // too close already: back off
    const sdk::Vec2 rel = here - o;
    const double d = rel.Norm();
    if (d > 1e-6 && d < kClearance_m - 0.1) v = v + rel * ((kClearance_m - 0.1 - d) * 3.0 / d);
  }
  const double n = v.Norm();
  if (n > max_speed) v = v * (max_speed / n);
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
