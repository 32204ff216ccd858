// A condition that throws as its `mode` says (faulty.h; 1 std::runtime_error, 2 a non-standard
// exception). Mode 0 always holds.
#include "faulty.h"
#include "pbs/sdk/condition.h"

namespace pbs::test_plugins {

class FaultyCondition final : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Integer("mode", kThrowsStd, 0, 2, "1", "what goes wrong (faulty.h)")};
  static constexpr sdk::ParamKey kMode = kParams.Key("mode");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext&, const sdk::Params& p,
                sdk::NodeMemory& memory) const override {
    const int mode = static_cast<int>(p[kMode]);
    memory.value = 99;  // written before the throw: the tree must put the memory back
    if (mode != kFine) Throw(mode, "the condition lost its place");
    return true;
  }
};

}  // namespace pbs::test_plugins

PBS_REGISTER_PLUGIN(pbs::test_plugins::FaultyCondition, "faulty_condition")
