// Strategy::MapOf, the heat maps the GUI draws: the tick's map, a player-state override with the
// tick's anchors, and live weight tuning through TreeWeightEditor. Runs the real strategy with the
// built-in plugins (linked statically) on a copy of the shipped player tree.
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"
#include "pbs/core/tree_edit.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

// Robot 2 holds the ball; the others are spread over the field (as in test_strategy.cpp).
const char* kOffence = R"({
  "team": [{"id": 1, "x": -10.4, "y": 0}, {"id": 2, "x": -3, "y": 1}, {"id": 3, "x": 1.5, "y": 3.5},
           {"id": 4, "x": 2.5, "y": -3}, {"id": 5, "x": 6, "y": 0.5}],
  "opponents": [{"x": 10.2, "y": -0.7}, {"x": 4, "y": 1.5}, {"x": 0.5, "y": -1}, {"x": 6.5, "y": -2.5}, {"x": -1, "y": 2.5}],
  "ball": {"x": -2.7, "y": 1.0, "owner": 2}
})";

std::vector<float> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<float> values;
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      float v = 0;
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (res.ec != std::errc()) throw Error(path + ": not a number: " + cell);
      values.push_back(v);
    }
  }
  return values;
}

class MapOfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.AddStaticPlugins();
    config_ = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
    player_ = test::FreshPath("map_of", "player.json");
    fs::copy_file(std::string(PBS_SOURCE_DIR) + "/trees/player.json", player_);
    config_.player_tree = player_;
    strategy_ = std::make_unique<Strategy>(config_, host_);
  }
  void TearDown() override {
    strategy_.reset();
    std::error_code ignored;
    fs::remove(player_, ignored);
  }
  sdk::World World(const char* json) {
    return WorldFromSituation(Json::parse(json), "test", config_.field);
  }
  const RobotDecision& Robot(int id) {
    for (const auto& r : strategy_->last().robots)
      if (r.id == id) return r;
    throw Error("no robot " + std::to_string(id));
  }
  MapSnapshot Map(int id, const std::string& state = "") {
    MapSnapshot s;
    EXPECT_TRUE(strategy_->MapOf(id, state, s)) << id << " " << state;
    return s;
  }
  /// A state whose weights differ from `state`'s.
  std::string OtherState(const std::string& state) {
    const auto tree = strategy_->player_tree().tree();
    for (const auto& leaf : tree->leaves())
      if (leaf.map_weights != tree->FindLeaf(state)->map_weights) return leaf.name;
    throw Error("no other state");
  }

  PluginHost host_;
  StrategyConfig config_;
  std::string player_;
  std::unique_ptr<Strategy> strategy_;
};

TEST_F(MapOfTest, TickMapIsWhatWriteMapsExports) {
  strategy_->Decide(World(kOffence));
  const std::string dir = test::FreshPath("map_of", "maps");
  strategy_->WriteMaps(dir, false);
  const sdk::GridSpec& grid = strategy_->heat_maps().grid();
  for (int id = 2; id <= 5; ++id) {
    const MapSnapshot s = Map(id);
    EXPECT_EQ(s.grid.rows, grid.rows);
    EXPECT_EQ(s.grid.cols, grid.cols);
    EXPECT_DOUBLE_EQ(s.grid.cell_m, grid.cell_m);
    EXPECT_DOUBLE_EQ(s.grid.origin_x, grid.origin_x);
    EXPECT_DOUBLE_EQ(s.grid.origin_y, grid.origin_y);
    ASSERT_EQ(s.values.size(), static_cast<std::size_t>(grid.rows * grid.cols));
    EXPECT_EQ(s.values, ReadCsv(dir + "/robot-" + std::to_string(id) + ".csv")) << id;
    EXPECT_EQ(s.player_state, Robot(id).player_state);
    EXPECT_FALSE(s.player_state.empty());
    EXPECT_EQ(s.has_target, Robot(id).has_target);
    EXPECT_TRUE(s.has_target);
    EXPECT_DOUBLE_EQ(s.target.x, Robot(id).target.x);
    EXPECT_DOUBLE_EQ(s.target.y, Robot(id).target.y);
    for (float v : s.values) {
      ASSERT_GE(v, -1.0f);
      ASSERT_LE(v, 1.0f);
    }
  }
  fs::remove_all(dir);
}

TEST_F(MapOfTest, NoMapForTheGoalkeeperAnUnknownRobotOrAStoppedGame) {
  strategy_->Decide(World(kOffence));
  MapSnapshot s;
  s.player_state = "untouched";
  EXPECT_FALSE(strategy_->MapOf(1, "", s));  // the goalkeeper
  EXPECT_FALSE(strategy_->MapOf(1, "OurBall/Transition", s));
  EXPECT_FALSE(strategy_->MapOf(99, "", s));
  EXPECT_EQ(s.player_state, "untouched");
  EXPECT_TRUE(strategy_->MapOf(3, "", s));
  sdk::World stopped = World(kOffence);
  stopped.game.command = sdk::RefboxCommand::kStop;
  strategy_->Decide(stopped);
  EXPECT_FALSE(strategy_->MapOf(3, "", s));
}

