#include "opponents_cone.h"

#include <cmath>

namespace pbs::maps {

float OpponentsCone::Value(double dx, double dy, double ball_rad, double radius_m) {
  const double d = std::hypot(dx, dy);
  if (d < 1e-9 || !sdk::WithinRadius(d, radius_m)) return 0.0f;
  // cos(eps) = unit(opponent -> ball) . unit(opponent -> cell)
  const double cos_eps = (std::cos(ball_rad) * dx + std::sin(ball_rad) * dy) / d;
  return static_cast<float>(cos_eps * (radius_m - d) / radius_m);
}

float OpponentsCone::StampValue(double dx, double dy, int variant, const sdk::Params& p) const {
  return Value(dx, dy, sdk::VariantAngle(variant, static_cast<int>(p[kDirections])), p[kRadius]);
}

void OpponentsCone::Placements(const sdk::MapContext& ctx, const sdk::Params& p,
                               std::vector<sdk::Placement>& out) const {
  const sdk::World& w = *ctx.world;
  if (!w.ball.known) return;
  const int variants = static_cast<int>(p[kDirections]);
  for (const sdk::Opponent& o : w.opponents) {
    sdk::Vec2 to = w.ball.position - o.position;
    if (to.SquaredNorm() < 1e-12) to = ctx.field->our_goal() - o.position;
    out.push_back({o.position, sdk::DirectionVariant(std::atan2(to.y, to.x), variants)});
  }
}

}  // namespace pbs::maps

PBS_REGISTER_PLUGIN(pbs::maps::OpponentsCone, "opponents_cone")
