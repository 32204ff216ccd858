// Decision-tree evaluation (seed 7.8): the shipped game tree once and the player tree for each of
// five robots, as one strategy tick does, on a few situations that reach different branches.
#include <benchmark/benchmark.h>

#include "pbs/core/plugin_host.h"
#include "pbs/core/tree_edit.h"
#include "pbs/core/trees.h"

namespace {

using namespace pbs;

struct Fixture {
  PluginHost host;
  std::shared_ptr<const Tree> game, player;
  sdk::World world;
  sdk::Field field;
  sdk::PlaySummary play;
  sdk::BallHistory history;
  std::vector<int> covering;

  Fixture() {
    host.AddStaticPlugins();
    TreeOptions o{&host,
                  {"centre_field", "circle_field", "distance", "dribble_radius", "forward_field",
                   "ideal_goal", "ideal_pass", "opponents_circle", "opponents_cone",
                   "outside_field", "radius_with_ball", "teammates", "zone"},
                  nullptr,
                  nullptr};
    game = Tree::Load(std::string(PBS_SOURCE_DIR) + "/trees/game.json", TreeKind::kGame, o);
    player = Tree::Load(std::string(PBS_SOURCE_DIR) + "/trees/player.json", TreeKind::kPlayer, o);
    const sdk::Vec2 ours[] = {{-10.5, 0}, {-3, 1}, {0, 2}, {2, -2}, {4, 3}};
    for (int i = 0; i < 5; ++i) {
      sdk::TeamRobot r;
      r.id = i + 1;
      r.goalkeeper = i == 0;
      r.pose = {ours[i].x, ours[i].y, 0};
      world.team.push_back(r);
    }
    for (sdk::Vec2 p :
         {sdk::Vec2{1, -1}, sdk::Vec2{3, 1}, sdk::Vec2{6, 0}, sdk::Vec2{-2, -3}, sdk::Vec2{9, 0}})
      world.opponents.push_back({p, {}, 1});
    play.team_size = 5;
    play.edge_probability.assign(36, 0.3);
    covering.assign(5, -1);
  }
  /// 0: our ball with a pass play; 1: the opponent's ball; 2: our kick in flight.
  void Situation(int k, double time_s) {
    world.time_s = time_s;
    if (k == 0) {
      world.ball = {{2.35, -2}, {}, 0, 1, true, sdk::BallOwner::kOurs, 4};
      play.holder = 3;
      play.path = {3, 4, sdk::kGoalNode};
      play.alternative = {3, 2, sdk::kGoalNode};
      history.last_owned_s = time_s;
      history.last_owner = sdk::BallOwner::kOurs;
    } else if (k == 1) {
      world.ball = {{0.7, -1}, {}, 0, 1, true, sdk::BallOwner::kOpponent, -1};
      play.holder = -1;
      play.path.clear();
      play.alternative.clear();
      history.last_owned_s = time_s;
      history.last_owner = sdk::BallOwner::kOpponent;
    } else {
      world.ball = {{3, 0}, {2, 6}, 0, 1, true, sdk::BallOwner::kNone, -1};
      play.holder = -1;
      play.path.clear();
      history.last_kick_s = time_s - 0.3;
      history.last_owned_s = time_s - 0.3;
      history.kick_target = {4, 3};
    }
  }
  sdk::ConditionContext Ctx(int robot, double time_s) const {
    return {&world, &field, &play, &history, robot, time_s, &covering};
  }
};

void BM_GameAndFivePlayerTrees(benchmark::State& state) {
  Fixture f;
  TreeMemory game_memory;
  std::vector<TreeMemory> memories(5);
  const int situation = static_cast<int>(state.range(0));
  double t = 0;
  for (auto _ : state) {
    t += 0.04;
    f.Situation(situation, t);
    benchmark::DoNotOptimize(&f.game->Evaluate(f.Ctx(-1, t), game_memory));
    for (int i = 0; i < 5; ++i)
      benchmark::DoNotOptimize(
          &f.player->Evaluate(f.Ctx(i, t), memories[static_cast<std::size_t>(i)]));
  }
  state.SetItemsProcessed(state.iterations() * 6);
}
BENCHMARK(BM_GameAndFivePlayerTrees)->Arg(0)->Arg(1)->Arg(2);

void BM_PlayerTreeOneRobot(benchmark::State& state) {
  Fixture f;
  TreeMemory memory;
  double t = 0;
  for (auto _ : state) {
    t += 0.04;
    f.Situation(0, t);
    benchmark::DoNotOptimize(&f.player->Evaluate(f.Ctx(4, t), memory));
  }
}
BENCHMARK(BM_PlayerTreeOneRobot);

void BM_LoadPlayerTree(benchmark::State& state) {
  Fixture f;
  TreeOptions o{&f.host, f.player->base_maps(), nullptr, nullptr};
  for (auto _ : state)
    benchmark::DoNotOptimize(
        Tree::Load(std::string(PBS_SOURCE_DIR) + "/trees/player.json", TreeKind::kPlayer, o));
}
BENCHMARK(BM_LoadPlayerTree)->Unit(benchmark::kMicrosecond);

// One trackbar step of live tuning: TreeWeightEditor::SetWeight on the shipped player tree (in
// memory only: the file is read once and never written), which re-validates the whole tree.
void BM_SetWeight(benchmark::State& state) {
  Fixture f;
  TreeOptions o{&f.host, f.player->base_maps(), nullptr, nullptr};
  TreeSource source(std::string(PBS_SOURCE_DIR) + "/trees/player.json", TreeKind::kPlayer, o);
  TreeWeightEditor editor(source);
  int step = 0;
  for (auto _ : state) {
    editor.SetWeight("OurBall/InPath/MyBall/Goal", "forward_field", (++step % 100) / 100.0);
    benchmark::DoNotOptimize(source.tree().get());
  }
}
BENCHMARK(BM_SetWeight)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
