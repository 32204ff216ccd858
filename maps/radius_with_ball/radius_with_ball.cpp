#include "radius_with_ball.h"

namespace pbs::maps {

void RadiusWithBall::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                                std::vector<sdk::Placement>& out) const {
  out.push_back({ctx.self().pose.position()});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::RadiusWithBall, "radius_with_ball")
