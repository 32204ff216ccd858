// The tree engine: hysteresis memory per node and robot, fresh memory for a branch not taken,
// the plain structure the GUI draws, config overrides, and reloading while running.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pbs/core/error.h"
#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

using sdk::kGoalNode;
using test::Scene;

/// The game tree's !Shoot/Pass decision alone: the holder (3) with a pass to 4 of probability p.
std::string GameLeaf(const Tree& tree, TreeMemory& memory, double pass_probability, Scene& s) {
  s.GiveBall(3, {3, 4, kGoalNode});
  s.SetEdge(3, kGoalNode, 0.0);
  s.SetEdge(3, 4, pass_probability);
  const std::string name = tree.Evaluate(s.Ctx(), memory).name;
  s.Advance(0.04);
  return name;
}

std::shared_ptr<const Tree> Shipped(const char* name, TreeKind kind,
                                    TreeOptions o = test::Options()) {
  return Tree::Load(test::SourceTree(name), kind, o);
}

TEST(TreeHysteresis, PassOscillatingAroundTheThresholdKeepsItsState) {
  auto tree = Shipped("game.json", TreeKind::kGame);
  Scene s;
  TreeMemory memory;
  // Off: 0.24 is above the threshold 0.225 but below the switch-on point 0.265.
  EXPECT_EQ(GameLeaf(*tree, memory, 0.21, s), "Ball/!Shoot/!Pass");
  EXPECT_EQ(GameLeaf(*tree, memory, 0.24, s), "Ball/!Shoot/!Pass");
  // On at 0.3, and it stays on while the probability oscillates 0.21 <-> 0.24.
  EXPECT_EQ(GameLeaf(*tree, memory, 0.30, s), "Ball/!Shoot/Pass");
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(GameLeaf(*tree, memory, 0.21, s), "Ball/!Shoot/Pass");
    EXPECT_EQ(GameLeaf(*tree, memory, 0.24, s), "Ball/!Shoot/Pass");
  }
  // Off once below 0.185.
  EXPECT_EQ(GameLeaf(*tree, memory, 0.18, s), "Ball/!Shoot/!Pass");
  EXPECT_EQ(GameLeaf(*tree, memory, 0.24, s), "Ball/!Shoot/!Pass");
}

TEST(TreeHysteresis, WithoutMarginTheSameSignalFlickers) {
  test::Scene s;
  const std::string text = R"({"condition": "ball",
    "Ball": {"condition": "pass", "params": {"margin": 0},
             "Pass": {"skills": ["Kick"]}, "!Pass": {"skills": ["Move"]}},
    "!Ball": {"skills": ["Move"]}})";
  auto tree = Tree::Parse(text, "flicker.json", TreeKind::kGame, test::Options());
  TreeMemory memory;
  int changes = 0;
  std::string last;
  for (int i = 0; i < 10; ++i) {
    const std::string leaf = GameLeaf(*tree, memory, i % 2 ? 0.24 : 0.21, s);
    if (!last.empty() && leaf != last) ++changes;
    last = leaf;
  }
  EXPECT_EQ(changes, 9);
}

TEST(TreeMemoryTest, BranchNotTakenStartsFreshWhenVisitedAgain) {
  auto tree = Shipped("game.json", TreeKind::kGame);
  Scene s;
  TreeMemory memory;
  EXPECT_EQ(GameLeaf(*tree, memory, 0.30, s), "Ball/!Shoot/Pass");
  EXPECT_EQ(GameLeaf(*tree, memory, 0.24, s), "Ball/!Shoot/Pass");  // held
  // One tick on another branch: the ball is lost.
  s.world.ball.owner = sdk::BallOwner::kNone;
  s.play = Scene().play;
  EXPECT_NE(tree->Evaluate(s.Ctx(), memory).name.rfind("Ball/", 0), 0u);
  // Back with 0.24: the Pass node's memory is fresh (off), so no pass.
  EXPECT_EQ(GameLeaf(*tree, memory, 0.24, s), "Ball/!Shoot/!Pass");
}

TEST(TreeMemoryTest, EachRobotHasItsOwnMemory) {
  auto tree = Shipped("player.json", TreeKind::kPlayer);
  Scene s;
  s.GiveBall(3, {3, 4, 2, kGoalNode});
  TreeMemory m4, m2;
  s.SetEdge(3, 4, 0.3);  // robot 4's pass on
  s.SetEdge(4, 2, 0.2);  // robot 2's off
  EXPECT_EQ(tree->Evaluate(s.Ctx(4), m4).name, "OurBall/InPath/FriendBall/Pass");
  EXPECT_EQ(tree->Evaluate(s.Ctx(2), m2).name, "OurBall/InPath/FriendBall/!Pass");
  s.SetEdge(3, 4, 0.2);
  s.SetEdge(4, 2, 0.2);
  EXPECT_EQ(tree->Evaluate(s.Ctx(4), m4).name, "OurBall/InPath/FriendBall/Pass");
  EXPECT_EQ(tree->Evaluate(s.Ctx(2), m2).name, "OurBall/InPath/FriendBall/!Pass");
}

