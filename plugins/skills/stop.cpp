// Stop (skill 0, seed 7.3): brakes every motor, dribbler off, no kick. No arguments. The tick
// gives it to every robot while the game is stopped.
#include "motion.h"

namespace pbs::skills {

class Stop : public sdk::Skill {
 public:
  sdk::SkillDecl Declare() const override {
    sdk::SkillMark cross;
    cross.shape = sdk::SkillMark::Shape::kCross;
    cross.rgb = 0x963cc8;
    cross.width_px = 3;
    return {sdk::kSkillStop, "Stop", sdk::SkillRole::kHalt, {}, {cross}};
  }
  void Arguments(const sdk::SkillContext&, const sdk::Params&, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    cmd.args = {};
  }
  void Step(const sdk::RobotView&, const sdk::SkillCommand&, const sdk::Params&, sdk::SkillMemory&,
            sdk::Actuation& out) const override {
    out = sdk::Actuation{};
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Stop, "stop")
