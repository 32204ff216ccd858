// Plain geometry and the field: the shared vocabulary of strategy, simulator and GUI.
// Metres and radians throughout; the seed's axes (Figure 39): we defend the goal at negative x,
// y to the left when looking at the opponent goal, the centre spot at (0, 0).
#pragma once

#include <cmath>

namespace pbs::sdk {

struct Vec2 {
  double x = 0;
  double y = 0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
  friend Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
  double Dot(Vec2 o) const { return x * o.x + y * o.y; }
  double Cross(Vec2 o) const { return x * o.y - y * o.x; }
  double Norm() const { return std::hypot(x, y); }
  double SquaredNorm() const { return x * x + y * y; }
};

inline double Distance(Vec2 a, Vec2 b) {
  return (a - b).Norm();
}

/// Rotates v by angle_rad counter-clockwise.
inline Vec2 Rotate(Vec2 v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// Wraps an angle to (-pi, pi].
inline double WrapAngle(double angle_rad) {
  constexpr double kPi = 3.14159265358979323846;
  angle_rad = std::fmod(angle_rad + kPi, 2 * kPi);
  if (angle_rad <= 0) angle_rad += 2 * kPi;
  return angle_rad - kPi;
}

struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;  ///< heading, rad, 0 along +x
  Vec2 position() const { return {x, y}; }
  friend bool operator==(const Pose&, const Pose&) = default;
};

/// Field geometry (MSL defaults). Every length in metres; areas are measured from the goal line.
struct Field {
  double length_m = 22.0;     ///< goal line to goal line
  double width_m = 14.0;      ///< side line to side line
  double border_m = 1.0;      ///< floor outside the lines, inside the walls
  double goal_width_m = 2.0;  ///< inner width of the goal mouth
  double goal_depth_m = 0.6;
  double penalty_area_length_m = 2.25;  ///< depth from the goal line
  double penalty_area_width_m = 6.5;
  double goal_area_length_m = 0.75;
  double goal_area_width_m = 3.5;
  double centre_circle_radius_m = 2.0;
  double penalty_mark_distance_m = 3.0;  ///< from the goal line
  double line_width_m = 0.125;

  double half_length() const { return length_m / 2; }
  double half_width() const { return width_m / 2; }
  /// Centre of the goal we attack (positive x).
  Vec2 their_goal() const { return {half_length(), 0}; }
  /// Centre of the goal we defend (negative x).
  Vec2 our_goal() const { return {-half_length(), 0}; }
  /// True inside the field lines (the lines belong to the field).
  bool Inside(Vec2 p) const {
    return std::abs(p.x) <= half_length() && std::abs(p.y) <= half_width();
  }
  /// True inside the field plus its border.
  bool InsideArena(Vec2 p) const {
    return std::abs(p.x) <= half_length() + border_m && std::abs(p.y) <= half_width() + border_m;
  }
};

}  // namespace pbs::sdk
