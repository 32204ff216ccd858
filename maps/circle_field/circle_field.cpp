#include "circle_field.h"

#include "../radial_shapes.h"

namespace pbs::maps {

std::vector<sdk::ParamDecl> CircleField::Parameters() const {
  return {sdk::Number("radius_m", 3.0, 0.1, 20.0, "m", "radius of the +1 disc around the robot")};
}

void CircleField::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                             std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::CircleField, "circle_field")
