// Reading base-map weights from JSON: an object of base-map name -> weight in [0, 1], and a
// weights file that maps player-state names to such objects (config/weights-default.json, the
// seed team's calibration). Strict: an unknown map is "FILE: /POINTER: no base map 'x' (did you
// mean 'y'?)", a weight outside [0, 1] or not a number is an error naming it.
// Not for choosing a player state (the player tree does).
#pragma once

#include <string>
#include <vector>

#include "pbs/core/heat_map.h"
#include "pbs/core/json.h"

namespace pbs {

/// Dense weights from a JSON object {"map": weight, ...} at `pointer` of `file`.
MapWeights ReadMapWeights(const Json& object, const std::string& file, const std::string& pointer,
                          const HeatMapEngine& engine);

/// One player state of a weights file.
struct PlayerStateWeights {
  std::string state;
  MapWeights weights;
};

/// Reads a weights file: {"PLAYER/STATE": {"map": weight, ...}, ...}, in file order.
std::vector<PlayerStateWeights> LoadWeightsFile(const std::string& path,
                                                const HeatMapEngine& engine);

/// The weights of `state`, or null.
const MapWeights* FindWeights(const std::vector<PlayerStateWeights>& table,
                              const std::string& state);

}  // namespace pbs
