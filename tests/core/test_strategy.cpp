// The strategy tick end to end, with the real built-in plugins (linked statically), the shipped
// trees, formations and maps.
#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/strategy.h"
#include "pbs/core/world_json.h"
#include "test_util.h"
#include "wave_skill_util.h"

namespace pbs {
namespace {

using sdk::RefboxCommand;
using sdk::TeamSide;

StrategyConfig TestConfig() {
  StrategyConfig c = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  return c;
}

class StrategyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.AddStaticPlugins();
    config_ = TestConfig();
    strategy_ = std::make_unique<Strategy>(config_, host_);
  }
  sdk::World World(const char* json) {
    return WorldFromSituation(Json::parse(json), "test", config_.field);
  }
  const RobotDecision& Robot(int id) {
    for (const auto& r : strategy_->last().robots)
      if (r.id == id) return r;
    throw Error("no robot " + std::to_string(id));
  }

  PluginHost host_;
  StrategyConfig config_;
  std::unique_ptr<Strategy> strategy_;
};

const char* kOffence = R"({
  "team": [{"id": 1, "x": -10.4, "y": 0}, {"id": 2, "x": -3, "y": 1}, {"id": 3, "x": 1.5, "y": 3.5},
           {"id": 4, "x": 2.5, "y": -3}, {"id": 5, "x": 6, "y": 0.5}],
  "opponents": [{"x": 10.2, "y": -0.7}, {"x": 4, "y": 1.5}, {"x": 0.5, "y": -1}, {"x": 6.5, "y": -2.5}, {"x": -1, "y": 2.5}],
  "ball": {"x": -2.7, "y": 1.0, "owner": 2}
})";

const char* kDefence = R"({
  "team": [{"id": 1, "x": -10.4, "y": 0}, {"id": 2, "x": -3, "y": 1}, {"id": 3, "x": 1.5, "y": 3.5},
           {"id": 4, "x": 2.5, "y": -3}, {"id": 5, "x": 6, "y": 0.5}],
  "opponents": [{"x": -4, "y": 0.5}, {"x": 0, "y": 2}, {"x": 1, "y": -2}, {"x": -6, "y": -3}, {"x": 9.5, "y": 0}],
  "ball": {"x": -4.3, "y": 0.5, "owner": "opponent"}
})";

TEST_F(StrategyTest, OffenceFollowsThePlay) {
  const Decision& d = strategy_->Decide(World(kOffence));
  ASSERT_TRUE(d.play.has_play());
  EXPECT_EQ(Robot(1).skill, "Defend");
  EXPECT_EQ(Robot(2).skill, "Kick");
  const int next = d.play.path[1];
  if (next != sdk::kGoalNode) {
    EXPECT_EQ(Robot(d.world.team[static_cast<std::size_t>(next)].id).skill, "Receive");
    EXPECT_DOUBLE_EQ(Robot(2).command.args[2], 0);  // a pass
    EXPECT_DOUBLE_EQ(Robot(2).command.args[0], d.world.team[static_cast<std::size_t>(next)].pose.x);
  }
  EXPECT_LE(std::hypot(Robot(2).command.args[3], Robot(2).command.args[4]), 3.0 + 1e-9);
  EXPECT_EQ(Robot(2).player_state.rfind("OurBall/InPath/MyBall", 0), 0u) << Robot(2).player_state;
  for (const auto& r : d.robots)
    if (r.id != 1) {
      EXPECT_TRUE(r.has_target) << r.id;
    }
}

