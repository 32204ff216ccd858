// Stop (skill 0, seed 7.3): brakes every motor, dribbler off, no kick. No arguments.
#include "motion.h"

namespace pbs::skills {

class Stop : public sdk::Skill {
 public:
  int Id() const override { return sdk::kSkillStop; }
  void Arguments(const sdk::SkillContext&, const sdk::Params&,
                 sdk::SkillCommand& cmd) const override {
    cmd.args = {};
  }
  void Step(const sdk::RobotView&, const sdk::SkillCommand&, const sdk::Params&, sdk::SkillMemory&,
            sdk::Actuation& out) const override {
    out = sdk::Actuation{};
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Stop, "stop")
