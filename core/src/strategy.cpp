#include "pbs/core/strategy.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/map_export.h"
#include "pbs/core/play.h"
#include "pbs/core/play_json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/tick_stages.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "pbs/sdk/skill.h"

namespace pbs {
namespace {

using Clock = std::chrono::steady_clock;

double Micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

/// Sets `stage` to the time since `since` and returns now.
Clock::time_point Lap(Clock::time_point since, double& stage) {
  const Clock::time_point now = Clock::now();
  stage = Micros(since, now);
  return now;
}

}  // namespace

struct Strategy::Impl {
  tick::Memory memory;
  tick::Work work;

  // MapOf(): the weights of an overriding state, and whether the engine's results are the
  // override's rather than the tick's.
  MapWeights override_weights;
  bool maps_overridden = false;
};

Strategy::Strategy(const StrategyConfig& config, PluginHost& host)
    : config_(config), host_(host), tick_(config.tick), impl_(std::make_unique<Impl>()) {
  play_ = std::make_unique<PlayGenerator>(CreatePlayFormulas(host, config));
  play_->SetFaults(&faults_);
  play_->set_goalkeeper_receives(tick_.goalkeeper_receives);
  opponent_play_ = std::make_unique<PlayGenerator>(play_->formulas());
  opponent_play_->SetFaults(&faults_);  // their play calls the same formula plugins
  maps_ = std::make_unique<HeatMapEngine>(config.field, config.cell_m, config.target_tolerance);
  maps_->SetFaults(&faults_);
  LoadBaseMaps(host, config, *maps_);
  skills_ = SkillRegistry::Load(host, config_);
  for (const sdk::SkillRole role : {sdk::SkillRole::kHalt, sdk::SkillRole::kAnyRobot})
    if (!skills_->First(role))
      throw Error(std::string("no skill plugin with the role '") + sdk::ToString(role) +
                  "' (the tick needs one: " + (role == sdk::SkillRole::kHalt ? "Stop" : "Move") +
                  " among the built-ins)");
  std::vector<std::string> map_names;
  for (int i = 0; i < maps_->map_count(); ++i) map_names.push_back(maps_->name(i));
  TreeOptions options{&host, map_names, &config.plugin_params, skills_, &faults_};
  const std::string trees_dir = ShareDir() + "/trees/";
  game_tree_ = std::make_unique<TreeSource>(
      config.game_tree.empty() ? trees_dir + "game.json" : config.game_tree, TreeKind::kGame,
      options);
  player_tree_ = std::make_unique<TreeSource>(
      config.player_tree.empty() ? trees_dir + "player.json" : config.player_tree,
      TreeKind::kPlayer, options);
  formations_ = config.formations.empty() ? DefaultFormations()
                                          : LoadFormations(config.formations, config.field);
  // Every player state's static sums now, not in the tick that first meets the state (1-2 ms
  // at a kickoff, where several states appear at once); again when the tree is reloaded.
  maps_->PrepareWeights(tick::LeafMapWeights(*player_tree_->tree()));
}

Strategy::~Strategy() = default;

void Strategy::Reset() {
  fusion_.Reset();
  game_ = GameStateMachine();
  impl_->memory = tick::Memory{};
}

void Strategy::RestoreTickMaps() {
  Impl& im = *impl_;
  if (!im.maps_overridden) return;
  if (!im.work.map_inputs.empty()) maps_->Compute(decision_.world, im.work.map_inputs);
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
  const std::vector<RobotMapInput>& inputs = im.work.map_inputs;
  std::size_t k = 0;
  while (k < inputs.size() && decision_.robot(im.work.map_robot[k]).id != robot_id) ++k;
  if (k == inputs.size()) return false;
  const std::size_t cells = static_cast<std::size_t>(maps_->grid().size());
  out.grid = maps_->grid();
  if (!leaf) {
    RestoreTickMaps();
    const RobotDecision& r = decision_.robot(im.work.map_robot[k]);
    const float* values = maps_->final_map(static_cast<int>(k));
    out.values.assign(values, values + cells);
    out.has_target = r.has_target;
    out.target = r.target;
    out.player_state = r.player_state;
    return true;
  }
  // The leaf's weights are in the tree's base-map order, which is the engine's (the trees are
  // loaded with the engine's names).
  im.override_weights = tick::LeafMapWeights(*leaf);
  const RobotMapInput input{inputs[k].robot_index, &im.override_weights, inputs[k].anchors};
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
  const std::vector<RobotMapInput>& inputs = im.work.map_inputs;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const RobotDecision& r = decision_.robot(im.work.map_robot[k]);
    MapExportInfo info;
    info.robot_id = r.id;
    info.player_state = r.player_state;
    info.has_target = r.has_target;
    info.target = r.target;
    info.target_tolerance = maps_->target_tolerance();
    const MapMarkers markers = MarkersFor(decision_.world, r.id, r.has_target, r.target);
    info.markers = &markers;  // on the contributions too: where each one pulls the robot
    const std::string stem = "robot-" + std::to_string(r.id);
    WriteMapFiles(dir, stem, maps_->grid(), maps_->final_map(static_cast<int>(k)), info);
    if (!detail) continue;
    for (int m = 0; m < maps_->map_count(); ++m) {
      const float w = (*inputs[k].weights)[static_cast<std::size_t>(m)];
      if (w == 0) continue;
      maps_->Contribution(decision_.world, inputs[k], m, contribution);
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
    if (r.changed && t == player_tree_.get())
      maps_->PrepareWeights(tick::LeafMapWeights(*t->tree()));
  }
  return error;
}

const Decision& Strategy::Tick(const TickInput& input) {
  const auto t0 = Clock::now();
  faults_.BeginTick(input.time_s);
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
  faults_.BeginTick(world.time_s);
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

void Strategy::DecideFused(const sdk::World& world, const sdk::BallHistory& fused_history) {
  Impl& im = *impl_;
  Decision& d = decision_;
  tick::Context c{config_.field, *skills_, game_, game_params_, tick_,
                  im.memory,     im.work,  d,     &faults_};
  tick::StartDecision(c, world);
  const sdk::BallHistory history = tick::TrackPossession(c, fused_history);
  auto t = Clock::now();
  d.play = play_->Generate(d.world, config_.field);
  if (tick_.cut_opponent_play && d.world.ball.owner != sdk::BallOwner::kOurs) {
    d.opponent_play = opponent_play_->GenerateOpponents(d.world, config_.field);
  } else {
    d.opponent_play.holder = -1;
    d.opponent_play.path.clear();
    d.opponent_play.alternative.clear();
    d.opponent_play.probability = 0;
  }
  t = Lap(t, d.timing.play);
  // The trees of this tick stay alive to its end, whatever a reload swaps in meanwhile.
  const std::shared_ptr<const Tree> game_tree = game_tree_->tree();
  const std::shared_ptr<const Tree> player_tree = player_tree_->tree();
  tick::EvaluateTrees(c, *game_tree, *player_tree, history);
  t = Lap(t, d.timing.trees);
  tick::AssignZones(c, formations_);
  tick::AssignRoles(c, history);
  t = Lap(t, d.timing.assignment);
  im.maps_overridden = false;  // this tick composes its own maps (or has none)
  tick::ComputeTargets(c, *maps_, *player_tree);
  tick::ConstrainTargets(c);
  t = Lap(t, d.timing.maps);
  tick::ComputeArguments(c);
  NoteKickIntents();
  Lap(t, d.timing.skills);
  d.faults = faults_.tick();
}

void Strategy::NoteKickIntents() {
  for (const RobotDecision& r : decision_.robots) {
    const sdk::BallIntent& intent = r.intent;
    if (intent.kind == sdk::BallIntent::Kind::kNone) continue;
    const int receiver = intent.kind == sdk::BallIntent::Kind::kPass && intent.receiver >= 0 &&
                                 intent.receiver < static_cast<int>(decision_.world.team.size())
                             ? decision_.world.team[static_cast<std::size_t>(intent.receiver)].id
                             : -1;
    fusion_.NoteKickCommand(r.id, intent.point, intent.kind == sdk::BallIntent::Kind::kShot,
                            receiver);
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

namespace {

/// A robot's intent as the decision record carries it: the receiver by robot id.
Json IntentToJson(const sdk::BallIntent& intent, const Decision& d) {
  Json j{{"kind", sdk::ToString(intent.kind)}, {"point", {intent.point.x, intent.point.y}}};
  if (intent.kind == sdk::BallIntent::Kind::kPass && intent.receiver >= 0 &&
      intent.receiver < static_cast<int>(d.world.team.size()))
    j["receiver"] = d.world.team[static_cast<std::size_t>(intent.receiver)].id;
  return j;
}

}  // namespace

Json DecisionToJson(const Decision& d, Strategy& strategy, bool explain) {
  Json j;
  j["time"] = d.time_s;
  j["phase"] = ToString(d.phase);
  j["refbox"] = {{"command", ToString(d.world.game.command)},
                 {"team", ToString(d.world.game.team)}};
  AddPlayToDecision(strategy.play_generator(), d.world, explain, j);
  if (d.opponent_play.has_play()) {
    Json path = Json::array();
    for (const int v : d.opponent_play.path)
      path.push_back(v == sdk::kGoalNode ? Json("goal") : Json(v));
    j["opponent_play"] = {{"holder", d.opponent_play.holder},
                          {"path", path},
                          {"probability", d.opponent_play.probability}};
  }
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
    if (r.intent.kind != sdk::BallIntent::Kind::kNone) rj["intent"] = IntentToJson(r.intent, d);
    if (r.restart_first_touch) rj["restart_first_touch"] = true;
    if (r.ball_outlier) rj["ball_outlier"] = true;
    if (r.skill_fault) rj["skill_fault"] = true;
    robots.push_back(rj);
    if (r.marked_opponent >= 0) cover.push_back({{"robot", r.id}, {"opponent", r.marked_opponent}});
  }
  j["robots"] = robots;
  j["cover"] = cover;
  if (!d.faults.empty()) j["faults"] = FaultsToJson(d.faults);
  j["world"] = SituationToJson(d.world);
  j["timing_us"] = {{"fusion", d.timing.fusion}, {"play", d.timing.play},
                    {"trees", d.timing.trees},   {"assignment", d.timing.assignment},
                    {"maps", d.timing.maps},     {"skills", d.timing.skills},
                    {"total", d.timing.total}};
  return j;
}

}  // namespace pbs
