// The strategy config: which plugins the strategy uses, their parameter overrides, the field,
// the heat-map grid, the decision trees and the formations. Validated as strictly as manifests.
// Not for addresses and ports: those are the network config's (robot link).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pbs/core/plugin_host.h"
#include "pbs/sdk/geometry.h"

namespace pbs {

/// Tick behaviour that is not a plugin's parameter: the strategy config's "tick" section, e.g.
/// `"tick": {"park_margin_m": 0.8}` (every key optional, ranges as LoadStrategyConfig checks
/// them). Cover's aggressiveness is the Cover plugin's parameter ("plugins" section).
struct TickParams {
  double taker_distance_m = 0.5;  ///< our set piece: the taker waits this far behind the ball
  double park_margin_m = 0.5;     ///< PARK: this far outside the side line
  /// Whether our goalkeeper is a pass target (it Defends unless it holds the ball: by default
  /// nobody passes to it).
  bool goalkeeper_receives = false;
  /// The robot going for the ball keeps that role unless another field robot is this much
  /// nearer the ball (two about as near would otherwise swap roles every tick).
  double attacker_margin_m = 0.5;
  /// Defence by the opponents' play (the seed's future work, 10.1): while the ball is not ours,
  /// their most probable play to our goal is searched, the markers cover its receivers first,
  /// and a marker on its next pass stands on that pass line (Cover's `cut_pass`).
  bool cut_opponent_play = true;
};

struct StrategyConfig {
  std::string file;                       ///< where it was read ("" for the built-in defaults)
  std::vector<std::string> plugin_paths;  ///< extra plugin folders, resolved to absolute paths
  std::string pass_formula = "pass_probability";
  std::string goal_formula = "goal_probability";
  /// Parameter overrides by plugin name ("plugins": {"NAME": {"PARAM": VALUE}}).
  std::map<std::string, std::vector<ParamOverride>> plugin_params;
  sdk::Field field;
  double cell_m = 0.1;             ///< heat-map grid resolution
  double target_tolerance = 1e-3;  ///< cells within this of the map's maximum are "at it"
  std::string game_tree;           ///< resolved paths ("" = not configured)
  std::string player_tree;
  std::string formations;
  TickParams tick;
  /// Overrides for one plugin (empty when the config has none).
  const std::vector<ParamOverride>& OverridesFor(const std::string& plugin) const;
};

/// Reads a strategy config; relative paths inside it are relative to its folder.
StrategyConfig LoadStrategyConfig(const std::string& path);

/// The config at `path`, or when `path` is empty the default config (DefaultConfigPath()) if it
/// exists, else the built-in defaults.
StrategyConfig LoadStrategyConfigOrDefault(const std::string& path);

/// `<folder of the executable>/../share/pbs`: config/, trees/ of the build or the install.
std::string ShareDir();
/// The config `pbs` uses without --config: ShareDir()/config/strategy.json.
std::string DefaultConfigPath();

/// Scans the default plugin folders and the config's, and checks that every plugin the config
/// overrides exists and that every override fits its declaration. (The parts that use a plugin
/// check its kind with PluginHost::Require, naming the config key.)
void PreparePluginHost(PluginHost& host, const StrategyConfig& config);

}  // namespace pbs
