#include "zone.h"

#include <cmath>

#include "../radial_shapes.h"

namespace pbs::maps {

float Zone::StampValue(double dx, double dy, int, const sdk::Params& p) const {
  return LinearFall(std::hypot(dx, dy), p[kRadius], p[kBeta]);
}

void Zone::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                      std::vector<sdk::Placement>& out) const {
  if (ctx.anchors && ctx.anchors->has_zone) out.push_back({ctx.anchors->zone});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Zone, "zone")
