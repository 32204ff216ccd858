// The tutorial formula: race_pass. A pass from A to B is a race. For each opponent, the point of
// the segment nearest it is where it can cut the ball off: the ball needs s / ball_speed to get
// there (s: its distance from A along the pass), the opponent (d - reach) / robot_speed (d: its
// distance to the line, less how far its body and dribbler reach). The opponent leaves the pass
// alone with the logistic chance of the time margin,
//
//   factor = 1 / (1 + exp(-(t_opponent - t_ball) / sharpness))     (0.5 when they arrive together)
//
// and the pass succeeds with exp(-L / range) times every factor, L its length (a long pass
// loses accuracy and speed). Only opponents whose nearest point lies strictly between A and B
// race; one behind the passer or beyond the receiver does not. A shot is the same race to the
// goal's centre.
//
// One C++ file, one manifest, one CMake call; PBS is not rebuilt. The strategy config picks it:
// "formulas": {"pass": "race_pass"}.
#include <algorithm>
#include <cmath>

#include <pbs/sdk/formula.h>

namespace {

class RacePass : public pbs::sdk::Formula {
 public:
  // Declared in code: the manifest and the strategy config may only override these (and
  // `pbs calibrate` fits them within these ranges). Each value is read by the key of its name.
  static constexpr pbs::sdk::ParamTable kParams{
      pbs::sdk::Number("ball_speed_m_s", 5, 0.5, 20, "m/s", "mean speed of a passed ball"),
      pbs::sdk::Number("robot_speed_m_s", 2, 0.1, 6, "m/s", "an opponent's top speed"),
      pbs::sdk::Number("reach_m", 0.3, 0, 1.5, "m", "how far an opponent reaches from its centre"),
      pbs::sdk::Number("sharpness_s", 0.25, 0.01, 5, "s", "how sure a time margin is"),
      pbs::sdk::Number("range_m", 20, 1, 200, "m", "length at which the decay is 1/e")};
  static constexpr pbs::sdk::ParamKey kBallSpeed = kParams.Key("ball_speed_m_s");
  static constexpr pbs::sdk::ParamKey kRobotSpeed = kParams.Key("robot_speed_m_s");
  static constexpr pbs::sdk::ParamKey kReach = kParams.Key("reach_m");
  static constexpr pbs::sdk::ParamKey kSharpness = kParams.Key("sharpness_s");
  static constexpr pbs::sdk::ParamKey kRange = kParams.Key("range_m");
  std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }

  // Called for every edge every tick: no allocation unless `explain` asks for the influences.
  double Probability(const pbs::sdk::ActionQuery& q, const pbs::sdk::Params& p,
                     std::vector<pbs::sdk::Influence>* explain) const override {
    const double length = pbs::sdk::ActionLength(q);
    double probability = std::exp(-length / p[kRange]);
    if (length <= 0) return probability;
    const pbs::sdk::Vec2 along = (q.to - q.from) * (1 / length);
    for (std::size_t i = 0; i < q.opponents.size(); ++i) {
      const pbs::sdk::Vec2 rel = q.opponents[i] - q.from;
      const double s = rel.x * along.x + rel.y * along.y;
      if (s <= 0 || s >= length) continue;  // behind the passer or beyond the receiver
      const double d = std::abs(rel.x * along.y - rel.y * along.x);
      const double t_ball = s / p[kBallSpeed];
      const double t_opponent = std::max(0.0, d - p[kReach]) / p[kRobotSpeed];
      const double factor = 1 / (1 + std::exp(-(t_opponent - t_ball) / p[kSharpness]));
      probability *= factor;
      if (explain) explain->push_back({static_cast<int>(i), d, factor});
    }
    return probability;
  }
  // Not symmetric: the race depends on which end the ball leaves from.
};

}  // namespace

PBS_REGISTER_PLUGIN(RacePass, "race_pass")
