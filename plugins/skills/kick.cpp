// Kick (skill 3, seed 7.3 and 7.10.3): (T_x, T_y) is the next node of the play (a teammate, or
// the goal); P/K 0 passes with a strength for the distance, 1 shoots at full strength (the robot
// picks where in the goal). Before kicking the robot may move with the ball by (D_x, D_y), the
// heat map's move, at most `max_move_m` (the 3-metre rule, enforced on both sides) and for at
// most `max_move_s`; a holder that is pressed (an opponent within `press_radius_m`) or in our
// own third kicks at once: a dribble there is a tackle waiting to happen. A6 = 1 lobs the ball
// (an arc over robots in the way; a PBS addition to Table 4, 0 by default). A7 = 1 is a
// clearance (a PBS addition): full strength straight at (T_x, T_y), no aiming in a goal. The
// base station clears instead of passing or shooting when the holder is our goalkeeper or in
// our own third and is pressed or the play's next action is less likely than `clear_below`: it
// kicks along the lane out of our half that keeps farthest from every opponent with the least
// turning, lobbed when even that lane passes within `clear_lane_m` of one, once it faces within
// `clear_aim_tolerance_rad` of it. A shot aims at the open side of the goal: the post,
// centre or other post with the widest berth from the robots it sees.
#include "motion.h"

