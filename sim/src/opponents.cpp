// The yardstick teams of pbs/sim/opponents.h: the two stateless baselines and the two rule teams
// (zone, press) that keep a little memory (who holds the ball since when, a pass in flight).
#include "pbs/sim/opponents.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "pbs/core/error.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/sim_session.h"

namespace pbs::sim {
namespace {

using sdk::Vec2;

constexpr std::array<const char*, 5> kNames = {"pbs", "ball-chaser", "static", "zone", "press"};

/// Sets a command only when it differs, so a robot's skill memory is kept while nothing changes.
void Set(SimRobotRunner& runner, int team, int id, const sdk::SkillCommand& c) {
  const sdk::SkillCommand& now = runner.command(team, id);
  if (c.skill_id != now.skill_id || c.args != now.args) runner.SetCommand(team, id, c);
}

class Baseline : public OpponentTeam {
 public:
  explicit Baseline(OpponentKind kind) : kind_(kind) {}
  void Command(const SimState& state, const SimConfig& config, int team, bool playing,
               SimRobotRunner& runner) override {
    BaselineCommands(kind_, state, config, team, playing, runner);
  }

 private:
  OpponentKind kind_;
};

/// What a rule team is like, drawn once per match from the seed.
struct Style {
  bool press = false;
  double block_x_m = -6.5;     ///< x of the back line when the ball is on the centre spot
  double block_width_m = 2.4;  ///< half the distance between the two robots of a line
  double line_gap_m = 4;       ///< back line to front line
  double slide = 0.45;         ///< how far the block follows the ball along x (0..1)
  double shoot_range_m = 5;    ///< shoots from this near the goal's centre
  double patience_s = 1.2;     ///< longest hold before it must let the ball go
  double pressure_m = 1.1;     ///< one of ours this near the holder is pressure: release
  double free_m = 1.8;         ///< a teammate with none of ours this near is free
  double lane_m = 0.6;         ///< one of ours this near a pass line blocks it
  double mark_fraction = 0.7;  ///< press: how far along the lane from the ball it marks
};

Style DrawStyle(bool press, std::mt19937& rng) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Style s;
  s.press = press;
  if (press) {
    s.block_x_m = u(-4.0, -2.5);
    s.block_width_m = u(2.2, 3.0);
    s.line_gap_m = u(3.0, 4.0);
    s.slide = u(0.5, 0.7);
    s.shoot_range_m = u(6.0, 7.5);
    s.patience_s = u(0.4, 0.9);
    s.pressure_m = u(1.1, 1.5);
    s.free_m = u(1.4, 2.0);
    s.mark_fraction = u(0.6, 0.8);
  } else {
    s.block_x_m = u(-7.5, -6.0);
    s.block_width_m = u(2.0, 2.8);
    s.line_gap_m = u(3.5, 4.5);
    s.slide = u(0.35, 0.55);
    s.shoot_range_m = u(4.5, 6.0);
    s.patience_s = u(0.8, 1.6);
    s.pressure_m = u(0.9, 1.3);
    s.free_m = u(1.5, 2.2);
  }
  return s;
}

/// Shortest distance from `p` to the segment a-b when its projection falls strictly inside,
/// else infinity (a robot behind the passer or beyond the receiver is not in the lane).
double LaneDistance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double len = d.Norm();
  if (len < 1e-6) return 1e9;
  const Vec2 u = d * (1.0 / len);
  const double along = (p - a).Dot(u);
  if (along <= 0 || along >= len) return 1e9;
  return std::abs(u.Cross(p - a));
}

class RuleTeam : public OpponentTeam {
 public:
  RuleTeam(bool press, std::uint32_t seed)
      : rng_(seed * 2246822519u + (press ? 0x9E3779B9u : 0x85EBCA6Bu)),
        style_(DrawStyle(press, rng_)) {}

