// `formula` plugins: the success probability of one action (a pass between two robots, or a shot
// at the goal), the edge weights of the play generator (seed 7.5, eq 7.2-7.3).
// Not for choosing the play: the play generator in core turns these into the graph and searches it.
//
// A formula is called once per edge every strategy tick (tens of times per tick), so it must not
// allocate when `explain` is null. The helpers below (the normal curve of eq 7.2 and the opponent
// influence of eq 7.3) are what the built-in formulae are made of; a new formula may reuse them.
//
// @code
//   constexpr pbs::sdk::ParamTable kParams{
//       pbs::sdk::Number("deviation_m", 4, 0.1, 50, "m", "spread of the curve")};
//   constexpr pbs::sdk::ParamKey kDeviation = kParams.Key("deviation_m");
//
//   class Precise : public pbs::sdk::Formula {
//    public:
//     std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
//     double Probability(const pbs::sdk::ActionQuery& q, const pbs::sdk::Params& p,
//                        std::vector<pbs::sdk::Influence>* explain) const override {
//       return pbs::sdk::IdealDistanceCurve(pbs::sdk::ActionLength(q), 5.0, p[kDeviation]) *
//              pbs::sdk::LineInfluence(q, 0.5, 2.0, explain);
//     }
//     bool IsSymmetric() const override { return true; }
//   };
//   PBS_REGISTER_PLUGIN(Precise, "precise")
// @endcode
#pragma once

#include <cmath>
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
  bool shot = false;             ///< true when `to` is the goal node (the opponent goal's centre)
};

/// How one opponent changed an action's probability (for `pbs eval --explain` and the GUI).
struct Influence {
  int opponent = -1;      ///< index into ActionQuery::opponents
  double distance_m = 0;  ///< its distance to the line of action (eq 7.3), or the distance the
                          ///< formula's documentation names
  double factor = 1;      ///< what it multiplied the probability by (0 = blocked)
};

class PBS_SDK_API Formula : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kFormula;
  /// Probability of success in [0, 1]. When `explain` is not null, append one Influence per
  /// opponent that changed the result. A throw, or a result outside [0, 1] (NaN included), is a
  /// fault of this plugin that the host contains: the action scores 0 (docs/plugins.md).
  virtual double Probability(const ActionQuery& query, const Params& params,
                             std::vector<Influence>* explain) const = 0;
  /// True when the probability of from -> to always equals that of to -> from (a pass formula
  /// that depends only on the segment). The play generator then evaluates each pair of robots
  /// once, from the robot listed first to the one listed later.
  virtual bool IsSymmetric() const { return false; }
};

/// Length of the action from -> to. A plain sqrt, not std::hypot: field-scale values cannot
/// overflow, and hypot's care costs more than the rest of a formula.
inline double ActionLength(const ActionQuery& query) {
  return std::sqrt((query.to - query.from).SquaredNorm());
}

/// The normal curve of eq 7.2 with p = d * sqrt(2 pi), so that it peaks at 1 at the best
/// distance to action: exp(-(distance - best)^2 / (2 deviation^2)).
inline double IdealDistanceCurve(double distance_m, double best_distance_m, double deviation_m) {
  const double e = distance_m - best_distance_m;
  return std::exp(-(e * e) / (2 * deviation_m * deviation_m));
}

/// The opponent influence of eq 7.3 on the segment query.from -> query.to, as SPEC.md settles
/// it: an opponent counts only when its projection on the line falls strictly between the two
/// ends and its distance delta to the line is below the influence radius
/// robot_size_m * influence_factor; it then multiplies by delta / (robot_size_m *
/// influence_factor), and delta < robot_size_m blocks the line (the product is 0). Returns the
/// product over all opponents (1 when none counts). Without `explain` it stops at the first block.
inline double LineInfluence(const ActionQuery& query, double robot_size_m, double influence_factor,
                            std::vector<Influence>* explain) {
  const Vec2 d = query.to - query.from;
  const double length2 = d.SquaredNorm();
  if (!(length2 > 0)) return 1;  // no segment, nothing lies between its ends
  const double length = std::sqrt(length2);
  const double radius_m = robot_size_m * influence_factor;
  // Compare |cross| with radius * length instead of dividing for every opponent.
  const double radius_cross = radius_m * length;
  double product = 1;
  for (std::size_t i = 0; i < query.opponents.size(); ++i) {
    const Vec2 v = query.opponents[i] - query.from;
    const double t = v.Dot(d);
    if (!(t > 0 && t < length2)) continue;
    const double cross = std::abs(d.Cross(v));
    if (!(cross < radius_cross)) continue;
    const double delta_m = cross / length;
    const double factor = delta_m < robot_size_m ? 0.0 : delta_m / radius_m;
    product *= factor;
    if (explain) {
      explain->push_back({static_cast<int>(i), delta_m, factor});
    } else if (factor == 0) {
      return 0;
    }
  }
  return product;
}

}  // namespace pbs::sdk
