// SimWorld: Simbody for the ball (flight, bounces, floor/wall/goal contact), analytic planar
// kinematics for robots and for every robot contact. docs/simulator.md explains the split.
#include "pbs/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "ball_physics.h"
#include "pbs/core/error.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// A ball this close to a wall plane or a goal's frame is handed to Simbody's contact.
constexpr double kContactMargin_m = 0.35;

double Sign(double v) {
  return v < 0 ? -1.0 : 1.0;
}

void Check(bool ok, const char* name, double value, const char* rule) {
  if (ok) return;
  std::ostringstream os;
  os << "SimConfig: " << name << " must be " << rule << " (" << name << "=" << value << ")";
  throw Error(os.str());
}

void Validate(const SimConfig& c) {
  Check(c.step_s > 0 && c.step_s <= 0.02, "step_s", c.step_s, "in (0, 0.02]");
  Check(c.ball_mass_kg > 0, "ball_mass_kg", c.ball_mass_kg, "positive");
  Check(c.ball_radius_m > 0, "ball_radius_m", c.ball_radius_m, "positive");
  Check(c.contact_stiffness_pa > 0, "contact_stiffness_pa", c.contact_stiffness_pa, "positive");
  Check(c.contact_dissipation_s_m >= 0, "contact_dissipation_s_m", c.contact_dissipation_s_m,
        "non-negative");
  Check(c.contact_dynamic_friction >= 0 && c.contact_dynamic_friction <= c.contact_static_friction,
        "contact_dynamic_friction", c.contact_dynamic_friction, "in [0, contact_static_friction]");
  Check(c.friction_transition_m_s > 0, "friction_transition_m_s", c.friction_transition_m_s,
        "positive");
  Check(c.integrator_accuracy > 0 && c.integrator_accuracy < 1, "integrator_accuracy",
        c.integrator_accuracy, "in (0, 1)");
  Check(c.rolling_deceleration_m_s2 >= 0, "rolling_deceleration_m_s2", c.rolling_deceleration_m_s2,
        "non-negative");
  Check(c.drag_per_s >= 0, "drag_per_s", c.drag_per_s, "non-negative");
  Check(c.robot_radius_m > 0, "robot_radius_m", c.robot_radius_m, "positive");
  Check(c.max_speed_m_s > 0, "max_speed_m_s", c.max_speed_m_s, "positive");
  Check(c.max_acceleration_m_s2 > 0, "max_acceleration_m_s2", c.max_acceleration_m_s2, "positive");
  Check(c.max_turn_rad_s > 0, "max_turn_rad_s", c.max_turn_rad_s, "positive");
  Check(c.max_angular_acceleration_rad_s2 > 0, "max_angular_acceleration_rad_s2",
        c.max_angular_acceleration_rad_s2, "positive");
  Check(c.max_kick_speed_m_s > 0, "max_kick_speed_m_s", c.max_kick_speed_m_s, "positive");
  Check(c.lob_angle_rad > 0 && c.lob_angle_rad < kPi / 2, "lob_angle_rad", c.lob_angle_rad,
        "in (0, pi/2)");
  Check(c.tackle_time_s >= 0, "tackle_time_s", c.tackle_time_s, "non-negative");
  Check(c.net_thickness_m > 0, "net_thickness_m", c.net_thickness_m, "positive");
}

}  // namespace

Formation KickoffPositions(const SimConfig& config, int kickoff_team) {
  const double hl = config.field.half_length();
  // Team 0's own half is negative x; team 1's is the mirror image.
  const std::array<sdk::Vec2, kRobotsPerTeam> own = {
      sdk::Vec2{-hl + 0.5, 0.0}, sdk::Vec2{-hl / 2, 3.0}, sdk::Vec2{-hl / 2, -3.0},
      sdk::Vec2{-2.5, 1.5}, sdk::Vec2{-2.5, -1.5}};
  Formation f{};
  for (int team = 0; team < kTeams; ++team) {
    const double s = team == 0 ? 1.0 : -1.0;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      sdk::Vec2 p = own[static_cast<std::size_t>(i)];
      if (i == 4 && team == kickoff_team) p = {-0.5, 0.0};  // at the ball, facing it
      f[static_cast<std::size_t>(team)][static_cast<std::size_t>(i)] = {s * p.x, s * p.y,
                                                                        team == 0 ? 0.0 : kPi};
    }
  }
  return f;
}

