#include "goal_probability.h"

namespace pbs::formulas {

std::vector<sdk::ParamDecl> GoalProbability::Parameters() const {
  return {sdk::Number("best_distance_m", 5, 0, 30, "m", "shot distance with the highest success"),
          sdk::Number("deviation_m", 8, 0.1, 50, "m",
                      "spread of the normal curve around the best distance"),
          sdk::Number("robot_size_m", 0.5, 0, 2, "m",
                      "an opponent nearer than this to the line of the shot blocks it (S_robot)"),
          sdk::Number("influence_factor", 2, 1, 10, "1",
                      "opponents within robot_size_m times this of the line weaken the shot "
                      "(dist_start_infl)"),
          sdk::Number("peak", 1, 0.01, 1, "1",
                      "the success of the best action (the curve's top; 1 as in eq 7.2), "
                      "what calibration fits to the outcomes")};
}

double GoalProbability::Probability(const sdk::ActionQuery& q, const sdk::Params& p,
                                    std::vector<sdk::Influence>* explain) const {
  const double tp =
      p[kPeak] * sdk::IdealDistanceCurve(sdk::ActionLength(q), p[kBestDistance], p[kDeviation]);
  return tp * sdk::LineInfluence(q, p[kRobotSize], p[kInfluenceFactor], explain);
}

}  // namespace pbs::formulas

PBS_REGISTER_PLUGIN(pbs::formulas::GoalProbability, "goal_probability")
