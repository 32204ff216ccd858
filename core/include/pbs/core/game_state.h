// The game-state machine (seed 7.11): what the RefBox's commands mean for the tick.
//
// - STOP (and HALF_TIME, END_GAME, GAMEOVER, RESET, the half starts): every robot gets Stop.
// - A set piece (KICKOFF, FREEKICK, GOALKICK, THROWIN, CORNER, PENALTY for either team, and
//   DROP_BALL): robots position by the strategy, but nobody gets Attack before START. In theirs,
//   our robots keep `set_piece_distance_m` from the ball (and our half at their kickoff); in
//   ours, the robot nearest the ball takes it: it waits behind the ball, and its first Attack
//   after START carries the slow-approach flag.
// - START: play. PARK: every robot goes to its park position off the side line.
// - GOAL / SUBGOAL count the score. Cards, repairs, substitutions, IS_ALIVE, WELCOME and the test
//   mode change nothing here (the recorder keeps them).
// Not for the TCP protocol (the RefBox client) nor for choosing skills (the tick).
#pragma once

#include "pbs/sdk/world.h"

namespace pbs {

enum class GamePhase : std::uint8_t {
  kStopped,   ///< everybody Stop
  kSetPiece,  ///< position, no Attack, wait for START
  kPlaying,
  kParked,  ///< go to the park positions
  kEnded,   ///< half time or end of game: Stop
};

const char* ToString(GamePhase phase);

struct GameStateParams {
  double set_piece_distance_m = 3.0;  ///< MSL: opponents keep 3 m at a set piece
};

class GameStateMachine {
 public:
  /// Starts in kPlaying so a situation with no RefBox state is simply played (SPEC.md).
  GameStateMachine() = default;

  /// Applies one RefBox command (about `team`) at `time_s`.
  void Apply(sdk::RefboxCommand command, sdk::TeamSide team, double time_s);

  GamePhase phase() const { return phase_; }
  /// The set piece being taken (or that was taken last before START).
  sdk::RefboxCommand set_piece() const { return set_piece_; }
  sdk::TeamSide set_piece_team() const { return set_piece_team_; }
  /// True between START of our set piece and the first Attack the tick hands out.
  bool slow_attack_pending() const { return slow_attack_pending_; }
  void ConsumeSlowAttack() { slow_attack_pending_ = false; }
  /// Seconds since the phase began.
  double PhaseAge(double time_s) const { return time_s - since_s_; }
  int score_ours() const { return score_ours_; }
  int score_theirs() const { return score_theirs_; }
  int half() const { return half_; }
  sdk::RefboxCommand last_command() const { return last_command_; }
  sdk::TeamSide last_team() const { return last_team_; }

  /// The RefBox part of a World (for conditions, the situation JSON and the recorder).
  sdk::GameState AsGameState() const;

 private:
  GamePhase phase_ = GamePhase::kPlaying;
  sdk::RefboxCommand set_piece_ = sdk::RefboxCommand::kStart;
  sdk::TeamSide set_piece_team_ = sdk::TeamSide::kBoth;
  sdk::RefboxCommand last_command_ = sdk::RefboxCommand::kStart;
  sdk::TeamSide last_team_ = sdk::TeamSide::kBoth;
  bool slow_attack_pending_ = false;
  double since_s_ = 0;
  int score_ours_ = 0, score_theirs_ = 0;
  int half_ = 1;
};

/// True for the commands that start a set piece.
bool IsSetPiece(sdk::RefboxCommand command);

}  // namespace pbs
