// Live tuning of a player tree: TreeSource::Replace and TreeWeightEditor (the GUI's Heat Maps
// tab). Every test works on its own copy of the shipped trees/player.json or on a small tree of
// its own, or on the shipped file itself to check that a save never writes it (it goes to the
// user's folder, XDG_CONFIG_HOME pointed at a fresh folder).
#include "pbs/core/tree_edit.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/trees.h"
#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

const char* kGoal = "OurBall/InPath/MyBall/Goal";

double LeafWeight(const Tree& tree, const std::string& state, const std::string& map) {
  const TreeLeaf* leaf = tree.FindLeaf(state);
  if (!leaf) throw Error("no leaf " + state);
  for (const auto& [name, w] : leaf->weights)
    if (name == map) return w;
  return -1;
}

/// Makes the file look modified to a stamp check even within the file clock's resolution.
void Touch(const std::string& path) {
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(2));
}

using test::WriteText;

using test::ScopedEnv;

class TreeEditTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::FreshPath("tree_edit", "player.json");
    fs::copy_file(test::SourceTree("player.json"), path_);
    original_ = LoadJsonFile(path_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  std::string path_;
  Json original_;
};

// --- TreeSource::Replace ---------------------------------------------------------------------

TEST_F(TreeEditTest, ReplaceSwapsInTheTextWithoutTouchingTheDisk) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  const auto before = source.tree();
  Json edited = original_;
  edited["OurBall"]["cases"][1]["InPath"]["cases"][0]["MyBall"]["cases"][0]["Goal"]["weights"]
        ["forward_field"] = 0.9;
  source.Replace(edited.dump(2));
  const auto after = source.tree();
  ASSERT_NE(after, before);
  EXPECT_NE(after->serial(), before->serial());  // the strategy rebuilds its leaf weights
  EXPECT_EQ(after->file(), path_);
  EXPECT_DOUBLE_EQ(LeafWeight(*after, kGoal, "forward_field"), 0.9);
  EXPECT_DOUBLE_EQ(LeafWeight(*before, kGoal, "forward_field"), 0.28);
  EXPECT_EQ(LoadJsonFile(path_), original_);       // the disk is untouched
  EXPECT_FALSE(source.ReloadIfChanged().changed);  // nor does it look changed
  Touch(path_);                                    // a change on disk is still noticed
  const TreeReload r = source.ReloadIfChanged();
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.changed);
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "forward_field"), 0.28);
}

TEST_F(TreeEditTest, ReplaceRefusedKeepsTheOldTreeAndNamesTheFile) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  const auto before = source.tree();
  Json edited = original_;
  edited["OurBall"]["cases"][0]["Transition"]["weights"]["zone"] = 2;
  EXPECT_THROW_MSG(source.Replace(edited.dump()), Error,
                   "^" + path_ +
                       ": /OurBall/cases/0/Transition/weights/zone: weight 2 of base map 'zone' "
                       "is out of range \\[0, 1\\]$");
  EXPECT_EQ(source.tree(), before);
  EXPECT_THROW_MSG(source.Replace("{\"condition\": "), Error,
                   "^" + path_ + ":1:[0-9]+: not valid JSON");
  EXPECT_EQ(source.tree(), before);
  // A game tree's text is refused by a player source: the kind is the source's.
  EXPECT_THROW_MSG(source.Replace(R"({"condition": "ball", "Ball": {"skills": ["Kick"]},
                                      "!Ball": {"skills": ["Move"]}})"),
                   Error,
                   path_ + ": /Ball/skills: unknown key 'skills' \\(did you mean 'skill'\\?\\)");
  EXPECT_EQ(source.tree(), before);
}

// --- TreeWeightEditor: reading ---------------------------------------------------------------

TEST_F(TreeEditTest, EditorListsStatesWeightsAndMapsOfTheFile) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  EXPECT_EQ(editor.path(), path_);
  const auto states = editor.States();
  ASSERT_EQ(states.size(), source.tree()->leaves().size());
  for (std::size_t i = 0; i < states.size(); ++i)
    EXPECT_EQ(states[i], source.tree()->leaves()[i].name);
  EXPECT_EQ(states.front(), "OurBall/Transition");
  EXPECT_EQ(editor.BaseMaps(), test::BuiltinMapNames());
  const auto weights = editor.Weights(kGoal);
  EXPECT_EQ(weights, source.tree()->FindLeaf(kGoal)->weights);
  ASSERT_EQ(weights.size(), 13u);
  EXPECT_EQ(weights[0], (std::pair<std::string, double>("forward_field", 0.28)));  // file order
  EXPECT_EQ(weights[12], (std::pair<std::string, double>("outside_field", 1)));
  EXPECT_FALSE(editor.dirty());
  EXPECT_EQ(Json::parse(editor.Text()), original_);
  EXPECT_EQ(editor.Text().back(), '\n');
}

