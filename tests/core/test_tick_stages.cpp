// The strategy tick's stages one at a time (pbs/core/tick_stages.h), each on a Context built by
// hand: a world, a play, a game leaf naming skills, and the loaded skill plugins (the built-ins
// and the tutorial's Wave, a real library).
#include <set>

#include "pbs/core/config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/tick_stages.h"
#include "test_util.h"

namespace pbs {
namespace {

using sdk::SkillRole;

class TickStages : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.ScanDir(test::TestPluginDir("wave"), /*must_exist=*/true);
    host_.AddStaticPlugins();
    skills_ = SkillRegistry::Load(host_);
    // Robot 1 keeps goal; 2 holds the ball; 3, 4, 5 are spread upfield.
    for (auto [id, x, y] :
         {std::tuple{1, -10.4, 0.0}, std::tuple{2, -3.0, 1.0}, std::tuple{3, 1.5, 3.5},
          std::tuple{4, 2.5, -3.0}, std::tuple{5, 6.0, 0.5}}) {
      sdk::TeamRobot r;
      r.id = id;
      r.pose = {x, y, 0};
      r.goalkeeper = id == 1;
      world_.team.push_back(r);
    }
    for (auto [x, y] : {std::pair{-4.0, 0.5}, std::pair{0.0, 2.0}, std::pair{1.0, -2.0},
                        std::pair{-6.0, -3.0}, std::pair{9.5, 0.0}}) {
      sdk::Opponent o;
      o.position = {x, y};
      world_.opponents.push_back(o);
    }
    world_.ball.position = {-2.7, 1.0};
  }
  tick::Context Context() {
    return {field_, *skills_, game_, game_params_, params_, memory_, work_, decision_};
  }
  /// Starts a decision on the world, with `skills` as the game leaf's list.
  tick::Context Start(const std::vector<std::string>& skills) {
    leaf_.skills = skills;
    leaf_.skill_ids.clear();
    for (const auto& name : skills) leaf_.skill_ids.push_back(skills_->ByName(name)->decl.id);
    tick::Context c = Context();
    tick::StartDecision(c, world_);
    memory_.marking.assign(world_.team.size(), -1);
    work_.game_leaf = &leaf_;
    return c;
  }
  std::string SkillOf(const tick::Context& c, int index) {
    return skills_->NameOf(c.slot(index).skill);
  }

  PluginHost host_;
  std::shared_ptr<const SkillRegistry> skills_;
  sdk::Field field_;
  GameStateMachine game_;
  GameStateParams game_params_;
  TickParams params_;
  tick::Memory memory_;
  tick::Work work_;
  Decision decision_;
  sdk::World world_;
  TreeLeaf leaf_;
};

TEST_F(TickStages, StartDecisionMakesOneRecordPerRobotAndSaysWhetherPlayStops) {
  decision_.ball_outliers = {4};
  tick::Context c = Start({"Move"});
  ASSERT_EQ(decision_.robots.size(), 5u);
  EXPECT_EQ(c.out(3).id, 4);
  EXPECT_TRUE(c.out(3).ball_outlier);
  EXPECT_FALSE(c.out(2).ball_outlier);
  EXPECT_FALSE(work_.stopped);
  game_.Apply(sdk::RefboxCommand::kStop, sdk::TeamSide::kBoth, 0);
  Start({"Move"});
  EXPECT_TRUE(work_.stopped);
}

TEST_F(TickStages, TrackPossessionKeepsTheGrabPointAndOurUnplayedRestart) {
  world_.ball.owner = sdk::BallOwner::kOurs;
  world_.ball.owner_id = 2;
  tick::Context c = Start({"Move"});
  sdk::BallHistory history = tick::TrackPossession(c, {});
  EXPECT_EQ(memory_.grab_points.at(2), world_.ball.position);
  EXPECT_FALSE(history.restart_unplayed);
  world_.ball.position = {0, 0};  // carried on: the grab point stays where it was taken
  Start({"Move"});
  tick::TrackPossession(c, {});
  EXPECT_EQ(memory_.grab_points.at(2), (sdk::Vec2{-2.7, 1.0}));
  game_.Apply(sdk::RefboxCommand::kFreekick, sdk::TeamSide::kOurs, 0);
  Start({"Move"});
  EXPECT_TRUE(tick::TrackPossession(c, {}).restart_unplayed);
}

