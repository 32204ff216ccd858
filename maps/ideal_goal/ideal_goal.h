// Ideal goal distance (seed 7.9.2, eq 7.8, Figure 54): the ideal pass ring centred on the
// opponent goal's centre G, times the cosine of the angle alpha between the goal's axis (from G
// into the field, -x) and G -> cell, so shots from straight in front are preferred. Team scope,
// static whole-field influence (negative behind the goal line, which outside_field excludes).
//
// d = |cell - G|;  cos(alpha) = (G.x - x) / d;
// value = cos(alpha) * exp(-(d - best_distance_m)^2 / (2 sigma_m^2)),  0 at G itself
//
// Parameters: best_distance_m (m, default 5, IGD), sigma_m (m, default 0.8).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class IdealGoal : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("best_distance_m", 5.0, 0.5, 15.0, "m", "ideal goal distance IGD"),
      sdk::Number("sigma_m", 0.8, 0.05, 5.0, "m", "width sigma of the ring")};
  static constexpr sdk::ParamKey kBest = kParams.Key("best_distance_m");
  static constexpr sdk::ParamKey kSigma = kParams.Key("sigma_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  bool IsStatic() const override { return true; }
  void FillField(const sdk::MapContext& ctx, const sdk::Params& p, sdk::MapView out) const override;
  /// eq 7.8 at world point `cell`.
  static float Value(sdk::Vec2 cell, const sdk::Field& field, const sdk::Params& p);
};

}  // namespace pbs::maps