TEST_F(TreeEditTest, EditorRefusesUnknownStateWithSuggestion) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  EXPECT_THROW_MSG(editor.Weights("OurBall/InPath/MyBall/Gaol"), Error,
                   "^" + path_ +
                       ": unknown player state 'OurBall/InPath/MyBall/Gaol' \\(did you mean "
                       "'OurBall/InPath/MyBall/Goal'\\?\\)$");
  EXPECT_THROW_MSG(editor.SetWeight("Nowhere", "zone", 0.5), Error,
                   "^" + path_ + ": unknown player state 'Nowhere'$");
}

TEST_F(TreeEditTest, EditorOnlyEditsPlayerTreesAndNamesAFileItCannotRead) {
  const std::string game = test::FreshPath("tree_edit", "game.json");
  fs::copy_file(test::SourceTree("game.json"), game);
  TreeSource game_source(game, TreeKind::kGame, test::Options());
  EXPECT_THROW_MSG(
      TreeWeightEditor{game_source}, Error,
      "^" + game + ": only a player tree's weights can be edited, this is a game tree");
  fs::remove(game);
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  fs::remove(path_);
  EXPECT_THROW_MSG(TreeWeightEditor{source}, Error, "^" + path_ + ": cannot open");
}

// --- TreeWeightEditor: editing ---------------------------------------------------------------

TEST_F(TreeEditTest, SetWeightGoesLiveAtOnceAndLeavesTheDiskAlone) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  const auto before = source.tree();
  editor.SetWeight(kGoal, "forward_field", 0.4);
  EXPECT_TRUE(editor.dirty());
  ASSERT_NE(source.tree(), before);
  EXPECT_NE(source.tree()->serial(), before->serial());
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "forward_field"), 0.4);
  EXPECT_DOUBLE_EQ(source.tree()->FindLeaf(kGoal)->map_weights[4], 0.4);  // forward_field's index
  EXPECT_EQ(editor.Weights(kGoal)[0], (std::pair<std::string, double>("forward_field", 0.4)));
  EXPECT_EQ(Json::parse(editor.Text())[Json::json_pointer(source.tree()->FindLeaf(kGoal)->pointer)]
                                      ["weights"]["forward_field"],
            0.4);
  EXPECT_EQ(LoadJsonFile(path_), original_);  // not saved yet
  EXPECT_FALSE(editor.ReloadIfChanged());     // and nothing changed on disk
  EXPECT_TRUE(editor.dirty());
  // Other leaves are untouched.
  EXPECT_EQ(source.tree()->FindLeaf("OurBall/Transition")->weights,
            before->FindLeaf("OurBall/Transition")->weights);
}

TEST_F(TreeEditTest, SetWeightRefusesBadInputAndChangesNothing) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  const auto before = source.tree();
  const std::string text = editor.Text();
  EXPECT_THROW_MSG(
      editor.SetWeight(kGoal, "forward_feld", 0.5), Error,
      "^" + path_ + ": unknown base map 'forward_feld' \\(did you mean 'forward_field'\\?\\)$");
  EXPECT_THROW_MSG(editor.SetWeight(kGoal, "zone", 1.5), Error,
                   "^" + path_ +
                       ": weight 1.5 of base map 'zone' in player state "
                       "'OurBall/InPath/MyBall/Goal' is out of range \\[0, 1\\]$");
  EXPECT_THROW_MSG(editor.SetWeight(kGoal, "zone", -0.25), Error, "weight -0.25 .* out of range");
  EXPECT_THROW_MSG(editor.SetWeight(kGoal, "zone", std::numeric_limits<double>::quiet_NaN()), Error,
                   "^" + path_ +
                       ": weight of base map 'zone' in player state "
                       "'OurBall/InPath/MyBall/Goal' is not a finite number$");
  EXPECT_THROW_MSG(editor.SetWeight(kGoal, "zone", std::numeric_limits<double>::infinity()), Error,
                   "not a finite number");
  EXPECT_EQ(editor.Text(), text);
  EXPECT_EQ(source.tree(), before);
  EXPECT_FALSE(editor.dirty());
}

