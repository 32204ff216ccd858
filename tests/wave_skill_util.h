// The tutorial skill (examples/skill_tutorial, Wave, wire id 8) in use, for the suites that show
// a team's own skill going through PBS: a strategy config whose plugin folder holds the real
// library (built by tests/plugins) and whose game tree is the shipped one with every listed
// "Move" and "Cover" replaced by "Wave" (so in every leaf but the kick's a free field robot
// waves).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "pbs/core/config.h"
#include "pbs/core/json.h"
#include "test_util.h"

namespace pbs::test {

inline constexpr int kWaveId = 8;

/// Replaces every "Move" and "Cover" of a game tree's "skills" lists by "Wave".
inline void MoveToWave(Json& node) {
  if (!node.is_object()) return;
  for (auto& [key, value] : node.items()) {
    if (key == "skills" && value.is_array()) {
      for (Json& s : value)
        if (s == "Move" || s == "Cover") s = "Wave";
    } else if (value.is_array()) {
      for (Json& v : value) MoveToWave(v);
    } else {
      MoveToWave(value);
    }
  }
}

/// Writes the game-tree copy and a strategy config naming it and the wave plugin's folder into
/// a fresh folder of this test; `plugins` is the config's "plugins" section (parameter
/// overrides). Returns the config's path.
inline std::string WriteWaveConfig(const Json& plugins = Json::object()) {
  const std::filesystem::path dir = FreshDir("wave", "config");
  Json game = LoadJsonFile(std::string(PBS_SOURCE_DIR) + "/trees/game.json");
  MoveToWave(game);
  std::ofstream(dir / "game.json") << game.dump(2);
  const Json config{
      {"plugin_paths", {TestPluginDir("wave")}},
      {"formulas", {{"pass", "pass_probability"}, {"goal", "goal_open_angle"}}},
      {"plugins", plugins},
      {"trees",
       {{"game", "game.json"}, {"player", std::string(PBS_SOURCE_DIR) + "/trees/player.json"}}},
      {"formations", std::string(PBS_SOURCE_DIR) + "/config/formations.json"}};
  std::ofstream(dir / "strategy.json") << config.dump(2);
  return (dir / "strategy.json").string();
}

}  // namespace pbs::test
