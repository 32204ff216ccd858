#include "circle_field.h"

namespace pbs::maps {

void CircleField::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                             std::vector<sdk::Placement>& out) const {
  out.push_back({ctx.self().pose.position()});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::CircleField, "circle_field")
