#include "pbs/core/strategy.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/hungarian.h"
#include "pbs/core/map_export.h"
#include "pbs/core/play.h"
#include "pbs/core/play_json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "pbs/sdk/skill.h"

namespace pbs {
namespace {

using Clock = std::chrono::steady_clock;

double Micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

constexpr std::array<const char*, 8> kSkillPlugins = {"stop",    "move",  "attack", "kick",
                                                      "receive", "cover", "defend", "control"};

}  // namespace

struct Strategy::Impl {
  struct SkillInUse {
    std::shared_ptr<const sdk::Skill> plugin;
    sdk::Params params;
  };
  std::array<SkillInUse, 8> skills;

  // Player-leaf weights in the engine's map order, rebuilt when the player tree is reloaded.
  std::uint64_t weights_serial = 0;
  std::vector<MapWeights> leaf_weights;

  TreeMemory game_memory;
  std::map<int, TreeMemory> player_memory;  // by robot id
  std::map<int, sdk::Vec2> grab_points;     // by robot id, while it holds the ball
  std::vector<int> covering;                // per team index, last tick's covered opponent
  int slow_robot_id = -1;
  bool restart_unplayed = false;
  int restart_first_owner = -1;

  Hungarian hungarian;
  std::vector<double> cost;
  std::vector<const TreeLeaf*> states;
  std::vector<int> skill_of;  // per team index
  std::vector<sdk::RobotAnchors> anchors;
  std::vector<RobotMapInput> map_inputs;
  std::vector<int> map_robot;  // per map input: team index
  std::vector<int> zone_of;    // per team index: zone index or -1

