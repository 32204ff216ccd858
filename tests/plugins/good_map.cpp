// A tiny base map for the plugin host's tests: warm inside `radius_m` of the robot.
#include <cmath>

#include "pbs/sdk/base_map.h"

namespace {

constexpr pbs::sdk::ParamTable kParams{
    pbs::sdk::Number("radius_m", 2.0, 0.0, 10.0, "m", "radius of the warm disc"),
    pbs::sdk::Integer("rings", 1, 1, 5, "1", "how many rings"),
    pbs::sdk::Boolean("invert", false, "cold instead of warm")};
constexpr pbs::sdk::ParamKey kRadius = kParams.Key("radius_m");
constexpr pbs::sdk::ParamKey kInvert = kParams.Key("invert");

class DiscMap : public pbs::sdk::BaseMap {
 public:
  std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  pbs::sdk::MapScope Scope() const override { return pbs::sdk::MapScope::kRobot; }
  pbs::sdk::MapKind Kind() const override { return pbs::sdk::MapKind::kInfluence; }
  double StampRadius(const pbs::sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const pbs::sdk::Params& p) const override {
    const float v = std::hypot(dx, dy) <= p[kRadius] ? 1.0f : 0.0f;
    return p[kInvert] != 0 ? -v : v;
  }
  void Placements(const pbs::sdk::MapContext& ctx, const pbs::sdk::Params&,
                  std::vector<pbs::sdk::Placement>& out) const override {
    out.push_back({ctx.self().pose.position()});
  }
};

}  // namespace

PBS_REGISTER_PLUGIN(DiscMap, "disc_map")
