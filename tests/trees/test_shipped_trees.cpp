// Every leaf of the shipped trees (trees/game.json, trees/player.json) is reached by a situation
// built by hand, and the leaves carry what the seed team used (skills, weights).
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "pbs/sdk/skill.h"

#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

using sdk::kGoalNode;
using test::Scene;

const Tree& Game() {
  static auto tree = Tree::Load(test::SourceTree("game.json"), TreeKind::kGame, test::Options());
  return *tree;
}
const Tree& Player() {
  static auto tree =
      Tree::Load(test::SourceTree("player.json"), TreeKind::kPlayer, test::Options());
  return *tree;
}

struct Case {
  std::string leaf;
  int robot;  // -1: game tree
  std::function<void(Scene&)> build;
  int evaluations = 1;  // how many ticks (0.1 s apart) before the answer is read
};

std::string Evaluate(const Tree& tree, const Case& c) {
  Scene s;
  c.build(s);
  TreeMemory memory;
  const TreeLeaf* leaf = nullptr;
  for (int i = 0; i < c.evaluations; ++i) {
    leaf = &tree.Evaluate(s.Ctx(c.robot), memory);
    s.Advance(0.1);
  }
  return leaf->name;
}

// Team index 0 is the goalkeeper; 1..4 are field robots at (-3, 1), (0, 2), (2, -2), (4, 3).
std::vector<Case> GameCases() {
  return {
      {"Ball/Shoot/Goal", -1,
       [](Scene& s) {
         s.GiveBall(3, {3, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.5);
       }},
      {"Ball/Shoot/!Goal/Pass", -1,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.5);
         s.SetEdge(3, 4, 0.6);
         s.history.restart_unplayed = true;
       }},
      {"Ball/Shoot/!Goal/!Pass", -1,
       [](Scene& s) {
         s.GiveBall(3, {3, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.5);
         s.history.restart_unplayed = true;
       }},
      {"Ball/!Shoot/Pass", -1,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.1);
         s.SetEdge(3, 4, 0.6);
       }},
      {"Ball/!Shoot/!Pass", -1,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.1);
         s.SetEdge(3, 4, 0.1);
       }},
      {"!Ball/KnownBall/Transition/Goal", -1,
       [](Scene& s) {
         s.Kicked(4, s.field.their_goal(), 0.2, {5, 2}, {6, -2}, true);
       }},
      {"!Ball/KnownBall/Transition/Pass", -1,
       [](Scene& s) {
         s.Kicked(3, {4, 3}, 0.2, {2.5, -1}, {3, 7});
       }},
      {"!Ball/KnownBall/Free", -1,
       [](Scene& s) {
         s.world.ball.position = {6, -6};
         s.history.last_owned_s = s.time_s - 1;
         s.history.last_owner = sdk::BallOwner::kOpponent;
       }},
      {"!Ball/KnownBall/OurBall", -1,
       [](Scene& s) {
         s.world.ball.position = {2.5, -2};
         s.world.opponents.push_back({{4, -2}, {}, 1});
         s.history.last_owned_s = s.time_s - 1;
       }},
      {"!Ball/KnownBall/Opponent", -1,
       [](Scene& s) {
         s.OpponentBall({1, -4});
       }},
      {"!Ball/!KnownBall", -1,
       [](Scene& s) {
         s.world.ball.known = false;
         s.world.ball.confidence = 0;
       }},
  };
}

std::vector<Case> PlayerCases() {
  return {
      {"OurBall/Transition", 2,
       [](Scene& s) {
         s.Kicked(3, {4, 3}, 0.2, {2.5, -1}, {3, 7});
       }},
      {"OurBall/InPath/MyBall/Goal", 3,
       [](Scene& s) {
         s.GiveBall(3, {3, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.5);
       }},
      {"OurBall/InPath/MyBall/Pass", 3,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, kGoalNode, 0.1);
         s.SetEdge(3, 4, 0.5);
       }},
      {"OurBall/InPath/MyBall/!Pass", 3,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, 4, 0.1);
       }},
      {"OurBall/InPath/FriendBall/Pass", 4,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, 4, 0.5);
       }},
      {"OurBall/InPath/FriendBall/!Pass", 4,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, 4, 0.1);
       }},
      {"OurBall/!InPath/LPass", 2,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, 2, 0.3);
       }},
      {"OurBall/!InPath/!LPass", 2,
       [](Scene& s) {
         s.GiveBall(3, {3, 4, kGoalNode});
         s.SetEdge(3, 2, 0.2);
       }},
      // Robot 3 at (2, -2) is nearest the opponent's ball at (1.7, -4); 3 s of pressing.
      {"!OurBall/NearBall/Timeout", 3,
       [](Scene& s) {
         s.OpponentBall({2, -4});
       },
       32},
      {"!OurBall/NearBall/!Timeout", 3,
       [](Scene& s) {
         s.OpponentBall({2, -4});
       },
       5},
      {"!OurBall/!NearBall/Defending", 2,
       [](Scene& s) {
         s.OpponentBall({2, -4});
         s.world.opponents.push_back({{1, 3.5}, {}, 1});  // robot 2 at (0, 2) is its nearest
       }},
      {"!OurBall/!NearBall/!Defending", 1,
       [](Scene& s) {
         s.OpponentBall({2, -4});
         s.world.opponents.push_back({{1, 3.5}, {}, 1});
       }},
  };
}

