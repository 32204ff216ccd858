// 3-metre dribble radius (seed 7.9.2, Figure 58): the MSL rule that a robot may not move more
// than 3 m with the ball. Robot scope, *rule*, stamp at the point where the robot grabbed the
// ball (anchors.grab_point; the robot's own position when the tick gives none), background 0:
// every cell outside the circle is excluded. Only while the robot holds the ball; otherwise it
// places nothing and so does not apply.
//
// value = 1 for |cell - grab point| <= radius_m, 0 elsewhere
//
// Parameters: radius_m (m, default 3).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class DribbleRadius : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("radius_m", 3.0, 0.5, 10.0, "m", "how far the robot may move with the ball")};
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kRule; }
  double StampRadius(const sdk::Params& p) const override { return p[kRadius]; }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    return sdk::WithinRadius(std::hypot(dx, dy), p[kRadius]) ? 1.0f : 0.0f;
  }
  float Background(const sdk::Params&) const override { return 0.0f; }
  void Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                  std::vector<sdk::Placement>& out) const override;
};

}  // namespace pbs::maps
