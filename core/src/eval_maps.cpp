#include "pbs/core/eval_maps.h"

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/map_export.h"
#include "pbs/core/map_weights.h"
#include "pbs/core/plugin_host.h"

namespace pbs {

std::vector<InterimRobotState> InterimPlayerStates(const sdk::World& world) {
  std::vector<InterimRobotState> out;
  int holder = -1;
  if (world.ball.owner == sdk::BallOwner::kOurs) holder = world.IndexOf(world.ball.owner_id);
  for (std::size_t i = 0; i < world.team.size(); ++i)
    if (world.team[i].holds_ball && holder < 0) holder = static_cast<int>(i);
  for (std::size_t i = 0; i < world.team.size(); ++i) {
    const sdk::TeamRobot& r = world.team[i];
    if (r.goalkeeper) continue;
    InterimRobotState s;
    s.robot_index = static_cast<int>(i);
    if (holder == static_cast<int>(i)) {
      s.player_state = "OurBall/InPath/MyBall/Pass";
      double best = 0;
      for (std::size_t j = 0; j < world.team.size(); ++j) {
        if (j == i || world.team[j].goalkeeper) continue;
        const double d = sdk::Distance(world.team[j].pose.position(), r.pose.position());
        if (!s.anchors.has_pass_partner || d < best) {
          best = d;
          s.anchors.has_pass_partner = true;
          s.anchors.pass_partner = world.team[j].pose.position();
        }
      }
      s.anchors.has_grab_point = true;
      s.anchors.grab_point = r.pose.position();
    } else if (holder >= 0) {
      s.player_state = "OurBall/!InPath/LPass";
      s.anchors.has_pass_partner = true;
      s.anchors.pass_partner = world.team[static_cast<std::size_t>(holder)].pose.position();
    } else {
      s.player_state = "!OurBall/!NearBall/Defending";
    }
    out.push_back(std::move(s));
  }
  return out;
}

Json EvalMaps(const StrategyConfig& config, PluginHost& host, const sdk::World& world,
              const EvalMapsOptions& options) {
  HeatMapEngine engine(config.field, config.cell_m, config.target_tolerance);
  LoadBaseMaps(host, config, engine);
  const std::string weights_path =
      config.weights.empty() ? ShareDir() + "/config/weights-default.json" : config.weights;
  const std::vector<PlayerStateWeights> table = LoadWeightsFile(weights_path, engine);

  const std::vector<InterimRobotState> states = InterimPlayerStates(world);
  std::vector<RobotMapInput> inputs;
  for (const auto& s : states) {
    const MapWeights* w = FindWeights(table, s.player_state);
    if (!w) JsonFail(weights_path, "", "no weights for player state '" + s.player_state + "'");
    inputs.push_back({s.robot_index, w, &s.anchors});
  }
  engine.Compute(world, inputs);

  Json robots = Json::array();
  std::vector<float> contribution;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const int id = world.team[static_cast<std::size_t>(states[k].robot_index)].id;
    const TargetResult& t = engine.target(static_cast<int>(k));
    Json r{{"id", id}, {"player_state", states[k].player_state}};
    r["target"] = t.found ? Json{t.target.x, t.target.y} : Json(nullptr);
    robots.push_back(std::move(r));
    if (options.maps_dir.empty()) continue;
    MapExportInfo info;
    info.robot_id = id;
    info.player_state = states[k].player_state;
    info.has_target = t.found;
    info.target = t.target;
    const std::string stem = "robot-" + std::to_string(id);
    WriteMapFiles(options.maps_dir, stem, engine.grid(), engine.final_map(static_cast<int>(k)),
                  info);
    if (!options.detail) continue;
    for (int m = 0; m < engine.map_count(); ++m) {
      const float w = (*inputs[k].weights)[static_cast<std::size_t>(m)];
      if (w == 0) continue;
      engine.Contribution(world, inputs[k], m, contribution);
      MapExportInfo part = info;
      part.map = engine.name(m);
      part.weight = w;
      WriteMapFiles(options.maps_dir, stem + "-" + engine.name(m), engine.grid(),
                    contribution.data(), part);
    }
  }
  return robots;
}

}  // namespace pbs
