// A skill, FaultyMove (wire id 200, the any-robot role, Move's first two arguments), whose
// base-station half fails as its `mode` says (faulty.h) once the world's time has reached
// `from_s`: 1 / 2 throws, 3 an argument of NaN, 4 an argument of 5 where it declares a flag
// (0 or 1), 5 a pass to teammate -1, 6 an argument of infinity; 0 sends the robot to its target.
#include <limits>

#include "faulty.h"
#include "pbs/sdk/skill.h"

namespace pbs::test_plugins {

class FaultySkill final : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Integer("mode", kThrowsStd, 0, 6, "1", "what goes wrong (faulty.h)"),
      sdk::Number("from_s", 0, 0, 1e6, "s", "it works until this time")};
  static constexpr sdk::ParamKey kMode = kParams.Key("mode");
  static constexpr sdk::ParamKey kFrom = kParams.Key("from_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {200,
            "FaultyMove",
            sdk::SkillRole::kAnyRobot,
            {sdk::ArgX("X", "where to go"), sdk::ArgY("Y", "where to go"),
             sdk::ArgFlag("Ori", "always 0")},
            {}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p, sdk::SkillCommand& cmd,
                 sdk::BallIntent& intent) const override {
    const int mode = ctx.world->time_s >= p[kFrom] ? static_cast<int>(p[kMode]) : kFine;
    if (mode == kThrowsStd || mode == kThrowsOther) Throw(mode, "the skill forgot the way");
    const sdk::Vec2 to = ctx.has_target ? ctx.target : ctx.self().pose.position();
    cmd.args[0] = to.x;
    cmd.args[1] = to.y;
    if (mode == kReturnsNan) cmd.args[1] = std::numeric_limits<double>::quiet_NaN();
    if (mode == kReturnsFive) cmd.args[2] = 5;
    if (mode == kReturnsMinusOne) {
      intent.kind = sdk::BallIntent::Kind::kPass;
      intent.receiver = -1;
      intent.point = to;
    }
    if (mode == kReturnsInf) cmd.args[4] = std::numeric_limits<double>::infinity();
  }
  void Step(const sdk::RobotView&, const sdk::SkillCommand&, const sdk::Params&, sdk::SkillMemory&,
            sdk::Actuation& out) const override {
    out = sdk::Actuation{};
  }
};

}  // namespace pbs::test_plugins

PBS_REGISTER_PLUGIN(pbs::test_plugins::FaultySkill, "faulty_skill")
