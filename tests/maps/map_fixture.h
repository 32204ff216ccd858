// An engine with every built-in base map (linked statically), for the map and engine tests.
#pragma once

#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/plugin_host.h"
#include "tests/test_util.h"

namespace pbs::test {

struct MapFixture {
  PluginHost host;
  StrategyConfig config;
  HeatMapEngine engine;
  sdk::World world;
  std::vector<MapWeights> weights;  // one per robot
  std::vector<sdk::RobotAnchors> anchors;

  explicit MapFixture(double cell_m = 0.1) : engine(sdk::Field{}, cell_m, 1e-3) {
    host.AddStaticPlugins();
    LoadBaseMaps(host, config, engine);
    world.ball.known = true;
  }

  /// Adds one of our robots at `p` (a field robot) and returns its index.
  int AddRobot(sdk::Vec2 p, int id = 0) {
    sdk::TeamRobot r;
    r.id = id ? id : static_cast<int>(world.team.size()) + 2;
    r.pose = {p.x, p.y, 0};
    world.team.push_back(r);
    return static_cast<int>(world.team.size()) - 1;
  }
  void AddOpponent(sdk::Vec2 p) {
    sdk::Opponent o;
    o.position = p;
    world.opponents.push_back(o);
  }
  /// Weights of every robot: these maps at these weights, the rest 0.
  void Weights(const std::vector<std::pair<std::string, double>>& w) {
    std::vector<WeightEntry> entries;
    for (const auto& [name, value] : w) entries.push_back({name, value, "/" + name});
    weights.assign(world.team.size(), engine.MakeWeights(entries, "test"));
    anchors.resize(world.team.size());
  }
  void Compute() {
    std::vector<RobotMapInput> in;
    for (std::size_t i = 0; i < world.team.size(); ++i)
      in.push_back({static_cast<int>(i), &weights[i], &anchors[i]});
    engine.Compute(world, in);
  }
  /// Final value for robot k at the cell holding world point p.
  float At(int k, sdk::Vec2 p) const {
    const sdk::GridSpec& g = engine.grid();
    return engine.final_map(k)[g.Index(g.Col(p.x), g.Row(p.y))];
  }
  /// Centre of the cell holding p (cell centres lie on multiples of cell_m plus half a cell).
  sdk::Vec2 Centre(sdk::Vec2 p) const {
    const sdk::GridSpec& g = engine.grid();
    return g.CellCentre(g.Col(p.x), g.Row(p.y));
  }
};

}  // namespace pbs::test
