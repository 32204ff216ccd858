#include <filesystem>
#include <fstream>
#include <limits>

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
  EXPECT_EQ(info.abi_minor, ::pbs::sdk::kAbiMinor);  // the SDK it was built with
  EXPECT_THAT(info.toolchain, ::testing::StartsWith("GCC 12 ("));
  EXPECT_THAT(info.toolchain, ::testing::HasSubstr("libstdc++ with the C++11 ABI, C++ 202002"));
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
        BadCase{"out_of_range", true, "range_map",
                "range_map\\.json: /parameters/radius_m: 50 is out of range \\[0, 10\\] m for "
                "'radius_m' of plugin 'range_map'"},
        BadCase{"wrong_kind", true, "wrong_kind",
                "wrong_kind\\.json: /kind: manifest says 'formula' but the library's plugin "
                "'disc_map' is a 'base_map'"}));

// Libraries that break the contract at load (tests/plugins/broken_entry.cpp): each is refused
// with its file and the reason, and the host keeps working.
class BrokenLibrary : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BrokenLibrary, IsRefusedNamingTheFileAndTheReason) {
  const auto& [name, reason] = GetParam();
  PluginHost host;
  host.ScanDir(TestPluginDir("broken"), true);
  const std::string who =
      std::string("^plugin '") + name + "' \\(.*/libpbs_test_broken_" + name + "\\.so\\): ";
  EXPECT_THROW_MSG(host.Load(name), Error, who + reason);
  EXPECT_EQ(host.Find(name)->loaded, false);
  EXPECT_THAT(host.Find(name)->error, ::testing::ContainsRegex(reason));
  // A second try says the same (nothing half-loaded stays behind).
  EXPECT_THROW_MSG(host.Load(name), Error, reason);
}

INSTANTIATE_TEST_SUITE_P(
    Contract, BrokenLibrary,
    ::testing::Values(
        std::pair{"abi_major",
                  "ABI version 99\\.3, this pbs expects 2\\.x \\(rebuild the plugin against this "
                  "SDK\\)$"},
        std::pair{"old_abi", "ABI version 1\\.0, this pbs expects 2\\.x"},
        std::pair{
            "abi_minor_newer",
            "ABI version 2\\.2 is newer than this pbs's 2\\.1 \\(it may use what this pbs does "
            "not have: update pbs, or rebuild the plugin against this SDK\\)$"},
        std::pair{"compiler",
                  "built with Clang 99 \\(Clang 99\\.0\\.0\\), libstdc\\+\\+ with the C\\+\\+11 "
                  "ABI, C\\+\\+ "
                  "202002, this pbs with GCC 12 \\(12\\.[0-9.]+\\), libstdc\\+\\+ with the "
                  "C\\+\\+11 ABI, "
                  "C\\+\\+ 202002 \\(C\\+\\+ classes cross the boundary"},
        std::pair{"library_abi",
                  "built with GCC 12 .*, libstdc\\+\\+ with the old ABI, .*this pbs "
                  "with GCC 12 .*, libstdc\\+\\+ with the C\\+\\+11 ABI"},
        std::pair{"null_create", "the entry point has no create function$"},
        std::pair{"null_destroy", "the entry point has no destroy function$"},
        std::pair{"null_name",
                  "the entry point has no implementation name \\(PBS_REGISTER_PLUGIN's second "
                  "argument\\)$"},
        std::pair{"empty_name", "the entry point has no implementation name"},
        std::pair{"bad_kind", "the entry point's kind 17 is not a plugin kind$"},
        std::pair{"create_null", "create\\(\\) returned null$"},
        std::pair{"create_throws", "create\\(\\) threw std::runtime_error: out of stamps$"},
        std::pair{"create_throws_int", "create\\(\\) threw a non-standard exception \\(int\\)$"},
        std::pair{"params_throw",
                  "Parameters\\(\\) threw std::logic_error: declarations not ready$"},
        std::pair{"nan_default", "parameter 'radius_m': default nan is not a number$"},
        std::pair{"min_above_max", "parameter 'radius_m': min 10 is above max 0$"},
        std::pair{"default_outside", "parameter 'radius_m': default 12 is outside \\[0, 10\\]$"},
        std::pair{"duplicate_name", "parameter 'radius_m' is declared twice$"},
        std::pair{"integer_fraction",
                  "parameter 'rings': an integer with 1\\.5 in its declaration$"},
        std::pair{"entry_throws", "its entry point threw$"}));

TEST(PluginHost, LoadAllKeepGoingListsEveryRefusalAndLoadsTheRest) {
  PluginHost host;
  host.ScanDir(TestPluginDir("good"), true);
  host.ScanDir(TestPluginDir("broken"), true);
  const std::vector<std::string> refusals = host.LoadAllKeepGoing();
  EXPECT_EQ(refusals.size(), 20u);
  EXPECT_TRUE(host.Find("disc_map")->loaded);
  EXPECT_EQ(host.Find("disc_map")->error, "");
  for (const auto& p : host.plugins())
    if (p->manifest.name != "disc_map") {
      EXPECT_FALSE(p->error.empty()) << p->manifest.name;
    }
}

