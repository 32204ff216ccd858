#include "ideal_pass.h"

#include <cmath>

namespace pbs::maps {

float IdealPass::StampValue(double dx, double dy, int, const sdk::Params& p) const {
  const double d = std::hypot(dx, dy), off = d - p[kBest], s = p[kSigma];
  if (!sdk::WithinRadius(d, p[kBest] + 4 * s)) return 0.0f;
  return static_cast<float>(std::exp(-off * off / (2 * s * s)));
}

void IdealPass::Placements(const sdk::MapContext& ctx, const sdk::Params&,
                           std::vector<sdk::Placement>& out) const {
  if (ctx.anchors && ctx.anchors->has_pass_partner) out.push_back({ctx.anchors->pass_partner});
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::IdealPass, "ideal_pass")