  void Command(const SimState& state, const SimConfig& config, int team, bool playing,
               SimRobotRunner& runner) override {
    w_ = GroundTruth(state, config, team);
    field_ = config.field;
    now_ = state.time_s;
    std::array<sdk::SkillCommand, kRobotsPerTeam> c{};
    if (!playing) {
      pass_to_ = passer_ = last_holder_ = 0;
      for (int id = 1; id <= kRobotsPerTeam; ++id) Set(runner, team, id, c[Index(id)]);
      return;
    }
    const int holder = w_.ball.owner == sdk::BallOwner::kOurs ? w_.ball.owner_id : 0;
    const bool they_hold = w_.ball.owner == sdk::BallOwner::kOpponent;
    if (holder != last_holder_) {
      last_holder_ = holder;
      if (holder > 0) {
        grab_point_ = w_.ball.position;
        hold_since_s_ = now_;
        patience_s_ = style_.patience_s * std::uniform_real_distribution<double>(0.7, 1.3)(rng_);
      }
    }
    // A pass ends when somebody holds the ball (but the passer still aiming) or after 3 s.
    if (pass_to_ > 0 && ((holder > 0 && holder != passer_) || they_hold || now_ > pass_until_s_))
      pass_to_ = passer_ = 0;
    if (pass_to_ > 0 && holder == 0 && passer_ > 0) passer_ = -passer_;  // kicked: in flight

    std::array<bool, kRobotsPerTeam> done{};
    const Vec2 ball = w_.ball.position;
    c[0] = {sdk::kSkillDefend, {ball.x, ball.y, 0, 0, 0, 0, 0}};
    done[0] = true;
    if (holder > 0) {
      c[Index(holder)] = holder == 1 ? KeeperWithBall() : HolderCommand(holder);
      done[Index(holder)] = true;
    }
    if (pass_to_ > 0) {
      const sdk::TeamRobot& r = Robot(pass_to_);
      c[Index(pass_to_)] =
          holder == std::abs(passer_) && holder > 0
              ? sdk::SkillCommand{sdk::kSkillMove, {r.pose.x, r.pose.y, 0, ball.x, ball.y, 0, 0}}
              : sdk::SkillCommand{sdk::kSkillReceive, {ball.x, ball.y, 0, 0, 0, 0, 0}};
      done[Index(pass_to_)] = true;
    }
    if (holder > 0)
      Support(c, done);
    else
      Defend(c, done);
    for (int id = 1; id <= kRobotsPerTeam; ++id) Set(runner, team, id, c[Index(id)]);
  }

  int PassReceiver(int id) const override { return std::abs(passer_) == id ? pass_to_ : 0; }

 private:
  static std::size_t Index(int id) { return static_cast<std::size_t>(id - 1); }
  const sdk::TeamRobot& Robot(int id) const { return w_.team[Index(id)]; }
  Vec2 Pos(int id) const { return Robot(id).pose.position(); }

  double NearestOpponent(Vec2 p) const {
    double best = 1e9;
    for (const auto& o : w_.opponents) best = std::min(best, sdk::Distance(o.position, p));
    return best;
  }
  /// How near the line a-b the nearest of ours stands (infinity: nobody between a and b).
  double LaneClearance(Vec2 a, Vec2 b) const {
    double best = 1e9;
    for (const auto& o : w_.opponents) best = std::min(best, LaneDistance(a, b, o.position));
    return best;
  }

  /// The best aim in the goal (centre or either post side) and how clear its lane is.
  std::pair<Vec2, double> ShotAim(Vec2 from) const {
    const Vec2 g = field_.their_goal();
    const double side = field_.goal_width_m / 2 - 0.3;
    std::pair<Vec2, double> best{g, -1};
    for (const double dy : {0.0, side, -side}) {
      const Vec2 t{g.x, g.y + dy};
      const double clear = LaneClearance(from, t);
      if (clear > best.second + 0.05) best = {t, clear};
    }
    return best;
  }