TEST_F(StrategyTest, DefenceNearestAttacksOthersCoverDistinctOpponents) {
  const Decision& d = strategy_->Decide(World(kDefence));
  EXPECT_EQ(Robot(1).skill, "Defend");
  EXPECT_EQ(Robot(2).skill, "Attack");  // nearest field robot to the ball
  std::set<int> covered;
  int covers = 0;
  for (const auto& r : d.robots)
    if (r.skill == "Cover") {
      ++covers;
      ASSERT_GE(r.marked_opponent, 0);
      covered.insert(r.marked_opponent);
      // (X1, Y1): our goal, or for a receiver of the opponents' play its passer (10.1).
      const int k = d.opponent_play.PathPosition(r.marked_opponent);
      const int passer = k > 0 ? d.opponent_play.path[static_cast<std::size_t>(k - 1)] : -1;
      const sdk::Vec2 start = passer >= 0
                                  ? d.world.opponents[static_cast<std::size_t>(passer)].position
                                  : config_.field.our_goal();
      EXPECT_DOUBLE_EQ(r.command.args[0], start.x) << r.id;
      EXPECT_DOUBLE_EQ(r.command.args[1], start.y) << r.id;
      EXPECT_DOUBLE_EQ(r.command.args[2],
                       d.world.opponents[static_cast<std::size_t>(r.marked_opponent)].position.x);
    }
  EXPECT_EQ(covers, 3);
  EXPECT_EQ(covered.size(), 3u);
  EXPECT_EQ(covered.count(0), 0u);  // the opponent with the ball is pressed, not covered
  // Their most probable play starts at the opponent with the ball; every receiver on it is
  // covered (three markers, at most three receivers after the holder here).
  ASSERT_TRUE(d.opponent_play.has_play());
  EXPECT_EQ(d.opponent_play.holder, 0);
  for (std::size_t k = 1; k + 1 < d.opponent_play.path.size(); ++k)
    EXPECT_EQ(covered.count(d.opponent_play.path[k]), 1u) << k;
  const Json j = DecisionToJson(d, *strategy_, false);
  ASSERT_TRUE(j.contains("opponent_play"));
  EXPECT_EQ(j["opponent_play"]["holder"], 0);
  EXPECT_EQ(j["opponent_play"]["path"].back(), "goal");
}

TEST_F(StrategyTest, WithoutTheOpponentsPlayMarkersStandGoalSide) {
  const std::string file = (test::FreshDir("pbs_tick_section", "d") / "strategy.json").string();
  std::ofstream(file) << R"({"tick": {"cut_opponent_play": false}})";
  const StrategyConfig c = LoadStrategyConfig(file);
  EXPECT_FALSE(c.tick.cut_opponent_play);
  EXPECT_TRUE(TickParams{}.cut_opponent_play);
  Strategy s(c, host_);
  const Decision& d = s.Decide(World(kDefence));
  EXPECT_FALSE(d.opponent_play.has_play());
  EXPECT_FALSE(DecisionToJson(d, s, false).contains("opponent_play"));
  int covers = 0;
  for (const auto& r : d.robots)
    if (r.skill == "Cover") {
      ++covers;
      EXPECT_DOUBLE_EQ(r.command.args[0], -11) << r.id;  // (X1, Y1) our goal
    }
  EXPECT_EQ(covers, 3);
}

TEST_F(StrategyTest, StopStopsEveryone) {
  sdk::World w = World(kOffence);
  w.game.command = RefboxCommand::kStop;
  const Decision& d = strategy_->Decide(w);
  EXPECT_EQ(d.phase, GamePhase::kStopped);
  for (const auto& r : d.robots) EXPECT_EQ(r.command.skill_id, sdk::kSkillStop) << r.id;
}

TEST_F(StrategyTest, EndOfHalfAndGameStop) {
  for (auto c : {RefboxCommand::kHalfTime, RefboxCommand::kEndGame, RefboxCommand::kGameOver,
                 RefboxCommand::kFirstHalf, RefboxCommand::kSecondHalf, RefboxCommand::kReset}) {
    sdk::World w = World(kOffence);
    w.game.command = c;
    w.game.team = TeamSide::kBoth;
    for (const auto& r : strategy_->Decide(w).robots)
      EXPECT_EQ(r.command.skill_id, sdk::kSkillStop) << ToString(c);
  }
}

TEST_F(StrategyTest, TheirSetPieceNoAttackAndKeepDistance) {
  for (auto c : {RefboxCommand::kKickoff, RefboxCommand::kFreekick, RefboxCommand::kGoalkick,
                 RefboxCommand::kThrowin, RefboxCommand::kCorner, RefboxCommand::kPenalty}) {
    sdk::World w = World(kDefence);
    w.ball.owner = sdk::BallOwner::kNone;
    w.game.command = c;
    w.game.team = TeamSide::kTheirs;
    const Decision& d = strategy_->Decide(w);
    EXPECT_EQ(d.phase, GamePhase::kSetPiece);
    for (const auto& r : d.robots) {
      EXPECT_NE(r.command.skill_id, sdk::kSkillAttack) << ToString(c);
      EXPECT_NE(r.command.skill_id, sdk::kSkillKick) << ToString(c);
      if (r.id == 1) continue;
      ASSERT_TRUE(r.has_target);
      EXPECT_GE(sdk::Distance(r.target, w.ball.position), 3.0 - 1e-9)
          << ToString(c) << " robot " << r.id;
      if (c == RefboxCommand::kKickoff) {
        EXPECT_LE(r.target.x, -0.3 + 1e-9);
      }
    }
  }
}

