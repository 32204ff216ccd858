// The camera, localisation and diagnostics model of the simulated robots.
#include "pbs/sim/perception.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pbs/core/error.h"

namespace pbs::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

sdk::Pose ToTeamFrame(int team, const sdk::Pose& pose) {
  if (team == 0) return pose;
  return {-pose.x, -pose.y, sdk::WrapAngle(pose.theta + kPi)};
}
sdk::Vec2 ToTeamFrame(int team, sdk::Vec2 p) {
  return team == 0 ? p : sdk::Vec2{-p.x, -p.y};
}
sdk::Pose FromTeamFrame(int team, const sdk::Pose& pose) {
  return ToTeamFrame(team, pose);
}
sdk::Vec2 FromTeamFrame(int team, sdk::Vec2 p) {
  return ToTeamFrame(team, p);
}

sdk::World GroundTruth(const SimState& state, const SimConfig& config, int team) {
  sdk::World w;
  w.time_s = state.time_s;
  for (const SimRobotState& r : state.robots[static_cast<std::size_t>(team)]) {
    sdk::TeamRobot t;
    t.id = r.id;
    t.pose = ToTeamFrame(team, r.pose);
    t.velocity = ToTeamFrame(team, r.velocity);
    t.goalkeeper = r.id == 1;
    t.holds_ball = r.holds_ball;
    w.team.push_back(t);
  }
  for (const SimRobotState& r : state.robots[static_cast<std::size_t>(1 - team)])
    w.opponents.push_back({ToTeamFrame(team, r.pose.position()), ToTeamFrame(team, r.velocity), 1});
  const SimBallState& b = state.ball;
  w.ball.position = ToTeamFrame(team, b.position.xy());
  w.ball.velocity = ToTeamFrame(team, b.velocity.xy());
  w.ball.z_m = std::max(0.0, b.position.z - config.ball_radius_m);
  w.ball.owner = b.holder_team < 0       ? sdk::BallOwner::kNone
                 : b.holder_team == team ? sdk::BallOwner::kOurs
                                         : sdk::BallOwner::kOpponent;
  w.ball.owner_id = b.holder_team == team ? b.holder_id : -1;
  return w;
}

Perception::Perception(const PerceptionConfig& config, const SimConfig& world, std::uint32_t seed)
    : cfg_(config), world_(world), rng_(seed) {
  auto fail = [](const char* name, double v, const char* rule) {
    std::ostringstream os;
    os << "PerceptionConfig: " << name << " must be " << rule << " (" << name << "=" << v << ")";
    throw Error(os.str());
  };
  if (!(cfg_.range_m > 0)) fail("range_m", cfg_.range_m, "positive");
  if (!(cfg_.rate_hz > 0)) fail("rate_hz", cfg_.rate_hz, "positive");
  if (!(cfg_.miss_probability >= 0 && cfg_.miss_probability <= 1))
    fail("miss_probability", cfg_.miss_probability, "in [0, 1]");
  if (!(cfg_.confidence_falloff >= 0 && cfg_.confidence_falloff <= 1))
    fail("confidence_falloff", cfg_.confidence_falloff, "in [0, 1]");
  if (cfg_.sigma_base_m < 0 || cfg_.sigma_per_m < 0)
    fail("sigma_base_m", cfg_.sigma_base_m, "non-negative, as sigma_per_m");
  const double period = 1.0 / cfg_.rate_hz;
  for (std::size_t i = 0; i < next_frame_s_.size(); ++i) {
    // Staggered so the five robots of a team do not all report in the same step, and the same
    // for both teams: robot k of each looks at the same moment. (Staggering all ten in a row put
    // team 1's frames half a period nearer each strategy tick than team 0's: a mirror match then
    // favoured team 1, whose strategy always saw a fresher world.)
    const std::size_t slot = i % kRobotsPerTeam;
    next_frame_s_[i] = period * (static_cast<double>(slot) + 0.5) / kRobotsPerTeam;
    battery_start_[i] =
        cfg_.noise ? 95 + 5 * std::uniform_real_distribution<double>(0, 1)(rng_) : 100;
  }
}

double Perception::Gauss(double sigma) {
  if (!cfg_.noise || sigma <= 0) return 0;
  return std::normal_distribution<double>(0, sigma)(rng_);
}

