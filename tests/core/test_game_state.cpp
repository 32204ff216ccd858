#include "pbs/core/error.h"
#include "pbs/core/formation.h"
#include "pbs/core/game_state.h"
#include "test_util.h"

namespace pbs {
namespace {

using sdk::RefboxCommand;
using sdk::TeamSide;

TEST(GameState, PlaysWithoutRefbox) {
  GameStateMachine g;
  EXPECT_EQ(g.phase(), GamePhase::kPlaying);
}

TEST(GameState, OurSetPieceThenStartArmsSlowAttackOnce) {
  GameStateMachine g;
  g.Apply(RefboxCommand::kStop, TeamSide::kBoth, 1);
  EXPECT_EQ(g.phase(), GamePhase::kStopped);
  g.Apply(RefboxCommand::kCorner, TeamSide::kOurs, 2);
  EXPECT_EQ(g.phase(), GamePhase::kSetPiece);
  EXPECT_EQ(g.set_piece(), RefboxCommand::kCorner);
  EXPECT_EQ(g.set_piece_team(), TeamSide::kOurs);
  EXPECT_FALSE(g.slow_attack_pending());
  g.Apply(RefboxCommand::kStart, TeamSide::kBoth, 5);
  EXPECT_EQ(g.phase(), GamePhase::kPlaying);
  EXPECT_TRUE(g.slow_attack_pending());
  EXPECT_DOUBLE_EQ(g.PhaseAge(6), 1);
  g.ConsumeSlowAttack();
  EXPECT_FALSE(g.slow_attack_pending());
}

TEST(GameState, TheirSetPieceAndDropBallDoNotArmSlowAttack) {
  GameStateMachine g;
  g.Apply(RefboxCommand::kFreekick, TeamSide::kTheirs, 0);
  g.Apply(RefboxCommand::kStart, TeamSide::kBoth, 1);
  EXPECT_FALSE(g.slow_attack_pending());
  g.Apply(RefboxCommand::kDropBall, TeamSide::kBoth, 2);
  EXPECT_EQ(g.set_piece_team(), TeamSide::kBoth);
  g.Apply(RefboxCommand::kStart, TeamSide::kBoth, 3);
  EXPECT_FALSE(g.slow_attack_pending());
}

TEST(GameState, ScoreHalvesParkEndAndReset) {
  GameStateMachine g;
  g.Apply(RefboxCommand::kGoal, TeamSide::kOurs, 0);
  g.Apply(RefboxCommand::kGoal, TeamSide::kOurs, 0);
  g.Apply(RefboxCommand::kGoal, TeamSide::kTheirs, 0);
  g.Apply(RefboxCommand::kSubgoal, TeamSide::kOurs, 0);
  EXPECT_EQ(g.score_ours(), 1);
  EXPECT_EQ(g.score_theirs(), 1);
  g.Apply(RefboxCommand::kSecondHalf, TeamSide::kBoth, 0);
  EXPECT_EQ(g.half(), 2);
  EXPECT_EQ(g.phase(), GamePhase::kStopped);
  g.Apply(RefboxCommand::kPark, TeamSide::kBoth, 0);
  EXPECT_EQ(g.phase(), GamePhase::kParked);
  g.Apply(RefboxCommand::kHalfTime, TeamSide::kBoth, 0);
  EXPECT_EQ(g.phase(), GamePhase::kEnded);
  g.Apply(RefboxCommand::kReset, TeamSide::kBoth, 0);
  EXPECT_EQ(g.score_ours(), 0);
  EXPECT_EQ(g.phase(), GamePhase::kStopped);
  const sdk::GameState s = g.AsGameState();
  EXPECT_EQ(s.command, RefboxCommand::kReset);
}

TEST(GameState, InformationalCommandsChangeNothing) {
  GameStateMachine g;
  for (auto c :
       {RefboxCommand::kWelcome, RefboxCommand::kYellowCard, RefboxCommand::kRepair,
        RefboxCommand::kSubstitution, RefboxCommand::kIsAlive, RefboxCommand::kTestmodeOn}) {
    g.Apply(c, TeamSide::kOurs, 0);
    EXPECT_EQ(g.phase(), GamePhase::kPlaying) << static_cast<int>(c);
  }
}

TEST(Formations, ShippedFileLoadsAndBadOnesAreNamed) {
  const Formations f = LoadFormations(std::string(PBS_SOURCE_DIR) + "/config/formations.json", {});
  EXPECT_EQ(f.Offensive().zones.size(), 4u);
  EXPECT_EQ(f.Defensive().name, "diamond_defensive");
  EXPECT_THROW_MSG(
      LoadFormations(test::DataPath("formations/bad_zone.json"), {}), Error,
      "bad_zone\\.json: /formations/d/zones/1/x: zone \\(15, 0\\) m is outside the field");
  EXPECT_THROW_MSG(
      LoadFormations(test::DataPath("formations/bad_name.json"), {}), Error,
      "bad_name\\.json: /defensive: no formation 'diamnd' \\(did you mean 'diamond'\\?\\)");
}

}  // namespace
}  // namespace pbs
