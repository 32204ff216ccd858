#include "radius_with_ball.h"

#include "../radial_shapes.h"

namespace pbs::maps {

std::vector<sdk::ParamDecl> RadiusWithBall::Parameters() const {
  return {sdk::Number("radius_m", 3.0, 0.1, 20.0, "m", "radius of the dome around the robot")};
}

void RadiusWithBall::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                                std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::RadiusWithBall, "radius_with_ball")