void Perception::Update(const SimState& state, std::vector<SimReport>& out) {
  const double period = 1.0 / cfg_.rate_hz;
  for (int team = 0; team < kTeams; ++team)
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      double& next = next_frame_s_[Index(team, id)];
      if (state.time_s + 1e-9 < next) continue;
      while (next <= state.time_s + 1e-9) next += period;
      out.push_back({team, Look(state, team, id)});
    }
}

RobotReport Perception::Look(const SimState& state, int team, int id) {
  if (team < 0 || team >= kTeams || id < 1 || id > kRobotsPerTeam) {
    std::ostringstream os;
    os << "Perception: no robot " << id << " in team " << team;
    throw Error(os.str());
  }
  const SimRobotState& me = state.robot(team, id);
  Detection& d = frames_[Index(team, id)];
  d.time_s = state.time_s;
  const sdk::Vec2 here = me.pose.position();
  const double theta = me.pose.theta;
  // One detection: visible within range, missed sometimes, noisier and less sure far away.
  auto detect = [&](sdk::Vec2 where, sdk::Vec2& rel, double& confidence) {
    const double dist = sdk::Distance(here, where);
    if (dist > cfg_.range_m) return false;
    if (cfg_.noise && std::uniform_real_distribution<double>(0, 1)(rng_) < cfg_.miss_probability)
      return false;
    const double sigma = cfg_.sigma_base_m + cfg_.sigma_per_m * dist;
    rel = sdk::Rotate(where - here, -theta) + sdk::Vec2{Gauss(sigma), Gauss(sigma)};
    double c = 1 - cfg_.confidence_falloff * dist / cfg_.range_m;
    if (cfg_.noise) c *= std::uniform_real_distribution<double>(0.9, 1.0)(rng_);
    confidence = std::clamp(c, 0.0, 1.0);
    return true;
  };

  RobotReport rep;
  rep.robot_id = id;
  rep.sequence = ++sequence_[Index(team, id)];
  rep.time_s = state.time_s;
  d.pose = ToTeamFrame(team, me.pose);
  d.pose.x += Gauss(cfg_.pose_sigma_m);
  d.pose.y += Gauss(cfg_.pose_sigma_m);
  d.pose.theta = sdk::WrapAngle(d.pose.theta + Gauss(cfg_.pose_sigma_rad));
  rep.pose = d.pose;

  const SimBallState& ball = state.ball;
  const bool mine = ball.holder_team == team && ball.holder_id == id;
  if (mine) {  // the dribbler's own sensors: no camera needed
    d.ball_seen = true;
    d.ball_relative = sdk::Rotate(ball.position.xy() - here, -theta);
    d.ball_confidence = 1;
  } else {
    d.ball_seen = detect(ball.position.xy(), d.ball_relative, d.ball_confidence);
  }
  // The robot's own ball tracker (a filter over its frames, modelled as the true motion plus
  // an error rather than simulated).
  d.ball_velocity = d.ball_seen ? ToTeamFrame(team, ball.velocity.xy()) +
                                      sdk::Vec2{Gauss(cfg_.ball_velocity_sigma_m_s),
                                                Gauss(cfg_.ball_velocity_sigma_m_s)}
                                : sdk::Vec2{};
  if (mine) d.ball_velocity = ToTeamFrame(team, ball.velocity.xy());
  rep.ball.seen = d.ball_seen;
  rep.ball.relative = d.ball_seen ? d.ball_relative : sdk::Vec2{};
  rep.ball.confidence = d.ball_seen ? d.ball_confidence : 0;
  rep.ball.held = mine;
  rep.ball.dribbler_status = mine ? 1 : 3;

  d.teammates.clear();
  d.opponents.clear();
  for (int t = 0; t < kTeams; ++t)
    for (const SimRobotState& o : state.robots[static_cast<std::size_t>(t)]) {
      if (t == team && o.id == id) continue;
      SeenRobot seen;
      if (!detect(o.pose.position(), seen.relative, seen.confidence)) continue;
      (t == team ? d.teammates : d.opponents).push_back(seen);
    }
  rep.teammates = d.teammates;
  rep.opponents = d.opponents;
  rep.diagnostics = MakeDiagnostics(state, me);
  return rep;
}

