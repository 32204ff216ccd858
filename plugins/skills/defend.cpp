// Defend (skill 6, seed 7.3): the goalkeeper's only skill. It stands on an arc of radius
// `arc_radius_m` around our goal's centre, on the line from there to the ball (so it covers the
// goal from the ball); when the ball heads for the goal mouth it runs to where the ball will
// cross its line, flat out; a loose ball close to the goal and to the keeper is cleared (it goes
// for it and kicks it away once it faces the field). (B_x, B_y) is the fused ball, used when it
// does not see it.
#include "motion.h"

namespace pbs::skills {

class Defend : public sdk::Skill {
 public:
  enum Param { kArcRadius, kSpeed, kClearRadius };
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("arc_radius_m", 0.6, 0.3, 2, "m",
                        "distance of the keeper from the goal's centre"),
            sdk::Number("speed_m_s", 2.5, 0.1, 5, "m/s", "top speed"),
            sdk::Number("clear_radius_m", 2.5, 0, 6, "m",
                        "a loose ball this near the goal's centre and near the keeper is cleared "
                        "(0: never)")};
  }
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
             sdk::ArgY("B_y", "the fused ball, used when the keeper does not see it")},
            {ring}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    const sdk::Vec2 b = ctx.world->ball.position;
    cmd.args = {b.x, b.y, 0, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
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
      out.dribble = true;
      if (face.x > me.pose.x + 0.2) out.kick_strength = 1;  // facing the field: kick it away
      out.angular_velocity_rad_s = TurnTo(me, 0);
      return;
    }
    if (me.sees_ball && ball.x > min_x && Distance(ball, goal) < p[kClearRadius] &&
        Distance(ball, me.pose.position()) < 1.2) {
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