  // MapOf(): the weights of an overriding state, and whether the engine's results are the
  // override's rather than the tick's.
  MapWeights override_weights;
  bool maps_overridden = false;
};

Strategy::Strategy(const StrategyConfig& config, PluginHost& host)
    : config_(config), host_(host), tick_(config.tick), impl_(std::make_unique<Impl>()) {
  play_ = std::make_unique<PlayGenerator>(CreatePlayFormulas(host, config));
  maps_ = std::make_unique<HeatMapEngine>(config.field, config.cell_m, config.target_tolerance);
  LoadBaseMaps(host, config, *maps_);
  std::vector<std::string> map_names;
  for (int i = 0; i < maps_->map_count(); ++i) map_names.push_back(maps_->name(i));
  TreeOptions options{&host, map_names, &config.plugin_params};
  const std::string trees_dir = ShareDir() + "/trees/";
  game_tree_ = std::make_unique<TreeSource>(
      config.game_tree.empty() ? trees_dir + "game.json" : config.game_tree, TreeKind::kGame,
      options);
  player_tree_ = std::make_unique<TreeSource>(
      config.player_tree.empty() ? trees_dir + "player.json" : config.player_tree,
      TreeKind::kPlayer, options);
  formations_ = config.formations.empty() ? DefaultFormations()
                                          : LoadFormations(config.formations, config.field);
  for (std::size_t i = 0; i < kSkillPlugins.size(); ++i) {
    const std::string name = kSkillPlugins[i];
    host.Require(name, sdk::PluginKind::kSkill,
                 config.file.empty() ? "(built-in config)" : config.file, "/plugins");
    impl_->skills[i] = {host.Create<sdk::Skill>(name),
                        host.ResolveParams(name, config.OverridesFor(name))};
    if (impl_->skills[i].plugin->Id() != static_cast<int>(i))
      throw Error("plugin '" + name + "' says it is skill " +
                  std::to_string(impl_->skills[i].plugin->Id()) + ", Table 4 makes it skill " +
                  std::to_string(i));
  }
}

Strategy::~Strategy() = default;

void Strategy::Reset() {
  fusion_.Reset();
  game_ = GameStateMachine();
  Impl& im = *impl_;
  im.game_memory.Reset();
  im.player_memory.clear();
  im.grab_points.clear();
  im.covering.clear();
  im.slow_robot_id = -1;
  im.restart_unplayed = false;
  im.restart_first_owner = -1;
}

void Strategy::RestoreTickMaps() {
  Impl& im = *impl_;
  if (!im.maps_overridden) return;
  if (!im.map_inputs.empty()) maps_->Compute(decision_.world, im.map_inputs);
  im.maps_overridden = false;
}

bool Strategy::MapOf(int robot_id, const std::string& state, MapSnapshot& out) {
  Impl& im = *impl_;
  const TreeLeaf* leaf = nullptr;
  std::shared_ptr<const Tree> tree;
  if (!state.empty()) {
    tree = player_tree_->tree();
    leaf = tree->FindLeaf(state);
    if (!leaf) {
      std::vector<std::string> names;
      for (const auto& l : tree->leaves()) names.push_back(l.name);
      throw Error(player_tree_->path() + ": unknown player state '" + state + "'" +
                  DidYouMean(state, names));
    }
  }
  std::size_t k = 0;
  while (k < im.map_inputs.size() &&
         decision_.robots[static_cast<std::size_t>(im.map_robot[k])].id != robot_id)
    ++k;
  if (k == im.map_inputs.size()) return false;
  const std::size_t cells = static_cast<std::size_t>(maps_->grid().size());
  out.grid = maps_->grid();
  if (!leaf) {
    RestoreTickMaps();
    const RobotDecision& r = decision_.robots[static_cast<std::size_t>(im.map_robot[k])];
    const float* values = maps_->final_map(static_cast<int>(k));
    out.values.assign(values, values + cells);
    out.has_target = r.has_target;
    out.target = r.target;
    out.player_state = r.player_state;
    return true;
  }
  // The leaf's weights are in the tree's base-map order, which is the engine's (the trees are
  // loaded with the engine's names).
  im.override_weights =
      MapWeights(std::vector<float>(leaf->map_weights.begin(), leaf->map_weights.end()));
  const RobotMapInput input{im.map_inputs[k].robot_index, &im.override_weights,
                            im.map_inputs[k].anchors};
  im.maps_overridden = true;  // from here the engine holds the override's results
  maps_->Compute(decision_.world, std::span<const RobotMapInput>(&input, 1));
  const float* values = maps_->final_map(0);
  out.values.assign(values, values + cells);
  const TargetResult& tr = maps_->target(0);
  out.has_target = tr.found;
  out.target = tr.target;
  out.player_state = leaf->name;
  return true;
}

void Strategy::WriteMaps(const std::string& dir, bool detail) {
  Impl& im = *impl_;
  RestoreTickMaps();
  std::vector<float> contribution;
  for (std::size_t k = 0; k < im.map_inputs.size(); ++k) {
    const RobotDecision& r = decision_.robots[static_cast<std::size_t>(im.map_robot[k])];
    MapExportInfo info;
    info.robot_id = r.id;
    info.player_state = r.player_state;
    info.has_target = r.has_target;
    info.target = r.target;
    const std::string stem = "robot-" + std::to_string(r.id);
    WriteMapFiles(dir, stem, maps_->grid(), maps_->final_map(static_cast<int>(k)), info);
    if (!detail) continue;
    for (int m = 0; m < maps_->map_count(); ++m) {
      const float w = (*im.map_inputs[k].weights)[static_cast<std::size_t>(m)];
      if (w == 0) continue;
      maps_->Contribution(decision_.world, im.map_inputs[k], m, contribution);
      MapExportInfo part = info;
      part.map = maps_->name(m);
      part.weight = w;
      WriteMapFiles(dir, stem + "-" + maps_->name(m), maps_->grid(), contribution.data(), part);
    }
  }
}

std::string Strategy::ReloadTreesIfChanged() {
  std::string error;
  for (TreeSource* t : {game_tree_.get(), player_tree_.get()}) {
    const TreeReload r = t->ReloadIfChanged();
    if (!r.ok) error += (error.empty() ? "" : "; ") + r.error;
  }
  return error;
}

const Decision& Strategy::Tick(const TickInput& input) {
  const auto t0 = Clock::now();
  for (const auto& r : input.refbox) game_.Apply(r.command, r.team, input.time_s);
  const FusedWorld& fused = fusion_.Update(input.reports, input.time_s);
  const auto t1 = Clock::now();
  sdk::World world = fused.world;
  world.game = game_.AsGameState();
  decision_.ball_outliers = fused.ball_outliers;
  DecideFused(world, fused.history);
  decision_.timing.fusion = Micros(t0, t1);
  decision_.timing.total = Micros(t0, Clock::now());
  return decision_;
}

const Decision& Strategy::Decide(const sdk::World& world, bool apply_world_refbox) {
  const auto t0 = Clock::now();
  if (apply_world_refbox) {
    // A situation states the RefBox's last command: replay it onto the machine (a set piece
    // then START plays; the set piece alone waits).
    if (world.game.command != game_.last_command() || world.game.team != game_.last_team())
      game_.Apply(world.game.command, world.game.team, world.time_s);
  }
  decision_.ball_outliers.clear();
  sdk::BallHistory history;
  if (world.ball.owner != sdk::BallOwner::kNone) {
    history.last_owned_s = world.time_s;
    history.last_owner = world.ball.owner;
  }
  DecideFused(world, history);
  decision_.timing.fusion = 0;
  decision_.timing.total = Micros(t0, Clock::now());
  return decision_;
}

void Strategy::DecideFused(const sdk::World& world_in, const sdk::BallHistory& history_in) {
  Impl& im = *impl_;
  Decision& d = decision_;
  d.time_s = world_in.time_s;
  d.world = world_in;
  const sdk::World& world = d.world;
  const int n = static_cast<int>(world.team.size());
  d.phase = game_.phase();
  d.robots.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    RobotDecision& r = d.robots[static_cast<std::size_t>(i)];
    r = RobotDecision{};
    r.id = world.team[static_cast<std::size_t>(i)].id;
    r.ball_outlier =
        std::find(d.ball_outliers.begin(), d.ball_outliers.end(), r.id) != d.ball_outliers.end();
  }

