#include "teammates.h"

#include <cmath>

#include "../radial_shapes.h"

namespace pbs::maps {

float Teammates::StampValue(double dx, double dy, int, const sdk::Params& p) const {
  return SquaredRise(std::hypot(dx, dy), p[kRadius], p[kBeta]);
}

void Teammates::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                           std::vector<sdk::Placement>& out) const {
  const auto& team = ctx.world->team;
  for (std::size_t i = 0; i < team.size(); ++i)
    if (static_cast<int>(i) != ctx.robot_index) out.push_back({team[i].pose.position()});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Teammates, "teammates")
