// Positioning for `pbs eval`: every field robot's heat map and target on one situation, and
// (with a folder) the maps written as files (map_export.h).
//
// INTERIM, until the strategy tick and the player tree exist: each robot's player state and
// anchors come from InterimPlayerStates() below, and the weights from the weights file the
// strategy config names ("weights", default config/weights-default.json). The strategy tick
// replaces InterimPlayerStates() with the player tree's leaves and the play's anchors, and
// keeps HeatMapEngine and WriteMapFiles as they are.
#pragma once

#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/sdk/base_map.h"
#include "pbs/sdk/world.h"

namespace pbs {

class PluginHost;
struct StrategyConfig;

/// One robot's player state and anchors, as the interim rule gives them.
struct InterimRobotState {
  int robot_index = -1;
  std::string player_state;
  sdk::RobotAnchors anchors;
};

/// INTERIM rule, for field robots (goalkeepers have no map): the ball holder is
/// "OurBall/InPath/MyBall/Pass" with the nearest field teammate as pass partner and its own
/// position as grab point; when we hold the ball the others are "OurBall/!InPath/LPass" with the
/// holder as pass partner; otherwise everyone is "!OurBall/!NearBall/Defending".
std::vector<InterimRobotState> InterimPlayerStates(const sdk::World& world);

/// What `pbs eval` asked for.
struct EvalMapsOptions {
  std::string maps_dir;  ///< "" writes nothing
  bool detail = false;   ///< also write each base map's weighted contribution
};

/// Composes every field robot's map and returns [{"id", "player_state", "target": [x, y]}]
/// (target null when every cell is excluded). Writes robot-<id>.{csv,json,png} into maps_dir,
/// and with `detail` robot-<id>-<map>.{csv,json,png} for each map of non-zero weight.
Json EvalMaps(const StrategyConfig& config, PluginHost& host, const sdk::World& world,
              const EvalMapsOptions& options);

}  // namespace pbs