TEST_F(MapOfTest, StateOverrideUsesItsWeightsAndTheTicksAnchors) {
  const Decision& d = strategy_->Decide(World(kOffence));
  std::map<int, MapSnapshot> ticks;
  for (int id = 2; id <= 5; ++id) ticks[id] = Map(id);
  const MapSnapshot tick = ticks[3];
  const std::string own = Robot(3).player_state;
  const RobotDecision before = Robot(3);
  // Its own state again: the same weights and the same anchors give the same map and target
  // (its zone and pass partner are among the anchors its maps use).
  const MapSnapshot same = Map(3, own);
  EXPECT_EQ(same.values, tick.values);
  EXPECT_EQ(same.player_state, own);
  // Another state: another map, named after that state.
  const std::string other = OtherState(own);
  const MapSnapshot changed = Map(3, other);
  EXPECT_EQ(changed.player_state, other);
  EXPECT_NE(changed.values, tick.values);
  // The decision is untouched, and asking without a state gives the tick's map again.
  EXPECT_EQ(Robot(3).player_state, before.player_state);
  EXPECT_DOUBLE_EQ(Robot(3).target.x, before.target.x);
  EXPECT_EQ(&d, &strategy_->last());
  const MapSnapshot again = Map(3);
  EXPECT_EQ(again.values, tick.values);
  EXPECT_EQ(again.player_state, own);
  // The same for every robot, the first field robot included (its map is the one an override
  // shares the engine's first slot with), and for the other robots' maps after an override.
  for (int id = 2; id <= 5; ++id) {
    const std::string state = OtherState(Robot(id).player_state);
    EXPECT_NE(Map(id, state).values, ticks[id].values) << id;
    for (int other_id = 2; other_id <= 5; ++other_id) {
      const MapSnapshot s = Map(other_id);
      EXPECT_EQ(s.values, ticks[other_id].values) << id << " then " << other_id;
      EXPECT_EQ(s.has_target, ticks[other_id].has_target);
      EXPECT_EQ(s.target.x, ticks[other_id].target.x);
    }
  }
  // WriteMaps exports the tick's maps after an override.
  Map(2, other);
  const std::string dir = test::FreshPath("map_of", "maps");
  strategy_->WriteMaps(dir, false);
  for (int id = 2; id <= 5; ++id)
    EXPECT_EQ(ReadCsv(dir + "/robot-" + std::to_string(id) + ".csv"), ticks[id].values) << id;
  fs::remove_all(dir);
}

TEST_F(MapOfTest, OverridesDoNotChangeTheNextTicks) {
  auto decisions = [&](bool ask) {
    PluginHost host;
    host.AddStaticPlugins();
    Strategy s(config_, host);
    sdk::World world = World(kOffence);
    std::string out;
    for (int tick = 0; tick < 3; ++tick) {
      Json j = DecisionToJson(s.Decide(world), s);
      j.erase("timing_us");
      out += j.dump() + "\n";
      if (ask) {
        MapSnapshot m;
        for (const auto& leaf : s.player_tree().tree()->leaves()) s.MapOf(3, leaf.name, m);
        s.MapOf(4, "", m);
      }
      world.time_s += 0.04;
      world.team[2].pose.x += 0.1;
    }
    return out;
  };
  EXPECT_EQ(decisions(true), decisions(false));
}

TEST_F(MapOfTest, UnknownStateThrowsWithASuggestion) {
  strategy_->Decide(World(kOffence));
  MapSnapshot s;
  EXPECT_THROW_MSG(strategy_->MapOf(3, "OurBall/InPath/MyBall/Gaol", s), Error,
                   "^" + player_ +
                       ": unknown player state 'OurBall/InPath/MyBall/Gaol' \\(did you mean "
                       "'OurBall/InPath/MyBall/Goal'\\?\\)$");
  EXPECT_THROW_MSG(strategy_->MapOf(1, "Nowhere", s), Error, "unknown player state 'Nowhere'");
  EXPECT_TRUE(strategy_->MapOf(3, "", s));
}

TEST_F(MapOfTest, EditedWeightChangesTheNextTicksMapWhereThatMapActs) {
  const sdk::World world = World(kOffence);
  strategy_->Decide(world);
  const int id = 3;
  const std::string state = Robot(id).player_state;
  const MapSnapshot before = Map(id);
  TreeWeightEditor editor(strategy_->player_tree());
  // opponents_circle: team stamps around each opponent, so it acts near opponents only.
  const std::string map = "opponents_circle";
  double old_weight = 0;
  for (const auto& [name, w] : editor.Weights(state))
    if (name == map) old_weight = w;
  const double new_weight = old_weight > 0.5 ? 0.1 : 0.9;
  editor.SetWeight(state, map, new_weight);
  strategy_->Decide(world);
  ASSERT_EQ(Robot(id).player_state, state);
  const MapSnapshot after = Map(id);
  ASSERT_EQ(after.values.size(), before.values.size());

  // Where the map acts: its contribution at either weight is not 0.
  HeatMapEngine& engine = strategy_->heat_maps();
  const int index = engine.IndexOf(map);
  ASSERT_GE(index, 0);
  MapWeights w;
  w.Set(static_cast<std::size_t>(index), 1.0f);
  std::vector<float> contribution;
  engine.Contribution(strategy_->last().world, {world.IndexOf(id), &w, nullptr}, index,
                      contribution);
  int differing = 0, acting = 0;
  for (std::size_t c = 0; c < after.values.size(); ++c) {
    if (contribution[c] != 0) ++acting;
    if (after.values[c] == before.values[c]) continue;
    ++differing;
    EXPECT_NE(contribution[c], 0) << "cell " << c << " changed where " << map << " is 0";
  }
  EXPECT_GT(differing, 0);
  EXPECT_LT(acting, static_cast<int>(after.values.size()) / 2);  // the check above has teeth

  // Live tuning gives what a strategy loading the saved file gives.
  editor.Save();
  PluginHost host;
  host.AddStaticPlugins();
  Strategy fresh(config_, host);
  fresh.Decide(world);
  MapSnapshot loaded;
  ASSERT_TRUE(fresh.MapOf(id, "", loaded));
  EXPECT_EQ(loaded.values, after.values);
  EXPECT_EQ(loaded.player_state, state);
}

}  // namespace
}  // namespace pbs
