#include "dribble_radius.h"

namespace pbs::maps {

void DribbleRadius::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                               std::vector<sdk::Placement>& out) const {
  if (!ctx.SelfHoldsBall()) return;
  out.push_back({ctx.anchors && ctx.anchors->has_grab_point ? ctx.anchors->grab_point
                                                            : ctx.self().pose.position()});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::DribbleRadius, "dribble_radius")
