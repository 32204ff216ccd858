#include "zone.h"

#include <cmath>

namespace pbs::maps {

float Zone::StampValue(double dx, double dy, int, const sdk::Params& p) const {
  const double d = std::hypot(dx, dy), r = p[kRadius];
  return sdk::WithinRadius(d, r) ? static_cast<float>(1.0 - p[kBeta] * d / r) : 0.0f;
}

void Zone::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                      std::vector<sdk::Placement>& out) const {
  if (ctx.anchors && ctx.anchors->has_zone) out.push_back({ctx.anchors->zone});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Zone, "zone")
