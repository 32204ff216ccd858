// The world model: what the strategy knows at one instant. Plain data, shared by the strategy,
// the simulator and the GUI, serialised to JSON by core (the situation format of SPEC.md).
// Not for raw robot reports (those are messages of the robot link), nor for decisions.
#pragma once

#include <cstdint>
#include <vector>

#include "pbs/sdk/geometry.h"

namespace pbs::sdk {

/// Who holds the ball.
enum class BallOwner : std::uint8_t { kNone, kOurs, kOpponent };

struct Ball {
  Vec2 position;
  Vec2 velocity;          ///< m/s
  double z_m = 0;         ///< height of the ball's centre above the floor minus its radius
  double confidence = 1;  ///< 0..1, fused
  bool known = true;      ///< false when no robot has seen it recently
  BallOwner owner = BallOwner::kNone;
  int owner_id = -1;  ///< our robot's id when owner == kOurs
};

struct TeamRobot {
  int id = 0;  ///< shirt number, 1 is the goalkeeper by convention
  Pose pose;
  Vec2 velocity;
  bool goalkeeper = false;
  bool holds_ball = false;
};

struct Opponent {
  Vec2 position;
  Vec2 velocity;
  double confidence = 1;
};

/// Every command of the RefBox protocol (version 2.x).
enum class RefboxCommand : std::uint8_t {
  kStart,
  kStop,
  kDropBall,
  kPark,
  kFirstHalf,
  kSecondHalf,
  kFirstHalfOvertime,
  kSecondHalfOvertime,
  kHalfTime,
  kEndGame,
  kGameOver,
  kReset,
  kWelcome,
  kKickoff,
  kFreekick,
  kGoalkick,
  kThrowin,
  kCorner,
  kPenalty,
  kGoal,
  kSubgoal,
  kRepair,
  kRepairEnd,
  kYellowCard,
  kDoubleYellow,
  kRedCard,
  kSubstitution,
  kIsAlive,
  kEndPart,
  kTestmodeOn,
  kTestmodeOff,
};

/// Which team a RefBox command is about.
enum class TeamSide : std::uint8_t { kBoth, kOurs, kTheirs };

struct GameState {
  RefboxCommand command = RefboxCommand::kStart;  ///< the last command that set the state
  TeamSide team = TeamSide::kBoth;
  int score_ours = 0;
  int score_theirs = 0;
};

struct World {
  double time_s = 0;
  std::vector<TeamRobot> team;
  std::vector<Opponent> opponents;
  Ball ball;
  GameState game;

  /// Index into `team` of the robot with this id, or -1.
  int IndexOf(int id) const {
    for (std::size_t i = 0; i < team.size(); ++i)
      if (team[i].id == id) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace pbs::sdk
