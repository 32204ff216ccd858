// Kick (skill 3, seed 7.3 and 7.10.3): (T_x, T_y) is the next node of the play (a teammate, or
// the goal); P/K 0 passes with a strength for the distance, 1 shoots at full strength (the robot
// picks where in the goal). Before kicking the robot may move with the ball by (D_x, D_y), the
// heat map's move, at most `max_move_m` (the 3-metre rule).
#include "motion.h"

namespace pbs::skills {

class Kick : public sdk::Skill {
 public:
  enum Param { kMaxMove, kAimTolerance, kPassStrengthPerM, kSpeed };
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("max_move_m", 3.0, 0, 3, "m", "longest move with the ball (MSL: 3 m)"),
            sdk::Number("aim_tolerance_rad", 0.06, 0.005, 0.5, "rad",
                        "aim error accepted before kicking"),
            sdk::Number("pass_strength_per_m", 0.06, 0.01, 0.5, "1/m",
                        "pass strength per metre of pass"),
            sdk::Number("speed_m_s", 1.2, 0.1, 3, "m/s", "speed while moving with the ball")};
  }
  int Id() const override { return sdk::kSkillKick; }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p,
                 sdk::SkillCommand& cmd) const override {
    const sdk::TeamRobot& me = ctx.self();
    sdk::Vec2 target = ctx.field->their_goal();
    double shot = 1;
    if (ctx.play) {
      const int pos = ctx.play->PathPosition(ctx.robot_index);
      if (pos >= 0 && pos + 1 < static_cast<int>(ctx.play->path.size()) &&
          ctx.play->path[static_cast<std::size_t>(pos + 1)] != sdk::kGoalNode) {
        target =
            ctx.world
                ->team[static_cast<std::size_t>(ctx.play->path[static_cast<std::size_t>(pos + 1)])]
                .pose.position();
        shot = 0;
      }
    }
    sdk::Vec2 d = ctx.has_target ? ctx.target - me.pose.position() : sdk::Vec2{};
    const double n = d.Norm();
    if (n > p[kMaxMove]) d = d * (p[kMaxMove] / n);
    cmd.args = {target.x, target.y, shot, d.x, d.y, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory& mem, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    const sdk::Vec2 target{cmd.args[0], cmd.args[1]};
    if (mem.phase == 0) {  // remember where the move started
      mem.point = me.pose.position() + sdk::Vec2{cmd.args[3], cmd.args[4]};
      mem.started_s = me.time_s;
      mem.phase = 1;
    }
    if (!me.holds_ball) return;
    const double aim = Heading(me.pose.position(), target);
    out.angular_velocity_rad_s = TurnTo(me, aim);
    const bool arrived =
        sdk::Distance(me.pose.position(), mem.point) < 0.15 || me.time_s - mem.started_s > 3.0;
    if (!arrived) {
      out.velocity_m_s = DriveTo(me, mem.point, p[kSpeed]);
      return;
    }
    if (std::abs(sdk::WrapAngle(aim - me.pose.theta)) > p[kAimTolerance]) return;
    const bool shot = cmd.args[2] != 0;
    const double dist = sdk::Distance(me.pose.position(), target);
    out.kick_strength = shot ? 1.0 : std::clamp(p[kPassStrengthPerM] * dist + 0.1, 0.1, 0.9);
    out.dribble = false;
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Kick, "kick")
