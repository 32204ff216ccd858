// Move (skill 1, seed 7.3): go to (X, Y) avoiding obstacles. Ori 0: face the ball (the
// front camera keeps it in sight, 7.10.3); Ori 1: face (O_x, O_y). A6 = 1 moves slowly.
// Base station: (X, Y) is the robot's heat-map target; (O_x, O_y) the fused ball. The tick
// hands it to any free field robot, and to every robot no other skill took.
#include "motion.h"

namespace pbs::skills {

class Move : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("max_speed_m_s", 2.5, 0.1, 5, "m/s", "cruise speed"),
      sdk::Number("slow_speed_m_s", 0.8, 0.1, 5, "m/s", "speed with the slow flag")};
  static constexpr sdk::ParamKey kMaxSpeed = kParams.Key("max_speed_m_s");
  static constexpr sdk::ParamKey kSlowSpeed = kParams.Key("slow_speed_m_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {sdk::kSkillMove,
            "Move",
            sdk::SkillRole::kAnyRobot,
            {sdk::ArgX("X", "where to go"), sdk::ArgY("Y", "where to go"),
             sdk::ArgFlag("Ori", "0 face the ball, 1 face (O_x, O_y)"),
             sdk::ArgX("O_x", "the point faced with Ori = 1 (the fused ball)"),
             sdk::ArgY("O_y", "the point faced with Ori = 1 (the fused ball)"),
             sdk::ArgFlag("A6", "move slowly (a PBS addition)")},
            {sdk::Arrow(sdk::kMarkAtRobot, 0, 0xf0d21e)}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    const sdk::Vec2 t = ctx.has_target ? ctx.target : ctx.self().pose.position();
    const sdk::Vec2 b = ctx.world->ball.position;
    cmd.args = {t.x, t.y, 0, b.x, b.y, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    const sdk::Vec2 target{cmd.args[0], cmd.args[1]};
    const sdk::Vec2 face =
        (cmd.args[2] == 0 && me.sees_ball) ? me.ball : sdk::Vec2{cmd.args[3], cmd.args[4]};
    out = sdk::Actuation{};
    out.velocity_m_s = DriveTo(me, target, cmd.args[5] != 0 ? p[kSlowSpeed] : p[kMaxSpeed]);
    out.angular_velocity_rad_s = TurnTo(me, Heading(me.pose.position(), face));
    // A holder told to Move (the game tree's Ball/!Shoot/!Pass leaf) carries the ball to its
    // target: with the dribbler off the ball would drop off at the first step.
    out.dribble = me.holds_ball;
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Move, "move")
