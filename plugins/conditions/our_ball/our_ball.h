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
//   with hysteresis on the lead (the nearest opponent's distance minus ours): once true it stays
//   true while the lead is above -margin_m, once false it needs a lead of margin_m; and a new
//   outcome is taken only once it has held for hold_s (a ball one robot of each side is at,
//   or an ownership seen for one tick, does not flip the game tree every tick). With both 0 (the
//   defaults) it is the seed's definition.
//
// Parameters: closest (default false), keep_s (default 5 s, as long as a ball takes to be free),
// margin_m and hold_s (closest only, default 0).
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
      sdk::Number("keep_s", 5, 0, 60, "s", "an unowned ball we held last stays ours this long"),
      sdk::Number("margin_m", 0, 0, 3, "m",
                  "closest: hysteresis on how much nearer our robot is than theirs"),
      sdk::Number("hold_s", 0, 0, 1, "s", "closest: a new outcome must hold this long")};
  static constexpr sdk::ParamKey kClosest = kParams.Key("closest");
  static constexpr sdk::ParamKey kKeep = kParams.Key("keep_s");
  static constexpr sdk::ParamKey kMargin = kParams.Key("margin_m");
  static constexpr sdk::ParamKey kHold = kParams.Key("hold_s");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  bool Evaluate(const sdk::ConditionContext& c, const sdk::Params& p,
                sdk::NodeMemory& m) const override {
    const sdk::World& w = *c.world;
    if (p[kClosest] != 0) return Closest(c, p, m);
    if (w.ball.owner == sdk::BallOwner::kOurs) return true;
    return w.ball.owner == sdk::BallOwner::kNone &&
           c.history->last_owner == sdk::BallOwner::kOurs &&
           c.time_s - c.history->last_owned_s < p[kKeep];
  }

 private:
  static bool Closest(const sdk::ConditionContext& c, const sdk::Params& p, sdk::NodeMemory& m) {
    const sdk::World& w = *c.world;
    const double ours = NearestTeammate(w, w.ball.position, false).distance_m;
    bool raw = false;
    if (w.ball.owner == sdk::BallOwner::kNone && ours < kInf) {
      const double theirs = NearestOpponentDistance(w, w.ball.position);
      const double lead = theirs == kInf ? kInf : theirs - ours;
      const bool was = m.initialised && m.last;
      raw = was ? lead > -p[kMargin] : (p[kMargin] > 0 ? lead >= p[kMargin] : lead > 0);
    }
    // m.value: when the raw outcome first differed from the one taken (-1: it does not).
    if (!m.initialised) {
      m.initialised = true;
      m.last = raw;
      m.changed_at_s = c.time_s;
      m.value = -1;
      return raw;
    }
    if (raw == m.last) {
      m.value = -1;
      return raw;
    }
    if (m.value < 0) m.value = c.time_s;
    if (c.time_s - m.value >= p[kHold] - 1e-9) {
      m.last = raw;
      m.changed_at_s = c.time_s;
      m.value = -1;
    }
    return m.last;
  }
};

}  // namespace pbs::conditions
