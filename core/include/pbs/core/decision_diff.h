// How two decision records differ: a re-run's decision against the one a log recorded
// (`pbs replay --config`, the GUI's replay comparison). Works on the JSON text of the records
// (DecisionToJson plus the station's keys), so it reads any log, whoever wrote it.
// Not for producing the records (strategy.h, station.h) or re-running a log (station_rerun.h).
#pragma once

#include <string>
#include <vector>

#include "pbs/core/json.h"

namespace pbs {

/// How one re-run decision differs from the recorded one.
struct DecisionDiff {
  struct Robot {
    int id = 0;
    std::vector<std::string> changed;  ///< of "skill", "args", "target", "player_state"
    Json recorded, fresh;              ///< the robot's entries (null when absent)
  };
  bool game_leaf_changed = false;
  std::string game_leaf_recorded, game_leaf_fresh;
  bool play_changed = false;
  std::vector<Robot> robots;  ///< only robots with a change
  /// Top-level keys that differ other than the above (and "timing_us", which never counts).
  std::vector<std::string> other_keys;
  bool empty() const {
    return !game_leaf_changed && !play_changed && robots.empty() && other_keys.empty();
  }
};

/// Compares two decision records (JSON texts of DecisionToJson plus the station's keys).
DecisionDiff DiffDecisions(const std::string& recorded, const std::string& fresh);
Json DiffToJson(const DecisionDiff& diff);

/// The top-level `key` of a decision record, or null when it is absent (or `decision` is not an
/// object). Records are compared as nlohmann::json, whose objects do not depend on key order.
const nlohmann::json& DecisionMember(const nlohmann::json& decision, const char* key);

}  // namespace pbs