TEST_F(StrategyTest, OurSetPieceTakerWaitsThenAttacksSlowly) {
  sdk::World w = World(kDefence);
  w.ball.owner = sdk::BallOwner::kNone;
  w.ball.position = {-2.0, 6.9};
  w.game.command = RefboxCommand::kThrowin;
  w.game.team = TeamSide::kOurs;
  const Decision& d = strategy_->Decide(w);
  for (const auto& r : d.robots) EXPECT_NE(r.command.skill_id, sdk::kSkillAttack);
  const RobotDecision& taker = Robot(3);  // the field robot nearest the ball
  EXPECT_EQ(taker.skill, "Move");
  EXPECT_NEAR(sdk::Distance(taker.target, w.ball.position), 0.5, 1e-9);
  EXPECT_LT(taker.target.x, w.ball.position.x);  // behind the ball, towards our side
  w.game.command = RefboxCommand::kStart;
  w.game.team = TeamSide::kBoth;
  strategy_->Decide(w);
  int attackers = 0;
  for (const auto& r : strategy_->last().robots)
    if (r.command.skill_id == sdk::kSkillAttack) {
      ++attackers;
      EXPECT_DOUBLE_EQ(r.command.args[2], 1.0);  // the slow-approach flag
      EXPECT_TRUE(r.restart_first_touch);
    }
  EXPECT_EQ(attackers, 1);
}

TEST_F(StrategyTest, OurKickoffTakerAtTheBallOthersInOurHalf) {
  sdk::World w = World(kDefence);
  w.ball.owner = sdk::BallOwner::kNone;
  w.ball.position = {0, 0};
  w.game.command = RefboxCommand::kKickoff;
  w.game.team = TeamSide::kOurs;
  const Decision& d = strategy_->Decide(w);
  int takers = 0;
  for (const auto& r : d.robots) {
    EXPECT_NE(r.command.skill_id, sdk::kSkillAttack);
    if (r.id == 1) continue;
    if (sdk::Distance(r.target, w.ball.position) < 0.5 + 1e-9) {
      ++takers;
      EXPECT_LT(r.target.x, 0);  // behind the ball, on our side
    } else {
      EXPECT_LE(r.target.x, -0.3 + 1e-9) << r.id;
    }
  }
  EXPECT_EQ(takers, 1);
}

TEST_F(StrategyTest, DropBallWaitsThenIsContestedAtSpeed) {
  sdk::World w = World(kDefence);
  w.ball.owner = sdk::BallOwner::kNone;
  w.game.command = RefboxCommand::kDropBall;
  w.game.team = TeamSide::kBoth;
  const Decision& d = strategy_->Decide(w);
  EXPECT_EQ(d.phase, GamePhase::kSetPiece);
  for (const auto& r : d.robots) {
    EXPECT_NE(r.command.skill_id, sdk::kSkillAttack);
    if (r.id != 1) {
      EXPECT_GE(sdk::Distance(r.target, w.ball.position), 3.0 - 1e-9) << r.id;
    }
  }
  w.game.command = RefboxCommand::kStart;
  strategy_->Decide(w);
  int attackers = 0;
  for (const auto& r : strategy_->last().robots)
    if (r.command.skill_id == sdk::kSkillAttack) {
      ++attackers;
      EXPECT_DOUBLE_EQ(r.command.args[2], 0.0);  // no slow approach: nobody's restart
    }
  EXPECT_EQ(attackers, 1);
}

TEST_F(StrategyTest, InformationalCommandsLeavePlayAlone) {
  const Decision& before = strategy_->Decide(World(kDefence));
  const int attack_before = before.robots[1].command.skill_id;
  for (auto c : {RefboxCommand::kWelcome, RefboxCommand::kYellowCard, RefboxCommand::kRedCard,
                 RefboxCommand::kRepair, RefboxCommand::kSubstitution, RefboxCommand::kIsAlive}) {
    sdk::World w = World(kDefence);
    w.game.command = c;
    w.game.team = TeamSide::kTheirs;
    const Decision& d = strategy_->Decide(w);
    EXPECT_EQ(d.phase, GamePhase::kPlaying) << ToString(c);
    EXPECT_EQ(d.robots[1].command.skill_id, attack_before) << ToString(c);
  }
}

TEST_F(StrategyTest, ParkSendsEveryoneOffTheSideLine) {
  sdk::World w = World(kOffence);
  w.game.command = RefboxCommand::kPark;
  const Decision& d = strategy_->Decide(w);
  std::set<double> xs;
  for (const auto& r : d.robots) {
    EXPECT_EQ(r.command.skill_id, sdk::kSkillMove);
    EXPECT_LT(r.command.args[1], -config_.field.half_width());
    xs.insert(r.command.args[0]);
  }
  EXPECT_EQ(xs.size(), d.robots.size());
}

