#include "outside_field.h"

#include <cmath>

namespace pbs::maps {

void OutsideField::FillField(const sdk::MapContext& ctx, const sdk::Params& p,
                             sdk::MapView out) const {
  const sdk::GridSpec& g = *ctx.grid;
  const double hx = ctx.field->half_length() + p[kMargin] + 1e-9;
  const double hy = ctx.field->half_width() + p[kMargin] + 1e-9;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const sdk::Vec2 q = g.CellCentre(c, r);
      out.at(c, r) = std::abs(q.x) <= hx && std::abs(q.y) <= hy ? 1.0f : 0.0f;
    }
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::OutsideField, "outside_field")
