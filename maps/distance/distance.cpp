#include "distance.h"

namespace pbs::maps {

std::vector<sdk::ParamDecl> Distance::Parameters() const {
  return {sdk::Number("radius_m", 5.0, 0.1, 30.0, "m", "radius r of the stamp around the robot"),
          sdk::Number("beta", 1.0, 0.0, 10.0, "1", "slope factor beta of eq 7.7")};
}

void Distance::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                          std::vector<sdk::Placement>& out) const {
  PlaceAtRobot(ctx, out);
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Distance, "distance")