TEST_F(StrategyTest, TheConfigsTickSectionReachesTheTick) {
  const std::string file = (test::FreshDir("pbs_tick_section", "d") / "strategy.json").string();
  std::ofstream(file)
      << R"({"tick": {"park_margin_m": 0.8, "goalkeeper_receives": true, "attacker_margin_m": 1}})";
  const StrategyConfig c = LoadStrategyConfig(file);
  EXPECT_DOUBLE_EQ(c.tick.park_margin_m, 0.8);
  EXPECT_TRUE(c.tick.goalkeeper_receives);
  EXPECT_DOUBLE_EQ(c.tick.attacker_margin_m, 1.0);
  EXPECT_DOUBLE_EQ(c.tick.taker_distance_m, TickParams{}.taker_distance_m);
  Strategy s(c, host_);
  sdk::World w = World(kOffence);
  w.game.command = RefboxCommand::kPark;
  for (const auto& r : s.Decide(w).robots)
    EXPECT_DOUBLE_EQ(r.command.args[1], -config_.field.half_width() - 0.8) << r.id;
}

TEST_F(StrategyTest, TheTickSectionRefusesUnknownKeysAndValuesOutOfRange) {
  const std::string file = (test::FreshDir("pbs_tick_section", "d") / "strategy.json").string();
  std::ofstream(file) << R"({"tick": {"park_margn_m": 0.3}})";
  EXPECT_THROW_MSG(LoadStrategyConfig(file), Error,
                   "/tick/park_margn_m.*did you mean 'park_margin_m'");
  std::ofstream(file) << R"({"tick": {"park_margin_m": 1.5}})";
  EXPECT_THROW_MSG(LoadStrategyConfig(file), Error, "/tick/park_margin_m");
}

TEST_F(StrategyTest, GoalCountsTheScore) {
  sdk::World w = World(kOffence);
  w.game.command = RefboxCommand::kGoal;
  w.game.team = TeamSide::kOurs;
  strategy_->Decide(w);
  EXPECT_EQ(strategy_->game_state().score_ours(), 1);
}

TEST_F(StrategyTest, AnyTeamSizeAgainstAnyOpponentsGivesValidCommands) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-10.5, 10.5), y(-6.5, 6.5);
  for (int team = 1; team <= 11; ++team) {
    for (int opps = 0; opps <= 11; opps += (opps < 3 ? 1 : 4)) {
      sdk::World w;
      for (int i = 0; i < team; ++i) {
        sdk::TeamRobot r;
        r.id = i + 1;
        r.goalkeeper = i == 0;
        r.pose = {i == 0 ? -10.4 : x(rng), i == 0 ? 0 : y(rng), 0};
        w.team.push_back(r);
      }
      for (int i = 0; i < opps; ++i) {
        sdk::Opponent o;
        o.position = {x(rng), y(rng)};
        w.opponents.push_back(o);
      }
      w.ball.position = {x(rng), y(rng)};
      const int owner = static_cast<int>(rng() % 3);
      if (owner == 1 && team > 1) {
        w.ball.owner = sdk::BallOwner::kOurs;
        w.ball.owner_id = team;
        w.team.back().holds_ball = true;
      } else if (owner == 2) {
        w.ball.owner = sdk::BallOwner::kOpponent;
      }
      const Decision& d = strategy_->Decide(w, false);
      ASSERT_EQ(d.robots.size(), static_cast<std::size_t>(team));
      int defenders = 0;
      for (const auto& r : d.robots) {
        EXPECT_GE(r.command.skill_id, 0);
        EXPECT_LE(r.command.skill_id, 7);
        for (double a : r.command.args) EXPECT_TRUE(std::isfinite(a));
        if (r.command.skill_id == sdk::kSkillKick) {
          EXPECT_LE(std::hypot(r.command.args[3], r.command.args[4]), 3.0 + 1e-9);
        }
        defenders += r.command.skill_id == sdk::kSkillDefend;
      }
      EXPECT_EQ(defenders, 1) << team << " v " << opps;
    }
  }
}

TEST_F(StrategyTest, DeterministicForTheSameInput) {
  auto decide_json = [&] {
    PluginHost host;
    host.AddStaticPlugins();
    Strategy s(config_, host);
    Json j = DecisionToJson(s.Decide(World(kOffence)), s);
    j.erase("timing_us");
    return j.dump();
  };
  EXPECT_EQ(decide_json(), decide_json());
}

