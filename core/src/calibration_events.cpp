// Kick events for calibration: what the formula saw and said in the last tick a kicker held the
// ball, handed over when the fusion sees the ball leave it (pbs/core/calibration.h).
#include <algorithm>
#include <cmath>

#include "pbs/core/calibration.h"
#include "pbs/core/fusion.h"
#include "pbs/core/play.h"
#include "pbs/core/strategy.h"
#include "pbs/sdk/skill.h"

namespace pbs {
namespace {

/// A kick seen this long after the kicker's last evaluation belongs to another decision.
constexpr double kMaxArmedAgeS = 0.5;

Json Point(sdk::Vec2 p) {
  return Json::array({p.x, p.y});
}

Json ParamsJson(const sdk::Params& p) {
  Json j = Json::object();
  for (std::size_t i = 0; i < p.size(); ++i) j[p.decls()[i].name] = p.values()[i];
  return j;
}

}  // namespace

const char* ToString(SampleKind kind) {
  return kind == SampleKind::kShot ? "shot" : "pass";
}

Json KickEventLog::ToJson(int kicker_id, const Armed& a, double kick_s) {
  Json opponents = Json::array();
  for (const sdk::Vec2& o : a.opponents) opponents.push_back(Point(o));
  Json e{{"kicker", kicker_id},
         {"kind", a.shot ? "shot" : "pass"},
         {"decided_s", a.decided_s},
         {"intent_point", Point(a.intent_point)},
         {"formula", a.formula},
         {"params", ParamsJson(a.params)},
         {"query", {{"from", Point(a.from)}, {"to", Point(a.to)}, {"opponents", opponents}}},
         {"probability", a.probability}};
  if (!a.shot) e["receiver"] = a.receiver_id;
  e["kick_s"] = kick_s;
  return e;
}

std::vector<Json> KickEventLog::Observe(const Decision& d, Strategy& strategy) {
  std::vector<Json> out;
  const sdk::BallHistory& h = strategy.fusion().last().history;
  if (h.last_kick_s > last_kick_s_) {
    last_kick_s_ = h.last_kick_s;
    const int kicker = h.kicker >= 0 && h.kicker < static_cast<int>(d.world.team.size())
                           ? d.world.team[static_cast<std::size_t>(h.kicker)].id
                           : -1;
    if (auto it = armed_.find(kicker); it != armed_.end()) {
      if (d.time_s - it->second.decided_s <= kMaxArmedAgeS)
        out.push_back(ToJson(kicker, it->second, d.time_s));
      armed_.erase(it);
    }
  }

  const sdk::PlaySummary& play = d.play;
  if (play.holder < 0 || play.holder >= static_cast<int>(d.robots.size())) return out;
  const RobotDecision& r = d.robots[static_cast<std::size_t>(play.holder)];
  const sdk::BallIntent& intent = r.intent;
  const bool shot = intent.kind == sdk::BallIntent::Kind::kShot;
  const bool pass = intent.kind == sdk::BallIntent::Kind::kPass && intent.receiver >= 0 &&
                    intent.receiver < static_cast<int>(d.world.team.size()) &&
                    intent.receiver != play.holder;
  if (!shot && !pass) return out;

  // The formula's answer is the play's edge of this tick (already in [0, 1], a fault 0).
  const FormulaInUse& f =
      shot ? strategy.play_generator().formulas().goal : strategy.play_generator().formulas().pass;
  Armed& a = armed_[r.id];
  a.shot = shot;
  a.receiver_id = pass ? d.world.team[static_cast<std::size_t>(intent.receiver)].id : -1;
  a.decided_s = d.time_s;
  a.intent_point = intent.point;
  a.from = d.world.team[static_cast<std::size_t>(play.holder)].pose.position();
  a.to = shot ? strategy.config().field.their_goal()
              : d.world.team[static_cast<std::size_t>(intent.receiver)].pose.position();
  a.formula = f.name;
  a.params = f.params;
  a.opponents.clear();
  for (const auto& o : d.world.opponents) a.opponents.push_back(o.position);
  a.probability = play.Edge(play.holder, shot ? sdk::kGoalNode : intent.receiver);
  return out;
}

}  // namespace pbs
