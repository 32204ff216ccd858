// The ball as a Simbody body (internal to pbs::sim): its free flight, bounces and its contact
// with the floor, the walls and the goals. This header is plain C++17 on purpose: Simbody 3.7's
// headers do not compile as C++20 (ambiguous rewritten operator== on its index types), so the
// one translation unit that includes them is built as C++17 and sees no PBS header either.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

namespace pbs::sim::detail {

using Vec3d = std::array<double, 3>;

struct BallPhysicsConfig {
  double mass_kg, radius_m;
  double stiffness_pa, dissipation_s_m, static_friction, dynamic_friction, transition_m_s;
  double accuracy, max_step_s;
  double rolling_decel_m_s2, drag_per_s;
  // Static geometry: field half sizes, border to the walls, goals.
  double half_length_m, half_width_m, border_m;
  double goal_width_m, goal_depth_m, goal_height_m, post_width_m, net_thickness_m;
};

class BallPhysics {
 public:
  explicit BallPhysics(const BallPhysicsConfig& config);
  ~BallPhysics();
  BallPhysics(const BallPhysics&) = delete;
  BallPhysics& operator=(const BallPhysics&) = delete;

  /// Starts integrating from this position and velocity at `time_s`; a ball on the floor is
  /// given the spin of rolling without slip.
  void Load(const Vec3d& position, const Vec3d& velocity, double time_s);
  /// Integrates up to `time_s` exactly (internal steps no longer than max_step_s).
  void StepTo(double time_s);
  Vec3d position() const;
  Vec3d velocity() const;
  Vec3d angular_velocity() const;
  /// Height of the centre of a ball lying at rest (radius minus its Hertz penetration).
  double rest_z() const { return rest_z_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double rest_z_ = 0;
};

}  // namespace pbs::sim::detail
