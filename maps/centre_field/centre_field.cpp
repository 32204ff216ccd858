#include "centre_field.h"

#include <algorithm>
#include <cmath>

namespace pbs::maps {

float CentreField::Value(double y_m, const sdk::Field& field, const sdk::Params& p) {
  const double t = std::max(0.0, 1.0 - std::abs(y_m) / field.half_width());
  return static_cast<float>(std::pow(t, p[kPower]));
}

void CentreField::FillField(const sdk::MapContext& ctx, const sdk::Params& p,
                            sdk::MapView out) const {
  const sdk::GridSpec& g = *ctx.grid;
  for (int r = 0; r < g.rows; ++r) {
    const float v = Value(g.CellCentre(0, r).y, *ctx.field, p);
    for (int c = 0; c < g.cols; ++c) out.at(c, r) = v;
  }
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::CentreField, "centre_field")