struct SimWorld::Impl {
  explicit Impl(const SimConfig& c, std::uint32_t seed)
      : cfg(Validated(c)), rng(seed), physics(PhysicsConfig(cfg)) {
    rest_z = physics.rest_z();
    for (int t = 0; t < kTeams; ++t)
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        SimRobotState& r = robot(t, i + 1);
        r.team = t;
        r.id = i + 1;
      }
    Reset(KickoffPositions(cfg, 0));
  }

  static const SimConfig& Validated(const SimConfig& c) {
    Validate(c);
    return c;
  }
  static detail::BallPhysicsConfig PhysicsConfig(const SimConfig& c) {
    detail::BallPhysicsConfig p{};
    p.mass_kg = c.ball_mass_kg;
    p.radius_m = c.ball_radius_m;
    p.stiffness_pa = c.contact_stiffness_pa;
    p.dissipation_s_m = c.contact_dissipation_s_m;
    p.static_friction = c.contact_static_friction;
    p.dynamic_friction = c.contact_dynamic_friction;
    p.transition_m_s = c.friction_transition_m_s;
    p.accuracy = c.integrator_accuracy;
    p.max_step_s = c.step_s;
    p.rolling_decel_m_s2 = c.rolling_deceleration_m_s2;
    p.drag_per_s = c.drag_per_s;
    p.half_length_m = c.field.half_length();
    p.half_width_m = c.field.half_width();
    p.border_m = c.field.border_m;
    p.goal_width_m = c.field.goal_width_m;
    p.goal_depth_m = c.field.goal_depth_m;
    p.goal_height_m = c.goal_height_m;
    p.post_width_m = c.post_width_m;
    p.net_thickness_m = c.net_thickness_m;
    return p;
  }

  void LoadSimbody(const Vec3& p, const Vec3& v, double time_s) {
    physics.Load({p.x, p.y, p.z}, {v.x, v.y, v.z}, time_s);
  }

  // --- Queries. ---------------------------------------------------------------------------
  SimRobotState& robot(int team, int id) {
    return state.robots[static_cast<std::size_t>(team)][static_cast<std::size_t>(id - 1)];
  }
  std::size_t Index(int team, int id) const {
    return static_cast<std::size_t>(team * kRobotsPerTeam + id - 1);
  }
  static void CheckRobot(int team, int id) {
    if (team < 0 || team >= kTeams || id < 1 || id > kRobotsPerTeam) {
      std::ostringstream os;
      os << "SimWorld: no robot " << id << " in team " << team << " (teams 0..1, ids 1.."
         << kRobotsPerTeam << ")";
      throw Error(os.str());
    }
  }
  sdk::Vec2 GrabPoint(const SimRobotState& r) const {
    return r.pose.position() + sdk::Rotate({cfg.grab_point_m, 0}, r.pose.theta);
  }
  /// True where the ball must meet Simbody's walls or goals soon.
  bool NearStatic(sdk::Vec2 p) const {
    const double hl = cfg.field.half_length(), hw = cfg.field.half_width();
    const double wx = hl + cfg.field.border_m, wy = hw + cfg.field.border_m;
    const double m = kContactMargin_m + cfg.ball_radius_m;
    if (std::abs(p.x) > wx - m || std::abs(p.y) > wy - m) return true;
    const double gx0 = hl - m, gx1 = hl + cfg.field.goal_depth_m + cfg.net_thickness_m + m;
    const double gy = cfg.field.goal_width_m / 2 + cfg.post_width_m + cfg.net_thickness_m + m;
    return std::abs(p.x) > gx0 && std::abs(p.x) < gx1 && std::abs(p.y) < gy;
  }

  // --- Commands. ---------------------------------------------------------------------------
  void Reset(const Formation& f) {
    for (int t = 0; t < kTeams; ++t)
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        SimRobotState& r = robot(t, i + 1);
        r.pose = f[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)];
        r.velocity = {};
        r.angular_velocity_rad_s = 0;
        r.holds_ball = false;
        r.kicked = false;
        r.capacitor = 1;
      }
    actuation.fill(sdk::Actuation{});
    regrab_until.fill(-1);
    contest.fill(0);
    state.last_goal.happened = false;
    state.last_out.happened = false;
    state.ball.last_touch_team = -1;
    state.ball.last_touch_id = 0;
    PlaceBall({0, 0, 0}, {});
  }

  void PlaceBall(const Vec3& position, const Vec3& velocity) {
    const double r = cfg.ball_radius_m;
    ReleaseBall();
    SimBallState& b = state.ball;
    b.position = position;
    b.velocity = velocity;
    if (b.position.z < r) b.position.z = r;
    const bool on_floor = b.position.z <= r + 1e-9 && std::abs(velocity.z) < 1e-9;
    if (on_floor && !NearStatic(b.position.xy())) {
      b.mode = BallMode::kRolling;
    } else {
      b.mode = BallMode::kSimbody;
      Vec3 p = b.position;
      if (on_floor) p.z = rest_z;
      LoadSimbody(p, b.velocity, state.time_s);
    }
    state.ball_in_field = true;
  }

  void ReleaseBall() {
    SimBallState& b = state.ball;
    if (b.holder_team >= 0) {
      SimRobotState& h = robot(b.holder_team, b.holder_id);
      h.holds_ball = false;
      regrab_until[Index(h.team, h.id)] = state.time_s + cfg.regrab_delay_s;
    }
    b.holder_team = -1;
    b.holder_id = 0;
  }

  /// The ball leaves the dribbler with `v`; lobs and balls near walls go to Simbody.
  void LaunchBall(const Vec3& v) {
    SimBallState& b = state.ball;
    const Vec3 p = b.position;
    ReleaseBall();
    b.velocity = v;
    if (v.z > 1e-9 || NearStatic(p.xy())) {
      b.mode = BallMode::kSimbody;
      Vec3 start = p;
      start.z = v.z > 1e-9 ? cfg.ball_radius_m : rest_z;
      b.position = start;
      LoadSimbody(start, v, state.time_s);
    } else {
      b.mode = BallMode::kRolling;
      b.position.z = cfg.ball_radius_m;
    }
  }

  // --- One step. ---------------------------------------------------------------------------
  void StepOnce() {
    const double dt = cfg.step_s;
    MoveRobots(dt);
    SeparateRobots();
    KicksAndReleases();
    Tackles(dt);
    AdvanceBall(dt);
    BallRobotContacts();
    Grab();
    CarryHeldBall();
    Events();
    state.time_s += dt;
    ++state.steps;
    for (auto& team : state.robots)
      for (SimRobotState& r : team)
        r.capacitor = std::min(1.0, r.capacitor + dt / std::max(cfg.kick_recharge_s, 1e-9));
  }

  void MoveRobots(double dt) {
    for (auto& team : state.robots)
      for (SimRobotState& r : team) {
        const sdk::Actuation& a = actuation[Index(r.team, r.id)];
        sdk::Vec2 want = a.velocity_m_s;
        const double n = want.Norm();
        if (!(n <= cfg.max_speed_m_s)) want = n > 0 ? want * (cfg.max_speed_m_s / n) : sdk::Vec2{};
        sdk::Vec2 dv = want - r.velocity;
        const double dv_max = cfg.max_acceleration_m_s2 * dt;
        if (dv.Norm() > dv_max) dv = dv * (dv_max / dv.Norm());
        const sdk::Vec2 v_old = r.velocity;
        r.velocity = r.velocity + dv;
        const double w_want =
            std::clamp(std::isfinite(a.angular_velocity_rad_s) ? a.angular_velocity_rad_s : 0.0,
                       -cfg.max_turn_rad_s, cfg.max_turn_rad_s);
        const double dw_max = cfg.max_angular_acceleration_rad_s2 * dt;
        const double w_old = r.angular_velocity_rad_s;
        r.angular_velocity_rad_s += std::clamp(w_want - w_old, -dw_max, dw_max);
        const sdk::Vec2 mean = (v_old + r.velocity) * 0.5;
        r.pose.x += mean.x * dt;
        r.pose.y += mean.y * dt;
        r.pose.theta = sdk::WrapAngle(r.pose.theta + 0.5 * (w_old + r.angular_velocity_rad_s) * dt);
        r.kicked = false;
        r.dribble = a.dribble;
      }
  }

  /// Pushes `p` (a disc of radius `rad`) out of the robot-only solids: walls and goal frames.
  void ClampToArena(sdk::Vec2& p, sdk::Vec2& v, double rad) const {
    const double wx = cfg.field.half_length() + cfg.field.border_m - rad;
    const double wy = cfg.field.half_width() + cfg.field.border_m - rad;
    if (std::abs(p.x) > wx) {
      p.x = Sign(p.x) * wx;
      if (p.x * v.x > 0) v.x = 0;
    }
    if (std::abs(p.y) > wy) {
      p.y = Sign(p.y) * wy;
      if (p.y * v.y > 0) v.y = 0;
    }
    // The goal (frame and nets) as a solid box.
    const double hl = cfg.field.half_length();
    const double x0 = hl, x1 = hl + cfg.field.goal_depth_m + cfg.net_thickness_m;
    const double y1 = cfg.field.goal_width_m / 2 + cfg.post_width_m + cfg.net_thickness_m;
    const double s = Sign(p.x);
    const sdk::Vec2 q{s * p.x, p.y};  // as if at the positive goal
    const sdk::Vec2 c{std::clamp(q.x, x0, x1), std::clamp(q.y, -y1, y1)};
    const sdk::Vec2 d = q - c;
    const double dist = d.Norm();
    if (dist >= rad) return;
    sdk::Vec2 n;
    double push;
    if (dist > 1e-9) {
      n = d * (1.0 / dist);
      push = rad - dist;
    } else {  // centre inside the box: leave by the nearest face
      const double to_front = q.x - x0 + rad, to_side = y1 - std::abs(q.y) + rad;
      if (to_front < to_side) {
        n = {-1, 0};
        push = to_front;
      } else {
        n = {0, Sign(q.y)};
        push = to_side;
      }
    }
    const sdk::Vec2 nw{s * n.x, n.y};
    p = p + nw * push;
    const double vn = v.Dot(nw);
    if (vn < 0) v = v - nw * vn;
  }

  void SeparateRobots() {
    const double min_d = 2 * cfg.robot_radius_m;
    std::array<SimRobotState*, kTeams * kRobotsPerTeam> all{};
    for (int t = 0; t < kTeams; ++t)
      for (int i = 0; i < kRobotsPerTeam; ++i)
        all[static_cast<std::size_t>(t * kRobotsPerTeam + i)] = &robot(t, i + 1);
    // A few Gauss-Seidel passes in a fixed order: deterministic, and enough for a pile-up.
    for (int pass = 0; pass < 4; ++pass) {
      bool any = false;
      for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = i + 1; j < all.size(); ++j) {
          SimRobotState& a = *all[i];
          SimRobotState& b = *all[j];
          sdk::Vec2 d = b.pose.position() - a.pose.position();
          const double dist = d.Norm();
          if (dist >= min_d) continue;
          any = true;
          const sdk::Vec2 n = dist > 1e-9 ? d * (1.0 / dist) : sdk::Vec2{1, 0};
          const double half = 0.5 * (min_d - dist);
          a.pose.x -= n.x * half;
          a.pose.y -= n.y * half;
          b.pose.x += n.x * half;
          b.pose.y += n.y * half;
          const double closing = (a.velocity - b.velocity).Dot(n);  // equal masses
          if (closing > 0) {
            a.velocity = a.velocity - n * (0.5 * closing);
            b.velocity = b.velocity + n * (0.5 * closing);
          }
        }
      // The ball a robot holds is part of it: others are pushed off it.
      const SimBallState& ball = state.ball;
      if (ball.holder_team >= 0) {
        const SimRobotState& h = robot(ball.holder_team, ball.holder_id);
        const sdk::Vec2 bp = GrabPoint(h);
        const double md = cfg.robot_radius_m + cfg.ball_radius_m;
        for (SimRobotState* o : all) {
          if (o == &h) continue;
          const sdk::Vec2 d = o->pose.position() - bp;
          const double dist = d.Norm();
          if (dist >= md) continue;
          any = true;
          const sdk::Vec2 n = dist > 1e-9 ? d * (1.0 / dist) : sdk::Vec2{1, 0};
          o->pose.x += n.x * (md - dist);
          o->pose.y += n.y * (md - dist);
          const double vn = o->velocity.Dot(n);
          if (vn < 0) o->velocity = o->velocity - n * vn;
        }
      }
      for (SimRobotState* r : all) {
        sdk::Vec2 p = r->pose.position();
        ClampToArena(p, r->velocity, cfg.robot_radius_m);
        r->pose.x = p.x;
        r->pose.y = p.y;
        if (r->holds_ball) {  // keep the held ball out of walls and goals too
          sdk::Vec2 bp = GrabPoint(*r), bv;
          const sdk::Vec2 before = bp;
          ClampToArena(bp, bv, cfg.ball_radius_m);
          r->pose.x += bp.x - before.x;
          r->pose.y += bp.y - before.y;
        }
      }
      if (!any) break;
    }
  }

  void KicksAndReleases() {
    SimBallState& b = state.ball;
    if (b.holder_team < 0) return;
    SimRobotState& h = robot(b.holder_team, b.holder_id);
    const sdk::Actuation& a = actuation[Index(h.team, h.id)];
    if (a.kick_strength > 0 && h.capacitor >= 1) {
      const double strength = std::clamp(a.kick_strength, 0.0, 1.0);
      double dir = h.pose.theta;
      if (cfg.kick_direction_noise_rad > 0)
        dir += std::normal_distribution<double>(0, cfg.kick_direction_noise_rad)(rng);
      const double speed = strength * cfg.max_kick_speed_m_s;
      const double horizontal = a.lob ? speed * std::cos(cfg.lob_angle_rad) : speed;
      const double up = a.lob ? speed * std::sin(cfg.lob_angle_rad) : 0;
      Vec3 v{h.velocity.x + horizontal * std::cos(dir), h.velocity.y + horizontal * std::sin(dir),
             up};
      h.capacitor = 0;
      h.kicked = true;
      LaunchBall(v);
    } else if (!a.dribble) {
      const Vec3 v = b.velocity;
      LaunchBall({v.x, v.y, 0});
    }
  }

  void AdvanceBall(double dt) {
    SimBallState& b = state.ball;
    if (b.mode == BallMode::kHeld) return;
    if (b.mode == BallMode::kRolling && NearStatic(b.position.xy() + b.velocity.xy() * dt)) {
      b.mode = BallMode::kSimbody;
      b.position.z = rest_z;
      LoadSimbody(b.position, {b.velocity.x, b.velocity.y, 0}, state.time_s);
    }
    if (b.mode == BallMode::kRolling) {
      // The same resistance as BallResistance applies in Simbody, integrated exactly.
      const sdk::Vec2 v = b.velocity.xy();
      const double speed = v.Norm();
      double next = speed * std::exp(-cfg.drag_per_s * dt) - cfg.rolling_deceleration_m_s2 * dt;
      next = std::max(0.0, next);
      const sdk::Vec2 nv = speed > 1e-12 ? v * (next / speed) : sdk::Vec2{};
      b.position.x += 0.5 * (v.x + nv.x) * dt;
      b.position.y += 0.5 * (v.y + nv.y) * dt;
      b.position.z = cfg.ball_radius_m;
      b.velocity = {nv.x, nv.y, 0};
      return;
    }
    ++simbody_steps;
    physics.StepTo(state.time_s + dt);
    const detail::Vec3d p = physics.position();
    const detail::Vec3d v = physics.velocity();
    const detail::Vec3d w = physics.angular_velocity();
    b.position = {p[0], p[1], p[2]};
    b.velocity = {v[0], v[1], v[2]};
    // Back to the cheap model once it rolls quietly on the floor in the open.
    const double r = cfg.ball_radius_m;
    const double slip = std::hypot(v[0] - w[1] * r, v[1] + w[0] * r);
    if (std::abs(v[2]) < 0.05 && std::abs(p[2] - rest_z) < 2e-3 && slip < 0.05 &&
        !NearStatic(b.position.xy())) {
      b.mode = BallMode::kRolling;
      b.position.z = r;
      b.velocity.z = 0;
    }
  }

  /// Ball against the robots' hexagonal bodies (kinematic: they do not recoil).
  void BallRobotContacts() {
    SimBallState& b = state.ball;
    if (b.mode == BallMode::kHeld) return;
    const double r = cfg.ball_radius_m;
    if (b.position.z - r > cfg.robot_height_m) return;  // flies over everyone
    bool changed = false;
    const double R = cfg.robot_radius_m;
    for (auto& team : state.robots)
      for (SimRobotState& rb : team) {
        sdk::Vec2 rel = b.position.xy() - rb.pose.position();
        if (rel.SquaredNorm() > (R + r) * (R + r)) continue;
        const sdk::Vec2 q = sdk::Rotate(rel, -rb.pose.theta);
        // Closest point of the hexagon (corners at 30 + 60k degrees, a flat at the front).
        double best = 1e9;
        sdk::Vec2 closest;
        bool inside = true;
        double max_face = -1e9;
        sdk::Vec2 face_n;
        const double apothem = R * std::cos(kPi / 6);
        for (int k = 0; k < 6; ++k) {
          const double a0 = kPi / 6 + k * kPi / 3, a1 = a0 + kPi / 3;
          const sdk::Vec2 v0{R * std::cos(a0), R * std::sin(a0)};
          const sdk::Vec2 v1{R * std::cos(a1), R * std::sin(a1)};
          const sdk::Vec2 n{std::cos(a0 + kPi / 6), std::sin(a0 + kPi / 6)};
          const double sd = q.Dot(n) - apothem;
          if (sd > 0) inside = false;
          if (sd > max_face) {
            max_face = sd;
            face_n = n;
          }
          const sdk::Vec2 e = v1 - v0;
          const double t = std::clamp((q - v0).Dot(e) / e.SquaredNorm(), 0.0, 1.0);
          const sdk::Vec2 c = v0 + e * t;
          const double d = sdk::Distance(q, c);
          if (d < best) {
            best = d;
            closest = c;
          }
        }
        sdk::Vec2 n_local;
        double depth;
        if (inside) {
          n_local = face_n;
          depth = r - max_face;
          closest = q - face_n * max_face;
        } else {
          if (best >= r) continue;
          n_local = (q - closest) * (1.0 / std::max(best, 1e-12));
          depth = r - best;
        }
        const sdk::Vec2 n = sdk::Rotate(n_local, rb.pose.theta);
        const sdk::Vec2 arm = sdk::Rotate(closest, rb.pose.theta);
        const sdk::Vec2 v_point =
            rb.velocity + sdk::Vec2{-arm.y, arm.x} * rb.angular_velocity_rad_s;
        sdk::Vec2 vb = b.velocity.xy();
        const double vn = (vb - v_point).Dot(n);
        if (vn < 0) vb = vb - n * ((1 + cfg.robot_restitution) * vn);
        b.position.x += n.x * depth;
        b.position.y += n.y * depth;
        b.velocity.x = vb.x;
        b.velocity.y = vb.y;
        b.last_touch_team = rb.team;
        b.last_touch_id = rb.id;
        changed = true;
      }
    if (changed && b.mode == BallMode::kSimbody) {
      LoadSimbody(b.position, b.velocity, state.time_s + cfg.step_s);
    }
  }

  /// An opponent pressing its dribbler on the held ball long enough knocks it loose: the ball
  /// leaves both robots with their mean front velocity, and neither can grab it at once.
  void Tackles(double dt) {
    SimBallState& b = state.ball;
    if (b.holder_team < 0) {
      contest.fill(0);
      return;
    }
    if (cfg.tackle_time_s <= 0) return;
    const SimRobotState& h = robot(b.holder_team, b.holder_id);
    const sdk::Vec2 ball = GrabPoint(h);
    for (auto& team : state.robots)
      for (SimRobotState& rb : team) {
        const std::size_t i = Index(rb.team, rb.id);
        const sdk::Vec2 q = sdk::Rotate(ball - rb.pose.position(), -rb.pose.theta);
        const bool pressing = rb.team != h.team && actuation[i].dribble && q.x > 0 &&
                              sdk::Distance(GrabPoint(rb), ball) < cfg.grab_radius_m;
        contest[i] = pressing ? contest[i] + dt : 0;
        if (contest[i] < cfg.tackle_time_s) continue;
        const sdk::Vec2 v = (h.velocity + rb.velocity) * 0.5;
        regrab_until[i] = state.time_s + cfg.regrab_delay_s;
        contest.fill(0);
        LaunchBall({v.x, v.y, 0});
        b.last_touch_team = rb.team;
        b.last_touch_id = rb.id;
        return;
      }
  }

  void Grab() {
    SimBallState& b = state.ball;
    if (b.holder_team >= 0) return;
    if (b.position.z - cfg.ball_radius_m > cfg.grab_max_height_m) return;
    SimRobotState* best = nullptr;
    double best_d = cfg.grab_radius_m;
    for (auto& team : state.robots)
      for (SimRobotState& rb : team) {
        const std::size_t i = Index(rb.team, rb.id);
        if (!actuation[i].dribble || state.time_s < regrab_until[i]) continue;
        const double d = sdk::Distance(GrabPoint(rb), b.position.xy());
        // The ball must be in front of the robot's face, not beside or behind it.
        const sdk::Vec2 q = sdk::Rotate(b.position.xy() - rb.pose.position(), -rb.pose.theta);
        if (d < best_d && q.x > 0) {
          best_d = d;
          best = &rb;
        }
      }
    if (!best) return;
    b.mode = BallMode::kHeld;
    b.holder_team = best->team;
    b.holder_id = best->id;
    b.last_touch_team = best->team;
    b.last_touch_id = best->id;
    best->holds_ball = true;
  }

  void CarryHeldBall() {
    SimBallState& b = state.ball;
    if (b.holder_team < 0) return;
    const SimRobotState& h = robot(b.holder_team, b.holder_id);
    const sdk::Vec2 p = GrabPoint(h);
    const sdk::Vec2 arm = p - h.pose.position();
    const sdk::Vec2 v = h.velocity + sdk::Vec2{-arm.y, arm.x} * h.angular_velocity_rad_s;
    b.position = {p.x, p.y, cfg.ball_radius_m};
    b.velocity = {v.x, v.y, 0};
  }

  void Events() {
    if (!state.ball_in_field) return;
    const SimBallState& b = state.ball;
    const double hl = cfg.field.half_length(), hw = cfg.field.half_width();
    const double r = cfg.ball_radius_m;
    const Vec3 p = b.position;
    if (std::abs(p.x) > hl + r) {
      state.ball_in_field = false;
      if (std::abs(p.y) < cfg.field.goal_width_m / 2 && p.z < cfg.goal_height_m) {
        GoalEvent& g = state.last_goal;
        g.happened = true;
        g.time_s = state.time_s + cfg.step_s;
        g.scoring_team = p.x > 0 ? 0 : 1;
        ++g.count;
        return;
      }
      Out(OutLine::kGoalLine, {Sign(p.x) * hl, std::clamp(p.y, -hw, hw)});
    } else if (std::abs(p.y) > hw + r) {
      state.ball_in_field = false;
      Out(OutLine::kSideLine, {std::clamp(p.x, -hl, hl), Sign(p.y) * hw});
    }
  }

  void Out(OutLine line, sdk::Vec2 where) {
    OutEvent& o = state.last_out;
    o.happened = true;
    o.time_s = state.time_s + cfg.step_s;
    o.line = line;
    o.where = where;
    o.last_touch_team = state.ball.last_touch_team;
    o.last_touch_id = state.ball.last_touch_id;
    ++o.count;
  }

  SimConfig cfg;
  std::mt19937 rng;
  SimState state;
  std::array<sdk::Actuation, kTeams * kRobotsPerTeam> actuation{};
  std::array<double, kTeams * kRobotsPerTeam> regrab_until{};
  std::array<double, kTeams * kRobotsPerTeam> contest{};  ///< time pressing on the held ball
  std::uint64_t simbody_steps = 0;

  detail::BallPhysics physics;
  double rest_z = 0;
};

