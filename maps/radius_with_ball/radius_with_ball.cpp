#include "radius_with_ball.h"

#include "../radial_shapes.h"

namespace pbs::maps {

void RadiusWithBall::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                                std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::RadiusWithBall, "radius_with_ball")