  // Possession bookkeeping: where each holder grabbed the ball, and our unplayed restart.
  for (auto it = im.grab_points.begin(); it != im.grab_points.end();)
    it = (world.ball.owner == sdk::BallOwner::kOurs && world.ball.owner_id == it->first)
             ? std::next(it)
             : im.grab_points.erase(it);
  if (world.ball.owner == sdk::BallOwner::kOurs && !im.grab_points.count(world.ball.owner_id))
    im.grab_points[world.ball.owner_id] = world.ball.position;
  if (d.phase == GamePhase::kSetPiece && game_.set_piece_team() == sdk::TeamSide::kOurs &&
      game_.set_piece() != sdk::RefboxCommand::kPenalty) {
    im.restart_unplayed = true;
    im.restart_first_owner = -1;
  }
  if (im.restart_unplayed && d.phase == GamePhase::kPlaying) {
    if (world.ball.owner == sdk::BallOwner::kOpponent) im.restart_unplayed = false;
    if (world.ball.owner == sdk::BallOwner::kOurs) {
      if (im.restart_first_owner < 0) im.restart_first_owner = world.ball.owner_id;
      if (world.ball.owner_id != im.restart_first_owner) im.restart_unplayed = false;
    }
  }
  sdk::BallHistory history = history_in;
  history.restart_unplayed = im.restart_unplayed;

  // Play.
  auto t = Clock::now();
  d.play = play_->Generate(world, config_.field);
  auto t_next = Clock::now();
  d.timing.play = Micros(t, t_next);
  t = t_next;

  const bool stopped = d.phase == GamePhase::kStopped || d.phase == GamePhase::kEnded || n == 0;

