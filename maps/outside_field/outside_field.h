// Outside field (seed 7.9.2): a static whole-field *rule* that excludes the floor outside the
// field lines, so no target is ever chosen there (the engine shows excluded cells as -1, the
// seed team's border value). Team scope.
//
// value = 1 where |x| <= L/2 + margin_m and |y| <= W/2 + margin_m (cell centre), 0 elsewhere
//
// Parameters: margin_m (m, default 0; negative keeps targets that far inside the lines).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class OutsideField : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{sdk::Number(
      "margin_m", 0.0, -3.0, 1.0, "m", "grows (or, negative, shrinks) the allowed area")};
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kRule; }
  bool IsStatic() const override { return true; }
  void FillField(const sdk::MapContext& ctx, const sdk::Params& p, sdk::MapView out) const override;
};

}  // namespace pbs::maps
