// A robot base map (a warm 1 m disc on the robot) that fails as its `mode` says: 1 / 2
// Placements() throws (std::runtime_error / non-standard), 3 places a stamp at NaN, 4 its
// StampValue() returns NaN (the precompute fails), 5 StampValue() throws. Mode 0 works.
#include <cmath>
#include <limits>

#include "faulty.h"
#include "pbs/sdk/base_map.h"

namespace pbs::test_plugins {

class FaultyMap final : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Integer("mode", kThrowsStd, 0, 5, "1", "what goes wrong (see the file)")};
  static constexpr sdk::ParamKey kMode = kParams.Key("mode");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params&) const override { return 1.0; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    const int mode = static_cast<int>(p[kMode]);
    if (mode == 4) return std::numeric_limits<float>::quiet_NaN();
    if (mode == 5) throw std::runtime_error("the stamp has no value here");
    return std::hypot(dx, dy) <= 1.0 ? 1.0f : 0.0f;
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override {
    const int mode = static_cast<int>(p[kMode]);
    if (mode == kThrowsStd || mode == kThrowsOther) Throw(mode, "the map lost the robot");
    if (mode == kReturnsNan) {
      out.push_back({{std::numeric_limits<double>::quiet_NaN(), 0}});
      return;
    }
    out.push_back({ctx.self().pose.position()});
  }
};

}  // namespace pbs::test_plugins

PBS_REGISTER_PLUGIN(pbs::test_plugins::FaultyMap, "faulty_map")
