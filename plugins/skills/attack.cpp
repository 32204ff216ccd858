// Attack (skill 2, seed 7.3): grab the ball as fast as possible with the dribbler. (B_x, B_y) is
// the fused ball, used only when the robot does not see it; P = 1 approaches slowly so a set
// piece's ball is not pushed away (7.11). The tick hands it to the free field robot nearest the
// ball; the first touch of our restart is the slow one.
#include "motion.h"

namespace pbs::skills {

class Attack : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("max_speed_m_s", 2.5, 0.1, 5, "m/s", "approach speed"),
      sdk::Number("slow_speed_m_s", 0.5, 0.05, 5, "m/s", "approach speed with P = 1")};
  static constexpr sdk::ParamKey kMaxSpeed = kParams.Key("max_speed_m_s");
  static constexpr sdk::ParamKey kSlowSpeed = kParams.Key("slow_speed_m_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {sdk::kSkillAttack,
            "Attack",
            sdk::SkillRole::kNearestBall,
            {sdk::ArgX("B_x", "the fused ball, used when the robot does not see it"),
             sdk::ArgY("B_y", "the fused ball, used when the robot does not see it"),
             sdk::ArgFlag("P", "approach slowly (the first touch of a restart, a penalty)")},
            {sdk::Arrow(sdk::kMarkAtRobot, 0, 0xff8c00)}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    const sdk::Vec2 b = ctx.world->ball.position;
    cmd.args = {b.x, b.y, ctx.restart_first_touch ? 1.0 : 0.0, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    if (me.holds_ball) return;  // got it: hold still until the next command
    const sdk::Vec2 ball = me.sees_ball ? me.ball : sdk::Vec2{cmd.args[0], cmd.args[1]};
    const double speed = cmd.args[2] != 0 ? p[kSlowSpeed] : p[kMaxSpeed];
    // Drive onto the ball facing it; the dribbler catches it at the front.
    const double heading = Heading(me.pose.position(), ball);
    const sdk::Vec2 front{std::cos(heading) * 0.2, std::sin(heading) * 0.2};
    out.velocity_m_s =
        DriveTo(me, ball - front, speed, sdk::Distance(me.pose.position(), ball) > 1.0);
    out.angular_velocity_rad_s = TurnTo(me, heading);
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Attack, "attack")
