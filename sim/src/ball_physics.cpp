// Simbody's half of the world: one free body (the ball) against half-spaces (floor, walls) and
// closed triangle meshes (posts, crossbar, nets), Hunt-Crossley / elastic-foundation compliant
// contact, gravity, and a custom force for rolling resistance and drag.
#include "ball_physics.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>

namespace pbs::sim::detail {
namespace {

using namespace SimTK;

/// Rolling resistance and air drag: what Hertz contact does not give (a ball rolls for ever
/// on a rigid half-space without it).
class BallResistance : public Force::Custom::Implementation {
 public:
  BallResistance(MobilizedBody ball, const BallPhysicsConfig& c) : ball_(ball), c_(c) {}
  void calcForce(const State& state, Vector_<SpatialVec>& body_forces, Vector_<SimTK::Vec3>&,
                 Vector&) const override {
    const SimTK::Vec3 p = ball_.getBodyOriginLocation(state);
    const SimTK::Vec3 v = ball_.getBodyOriginVelocity(state);
    SimTK::Vec3 f = -c_.mass_kg * c_.drag_per_s * v;
    if (p[2] < c_.radius_m + 2e-3) {  // touching the floor
      const double speed = std::hypot(v[0], v[1]);
      // Smoothed near zero speed so the ball comes to rest instead of chattering.
      const double scale = c_.mass_kg * c_.rolling_decel_m_s2 * std::min(1.0, speed / 0.05);
      if (speed > 1e-9) f += SimTK::Vec3(-v[0] / speed * scale, -v[1] / speed * scale, 0);
      // A rolling ball's spin takes 2/7 of a force at its centre (solid sphere, I = 2/5 m r^2):
      // scale by 7/5 so it slows as the analytic rolling model says.
      f *= 1.4;
    }
    ball_.applyBodyForce(state, SpatialVec(SimTK::Vec3(0), f), body_forces);
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  MobilizedBody ball_;
  BallPhysicsConfig c_;
};

}  // namespace

struct BallPhysics::Impl {
  explicit Impl(const BallPhysicsConfig& c)
      : cfg(c), matter(sys), forces(sys), tracker(sys), contact(sys, tracker) {
    sys.setUpDirection(ZAxis);
    contact.setTransitionVelocity(cfg.transition_m_s);
    Force::Gravity(forces, matter, -ZAxis, 9.81);
    const ContactMaterial mat(cfg.stiffness_pa, cfg.dissipation_s_m, cfg.static_friction,
                              cfg.dynamic_friction);
    Body& ground = matter.Ground().updBody();
    // A HalfSpace fills x > 0 of its frame: turn that to "below the floor" and "behind each
    // wall". Spheres collide with half-spaces (a Brick would be ignored).
    const double wx = cfg.half_length_m + cfg.border_m, wy = cfg.half_width_m + cfg.border_m;
    ground.addContactSurface(Transform(Rotation(Pi / 2, YAxis), SimTK::Vec3(0)),
                             ContactSurface(ContactGeometry::HalfSpace(), mat));
    ground.addContactSurface(Transform(SimTK::Vec3(wx, 0, 0)),
                             ContactSurface(ContactGeometry::HalfSpace(), mat));
    ground.addContactSurface(Transform(Rotation(Pi, ZAxis), SimTK::Vec3(-wx, 0, 0)),
                             ContactSurface(ContactGeometry::HalfSpace(), mat));
    ground.addContactSurface(Transform(Rotation(Pi / 2, ZAxis), SimTK::Vec3(0, wy, 0)),
                             ContactSurface(ContactGeometry::HalfSpace(), mat));
    ground.addContactSurface(Transform(Rotation(-Pi / 2, ZAxis), SimTK::Vec3(0, -wy, 0)),
                             ContactSurface(ContactGeometry::HalfSpace(), mat));
    // Goals: posts, crossbar and nets as closed brick meshes (elastic-foundation contact),
    // with edges of about 5 cm so the ball always meets face centres.
    const double hl = cfg.half_length_m, gw = cfg.goal_width_m / 2, gd = cfg.goal_depth_m;
    const double gh = cfg.goal_height_m, pw = cfg.post_width_m, nt = cfg.net_thickness_m;
    // Nets are soft and swallow the ball's energy; posts and crossbar are as hard as the floor.
    const ContactMaterial net_mat(cfg.stiffness_pa / 4, 4.0, cfg.static_friction,
                                  cfg.dynamic_friction);
    auto box = [&](double x0, double x1, double y0, double y1, double z0, double z1, bool net) {
      const SimTK::Vec3 half((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2);
      const double longest = std::max({half[0], half[1], half[2]});
      const int res = std::max(1, static_cast<int>(longest / 0.05 + 0.5));
      const PolygonalMesh mesh = PolygonalMesh::createBrickMesh(half, res);
      const double thickness = std::min({half[0], half[1], half[2]});
      for (const double s : {1.0, -1.0}) {  // both goals, mirrored in x
        const SimTK::Vec3 centre(s * (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
        ground.addContactSurface(
            Transform(centre),
            ContactSurface(ContactGeometry::TriangleMesh(mesh), net ? net_mat : mat, thickness));
      }
    };
    box(hl, hl + pw, gw, gw + pw, 0, gh + pw, false);                 // left post
    box(hl, hl + pw, -gw - pw, -gw, 0, gh + pw, false);               // right post
    box(hl, hl + pw, -gw, gw, gh, gh + pw, false);                    // crossbar
    box(hl + gd, hl + gd + nt, -gw - pw, gw + pw, 0, gh + pw, true);  // back net
    box(hl + pw, hl + gd, gw, gw + nt, 0, gh + pw, true);             // side nets
    box(hl + pw, hl + gd, -gw - nt, -gw, 0, gh + pw, true);
    box(hl + pw, hl + gd, -gw, gw, gh + pw, gh + pw + nt, true);  // roof net

    const double r = cfg.radius_m;
    Body::Rigid body(MassProperties(cfg.mass_kg, SimTK::Vec3(0), UnitInertia::sphere(r)));
    body.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(r), mat));
    ball = MobilizedBody::Free(matter.Ground(), Transform(), body, Transform());
    Force::Custom(forces, new BallResistance(ball, cfg));
    default_state = sys.realizeTopology();
    integ = std::make_unique<SemiExplicitEuler2Integrator>(sys);
    integ->setAccuracy(cfg.accuracy);
    integ->setMaximumStepSize(cfg.max_step_s);
    integ->setAllowInterpolation(false);  // end every step exactly on the tick
  }

  BallPhysicsConfig cfg;
  MultibodySystem sys;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  ContactTrackerSubsystem tracker;
  CompliantContactSubsystem contact;
  MobilizedBody::Free ball;
  State default_state;
  std::unique_ptr<Integrator> integ;
};

BallPhysics::BallPhysics(const BallPhysicsConfig& config) : impl_(std::make_unique<Impl>(config)) {
  // Where a ball at rest sits, so hand-overs from the rolling model start in equilibrium
  // instead of dropping the ball by a millimetre.
  Load({0, 0, config.radius_m}, {0, 0, 0}, 0);
  for (int i = 1; i <= 100; ++i) StepTo(i * config.max_step_s);
  rest_z_ = position()[2];
}

BallPhysics::~BallPhysics() = default;

void BallPhysics::Load(const Vec3d& p, const Vec3d& v, double time_s) {
  State s = impl_->default_state;
  s.setTime(time_s);
  const MobilizedBody::Free& ball = impl_->ball;
  ball.setQToFitTranslation(s, SimTK::Vec3(p[0], p[1], p[2]));
  ball.setUToFitLinearVelocity(s, SimTK::Vec3(v[0], v[1], v[2]));
  const double r = impl_->cfg.radius_m;
  // Rolling without slip when on the floor: w x (0, 0, -r) = -v.
  if (p[2] < r + 2e-3) ball.setUToFitAngularVelocity(s, SimTK::Vec3(-v[1] / r, v[0] / r, 0));
  impl_->integ->initialize(s);
}

void BallPhysics::StepTo(double time_s) {
  // The first call after initialize() only reports the start of the interval: loop.
  for (int guard = 0; guard < 1000 && impl_->integ->getTime() < time_s; ++guard)
    impl_->integ->stepTo(time_s);
}

Vec3d BallPhysics::position() const {
  const SimTK::Vec3 p = impl_->ball.getBodyOriginLocation(impl_->integ->getState());
  return {p[0], p[1], p[2]};
}
Vec3d BallPhysics::velocity() const {
  const SimTK::Vec3 v = impl_->ball.getBodyOriginVelocity(impl_->integ->getState());
  return {v[0], v[1], v[2]};
}
Vec3d BallPhysics::angular_velocity() const {
  const SimTK::Vec3 w = impl_->ball.getBodyAngularVelocity(impl_->integ->getState());
  return {w[0], w[1], w[2]};
}

}  // namespace pbs::sim::detail
