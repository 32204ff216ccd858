// OurBall. The seed uses the word for two different things, chosen here by `closest`:
//
// closest = false (player tree, Table 7: "team ball possession"), possession as in football:
//   true  <=>  world.ball.owner == kOurs
//          or  ( world.ball.owner == kNone and BallHistory::last_owner == kOurs
//                and time_s - BallHistory::last_owned_s < keep_s )   -- a pass in flight is ours
//
// closest = true (game tree, Table 6: "no ball possession but one of the teammates is the
// closest"):
//   true  <=>  world.ball.owner == kNone
//         and  our nearest field robot (goalkeeper excluded) is strictly nearer the ball than every
//              opponent (or there are no opponents and we have a field robot)
//
// Parameters: closest (default false), keep_s (default 5 s, as long as a ball takes to be free).
//
// Not for: anything beyond this one test (the tree engine walks the tree). Seed: Table 7 OurBall
// (possession) and Table 6 OurBall (closest, with closest = true).
#pragma once

#include "../common.h"
#include "pbs/sdk/condition.h"

namespace pbs::conditions {

class OurBall : public sdk::Condition {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Boolean("closest", false, "Table 6 meaning: nobody owns it and ours is the nearest"),
      sdk::Number("keep_s", 5, 0, 60, "s", "an unowned ball we held last stays ours this long")};
  static constexpr sdk::ParamKey kClosest = kParams.Key("closest");
  static constexpr sdk::ParamKey kKeep = kParams.Key("keep_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    (void)m;
    const sdk::World& w = *c.world;
    if (p[kClosest] != 0) {
      if (w.ball.owner != sdk::BallOwner::kNone) return false;
      const double ours = NearestTeammate(w, w.ball.position, false).distance_m;
      return ours < kInf && ours < NearestOpponentDistance(w, w.ball.position);
    }
    if (w.ball.owner == sdk::BallOwner::kOurs) return true;
    return w.ball.owner == sdk::BallOwner::kNone &&
           c.history->last_owner == sdk::BallOwner::kOurs &&
           c.time_s - c.history->last_owned_s < p[kKeep];
  }
};

}  // namespace pbs::conditions