namespace pbs::skills {

class Kick : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("max_move_m", 3.0, 0, 3, "m", "longest move with the ball (MSL: 3 m)"),
      sdk::Number("aim_tolerance_rad", 0.06, 0.005, 0.5, "rad",
                  "aim error accepted before kicking"),
      sdk::Number("pass_strength_per_m", 0.06, 0.01, 0.5, "1/m", "pass strength per metre of pass"),
      sdk::Number("speed_m_s", 1.2, 0.1, 3, "m/s", "speed while moving with the ball"),
      sdk::Number("max_kick_speed_m_s", 9.0, 1, 20, "m/s",
                  "ball speed of a full-strength kick (the kicker's calibration)"),
      sdk::Number("lob_angle_rad", 0.87, 0.1, 1.4, "rad", "elevation of a lobbed kick"),
      sdk::Number("lob_landing", 0.8, 0.3, 1.0, "1",
                  "a lob's first bounce, as a fraction of the distance to the target"),
      sdk::Number("max_move_s", 1.5, 0, 5, "s", "longest move with the ball before kicking"),
      sdk::Number("press_radius_m", 1.2, 0, 5, "m",
                  "an opponent this near the holder: kick at once, no move"),
      sdk::Number("clear_below", 0.3, 0, 1, "1",
                  "keeper or own third: clear when the play's next action is less likely"),
      sdk::Number("clear_lane_m", 1.0, 0, 5, "m",
                  "a clearance lane this free of opponents is kicked flat, else lobbed"),
      sdk::Number("clear_aim_tolerance_rad", 0.35, 0.005, 1, "rad",
                  "aim error accepted before a clearance (it need not be precise)")};
  static constexpr sdk::ParamKey kMaxMove = kParams.Key("max_move_m");
  static constexpr sdk::ParamKey kAimTolerance = kParams.Key("aim_tolerance_rad");
  static constexpr sdk::ParamKey kPassStrengthPerM = kParams.Key("pass_strength_per_m");
  static constexpr sdk::ParamKey kSpeed = kParams.Key("speed_m_s");
  static constexpr sdk::ParamKey kMaxKickSpeed = kParams.Key("max_kick_speed_m_s");
  static constexpr sdk::ParamKey kLobAngle = kParams.Key("lob_angle_rad");
  static constexpr sdk::ParamKey kLobLanding = kParams.Key("lob_landing");
  static constexpr sdk::ParamKey kMaxMoveTime = kParams.Key("max_move_s");
  static constexpr sdk::ParamKey kPressRadius = kParams.Key("press_radius_m");
  static constexpr sdk::ParamKey kClearBelow = kParams.Key("clear_below");
  static constexpr sdk::ParamKey kClearLane = kParams.Key("clear_lane_m");
  static constexpr sdk::ParamKey kClearAim = kParams.Key("clear_aim_tolerance_rad");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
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
             sdk::ArgFlag("A6", "lob the ball (a PBS addition)"),
             sdk::ArgFlag("A7", "a clearance: full strength at (T_x, T_y) (a PBS addition)")},
            {sdk::When(sdk::Arrow(sdk::kMarkAtRobot, 0, kColour, 2.5), 2),
             sdk::When(sdk::Arrow(sdk::kMarkAtBall, 0, kColour, 2.5), 2, false)}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p, sdk::SkillCommand& cmd,
                 sdk::BallIntent& intent) const override {
    const sdk::TeamRobot& me = ctx.self();
    const sdk::Vec2 here = me.pose.position();
    sdk::Vec2 target = ctx.field->their_goal();
    double shot = 1;
    intent.kind = sdk::BallIntent::Kind::kShot;
    double next_probability = 1;
    if (ctx.play) {
      const int pos = ctx.play->PathPosition(ctx.robot_index);
      if (pos >= 0 && pos + 1 < static_cast<int>(ctx.play->path.size())) {
        const int next = ctx.play->path[static_cast<std::size_t>(pos + 1)];
        if (next != sdk::kGoalNode) {
          target = ctx.teammate(next).pose.position();
          shot = 0;
          intent.kind = sdk::BallIntent::Kind::kPass;
          intent.receiver = next;
        }
        if (ctx.play->edge_probability.size() ==
            static_cast<std::size_t>((ctx.play->team_size + 1) * (ctx.play->team_size + 1)))
          next_probability = ctx.play->Edge(ctx.robot_index, next);
      }
    }
    const bool own_third = here.x < -ctx.field->half_length() / 3;
    double nearest = 1e9;
    for (const auto& o : ctx.world->opponents)
      nearest = std::min(nearest, sdk::Distance(o.position, here));
    const bool pressed = nearest < p[kPressRadius];
    if ((me.goalkeeper || own_third) && (pressed || next_probability < p[kClearBelow])) {
      double clearance = 0;
      target = ClearanceTarget(*ctx.world, *ctx.field, me.pose, &clearance);
      cmd.args = {target.x, target.y, 1, 0, 0, clearance < p[kClearLane] ? 1.0 : 0.0, 1};
      intent = sdk::BallIntent{};
      intent.kind = sdk::BallIntent::Kind::kPoint;
      intent.point = target;
      return;
    }
    intent.point = target;
    sdk::Vec2 d = ctx.has_target && !pressed && !own_third ? ctx.target - here : sdk::Vec2{};
    const double n = d.Norm();
    if (n > p[kMaxMove]) d = d * (p[kMaxMove] / n);
    cmd.args = {target.x, target.y, shot, d.x, d.y, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory& mem, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    const bool clear = cmd.args[6] != 0;
    const bool shot = cmd.args[2] != 0 && !clear;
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
    const bool arrived = sdk::Distance(me.pose.position(), mem.point) < 0.15 ||
                         me.time_s - mem.started_s > p[kMaxMoveTime];
    if (!arrived) {
      out.velocity_m_s = DriveTo(me, mem.point, p[kSpeed]);
      return;
    }
    if (std::abs(sdk::WrapAngle(aim - me.pose.theta)) > (clear ? p[kClearAim] : p[kAimTolerance]))
      return;
    const double dist = sdk::Distance(me.pose.position(), target);
    if (shot || clear) {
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
  /// The point out of our half (x = 0.5 or 4 m, across the field's width) whose lane from the
  /// holder at `pose` keeps farthest from every opponent (up to 2 m), with the least turning;
  /// `clearance` gets that lane's distance from the nearest opponent (capped at 5 m).
  static sdk::Vec2 ClearanceTarget(const sdk::World& w, const sdk::Field& f, sdk::Pose pose,
                                   double* clearance) {
    const sdk::Vec2 from = pose.position();
    sdk::Vec2 best{4, 0};
    double best_score = -1e9;
    *clearance = 0;
    const double hw = f.half_width() - 0.8;
    for (const double tx : {0.5, 4.0})
      for (double ty = -hw; ty <= hw + 1e-9; ty += 0.5) {
        const sdk::Vec2 t{tx, ty};
        const sdk::Vec2 d = t - from;
        const double len = d.Norm();
        if (len < 1e-6) continue;
        const sdk::Vec2 u = d * (1.0 / len);
        double lane = 5;
        for (const auto& o : w.opponents) {
          const double along = (o.position - from).Dot(u);
          if (along <= 0 || along > len) continue;
          lane = std::min(lane, std::abs(u.Cross(o.position - from)));
        }
        // Wide lanes first, then little turning (a holder turning is a holder tackled); between
        // equal lanes the wing (away from the middle) is safer.
        const double turn = std::abs(sdk::WrapAngle(std::atan2(d.y, d.x) - pose.theta));
        const double score = std::min(lane, 2.0) - 0.5 * turn + 0.05 * std::abs(ty);
        if (score > best_score) {
          best_score = score;
          best = t;
          *clearance = lane;
        }
      }
    return best;
  }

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