  // Trees.
  std::shared_ptr<const Tree> game_tree = game_tree_->tree();
  std::shared_ptr<const Tree> player_tree = player_tree_->tree();
  im.covering.resize(static_cast<std::size_t>(n), -1);
  sdk::ConditionContext ctx;
  ctx.world = &world;
  ctx.field = &config_.field;
  ctx.play = &d.play;
  ctx.history = &history;
  ctx.time_s = world.time_s;
  ctx.covering = &im.covering;
  const TreeLeaf& game_leaf = game_tree->Evaluate(ctx, im.game_memory);
  d.game_leaf = game_leaf.name;
  d.game_path = game_leaf.path;
  d.game_skills = game_leaf.skills;
  im.states.assign(static_cast<std::size_t>(n), nullptr);
  for (int i = 0; i < n; ++i) {
    if (world.team[static_cast<std::size_t>(i)].goalkeeper) continue;
    ctx.robot_index = i;
    const TreeLeaf& leaf =
        player_tree->Evaluate(ctx, im.player_memory[world.team[static_cast<std::size_t>(i)].id]);
    im.states[static_cast<std::size_t>(i)] = &leaf;
    d.robots[static_cast<std::size_t>(i)].player_state = leaf.name;
    d.robots[static_cast<std::size_t>(i)].player_path = leaf.path;
  }
  for (auto it = im.player_memory.begin(); it != im.player_memory.end();)
    it = world.IndexOf(it->first) < 0 ? im.player_memory.erase(it) : std::next(it);
  t_next = Clock::now();
  d.timing.trees = Micros(t, t_next);
  t = t_next;

