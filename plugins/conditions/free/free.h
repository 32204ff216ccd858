// Free (seed Table 6: "the ball is free in the field with no nearby robot").
//
//   true  <=>  world.ball.owner == kNone
//         and  ( time_s - BallHistory::last_owned_s >= unowned_s      -- the seed team's 5 s
//             or no robot, ours (goalkeeper included) or theirs, within radius_m of the ball )
//
// Parameters: unowned_s (default 5), radius_m (default 1; 0 turns the distance rule off).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 6 Free.
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class Free : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("unowned_s", 5, 0, 60, "s", "a ball nobody held this long is free"),
      sdk::Number("radius_m", 1, 0, 10, "m",
                  "no robot this close to the ball: free (0: rule off)")};
  static constexpr sdk::ParamKey kUnowned = kParams.Key("unowned_s");
  static constexpr sdk::ParamKey kRadius = kParams.Key("radius_m");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    const sdk::World& w = *c.world;
    if (w.ball.owner != sdk::BallOwner::kNone) return false;
    if (c.time_s - c.history->last_owned_s >= p[kUnowned]) return true;
    if (p[kRadius] <= 0) return false;
    const double ours = NearestTeammate(w, w.ball.position, true).distance_m;
    const double theirs = NearestOpponentDistance(w, w.ball.position);
    return ours > p[kRadius] && theirs > p[kRadius];
  }
};

}  // namespace pbs::conditions
