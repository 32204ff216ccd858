// Defend (skill 6, seed 7.3): the goalkeeper's skill. It stands on an arc of radius
// `arc_radius_m` around our goal's centre, on the line from there to the ball (so it covers the
// goal from the ball); when the ball heads for the goal mouth it runs to where the ball will
// cross its line, flat out; a loose ball close to the goal and to the keeper is taken (it goes
// for it with the dribbler on) — but not one an opponent holds (P = 1, from the base station)
// or that another robot is nearer to. (B_x, B_y) is the fused ball, used when it does not see
// it. Holding the ball, the keeper turns to face straight out of the goal and keeps it: the base
// station then gives it Kick (a pass or a clearance along a clear lane); only a keeper left with
// the ball for `hold_s` kicks it away itself, facing out, never across its own goal mouth.
#include "motion.h"

namespace pbs::skills {

class Defend : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("arc_radius_m", 0.6, 0.3, 2, "m",
                  "distance of the keeper from the goal's centre"),
      sdk::Number("speed_m_s", 2.5, 0.1, 5, "m/s", "top speed"),
      sdk::Number("clear_radius_m", 2.5, 0, 6, "m",
                  "a loose ball this near the goal's centre and near the keeper is taken "
                  "(0: never)"),
      sdk::Number("hold_s", 1.0, 0, 10, "s",
                  "holding the ball this long under Defend, the keeper kicks it out")};
  static constexpr sdk::ParamKey kArcRadius = kParams.Key("arc_radius_m");
  static constexpr sdk::ParamKey kSpeed = kParams.Key("speed_m_s");
  static constexpr sdk::ParamKey kClearRadius = kParams.Key("clear_radius_m");
  static constexpr sdk::ParamKey kHold = kParams.Key("hold_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    sdk::SkillMark ring;
    ring.shape = sdk::SkillMark::Shape::kRing;
    ring.rgb = 0x8c5a28;
    ring.width_px = 3;
    ring.radius_m = 0.45;
    return {sdk::kSkillDefend,
            "Defend",
            sdk::SkillRole::kGoalkeeper,
            {sdk::ArgX("B_x", "the fused ball, used when the keeper does not see it"),
             sdk::ArgY("B_y", "the fused ball, used when the keeper does not see it"),
             sdk::ArgFlag("P", "1: an opponent holds the ball (the keeper does not go for it)")},
            {ring}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    const sdk::Vec2 b = ctx.world->ball.position;
    const double theirs = ctx.world->ball.owner == sdk::BallOwner::kOpponent ? 1 : 0;
    cmd.args = {b.x, b.y, theirs, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory& mem, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    const sdk::Field field = me.field ? *me.field : sdk::Field{};
    const sdk::Vec2 ball = me.sees_ball ? me.ball : sdk::Vec2{cmd.args[0], cmd.args[1]};
    const sdk::Vec2 goal = field.our_goal();
    const double half_mouth = field.goal_width_m / 2;
    // Never into the goal: the body (radius 0.26 m) stays in front of the line.
    const double min_x = goal.x + kRobotRadius_m + 0.05;
    sdk::Vec2 spot;
    sdk::Vec2 d = ball - goal;
    if (d.x < 0.1) d.x = 0.1;  // a ball beside or behind the line: face out of the goal
    spot = goal + d * (p[kArcRadius] / d.Norm());
    double gain = 1.8;
    const sdk::Vec2 v = me.ball_velocity;
    if (me.sees_ball && v.x < -0.5 && ball.x > min_x) {
      // Where the ball will cross the goal line, and the keeper's own line.
      const double t_goal = (goal.x - ball.x) / v.x;
      const double y_goal = ball.y + v.y * t_goal;
      if (std::abs(y_goal) < half_mouth + 0.3) {
        const double line_x = std::max(min_x, std::min(spot.x, ball.x));
        const double t = (line_x - ball.x) / v.x;
        spot = {line_x, ball.y + v.y * t};
        gain = 6.0;  // no gentle arrival: get there
      }
    }
    // A loose ball in front of the keeper, close to the goal, is cleared rather than watched:
    // left there, attackers poke it in (matches against the ball chaser lost most goals so).
    const sdk::Vec2 face =
        me.pose.position() + sdk::Vec2{std::cos(me.pose.theta), std::sin(me.pose.theta)};
    if (me.holds_ball) {
      if (mem.phase != 2) {
        mem.phase = 2;
        mem.started_s = me.time_s;
      }
      out.dribble = true;
      out.angular_velocity_rad_s = TurnTo(me, 0);
      if (me.time_s - mem.started_s >= p[kHold] && face.x > me.pose.x + 0.85) {
        out.kick_strength = 1;  // nobody told it what to do with the ball: out, straight
        out.dribble = false;
      }
      return;
    }
    mem.phase = 0;
    const double mine = Distance(ball, me.pose.position());
    bool nearest = true;
    for (const sdk::Vec2& o : me.obstacles) nearest = nearest && Distance(o, ball) > mine;
    if (me.sees_ball && cmd.args[2] == 0 && nearest && ball.x > min_x &&
        Distance(ball, goal) < p[kClearRadius] && mine < 1.2) {
      const sdk::Vec2 to_ball = ball - me.pose.position();
      const double n = to_ball.Norm();
      if (n > 1e-6) out.velocity_m_s = to_ball * (p[kSpeed] / n);
      out.angular_velocity_rad_s = TurnTo(me, Heading(me.pose.position(), ball));
      out.dribble = true;
      return;
    }
    spot.x = std::max(spot.x, min_x);
    spot.y = std::clamp(spot.y, -half_mouth, half_mouth);
    const sdk::Vec2 to = spot - me.pose.position();
    const double dist = to.Norm();
    if (dist > 0.01) out.velocity_m_s = to * (std::min(p[kSpeed], gain * dist) / dist);
    out.angular_velocity_rad_s = TurnTo(me, Heading(me.pose.position(), ball));
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Defend, "defend")
