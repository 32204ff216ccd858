// The tutorial base map: a warm ring around the robot, so it keeps about `radius_m` from where
// it stands. One C++ file, one manifest, one CMake call; PBS is not rebuilt.
//
// value(d) = exp(-(d - radius_m)^2 / (2 * width_m^2)), d the distance to the robot; 0 beyond
// radius_m + 3 width_m (the stamp's edge).
#include <cmath>

#include <pbs/sdk/base_map.h>

namespace {

// Declared in code: the manifest and the strategy config may only override these. The table is
// checked when this file compiles (unique names, defaults inside their ranges), and each value
// is read through the key of its name, so a typo does not compile.
constexpr pbs::sdk::ParamTable kParams{
    pbs::sdk::Number("radius_m", 2.0, 0.5, 8.0, "m", "distance of the warmest ring"),
    pbs::sdk::Number("width_m", 0.5, 0.1, 3.0, "m", "how wide the ring is")};
constexpr pbs::sdk::ParamKey kRadius = kParams.Key("radius_m");
constexpr pbs::sdk::ParamKey kWidth = kParams.Key("width_m");

class RingMap : public pbs::sdk::BaseMap {
 public:
  std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  // Computed per robot, summed with the player state's weight.
  pbs::sdk::MapScope Scope() const override { return pbs::sdk::MapScope::kRobot; }
  pbs::sdk::MapKind Kind() const override { return pbs::sdk::MapKind::kInfluence; }
  // A stamp: the engine precomputes StampValue() once per parameter change and only places it.
  double StampRadius(const pbs::sdk::Params& p) const override {
    return p[kRadius] + 3 * p[kWidth];
  }
  float StampValue(double dx, double dy, int, const pbs::sdk::Params& p) const override {
    const double d = std::hypot(dx, dy) - p[kRadius];
    return static_cast<float>(std::exp(-d * d / (2 * p[kWidth] * p[kWidth])));
  }
  // Each tick: one stamp, centred on the robot.
  void Placements(const pbs::sdk::MapContext& ctx, const pbs::sdk::Params&,
                  std::vector<pbs::sdk::Placement>& out) const override {
    out.push_back({ctx.self().pose.position()});
  }
};

}  // namespace

PBS_REGISTER_PLUGIN(RingMap, "ring_map")