TEST_F(TickStages, RolesHandTheLeafsSkillsToTheirRobots) {
  world_.ball.owner = sdk::BallOwner::kOurs;
  world_.ball.owner_id = 2;
  tick::Context c = Start({"Defend", "Kick", "Receive", "Cover", "Move"});
  decision_.play.holder = 1;  // robot 2 passes to robot 3
  decision_.play.path = {1, 2, sdk::kGoalNode};
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 0), "Defend");   // the goalkeeper
  EXPECT_EQ(SkillOf(c, 1), "Kick");     // the holder
  EXPECT_EQ(SkillOf(c, 2), "Receive");  // the play's next robot
  // Cover marks an opponent, Move takes the last robot.
  std::multiset<std::string> rest{SkillOf(c, 3), SkillOf(c, 4)};
  EXPECT_EQ(rest, (std::multiset<std::string>{"Cover", "Move"}));
  for (int i : {3, 4})
    if (SkillOf(c, i) == "Cover") {
      EXPECT_GE(c.out(i).marked_opponent, 0);
      EXPECT_EQ(memory_.marking[static_cast<std::size_t>(i)], c.out(i).marked_opponent);
    }
}

TEST_F(TickStages, ATeamsOwnSkillIsHandedOutByItsRole) {
  // Wave declares the any-robot role: the free field robots in team order, per listing; the
  // robots still free take Move, the role's first skill.
  tick::Context c = Start({"Defend", "Attack", "Wave"});
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 0), "Defend");
  EXPECT_EQ(SkillOf(c, 1), "Attack");  // nearest the ball at (-2.7, 1)
  EXPECT_EQ(SkillOf(c, 2), "Wave");    // the first free field robot
  EXPECT_EQ(c.slot(2).skill, 8);
  EXPECT_EQ(SkillOf(c, 3), "Move");
  EXPECT_EQ(SkillOf(c, 4), "Move");
  EXPECT_EQ(c.FirstOf(SkillRole::kAnyRobot), sdk::kSkillMove);
}

TEST_F(TickStages, WhenTheOpponentHoldsTheBallAMarkerGoesForIt) {
  world_.ball.owner = sdk::BallOwner::kOpponent;
  world_.ball.position = {-4.3, 0.5};
  tick::Context c = Start({"Defend", "Cover", "Cover", "Cover", "Cover"});
  tick::AssignRoles(c, {});
  int attackers = 0;
  std::set<int> marked;
  for (int i = 1; i < 5; ++i) {
    attackers += SkillOf(c, i) == "Attack";
    if (SkillOf(c, i) == "Cover") marked.insert(c.out(i).marked_opponent);
  }
  EXPECT_EQ(attackers, 1);
  EXPECT_EQ(marked.size(), 3u);    // distinct opponents
  EXPECT_EQ(marked.count(0), 0u);  // not the one pressed for the ball
}

TEST_F(TickStages, OurGoalkeeperHoldingTheBallDistributesIt) {
  world_.ball.owner = sdk::BallOwner::kOurs;
  world_.ball.owner_id = 1;
  world_.ball.position = {-10.0, 0.0};
  tick::Context c = Start({"Defend", "Kick", "Move", "Move", "Move"});
  decision_.play.holder = 0;
  decision_.play.path = {0, 2, sdk::kGoalNode};
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 0), "Kick");
  EXPECT_EQ(SkillOf(c, 2), "Receive") << "the pass has a receiver";
  for (int i : {1, 3, 4}) EXPECT_NE(SkillOf(c, i), "Kick") << i;
}

TEST_F(TickStages, ALooseBallIsContestedWhenTheLeafListsNobodyForIt) {
  world_.ball.owner = sdk::BallOwner::kNone;
  tick::Context c = Start({"Defend", "Move", "Move", "Move", "Move"});
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 1), "Attack");  // nearest the ball at (-2.7, 1)
  for (int i : {2, 3, 4}) EXPECT_EQ(SkillOf(c, i), "Move") << i;
  // Nobody is sent when someone already receives it.
  world_.ball.owner = sdk::BallOwner::kNone;
  Start({"Defend", "Receive", "Move", "Move", "Move"});
  tick::AssignRoles(c, {});
  for (int i = 1; i < 5; ++i) EXPECT_NE(SkillOf(c, i), "Attack") << i;
}

TEST_F(TickStages, TheRobotGoingForTheBallKeepsItWithinTheMargin) {
  world_.ball.owner = sdk::BallOwner::kOpponent;
  world_.ball.position = {-1.0, 1.0};
  // Robot 2 (index 1) 2.0 m from the ball, robot 3 (index 2) 2.2 m: last tick robot 3 went.
  world_.team[2].pose = {-1.0, 3.2, 0};
  memory_.ball_chaser_id = 3;
  params_.attacker_margin_m = 0.5;
  tick::Context c = Start({"Defend", "Attack", "Cover", "Cover", "Cover"});
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 2), "Attack");
  EXPECT_EQ(memory_.ball_chaser_id, 3);
  // Without the margin the nearer robot takes over.
  params_.attacker_margin_m = 0;
  Start({"Defend", "Attack", "Cover", "Cover", "Cover"});
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 1), "Attack");
  EXPECT_EQ(memory_.ball_chaser_id, 2);
}

