// Saving a base map's parameters into a strategy config (the Heat Maps tab's "Save
// parameters"): where, what the file then holds, and what is refused with the file untouched.
#include "pbs/core/param_save.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;
using Kind = SavedParam::Kind;

using test::WriteText;

TEST(ParamSave, AUsersConfigIsSavedBackAShippedOneToTheUsersLayer) {
  const std::string own = test::FreshPath("param_save", "mine.json");
  EXPECT_EQ(DefaultParamsSavePath(own), own);
  test::ScopedEnv xdg("XDG_CONFIG_HOME", "/somewhere/config");
  EXPECT_EQ(DefaultParamsSavePath(DefaultConfigPath()),
            "/somewhere/config/pbs/config/strategy.json");
  EXPECT_EQ(DefaultParamsSavePath(""), "/somewhere/config/pbs/config/strategy.json");
}

// A new file is a layer over the shipped config with the map's entry only; a strategy on it
// plays with the values saved, exactly.
TEST(ParamSave, ANewFileIsALayerOverTheShippedConfigThatPlaysTheValues) {
  const fs::path dir = test::FreshDir("param_save", "new");
  const std::string target = (dir / "user/config/strategy.json").string();  // folders made too
  const ParamsSaveResult r =
      SaveMapParams(target, "opponents_circle", {{"radius_m", 4.2079}, {"beta", 2, Kind::kNumber}});
  EXPECT_EQ(r.path, target);
  EXPECT_EQ(r.backup, "");
  EXPECT_EQ(ReadTextFile(target),
            "{\n  \"plugins\": {\n    \"opponents_circle\": {\n      \"radius_m\": 4.2079,\n"
            "      \"beta\": 2.0\n    }\n  }\n}\n");
  const StrategyConfig config = LoadStrategyConfigOrDefault(target);
  const StrategyConfig shipped = LoadStrategyConfigOrDefault("");
  EXPECT_EQ(config.cell_m, shipped.cell_m);  // the rest is the shipped config's
  EXPECT_EQ(config.player_tree, shipped.player_tree);
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(config, host);
  HeatMapEngine& engine = strategy.heat_maps();
  const int i = engine.IndexOf("opponents_circle");
  ASSERT_GE(i, 0);
  EXPECT_EQ(engine.params(i).Get("radius_m"), 4.2079);
  EXPECT_EQ(engine.params(i).Get("beta"), 2.0);
}

// An existing file keeps every other key, in its order, and the map's other parameters; the
// file it was is kept as .bak. Integers have no fraction, booleans are true or false.
TEST(ParamSave, AnExistingFileKeepsEverythingElseAndItsOldSelfAsBak) {
  const std::string target = test::FreshPath("param_save", "strategy.json");
  const std::string old_text =
      R"({"name": "mine", "plugins": {"opponents_circle": {"beta": 3}, "other": {"x": 1}},)"
      R"( "cell_m": 0.1})";
  WriteText(target, old_text);
  const ParamsSaveResult r = SaveMapParams(
      target, "opponents_circle",
      {{"radius_m", 5}, {"stamps", 359.6, Kind::kInteger}, {"on", 1, Kind::kBoolean}});
  EXPECT_EQ(r.backup, target + ".bak");
  EXPECT_EQ(ReadTextFile(target + ".bak"), old_text);
  const Json j = LoadJsonFile(target);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "plugins", "cell_m"}));
  EXPECT_EQ(j["name"], "mine");
  EXPECT_EQ(j["plugins"]["other"], Json({{"x", 1}}));
  const Json& m = j["plugins"]["opponents_circle"];
  EXPECT_EQ(m["beta"], 3);
  EXPECT_TRUE(m["radius_m"].is_number_float());
  EXPECT_EQ(m["radius_m"], 5.0);
  EXPECT_TRUE(m["stamps"].is_number_integer());
  EXPECT_EQ(m["stamps"], 360);
  EXPECT_TRUE(m["on"].is_boolean());
  EXPECT_EQ(m["on"], true);
}