TEST(PluginHost, TruncatedOrForeignLibrariesAreRefusedBeforeTheLoaderSeesThem) {
  // A copy of a good library cut short (a failed copy, a full disk): the loader would map its
  // segments past the end of the file and die of SIGBUS. And files that are no library at all.
  const std::filesystem::path dir = test::FreshDir("plugin_host", "truncated");
  const std::string good = TestPluginDir("good/libpbs_test_good_map.so");
  const auto size = std::filesystem::file_size(good);
  auto write_plugin = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / ("lib" + name + ".so"), std::ios::binary) << bytes;
    std::ofstream(dir / (name + ".json"))
        << R"({"name": ")" << name << R"(", "kind": "base_map", "version": "1", "library": "lib)"
        << name << R"(.so"})";
  };
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  write_plugin("cut_half", bytes.substr(0, size / 2));
  write_plugin("cut_header", bytes.substr(0, 40));
  write_plugin("text", "this is not a library\n");
  std::string other = bytes;
  other[18] = 40, other[19] = 0;  // e_machine: EM_ARM
  write_plugin("arm", other);
  PluginHost host;
  host.ScanDir(dir.string(), true);
  EXPECT_THROW_MSG(host.Load("cut_half"), Error,
                   "^plugin 'cut_half' \\(.*libcut_half\\.so\\): cannot load library: truncated: " +
                       std::to_string(size / 2) +
                       " bytes, its segment [0-9]+ ends at [0-9]+ bytes$");
  EXPECT_THROW_MSG(host.Load("cut_header"), Error,
                   "cannot load library: truncated: 40 bytes, shorter than its ELF header$");
  EXPECT_THROW_MSG(host.Load("text"), Error,
                   "cannot load library: not an ELF file \\(no \\\\x7fELF at its start\\)$");
  EXPECT_THROW_MSG(host.Load("arm"), Error,
                   "cannot load library: an ELF file for another machine \\(e_machine 40, this pbs "
                   "runs on 62\\)$");
}

TEST(PluginHost, DeclarationRulesAreCheckedOneByOne) {
  using sdk::Boolean, sdk::Integer, sdk::Number;
  EXPECT_EQ(CheckParamDecls({Number("a_m", 1, 0, 2, "m", ""), Boolean("b", true, "")}), "");
  EXPECT_EQ(CheckParamDecls({Number("", 1, 0, 2, "m", "")}), "parameter 0 has no name");
  EXPECT_EQ(CheckParamDecls({Number("a", 1, 0, std::numeric_limits<double>::quiet_NaN(), "", "")}),
            "parameter 'a': min or max is not a number");
  EXPECT_EQ(CheckParamDecls({Number("a", std::numeric_limits<double>::infinity(), 0,
                                    std::numeric_limits<double>::infinity(), "", "")}),
            "parameter 'a': default inf is not finite");
  EXPECT_EQ(CheckParamDecls({Boolean("b", true, ""), Integer("b", 1, 0, 2, "", "")}),
            "parameter 'b' is declared twice");
  sdk::ParamDecl flag = Boolean("b", true, "");
  flag.default_value = 0.5;
  EXPECT_EQ(CheckParamDecls({flag}), "parameter 'b': a boolean's default must be 0 or 1, not 0.5");
  flag.max = 2;
  EXPECT_EQ(CheckParamDecls({flag}), "parameter 'b': a boolean's range must be [0, 1]");
  // An unbounded range is a range.
  EXPECT_EQ(CheckParamDecls({Number("c", 1, 0, std::numeric_limits<double>::infinity(), "", "")}),
            "");
}

TEST(PluginHost, ParameterKeysAreFoundByNameWhenThePluginCompiles) {
  static constexpr sdk::ParamTable kTable{sdk::Number("radius_m", 2, 0, 10, "m", "radius"),
                                          sdk::Boolean("invert", false, "cold instead")};
  constexpr sdk::ParamKey kInvert = kTable.Key("invert");
  static_assert(kInvert.index() == 1 && kInvert.type() == sdk::ParamType::kBoolean);
  const sdk::Params p(kTable.Decls(), {3.5, 1});
  EXPECT_EQ(p[kTable.Key("radius_m")], 3.5);
  EXPECT_EQ(p[kInvert], 1);
  EXPECT_EQ(CheckParamDecls(kTable.Decls()), "");
  // (kTable.Key("radius") would not compile, nor would a table with a default outside its range.)
}

TEST(PluginHost, TheMinorRuleSaysWhatAnOlderPluginHas) {
  EXPECT_TRUE(sdk::HasMinor(sdk::kAbiMinor, 0));
  EXPECT_FALSE(sdk::HasMinor(0, 1));  // a virtual added in x.1 is not in a x.0 plugin's vtable
  EXPECT_TRUE(sdk::HasMinor(3, 1));
}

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