TEST(TreeStructure, NodesLabelsChildrenAndPathsForTheGui) {
  auto tree = Shipped("game.json", TreeKind::kGame);
  const auto& nodes = tree->nodes();
  ASSERT_FALSE(nodes.empty());
  EXPECT_EQ(nodes[0].pointer, "");
  EXPECT_EQ(nodes[0].type, TreeNode::Type::kTest);
  EXPECT_EQ(tree->tests()[static_cast<std::size_t>(nodes[0].tests[0])].condition, "ball");
  EXPECT_EQ(nodes[static_cast<std::size_t>(nodes[0].children[0])].label, "Ball");
  EXPECT_EQ(nodes[static_cast<std::size_t>(nodes[0].children[1])].label, "!Ball");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const TreeNode& n = nodes[i];
    for (int c : n.children)
      EXPECT_EQ(nodes[static_cast<std::size_t>(c)].parent, static_cast<int>(i));
    if (n.type == TreeNode::Type::kTest) {
      EXPECT_EQ(n.children.size(), 2u);
      EXPECT_EQ(n.tests.size(), 1u);
    } else if (n.type == TreeNode::Type::kCases) {
      EXPECT_EQ(n.children.size(), n.tests.size() + 1);
    } else {
      EXPECT_GE(n.leaf, 0);
      EXPECT_EQ(tree->leaves()[static_cast<std::size_t>(n.leaf)].pointer, n.pointer);
    }
  }
  Scene s;
  s.Kicked(3, {4, 3}, 0.2, {2.5, -1}, {3, 7});
  TreeMemory memory;
  const TreeLeaf& leaf = tree->Evaluate(s.Ctx(), memory);
  EXPECT_EQ(leaf.path, (std::vector<std::string>{"!Ball", "KnownBall", "Transition", "Pass"}));
  EXPECT_EQ(leaf.pointer, "/!Ball/KnownBall/cases/0/Transition/otherwise/Pass");
  std::vector<std::string> pointers;
  for (int n : leaf.path_nodes) pointers.push_back(nodes[static_cast<std::size_t>(n)].pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{
                          "", "/!Ball", "/!Ball/KnownBall", "/!Ball/KnownBall/cases/0/Transition",
                          "/!Ball/KnownBall/cases/0/Transition/otherwise/Pass"}));
}

TEST(TreeParams, ConfigOverridesApplyBeforeTheNodesOwn) {
  std::map<std::string, std::vector<ParamOverride>> config;
  config["pass"] = {
      ParamOverride{"threshold", 0.5, false, false, "strategy.json", "/plugins/pass/threshold"}};
  TreeOptions o = test::Options();
  o.plugin_params = &config;
  auto tree = Shipped("game.json", TreeKind::kGame, o);
  Scene s;
  TreeMemory memory;
  EXPECT_EQ(GameLeaf(*tree, memory, 0.30, s), "Ball/!Shoot/!Pass");  // on only at 0.54 now
  EXPECT_EQ(GameLeaf(*tree, memory, 0.55, s), "Ball/!Shoot/Pass");
  const std::string text = R"({"condition": "pass", "params": {"threshold": 0.1},
    "Pass": {"skills": ["Kick"]}, "!Pass": {"skills": ["Move"]}})";
  auto own = Tree::Parse(text, "own.json", TreeKind::kGame, o);
  EXPECT_DOUBLE_EQ(own->tests()[0].params.Get("threshold"), 0.1);
  EXPECT_DOUBLE_EQ(own->tests()[0].params.Get("margin"), 0.04);
  config["pass"][0].value = 7;
  EXPECT_THROW_MSG(Shipped("game.json", TreeKind::kGame, o), Error,
                   "strategy.json: /plugins/pass/threshold: 7 is out of range");
}

class TreeReloadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pbs_tree_reload_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "game.json").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& text) { std::ofstream(path_, std::ios::trunc) << text; }
  std::filesystem::path dir_;
  std::string path_;
};

const char* kKickTree = R"({"condition": "ball", "Ball": {"skills": ["Defend", "Kick"]},
  "!Ball": {"skills": ["Defend", "Move"]}})";
