// Distance (seed 7.9.2, eq 7.6-7.7, Figure 51): a robot stamp centred on the robot that favours
// short moves. Robot scope, influence, stamp of radius_m.
//
// d = |cell - robot|;  value = 1 - beta * d / r  for d <= r,  0 outside
//
// Parameters: radius_m (m, default 5), beta (1, default 1: the value falls from 1 at the robot to
// 0 at the edge; beta > 1 makes the rim negative).
#pragma once

#include "../radial_shapes.h"
#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class Distance : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 5.0, 0.1, 30.0, "m", "radius r of the stamp around the robot"),
      sdk::Number("beta", 1.0, 0.0, 10.0, "1", "slope factor beta of eq 7.7")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  static constexpr sdk::ParamKey kBeta = kParams.Key("beta");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    return LinearFall(std::hypot(dx, dy), p[kRadius], p[kBeta]);
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
