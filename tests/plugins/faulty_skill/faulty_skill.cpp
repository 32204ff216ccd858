// A Move skill whose base-station half fails as its `mode` says (faulty.h: 1 / 2 throws, 3 an
// argument of NaN, 6 of infinity; 0 sends the robot to its target) once the world's time has
// reached `from_s`. Its manifest calls it "move", so a host that scans its folder before adding
// the built-ins uses it in place of theirs.
#include <limits>

#include "../faulty/faulty.h"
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
  int Id() const override { return sdk::kSkillMove; }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p,
                 sdk::SkillCommand& cmd) const override {
    const int mode = ctx.world->time_s >= p[kFrom] ? static_cast<int>(p[kMode]) : kFine;
    if (mode == kThrowsStd || mode == kThrowsOther) Throw(mode, "the skill forgot the way");
    cmd.args[0] = ctx.target.x;
    cmd.args[1] = ctx.target.y;
    if (mode == kReturnsNan) cmd.args[1] = std::numeric_limits<double>::quiet_NaN();
    if (mode == kReturnsInf) cmd.args[4] = std::numeric_limits<double>::infinity();
  }
  void Step(const sdk::RobotView&, const sdk::SkillCommand&, const sdk::Params&, sdk::SkillMemory&,
            sdk::Actuation&) const override {}
};

}  // namespace pbs::test_plugins

PBS_REGISTER_PLUGIN(pbs::test_plugins::FaultySkill, "faulty_skill")
