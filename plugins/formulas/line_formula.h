// The formula of eq 7.2-7.3 (seed 7.5.1, as SPEC.md settles them), shared by the two default
// formulae: pass_probability (a pass between two of our robots) and goal_probability (a shot,
// scored on the line to the centre of the opponent goal, ActionQuery::to).
//
//   tp   = peak * exp(-(dist - best_distance_m)^2 / (2 deviation_m^2))   (eq 7.2, p = d sqrt(2 pi))
//   prob = tp * prod over opponents of delta / (robot_size_m * influence_factor)          (eq 7.3)
//
// where an opponent counts only when its projection falls strictly between the two ends of the
// line and its distance delta to it is below robot_size_m * influence_factor; delta <
// robot_size_m blocks the action (prob = 0). Each plugin has its own parameters, with the same
// names and defaults: best_distance_m (m, 5), deviation_m (m, 8), robot_size_m (m, 0.5),
// influence_factor (1, 2; the seed's dist_start_infl), peak (1, 1: eq 7.2's top, which
// calibration may lower, docs/calibration.md). The pass formula is symmetric (a -> b
// scores as b -> a); the goal formula is only ever asked about shots.
#pragma once

#include "pbs/sdk/formula.h"

namespace pbs::formulas {

template <bool kSymmetric>
class LineFormula final : public sdk::Formula {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("best_distance_m", 5, 0, 30, "m",
                  "length of the action (pass, or shot at the goal's centre) with the highest "
                  "success (BDTA)"),
      sdk::Number("deviation_m", 8, 0.1, 50, "m",
                  "spread of the normal curve around the best distance"),
      sdk::Number("robot_size_m", 0.5, 0, 2, "m",
                  "an opponent nearer than this to the line blocks the action (S_robot)"),
      sdk::Number("influence_factor", 2, 1, 10, "1",
                  "opponents within robot_size_m times this of the line weaken the action "
                  "(dist_start_infl)"),
      sdk::Number("peak", 1, 0.01, 1, "1",
                  "the success of the best action (the curve's top; 1 as in eq 7.2), what "
                  "calibration fits to the outcomes")};
  static constexpr sdk::ParamKey kBestDistance = kParams.Key("best_distance_m");
  static constexpr sdk::ParamKey kDeviation = kParams.Key("deviation_m");
  static constexpr sdk::ParamKey kRobotSize = kParams.Key("robot_size_m");
  static constexpr sdk::ParamKey kInfluenceFactor = kParams.Key("influence_factor");
  static constexpr sdk::ParamKey kPeak = kParams.Key("peak");

  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  double Probability(const sdk::ActionQuery& q, const sdk::Params& p,
                     std::vector<sdk::Influence>* explain) const override {
    const double tp =
        p[kPeak] * sdk::IdealDistanceCurve(sdk::ActionLength(q), p[kBestDistance], p[kDeviation]);
    return tp * sdk::LineInfluence(q, p[kRobotSize], p[kInfluenceFactor], explain);
  }
  bool IsSymmetric() const override { return kSymmetric; }
};

}  // namespace pbs::formulas