SimWorld::SimWorld(const SimConfig& config, std::uint32_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {}
SimWorld::~SimWorld() = default;

const SimConfig& SimWorld::config() const {
  return impl_->cfg;
}

void SimWorld::Reset(const Formation& formation) {
  impl_->Reset(formation);
}

void SimWorld::SetActuation(int team, int id, const sdk::Actuation& actuation) {
  Impl::CheckRobot(team, id);
  impl_->actuation[impl_->Index(team, id)] = actuation;
}

void SimWorld::Step(double duration_s) {
  const double n = std::round(duration_s / impl_->cfg.step_s);
  const long steps = std::max(1L, static_cast<long>(n));
  for (long i = 0; i < steps; ++i) impl_->StepOnce();
}

const SimState& SimWorld::State() const {
  return impl_->state;
}

void SimWorld::PlaceBall(const Vec3& position, const Vec3& velocity) {
  impl_->PlaceBall(position, velocity);
}

void SimWorld::PlaceRobot(int team, int id, const sdk::Pose& pose, sdk::Vec2 velocity) {
  Impl::CheckRobot(team, id);
  SimRobotState& r = impl_->robot(team, id);
  if (r.holds_ball) {
    impl_->ReleaseBall();
    impl_->LaunchBall({0, 0, 0});
  }
  r.pose = pose;
  r.velocity = velocity;
  r.angular_velocity_rad_s = 0;
}

std::uint64_t SimWorld::simbody_steps() const {
  return impl_->simbody_steps;
}

}  // namespace pbs::sim
