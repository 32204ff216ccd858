// The simulator's yardstick teams: opponents that are not a strategy but a few rules on the true
// state, so a PBS config can be measured against more than one style of play (`pbs match
// --opponent KIND`). Each plays through the same robot-side skills as our robots (Attack, Kick,
// Receive, Move, Cover, Defend), in its own team frame, and decides once per strategy period.
//
//  - ball-chaser: every robot (the keeper too) Attacks the ball; the holder shoots.
//  - static: every robot Stops where the referee put it.
//  - zone: a keeper and a 2-2 block that keeps its shape and slides with the ball; the field
//    robot nearest a loose ball or our holder goes for it, the others hold their zones; its
//    holder shoots from close in, passes to a free teammate along an open lane when pressed or
//    when one is free ahead, else dribbles forward (within the 3 m rule).
//  - press: a keeper, two field robots on the ball whenever it is not theirs, the other two
//    standing in the lanes to our robots nearest the ball; on the ball it plays like the zone
//    team but shoots from farther out and releases the ball sooner.
// zone and press draw their style (block depth, shooting range, patience on the ball, ...) from
// the match seed: the same seed plays the same match, another seed a slightly different team.
//
// Not for strategy (a PBS opponent is a second Strategy, match.h), nor for physics.
//
// @code
//   auto team = pbs::sim::MakeOpponentTeam(pbs::sim::OpponentKind::kZone, seed);
//   team->Command(world.State(), world.config(), 1, referee.playing(), runner);  // each tick
// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pbs/sim/match.h"
#include "pbs/sim/robot_runner.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

class OpponentTeam {
 public:
  virtual ~OpponentTeam() = default;
  /// Sets the commands of `team`'s robots in `runner` (team frame) from the true state; called
  /// once per strategy period. With `playing` false (play stopped by the referee) every robot
  /// stands still.
  virtual void Command(const SimState& state, const SimConfig& config, int team, bool playing,
                       SimRobotRunner& runner) = 0;
  /// The teammate robot `id`'s current Kick passes to (0: none, or the Kick is a shot).
  virtual int PassReceiver(int id) const {
    (void)id;
    return 0;
  }
};

/// The yardstick team of `kind`, deterministic for `seed`. Throws pbs::Error for kPbs.
std::unique_ptr<OpponentTeam> MakeOpponentTeam(OpponentKind kind, std::uint32_t seed);

/// The kind named `name` ("pbs", "ball-chaser", "static", "zone", "press"), or nullopt.
std::optional<OpponentKind> OpponentKindFromName(const std::string& name);
/// Every name OpponentKindFromName knows, in the order of the enum.
std::vector<std::string> OpponentKindNames();

}  // namespace pbs::sim