  // Skills by role (7.10).
  std::vector<int>& skill = im.skill_of;
  skill.assign(static_cast<std::size_t>(n), -1);
  int counts[8] = {};
  for (int id : game_leaf.skill_ids)
    if (id >= 0 && id < 8) ++counts[id];
  const sdk::Vec2 ball = world.ball.position;
  auto field_robot = [&](int i) { return !world.team[static_cast<std::size_t>(i)].goalkeeper; };
  auto nearest_free_to = [&](sdk::Vec2 p) {
    int best = -1;
    double best_d = 0;
    for (int i = 0; i < n; ++i) {
      if (!field_robot(i) || skill[static_cast<std::size_t>(i)] >= 0) continue;
      const double dist = sdk::Distance(world.team[static_cast<std::size_t>(i)].pose.position(), p);
      if (best < 0 || dist < best_d) {
        best = i;
        best_d = dist;
      }
    }
    return best;
  };
  for (int i = 0; i < n; ++i)
    if (!field_robot(i)) {
      skill[static_cast<std::size_t>(i)] = sdk::kSkillDefend;  // the goalkeeper always defends
      if (counts[sdk::kSkillDefend] > 0) --counts[sdk::kSkillDefend];
    }
  counts[sdk::kSkillDefend] = 0;  // nobody else defends the goal
  // The opponent has the ball: the nearest field robot presses it even when the leaf only
  // lists Covers (7.10.2).
  if (world.ball.owner == sdk::BallOwner::kOpponent && counts[sdk::kSkillAttack] == 0 &&
      counts[sdk::kSkillCover] > 0) {
    --counts[sdk::kSkillCover];
    ++counts[sdk::kSkillAttack];
  }
  const int holder = d.play.holder;
  if (counts[sdk::kSkillKick] > 0 && holder >= 0 && field_robot(holder) &&
      skill[static_cast<std::size_t>(holder)] < 0) {
    skill[static_cast<std::size_t>(holder)] = sdk::kSkillKick;
    --counts[sdk::kSkillKick];
  }
  // A Kick along the play is a pass when its next node is a robot: that robot receives it, even
  // when the leaf (a Shoot leaf, say) listed a Move for it.
  if (holder >= 0 && skill[static_cast<std::size_t>(holder)] == sdk::kSkillKick &&
      counts[sdk::kSkillReceive] == 0 && counts[sdk::kSkillMove] > 0 && d.play.path.size() > 2 &&
      d.play.path[1] != sdk::kGoalNode) {
    --counts[sdk::kSkillMove];
    ++counts[sdk::kSkillReceive];
  }
  if (counts[sdk::kSkillReceive] > 0) {
    int receiver = -1;
    if (d.play.path.size() > 2 && d.play.path[1] != sdk::kGoalNode)
      receiver = d.play.path[1];
    else if (history.receiver >= 0 && history.receiver < n)
      receiver = history.receiver;
    if (receiver < 0) receiver = nearest_free_to(ball);
    if (receiver >= 0 && field_robot(receiver) && skill[static_cast<std::size_t>(receiver)] < 0) {
      skill[static_cast<std::size_t>(receiver)] = sdk::kSkillReceive;
      --counts[sdk::kSkillReceive];
    }
  }
  while (counts[sdk::kSkillAttack] > 0) {
    const int a = nearest_free_to(ball);
    if (a < 0) break;
    skill[static_cast<std::size_t>(a)] = sdk::kSkillAttack;
    --counts[sdk::kSkillAttack];
  }
  // Covers: the most dangerous opponents (nearest our goal, not the one our attacker presses)
  // go to the free field robots by the Hungarian algorithm on distance (7.10.2).
  std::fill(im.covering.begin(), im.covering.end(), -1);
  if (counts[sdk::kSkillCover] > 0 && !world.opponents.empty()) {
    std::vector<int> threats;
    int pressed = -1;
    double pressed_d = 1e9;
    for (std::size_t o = 0; o < world.opponents.size(); ++o) {
      const double dist = sdk::Distance(world.opponents[o].position, ball);
      if (world.ball.owner == sdk::BallOwner::kOpponent && dist < pressed_d) {
        pressed_d = dist;
        pressed = static_cast<int>(o);
      }
    }
    for (std::size_t o = 0; o < world.opponents.size(); ++o)
      if (static_cast<int>(o) != pressed) threats.push_back(static_cast<int>(o));
    std::stable_sort(threats.begin(), threats.end(), [&](int a, int b) {
      return sdk::Distance(world.opponents[static_cast<std::size_t>(a)].position,
                           config_.field.our_goal()) <
             sdk::Distance(world.opponents[static_cast<std::size_t>(b)].position,
                           config_.field.our_goal());
    });
    if (static_cast<int>(threats.size()) > counts[sdk::kSkillCover])
      threats.resize(static_cast<std::size_t>(counts[sdk::kSkillCover]));
    std::vector<int> free_robots;
    for (int i = 0; i < n; ++i)
      if (field_robot(i) && skill[static_cast<std::size_t>(i)] < 0) free_robots.push_back(i);
    if (!threats.empty() && !free_robots.empty()) {
      const int rows = static_cast<int>(free_robots.size()),
                cols = static_cast<int>(threats.size());
      im.cost.assign(static_cast<std::size_t>(rows * cols), 0.0);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          im.cost[static_cast<std::size_t>(r * cols + c)] = sdk::Distance(
              world.team[static_cast<std::size_t>(free_robots[static_cast<std::size_t>(r)])]
                  .pose.position(),
              world.opponents[static_cast<std::size_t>(threats[static_cast<std::size_t>(c)])]
                  .position);
      const std::vector<int>& a = im.hungarian.Solve(im.cost, rows, cols);
      for (int r = 0; r < rows; ++r) {
        if (a[static_cast<std::size_t>(r)] < 0) continue;
        const int i = free_robots[static_cast<std::size_t>(r)];
        skill[static_cast<std::size_t>(i)] = sdk::kSkillCover;
        im.covering[static_cast<std::size_t>(i)] =
            threats[static_cast<std::size_t>(a[static_cast<std::size_t>(r)])];
        d.robots[static_cast<std::size_t>(i)].cover_opponent =
            im.covering[static_cast<std::size_t>(i)];
      }
    }
  }
  for (int i = 0; i < n; ++i)
    if (skill[static_cast<std::size_t>(i)] < 0)
      skill[static_cast<std::size_t>(i)] = sdk::kSkillMove;

