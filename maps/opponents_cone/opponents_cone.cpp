#include "opponents_cone.h"

#include <cmath>
#include <limits>

namespace pbs::maps {

float OpponentsCone::Value(double dx, double dy, double ball_rad, double radius_m) {
  const double d = std::hypot(dx, dy);
  if (d < 1e-9 || !sdk::WithinRadius(d, radius_m)) return 0.0f;
  // The engine asks for every cell of one direction in a row: its cosine and sine once (the same
  // values std::cos and std::sin give; a cache of a pure function, per thread).
  struct Direction {
    double angle = std::numeric_limits<double>::quiet_NaN(), cos = 0, sin = 0;
  };
  thread_local Direction last;
  if (!(last.angle == ball_rad)) last = {ball_rad, std::cos(ball_rad), std::sin(ball_rad)};
  // cos(eps) = unit(opponent -> ball) . unit(opponent -> cell)
  const double cos_eps = (last.cos * dx + last.sin * dy) / d;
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