TEST_F(TickStages, TheRobotWhoseStateGoesForTheBallIsSentForIt) {
  // The player tree put robot 4 (index 3) in a state whose hint is Attack (NearBall/!Timeout,
  // by the near_ball condition's own hysteresis); robot 2 (index 1) is nearer the ball but in a
  // state that moves. The skill follows the state, as the GUI shows it.
  world_.ball.owner = sdk::BallOwner::kOpponent;
  world_.ball.position = {-1.0, 1.0};
  world_.team[3].pose = {-1.0, 3.5, 0};
  TreeLeaf attack, move;
  attack.skill = "Attack";
  attack.skill_id = skills_->ByName("Attack")->decl.id;
  move.skill = "Move";
  move.skill_id = skills_->ByName("Move")->decl.id;
  tick::Context c = Start({"Defend", "Attack", "Cover", "Cover", "Cover"});
  for (int i = 1; i < 5; ++i) c.slot(i).state = i == 3 ? &attack : &move;
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 3), "Attack");
  EXPECT_EQ(SkillOf(c, 1), "Cover");
  EXPECT_EQ(memory_.ball_chaser_id, 4);
  // With no state going for the ball, the nearest robot is sent.
  memory_.ball_chaser_id = -1;
  Start({"Defend", "Attack", "Cover", "Cover", "Cover"});
  for (int i = 1; i < 5; ++i) c.slot(i).state = &move;
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 1), "Attack");
}

TEST_F(TickStages, OurHolderInOurOwnThirdKicksEvenWhenTheLeafListsOnlyMove) {
  world_.ball.owner = sdk::BallOwner::kOurs;
  world_.ball.owner_id = 2;
  world_.team[1].pose = {-8.0, 1.0, 0};
  world_.ball.position = {-7.7, 1.0};
  tick::Context c = Start({"Defend", "Move", "Move", "Move", "Move"});
  decision_.play.holder = 1;
  decision_.play.path = {1, sdk::kGoalNode};
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 1), "Kick");
  // Upfield it may keep the ball under Move.
  world_.team[1].pose = {2.0, 1.0, 0};
  world_.ball.position = {2.3, 1.0};
  Start({"Defend", "Move", "Move", "Move", "Move"});
  decision_.play.holder = 1;
  decision_.play.path = {1, sdk::kGoalNode};
  tick::AssignRoles(c, {});
  EXPECT_EQ(SkillOf(c, 1), "Move");
}

TEST_F(TickStages, RefboxSituationsOverrideTheRoles) {
  game_.Apply(sdk::RefboxCommand::kThrowin, sdk::TeamSide::kTheirs, 0);
  tick::Context c = Start({"Defend", "Attack", "Cover", "Wave"});
  tick::AssignRoles(c, {});
  for (int i = 1; i < 5; ++i) {  // nobody on a ball role; Wave is not one
    EXPECT_NE(SkillOf(c, i), "Attack");
    EXPECT_NE(SkillOf(c, i), "Cover");
    EXPECT_EQ(c.out(i).marked_opponent, -1);
  }
  EXPECT_EQ(SkillOf(c, 2), "Wave");
  game_.Apply(sdk::RefboxCommand::kThrowin, sdk::TeamSide::kOurs, 0);
  Start({"Defend", "Attack", "Wave"});
  tick::AssignRoles(c, {});
  EXPECT_EQ(work_.taker, 1);  // the field robot nearest the ball
  for (int i = 1; i < 5; ++i) EXPECT_EQ(SkillOf(c, i), "Move");
  game_.Apply(sdk::RefboxCommand::kStop, sdk::TeamSide::kBoth, 0);
  Start({"Defend", "Attack", "Wave"});
  tick::AssignRoles(c, {});
  for (int i = 0; i < 5; ++i) EXPECT_EQ(SkillOf(c, i), "Stop");
}

TEST_F(TickStages, ZonesAreDistinctForTheFieldRobots) {
  tick::Context c = Start({"Move"});
  const Formations formations = DefaultFormations();
  tick::AssignZones(c, formations);
  EXPECT_EQ(c.slot(0).zone, -1);  // the goalkeeper has none
  std::set<int> zones;
  for (int i = 1; i < 5; ++i) {
    EXPECT_GE(c.slot(i).zone, 0);
    zones.insert(c.slot(i).zone);
    EXPECT_FALSE(c.out(i).zone.empty());
  }
  EXPECT_EQ(zones.size(), 4u);
}

