// Radius with ball (the seed team's extra robot-centred shape, seed-team-weights.md): a dome
// around the robot, 1 where it stands falling to 0 at radius_m. Robot scope, influence, stamp.
//
// d = |cell - robot|;  value = 1 - (d / radius_m)^2  for d <= radius_m,  0 outside
//
// Parameters: radius_m (m, default 3).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class RadiusWithBall : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.1, 20.0, "m", "radius of the dome around the robot")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    const double t = std::hypot(dx, dy) / p[kRadius];
    return sdk::WithinRadius(t, 1.0) ? static_cast<float>(1.0 - t * t) : 0.0f;
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