Diagnostics Perception::MakeDiagnostics(const SimState& state, const SimRobotState& r) {
  Diagnostics g;
  const double t = state.time_s;
  const std::size_t i = Index(r.team, r.id);
  g.battery_pct = std::clamp(battery_start_[i] - cfg_.battery_drain_pct_per_s * t, 0.0, 100.0);
  g.battery12_pct =
      std::clamp(battery_start_[i] - 0.8 * cfg_.battery_drain_pct_per_s * t, 0.0, 100.0);
  g.pc_battery_pct = std::clamp(100 - 0.5 * cfg_.battery_drain_pct_per_s * t, 0.0, 100.0);
  g.pc_discharging = true;
  g.qc1_pct = std::clamp(100 - std::abs(Gauss(1.0)), 0.0, 100.0);
  g.qcomni_pct = std::clamp(100 - std::abs(Gauss(1.0)), 0.0, 100.0);
  g.capacitor_pct = 100 * r.capacitor;
  const sdk::Pose own = ToTeamFrame(r.team, r.pose);
  double compass = own.theta * 180 / kPi;
  if (compass < 0) compass += 360;
  g.compass_deg = compass;
  const double speed = r.velocity.Norm();
  g.linear_velocity = std::min(100.0, 100 * speed / world_.max_speed_m_s);
  g.angular_velocity =
      std::min(100.0, 100 * std::abs(r.angular_velocity_rad_s) / world_.max_turn_rad_s);
  if (speed > 1e-6) {  // movement direction in the robot frame
    const sdk::Vec2 rel = sdk::Rotate(r.velocity, -r.pose.theta);
    double dir = std::atan2(rel.y, rel.x) * 180 / kPi;
    if (dir < 0) dir += 360;
    g.direction_deg = dir;
  }
  const bool held = r.holds_ball;
  g.dribbler_velocity_left = g.dribbler_velocity_right = r.dribble ? 60 : 0;
  g.dribbler_distance_left_mm = g.dribbler_distance_right_mm = held ? 15 : 120;
  // Motors warm up with use over minutes; CPU and GPU wander around their means.
  g.motor_temperature_c = 30 + 15 * (1 - std::exp(-t / 600)) + 5 * speed / world_.max_speed_m_s;
  g.cpu_pct = std::clamp(cfg_.cpu_pct + Gauss(5), 0.0, 100.0);
  g.cpu_temperature_c = cfg_.cpu_temperature_c + 5 * (1 - std::exp(-t / 300)) + Gauss(0.5);
  g.gpu_pct = std::clamp(30 + Gauss(5), 0.0, 100.0);
  g.gpu_temperature_c = 50 + Gauss(0.5);
  g.loop_ms = std::max(1.0, cfg_.loop_ms + Gauss(cfg_.loop_jitter_ms));
  g.commit = cfg_.commit;
  return g;
}

sdk::RobotView Perception::View(const SimState& state, int team, int id,
                                std::vector<sdk::Vec2>& obstacles) const {
  const SimRobotState& me = state.robot(team, id);
  const Detection& d = frames_[Index(team, id)];
  sdk::RobotView v;
  // Before its first frame a robot knows where it is placed (it localises at once).
  v.pose = d.time_s >= 0 ? d.pose : ToTeamFrame(team, me.pose);
  v.velocity = ToTeamFrame(team, me.velocity);
  v.time_s = state.time_s;
  v.holds_ball = me.holds_ball;
  v.field = &world_.field;
  const sdk::Vec2 here = v.pose.position();
  v.sees_ball = d.time_s >= 0 && d.ball_seen;
  if (v.sees_ball) {
    v.ball = here + sdk::Rotate(d.ball_relative, v.pose.theta);
    v.ball_velocity = d.ball_velocity;
    // Between frames the ball moves on: carry the detection forward by its velocity.
    v.ball = v.ball + v.ball_velocity * std::max(0.0, state.time_s - d.time_s);
    if (me.holds_ball) v.ball = ToTeamFrame(team, state.ball.position.xy());
  }
  obstacles.clear();
  for (const auto* list : {&d.teammates, &d.opponents})
    for (const SeenRobot& o : *list)
      obstacles.push_back(here + sdk::Rotate(o.relative, v.pose.theta));
  v.obstacles = obstacles;
  return v;
}

}  // namespace pbs::sim
