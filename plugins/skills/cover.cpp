// Cover (skill 5, seed 7.3 and 7.10.2): stand on the line between two points, facing the second.
// The tick hands it out as a marker: the Hungarian algorithm assigns each covering robot an
// opponent. The base station sends (X1, Y1) = our goal, (X2, Y2) = that opponent (the ball when
// there is none), and A = `aggressiveness`: the fraction of the way from the goal to the
// opponent (1 presses the opponent, 0 stays on the goal). The robot keeps `gap_m` off the
// opponent. With `cut_pass`, a robot covering a receiver of the opponents' most probable play
// (SkillContext::opponent_play, the seed's 10.1) stands on the line of the pass to it instead:
// the first point is that pass's passer, so the pass is the edge it cuts.
#include "motion.h"

namespace pbs::skills {

class Cover : public sdk::Skill {
 public:
  static constexpr sdk::ParamTable kParams{
      sdk::Number("aggressiveness", 0.75, 0, 1, "1",
                  "A: fraction of the way from our goal to the opponent"),
      sdk::Number("gap_m", 0.7, 0.3, 3, "m", "closest approach to the covered opponent"),
      sdk::Number("speed_m_s", 2.5, 0.1, 5, "m/s", "speed"),
      sdk::Boolean("cut_pass", true,
                   "cover a receiver of the opponents' play on the line from its passer")};
  static constexpr sdk::ParamKey kAggressiveness = kParams.Key("aggressiveness");
  static constexpr sdk::ParamKey kGap = kParams.Key("gap_m");
  static constexpr sdk::ParamKey kSpeed = kParams.Key("speed_m_s");
  static constexpr sdk::ParamKey kCutPass = kParams.Key("cut_pass");
  std::vector<sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
  sdk::SkillDecl Declare() const override {
    return {sdk::kSkillCover,
            "Cover",
            sdk::SkillRole::kMarker,
            {sdk::ArgX("X_1", "the line's first point (our goal, or the passer it cuts)"),
             sdk::ArgY("Y_1", "the line's first point (our goal, or the passer it cuts)"),
             sdk::ArgX("X_2", "the line's second point, faced (the covered opponent)"),
             sdk::ArgY("Y_2", "the line's second point, faced (the covered opponent)"),
             sdk::ArgNumber("A", 0, 1, "1", "fraction of the way from the first point")},
            {[] {
              sdk::SkillMark m;
              m.shape = sdk::SkillMark::Shape::kDottedLine;
              m.from = 0;
              m.to = 2;
              m.rgb = 0xc8c8c8;
              m.width_px = 1.5;
              return m;
            }()}};
  }
  void Arguments(const sdk::SkillContext& ctx, const sdk::Params& p, sdk::SkillCommand& cmd,
                 sdk::BallIntent&) const override {
    sdk::Vec2 a = ctx.field->our_goal();
    if (p[kCutPass] != 0 && ctx.has_opponent() && ctx.opponent_play) {
      const std::vector<int>& path = ctx.opponent_play->path;
      const int k = ctx.opponent_play->PathPosition(ctx.opponent);
      if (k > 0 && path[static_cast<std::size_t>(k - 1)] >= 0)
        a = ctx.world->opponents[static_cast<std::size_t>(path[static_cast<std::size_t>(k - 1)])]
                .position;
    }
    const sdk::Vec2 b = ctx.has_opponent()
                            ? ctx.world->opponents[static_cast<std::size_t>(ctx.opponent)].position
                            : ctx.world->ball.position;
    cmd.args = {a.x, a.y, b.x, b.y, p[kAggressiveness], 0, 0};
  }
  void Step(const sdk::RobotView& me, const sdk::SkillCommand& cmd, const sdk::Params& p,
            sdk::SkillMemory&, sdk::Actuation& out) const override {
    out = sdk::Actuation{};
    const sdk::Vec2 a{cmd.args[0], cmd.args[1]}, b{cmd.args[2], cmd.args[3]};
    const double len = sdk::Distance(a, b);
    double t = std::clamp(cmd.args[4], 0.0, 1.0);
    if (len > 1e-6) t = std::min(t, std::max(0.0, 1.0 - p[kGap] / len));
    const sdk::Vec2 spot = a + (b - a) * t;
    out.velocity_m_s = DriveTo(me, spot, p[kSpeed]);
    out.angular_velocity_rad_s = TurnTo(me, Heading(me.pose.position(), b));
  }
};

}  // namespace pbs::skills

PBS_REGISTER_PLUGIN(pbs::skills::Cover, "cover")
