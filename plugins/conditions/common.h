// Helpers shared by the built-in conditions: who is nearest the ball, what pass the best play
// proposes. Header-only and internal to plugins/conditions (not part of the SDK).
#pragma once

#include <limits>

#include "pbs/sdk/condition.h"

namespace pbs::conditions {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Our field robot (goalkeeper excluded unless `with_goalkeeper`) nearest to `point`, skipping
/// team index `skip`; ties go to the lower index. `distance_m` is infinity when there is none.
struct Nearest {
  int index = -1;
  double distance_m = kInf;
};
inline Nearest NearestTeammate(const sdk::World& w, sdk::Vec2 point, bool with_goalkeeper,
                               int skip = -1) {
  Nearest best;
  for (std::size_t i = 0; i < w.team.size(); ++i) {
    const auto& r = w.team[i];
    if (static_cast<int>(i) == skip || (r.goalkeeper && !with_goalkeeper)) continue;
    const double d = sdk::Distance(r.pose.position(), point);
    if (d < best.distance_m) best = {static_cast<int>(i), d};
  }
  return best;
}

/// Distance from `point` to the nearest opponent, infinity when there is none.
inline double NearestOpponentDistance(const sdk::World& w, sdk::Vec2 point) {
  double best = kInf;
  for (const auto& o : w.opponents) {
    const double d = sdk::Distance(o.position, point);
    if (d < best) best = d;
  }
  return best;
}

/// True when team index `i` is a robot of `w`.
inline bool ValidRobot(const sdk::World& w, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < w.team.size();
}

/// True when the play summary has a holder whose edges can be read.
inline bool HasHolder(const sdk::PlaySummary& play) {
  return play.holder >= 0 && play.holder < play.team_size &&
         play.edge_probability.size() ==
             static_cast<std::size_t>((play.team_size + 1) * (play.team_size + 1));
}

/// The probability of the pass the play generator proposes to the holder: to the next robot of
/// the best play when that is a teammate, else to the next robot of the alternative, else 0.
inline double ProposedPassProbability(const sdk::PlaySummary& play) {
  if (!HasHolder(play)) return 0;
  if (play.path.size() >= 2 && play.path[1] >= 0 && play.path[1] < play.team_size)
    return play.Edge(play.holder, play.path[1]);
  if (play.alternative.size() >= 2 && play.alternative[1] >= 0 &&
      play.alternative[1] < play.team_size)
    return play.Edge(play.holder, play.alternative[1]);
  return 0;
}

}  // namespace pbs::conditions