// What cannot be saved says which file and where, and leaves the file as it was, without .bak.
TEST(ParamSave, AFileThatCannotTakeTheEntryIsRefusedAndLeftAsItWas) {
  const std::string target = test::FreshPath("param_save", "bad.json");
  const std::vector<SavedParam> values = {{"radius_m", 4}};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"plugins\": ", "^" + target + ":"},  // not JSON: the reader's line and column
      {"[1, 2]", "^" + target + ": /: cannot save the parameters: expected an object, got array$"},
      {R"({"plugins": [1]})",
       "^" + target + ": /plugins: cannot save the parameters: expected an object, got array$"},
      {R"({"plugins": {"opponents_circle": 3}})",
       "^" + target +
           ": /plugins/opponents_circle: cannot save the parameters: expected an object, got "
           "number$"},
  };
  for (const auto& [text, error] : cases) {
    WriteText(target, text);
    SCOPED_TRACE(text);
    EXPECT_THROW_MSG(SaveMapParams(target, "opponents_circle", values), Error, error);
    EXPECT_EQ(ReadTextFile(target), text);
    EXPECT_FALSE(fs::exists(target + ".bak"));
  }
  // The shipped config is never written.
  const std::string shipped_text = ReadTextFile(DefaultConfigPath());
  EXPECT_THROW_MSG(SaveMapParams(DefaultConfigPath(), "opponents_circle", values), Error,
                   ": cannot save the parameters: it is a shipped file");
  EXPECT_EQ(ReadTextFile(DefaultConfigPath()), shipped_text);
  // A folder that cannot be made.
  const std::string file = test::FreshPath("param_save", "a-file");
  WriteText(file, "");
  const std::string under = file + "/strategy.json";
  EXPECT_THROW_MSG(
      SaveMapParams(under, "opponents_circle", values), Error,
      "^" + under + ": cannot save the parameters: " + file + ": cannot create the folder: ");
}

// A new file in the shipped folder is refused too; a value that is not a number is refused
// with its pointer (a map's name escaped in it); nothing is written for either.
TEST(ParamSave, ShippedFoldersAndValuesThatAreNotNumbersAreRefused) {
  const std::string in_share = ShareDir() + "/config/params-of-a-test.json";
  EXPECT_THROW_MSG(SaveMapParams(in_share, "opponents_circle", {{"radius_m", 4}}), Error,
                   ": cannot save the parameters: it is a shipped file");
  EXPECT_FALSE(fs::exists(in_share));
  const std::string target = test::FreshPath("param_save", "nan.json");
  EXPECT_THROW_MSG(SaveMapParams(target, "a/b~c", {{"radius_m", std::nan("")}}), Error,
                   "^" + target +
                       ": /plugins/a~1b~0c/radius_m: cannot save the parameters: nan is not a "
                       "finite number$");
  EXPECT_FALSE(fs::exists(target));
}

// A link to the user's config is followed: the file it names takes the entry, the link stays.
TEST(ParamSave, ALinkIsFollowedAndStaysALink) {
  const fs::path dir = test::FreshDir("param_save", "link");
  const fs::path real = dir / "real.json", link = dir / "strategy.json";
  WriteText(real.string(), R"({"name": "linked"})");
  fs::create_symlink(real, link);
  SaveMapParams(link.string(), "opponents_circle", {{"radius_m", 4}});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(LoadJsonFile(real.string())["plugins"]["opponents_circle"]["radius_m"], 4.0);
  EXPECT_EQ(LoadJsonFile(real.string())["name"], "linked");
}

// A save whose write fails keeps the file and the .bak it had, and leaves nothing beside them.
TEST(ParamSave, AFailedWriteKeepsTheFileAndItsOldBak) {
  const std::string target = test::FreshPath("param_save", "kept.json");
  WriteText(target, R"({"name": "now"})");
  WriteText(target + ".bak", R"({"name": "before"})");
  fs::remove_all(target + ".pbs-save.tmp");
  fs::create_directory(target + ".pbs-save.tmp");  // where the file's new text would go
  EXPECT_THROW_MSG(SaveMapParams(target, "opponents_circle", {{"radius_m", 4}}), Error,
                   "^" + target + ": cannot save the parameters: ");
  EXPECT_EQ(ReadTextFile(target), R"({"name": "now"})");
  EXPECT_EQ(ReadTextFile(target + ".bak"), R"({"name": "before"})");
  EXPECT_FALSE(fs::exists(target + ".bak.new"));
  fs::remove_all(target + ".pbs-save.tmp");
  EXPECT_EQ(SaveMapParams(target, "opponents_circle", {{"radius_m", 4}}).backup, target + ".bak");
  EXPECT_EQ(ReadTextFile(target + ".bak"), R"({"name": "now"})");
}

}  // namespace
}  // namespace pbs
