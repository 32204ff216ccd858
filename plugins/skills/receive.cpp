// Receive (skill 4, seed 7.3): meet the ball coming towards the robot and grab it. (B_x, B_y) is
// the fused ball, used only when the robot does not see it. The robot steps onto the ball's line
// of travel and faces it. The tick hands it to the play's next robot (the pass's receiver).
#include "motion.h"

namespace pbs::skills {

class Receive : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("speed_m_s", 2.0, 0.1, 5, "m/s", "speed to step onto the ball's line")};
  static constexpr sdk::ParamKey kSpeed = kParams.Key("speed_m_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {sdk::kSkillReceive,
            "Receive",
            sdk::SkillRole::kReceiver,
            {sdk::ArgX("B_x", "the fused ball, used when the robot does not see it"),
             sdk::ArgY("B_y", "the fused ball, used when the robot does not see it")},
            {sdk::Arrow(sdk::kMarkAtRobot, 0, 0x8ed2ff, 1.5)}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    const sdk::Vec2 b = ctx.world->ball.position;
    cmd.args = {b.x, b.y, 0, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    if (me.holds_ball) return;
    const sdk::Vec2 ball = me.sees_ball ? me.ball : sdk::Vec2{cmd.args[0], cmd.args[1]};
    const sdk::Vec2 here = me.pose.position();
    sdk::Vec2 meet = here;
    const double speed = me.ball_velocity.Norm();
    if (me.sees_ball && speed > 0.3) {
      // The closest point of the ball's path to the robot, if the ball is coming this way.
      const sdk::Vec2 dir = me.ball_velocity * (1.0 / speed);
      const double along = (here - ball).Dot(dir);
      if (along > 0) meet = ball + dir * along;
    } else {
      meet = ball;  // a slow ball: go and get it
    }
    out.velocity_m_s = DriveTo(me, meet, p[kSpeed], false);
    out.angular_velocity_rad_s = TurnTo(me, Heading(here, ball));
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Receive, "receive")
