#include "forward_field.h"

#include <algorithm>

namespace pbs::maps {

float ForwardField::Value(double x_m, const sdk::Field& field, const sdk::Params& p) {
  const double t = std::clamp((x_m + field.half_length()) / field.length_m, 0.0, 1.0);
  return static_cast<float>(p[kLow] + (p[kHigh] - p[kLow]) * t);
}

void ForwardField::FillField(const sdk::MapContext& ctx, const sdk::Params& p,
                             sdk::MapView out) const {
  const sdk::GridSpec& g = *ctx.grid;
  for (int c = 0; c < g.cols; ++c) {
    const float v = Value(g.CellCentre(c, 0).x, *ctx.field, p);
    for (int r = 0; r < g.rows; ++r) out.at(c, r) = v;
  }
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::ForwardField, "forward_field")
