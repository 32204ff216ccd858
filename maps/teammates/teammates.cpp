#include "teammates.h"

#include <cmath>

namespace pbs::maps {

float Teammates::StampValue(double dx, double dy, int, const sdk::Params& p) const {
  const double d = std::hypot(dx, dy), r = p[kRadius];
  if (!sdk::WithinRadius(d, r)) return 0.0f;
  const double t = p[kBeta] * d / r;
  return static_cast<float>(t * t - 1.0);
}

void Teammates::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                           std::vector<sdk::Placement>& out) const {
  const auto& team = ctx.world->team;
  for (std::size_t i = 0; i < team.size(); ++i)
    if (static_cast<int>(i) != ctx.robot_index) out.push_back({team[i].pose.position()});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::Teammates, "teammates")
