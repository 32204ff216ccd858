#include "pass_probability.h"

namespace pbs::formulas {

std::vector<sdk::ParamDecl> PassProbability::Parameters() const {
  return {
      sdk::Number("best_distance_m", 5, 0, 30, "m", "pass length with the highest success (BDTA)"),
      sdk::Number("deviation_m", 8, 0.1, 50, "m",
                  "spread of the normal curve around the best distance"),
      sdk::Number("robot_size_m", 0.5, 0, 2, "m",
                  "an opponent nearer than this to the line blocks the pass (S_robot)"),
      sdk::Number("influence_factor", 2, 1, 10, "1",
                  "opponents within robot_size_m times this of the line weaken the pass "
                  "(dist_start_infl)"),
      sdk::Number("peak", 1, 0.01, 1, "1",
                  "the success of the best action (the curve's top; 1 as in eq 7.2), "
                  "what calibration fits to the outcomes")};
}

double PassProbability::Probability(const sdk::ActionQuery& q, const sdk::Params& p,
                                    std::vector<sdk::Influence>* explain) const {
  const double tp =
      p[kPeak] * sdk::IdealDistanceCurve(sdk::ActionLength(q), p[kBestDistance], p[kDeviation]);
  return tp * sdk::LineInfluence(q, p[kRobotSize], p[kInfluenceFactor], explain);
}

}  // namespace pbs::formulas

PBS_REGISTER_PLUGIN(pbs::formulas::PassProbability, "pass_probability")
