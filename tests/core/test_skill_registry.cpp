// The skill registry: every skill plugin found, by kind, with its declaration checked at load,
// looked up by wire id and by tree name, with the config's parameter overrides.
#include <cmath>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "test_util.h"

namespace pbs {
namespace {

using sdk::SkillRole;

TEST(SkillRegistry, FindsEverySkillPluginByKindWithItsDeclaration) {
  PluginHost host;
  host.ScanDir(test::TestPluginDir("wave"), /*must_exist=*/true);
  host.AddStaticPlugins();
  const auto skills = SkillRegistry::Load(host);
  EXPECT_EQ(skills->Names(), (std::vector<std::string>{"Stop", "Move", "Attack", "Kick", "Receive",
                                                       "Cover", "Defend", "Control", "Wave"}));
  const LoadedSkill* wave = skills->ById(8);
  ASSERT_NE(wave, nullptr);
  EXPECT_EQ(wave->plugin, "wave");
  EXPECT_EQ(wave->decl.name, "Wave");
  EXPECT_EQ(wave->decl.role, SkillRole::kAnyRobot);
  EXPECT_EQ(wave->decl.args.size(), 3u);
  EXPECT_EQ(wave->decl.args[2].unit, "rad/s");
  EXPECT_EQ(skills->ByName("Wave"), wave);
  EXPECT_EQ(skills->ByName("wave"), nullptr);  // tree names are the declared ones
  EXPECT_EQ(skills->ById(9), nullptr);
  EXPECT_EQ(skills->ById(-1), nullptr);
  EXPECT_EQ(skills->ById(sdk::kMaxSkillId + 1), nullptr);
  EXPECT_EQ(skills->NameOf(9), "skill 9");
  // A role's first skill is its lowest id: Move, not Wave.
  EXPECT_EQ(skills->First(SkillRole::kAnyRobot)->decl.name, "Move");
  EXPECT_EQ(skills->First(SkillRole::kHalt)->decl.name, "Stop");
  EXPECT_EQ(skills->First(SkillRole::kManual)->decl.name, "Control");
}

TEST(SkillRegistry, ParametersComeWithTheConfigsOverrides) {
  PluginHost host;
  host.AddStaticPlugins();
  StrategyConfig config;
  config.plugin_params["defend"] = {
      {"arc_radius_m", 1.25, false, false, "strategy.json", "/plugins/defend/arc_radius_m"}};
  EXPECT_DOUBLE_EQ(SkillRegistry::Load(host, config)->ById(6)->params.Get("arc_radius_m"), 1.25);
  EXPECT_DOUBLE_EQ(SkillRegistry::Load(host)->ById(6)->params.Get("arc_radius_m"), 0.6);
}

TEST(SkillRegistry, TwoPluginsWithOneIdAreRefusedNamingBoth) {
  PluginHost host;
  host.ScanDir(test::TestPluginDir("wave"), true);
  host.ScanDir(test::TestPluginDir("dup_skill"), true);
  host.AddStaticPlugins();
  EXPECT_THROW_MSG(SkillRegistry::Load(host), Error,
                   "skill plugins 'wave' and 'wave_again' both declare id 8");
}

sdk::SkillDecl Good() {
  return {9,
          "Sweep",
          SkillRole::kMarker,
          {sdk::ArgX("X", "a point"), sdk::ArgY("Y", "a point"), sdk::ArgFlag("F", "a flag")},
          {sdk::When(sdk::Arrow(sdk::kMarkAtRobot, 0, 0x123456), 2)}};
}

TEST(SkillRegistry, BadDeclarationsAreRefusedWithTheReason) {
  EXPECT_NO_THROW(SkillRegistry::Check("p", Good()));
  struct Case {
    void (*spoil)(sdk::SkillDecl&);
    const char* message;
  };
  const Case cases[] = {
      {[](sdk::SkillDecl& d) { d.id = 256; },
       "p: declares skill 'Sweep' with id 256, outside 0..255"},
      {[](sdk::SkillDecl& d) { d.id = -1; }, "with id -1, outside 0..255"},
      {[](sdk::SkillDecl& d) { d.name = "sweep"; }, "whose name 'sweep' is not CamelCase"},
      {[](sdk::SkillDecl& d) { d.name = "Sw eep"; }, "whose name 'Sw eep' is not CamelCase"},
      {[](sdk::SkillDecl& d) { d.name.clear(); }, "p: declares a skill whose name '' is not"},
      {[](sdk::SkillDecl& d) { d.role = static_cast<SkillRole>(8); }, "with role 8, which is none"},
      {[](sdk::SkillDecl& d) { d.args.resize(8, sdk::ArgFlag("F", "")); },
       "with 8 arguments; a command has 7"},
      {[](sdk::SkillDecl& d) { d.args[2].min = 2; },
       "whose argument 2 'F' has the range \\[2, 1\\] \\(finite, min <= max expected\\)"},
      {[](sdk::SkillDecl& d) { d.args[2].max = std::nan(""); }, "argument 2 'F' has the range"},
      {[](sdk::SkillDecl& d) { d.args.erase(d.args.begin() + 1); },
       "whose argument 0 'X' is a point's x not followed by its y"},
      {[](sdk::SkillDecl& d) { d.args.erase(d.args.begin()); },
       "whose argument 0 'Y' is a point's y not preceded by its x"},
      {[](sdk::SkillDecl& d) { d.args[0].name.clear(); }, "whose argument 0 has no name"},
      {[](sdk::SkillDecl& d) { d.marks[0].to = 2; },
       "whose mark 0 starts or ends at 2, which is neither the robot \\(-1\\), the ball \\(-2\\) "
       "nor a point's x argument"},
      {[](sdk::SkillDecl& d) { d.marks[0].from = -3; }, "whose mark 0 starts or ends at -3"},
      {[](sdk::SkillDecl& d) { d.marks[0].when_arg = 3; },
       "whose mark 0 depends on argument 3, which it does not declare"},
      {[](sdk::SkillDecl& d) { d.marks[0].rgb = 0x1000000; }, "has a colour beyond 0xffffff"},
      {[](sdk::SkillDecl& d) { d.marks[0].width_px = 0; },
       "has the width 0 px \\(0 < width <= 20\\)"},
      {[](sdk::SkillDecl& d) { d.marks[0].radius_m = -1; }, "has the radius -1 m"},
  };
  for (const Case& c : cases) {
    sdk::SkillDecl d = Good();
    c.spoil(d);
    EXPECT_THROW_MSG(SkillRegistry::Check("p", d), Error, c.message);
  }
}

}  // namespace
}  // namespace pbs
