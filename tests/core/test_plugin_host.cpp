#include <filesystem>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sdk/base_map.h"
#include "test_util.h"

namespace pbs {
namespace {

using test::DataPath;
using test::TestPluginDir;

TEST(PluginHost, LoadsRealLibraryAndAppliesManifestOverrides) {
  PluginHost host;
  host.ScanDir(TestPluginDir("good"), true);
  const PluginInfo& info = host.Load("disc_map");
  EXPECT_EQ(info.implementation, "disc_map");
  EXPECT_EQ(info.abi_major, 2u);
  ASSERT_EQ(info.decls.size(), 3u);
  EXPECT_EQ(info.decls[0].name, "radius_m");
  EXPECT_EQ(info.decls[0].unit, "m");
  EXPECT_DOUBLE_EQ(info.decls[0].default_value, 2.0);
  EXPECT_DOUBLE_EQ(info.defaults.Get("radius_m"), 3.5);  // manifest override
  EXPECT_DOUBLE_EQ(info.defaults.Get("rings"), 2);
  EXPECT_DOUBLE_EQ(info.defaults.Get("invert"), 1);
}

TEST(PluginHost, ObjectKeepsLibraryAliveAfterHostIsGone) {
  std::shared_ptr<const sdk::BaseMap> map;
  {
    PluginHost host;
    host.ScanDir(TestPluginDir("good"), true);
    map = host.Create<sdk::BaseMap>("disc_map");
  }
  // The host (and its handle) is gone; calling into the library must still work.
  sdk::Params p = sdk::Params({sdk::Number("radius_m", 2, 0, 10, "m", "")}, {2.0});
  EXPECT_EQ(map->Scope(), sdk::MapScope::kRobot);
  EXPECT_FLOAT_EQ(map->StampValue(0.5, 0.5, 0, sdk::Params(map->Parameters(), {2.0, 1, 0})), 1.0f);
}

TEST(PluginHost, CreateChecksKind) {
  PluginHost host;
  host.ScanDir(TestPluginDir("good"), true);
  EXPECT_THROW_MSG(host.CreatePlugin("disc_map", sdk::PluginKind::kFormula), Error,
                   "plugin 'disc_map' is a base_map, not a formula");
}

struct BadCase {
  const char* dir;
  bool built;        // folder is in the build tree (library cases) rather than tests/data
  const char* load;  // plugin to load after scanning, or null when the scan itself must fail
  const char* regex;
};

class BadPlugin : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadPlugin, IsRefusedWithMessage) {
  const BadCase& c = GetParam();
  const std::string dir =
      c.built ? TestPluginDir(c.dir) : DataPath(std::string("manifests/") + c.dir);
  PluginHost host;
  if (!c.load) {
    EXPECT_THROW_MSG(host.ScanDir(dir, true), Error, c.regex);
  } else {
    host.ScanDir(dir, true);
    EXPECT_THROW_MSG(host.Load(c.load), Error, c.regex);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadPlugin,
    ::testing::Values(
        BadCase{"not_json", false, nullptr,
                "broken\\.json:5:3: not valid JSON: parsing object - unexpected string literal"},
        BadCase{"unknown_key", false, nullptr,
                "typo\\.json: /libary: unknown key 'libary' \\(did you mean 'library'\\?\\)"},
        BadCase{"wrong_type", false, nullptr,
                "version\\.json: /version: expected a string, got number"},
        BadCase{
            "unknown_kind", false, nullptr,
            "kind\\.json: /kind: unknown plugin kind 'base-map' \\(did you mean 'base_map'\\?\\)"},
        BadCase{"missing_name", false, nullptr, "noname\\.json: /: missing required key 'name'"},
        BadCase{"duplicate", false, nullptr,
                "two plugins named 'twice': .*a\\.json and .*b\\.json"},
        BadCase{"library_missing", false, "missing_library",
                "plugin 'missing_library' \\(.*libdoes_not_exist\\.so\\): library file not found"},
        BadCase{"no_entry", true, "no_entry",
                "plugin 'no_entry' \\(.*libpbs_test_no_entry\\.so\\): no entry point "
                "'pbs_plugin_entry_v1'"},
        BadCase{"abi_mismatch", true, "abi_map",
                "plugin 'abi_map' \\(.*libpbs_test_abi\\.so\\): ABI version 99\\.3, this pbs "
                "expects 2\\.x"},
        BadCase{"out_of_range", true, "range_map",
                "range_map\\.json: /parameters/radius_m: 50 is out of range \\[0, 10\\] m for "
                "'radius_m' of plugin 'range_map'"},
        BadCase{"wrong_kind", true, "wrong_kind",
                "wrong_kind\\.json: /kind: manifest says 'formula' but the library's plugin "
                "'disc_map' is a 'base_map'"}));

TEST(PluginHost, MissingFolderOnlyWhenRequired) {
  PluginHost host;
  EXPECT_NO_THROW(host.ScanDir("/no/such/dir", false));
  EXPECT_THROW_MSG(host.ScanDir("/no/such/dir", true), Error,
                   "^/no/such/dir: plugin folder not found$");
}

TEST(PluginHost, RequireNamesConfigKeyAndSuggests) {
  PluginHost host;
  host.ScanDir(TestPluginDir("good"), true);
  EXPECT_THROW_MSG(
      host.Require("disk_map", sdk::PluginKind::kBaseMap, "c.json", "/maps/0"), Error,
      "^c\\.json: /maps/0: no base_map plugin 'disk_map' \\(did you mean 'disc_map'\\?\\)$");
  EXPECT_THROW_MSG(host.Require("disc_map", sdk::PluginKind::kFormula, "c.json", "/formulas/pass"),
                   Error, "no formula plugin 'disc_map' \\('disc_map' is a base_map\\)");
}

TEST(PluginHost, FindsBuiltInsInBuildFolderAndStaticRegistry) {
  PluginHost host;
  host.ScanDir(PBS_BUILD_PLUGIN_DIR, true);
  ASSERT_NE(host.Find("forward_field"), nullptr);
  EXPECT_EQ(host.Load("forward_field").decls.size(), 2u);
  PluginHost statics;
  statics.AddStaticPlugins();
  ASSERT_NE(statics.Find("centre_field"), nullptr);
  EXPECT_EQ(statics.Find("centre_field")->manifest.version, "built in");
  EXPECT_NO_THROW(statics.Create<sdk::BaseMap>("centre_field"));
}

TEST(PluginHost, PluginPathEnvironmentIsSearched) {
  setenv("PBS_PLUGIN_PATH", (TestPluginDir("good") + ":/nowhere").c_str(), 1);
  const auto dirs = DefaultPluginDirs();
  unsetenv("PBS_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[1], TestPluginDir("good"));
  EXPECT_EQ(dirs[2], "/nowhere");
}

class BadConfig : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadConfig, IsRefusedWithMessage) {
  const auto& [file, regex] = GetParam();
  auto run = [&] {
    const StrategyConfig c = LoadStrategyConfig(DataPath(std::string("configs/") + file));
    PluginHost host;
    host.ScanDir(TestPluginDir("good"), true);
    for (const auto& dir : c.plugin_paths) host.ScanDir(dir, true);
    for (const auto& [name, overrides] : c.plugin_params) {
      if (!host.Find(name))
        host.Require(name, sdk::PluginKind::kBaseMap, c.file, "/plugins/" + name);
      host.ResolveParams(name, overrides);
    }
  };
  EXPECT_THROW_MSG(run(), Error, regex);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadConfig,
    ::testing::Values(std::pair{"unknown_plugin.json",
                                "unknown_plugin\\.json: /plugins/disc_mapp: no base_map plugin "
                                "'disc_mapp' \\(did you mean 'disc_map'\\?\\)"},
                      std::pair{"unknown_param.json",
                                "unknown_param\\.json: /plugins/disc_map/radius: plugin 'disc_map' "
                                "has no parameter 'radius' \\(did you mean 'radius_m'\\?\\)"},
                      std::pair{"param_out_of_range.json",
                                "param_out_of_range\\.json: /plugins/disc_map/rings: 9 is out of "
                                "range \\[1, 5\\] for 'rings' of plugin 'disc_map'"},
                      std::pair{"param_wrong_type.json",
                                "param_wrong_type\\.json: /plugins/disc_map/invert: expected true "
                                "or false for 'invert'"},
                      std::pair{"unknown_key.json",
                                "unknown_key\\.json: /grid/cell_size: unknown key 'cell_size' "
                                "\\(did you mean 'cell_m'\\?\\)"},
                      std::pair{"not_json.json", "not_json\\.json:2:28: not valid JSON"},
                      std::pair{"missing_plugin_dir.json",
                                "missing_plugin_dir\\.json: /plugin_paths/0: no folder "
                                "'.*/plugins-do-not-exist' \\('\\.\\./\\.\\./"
                                "plugins-do-not-exist' is relative to the config's folder\\)"}));

TEST(Config, ReadsEverySectionAndResolvesPaths) {
  const StrategyConfig c = LoadStrategyConfig(DataPath("configs/good.json"));
  EXPECT_DOUBLE_EQ(c.cell_m, 0.05);
  EXPECT_DOUBLE_EQ(c.field.length_m, 18);
  EXPECT_DOUBLE_EQ(c.field.width_m, 12);
  EXPECT_DOUBLE_EQ(c.field.goal_width_m, 2.0);
  EXPECT_EQ(c.game_tree,
            std::filesystem::path(DataPath("trees/valid_game.json")).lexically_normal().string());
  ASSERT_EQ(c.OverridesFor("disc_map").size(), 1u);
  EXPECT_TRUE(c.OverridesFor("nothing").empty());
  PluginHost host;
  host.ScanDir(TestPluginDir("good"), true);
  EXPECT_DOUBLE_EQ(host.ResolveParams("disc_map", c.OverridesFor("disc_map")).Get("radius_m"), 1.5);
}

TEST(Config, ShippedDefaultConfigLoads) {
  const StrategyConfig c =
      LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  EXPECT_EQ(c.pass_formula, "pass_probability");
  EXPECT_DOUBLE_EQ(c.cell_m, 0.1);
}

}  // namespace
}  // namespace pbs
