// Ideal pass distance (seed 7.9.2, Figure 53): the pass probability curve of eq 7.2 with
// p = sigma * sqrt(2 pi), so its peak is 1 on a ring at the best pass distance around the robot
// this one plays with (anchors.pass_partner: the next robot in the play for the holder, the
// passer for a receiver). Robot scope, influence, stamp; places nothing without a partner.
//
// d = |cell - partner|;  value = exp(-(d - best_distance_m)^2 / (2 sigma_m^2))  for
// d <= best_distance_m + 4 sigma_m (where the curve is below 3.4e-4), 0 outside
//
// Parameters: best_distance_m (m, default 5), sigma_m (m, default 0.8), the seed team's ring.
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class IdealPass : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("best_distance_m", 5.0, 0.5, 15.0, "m", "radius of the warmest ring (BDTA)"),
      sdk::Number("sigma_m", 0.8, 0.05, 5.0, "m", "width sigma of the ring")};
  static constexpr sdk::ParamKey kBest = kParams.Key("best_distance_m");
  static constexpr sdk::ParamKey kSigma = kParams.Key("sigma_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kBest] + 4 * p[kSigma]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override;
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
