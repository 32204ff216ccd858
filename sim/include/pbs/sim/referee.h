// The automatic referee of simulated matches: watches a SimWorld and decides the RefBox
// commands a human referee would send (seed chapter 6, SPEC "Simulator"): the halves, the
// kickoffs (the team that conceded kicks off), goals, throw-ins, corners and goal kicks by who
// touched the ball last, each restart as STOP -> set piece (ball placed) -> a positioning wait ->
// START. Calls are plain data; the match frames them as RefBox protocol messages (JSON text,
// NUL-terminated, refbox/protocol.h) for each team, so the strategy reads them exactly as it
// reads a real RefBox. Not for sockets (pbs sim can send them through a RefboxServer) nor for
// fouls: the simulator has no free kicks, penalties or cards.
//
// @code
//   pbs::sim::Referee ref(pbs::sim::RefereeConfig{}, world.config());
//   std::vector<pbs::sim::RefereeCall> calls;
//   ref.Update(world, calls);  // after every world step
// @endcode
#pragma once

#include <array>
#include <vector>

#include "pbs/sdk/world.h"
#include "pbs/sim/sim_world.h"

namespace pbs::sim {

struct RefereeConfig {
  double duration_s = 1200;      ///< whole match, simulated
  double half_s = 0;             ///< one half; 0: duration_s / 2
  double restart_delay_s = 2.0;  ///< from the set piece to START: robots position themselves
  double goal_pause_s = 1.0;     ///< from GOAL (STOP) to the kickoff
  /// At START, robots of the team not taking the set piece that are nearer the ball than this
  /// are moved out to it (the MSL's 3 m); 0 leaves them where they are.
  double set_piece_radius_m = 3.0;
  /// Goal kicks are taken this far in front of the goal line, corners this far inside both lines.
  double goal_kick_distance_m = 1.0;
  double corner_inset_m = 0.3;
  /// A ball nobody touches this long in play is dropped where it lies (0: never).
  double idle_drop_s = 20.0;
  /// A dropped ball is put at least this far inside the field lines (out of goals and corners).
  double drop_inset_m = 0.5;
  int first_kickoff_team = 0;
};

/// One RefBox command. `team` is the team it is about (0, 1), or -1 for both.
struct RefereeCall {
  double time_s = 0;
  sdk::RefboxCommand command = sdk::RefboxCommand::kStop;
  int team = -1;
};

class Referee {
 public:
  /// Throws pbs::Error for a non-positive duration or a negative delay.
  Referee(const RefereeConfig& config, const SimConfig& world);

  /// Looks at the world after a step and appends the commands due now to `out`; places the
  /// ball and the robots for restarts.
  void Update(SimWorld& world, std::vector<RefereeCall>& out);

  /// What the referee would call for a ball that left over `out`'s line (kThrowin, kCorner or
  /// kGoalkick), for which team, and where the ball is put back. Pure, for tests.
  struct Restart {
    sdk::RefboxCommand command = sdk::RefboxCommand::kThrowin;
    int team = 0;
    sdk::Vec2 ball;
  };
  Restart RestartFor(const OutEvent& out) const;

  /// A command from a person at the RefBox (the GUI's RefBox buttons), taken before the next
  /// Update and appended to `out` like the referee's own calls. STOP (and PARK, or a set piece)
  /// hands the game to the person: nothing restarts by itself and balls out or in a goal are not
  /// called until START, which gives the game back to the automatic referee (robots too near
  /// the ball at a set piece are moved out first). KICKOFF also puts the ball on the centre spot,
  /// GOAL counts a goal for the team, END_GAME ends the match. Team -1 is both.
  void Manual(SimWorld& world, const RefereeCall& call, std::vector<RefereeCall>& out);
  /// True while a person holds the game (after a manual STOP or set piece, until START).
  bool manual() const { return phase_ == Phase::kManual; }

  const std::array<int, kTeams>& score() const { return score_; }
  bool finished() const { return phase_ == Phase::kOver; }
  /// True between START and the next STOP.
  bool playing() const { return phase_ == Phase::kPlaying; }
  int half() const { return half_; }
  /// The team that kicks off next (after a goal: the one that conceded).
  int next_kickoff_team() const { return kickoff_team_; }
  const RefereeConfig& config() const { return cfg_; }
  int throw_ins() const { return counts_[0]; }
  int corners() const { return counts_[1]; }
  int goal_kicks() const { return counts_[2]; }
  int drop_balls() const { return counts_[3]; }

 private:
  enum class Phase { kBefore, kWaitStart, kPlaying, kGoalPause, kManual, kOver };
  void Call(double t, sdk::RefboxCommand c, int team, std::vector<RefereeCall>& out);
  void Kickoff(SimWorld& world, int team, std::vector<RefereeCall>& out);
  void SetPiece(SimWorld& world, sdk::RefboxCommand c, int team, sdk::Vec2 ball,
                std::vector<RefereeCall>& out);
  void ClearRadius(SimWorld& world);
  /// Where a ball lying at `ball` is dropped: the nearest point drop_inset_m inside the lines.
  sdk::Vec2 DropSpot(sdk::Vec2 ball) const;

  RefereeConfig cfg_;
  SimConfig world_;
  Phase phase_ = Phase::kBefore;
  double phase_until_s_ = 0;
  int half_ = 0;
  int kickoff_team_ = 0;
  int set_piece_team_ = -1;
  sdk::Vec2 set_piece_ball_;
  int goals_seen_ = 0, outs_seen_ = 0;
  std::array<int, kTeams> score_{};
  std::array<int, 4> counts_{};
  double last_touch_change_s_ = 0;
  int last_touch_team_ = -1, last_touch_id_ = 0;
};

}  // namespace pbs::sim
