// The radial shapes that several built-in stamp maps share, so each formula is written once:
// the linear fall of eq 7.7 (distance, zone) and the squared rise of eq 7.9 as SPEC.md takes it
// (opponents circle, teammates), and the placement at the robot itself. Header only, SDK only;
// not a plugin (maps/CMakeLists.txt makes a plugin of each folder, not of this file).
#pragma once

#include <vector>

#include "pbs/sdk/base_map.h"

namespace pbs::maps {

/// eq 7.7 at distance d_m from the centre: 1 - beta * d / r for d <= r, 0 outside.
inline float LinearFall(double d_m, double radius_m, double beta) {
  return sdk::WithinRadius(d_m, radius_m) ? static_cast<float>(1.0 - beta * d_m / radius_m) : 0.0f;
}

/// eq 7.9 at distance d_m: (beta * d / r)^2 - 1 for d <= r (-1 at the centre, 0 at the rim when
/// beta = 1), 0 outside.
inline float SquaredRise(double d_m, double radius_m, double beta) {
  if (!sdk::WithinRadius(d_m, radius_m)) return 0.0f;
  const double t = beta * d_m / radius_m;
  return static_cast<float>(t * t - 1.0);
}

/// One stamp on the robot of a robot map.
inline void PlaceAtRobot(const sdk::MapContext& ctx, std::vector<sdk::Placement>& out) {
  out.push_back({ctx.self().pose.position()});
}

}  // namespace pbs::maps