TEST_F(TreeEditTest, SetWeightAppendsAMissingKeyAtTheEnd) {
  WriteText(path_, R"({"description": "two states", "condition": "ball",
    "Ball": {"skill": "Move", "weights": {"zone": 0.5, "distance": 1}},
    "!Ball": {"description": "idle", "skill": "Stop", "weights": {}}})");
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  EXPECT_EQ(editor.States(), (std::vector<std::string>{"Ball", "!Ball"}));
  EXPECT_TRUE(editor.Weights("!Ball").empty());
  editor.SetWeight("Ball", "teammates", 0.25);
  editor.SetWeight("Ball", "zone", 1);  // a whole number is written as one
  editor.SetWeight("!Ball", "outside_field", 0);
  EXPECT_EQ(editor.Weights("Ball"), (std::vector<std::pair<std::string, double>>{
                                        {"zone", 1}, {"distance", 1}, {"teammates", 0.25}}));
  EXPECT_EQ(editor.Text(), R"({
  "description": "two states",
  "condition": "ball",
  "Ball": {
    "skill": "Move",
    "weights": {
      "zone": 1,
      "distance": 1,
      "teammates": 0.25
    }
  },
  "!Ball": {
    "description": "idle",
    "skill": "Stop",
    "weights": {
      "outside_field": 0
    }
  }
}
)");
  EXPECT_EQ(source.tree()->FindLeaf("!Ball")->weights,
            (std::vector<std::pair<std::string, double>>{{"outside_field", 0}}));
}

TEST_F(TreeEditTest, SetWeightCreatesWeightsForALeafWithout) {
  WriteText(path_, R"({"condition": "ball", "Ball": {"skill": "Move", "weights": {"zone": 1}},
    "!Ball": {"skill": "Stop", "weights": {}}})");
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  // The file changes after the source loaded it into one the tree refuses (a leaf without
  // weights); the editor reads it as it is, and the edit makes it a valid tree again.
  WriteText(path_, R"({"condition": "ball", "Ball": {"skill": "Move", "weights": {"zone": 1}},
    "!Ball": {"skill": "Stop"}})");
  TreeWeightEditor editor(source);
  EXPECT_TRUE(editor.Weights("!Ball").empty());
  editor.SetWeight("!Ball", "zone", 0.5);
  EXPECT_EQ(Json::parse(editor.Text())["!Ball"].dump(),
            R"({"skill":"Stop","weights":{"zone":0.5}})");
  EXPECT_EQ(source.tree()->FindLeaf("!Ball")->weights,
            (std::vector<std::pair<std::string, double>>{{"zone", 0.5}}));
}

// --- TreeWeightEditor: saving and reloading --------------------------------------------------

TEST_F(TreeEditTest, SaveKeepsEverythingElseAndTheSavedTreeLoads) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  const char* state = "!OurBall/!NearBall/Defending";
  editor.SetWeight(state, "opponents_cone", 0.42);
  EXPECT_EQ(editor.save_path(), path_);  // the user's own file: Save writes it back
  const TreeSaveResult r = editor.Save();
  EXPECT_EQ(r.path, path_);
  EXPECT_EQ(r.backup, path_ + ".bak");
  EXPECT_EQ(r.config, "");                             // the config that named the file still does
  EXPECT_EQ(LoadJsonFile(path_ + ".bak"), original_);  // the replaced file, kept
  EXPECT_FALSE(editor.dirty());
  const Json saved = LoadJsonFile(path_);
  EXPECT_NE(saved, original_);
  Json expected = original_;
  expected[Json::json_pointer(source.tree()->FindLeaf(state)->pointer)]["weights"]
          ["opponents_cone"] = 0.42;
  EXPECT_EQ(saved, expected);                // ordered: key order is compared too
  EXPECT_EQ(saved.dump(), expected.dump());  // and so the text, descriptions and all
  EXPECT_EQ(ReadTextFile(path_), editor.Text());
  EXPECT_FALSE(fs::exists(path_ + ".pbs-save.tmp"));
  const auto loaded = Tree::Load(path_, TreeKind::kPlayer, test::Options());
  EXPECT_DOUBLE_EQ(LeafWeight(*loaded, state, "opponents_cone"), 0.42);
  for (const auto& leaf : loaded->leaves())
    EXPECT_EQ(leaf.weights, source.tree()->FindLeaf(leaf.name)->weights) << leaf.name;
  EXPECT_FALSE(editor.ReloadIfChanged());  // its own save is not a change
  // The untouched shipped file still holds the old weight.
  EXPECT_DOUBLE_EQ(
      LeafWeight(*Tree::Load(test::SourceTree("player.json"), TreeKind::kPlayer, test::Options()),
                 state, "opponents_cone"),
      0.83);
}

