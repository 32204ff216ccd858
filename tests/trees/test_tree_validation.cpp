// The tree-file corpus of tests/data/trees: each bad tree is refused with its exact message
// (file, JSON pointer, what was expected, a suggestion for a near miss).
#include <gtest/gtest.h>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

struct BadTree {
  const char* file;
  TreeKind kind;
  const char* message;  // everything after "<path>/"
};

class BadTreeFile : public ::testing::TestWithParam<BadTree> {};

TEST_P(BadTreeFile, IsRefusedWithItsMessage) {
  const BadTree& c = GetParam();
  const std::string path = test::DataPath(std::string("trees/") + c.file);
  try {
    Tree::Load(path, c.kind, test::Options());
    ADD_FAILURE() << c.file << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), test::DataPath("trees/") + c.message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadTreeFile,
    ::testing::Values(
        BadTree{"unknown_condition.json", TreeKind::kGame,
                "unknown_condition.json: /condition: no condition plugin 'bal' (did you mean "
                "'ball'?)"},
        BadTree{"missing_false_branch.json", TreeKind::kGame,
                "missing_false_branch.json: /: condition 'ball' has no branch for its false "
                "outcome (expected a key '!Ball' next to 'Ball')"},
        BadTree{"missing_true_branch.json", TreeKind::kGame,
                "missing_true_branch.json: /!Ball: condition 'known_ball' has no branch for its "
                "false outcome (expected a key '!KnownBall' next to 'KnownBall'; found '!Known')"},
        BadTree{"missing_otherwise.json", TreeKind::kGame,
                "missing_otherwise.json: /!Ball: a \"cases\" node has no branch for when no case "
                "holds (expected a key \"otherwise\" holding one label and its node)"},
        BadTree{"unknown_base_map.json", TreeKind::kPlayer,
                "unknown_base_map.json: /OurBall/InPath/weights/opponnets: no base map "
                "'opponnets' (did you mean 'opponents_circle'?)"},
        BadTree{"weight_out_of_range.json", TreeKind::kPlayer,
                "weight_out_of_range.json: /OurBall/weights/teammates: weight 1.5 of base map "
                "'teammates' is out of range [0, 1]"},
        BadTree{"weight_not_number.json", TreeKind::kPlayer,
                "weight_not_number.json: /OurBall/weights/zone: expected a number, got string"},
        BadTree{"bad_skill.json", TreeKind::kGame,
                "bad_skill.json: /Ball/skills/1: no skill 'Kik' (did you mean 'Kick'?); skills "
                "are Stop, Move, Attack, Kick, Receive, Cover, Defend, Control"},
        BadTree{"bad_player_skill.json", TreeKind::kPlayer,
                "bad_player_skill.json: /OurBall/skill: no skill 'Recieve' (did you mean "
                "'Receive'?); skills are Stop, Move, Attack, Kick, Receive, Cover, Defend, "
                "Control"},
        BadTree{"unknown_key.json", TreeKind::kGame,
                "unknown_key.json: /Ball/descripton: unknown key 'descripton' (did you mean "
                "'description'?); expected one of: description, skills"},
        BadTree{"unknown_node_key.json", TreeKind::kGame,
                "unknown_node_key.json: /parms: unknown key 'parms' (did you mean 'params'?); "
                "expected one of: condition, params, description and the branch labels"},
        BadTree{"third_branch.json", TreeKind::kGame,
                "third_branch.json: /Other: unknown key 'Other': a test node has \"condition\", "
                "\"params\", \"description\" and the branches 'Ball' and '!Ball'"},
        BadTree{"not_json.json", TreeKind::kGame,
                "not_json.json:3:10: not valid JSON: parsing object separator - unexpected '{'; "
                "expected ':'"},
        BadTree{"unknown_param.json", TreeKind::kGame,
                "unknown_param.json: /Ball/params/treshold: plugin 'pass' has no parameter "
                "'treshold' (did you mean 'threshold'?)"},
        BadTree{"param_out_of_range.json", TreeKind::kGame,
                "param_out_of_range.json: /Ball/params/threshold: 2 is out of range [0, 1] for "
                "'threshold' of plugin 'pass'"},
        BadTree{"param_wrong_type.json", TreeKind::kGame,
                "param_wrong_type.json: /!Ball/cases/0/params/closest: expected true or false "
                "for 'closest'"},
        BadTree{"root_leaf.json", TreeKind::kGame,
                "root_leaf.json: /: the root of a tree must be a test, not a leaf"},
        BadTree{"empty_skills.json", TreeKind::kGame,
                "empty_skills.json: /Ball/skills: expected a non-empty array of skill names, got "
                "an empty array"},
        BadTree{"duplicate_label.json", TreeKind::kGame,
                "duplicate_label.json: /!Ball/cases/1/Free: label 'Free' is used twice in this "
                "node"},
        BadTree{"slash_label.json", TreeKind::kGame,
                "slash_label.json: /Ba~1ll: a branch label must be non-empty and must not contain "
                "'/' (got 'Ba/ll')"},
        BadTree{"node_not_object.json", TreeKind::kGame,
                "node_not_object.json: /Ball: expected a node (an object), got number"},
        BadTree{"not_a_node.json", TreeKind::kGame,
                "not_a_node.json: /Ball: expected a node: an object with \"condition\" (a test), "
                "\"cases\" (the first case that holds) or, for a leaf, \"skills\"; found 'label'"},
        BadTree{"case_two_branches.json", TreeKind::kGame,
                "case_two_branches.json: /!Ball/cases/0: case has more than one branch ('Free', "
                "'Loose'): it holds one label and its node"},
        // A game tree is not a player tree: its leaves name "skills", not "skill".
        BadTree{"valid_game.json", TreeKind::kPlayer,
                "valid_game.json: /Ball/skills: unknown key 'skills' (did you mean 'skill'?)"}));

