// The play generator's part of a decision as JSON (SPEC.md "Command line"): "holder", "play",
// "edges" and "parameters". Used by `pbs eval` and by the strategy tick's decision output.
// Not for reading plays back: decisions are output only.
#pragma once

#include "pbs/core/json.h"
#include "pbs/core/play.h"

namespace pbs {

/// A node of a play path as decisions write it: the robot's id, or "goal" for sdk::kGoalNode.
Json PlayNodeToJson(int node, const sdk::World& world);

/// {"path", "probability", "alternative", "alternative_probability", "weight",
/// "alternative_weight"}, or null when nobody of ours holds the ball.
Json PlayToJson(const sdk::PlaySummary& play, const sdk::World& world);

/// Each pair of our robots once, from the robot listed earlier in world.team to the later one
/// (the direction the generator scored; an asymmetric pass formula adds "reverse_probability"
/// and "reverse_weight"), then each robot's shot at the goal: {"from", "to", "probability",
/// "weight"}. With `explain`, each edge also gets "influences": [{"opponent" (index into the
/// situation's opponents), "distance_m", "factor"}].
Json EdgesToJson(const PlayGenerator& generator, const sdk::World& world, bool explain);

/// The resolved parameters of the formulae in use, keyed by plugin name, then parameter name.
Json FormulaParametersToJson(const PlayFormulas& formulas);

/// Adds "holder" (the ball holder's id or null), "play", "edges" and "parameters" to `decision`
/// for the generator's last Generate() on `world`.
void AddPlayToDecision(const PlayGenerator& generator, const sdk::World& world, bool explain,
                       Json& decision);

}  // namespace pbs
