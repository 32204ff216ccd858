// A strategy config that uses the deliberately faulty test plugins (tests/plugins/faulty/): the
// pass formula faulty_formula, a game tree whose root tests faulty_condition and whose leaves
// list the skill FaultyMove (faulty_skill) when asked, a player tree that gives faulty_map a
// weight; each plugin in the mode asked for (faulty.h; 0: it works). Shared by the in-process
// tests of the tick and the tests of `pbs station` as a process.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "pbs/core/json.h"
#include "test_util.h"

namespace pbs::test {

struct FaultModes {
  int formula = 0;
  int condition = 0;
  int map = 0;
  double map_weight = 1;
  /// faulty_skill's mode; -1: the leaves list Move, not its FaultyMove.
  int skill = -1;
  double skill_from_s = 0;  ///< faulty_skill works until this time
};

/// The game tree's leaves: what the team does when faulty_condition holds, and when it does not
/// (a condition that faults does not hold).
inline constexpr const char* kHoldsLeaf = "Faulty";
inline constexpr const char* kFailsLeaf = "!Faulty";

/// Writes config.json, game.json and player.json into `dir`; returns the config's path.
inline std::string WriteFaultyConfig(const std::filesystem::path& dir, const FaultModes& m) {
  const char* move = m.skill >= 0 ? "FaultyMove" : "Move";
  const Json game = {{"condition", "faulty_condition"},
                     {kHoldsLeaf, {{"skills", {"Defend", "Attack", move, move, move}}}},
                     {kFailsLeaf, {{"skills", {"Defend", move, move, move, move}}}}};
  const Json weights = {{"faulty_map", m.map_weight}, {"outside_field", 1}};
  const Json player = {{"condition", "our_ball"},
                       {"OurBall", {{"skill", "Move"}, {"weights", weights}}},
                       {"!OurBall", {{"skill", "Move"}, {"weights", weights}}}};
  const Json config = {
      {"plugin_paths", {TestPluginDir("faulty")}},
      {"formulas", {{"pass", "faulty_formula"}, {"goal", "goal_probability"}}},
      {"plugins",
       {{"faulty_formula", {{"mode", m.formula}}},
        {"faulty_condition", {{"mode", m.condition}}},
        {"faulty_map", {{"mode", m.map}}},
        {"faulty_skill", {{"mode", std::max(m.skill, 0)}, {"from_s", m.skill_from_s}}}}},
      {"trees", {{"game", "game.json"}, {"player", "player.json"}}}};
  std::ofstream(dir / "game.json") << game.dump(2);
  std::ofstream(dir / "player.json") << player.dump(2);
  std::ofstream(dir / "config.json") << config.dump(2);
  return (dir / "config.json").string();
}

}  // namespace pbs::test