TEST(TreeValidation, NotJsonNamesLineAndColumn) {
  EXPECT_THROW_MSG(
      Tree::Load(test::DataPath("trees/not_json.json"), TreeKind::kGame, test::Options()), Error,
      "trees/not_json.json:3:10: not valid JSON: ");
}

TEST(TreeValidation, MissingFileIsNamed) {
  EXPECT_THROW_MSG(
      Tree::Load(test::DataPath("trees/no_such.json"), TreeKind::kGame, test::Options()), Error,
      "trees/no_such.json: cannot open");
}

TEST(TreeValidation, LeavesNameAnyLoadedSkillWithANearMissForATypo) {
  // The tutorial's Wave, a real library: loaded, its declared name is a skill like the built-ins.
  PluginHost host;
  host.ScanDir(test::TestPluginDir("wave"), /*must_exist=*/true);
  host.AddStaticPlugins();
  const TreeOptions options{&host, test::BuiltinMapNames(), nullptr, nullptr};
  const char* game = R"({"condition": "ball", "Ball": {"skills": ["Defend", "Kick", "Wave"]},
                         "!Ball": {"skills": ["Wave", "Move"]}})";
  auto tree = Tree::Parse(game, "game.json", TreeKind::kGame, options);
  EXPECT_EQ(tree->leaves()[0].skill_ids, (std::vector<int>{6, 3, 8}));
  const char* player = R"({"condition": "our_ball",
      "OurBall": {"skill": "Wave", "weights": {"outside_field": 1}},
      "!OurBall": {"skill": "Move", "weights": {"outside_field": 1}}})";
  EXPECT_EQ(Tree::Parse(player, "player.json", TreeKind::kPlayer, options)->leaves()[0].skill_id,
            8);
  EXPECT_THROW_MSG(
      Tree::Parse(
          R"({"condition": "ball", "Ball": {"skills": ["Wvae"]}, "!Ball": {"skills": ["Move"]}})",
          "game.json", TreeKind::kGame, options),
      Error,
      "game.json: /Ball/skills/0: no skill 'Wvae' \\(did you mean 'Wave'\\?\\); skills are Stop, "
      "Move, Attack, Kick, Receive, Cover, Defend, Control, Wave");
  // Without the plugin, Wave is unknown.
  EXPECT_THROW_MSG(Tree::Parse(game, "game.json", TreeKind::kGame, test::Options()), Error,
                   "game.json: /Ball/skills/2: no skill 'Wave' \\(did you mean 'Move'\\?\\)");
}

TEST(TreeValidation, ValidFileLoads) {
  auto tree = Tree::Load(test::DataPath("trees/valid_game.json"), TreeKind::kGame, test::Options());
  ASSERT_EQ(tree->leaves().size(), 2u);
  EXPECT_EQ(tree->leaves()[0].name, "Ball");
  EXPECT_EQ(tree->leaves()[0].skill_ids, (std::vector<int>{6, 3}));
}

TEST(TreeValidation, ShippedTreesLoad) {
  EXPECT_EQ(
      Tree::Load(test::SourceTree("game.json"), TreeKind::kGame, test::Options())->leaves().size(),
      11u);
  EXPECT_EQ(Tree::Load(test::SourceTree("player.json"), TreeKind::kPlayer, test::Options())
                ->leaves()
                .size(),
            12u);
}

TEST(TreeSchema, IsJsonAndNamesTheSkillsTheEngineKnows) {
  const Json schema = LoadJsonFile(test::SourceTree("schema.json"));
  EXPECT_EQ(schema.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(schema.at("$defs").at("skill").at("examples").get<std::vector<std::string>>(),
            SkillRegistry::Load(test::StaticHost())->Names());
  for (const char* def : {"test", "cases", "case", "game_leaf", "player_leaf"})
    EXPECT_TRUE(schema.at("$defs").contains(def)) << def;
}

TEST(TreeEvaluation, AnEmptyTreeIsAnError) {
  Tree empty;
  TreeMemory memory;
  test::Scene s;
  EXPECT_THROW_MSG(empty.Evaluate(s.Ctx(), memory), Error, "empty decision tree");
}

}  // namespace
}  // namespace pbs
