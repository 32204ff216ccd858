// Circle field (the seed team's extra robot-centred shape, seed-team-weights.md): +1 within
// radius_m of the robot and -1 everywhere else, a hard preference for nearby targets. Robot
// scope, influence, stamp with background -1 (so the whole field outside the disc is -1).
//
// value = +1 for |cell - robot| <= radius_m, -1 elsewhere
//
// Parameters: radius_m (m, default 3).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class CircleField : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.1, 20.0, "m", "radius of the +1 disc around the robot")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    return sdk::WithinRadius(std::hypot(dx, dy), p[kRadius]) ? 1.0f : -1.0f;
  }
  float Background(const sdk::Params&) const override { return -1.0f; }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
