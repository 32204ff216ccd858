#include "circle_field.h"

#include "../radial_shapes.h"

namespace pbs::maps {

void CircleField::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                             std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::CircleField, "circle_field")
