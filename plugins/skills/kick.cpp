// Kick (skill 3, seed 7.3 and 7.10.3): (T_x, T_y) is the next node of the play (a teammate, or
// the goal); P/K 0 passes with a strength for the distance, 1 shoots at full strength (the robot
// picks where in the goal). Before kicking the robot may move with the ball by (D_x, D_y), the
// heat map's move, at most `max_move_m` (the 3-metre rule, enforced on both sides). A6 = 1 lobs
// the ball (an arc over robots in the way; a PBS addition to Table 4, 0 by default). A shot
// aims at the open side of the goal: the post, centre or other post with the widest berth from
// the robots it sees. The tick hands it to the play's ball holder; it reports a pass to the
// next robot, or a shot, as its intent.
#include "motion.h"

namespace pbs::skills {

class Kick : public sdk::Skill {
 public:
  enum Param {
    kMaxMove,
    kAimTolerance,
    kPassStrengthPerM,
    kSpeed,
    kMaxKickSpeed,
    kLobAngle,
    kLobLanding
  };
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("max_move_m", 3.0, 0, 3, "m", "longest move with the ball (MSL: 3 m)"),
            sdk::Number("aim_tolerance_rad", 0.06, 0.005, 0.5, "rad",
                        "aim error accepted before kicking"),
            sdk::Number("pass_strength_per_m", 0.06, 0.01, 0.5, "1/m",
                        "pass strength per metre of pass"),
            sdk::Number("speed_m_s", 1.2, 0.1, 3, "m/s", "speed while moving with the ball"),
            sdk::Number("max_kick_speed_m_s", 9.0, 1, 20, "m/s",
                        "ball speed of a full-strength kick (the kicker's calibration)"),
            sdk::Number("lob_angle_rad", 0.87, 0.1, 1.4, "rad", "elevation of a lobbed kick"),
            sdk::Number("lob_landing", 0.8, 0.3, 1.0, "1",
                        "a lob's first bounce, as a fraction of the distance to the target")};
  }
  sdk::SkillDecl Declare() const override {
    constexpr std::uint32_t kColour = 0x28aaff;
    return {sdk::kSkillKick,
            "Kick",
            sdk::SkillRole::kBallHolder,
            {sdk::ArgX("T_x", "where the ball goes: the receiver, or the goal"),
             sdk::ArgY("T_y", "where the ball goes: the receiver, or the goal"),
             sdk::ArgFlag("P/K", "0 a pass, 1 a shot at full strength"),
             sdk::ArgNumber("D_x", -3, 3, "m", "move with the ball first, relative"),
             sdk::ArgNumber("D_y", -3, 3, "m", "move with the ball first, relative"),
             sdk::ArgFlag("A6", "lob the ball (a PBS addition)")},
            {sdk::When(sdk::Arrow(sdk::kMarkAtRobot, 0, kColour, 2.5), 2),
             sdk::When(sdk::Arrow(sdk::kMarkAtBall, 0, kColour, 2.5), 2, false)}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p, sdk::SkillCommand& cmd,
                 sdk::BallIntent& intent) const override {
    const sdk::TeamRobot& me = ctx.self();
    sdk::Vec2 target = ctx.field->their_goal();
    double shot = 1;
    intent.kind = sdk::BallIntent::Kind::kShot;
    if (ctx.play) {
      const int pos = ctx.play->PathPosition(ctx.robot_index);
      if (pos >= 0 && pos + 1 < static_cast<int>(ctx.play->path.size()) &&
          ctx.play->path[static_cast<std::size_t>(pos + 1)] != sdk::kGoalNode) {
        const int next = ctx.play->path[static_cast<std::size_t>(pos + 1)];
        target = ctx.teammate(next).pose.position();
        shot = 0;
        intent.kind = sdk::BallIntent::Kind::kPass;
        intent.receiver = next;
      }
    }
    intent.point = target;
    sdk::Vec2 d = ctx.has_target ? ctx.target - me.pose.position() : sdk::Vec2{};
    const double n = d.Norm();
    if (n > p[kMaxMove]) d = d * (p[kMaxMove] / n);
    cmd.args = {target.x, target.y, shot, d.x, d.y, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory& mem, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    const bool shot = cmd.args[2] != 0;
    const bool lob = cmd.args[5] != 0;
    if (mem.phase == 0) {  // remember where the move ends, within the 3-metre rule
      sdk::Vec2 d{cmd.args[3], cmd.args[4]};
      const double n = d.Norm();
      if (n > p[kMaxMove]) d = d * (p[kMaxMove] / n);
      mem.point = me.pose.position() + d;
      mem.started_s = me.time_s;
      mem.phase = 1;
    }
    if (!me.holds_ball) return;
    const sdk::Vec2 target =
        shot ? AimAtGoal(me, {cmd.args[0], cmd.args[1]}) : sdk::Vec2{cmd.args[0], cmd.args[1]};
    const double aim = Heading(me.pose.position(), target);
    out.angular_velocity_rad_s = TurnTo(me, aim);
    const bool arrived =
        sdk::Distance(me.pose.position(), mem.point) < 0.15 || me.time_s - mem.started_s > 3.0;
    if (!arrived) {
      out.velocity_m_s = DriveTo(me, mem.point, p[kSpeed]);
      return;
    }
    if (std::abs(sdk::WrapAngle(aim - me.pose.theta)) > p[kAimTolerance]) return;
    const double dist = sdk::Distance(me.pose.position(), target);
    if (shot) {
      out.kick_strength = 1.0;
    } else if (lob) {
      // Projectile range v^2 sin(2a) / g: first bounce at lob_landing of the way.
      const double v = std::sqrt(p[kLobLanding] * dist * 9.81 / std::sin(2 * p[kLobAngle]));
      out.kick_strength = std::clamp(v / p[kMaxKickSpeed], 0.1, 1.0);
    } else {
      out.kick_strength = std::clamp(p[kPassStrengthPerM] * dist + 0.1, 0.1, 0.9);
    }
    out.lob = lob;
    out.dribble = false;
  }

 private:
  /// The post-side or centre point of the goal at `goal` farthest from every robot seen near
  /// the line of the shot.
  static sdk::Vec2 AimAtGoal(const sdk::RobotView& me, sdk::Vec2 goal) {
    const sdk::Vec2 here = me.pose.position();
    const double half = me.field ? me.field->goal_width_m / 2 - 0.3 : 0.7;
    sdk::Vec2 best = goal;
    double best_clearance = -1;
    for (const double dy : {0.0, half, -half}) {
      const sdk::Vec2 t{goal.x, goal.y + dy};
      const sdk::Vec2 d = t - here;
      const double len = d.Norm();
      if (len < 1e-6) return goal;
      const sdk::Vec2 u = d * (1.0 / len);
      double clearance = 10;
      for (const sdk::Vec2& o : me.obstacles) {
        const double along = (o - here).Dot(u);
        if (along <= 0 || along > len) continue;
        clearance = std::min(clearance, std::abs(u.Cross(o - here)));
      }
      if (clearance > best_clearance + 0.05) {  // prefer the centre on a tie
        best_clearance = clearance;
        best = t;
      }
    }
    return best;
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Kick, "kick")
