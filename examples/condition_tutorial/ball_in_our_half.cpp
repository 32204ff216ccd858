// The tutorial condition: ball_in_our_half. True when the ball is on our side of the line
// x = x_m (our goal is at -x; every world PBS hands a plugin is in our team's frame), with a
// hysteresis band: once true it stays true until the ball is past x_m + margin_m, once false it
// needs the ball behind x_m - margin_m, so a ball rolling along the line does not flip the tree
// every tick. Fresh node memory starts false. A ball nobody sees keeps the last outcome.
//
// In a tree it is a test like any other; its two branches take labels of the tree's choosing:
//   {"condition": "ball_in_our_half", "params": {"margin_m": 1},
//    "OurHalf": { ... }, "!OurHalf": { ... }}
//
// One C++ file, one manifest, one CMake call; PBS is not rebuilt.
#include <pbs/sdk/condition.h>

namespace {

class BallInOurHalf : public pbs::sdk::Condition {
 public:
  static constexpr pbs::sdk::ParamTable kParams{
      pbs::sdk::Number("x_m", 0, -9, 9, "m", "the line (0: the halfway line)"),
      pbs::sdk::Number("margin_m", 0.5, 0, 3, "m", "hysteresis either side of the line")};
  static constexpr pbs::sdk::ParamKey kLine = kParams.Key("x_m");
  static constexpr pbs::sdk::ParamKey kMargin = kParams.Key("margin_m");
  std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }

  // `memory` belongs to this node (and robot, in a player tree) and survives between ticks: the
  // SDK's Hysteresis keeps the last outcome in it. Plugins themselves stay stateless.
  bool Evaluate(const pbs::sdk::ConditionContext& c, const pbs::sdk::Params& p,
                pbs::sdk::NodeMemory& memory) const override {
    if (!c.world->ball.known) return memory.initialised && memory.last;
    // "In our half" is "-x at least -x_m": the SDK's hysteresis is on a value reaching a threshold.
    return pbs::sdk::Hysteresis(memory, -c.world->ball.position.x, -p[kLine], p[kMargin], c.time_s);
  }
};

}  // namespace

PBS_REGISTER_PLUGIN(BallInOurHalf, "ball_in_our_half")
