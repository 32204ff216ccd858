// The default pass formula (seed 7.5.1, eq 7.2-7.3 as SPEC.md settles them): the probability
// that a pass from one of our robots reaches another.
//
//   tp   = exp(-(dist - best_distance_m)^2 / (2 deviation_m^2))          (eq 7.2, p = d sqrt(2 pi))
//   prob = tp * prod over opponents of delta / (robot_size_m * influence_factor)          (eq 7.3)
//
// where an opponent counts only when its projection falls strictly between passer and receiver
// and its distance delta to the line is below robot_size_m * influence_factor; delta <
// robot_size_m blocks the pass (prob = 0). Symmetric: the pass a -> b scores as b -> a.
//
// Parameters: best_distance_m (m, default 5), deviation_m (m, 8), robot_size_m (m, 0.5),
// influence_factor (1, 2; the seed's dist_start_infl).
#pragma once

#include "pbs/sdk/formula.h"

namespace pbs::formulas {

class PassProbability : public sdk::Formula {
 public:
  enum Param { kBestDistance, kDeviation, kRobotSize, kInfluenceFactor, kPeak };
  std::vector<sdk::ParamDecl> Parameters() const override;
  double Probability(const sdk::ActionQuery& query, const sdk::Params& params,
                     std::vector<sdk::Influence>* explain) const override;
  bool IsSymmetric() const override { return true; }
};

}  // namespace pbs::formulas
