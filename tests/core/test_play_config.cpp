// Swapping formulae in the strategy config, with the real .so plugins of the build: no
// recompiling, and a clear error for a formula that does not exist.
#include <filesystem>
#include <fstream>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/play.h"
#include "pbs/core/play_json.h"
#include "pbs/core/plugin_host.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string WriteConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pbs_play_config";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

struct Loaded {
  std::unique_ptr<PluginHost> host = std::make_unique<PluginHost>();
  StrategyConfig config;
};

Loaded Load(const std::string& file) {
  Loaded l;
  l.config = LoadStrategyConfig(file);
  l.host->ScanDir(PBS_BUILD_PLUGIN_DIR, true);
  return l;
}

sdk::World ShotPastTheKeeper() {
  sdk::World w;
  sdk::TeamRobot a, b;
  a.id = 2;
  a.pose = {6, 0, 0};
  b.id = 3;
  b.pose = {-3, 0, 0};  // 9 m behind: a long pass
  w.team = {a, b};
  w.opponents = {{{10.6, 0}, {}, 1}};  // on the line to the goal's centre
  w.ball.owner = sdk::BallOwner::kOurs;
  w.ball.owner_id = 3;
  return w;
}

TEST(PlayConfig, SwappingFormulaeInTheConfigChangesTheResult) {
  Loaded def = Load(WriteConfig(
      "default.json", R"({"formulas": {"pass": "pass_probability", "goal": "goal_probability"}})"));
  Loaded swapped = Load(WriteConfig(
      "swapped.json",
      R"({"formulas": {"pass": "pass_probability_precision", "goal": "goal_open_angle"}})"));
  PlayGenerator a(CreatePlayFormulas(*def.host, def.config));
  PlayGenerator b(CreatePlayFormulas(*swapped.host, swapped.config));
  // Both come from shared libraries in the build's plugin folder.
  EXPECT_THAT(swapped.host->Find("goal_open_angle")->manifest.library,
              ::testing::EndsWith("libpbs_goal_open_angle.so"));
  EXPECT_THAT(swapped.host->Find("pass_probability_precision")->manifest.library,
              ::testing::EndsWith("libpbs_pass_probability.so"));
  const sdk::World w = ShotPastTheKeeper();
  const sdk::PlaySummary& pa = a.Generate(w, sdk::Field{});
  const sdk::PlaySummary& pb = b.Generate(w, sdk::Field{});
  // The keeper on the centre line blocks goal_probability; goal_open_angle sees both posts.
  EXPECT_EQ(pa.Edge(0, sdk::kGoalNode), 0.0);
  EXPECT_GT(pb.Edge(0, sdk::kGoalNode), 0.3);
  // The 9 m pass: deviation 8 m by default, 4 m in the precision variant.
  EXPECT_DOUBLE_EQ(pa.Edge(1, 0), std::exp(-16.0 / 128));
  EXPECT_DOUBLE_EQ(pb.Edge(1, 0), std::exp(-16.0 / 32));
  EXPECT_NE(pa.probability, pb.probability);
  // The decision names the formulae in use with their resolved parameters.
  const Json params = FormulaParametersToJson(b.formulas());
  EXPECT_EQ(params["pass_probability_precision"]["deviation_m"], 4.0);
  EXPECT_EQ(params["goal_open_angle"]["robot_size_m"], 0.5);
  EXPECT_FALSE(params.contains("pass_probability"));
}

TEST(PlayConfig, ConfigOverridesReachTheFormula) {
  Loaded l = Load(
      WriteConfig("override.json", R"({"plugins": {"pass_probability": {"best_distance_m": 9}}})"));
  PlayGenerator g(CreatePlayFormulas(*l.host, l.config));
  EXPECT_DOUBLE_EQ(g.Generate(ShotPastTheKeeper(), sdk::Field{}).Edge(1, 0), 1.0);
  EXPECT_EQ(FormulaParametersToJson(g.formulas())["pass_probability"]["best_distance_m"], 9.0);
}

TEST(PlayConfig, UnknownFormulaIsRefusedNamingTheConfigKey) {
  const std::string file = WriteConfig("typo.json", R"({"formulas": {"goal": "goal_probabilty"}})");
  Loaded l = Load(file);
  EXPECT_THROW_MSG(
      CreatePlayFormulas(*l.host, l.config), Error,
      "typo\\.json: /formulas/goal: no formula plugin 'goal_probabilty' \\(did you mean "
      "'goal_probability'\\?\\)");
  const std::string wrong_kind =
      WriteConfig("kind.json", R"({"formulas": {"pass": "forward_field"}})");
  Loaded k = Load(wrong_kind);
  EXPECT_THROW_MSG(CreatePlayFormulas(*k.host, k.config), Error,
                   "kind\\.json: /formulas/pass: no formula plugin 'forward_field'.*is a base_map");
}

}  // namespace
}  // namespace pbs