  // RefBox situations (7.11).
  const bool set_piece = d.phase == GamePhase::kSetPiece;
  int taker = -1;
  if (set_piece) {
    for (int i = 0; i < n; ++i) {
      int& s = skill[static_cast<std::size_t>(i)];
      if (s == sdk::kSkillAttack || s == sdk::kSkillKick || s == sdk::kSkillReceive ||
          s == sdk::kSkillCover) {
        s = sdk::kSkillMove;
        d.robots[static_cast<std::size_t>(i)].cover_opponent = -1;
        im.covering[static_cast<std::size_t>(i)] = -1;
      }
    }
    if (game_.set_piece_team() == sdk::TeamSide::kOurs) {
      for (int i = 0; i < n; ++i)
        skill[static_cast<std::size_t>(i)] =
            field_robot(i) ? -1 : skill[static_cast<std::size_t>(i)];
      taker = nearest_free_to(ball);
      for (int i = 0; i < n; ++i)
        if (skill[static_cast<std::size_t>(i)] < 0)
          skill[static_cast<std::size_t>(i)] = sdk::kSkillMove;
    }
  }
  if (stopped) std::fill(skill.begin(), skill.end(), static_cast<int>(sdk::kSkillStop));
  const bool parked = d.phase == GamePhase::kParked;
  if (parked) std::fill(skill.begin(), skill.end(), static_cast<int>(sdk::kSkillMove));

  // Zones for the field robots (7.9.1): offensive formation when we have the ball.
  const Formation& formation = (world.ball.owner == sdk::BallOwner::kOurs)
                                   ? formations_.Offensive()
                                   : formations_.Defensive();
  im.zone_of.assign(static_cast<std::size_t>(n), -1);
  {
    std::vector<int> field;
    for (int i = 0; i < n; ++i)
      if (field_robot(i)) field.push_back(i);
    const int rows = static_cast<int>(field.size()),
              cols = static_cast<int>(formation.zones.size());
    if (rows > 0 && cols > 0) {
      im.cost.assign(static_cast<std::size_t>(rows * cols), 0.0);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          im.cost[static_cast<std::size_t>(r * cols + c)] =
              sdk::Distance(world.team[static_cast<std::size_t>(field[static_cast<std::size_t>(r)])]
                                .pose.position(),
                            formation.zones[static_cast<std::size_t>(c)].centre);
      const std::vector<int>& a = im.hungarian.Solve(im.cost, rows, cols);
      for (int r = 0; r < rows; ++r)
        if (a[static_cast<std::size_t>(r)] >= 0) {
          const int i = field[static_cast<std::size_t>(r)];
          im.zone_of[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(r)];
          d.robots[static_cast<std::size_t>(i)].zone =
              formation.zones[static_cast<std::size_t>(a[static_cast<std::size_t>(r)])].name;
        }
    }
  }
  t_next = Clock::now();
  d.timing.assignment = Micros(t, t_next);
  t = t_next;

  // Heat maps and targets for every field robot (7.9).
  if (im.weights_serial != player_tree->serial()) {
    im.leaf_weights.clear();
    for (const auto& leaf : player_tree->leaves()) {
      std::vector<float> w(leaf.map_weights.begin(), leaf.map_weights.end());
      im.leaf_weights.emplace_back(std::move(w));
    }
    im.weights_serial = player_tree->serial();
  }
  im.anchors.assign(static_cast<std::size_t>(n), sdk::RobotAnchors{});
  im.maps_overridden = false;  // this tick composes its own maps (or has none)
  im.map_inputs.clear();
  im.map_robot.clear();
  if (!stopped && !parked) {
    for (int i = 0; i < n; ++i) {
      const TreeLeaf* state = im.states[static_cast<std::size_t>(i)];
      if (!state) continue;
      sdk::RobotAnchors& a = im.anchors[static_cast<std::size_t>(i)];
      const int pos = d.play.PathPosition(i);
      if (pos == 0 && d.play.path.size() > 1 && d.play.path[1] != sdk::kGoalNode) {
        a.has_pass_partner = true;
        a.pass_partner = world.team[static_cast<std::size_t>(d.play.path[1])].pose.position();
      } else if (pos > 0) {
        a.has_pass_partner = true;
        a.pass_partner =
            world.team[static_cast<std::size_t>(d.play.path[static_cast<std::size_t>(pos - 1)])]
                .pose.position();
      } else if (holder >= 0 && holder != i) {
        a.has_pass_partner = true;
        a.pass_partner = world.team[static_cast<std::size_t>(holder)].pose.position();
      }
      if (im.zone_of[static_cast<std::size_t>(i)] >= 0) {
        a.has_zone = true;
        a.zone = formation.zones[static_cast<std::size_t>(im.zone_of[static_cast<std::size_t>(i)])]
                     .centre;
      }
      if (auto g = im.grab_points.find(world.team[static_cast<std::size_t>(i)].id);
          g != im.grab_points.end()) {
        a.has_grab_point = true;
        a.grab_point = g->second;
      }
      const std::size_t leaf_index = static_cast<std::size_t>(state - player_tree->leaves().data());
      im.map_inputs.push_back({i, &im.leaf_weights[leaf_index], &a});
      im.map_robot.push_back(i);
    }
    maps_->Compute(world, im.map_inputs);
    for (std::size_t k = 0; k < im.map_inputs.size(); ++k) {
      const TargetResult& tr = maps_->target(static_cast<int>(k));
      RobotDecision& r = d.robots[static_cast<std::size_t>(im.map_robot[k])];
      r.has_target = tr.found;
      r.target = tr.target;
    }
  }
  t_next = Clock::now();
  d.timing.maps = Micros(t, t_next);
  t = t_next;