TEST_F(TreeEditTest, SaveThatCannotWriteThrowsNamingTheFile) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  editor.SetWeight(kGoal, "zone", 0.5);
  fs::create_directory(path_ + ".pbs-save.tmp");  // where the temp file would go
  EXPECT_THROW_MSG(editor.Save(), Error, "^" + path_ + ": cannot save: ");
  EXPECT_TRUE(editor.dirty());
  EXPECT_EQ(LoadJsonFile(path_), original_);
  fs::remove_all(path_ + ".pbs-save.tmp");
  // A backup that cannot be written stops the save before the file is touched.
  fs::create_directory(path_ + ".bak.pbs-save.tmp");
  EXPECT_THROW_MSG(editor.Save(), Error,
                   "^" + path_ + ": cannot save: cannot keep the old file as " + path_ + ".bak: ");
  EXPECT_TRUE(editor.dirty());
  EXPECT_EQ(LoadJsonFile(path_), original_);
  fs::remove_all(path_ + ".bak.pbs-save.tmp");
  editor.Save();
  EXPECT_FALSE(editor.dirty());
}

TEST(TreeSavePath, UserFolderIsXdgConfigHomeElseHomesDotConfig) {
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", "/somewhere/config");
    EXPECT_EQ(UserConfigFolder(), "/somewhere/config/pbs");
  }
  ScopedEnv home("HOME", "/home/someone");
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", std::nullopt);
    EXPECT_EQ(UserConfigFolder(), "/home/someone/.config/pbs");
  }
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", "relative/config");  // not absolute: ignored, as XDG says
    EXPECT_EQ(UserConfigFolder(), "/home/someone/.config/pbs");
  }
  ScopedEnv xdg("XDG_CONFIG_HOME", std::nullopt);
  ScopedEnv no_home("HOME", std::nullopt);
  EXPECT_THROW_MSG(UserConfigFolder(), Error,
                   "^no folder for the user's files: neither XDG_CONFIG_HOME nor HOME is set$");
}

TEST(TreeSavePath, ShippedFilesAreTheShareFolderAndTheSourceTreesLinkedThere) {
  EXPECT_TRUE(IsShippedFile(DefaultConfigPath()));
  EXPECT_TRUE(IsShippedFile(ShareDir() + "/trees/player.json"));
  EXPECT_TRUE(IsShippedFile(test::SourceTree("player.json")));  // what share/pbs/trees links to
  const std::string own = test::FreshPath("tree_save_path", "player.json");
  EXPECT_FALSE(IsShippedFile(own));
  EXPECT_EQ(DefaultTreeSavePath(own), own);
  ScopedEnv xdg("XDG_CONFIG_HOME", "/somewhere/config");
  EXPECT_EQ(DefaultTreeSavePath(test::SourceTree("player.json")),
            "/somewhere/config/pbs/trees/player.json");
}

// The shipped tree is never written: Save goes to the user's folder, beside a config that plays
// it; the next save keeps the one before as .bak.
TEST_F(TreeEditTest, SaveOfTheShippedTreeGoesToTheUsersFolderWithAConfigThatPlaysIt) {
  const fs::path user = test::FreshDir("tree_edit_user", "config");
  ScopedEnv xdg("XDG_CONFIG_HOME", user.string());
  const std::string shipped = test::SourceTree("player.json");
  const std::string shipped_text = ReadTextFile(shipped);
  TreeSource source(shipped, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  const std::string mine = (user / "pbs/trees/player.json").string();
  EXPECT_EQ(editor.save_path(), mine);
  editor.SetWeight(kGoal, "zone", 0.31);
  const TreeSaveResult r = editor.Save();
  EXPECT_EQ(r.path, mine);
  EXPECT_EQ(r.backup, "");  // nothing was there
  EXPECT_EQ(r.config, (user / "pbs/trees/player.config.json").string());
  EXPECT_EQ(ReadTextFile(shipped), shipped_text);
  EXPECT_EQ(ReadTextFile(mine), editor.Text());
  EXPECT_FALSE(editor.dirty());
  EXPECT_FALSE(editor.ReloadIfChanged());  // the strategy's file did not change
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "zone"), 0.31);  // still running the edit
  // The config names the saved tree, relative to its folder, over the shipped config.
  EXPECT_EQ(LoadJsonFile(r.config), Json::parse(R"({"trees": {"player": "player.json"}})"));
  const StrategyConfig config = LoadStrategyConfigOrDefault(r.config);
  EXPECT_TRUE(fs::equivalent(config.player_tree, mine));
  EXPECT_DOUBLE_EQ(LeafWeight(*Tree::Load(config.player_tree, TreeKind::kPlayer, test::Options()),
                              kGoal, "zone"),
                   0.31);

  const std::string first = ReadTextFile(mine);
  editor.SetWeight(kGoal, "zone", 0.32);
  const TreeSaveResult again = editor.Save();
  EXPECT_EQ(again.backup, mine + ".bak");
  EXPECT_EQ(ReadTextFile(mine + ".bak"), first);
  EXPECT_EQ(again.config, r.config);
  EXPECT_EQ(ReadTextFile(shipped), shipped_text);
}

