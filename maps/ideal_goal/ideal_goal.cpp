#include "ideal_goal.h"

#include <cmath>

namespace pbs::maps {

float IdealGoal::Value(sdk::Vec2 cell, const sdk::Field& field, const sdk::Params& p) {
  const sdk::Vec2 g = field.their_goal();
  const double d = sdk::Distance(cell, g);
  if (d < 1e-9) return 0.0f;
  const double cos_alpha = (g.x - cell.x) / d, off = d - p[kBest], s = p[kSigma];
  return static_cast<float>(cos_alpha * std::exp(-off * off / (2 * s * s)));
}

void IdealGoal::FillField(const sdk::MapContext& ctx, const sdk::Params& p,
                          sdk::MapView out) const {
  const sdk::GridSpec& g = *ctx.grid;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) out.at(c, r) = Value(g.CellCentre(c, r), *ctx.field, p);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::IdealGoal, "ideal_goal")
