// A goal (shot) formula that looks at the whole goal mouth instead of the line to its centre:
// the normal curve of eq 7.2 on the distance to the goal's centre, times the fraction of the
// mouth's angle, as seen from the shooter, that no opponent covers.
//
//   tp    = exp(-(dist - best_distance_m)^2 / (2 deviation_m^2))
//   mouth = [atan2(y_c - w/2 - y_s, x_g - x_s), atan2(y_c + w/2 - y_s, x_g - x_s)]
//   each opponent: a disc of radius r = robot_size_m at distance D from the shooter, direction
//                  phi, shadows [phi - asin(r/D), phi + asin(r/D)]
//   prob  = tp * (1 - |union of the shadows within the mouth| / |mouth|)
//
// (x_g, y_c) is ActionQuery::to, the centre of the opponent goal; w the field's goal width.
// An opponent counts when its centre is in front of the goal line (x < x_g) and ahead of the
// shooter (its projection on shooter -> goal centre is positive); an opponent whose disc covers
// the shooter (D <= r) covers the whole mouth. A shooter on or behind the goal line sees no
// mouth: prob = 0. Unlike goal_probability there is no separate line influence: an opponent on
// the line to the centre only shadows its own part of the mouth, so a shot past it still counts.
//
// Parameters: best_distance_m (m, default 5), deviation_m (m, 8), robot_size_m (m, 0.5, the
// radius of an opponent's disc), peak (1, 1: the curve's top, which calibration may lower).
#pragma once

#include "pbs/sdk/formula.h"

namespace pbs::formulas {

class GoalOpenAngle : public sdk::Formula {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("best_distance_m", 5, 0, 30, "m", "shot distance with the highest success"),
      sdk::Number("deviation_m", 8, 0.1, 50, "m",
                  "spread of the normal curve around the best distance"),
      sdk::Number("robot_size_m", 0.5, 0, 2, "m",
                  "radius of the disc an opponent shadows the goal mouth with"),
      sdk::Number("peak", 1, 0.01, 1, "1",
                  "the success of the best action (the curve's top; 1 as in eq 7.2), what "
                  "calibration fits to the outcomes")};
  static constexpr sdk::ParamKey kBestDistance = kParams.Key("best_distance_m");
  static constexpr sdk::ParamKey kDeviation = kParams.Key("deviation_m");
  static constexpr sdk::ParamKey kRobotSize = kParams.Key("robot_size_m");
  static constexpr sdk::ParamKey kPeak = kParams.Key("peak");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  double Probability(const sdk::ActionQuery& query, const sdk::Params& params,
                     std::vector<sdk::Influence>* explain) const override;
  /// The uncovered fraction of the mouth alone, in [0, 1] (for tests and the docs).
  static double OpenFraction(const sdk::ActionQuery& query, double robot_size_m,
                             std::vector<sdk::Influence>* explain);
};

}  // namespace pbs::formulas
