// Forward field (seed 7.9.2, Figure 52 a): a static whole-field influence that rises linearly
// from `low` at our goal line (x = -L/2) to `high` at theirs (x = +L/2), so every solution leans
// forward. Constant beyond the goal lines.
//
// value(x, y) = low + (high - low) * clamp((x + L/2) / L, 0, 1)
//
// Parameters: low (1, default 0), high (1, default 1).
#pragma once

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

class ForwardField : public sdk::BaseMap {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("low", 0.0, -1.0, 1.0, "1", "value at our goal line"),
      sdk::Number("high", 1.0, -1.0, 1.0, "1", "value at the opponent goal line")};
  static constexpr sdk::ParamKey kLow = kParams.Key("low");
  static constexpr sdk::ParamKey kHigh = kParams.Key("high");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  bool IsStatic() const override { return true; }
  void FillField(const sdk::MapContext& ctx, const sdk::Params& p, sdk::MapView out) const override;
  /// The value at world x, for tests and the docs.
  static float Value(double x_m, const sdk::Field& field, const sdk::Params& p);
};

}  // namespace pbs::maps
