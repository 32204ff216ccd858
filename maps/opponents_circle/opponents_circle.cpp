#include "opponents_circle.h"

namespace pbs::maps {

std::vector<sdk::ParamDecl> OpponentsCircle::Parameters() const {
  return {sdk::Number("radius_m", 3.0, 0.1, 10.0, "m", "radius r of each opponent's circle"),
          sdk::Number("beta", 1.0, 0.0, 10.0, "1", "factor beta of eq 7.9")};
}

void OpponentsCircle::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                                 std::vector<sdk::Placement>& out) const {
  for (const sdk::Opponent& o : ctx.world->opponents) out.push_back({o.position});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::OpponentsCircle, "opponents_circle")
