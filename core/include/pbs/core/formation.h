// Formations (seed 7.9.1): named sets of zones, one offensive and one defensive in use, read from
// JSON (config/formations.json). Zones go to the field robots by the Hungarian algorithm on
// distance every tick; the goalkeeper never takes a zone. Not for the zone base map itself (a
// plugin reads the assigned zone from the robot's anchors).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pbs/sdk/geometry.h"

namespace pbs {

struct Zone {
  std::string name;
  sdk::Vec2 centre;
};

struct Formation {
  std::string name;
  std::string description;
  std::vector<Zone> zones;
};

struct Formations {
  std::map<std::string, Formation> all;
  std::string offensive;
  std::string defensive;

  const Formation& Offensive() const { return all.at(offensive); }
  const Formation& Defensive() const { return all.at(defensive); }
};

/// The most zones one formation may have (a team has at most 16 robots), and formations a file
/// may hold.
inline constexpr std::size_t kMaxZones = 16;
inline constexpr std::size_t kMaxFormations = 64;

/// Reads a formations file; zones must lie on the field, at most kMaxZones per formation;
/// "offensive" and "defensive" must name formations of the file. Errors name the file and JSON
/// pointer.
Formations LoadFormations(const std::string& path, const sdk::Field& field);

/// The built-in diamond (what config/formations.json ships), for when no file is configured.
Formations DefaultFormations();

}  // namespace pbs
