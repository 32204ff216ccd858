// The tutorial skill: Wave (wire id 8, the SDK's example). The robot goes to (X, Y) turning on
// the spot at R rad/s all the way (an omnidirectional robot can), a decoy that sweeps its camera
// around. One C++ file, one manifest, one CMake call; PBS is not rebuilt.
//
// The declaration says everything PBS needs: the id on the wire, the name the trees use
// ("Wave"), how the tick hands it out (any free field robot, in team order, per listing in a
// game-tree leaf), what the three arguments mean and how the GUI draws a robot running it.
#include <algorithm>
#include <cmath>

#include <pbs/sdk/skill.h>

namespace {

class Wave : public pbs::sdk::Skill {
 public:
  // Declared in code (checked when this compiles): the manifest and the strategy config may
  // only override these. Each value is read by the key of its name.
  static constexpr pbs::sdk::ParamTable kParams{
      pbs::sdk::Number("turn_rate_rad_s", 3.0, -6, 6, "rad/s", "R: how fast it turns"),
      pbs::sdk::Number("speed_m_s", 1.5, 0.1, 4, "m/s", "top speed on the way")};
  static constexpr pbs::sdk::ParamKey kTurnRate = kParams.Key("turn_rate_rad_s");
  static constexpr pbs::sdk::ParamKey kSpeed = kParams.Key("speed_m_s");
  std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }

  pbs::sdk::SkillDecl Declare() const override {
    pbs::sdk::SkillMark ring;
    ring.shape = pbs::sdk::SkillMark::Shape::kRing;
    ring.rgb = kColour;
    ring.width_px = 2;
    ring.radius_m = 0.4;
    return {8,
            "Wave",
            pbs::sdk::SkillRole::kAnyRobot,
            {pbs::sdk::ArgX("X", "where to go (the heat map's target)"),
             pbs::sdk::ArgY("Y", "where to go (the heat map's target)"),
             pbs::sdk::ArgNumber("R", -6, 6, "rad/s", "turn rate on the way")},
            {pbs::sdk::Arrow(pbs::sdk::kMarkAtRobot, 0, kColour), ring}};
  }

  // Base station: where to go, and the turn rate of the parameters.
  void Arguments(const pbs::sdk::SkillContext& ctx, const pbs::sdk::Params& p,
                 pbs::sdk::SkillCommand& cmd, pbs::sdk::BallIntent&) const override {
    const pbs::sdk::Vec2 to = ctx.has_target ? ctx.target : ctx.self().pose.position();
    cmd.args = {to.x, to.y, p[kTurnRate], 0, 0, 0, 0};
  }

  // Robot: drive to the point, slowing on arrival, and turn at R.
  void Step(const pbs::sdk::RobotView& me, const pbs::sdk::SkillCommand& cmd,
            const pbs::sdk::Params& p, pbs::sdk::SkillMemory&,
            pbs::sdk::Actuation& out) const override {
    out = pbs::sdk::Actuation{};
    const pbs::sdk::Vec2 to = pbs::sdk::Vec2{cmd.args[0], cmd.args[1]} - me.pose.position();
    const double dist = to.Norm();
    if (dist > 0.02) out.velocity_m_s = to * (std::min(p[kSpeed], 1.5 * dist) / dist);
    out.angular_velocity_rad_s = cmd.args[2];
  }

 private:
  static constexpr std::uint32_t kColour = 0x00c8a0;  // teal
};

}  // namespace

PBS_REGISTER_PLUGIN(Wave, "wave")