  // Set-piece and park constraints on the targets.
  for (int i = 0; i < n; ++i) {
    RobotDecision& r = d.robots[static_cast<std::size_t>(i)];
    if (parked) {
      // Park in id order along our half's side line, just outside it.
      int rank = 0;
      for (int j = 0; j < n; ++j)
        if (world.team[static_cast<std::size_t>(j)].id < r.id) ++rank;
      r.has_target = true;
      r.target = {-1.0 - 1.2 * rank, -config_.field.half_width() - tick_.park_margin_m};
      continue;
    }
    if (!set_piece || !field_robot(i)) continue;
    if (i == taker) {
      // Wait behind the ball on the line to the opponent goal.
      sdk::Vec2 back = ball - config_.field.their_goal();
      const double len = back.Norm();
      r.has_target = true;
      r.target = len > 1e-6 ? ball + back * (tick_.taker_distance_m / len) : ball;
      continue;
    }
    if (!r.has_target) {
      r.has_target = true;
      r.target = world.team[static_cast<std::size_t>(i)].pose.position();
    }
    // Their restart (or a drop ball): keep the distance the rules ask from the ball. At a
    // kick-off everybody stays in our half and, but for our taker, outside the centre circle.
    const bool kickoff = game_.set_piece() == sdk::RefboxCommand::kKickoff;
    double keep =
        game_.set_piece_team() != sdk::TeamSide::kOurs ? game_params_.set_piece_distance_m : 0.0;
    if (kickoff) keep = std::max(keep, config_.field.centre_circle_radius_m);
    const double max_x = kickoff ? -0.3 : 1e9;
    sdk::Vec2 t = r.target;
    t.x = std::min(t.x, max_x);
    sdk::Vec2 off = t - ball;
    if (off.Norm() < keep) {
      if (off.Norm() < 1e-6) off = world.team[static_cast<std::size_t>(i)].pose.position() - ball;
      if (off.Norm() < 1e-6) off = {-1, 0};
      t = ball + off * (keep / off.Norm());
      if (t.x > max_x) {
        // Pushed over the half-way line: slide along it to the circle's edge instead.
        t.x = max_x;
        const double dy = std::sqrt(std::max(0.0, keep * keep - (t.x - ball.x) * (t.x - ball.x)));
        t.y = ball.y + (t.y >= ball.y ? dy : -dy);
      }
    }
    r.target = t;
  }

  // The slow approach of our restart's first Attack (7.11): it stays with that robot while it
  // attacks.
  if (game_.slow_attack_pending()) {
    for (int i = 0; i < n; ++i)
      if (skill[static_cast<std::size_t>(i)] == sdk::kSkillAttack) {
        im.slow_robot_id = world.team[static_cast<std::size_t>(i)].id;
        game_.ConsumeSlowAttack();
        break;
      }
  }
  if (im.slow_robot_id >= 0) {
    const int i = world.IndexOf(im.slow_robot_id);
    if (i < 0 || skill[static_cast<std::size_t>(i)] != sdk::kSkillAttack) im.slow_robot_id = -1;
  }

