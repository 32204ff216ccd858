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

std::vector<Json> KickEventLog::Observe(const Decision& d, Strategy& strategy) {
  std::vector<Json> out;
  const sdk::BallHistory& h = strategy.fusion().last().history;
  if (h.last_kick_s > last_kick_s_) {
    last_kick_s_ = h.last_kick_s;
    const int kicker = h.kicker >= 0 && h.kicker < static_cast<int>(d.world.team.size())
                           ? d.world.team[static_cast<std::size_t>(h.kicker)].id
                           : -1;
    if (auto it = armed_.find(kicker); it != armed_.end()) {
      if (d.time_s - it->second["decided_s"].get<double>() <= kMaxArmedAgeS) {
        it->second["kick_s"] = d.time_s;
        out.push_back(std::move(it->second));
      }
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

  PlayGenerator& gen = strategy.play_generator();
  const FormulaInUse& f = shot ? gen.formulas().goal : gen.formulas().pass;
  const int to_index = shot ? sdk::kGoalNode : intent.receiver;
  double p = gen.Explain(play.holder, to_index, nullptr);
  if (!(p > 0)) p = 0;  // NaN too, as the play generator takes it
  if (p > 1) p = 1;
  const sdk::Vec2 from = d.world.team[static_cast<std::size_t>(play.holder)].pose.position();
  const sdk::Vec2 to =
      shot ? strategy.config().field.their_goal()
           : d.world.team[static_cast<std::size_t>(intent.receiver)].pose.position();
  Json opponents = Json::array();
  for (const auto& o : d.world.opponents) opponents.push_back(Point(o.position));
  Json e{{"kicker", r.id},
         {"kind", shot ? "shot" : "pass"},
         {"decided_s", d.time_s},
         {"intent_point", Point(intent.point)},
         {"formula", f.name},
         {"params", ParamsJson(f.params)},
         {"query", {{"from", Point(from)}, {"to", Point(to)}, {"opponents", opponents}}},
         {"probability", p}};
  if (pass) e["receiver"] = d.world.team[static_cast<std::size_t>(intent.receiver)].id;
  armed_[r.id] = std::move(e);
  return out;
}

}  // namespace pbs
