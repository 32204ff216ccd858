// Opponents cone (seed 7.9.2, eq 7.10 as SPEC.md takes it, Figure 57): in defence, the place to
// be is between an opponent and the ball. Team scope, influence, one stamp per opponent, turned
// towards the ball; `directions` pre-rotated stamps (one per degree by default) are made once
// per parameter change and each opponent uses the one nearest its direction to the ball.
//
// d = |cell - opponent|, eps = angle between opponent -> ball and opponent -> cell;
// value = cos(eps) * (r - d) / r  for 0 < d <= r,  0 outside and on the opponent itself
// (warm on the ball side, cold behind the opponent). With the ball unknown it places nothing;
// with the ball on the opponent (it holds it) the stamp points at our goal.
//
// Parameters: radius_m (m, default 3, the seed team's 6 m wide stamp), directions (1, 360).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class OpponentsCone : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.1, 10.0, "m", "radius r of each opponent's cone"),
      sdk::Integer("directions", 360, 4, 3600, "1", "pre-rotated stamps (360: one per degree)")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  static constexpr sdk::ParamKey kDirections = kParams.Key("directions");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  int StampVariants(const sdk::Params& p) const override {
    return static_cast<int>(p[kDirections]);
  }
  float StampValue(double dx, double dy, int variant, const sdk::Params& p) const override;
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
  /// eq 7.10 at offset (dx, dy) from an opponent whose direction to the ball is `ball_rad`.
  static float Value(double dx, double dy, double ball_rad, double radius_m);
};

}  // namespace pbs::maps
