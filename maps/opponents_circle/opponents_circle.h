// Opponents circle (seed 7.9.2, eq 7.9 as SPEC.md takes it, Figure 55): keeps robots away from
// opponents. Team scope (one map for the whole team, since it does not depend on the robot),
// influence, one stamp per opponent; stamps add where opponents are close together.
//
// d = |cell - opponent|;  value = (beta * d / r)^2 - 1  for d <= r,  0 outside
// (-1 on the opponent, 0 at the rim when beta = 1)
//
// Parameters: radius_m (m, default 3), beta (1, default 1).
#pragma once

#include "../radial_shapes.h"
#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class OpponentsCircle : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.1, 10.0, "m", "radius r of each opponent's circle"),
      sdk::Number("beta", 1.0, 0.0, 10.0, "1", "factor beta of eq 7.9")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  static constexpr sdk::ParamKey kBeta = kParams.Key("beta");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    return SquaredRise(std::hypot(dx, dy), p[kRadius], p[kBeta]);
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
