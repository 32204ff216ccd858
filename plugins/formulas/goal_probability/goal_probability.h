// The default goal (shot) formula (seed 7.5.1 applied to the goal node, SPEC.md "The strategy
// tick" item 2): the pass curve of eq 7.2 on the distance from the shooter to the centre of the
// opponent goal (ActionQuery::to), times the opponent influence of eq 7.3 on that line.
//
//   tp   = exp(-(dist - best_distance_m)^2 / (2 deviation_m^2))
//   prob = tp * prod over opponents of delta / (robot_size_m * influence_factor)
//
// with the same rule as the pass formula for which opponents count and which block.
// Parameters (its own, independent of the pass formula's): best_distance_m (m, default 5),
// deviation_m (m, 8), robot_size_m (m, 0.5), influence_factor (1, 2).
#pragma once

#include "pbs/sdk/formula.h"

namespace pbs::formulas {

class GoalProbability : public sdk::Formula {
 public:
  enum Param { kBestDistance, kDeviation, kRobotSize, kInfluenceFactor, kPeak };
  std::vector<sdk::ParamDecl> Parameters() const override;
  double Probability(const sdk::ActionQuery& query, const sdk::Params& params,
                     std::vector<sdk::Influence>* explain) const override;
};

}  // namespace pbs::formulas
