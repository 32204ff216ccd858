#include "opponents_circle.h"

namespace pbs::maps {

void OpponentsCircle::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                                 std::vector<sdk::Placement>& out) const {
  for (const sdk::Opponent& o : ctx.world->opponents) out.push_back({o.position});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::OpponentsCircle, "opponents_circle")
