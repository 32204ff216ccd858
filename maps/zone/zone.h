// Zone (seed 7.9.1): attraction to the centre of the formation zone the assignment gave this
// robot, with the distance map's shape (eq 7.7). Robot scope, influence, stamp of radius_m at
// anchors.zone; places nothing while the robot has no zone.
//
// d = |cell - zone centre|;  value = 1 - beta * d / r  for d <= r,  0 outside
//
// Parameters: radius_m (m, default 6), beta (1, default 1).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class Zone : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 6.0, 0.1, 30.0, "m", "radius r of the stamp around the zone centre"),
      sdk::Number("beta", 1.0, 0.0, 10.0, "1", "slope factor beta of eq 7.7")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  static constexpr sdk::ParamKey kBeta = kParams.Key("beta");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override;
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
