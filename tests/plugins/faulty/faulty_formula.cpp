// A formula that fails as its `mode` says (faulty.h): throws, or returns a probability outside
// [0, 1]. Mode 0 scores every action 0.5.
#include <limits>

#include "faulty.h"
#include "pbs/sdk/formula.h"

namespace pbs::test_plugins {

class FaultyFormula final : public sdk::Formula {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Integer("mode", kThrowsStd, 0, 6, "1", "what goes wrong (faulty.h)")};
  static constexpr sdk::ParamKey kMode = kParams.Key("mode");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  double Probability(const sdk::ActionQuery&, const sdk::Params& p,
                     std::vector<sdk::Influence>*) const override {
    const int mode = static_cast<int>(p[kMode]);
    switch (mode) {
      case kFine:
        return 0.5;
      case kThrowsStd:
      case kThrowsOther:
        Throw(mode, "the formula divided by zero");
      case kReturnsNan:
        return std::numeric_limits<double>::quiet_NaN();
      case kReturnsFive:
        return 5;
      case kReturnsMinusOne:
        return -1;
      default:
        return std::numeric_limits<double>::infinity();
    }
  }
};

}  // namespace pbs::test_plugins

PBS_REGISTER_PLUGIN(pbs::test_plugins::FaultyFormula, "faulty_formula")