TEST(ShippedGameTree, EveryLeafIsReached) {
  std::set<std::string> reached;
  for (const auto& c : GameCases()) {
    EXPECT_EQ(Evaluate(Game(), c), c.leaf);
    reached.insert(c.leaf);
  }
  std::set<std::string> all;
  for (const auto& l : Game().leaves()) all.insert(l.name);
  EXPECT_EQ(reached, all);
}

TEST(ShippedPlayerTree, EveryLeafIsReached) {
  std::set<std::string> reached;
  for (const auto& c : PlayerCases()) {
    EXPECT_EQ(Evaluate(Player(), c), c.leaf);
    reached.insert(c.leaf);
  }
  std::set<std::string> all;
  for (const auto& l : Player().leaves()) all.insert(l.name);
  EXPECT_EQ(reached, all);
}

TEST(ShippedGameTree, LeavesAreTheSeedTeamsSkillLists) {
  auto skills = [](const std::string& name) { return Game().FindLeaf(name)->skills; };
  using V = std::vector<std::string>;
  EXPECT_EQ(skills("Ball/Shoot/Goal"), (V{"Defend", "Kick", "Move", "Move", "Move"}));
  EXPECT_EQ(skills("Ball/Shoot/!Goal/Pass"), (V{"Defend", "Kick", "Receive", "Move", "Move"}));
  EXPECT_EQ(skills("Ball/!Shoot/!Pass"), (V{"Defend", "Move", "Move", "Move", "Move"}));
  EXPECT_EQ(skills("!Ball/KnownBall/Free"), (V{"Defend", "Attack", "Cover", "Cover", "Cover"}));
  EXPECT_EQ(skills("!Ball/KnownBall/OurBall"), (V{"Defend", "Attack", "Move", "Move", "Move"}));
  EXPECT_EQ(skills("!Ball/KnownBall/Transition/Pass"),
            (V{"Defend", "Receive", "Move", "Move", "Move"}));
  EXPECT_EQ(skills("!Ball/KnownBall/Transition/Goal"),
            (V{"Defend", "Move", "Move", "Move", "Move"}));
  EXPECT_EQ(skills("!Ball/KnownBall/Opponent"), (V{"Defend", "Cover", "Cover", "Cover", "Cover"}));
  EXPECT_EQ(skills("!Ball/!KnownBall"), (V{"Defend", "Move", "Move", "Move", "Move"}));
  EXPECT_EQ(Game().FindLeaf("Ball/Shoot/!Goal/Pass")->path, (V{"Ball", "Shoot", "!Goal", "Pass"}));
}

TEST(ShippedPlayerTree, LeavesCarryTheSeedTeamsWeightsAndSkills) {
  const auto maps = test::BuiltinMapNames();
  auto weight = [&](const std::string& leaf, const std::string& map) {
    const TreeLeaf* l = Player().FindLeaf(leaf);
    const auto i =
        static_cast<std::size_t>(std::find(maps.begin(), maps.end(), map) - maps.begin());
    return l->map_weights.at(i);
  };
  EXPECT_DOUBLE_EQ(weight("OurBall/InPath/MyBall/Goal", "ideal_goal"), 0.65);
  EXPECT_DOUBLE_EQ(weight("OurBall/InPath/MyBall/Pass", "radius_with_ball"), 0.81);
  EXPECT_DOUBLE_EQ(weight("OurBall/InPath/FriendBall/Pass", "ideal_pass"), 0.89);
  EXPECT_DOUBLE_EQ(weight("OurBall/!InPath/!LPass", "teammates"), 0.74);
  EXPECT_DOUBLE_EQ(weight("OurBall/Transition", "opponents_cone"), 1);
  EXPECT_DOUBLE_EQ(weight("!OurBall/!NearBall/Defending", "opponents_cone"), 0.83);
  EXPECT_DOUBLE_EQ(weight("!OurBall/!NearBall/!Defending", "ideal_pass"), 1);
  for (const auto& l : Player().leaves()) {
    EXPECT_DOUBLE_EQ(weight(l.name, "outside_field"), 1) << l.name;
    EXPECT_EQ(l.weights.size(), 13u) << l.name;
  }
  auto skill = [](const std::string& leaf) { return Player().FindLeaf(leaf)->skill; };
  EXPECT_EQ(skill("OurBall/InPath/MyBall/Goal"), "Kick");
  EXPECT_EQ(skill("OurBall/InPath/MyBall/Pass"), "Kick");
  EXPECT_EQ(skill("OurBall/InPath/FriendBall/Pass"), "Receive");
  EXPECT_EQ(skill("!OurBall/NearBall/!Timeout"), "Attack");
  EXPECT_EQ(skill("!OurBall/!NearBall/Defending"), "Cover");
  EXPECT_EQ(Player().FindLeaf("!OurBall/!NearBall/Defending")->skill_id, sdk::kSkillCover);
}

}  // namespace
}  // namespace pbs
