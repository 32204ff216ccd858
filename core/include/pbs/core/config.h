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
  /// A robot whose skill's Arguments() faults keeps its last good command for this long, then
  /// gets the halt skill (a fault that persists must not leave a robot running on an old command).
  /// Not read from the config.
  double skill_fault_hold_s = 0.5;
};

struct StrategyConfig {
  std::string file;  ///< where it was read ("" for the built-in defaults)
  std::string name;  ///< the "name" key ("" when the config has none)
  /// The files this config was layered from, bottom first: the shipped config, then the user's
  /// (LoadStrategyConfigOrDefault); one file for LoadStrategyConfig; none for the built-in one.
  std::vector<std::string> layers;
  /// The file each value came from, by JSON pointer ("/formulas/goal"); a key no layer sets is
  /// the built-in default.
  std::map<std::string, std::string> sources;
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

/// Reads a strategy config over the built-in defaults; relative paths inside it are relative to
/// its folder.
StrategyConfig LoadStrategyConfig(const std::string& path);

/// Reads the strategy config at `path` layered over `base`: each key `path` sets replaces the
/// base's (objects key by key, "plugins" parameter by parameter; "plugin_paths" adds folders).
StrategyConfig LoadStrategyConfigOver(const std::string& path, StrategyConfig base);

/// What the commands' --config does. Without `path`: the shipped config (DefaultConfigPath()) if
/// it exists, else the built-in defaults. With `path`: that config layered over the shipped one
/// (so a partial config changes only what it names), unless it says "base": "none" (then over
/// the built-in defaults) or it is the shipped config itself.
StrategyConfig LoadStrategyConfigOrDefault(const std::string& path);

/// The effective config (every key, the built-in defaults included) one key a line, with the file
/// each value came from:
/// `/formulas/goal = "goal_open_angle"   config/strategy.json`.
std::string ExplainStrategyConfig(const StrategyConfig& config);

/// What outputs call a team playing this config: its "name" key, else the file's name without
/// its extension, "shipped" for the shipped config and "built-in" for the built-in defaults.
std::string StrategyConfigName(const StrategyConfig& config);

/// `<folder of the executable>/../share/pbs`: config/, trees/ of the build or the install.
std::string ShareDir();
/// The config `pbs` uses without --config: ShareDir()/config/strategy.json.
std::string DefaultConfigPath();

/// Scans the default plugin folders and the config's, and checks that every plugin the config
/// overrides exists and that every override fits its declaration. (The parts that use a plugin
/// check its kind with PluginHost::Require, naming the config key.)
void PreparePluginHost(PluginHost& host, const StrategyConfig& config);

}  // namespace pbs