TEST_F(TickStages, ConstrainTargetsParksAlongTheSideLineAndKeepsDistanceAtTheirRestart) {
  game_.Apply(sdk::RefboxCommand::kPark, sdk::TeamSide::kBoth, 0);
  tick::Context c = Start({"Move"});
  tick::ConstrainTargets(c);
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(c.out(i).has_target);
    EXPECT_LT(c.out(i).target.y, -field_.half_width());
  }
  game_.Apply(sdk::RefboxCommand::kFreekick, sdk::TeamSide::kTheirs, 0);
  Start({"Move"});
  c.out(1).has_target = true;
  c.out(1).target = {-2.5, 1.2};  // right at the ball
  tick::ConstrainTargets(c);
  EXPECT_NEAR(sdk::Distance(c.out(1).target, world_.ball.position),
              game_params_.set_piece_distance_m, 1e-9);
}

// The opponents' most probable play (10.1): its receivers are marked first, in its order, even
// when others stand nearer our goal; and the marker of its next receiver cuts that pass.
TEST_F(TickStages, MarkersCoverTheOpponentsPlayFirstAndCutItsPass) {
  world_.ball.owner = sdk::BallOwner::kOpponent;
  world_.ball.position = {-4.3, 0.5};  // opponent 0 has it (Attack presses it)
  tick::Context c = Start({"Defend", "Attack", "Cover"});
  tick::AssignRoles(c, {});
  int marker = -1;
  for (int i = 1; i < 5; ++i)
    if (SkillOf(c, i) == "Cover") marker = i;
  ASSERT_GE(marker, 0);
  EXPECT_EQ(c.out(marker).marked_opponent, 3) << "without their play: the nearest our goal";

  // Their play: 0 passes to 2 at (1, -2), which shoots.
  tick::Context d = Start({"Defend", "Attack", "Cover"});
  decision_.opponent_play.holder = 0;
  decision_.opponent_play.path = {0, 2, sdk::kGoalNode};
  tick::AssignRoles(d, {});
  marker = -1;
  for (int i = 1; i < 5; ++i)
    if (SkillOf(d, i) == "Cover") marker = i;
  ASSERT_GE(marker, 0);
  EXPECT_EQ(d.out(marker).marked_opponent, 2) << "their play's receiver first";
  tick::ComputeArguments(d);
  const auto& args = d.out(marker).command.args;
  EXPECT_EQ(args[0], -4.0) << "the line starts at the passer, opponent 0";
  EXPECT_EQ(args[1], 0.5);
  EXPECT_EQ(args[2], 1.0);  // and ends at the receiver
  EXPECT_EQ(args[3], -2.0);
}

TEST_F(TickStages, ArgumentsComeFromEachRobotsPluginWithItsContext) {
  tick::Context c = Start({"Defend", "Cover", "Wave"});
  c.slot(0).skill = sdk::kSkillDefend;
  c.slot(1).skill = sdk::kSkillKick;
  c.slot(2).skill = sdk::kSkillCover;
  c.out(2).marked_opponent = 3;  // at (-6, -3)
  c.slot(3).skill = 8;           // Wave
  c.out(3).has_target = true;
  c.out(3).target = {4, -1};
  c.slot(4).skill = sdk::kSkillMove;
  decision_.play.holder = 1;
  decision_.play.path = {1, sdk::kGoalNode};
  tick::ComputeArguments(c);
  EXPECT_EQ(c.out(0).skill, "Defend");
  EXPECT_EQ(c.out(1).skill, "Kick");
  EXPECT_EQ(c.out(1).intent.kind, sdk::BallIntent::Kind::kShot);
  EXPECT_EQ(c.out(2).command.args[2], -6);  // the marked opponent, a generic fact
  EXPECT_EQ(c.out(2).command.args[3], -3);
  EXPECT_EQ(c.out(3).skill, "Wave");
  EXPECT_EQ(c.out(3).command.skill_id, 8);
  EXPECT_EQ(c.out(3).command.args, (std::array<double, 7>{4, -1, 3.0, 0, 0, 0, 0}));
  EXPECT_EQ(c.out(3).intent.kind, sdk::BallIntent::Kind::kNone);
}

TEST_F(TickStages, TheFirstTouchOfOurRestartIsMarkedForTheNearestBallRole) {
  game_.Apply(sdk::RefboxCommand::kFreekick, sdk::TeamSide::kOurs, 0);
  game_.Apply(sdk::RefboxCommand::kStart, sdk::TeamSide::kBoth, 1);
  ASSERT_TRUE(game_.slow_attack_pending());
  tick::Context c = Start({"Defend", "Attack"});
  tick::AssignRoles(c, {});
  tick::ComputeArguments(c);
  EXPECT_EQ(SkillOf(c, 1), "Attack");
  EXPECT_TRUE(c.out(1).restart_first_touch);
  EXPECT_EQ(c.out(1).command.args[2], 1);  // Attack's P: slowly
  EXPECT_EQ(memory_.first_touch_id, 2);
  EXPECT_FALSE(game_.slow_attack_pending());
}

}  // namespace
}  // namespace pbs