  /// The teammate to pass to (0: none): open lane, free enough, not backwards into our half.
  int BestPass(int from, double* gain_out, double* open_out) const {
    const Vec2 me = Pos(from);
    int best = 0;
    double best_score = -1e9;
    for (int id = 2; id <= kRobotsPerTeam; ++id) {
      if (id == from) continue;
      const Vec2 to = Pos(id);
      const double len = sdk::Distance(me, to);
      if (len < 1.5 || len > 10) continue;
      if (LaneClearance(me, to) < style_.lane_m) continue;
      const double open = NearestOpponent(to);
      if (open < 0.6 * style_.free_m) continue;
      const double gain = to.x - me.x;
      if (gain < -3) continue;
      const double score = 0.5 * gain + std::min(open, 3.0) - 0.1 * len;
      if (score > best_score) {
        best_score = score;
        best = id;
        if (gain_out) *gain_out = gain;
        if (open_out) *open_out = open;
      }
    }
    return best;
  }

  sdk::SkillCommand Pass(int from, int to) {
    pass_to_ = to;
    passer_ = from;
    pass_until_s_ = now_ + 3.0;
    const Vec2 t = Pos(to);
    return {sdk::kSkillKick, {t.x, t.y, 0, 0, 0, 0, 0}};
  }

  sdk::SkillCommand KeeperWithBall() {
    if (const int to = BestPass(1, nullptr, nullptr); to > 0) return Pass(1, to);
    const Vec2 b = w_.ball.position;
    return {sdk::kSkillDefend, {b.x, b.y, 0, 0, 0, 0, 0}};  // it clears
  }

  sdk::SkillCommand HolderCommand(int id) {
    const Vec2 me = Pos(id);
    const Vec2 goal = field_.their_goal();
    const double pressure = NearestOpponent(me);
    const double held = now_ - hold_since_s_;
    const double dribbled = sdk::Distance(me, grab_point_);
    const bool forced = pressure < style_.pressure_m || held > patience_s_ || dribbled > 2.5;
    const auto [aim, clear] = ShotAim(me);
    const sdk::SkillCommand shot{sdk::kSkillKick, {aim.x, aim.y, 1, 0, 0, 0, 0}};
    if (sdk::Distance(me, goal) < style_.shoot_range_m && (clear > 0.4 || forced)) {
      pass_to_ = passer_ = 0;
      return shot;
    }
    if (pass_to_ > 0 && passer_ == id)
      return {sdk::kSkillKick, {Pos(pass_to_).x, Pos(pass_to_).y, 0, 0, 0, 0, 0}};
    double gain = 0, open = 0;
    const int to = BestPass(id, &gain, &open);
    if (to > 0 && (forced || (gain > 2 && open > style_.free_m))) return Pass(id, to);
    if (forced) return shot;  // a long ball at the goal: from our half it is a clearance
    // Dribble on towards the goal, bending away from the nearest of ours when it is close.
    Vec2 dir = goal - me;
    dir = dir * (1.0 / std::max(1e-6, dir.Norm()));
    double nearest = 1e9;
    Vec2 away;
    for (const auto& o : w_.opponents) {
      const double d = sdk::Distance(o.position, me);
      if (d < nearest) {
        nearest = d;
        away = me - o.position;
      }
    }
    if (nearest < 2.5 && away.Norm() > 1e-6) dir = dir + away * (0.6 / away.Norm());
    const Vec2 t = me + dir * (1.0 / std::max(1e-6, dir.Norm()));
    return {sdk::kSkillMove, {t.x, t.y, 1, goal.x, goal.y, 1, 0}};  // slowly, facing the goal
  }

  /// Where field robot `id` stands in the block, for a ball at `ball`; `attack` moves the block
  /// up when the team has the ball.
  Vec2 ZoneSpot(int id, Vec2 ball, bool attack) const {
    const double hl = field_.half_length(), hw = field_.half_width();
    double back = style_.block_x_m + style_.slide * (ball.x - style_.block_x_m * 0.2);
    if (attack) back = ball.x - (style_.press ? 2.5 : 3.5);
    back = std::clamp(back, -hl + 1.8, attack ? hl - 5.0 : std::min(2.0, ball.x + 0.5));
    const double front = std::min(back + style_.line_gap_m, hl - 1.5);
    const bool back_line = id == 2 || id == 3;
    const double width = style_.block_width_m * (attack ? 1.3 : 1.0);
    const double y = (id % 2 == 0 ? -width : width) + 0.3 * ball.y;
    return {back_line ? back : front, std::clamp(y, -hw + 0.5, hw - 0.5)};
  }

