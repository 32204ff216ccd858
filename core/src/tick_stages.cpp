// The strategy tick's stages 2 (game state), 4 (trees) and 5 (zones and cover); the maps,
// targets and arguments are in tick_targets.cpp.
#include <algorithm>
#include <limits>

#include "pbs/core/tick_stages.h"

namespace pbs::tick {
namespace {

using sdk::SkillRole;

template <class Vector>
decltype(auto) At(Vector& v, int i) {
  return v[static_cast<std::size_t>(i)];
}

/// Takes the first listed skill of `role` (-1 when none is left).
int TakeFirst(std::vector<int>& listed) {
  if (listed.empty()) return -1;
  const int id = listed.front();
  listed.erase(listed.begin());
  return id;
}

/// The free field robot nearest `p` among those `accept(index)` lets through; -1 when none.
template <typename Accept>
int NearestFreeWhere(const Context& c, sdk::Vec2 p, Accept accept) {
  int best = -1;
  double best_d = 0;
  for (int i = 0; i < c.team_size(); ++i) {
    if (!c.field_robot(i) || c.slot(i).skill >= 0 || !accept(i)) continue;
    const double dist = sdk::Distance(c.robot(i).pose.position(), p);
    if (best < 0 || dist < best_d) {
      best = i;
      best_d = dist;
    }
  }
  return best;
}

}  // namespace

int Context::NearestFree(sdk::Vec2 p) const {
  return NearestFreeWhere(*this, p, [](int) { return true; });
}

// --- 2. game state ----------------------------------------------------------------------------

void StartDecision(Context& c, const sdk::World& world) {
  Decision& d = c.decision;
  d.time_s = world.time_s;
  d.world = world;
  d.phase = c.game.phase();
  const int n = c.team_size();
  d.robots.resize(static_cast<std::size_t>(n));
  c.work.slots.assign(static_cast<std::size_t>(n), Slot{});
  for (int i = 0; i < n; ++i) {
    RobotDecision& r = c.out(i);
    r = RobotDecision{};
    r.id = c.robot(i).id;
    r.ball_outlier =
        std::find(d.ball_outliers.begin(), d.ball_outliers.end(), r.id) != d.ball_outliers.end();
  }
  c.work.game_leaf = nullptr;
  c.work.formation = nullptr;
  c.work.taker = -1;
  c.work.stopped = d.phase == GamePhase::kStopped || d.phase == GamePhase::kEnded || n == 0;
  c.work.parked = d.phase == GamePhase::kParked;
}

sdk::BallHistory TrackPossession(Context& c, const sdk::BallHistory& fused) {
  const sdk::World& world = c.world();
  Memory& m = c.memory;
  const bool ours = world.ball.owner == sdk::BallOwner::kOurs;
  for (auto it = m.grab_points.begin(); it != m.grab_points.end();)
    it = (ours && world.ball.owner_id == it->first) ? std::next(it) : m.grab_points.erase(it);
  if (ours && !m.grab_points.count(world.ball.owner_id))
    m.grab_points[world.ball.owner_id] = world.ball.position;
  const GamePhase phase = c.decision.phase;
  if (phase == GamePhase::kSetPiece && c.game.set_piece_team() == sdk::TeamSide::kOurs &&
      c.game.set_piece() != sdk::RefboxCommand::kPenalty) {
    m.restart_unplayed = true;
    m.restart_first_owner = -1;
  }
  if (m.restart_unplayed && phase == GamePhase::kPlaying) {
    if (world.ball.owner == sdk::BallOwner::kOpponent) m.restart_unplayed = false;
    if (ours) {
      if (m.restart_first_owner < 0) m.restart_first_owner = world.ball.owner_id;
      if (world.ball.owner_id != m.restart_first_owner) m.restart_unplayed = false;
    }
  }
  sdk::BallHistory history = fused;
  history.restart_unplayed = m.restart_unplayed;
  return history;
}

// --- 4. trees ---------------------------------------------------------------------------------

void EvaluateTrees(Context& c, const Tree& game_tree, const Tree& player_tree,
                   const sdk::BallHistory& history) {
  const sdk::World& world = c.world();
  Memory& m = c.memory;
  m.marking.resize(static_cast<std::size_t>(c.team_size()), -1);
  sdk::ConditionContext ctx;
  ctx.world = &world;
  ctx.field = &c.field;
  ctx.play = &c.decision.play;
  ctx.history = &history;
  ctx.time_s = world.time_s;
  ctx.covering = &m.marking;
  const TreeLeaf& game_leaf = game_tree.Evaluate(ctx, m.game_tree);
  c.work.game_leaf = &game_leaf;
  c.decision.game_leaf = game_leaf.name;
  c.decision.game_path = game_leaf.path;
  c.decision.game_skills = game_leaf.skills;
  for (int i = 0; i < c.team_size(); ++i) {
    if (!c.field_robot(i)) continue;
    ctx.robot_index = i;
    const TreeLeaf& leaf = player_tree.Evaluate(ctx, m.player_trees[c.robot(i).id]);
    c.slot(i).state = &leaf;
    c.out(i).player_state = leaf.name;
    c.out(i).player_path = leaf.path;
  }
  for (auto it = m.player_trees.begin(); it != m.player_trees.end();)
    it = world.IndexOf(it->first) < 0 ? m.player_trees.erase(it) : std::next(it);
}

// --- 5. zones and cover -----------------------------------------------------------------------

void AssignZones(Context& c, const Formations& formations) {
  const sdk::World& world = c.world();
  const Formation& formation =
      world.ball.owner == sdk::BallOwner::kOurs ? formations.Offensive() : formations.Defensive();
  c.work.formation = &formation;
  std::vector<int>& field = c.work.free_robots;
  field.clear();
  for (int i = 0; i < c.team_size(); ++i)
    if (c.field_robot(i)) field.push_back(i);
  const int rows = static_cast<int>(field.size()), cols = static_cast<int>(formation.zones.size());
  if (rows == 0 || cols == 0) return;
  c.work.cost.assign(static_cast<std::size_t>(rows * cols), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int z = 0; z < cols; ++z)
      At(c.work.cost, r * cols + z) =
          sdk::Distance(c.robot(At(field, r)).pose.position(), At(formation.zones, z).centre);
  const std::vector<int>& a = c.work.hungarian.Solve(c.work.cost, rows, cols);
  for (int r = 0; r < rows; ++r) {
    const int zone = At(a, r);
    if (zone < 0) continue;
    c.slot(At(field, r)).zone = zone;
    c.out(At(field, r)).zone = At(formation.zones, zone).name;
  }
}

namespace {

/// The game leaf's skills by role, in the leaf's order; the goalkeeper's skill to the
/// goalkeeper (listed or not: nobody else gets it); a marker turns to the nearest-ball skill
/// when the opponent has the ball and nobody is listed to go for it (7.10.2).
void ListSkills(Context& c) {
  for (auto& listed : c.work.listed) listed.clear();
  for (const int id : c.work.game_leaf->skill_ids) c.listed(c.RoleOf(id)).push_back(id);
  const int keeper_skill = c.FirstOf(SkillRole::kGoalkeeper);
  const int holder_skill = c.FirstOf(SkillRole::kBallHolder);
  for (int i = 0; i < c.team_size(); ++i)
    if (!c.field_robot(i)) {
      const int listed_skill = TakeFirst(c.listed(SkillRole::kGoalkeeper));
      c.slot(i).skill = listed_skill >= 0 ? listed_skill : keeper_skill;
      // A goalkeeper holding the ball distributes it: the ball holder's skill (a pass along the
      // play, or Kick's clearance along a clear lane out of our half).
      if (i == c.decision.play.holder && holder_skill >= 0) c.slot(i).skill = holder_skill;
    }
  c.listed(SkillRole::kGoalkeeper).clear();
  c.listed(SkillRole::kHalt).clear();
  c.listed(SkillRole::kManual).clear();
  // A ball that is not ours is contested: when the leaf lists nobody to go for it or receive it,
  // a marker (else a free robot) goes for it instead (7.10.2 for the opponent's ball; a loose
  // ball nearer an opponent too).
  const int chaser = c.FirstOf(SkillRole::kNearestBall);
  const sdk::Ball& ball = c.world().ball;
  if (ball.known && ball.owner != sdk::BallOwner::kOurs &&
      c.listed(SkillRole::kNearestBall).empty() && c.listed(SkillRole::kReceiver).empty() &&
      chaser >= 0) {
    for (const SkillRole from : {SkillRole::kMarker, SkillRole::kAnyRobot})
      if (!c.listed(from).empty()) {
        c.listed(from).pop_back();
        c.listed(SkillRole::kNearestBall).push_back(chaser);
        break;
      }
  }
}

/// Our holder in our own third, with no ball holder's skill listed, takes it anyway (and one
/// free robot's skill fewer goes out): a dribble there under Move is a tackle waiting to happen.
void KickOutOfOwnThird(Context& c) {
  const int holder = c.decision.play.holder;
  const int holder_skill = c.FirstOf(SkillRole::kBallHolder);
  if (holder < 0 || !c.field_robot(holder) || c.slot(holder).skill >= 0 || holder_skill < 0 ||
      !c.listed(SkillRole::kBallHolder).empty() ||
      c.robot(holder).pose.x >= -c.field.half_length() / 3)
    return;
  c.listed(SkillRole::kBallHolder).push_back(holder_skill);
  if (!c.listed(SkillRole::kAnyRobot).empty()) c.listed(SkillRole::kAnyRobot).pop_back();
}

/// The free field robot nearest `ball` whose player state's skill hint is a nearest-ball skill;
/// -1 when no robot's state says so.
int StatedChaser(const Context& c, sdk::Vec2 ball) {
  return NearestFreeWhere(c, ball, [&](int i) {
    const TreeLeaf* state = c.slot(i).state;
    return state != nullptr && state->skill_id >= 0 &&
           c.RoleOf(state->skill_id) == SkillRole::kNearestBall;
  });
}

/// The ball roles: the holder's skill, the receiver's (a pass along the play needs one, even when
/// the leaf listed only a free robot's skill), then the nearest-ball skills.
void AssignBallRoles(Context& c, const sdk::BallHistory& history) {
  const sdk::PlaySummary& play = c.decision.play;
  const int holder = play.holder;
  if (!c.listed(SkillRole::kBallHolder).empty() && holder >= 0 && c.field_robot(holder) &&
      c.slot(holder).skill < 0)
    c.slot(holder).skill = TakeFirst(c.listed(SkillRole::kBallHolder));
  const bool pass = play.path.size() > 2 && play.path[1] != sdk::kGoalNode;
  const int catcher = c.FirstOf(SkillRole::kReceiver);
  if (holder >= 0 && c.RoleOf(c.slot(holder).skill) == SkillRole::kBallHolder && pass &&
      c.listed(SkillRole::kReceiver).empty() && !c.listed(SkillRole::kAnyRobot).empty() &&
      catcher >= 0) {
    c.listed(SkillRole::kAnyRobot).pop_back();
    c.listed(SkillRole::kReceiver).push_back(catcher);
  }
  if (!c.listed(SkillRole::kReceiver).empty()) {
    int receiver = -1;
    if (pass)
      receiver = play.path[1];
    else if (history.receiver >= 0 && history.receiver < c.team_size())
      receiver = history.receiver;
    if (receiver < 0) receiver = c.NearestFree(c.world().ball.position);
    if (receiver >= 0 && c.field_robot(receiver) && c.slot(receiver).skill < 0)
      c.slot(receiver).skill = TakeFirst(c.listed(SkillRole::kReceiver));
  }
  // The first nearest-ball skill goes to the robot whose own player state goes for the ball
  // (NearBall/!Timeout: the near_ball condition, with its hysteresis), so the state a robot is
  // shown in and the skill it is sent agree. Without one, the nearest free robot, and the first
  // robot for the ball keeps that role unless another is attacker_margin_m nearer.
  const sdk::Vec2 ball = c.world().ball.position;
  int first = -1;
  for (const int id : c.listed(SkillRole::kNearestBall)) {
    int a = first < 0 ? StatedChaser(c, ball) : -1;
    const bool stated = a >= 0;
    if (!stated) a = c.NearestFree(ball);
    if (a < 0) break;
    const int last = c.world().IndexOf(c.memory.ball_chaser_id);
    if (first < 0 && !stated && last >= 0 && last != a && c.field_robot(last) &&
        c.slot(last).skill < 0 &&
        sdk::Distance(c.robot(last).pose.position(), ball) <
            sdk::Distance(c.robot(a).pose.position(), ball) + c.params.attacker_margin_m)
      a = last;
    if (first < 0) first = a;
    c.slot(a).skill = id;
  }
  c.memory.ball_chaser_id = first >= 0 ? c.robot(first).id : -1;
}

/// Markers: the most dangerous opponents (not the one pressed for the ball) go to the free field
/// robots by the Hungarian algorithm on distance (7.10.2), the leaf's first marker skill to the
/// most dangerous. Most dangerous: the receivers of the opponents' most probable play to our
/// goal in its order (10.1: covering them cuts its likeliest passes), then the nearest our goal.
void AssignMarkers(Context& c) {
  const sdk::World& world = c.world();
  std::fill(c.memory.marking.begin(), c.memory.marking.end(), -1);
  const std::vector<int>& markers = c.listed(SkillRole::kMarker);
  if (markers.empty() || world.opponents.empty()) return;
  const int opponents = static_cast<int>(world.opponents.size());
  const sdk::Vec2 ball = world.ball.position;
  int pressed = -1;
  double pressed_d = 1e9;
  for (int o = 0; o < opponents; ++o) {
    const double dist = sdk::Distance(At(world.opponents, o).position, ball);
    if (world.ball.owner == sdk::BallOwner::kOpponent && dist < pressed_d) {
      pressed_d = dist;
      pressed = o;
    }
  }
  std::vector<int>& threats = c.work.threats;
  threats.clear();
  for (int o = 0; o < opponents; ++o)
    if (o != pressed) threats.push_back(o);
  const sdk::Vec2 goal = c.field.our_goal();
  const sdk::PlaySummary& theirs = c.decision.opponent_play;
  auto on_their_play = [&](int o) {
    const int k = theirs.PathPosition(o);
    return k > 0 ? k : std::numeric_limits<int>::max();  // the holder is pressed, not marked
  };
  std::stable_sort(threats.begin(), threats.end(), [&](int a, int b) {
    const int ka = on_their_play(a), kb = on_their_play(b);
    if (ka != kb) return ka < kb;
    return sdk::Distance(At(world.opponents, a).position, goal) <
           sdk::Distance(At(world.opponents, b).position, goal);
  });
  if (threats.size() > markers.size()) threats.resize(markers.size());
  std::vector<int>& free_robots = c.work.free_robots;
  free_robots.clear();
  for (int i = 0; i < c.team_size(); ++i)
    if (c.field_robot(i) && c.slot(i).skill < 0) free_robots.push_back(i);
  if (threats.empty() || free_robots.empty()) return;
  const int rows = static_cast<int>(free_robots.size()), cols = static_cast<int>(threats.size());
  c.work.cost.assign(static_cast<std::size_t>(rows * cols), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int t = 0; t < cols; ++t)
      At(c.work.cost, r * cols + t) = sdk::Distance(c.robot(At(free_robots, r)).pose.position(),
                                                    At(world.opponents, At(threats, t)).position);
  const std::vector<int>& a = c.work.hungarian.Solve(c.work.cost, rows, cols);
  for (int r = 0; r < rows; ++r) {
    const int t = At(a, r);
    if (t < 0) continue;
    const int i = At(free_robots, r);
    c.slot(i).skill = At(markers, t);
    c.marking(i) = At(threats, t);
    c.out(i).marked_opponent = c.marking(i);
  }
}

/// The any-robot skills the leaf lists go to the free field robots in team order; every robot
/// still free gets the role's first skill (Move).
void AssignRemaining(Context& c) {
  const std::vector<int>& any = c.listed(SkillRole::kAnyRobot);
  const int filler = c.FirstOf(SkillRole::kAnyRobot);
  std::size_t next = 0;
  for (int i = 0; i < c.team_size(); ++i) {
    if (c.slot(i).skill >= 0) continue;
    c.slot(i).skill = c.field_robot(i) && next < any.size() ? any[next++] : filler;
  }
}

bool OnBallRole(SkillRole role) {
  return role == SkillRole::kBallHolder || role == SkillRole::kReceiver ||
         role == SkillRole::kNearestBall || role == SkillRole::kMarker;
}

/// RefBox situations (7.11): at a set piece nobody is on a ball role; at ours the taker is the
/// field robot nearest the ball and every field robot takes the filler; the halt skill for
/// everyone when stopped, the filler when parked.
void ApplyRefbox(Context& c) {
  const int filler = c.FirstOf(SkillRole::kAnyRobot);
  if (c.decision.phase == GamePhase::kSetPiece) {
    for (int i = 0; i < c.team_size(); ++i) {
      if (!OnBallRole(c.RoleOf(c.slot(i).skill))) continue;
      c.slot(i).skill = filler;
      c.out(i).marked_opponent = -1;
      c.marking(i) = -1;
    }
    if (c.game.set_piece_team() == sdk::TeamSide::kOurs) {
      for (int i = 0; i < c.team_size(); ++i)
        if (c.field_robot(i)) c.slot(i).skill = -1;
      c.work.taker = c.NearestFree(c.world().ball.position);
      for (int i = 0; i < c.team_size(); ++i)
        if (c.slot(i).skill < 0) c.slot(i).skill = filler;
    }
  }
  if (c.work.stopped)
    for (Slot& s : c.work.slots) s.skill = c.FirstOf(SkillRole::kHalt);
  if (c.work.parked)
    for (Slot& s : c.work.slots) s.skill = filler;
}

}  // namespace

void AssignRoles(Context& c, const sdk::BallHistory& history) {
  ListSkills(c);
  KickOutOfOwnThird(c);
  AssignBallRoles(c, history);
  AssignMarkers(c);
  AssignRemaining(c);
  ApplyRefbox(c);
}

}  // namespace pbs::tick
