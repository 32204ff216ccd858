// Defend (skill 6, seed 7.3): the goalkeeper's only skill. It stays on a line `line_offset_m` in
// front of our goal, between ball and goal; when the ball heads for the goal it moves to where
// the ball will cross that line. (B_x, B_y) is the fused ball, used when it does not see it.
#include "motion.h"

namespace pbs::skills {

class Defend : public sdk::Skill {
 public:
  enum Param { kLineOffset, kSpeed };
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("line_offset_m", 0.4, 0, 2, "m",
                        "distance of the keeper's line from the goal line"),
            sdk::Number("speed_m_s", 2.5, 0.1, 5, "m/s", "speed along the line")};
  }
  int Id() const override { return sdk::kSkillDefend; }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&,
                 sdk::SkillCommand& cmd) const override {
    const sdk::Vec2 b = ctx.world->ball.position;
    cmd.args = {b.x, b.y, 0, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    const sdk::Field field = me.field ? *me.field : sdk::Field{};
    const sdk::Vec2 ball = me.sees_ball ? me.ball : sdk::Vec2{cmd.args[0], cmd.args[1]};
    const double line_x = -field.half_length() + p[kLineOffset];
    const double half_mouth = field.goal_width_m / 2 + 0.1;
    double y = ball.y * 0.5;  // between ball and goal centre
    const sdk::Vec2 v = me.ball_velocity;
    if (me.sees_ball && v.x < -0.5 && ball.x > line_x) {
      const double t = (line_x - ball.x) / v.x;  // when the ball crosses the keeper's line
      y = ball.y + v.y * t;
    }
    y = std::clamp(y, -half_mouth, half_mouth);
    out.velocity_m_s = DriveTo(me, {line_x, y}, p[kSpeed], false);
    out.angular_velocity_rad_s = TurnTo(me, Heading(me.pose.position(), ball));
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Defend, "defend")
