// The strategy tick's stages 6 (maps and targets) and 7 (skills and arguments).
#include <algorithm>
#include <cmath>

#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/tick_stages.h"

namespace pbs::tick {
namespace {

/// The anchors of robot `i`'s map: its pass partner (the next robot of the play for the holder,
/// the passer for a robot on the play, else the holder), its zone's centre, its grab point.
sdk::RobotAnchors AnchorsOf(Context& c, int i) {
  sdk::RobotAnchors a;
  const sdk::PlaySummary& play = c.decision.play;
  const int pos = play.PathPosition(i);
  if (pos == 0 && play.path.size() > 1 && play.path[1] != sdk::kGoalNode) {
    a.has_pass_partner = true;
    a.pass_partner = c.robot(play.path[1]).pose.position();
  } else if (pos > 0) {
    a.has_pass_partner = true;
    a.pass_partner = c.robot(play.path[static_cast<std::size_t>(pos - 1)]).pose.position();
  } else if (play.holder >= 0 && play.holder != i) {
    a.has_pass_partner = true;
    a.pass_partner = c.robot(play.holder).pose.position();
  }
  if (c.slot(i).zone >= 0) {
    a.has_zone = true;
    a.zone = c.work.formation->zones[static_cast<std::size_t>(c.slot(i).zone)].centre;
  }
  if (auto g = c.memory.grab_points.find(c.robot(i).id); g != c.memory.grab_points.end()) {
    a.has_grab_point = true;
    a.grab_point = g->second;
  }
  return a;
}

/// The target of a field robot at a set piece: where it stands (or its map's target) kept at
/// the distance the rules ask from the ball at their restart (or a drop ball); at a kick-off
/// everybody stays in our half and, but for our taker, outside the centre circle.
sdk::Vec2 SetPieceTarget(const Context& c, int i, sdk::Vec2 target) {
  const sdk::Vec2 ball = c.world().ball.position;
  const bool kickoff = c.game.set_piece() == sdk::RefboxCommand::kKickoff;
  double keep =
      c.game.set_piece_team() != sdk::TeamSide::kOurs ? c.game_params.set_piece_distance_m : 0.0;
  if (kickoff) keep = std::max(keep, c.field.centre_circle_radius_m);
  const double max_x = kickoff ? -0.3 : 1e9;
  sdk::Vec2 t = target;
  t.x = std::min(t.x, max_x);
  sdk::Vec2 off = t - ball;
  if (off.Norm() < keep) {
    if (off.Norm() < 1e-6) off = c.robot(i).pose.position() - ball;
    if (off.Norm() < 1e-6) off = {-1, 0};
    t = ball + off * (keep / off.Norm());
    if (t.x > max_x) {
      // Pushed over the half-way line: slide along it to the circle's edge instead.
      t.x = max_x;
      const double dy = std::sqrt(std::max(0.0, keep * keep - (t.x - ball.x) * (t.x - ball.x)));
      t.y = ball.y + (t.y >= ball.y ? dy : -dy);
    }
  }
  return t;
}

}  // namespace

// --- 6. maps and targets ----------------------------------------------------------------------

MapWeights LeafMapWeights(const TreeLeaf& leaf) {
  return MapWeights(std::vector<float>(leaf.map_weights.begin(), leaf.map_weights.end()));
}

std::vector<MapWeights> LeafMapWeights(const Tree& player_tree) {
  std::vector<MapWeights> weights;
  for (const TreeLeaf& leaf : player_tree.leaves()) weights.push_back(LeafMapWeights(leaf));
  return weights;
}

void ComputeTargets(Context& c, HeatMapEngine& maps, const Tree& player_tree) {
  Work& w = c.work;
  if (w.weights_serial != player_tree.serial()) {
    w.leaf_weights = LeafMapWeights(player_tree);
    w.weights_serial = player_tree.serial();
  }
  w.map_inputs.clear();
  w.map_robot.clear();
  if (w.stopped || w.parked) return;
  for (int i = 0; i < c.team_size(); ++i) {
    const TreeLeaf* state = c.slot(i).state;
    if (!state) continue;
    c.slot(i).anchors = AnchorsOf(c, i);
    const auto leaf = static_cast<std::size_t>(state - player_tree.leaves().data());
    w.map_inputs.push_back({i, &w.leaf_weights[leaf], &c.slot(i).anchors});
    w.map_robot.push_back(i);
  }
  maps.Compute(c.world(), w.map_inputs);
  for (std::size_t k = 0; k < w.map_inputs.size(); ++k) {
    const TargetResult& tr = maps.target(static_cast<int>(k));
    RobotDecision& r = c.out(w.map_robot[k]);
    r.has_target = tr.found;
    r.target = tr.target;
  }
}

void ConstrainTargets(Context& c) {
  const bool set_piece = c.decision.phase == GamePhase::kSetPiece;
  const sdk::Vec2 ball = c.world().ball.position;
  for (int i = 0; i < c.team_size(); ++i) {
    RobotDecision& r = c.out(i);
    if (c.work.parked) {
      // Park in id order along our half's side line, just outside it.
      int rank = 0;
      for (int j = 0; j < c.team_size(); ++j)
        if (c.robot(j).id < r.id) ++rank;
      r.has_target = true;
      r.target = {-1.0 - 1.2 * rank, -c.field.half_width() - c.params.park_margin_m};
      continue;
    }
    if (!set_piece || !c.field_robot(i)) continue;
    if (i == c.work.taker) {
      // Wait behind the ball on the line to the opponent goal.
      const sdk::Vec2 back = ball - c.field.their_goal();
      const double len = back.Norm();
      r.has_target = true;
      r.target = len > 1e-6 ? ball + back * (c.params.taker_distance_m / len) : ball;
      continue;
    }
    if (!r.has_target) {
      r.has_target = true;
      r.target = c.robot(i).pose.position();
    }
    r.target = SetPieceTarget(c, i, r.target);
  }
}

// --- 7. skills and arguments ------------------------------------------------------------------

namespace {

/// The first touch of our restart (7.11): the first robot on the nearest-ball role after START
/// keeps the mark while it stays on that role.
void MarkFirstTouch(Context& c) {
  int& id = c.memory.first_touch_id;
  if (c.game.slow_attack_pending()) {
    for (int i = 0; i < c.team_size(); ++i)
      if (c.RoleOf(c.slot(i).skill) == sdk::SkillRole::kNearestBall) {
        id = c.robot(i).id;
        c.game.ConsumeSlowAttack();
        break;
      }
  }
  if (id >= 0) {
    const int i = c.world().IndexOf(id);
    if (i < 0 || c.RoleOf(c.slot(i).skill) != sdk::SkillRole::kNearestBall) id = -1;
  }
}

/// What an argument may overshoot its declared range by (the rounding of a clamp in the plugin).
constexpr double kArgSlack = 1e-9;

/// One robot's Arguments() call, contained: false (and the fault reported) when it threw or
/// gave arguments or an intent the command cannot carry.
bool CallSkill(Context& c, const LoadedSkill& skill, const sdk::SkillContext& sc,
               RobotDecision& r) {
  if (!Contain(c.faults, skill.plugin, "Arguments",
               [&] { skill.skill->Arguments(sc, skill.params, r.command, r.intent); }))
    return false;
  for (std::size_t k = 0; k < r.command.args.size(); ++k) {
    const double v = r.command.args[k];
    std::string wrong;
    if (!std::isfinite(v)) {
      wrong = ", not a finite number";
    } else if (k < skill.decl.args.size() &&
               (v < skill.decl.args[k].min - kArgSlack || v > skill.decl.args[k].max + kArgSlack)) {
      wrong = " ('" + skill.decl.args[k].name + "'), outside its declared [" +
              FormatNumber(skill.decl.args[k].min) + ", " + FormatNumber(skill.decl.args[k].max) +
              "]";
    }
    if (!wrong.empty()) {
      ReportFault(c.faults, skill.plugin, "Arguments",
                  "returned argument " + std::to_string(k + 1) + " = " + FormatNumber(v) + wrong);
      return false;
    }
  }
  const sdk::BallIntent& in = r.intent;
  if (in.kind != sdk::BallIntent::Kind::kNone &&
      (!std::isfinite(in.point.x) || !std::isfinite(in.point.y) ||
       (in.kind == sdk::BallIntent::Kind::kPass &&
        (in.receiver < 0 || in.receiver >= c.team_size())))) {
    ReportFault(
        c.faults, skill.plugin, "Arguments",
        std::string("returned a ") + sdk::ToString(in.kind) + " intent to (" +
            FormatNumber(in.point.x) + ", " + FormatNumber(in.point.y) + ")" +
            (in.kind == sdk::BallIntent::Kind::kPass ? ", receiver " + std::to_string(in.receiver) +
                                                           " of " + std::to_string(c.team_size())
                                                     : std::string()) +
            ", which is not a kick the tick can follow");
    return false;
  }
  return true;
}

}  // namespace

void ComputeArguments(Context& c) {
  MarkFirstTouch(c);
  for (int i = 0; i < c.team_size(); ++i) {
    RobotDecision& r = c.out(i);
    const int id = c.slot(i).skill;
    const LoadedSkill* skill = c.skills.ById(id);
    sdk::SkillContext sc;
    sc.world = &c.world();
    sc.field = &c.field;
    sc.play = &c.decision.play;
    if (c.decision.opponent_play.has_play()) sc.opponent_play = &c.decision.opponent_play;
    sc.robot_index = i;
    sc.has_target = r.has_target;
    sc.target = r.target;
    const sdk::SkillRole role = c.RoleOf(id);
    sc.opponent = role == sdk::SkillRole::kMarker ? r.marked_opponent : -1;
    r.restart_first_touch = role == sdk::SkillRole::kNearestBall && r.id == c.memory.first_touch_id;
    sc.restart_first_touch = r.restart_first_touch;
    r.command = sdk::SkillCommand{};
    r.command.skill_id = id;
    r.intent = sdk::BallIntent{};
    if (!skill) {
      r.skill = c.skills.NameOf(id);
      continue;
    }
    r.skill = skill->decl.name;
    if (CallSkill(c, *skill, sc, r)) {
      r.command.skill_id = id;
      c.memory.last_good[r.id] = {r.command, r.skill, c.world().time_s};
      continue;
    }
    // The robot keeps its last good command for a moment, then halts.
    r.skill_fault = true;
    r.intent = sdk::BallIntent{};
    const auto last = c.memory.last_good.find(r.id);
    if (last != c.memory.last_good.end() &&
        c.world().time_s - last->second.time_s <= c.params.skill_fault_hold_s) {
      r.command = last->second.command;
      r.skill = last->second.skill;
    } else {
      r.command = sdk::SkillCommand{};
      r.command.skill_id = c.FirstOf(sdk::SkillRole::kHalt);
      r.skill = c.skills.NameOf(r.command.skill_id);
    }
  }
}

}  // namespace pbs::tick
