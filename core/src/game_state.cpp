#include "pbs/core/game_state.h"

namespace pbs {

using sdk::RefboxCommand;
using sdk::TeamSide;

const char* ToString(GamePhase phase) {
  switch (phase) {
    case GamePhase::kStopped:
      return "stopped";
    case GamePhase::kSetPiece:
      return "set_piece";
    case GamePhase::kPlaying:
      return "playing";
    case GamePhase::kParked:
      return "parked";
    case GamePhase::kEnded:
      return "ended";
  }
  return "stopped";
}

bool IsSetPiece(RefboxCommand c) {
  switch (c) {
    case RefboxCommand::kKickoff:
    case RefboxCommand::kFreekick:
    case RefboxCommand::kGoalkick:
    case RefboxCommand::kThrowin:
    case RefboxCommand::kCorner:
    case RefboxCommand::kPenalty:
    case RefboxCommand::kDropBall:
      return true;
    default:
      return false;
  }
}

void GameStateMachine::Apply(RefboxCommand command, TeamSide team, double time_s) {
  last_command_ = command;
  last_team_ = team;
  const GamePhase before = phase_;
  if (IsSetPiece(command)) {
    phase_ = GamePhase::kSetPiece;
    set_piece_ = command;
    set_piece_team_ = command == RefboxCommand::kDropBall ? TeamSide::kBoth : team;
    slow_attack_pending_ = false;
  } else {
    switch (command) {
      case RefboxCommand::kStart:
        // Only our own restart earns the slow first touch; a drop ball is contested at speed.
        slow_attack_pending_ = phase_ == GamePhase::kSetPiece && set_piece_team_ == TeamSide::kOurs;
        phase_ = GamePhase::kPlaying;
        break;
      case RefboxCommand::kStop:
        phase_ = GamePhase::kStopped;
        slow_attack_pending_ = false;
        break;
      case RefboxCommand::kPark:
        phase_ = GamePhase::kParked;
        break;
      case RefboxCommand::kFirstHalf:
      case RefboxCommand::kFirstHalfOvertime:
        half_ = command == RefboxCommand::kFirstHalf ? 1 : 3;
        phase_ = GamePhase::kStopped;
        break;
      case RefboxCommand::kSecondHalf:
      case RefboxCommand::kSecondHalfOvertime:
        half_ = command == RefboxCommand::kSecondHalf ? 2 : 4;
        phase_ = GamePhase::kStopped;
        break;
      case RefboxCommand::kHalfTime:
      case RefboxCommand::kEndGame:
      case RefboxCommand::kGameOver:
      case RefboxCommand::kEndPart:
        phase_ = GamePhase::kEnded;
        break;
      case RefboxCommand::kReset:
        *this = GameStateMachine();
        phase_ = GamePhase::kStopped;
        last_command_ = command;
        break;
      case RefboxCommand::kGoal:
        (team == TeamSide::kOurs ? score_ours_ : score_theirs_) += 1;
        break;
      case RefboxCommand::kSubgoal:
        if (team == TeamSide::kOurs && score_ours_ > 0) --score_ours_;
        if (team == TeamSide::kTheirs && score_theirs_ > 0) --score_theirs_;
        break;
      default:
        // WELCOME, cards, repairs, substitutions, IS_ALIVE, test mode: nothing to do here.
        break;
    }
  }
  if (phase_ != before || IsSetPiece(command)) since_s_ = time_s;
}

sdk::GameState GameStateMachine::AsGameState() const {
  sdk::GameState g;
  g.command = last_command_;
  g.team = last_team_;
  g.score_ours = score_ours_;
  g.score_theirs = score_theirs_;
  return g;
}

}  // namespace pbs