const char* kReceiveTree =
    R"({"condition": "ball", "Ball": {"skills": ["Defend", "Receive", "Move"]},
  "!Ball": {"skills": ["Defend", "Move"]}})";
const char* kBrokenTree = R"({"condition": "ball", "Ball": {"skills": ["Defend", "Kik"]},
  "!Ball": {"skills": ["Defend", "Move"]}})";

TEST_F(TreeReloadTest, ValidEditIsPickedUp) {
  Write(kKickTree);
  TreeSource source(path_, TreeKind::kGame, test::Options());
  Scene s;
  s.GiveBall(3);
  TreeMemory memory;
  EXPECT_EQ(source.tree()->Evaluate(s.Ctx(), memory).skills,
            (std::vector<std::string>{"Defend", "Kick"}));
  EXPECT_FALSE(source.ReloadIfChanged().changed);  // untouched
  Write(kReceiveTree);
  const TreeReload r = source.ReloadIfChanged();
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(source.tree()->Evaluate(s.Ctx(), memory).skills,
            (std::vector<std::string>{"Defend", "Receive", "Move"}));
}

TEST_F(TreeReloadTest, InvalidEditKeepsTheOldTreeAndReportsTheError) {
  Write(kKickTree);
  TreeSource source(path_, TreeKind::kGame, test::Options());
  auto before = source.tree();
  Write(kBrokenTree);
  const TreeReload r = source.ReloadIfChanged();
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(r.error, path_ +
                         ": /Ball/skills/1: no skill 'Kik' (did you mean 'Kick'?); skills are "
                         "Stop, Move, Attack, Kick, Receive, Cover, Defend, Control");
  EXPECT_EQ(source.last_error(), r.error);
  EXPECT_EQ(source.tree(), before);
  EXPECT_FALSE(source.ReloadIfChanged().changed);  // the broken file is not re-read every tick
  Write(kReceiveTree);
  EXPECT_TRUE(source.Reload().changed);
  EXPECT_EQ(source.last_error(), "");
}

TEST_F(TreeReloadTest, FirstLoadFailureThrows) {
  Write(kBrokenTree);
  EXPECT_THROW_MSG(TreeSource(path_, TreeKind::kGame, test::Options()), Error,
                   "/Ball/skills/1: no skill 'Kik'");
}

TEST_F(TreeReloadTest, MemoryIsKeptWhereTheNodeIsUnchanged) {
  const std::string pass_tree = R"({"condition": "ball",
    "Ball": {"condition": "pass", "Pass": {"skills": ["Kick"]}, "!Pass": {"skills": ["Move"]}},
    "!Ball": {"skills": ["Stop"]}})";
  Write(pass_tree);
  TreeSource source(path_, TreeKind::kGame, test::Options());
  Scene s;
  TreeMemory memory;
  EXPECT_EQ(GameLeaf(*source.tree(), memory, 0.30, s), "Ball/Pass");
  // Same pointer, same condition, another leaf: the held "on" survives the reload.
  Write(R"({"condition": "ball",
    "Ball": {"condition": "pass", "Pass": {"skills": ["Defend", "Kick"]}, "!Pass": {"skills": ["Move"]}},
    "!Ball": {"skills": ["Stop"]}})");
  ASSERT_TRUE(source.ReloadIfChanged().changed);
  EXPECT_EQ(GameLeaf(*source.tree(), memory, 0.24, s), "Ball/Pass");
  // The pass test moves (now under a label "Has"): fresh memory, 0.24 is off.
  Write(R"({"condition": "ball",
    "Has": {"condition": "pass", "Pass": {"skills": ["Kick"]}, "!Pass": {"skills": ["Move"]}},
    "!Has": {"skills": ["Stop"]}})");
  ASSERT_TRUE(source.ReloadIfChanged().changed);
  EXPECT_EQ(GameLeaf(*source.tree(), memory, 0.24, s), "Has/!Pass");
}

TEST(TreeEvaluation, IsDeterministic) {
  auto tree = Shipped("player.json", TreeKind::kPlayer);
  for (int robot = 1; robot <= 4; ++robot) {
    Scene a, b;
    a.OpponentBall({1, 1});
    b.OpponentBall({1, 1});
    TreeMemory ma, mb;
    for (int i = 0; i < 50; ++i) {
      EXPECT_EQ(&tree->Evaluate(a.Ctx(robot), ma), &tree->Evaluate(b.Ctx(robot), mb));
      a.Advance(0.1);
      b.Advance(0.1);
    }
  }
}

}  // namespace
}  // namespace pbs