// Save As writes where it is told (the folders made), and Save follows it; a config of the same
// name that says something else is left alone and not offered.
TEST_F(TreeEditTest, SaveAsWritesThereAndSaveFollowsIt) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  editor.SetWeight(kGoal, "zone", 0.27);
  const fs::path dir = test::FreshDir("tree_edit_as", "out");
  const std::string target = (dir / "new/attack.json").string();
  const std::string foreign = (dir / "new/attack.config.json").string();
  fs::create_directories(dir / "new");
  WriteText(foreign, "{\"name\": \"mine\"}\n");
  const TreeSaveResult r = editor.SaveAs(target);
  EXPECT_EQ(r.path, target);
  EXPECT_EQ(r.config, "");
  EXPECT_EQ(ReadTextFile(foreign), "{\"name\": \"mine\"}\n");
  EXPECT_EQ(ReadTextFile(target), editor.Text());
  EXPECT_EQ(LoadJsonFile(path_), original_);  // the strategy's file is not the one saved
  EXPECT_EQ(editor.save_path(), target);
  editor.SetWeight(kGoal, "zone", 0.28);
  EXPECT_EQ(editor.Save().backup, target + ".bak");
  EXPECT_DOUBLE_EQ(
      LeafWeight(*Tree::Load(target, TreeKind::kPlayer, test::Options()), kGoal, "zone"), 0.28);
  EXPECT_THROW_MSG(editor.SaveAs(path_ + "/not-a-folder/x.json"), Error,
                   "^" + path_ + "/not-a-folder/x.json: cannot save: ");
}

TEST_F(TreeEditTest, ReloadIfChangedTakesTheDisksVersionAndDropsEdits) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  EXPECT_FALSE(editor.ReloadIfChanged());
  editor.SetWeight(kGoal, "zone", 0.5);
  // Someone else edits the file: another weight of the same state.
  Json theirs = original_;
  theirs[Json::json_pointer(source.tree()->FindLeaf(kGoal)->pointer)]["weights"]["distance"] = 0.75;
  WriteText(path_, theirs.dump(4));
  Touch(path_);
  EXPECT_TRUE(editor.ReloadIfChanged());
  EXPECT_FALSE(editor.dirty());
  EXPECT_EQ(Json::parse(editor.Text()), theirs);
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "distance"), 0.75);
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "zone"), 0);  // the edit is gone
  EXPECT_FALSE(editor.ReloadIfChanged());
}

TEST_F(TreeEditTest, ReloadIfChangedOfABrokenFileThrowsAndKeepsTheText) {
  TreeSource source(path_, TreeKind::kPlayer, test::Options());
  TreeWeightEditor editor(source);
  editor.SetWeight(kGoal, "zone", 0.5);
  const std::string text = editor.Text();
  const auto tree = source.tree();
  WriteText(path_, "{\n  \"condition\": \n");
  Touch(path_);
  EXPECT_THROW_MSG(editor.ReloadIfChanged(), Error, "^" + path_ + ":3:1: not valid JSON");
  EXPECT_EQ(editor.Text(), text);
  EXPECT_TRUE(editor.dirty());
  EXPECT_EQ(source.tree(), tree);
  EXPECT_FALSE(editor.ReloadIfChanged());  // that version is not retried on every poll
  // Valid JSON, but a tree the source refuses: the same.
  Json bad = original_;
  bad["OurBall"]["cases"][0]["Transition"]["weights"]["zone"] = 3;
  WriteText(path_, bad.dump(2));
  Touch(path_);
  EXPECT_THROW_MSG(editor.ReloadIfChanged(), Error,
                   "^" + path_ + ": /OurBall/cases/0/Transition/weights/zone: weight 3");
  EXPECT_EQ(editor.Text(), text);
  EXPECT_EQ(source.tree(), tree);
  // Fixed on disk: taken.
  WriteText(path_, original_.dump(2));
  Touch(path_);
  EXPECT_TRUE(editor.ReloadIfChanged());
  EXPECT_EQ(Json::parse(editor.Text()), original_);
  EXPECT_DOUBLE_EQ(LeafWeight(*source.tree(), kGoal, "zone"), 0);
}

}  // namespace
}  // namespace pbs
