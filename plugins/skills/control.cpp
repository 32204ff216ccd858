// Control (skill 7, seed 7.3): a person drives the robot (gamepad or keyboard, through the GUI;
// never in a match). D_x, D_y: the displacement wanted in the field frame (m); Ori: the heading
// (rad); P/K: 0 no kick, 1 a weak kick, 2 a strong one. The strategy never hands it out, so the
// base-station half only holds the robot still.
#include "motion.h"

namespace pbs::skills {

class Control : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("max_speed_m_s", 2.0, 0.1, 5, "m/s", "speed for a full displacement"),
      sdk::Number("weak_kick", 0.35, 0.05, 1, "1", "strength of the weak kick (strong is 1)")};
  static constexpr sdk::ParamKey kSpeed = kParams.Key("max_speed_m_s");
  static constexpr sdk::ParamKey kWeakKick = kParams.Key("weak_kick");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {sdk::kSkillControl,
            "Control",
            sdk::SkillRole::kManual,
            {sdk::ArgNumber("D_x", -sdk::kArgPointLimit_m, sdk::kArgPointLimit_m, "m",
                            "displacement wanted, field frame"),
             sdk::ArgNumber("D_y", -sdk::kArgPointLimit_m, sdk::kArgPointLimit_m, "m",
                            "displacement wanted, field frame"),
             sdk::ArgNumber("Ori", -2 * kPi, 2 * kPi, "rad", "heading wanted"),
             sdk::ArgInteger("P/K", 0, 2, "0 no kick, 1 a weak kick, 2 a strong one")},
            {}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    cmd.args = {0, 0, ctx.self().pose.theta, 0, 0, 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    out.dribble = true;
    sdk::Vec2 d{cmd.args[0], cmd.args[1]};
    const double n = d.Norm();
    out.velocity_m_s = n > 1e-6 ? d * (std::min(n * 2.0, p[kSpeed]) / n) : sdk::Vec2{};
    out.angular_velocity_rad_s = TurnTo(me, cmd.args[2]);
    if (cmd.args[3] >= 1) {
      out.kick_strength = cmd.args[3] >= 2 ? 1.0 : p[kWeakKick];
      out.dribble = false;
    }
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Control, "control")
