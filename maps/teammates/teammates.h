// Teammates (seed 7.9.2, eq 7.9, Figure 56): keeps teammates apart, so two robots in the same
// player state do not head for the same spot. Same shape as the opponents circle, one stamp per
// teammate *other than the robot itself*: a robot-scope map (the robot's own stamp would make
// its own position the coldest spot and push it off every target it already holds).
//
// d = |cell - teammate|;  value = (beta * d / r)^2 - 1  for d <= r,  0 outside
//
// Parameters: radius_m (m, default 3), beta (1, default 1), the seed team's (d/3 m)^2 - 1.
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class Teammates : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.1, 10.0, "m", "radius r of each teammate's circle"),
      sdk::Number("beta", 1.0, 0.0, 10.0, "1", "factor beta of eq 7.9")};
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
