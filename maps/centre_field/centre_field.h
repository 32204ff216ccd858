// Centre field (seed 7.9.2, Figure 52 b): a static whole-field influence that peaks at 1 on the
// field's long axis and falls to 0 at the side lines, so robots keep away from them. Zero
// beyond the side lines.
//
// value(x, y) = max(0, 1 - |y| / (W/2)) ^ power
//
// Parameters: power (1, default 1): 1 is the seed's linear fall, 2 a softer centre.
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class CentreField : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("power", 1.0, 0.1, 10.0, "1", "shape of the fall towards the side lines")};
  static constexpr sdk::ParamKey kPower = kParams.Key("power");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  bool IsStatic() const override { return true; }
  void FillField(const sdk::MapContext& ctx, const sdk::Params& p, sdk::MapView out) const override;
  static float Value(double y_m, const sdk::Field& field, const sdk::Params& p);
};

}  // namespace pbs::maps
