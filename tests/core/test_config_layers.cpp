// A user's strategy config layers over the shipped one: a partial config changes only what it
// names, and `pbs eval --explain-config` shows where each value came from.
#include <filesystem>
#include <fstream>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string Write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const ParamOverride* Find(const StrategyConfig& c, const std::string& plugin,
                          const std::string& param) {
  for (const ParamOverride& ov : c.OverridesFor(plugin))
    if (ov.name == param) return &ov;
  return nullptr;
}

TEST(ConfigLayers, APartialConfigKeepsTheShippedValuesItLeavesOut) {
  const fs::path dir = test::FreshDir("pbs_config_layers", "partial");
  const std::string user = Write(dir, "mine.json", R"({"grid": {"cell_m": 0.2}})");
  const StrategyConfig shipped = LoadStrategyConfig(DefaultConfigPath());
  const StrategyConfig c = LoadStrategyConfigOrDefault(user);
  EXPECT_DOUBLE_EQ(c.cell_m, 0.2);
  EXPECT_EQ(c.goal_formula, shipped.goal_formula);
  EXPECT_NE(c.goal_formula, StrategyConfig{}.goal_formula) << "the shipped config sets it";
  EXPECT_EQ(c.game_tree, shipped.game_tree);
  EXPECT_EQ(c.formations, shipped.formations);
  EXPECT_EQ(c.file, user);
  EXPECT_EQ(c.layers, (std::vector<std::string>{DefaultConfigPath(), user}));
  EXPECT_EQ(c.sources.at("/grid/cell_m"), user);
  EXPECT_EQ(c.sources.at("/formulas/goal"), DefaultConfigPath());
  EXPECT_EQ(StrategyConfigName(c), "mine");
  EXPECT_EQ(StrategyConfigName(shipped), "shipped");
  EXPECT_EQ(StrategyConfigName(StrategyConfig{}), "built-in");
}

TEST(ConfigLayers, BaseNoneStartsFromTheBuiltInDefaults) {
  const fs::path dir = test::FreshDir("pbs_config_layers", "none");
  const std::string user =
      Write(dir, "bare.json", R"({"base": "none", "name": "bare", "grid": {"cell_m": 0.2}})");
  const StrategyConfig c = LoadStrategyConfigOrDefault(user);
  EXPECT_EQ(c.goal_formula, StrategyConfig{}.goal_formula);
  EXPECT_EQ(c.game_tree, "");
  EXPECT_EQ(c.layers, std::vector<std::string>{user});
  EXPECT_EQ(StrategyConfigName(c), "bare");
  const std::string bad = Write(dir, "bad.json", R"({"base": "parent"})");
  EXPECT_THROW_MSG(LoadStrategyConfigOrDefault(bad), Error,
                   "bad.json: /base: expected \"shipped\" \\(layer over the shipped config, the "
                   "default\\) or \"none\" \\(over the built-in defaults\\), got 'parent'");
  const std::string spaced = Write(dir, "spaced.json", R"({"name": "our team"})");
  EXPECT_THROW_MSG(LoadStrategyConfig(spaced), Error,
                   "spaced.json: /name: expected a team name of 1 to 40 characters without "
                   "spaces or quotes, got 'our team'");
}

TEST(ConfigLayers, ObjectsMergeKeyByKeyAndPluginParametersOneByOne) {
  const fs::path dir = test::FreshDir("pbs_config_layers", "merge");
  const std::string base = Write(dir, "base.json", R"({
    "plugins": {"cover": {"aggressiveness": 0.2, "margin_m": 1}},
    "field": {"length_m": 18, "width_m": 12},
    "tick": {"park_margin_m": 0.7, "attacker_margin_m": 0.4}})");
  const std::string top = Write(dir, "top.json", R"({
    "plugins": {"cover": {"margin_m": 2}, "attack": {"speed": 3}},
    "field": {"width_m": 11},
    "tick": {"park_margin_m": 0.9}})");
  const StrategyConfig c = LoadStrategyConfigOver(top, LoadStrategyConfig(base));
  ASSERT_TRUE(Find(c, "cover", "aggressiveness"));
  EXPECT_DOUBLE_EQ(Find(c, "cover", "aggressiveness")->value, 0.2);
  ASSERT_TRUE(Find(c, "cover", "margin_m"));
  EXPECT_DOUBLE_EQ(Find(c, "cover", "margin_m")->value, 2);
  EXPECT_EQ(Find(c, "cover", "margin_m")->file, top);
  ASSERT_TRUE(Find(c, "attack", "speed"));
  EXPECT_DOUBLE_EQ(c.field.length_m, 18);
  EXPECT_DOUBLE_EQ(c.field.width_m, 11);
  EXPECT_DOUBLE_EQ(c.tick.park_margin_m, 0.9);
  EXPECT_DOUBLE_EQ(c.tick.attacker_margin_m, 0.4);
  // The merged field is checked as one: a goal wider than the layered field is refused.
  const std::string narrow = Write(dir, "narrow.json", R"({"field": {"goal_width_m": 11.5}})");
  EXPECT_THROW_MSG(LoadStrategyConfigOver(narrow, c), Error, "narrow.json: /field/goal_width_m");

  const std::string text = ExplainStrategyConfig(c);
  EXPECT_THAT(text, ::testing::StartsWith("layers (bottom first): built-in defaults, " + base +
                                          ", " + top + "\n"));
  EXPECT_THAT(text, ::testing::ContainsRegex("\n/field/length_m = 18.0 +" + base + "\n"));
  EXPECT_THAT(text, ::testing::ContainsRegex("\n/field/width_m = 11.0 +" + top + "\n"));
  EXPECT_THAT(text, ::testing::ContainsRegex("\n/plugins/cover/aggressiveness = 0.2 +" + base));
  EXPECT_THAT(text, ::testing::ContainsRegex("\n/tick/taker_distance_m = 0.5 +built-in default\n"));
}

TEST(ConfigLayers, EvalExplainConfigPrintsTheEffectiveConfig) {
  const fs::path dir = test::FreshDir("pbs_config_layers", "eval");
  const std::string user = Write(dir, "mine.json", R"({"grid": {"cell_m": 0.2}})");
  test::CliRun r = test::RunPbs("eval --explain-config --config " + user);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::ContainsRegex("\n/grid/cell_m = 0.2 +" + user + "\n"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex(
                         "\n/formulas/goal = \"[a-z_]+\" +[^ ]*/config/strategy.json\n"));
  r = test::RunPbs("eval --explain-config " + user);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs eval: --explain-config takes no situation (it decides nothing)\n");
  r = test::RunPbs("eval");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::StartsWith("pbs eval: missing argument"));
}

}  // namespace
}  // namespace pbs