RobotReport Report(int id, double t, sdk::Pose pose) {
  RobotReport r;
  r.robot_id = id;
  r.time_s = t;
  r.pose = pose;
  return r;
}

TEST_F(StrategyTest, TickFromReportsFusesAndFlagsTheOutlier) {
  TickInput in;
  in.time_s = 1.0;
  const sdk::Pose poses[] = {{-10.4, 0, 0}, {-3, 1, 0}, {1.5, 3.5, 0}, {2.5, -3, 0}, {6, 0.5, 0}};
  for (int i = 0; i < 5; ++i) {
    RobotReport r = Report(i + 1, 1.0, poses[i]);
    r.ball.seen = true;
    r.ball.confidence = 0.9;
    const sdk::Vec2 ball = i == 4 ? sdk::Vec2{8, -5} : sdk::Vec2{-1, 0};  // robot 5 is wrong
    r.ball.relative = ball - poses[i].position();
    in.reports.push_back(r);
  }
  const Decision& d = strategy_->Tick(in);
  ASSERT_EQ(d.world.team.size(), 5u);
  EXPECT_NEAR(d.world.ball.position.x, -1, 1e-9);
  EXPECT_TRUE(Robot(5).ball_outlier);
  EXPECT_FALSE(Robot(2).ball_outlier);
  const auto commands = strategy_->Commands();
  ASSERT_EQ(commands.size(), 5u);
  for (const auto& c : commands)
    if (c.command.skill_id == sdk::kSkillAttack) {
      EXPECT_DOUBLE_EQ(c.command.args[0], -1);
    }
  in.refbox = {{RefboxCommand::kStop, TeamSide::kBoth, -1}};
  in.time_s = 1.04;
  for (auto& r : in.reports) r.time_s = 1.04;
  for (const auto& c : (strategy_->Tick(in), strategy_->Commands()))
    EXPECT_EQ(c.command.skill_id, 0);
}

}  // namespace
}  // namespace pbs

namespace pbs {
namespace {

// A team's own skill through the whole tick: the tutorial's Wave (a real library) named in a
// game-tree copy where it replaces Move, handed out by its role with the config's parameters.
TEST(StrategyWithATeamsOwnSkill, HandsItOutByItsRoleWithTheConfigsParameters) {
  const StrategyConfig config =
      LoadStrategyConfig(test::WriteWaveConfig({{"wave", {{"turn_rate_rad_s", 1.25}}}}));
  PluginHost host;
  PreparePluginHost(host, config);
  Strategy strategy(config, host);
  ASSERT_NE(strategy.skills()->ByName("Wave"), nullptr);
  const Decision& d =
      strategy.Decide(WorldFromSituation(Json::parse(kOffence), "test", config.field));
  int waves = 0;
  for (const RobotDecision& r : d.robots) {
    if (r.skill != "Wave") continue;
    ++waves;
    EXPECT_EQ(r.command.skill_id, test::kWaveId);
    ASSERT_TRUE(r.has_target);
    EXPECT_EQ(r.command.args, (std::array<double, 7>{r.target.x, r.target.y, 1.25, 0, 0, 0, 0}));
  }
  EXPECT_GE(waves, 1) << "leaf " << d.game_leaf;
  const Json j = DecisionToJson(d, strategy);
  bool named = false;
  for (const Json& r : j["robots"]) named = named || (r["skill"] == "Wave" && r["skill_id"] == 8);
  EXPECT_TRUE(named);
}

TEST(StrategyWithATeamsOwnSkill, TheDecisionRecordCarriesAKicksIntent) {
  PluginHost host;
  host.AddStaticPlugins();
  const StrategyConfig config = TestConfig();
  Strategy strategy(config, host);
  const Decision& d =
      strategy.Decide(WorldFromSituation(Json::parse(kOffence), "test", config.field));
  const Json j = DecisionToJson(d, strategy);
  int intents = 0;
  for (const Json& r : j["robots"]) {
    if (!r.contains("intent")) continue;
    ++intents;
    EXPECT_EQ(r["skill"], "Kick");
    const std::string kind = r["intent"]["kind"];
    EXPECT_TRUE(kind == "pass" || kind == "shot") << kind;
    EXPECT_EQ(r["intent"]["point"][0], r["args"][0]);
    if (kind == "pass") {
      const int receiver = r["intent"]["receiver"];
      for (const Json& o : j["robots"])
        if (o["id"] == receiver) {
          EXPECT_EQ(o["skill"], "Receive");
        }
    }
  }
  EXPECT_EQ(intents, 1);
}

}  // namespace
}  // namespace pbs
