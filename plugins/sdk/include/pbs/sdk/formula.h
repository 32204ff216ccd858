// `formula` plugins: the success probability of one action (a pass between two robots, or a shot
// at the goal), the edge weights of the play generator (seed 7.5, eq 7.2-7.3).
// Not for choosing the play: the play generator in core turns these into the graph and searches it.
//
// @code
//   class Precise : public pbs::sdk::Formula {
//    public:
//     std::vector<pbs::sdk::ParamDecl> Parameters() const override {
//       return {pbs::sdk::Number("deviation_m", 4, 0.1, 50, "m", "spread of the curve")};
//     }
//     double Probability(const pbs::sdk::ActionQuery& q, const pbs::sdk::Params& p,
//                        std::vector<pbs::sdk::Influence>*) const override {
//       return std::exp(-pbs::sdk::Distance(q.from, q.to) / p[0]);
//     }
//   };
//   PBS_REGISTER_PLUGIN(Precise, "precise")
// @endcode
#pragma once

#include <span>
#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/plugin.h"

namespace pbs::sdk {

/// One action to score: the ball goes from `from` to `to` past `opponents`.
struct ActionQuery {
  Vec2 from;
  Vec2 to;
  std::span<const Vec2> opponents;
  const Field* field = nullptr;  ///< the field geometry (goal mouth for shot formulae)
  bool shot = false;             ///< true when `to` is the goal node
};

/// How one opponent changed an action's probability (for `pbs eval --explain` and the GUI).
struct Influence {
  int opponent = -1;        ///< index into ActionQuery::opponents
  double distance_m = 0;    ///< its distance to the line of action
  double factor = 1;        ///< what it multiplied the probability by (0 = blocked)
};

class PBS_SDK_API Formula : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kFormula;
  /// Probability of success in [0, 1]. When `explain` is not null, append one Influence per
  /// opponent that changed the result.
  virtual double Probability(const ActionQuery& query, const Params& params,
                             std::vector<Influence>* explain) const = 0;
};

}  // namespace pbs::sdk