  // Arguments (7.10.3).
  const std::vector<std::string>& names = SkillNames();
  for (int i = 0; i < n; ++i) {
    RobotDecision& r = d.robots[static_cast<std::size_t>(i)];
    const int id = skill[static_cast<std::size_t>(i)];
    sdk::SkillContext sc;
    sc.world = &world;
    sc.field = &config_.field;
    sc.play = &d.play;
    sc.robot_index = i;
    sc.has_target = r.has_target;
    sc.target = r.target;
    r.slow_approach = id == sdk::kSkillAttack && r.id == im.slow_robot_id;
    sc.slow_approach = r.slow_approach;
    if (id == sdk::kSkillCover && r.cover_opponent >= 0) {
      sc.has_cover = true;
      sc.cover_a = config_.field.our_goal();
      sc.cover_b = world.opponents[static_cast<std::size_t>(r.cover_opponent)].position;
      sc.aggressiveness = tick_.cover_aggressiveness;
    }
    r.command = sdk::SkillCommand{};
    r.command.skill_id = id;
    const Impl::SkillInUse& use = im.skills[static_cast<std::size_t>(id)];
    use.plugin->Arguments(sc, use.params, r.command);
    r.command.skill_id = id;
    r.skill = names[static_cast<std::size_t>(id)];
    if (id == sdk::kSkillKick) {
      const bool shot = r.command.args[2] != 0;
      int receiver = -1;
      const int pos = d.play.PathPosition(i);
      if (!shot && pos >= 0 && pos + 1 < static_cast<int>(d.play.path.size()))
        receiver =
            world.team[static_cast<std::size_t>(d.play.path[static_cast<std::size_t>(pos + 1)])].id;
      fusion_.NoteKickCommand(r.id, {r.command.args[0], r.command.args[1]}, shot, receiver);
    }
  }
}

std::vector<RobotCommand> Strategy::Commands() const {
  std::vector<RobotCommand> out;
  for (const auto& r : decision_.robots) {
    RobotCommand c;
    c.robot_id = r.id;
    c.command = r.command;
    out.push_back(c);
  }
  return out;
}

Json DecisionToJson(const Decision& d, Strategy& strategy, bool explain) {
  Json j;
  j["time"] = d.time_s;
  j["phase"] = ToString(d.phase);
  j["refbox"] = {{"command", ToString(d.world.game.command)},
                 {"team", ToString(d.world.game.team)}};
  AddPlayToDecision(strategy.play_generator(), d.world, explain, j);
  j["game_tree"] = {{"leaf", d.game_leaf}, {"path", d.game_path}, {"skills", d.game_skills}};
  Json robots = Json::array();
  Json cover = Json::array();
  for (const auto& r : d.robots) {
    Json rj{{"id", r.id},
            {"player_state", r.player_state.empty() ? Json(nullptr) : Json(r.player_state)},
            {"player_path", r.player_path},
            {"skill", r.skill},
            {"skill_id", r.command.skill_id},
            {"args", r.command.args},
            {"target", r.has_target ? Json::array({r.target.x, r.target.y}) : Json(nullptr)},
            {"zone", r.zone.empty() ? Json(nullptr) : Json(r.zone)}};
    if (r.slow_approach) rj["slow_approach"] = true;
    if (r.ball_outlier) rj["ball_outlier"] = true;
    robots.push_back(rj);
    if (r.cover_opponent >= 0) cover.push_back({{"robot", r.id}, {"opponent", r.cover_opponent}});
  }
  j["robots"] = robots;
  j["cover"] = cover;
  j["world"] = SituationToJson(d.world);
  j["timing_us"] = {{"fusion", d.timing.fusion},         {"play", d.timing.play},
                    {"trees", d.timing.trees},           {"maps", d.timing.maps},
                    {"assignment", d.timing.assignment}, {"total", d.timing.total}};
  return j;
}

}  // namespace pbs