  sdk::SkillCommand MoveTo(Vec2 spot) const {
    const Vec2 b = w_.ball.position;
    return {sdk::kSkillMove, {spot.x, spot.y, 0, b.x, b.y, 0, 0}};
  }

  /// Field robots not yet given a command, nearest `p` first.
  std::vector<int> FreeNearest(const std::array<bool, kRobotsPerTeam>& done, Vec2 p) const {
    std::vector<int> ids;
    for (int id = 2; id <= kRobotsPerTeam; ++id)
      if (!done[Index(id)]) ids.push_back(id);
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
      return sdk::Distance(Pos(a), p) < sdk::Distance(Pos(b), p);
    });
    return ids;
  }

  void Support(std::array<sdk::SkillCommand, kRobotsPerTeam>& c,
               std::array<bool, kRobotsPerTeam>& done) const {
    for (int id = 2; id <= kRobotsPerTeam; ++id)
      if (!done[Index(id)]) c[Index(id)] = MoveTo(ZoneSpot(id, w_.ball.position, true));
  }

  void Defend(std::array<sdk::SkillCommand, kRobotsPerTeam>& c,
              std::array<bool, kRobotsPerTeam>& done) const {
    const Vec2 ball = w_.ball.position;
    const sdk::SkillCommand attack{sdk::kSkillAttack, {ball.x, ball.y, 0, 0, 0, 0, 0}};
    std::vector<int> near = FreeNearest(done, ball);
    const std::size_t chasers = style_.press ? 2 : 1;
    for (std::size_t k = 0; k < near.size() && k < chasers; ++k) {
      c[Index(near[k])] = attack;
      done[Index(near[k])] = true;
    }
    if (style_.press) {
      // Stand in the lanes from the ball to our field robots nearest it (not the holder).
      std::vector<Vec2> targets;
      for (std::size_t o = 1; o < w_.opponents.size(); ++o) {  // index 0 is our keeper (id 1)
        const Vec2 p = w_.opponents[o].position;
        if (sdk::Distance(p, ball) > 0.6) targets.push_back(p);
      }
      std::stable_sort(targets.begin(), targets.end(), [&](Vec2 a, Vec2 b) {
        return sdk::Distance(a, ball) < sdk::Distance(b, ball);
      });
      for (const Vec2& t : targets) {
        const std::vector<int> free = FreeNearest(done, t);
        if (free.empty()) break;
        c[Index(free[0])] = {sdk::kSkillCover,
                             {ball.x, ball.y, t.x, t.y, style_.mark_fraction, 0, 0}};
        done[Index(free[0])] = true;
      }
    }
    for (int id = 2; id <= kRobotsPerTeam; ++id)
      if (!done[Index(id)]) c[Index(id)] = MoveTo(ZoneSpot(id, ball, false));
  }

  std::mt19937 rng_;
  Style style_;
  sdk::World w_;
  sdk::Field field_;
  double now_ = 0;
  int last_holder_ = 0;
  Vec2 grab_point_;
  double hold_since_s_ = 0;
  double patience_s_ = 1;
  int pass_to_ = 0;
  int passer_ = 0;  ///< negative once the pass is in flight
  double pass_until_s_ = 0;
};

}  // namespace

std::unique_ptr<OpponentTeam> MakeOpponentTeam(OpponentKind kind, std::uint32_t seed) {
  switch (kind) {
    case OpponentKind::kPbs:
      throw Error("opponent: 'pbs' is a strategy, not a yardstick team");
    case OpponentKind::kBallChaser:
    case OpponentKind::kStatic:
      return std::make_unique<Baseline>(kind);
    case OpponentKind::kZone:
      return std::make_unique<RuleTeam>(false, seed);
    case OpponentKind::kPress:
      return std::make_unique<RuleTeam>(true, seed);
  }
  throw Error("opponent: unknown kind");
}

std::optional<OpponentKind> OpponentKindFromName(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<OpponentKind>(i);
  return std::nullopt;
}

std::vector<std::string> OpponentKindNames() {
  return {kNames.begin(), kNames.end()};
}

}  // namespace pbs::sim
