// Helpers shared by the simulated-match tests.
#pragma once

#include <cstdint>
#include <string>

#include "pbs/core/config.h"
#include "pbs/sim/match.h"

namespace pbs::test {

/// A match of the shipped strategy config (both teams) against `opponent`.
inline sim::MatchOptions ShippedMatch(std::uint32_t seed, double duration_s,
                                      sim::OpponentKind opponent) {
  sim::MatchOptions o;
  o.seed = seed;
  o.duration_s = duration_s;
  o.opponent = opponent;
  o.ours = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  o.theirs = o.ours;
  return o;
}

}  // namespace pbs::test
