#include "distance.h"

namespace pbs::maps {

void Distance::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                          std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Distance, "distance")
