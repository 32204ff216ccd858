// Plugin faults contained (plugin_faults.h): the deliberately faulty test plugins, real shared
// libraries (tests/plugins/faulty/), throw or return values outside their range inside the tick;
// each fault is named (plugin, call, what), counted, listed in the decision record, and the tick
// falls back and completes. `pbs station` with the same plugins over UDP: test_station_faults.cpp.
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "faulty_config.h"
#include "pbs/core/config.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/play.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/strategy.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs {
namespace {

using test::FaultModes;

struct OwnError : std::logic_error {
  using std::logic_error::logic_error;
};
struct NotAnException {};

template <class E>
std::string Described(E e) {
  try {
    throw e;
  } catch (...) {
    return DescribeCurrentException();
  }
}

TEST(PluginFaults, AnExceptionIsDescribedByItsTypeAndMessage) {
  EXPECT_EQ(Described(std::runtime_error("boom")), "threw std::runtime_error: boom");
  EXPECT_EQ(Described(OwnError("bad")), "threw pbs::(anonymous namespace)::OwnError: bad");
  EXPECT_EQ(Described(42), "threw a non-standard exception (int)");
  EXPECT_EQ(Described(NotAnException{}),
            "threw a non-standard exception (pbs::(anonymous namespace)::NotAnException)");
  EXPECT_EQ(Described(std::runtime_error("two\nlines")), "threw std::runtime_error: two lines");
}

TEST(PluginFaults, OneEntryPerPluginAndCallInATickCountsSinceTheStart) {
  PluginFaults faults;
  faults.BeginTick(1.0);
  faults.Report("a", "Probability", "returned nan, outside [0, 1]");
  faults.Report("a", "Probability", "returned 5, outside [0, 1]");
  faults.Report("b", "Evaluate", "threw std::runtime_error: x");
  ASSERT_EQ(faults.tick().size(), 2u);
  EXPECT_EQ(faults.tick()[0].count, 2u);
  EXPECT_EQ(faults.tick()[0].what, "returned nan, outside [0, 1]");  // the first one's
  EXPECT_EQ(FormatFault(faults.tick()[0]),
            "plugin 'a' Probability: returned nan, outside [0, 1] (x2)");
  EXPECT_EQ(faults.last().plugin, "b");
  faults.BeginTick(2.0);
  EXPECT_TRUE(faults.tick().empty());
  EXPECT_EQ(faults.total(), 3u);
  EXPECT_EQ(faults.by_plugin().at("a"), 2u);
  EXPECT_EQ(FaultsToJson({faults.last()}).dump(),
            R"([{"plugin":"b","call":"Evaluate","what":"threw std::runtime_error: x","count":1}])");
}

TEST(PluginFaults, WithoutASinkAFaultThrowsNamingThePlugin) {
  EXPECT_THROW_MSG(Contain(nullptr, "p", "Probability", [] { throw std::runtime_error("x"); }),
                   PluginError, "^plugin 'p': Probability\\(\\) threw std::runtime_error: x$");
  EXPECT_TRUE(Contain(nullptr, "p", "Probability", [] {}));
}

// A strategy on the faulty plugins (real libraries), in the modes asked for.
class FaultyStrategy {
 public:
  explicit FaultyStrategy(const FaultModes& modes, const std::string& name = "config") {
    config_ =
        LoadStrategyConfig(test::WriteFaultyConfig(test::FreshDir("plugin_faults", name), modes));
    PreparePluginHost(host_, config_);
    strategy_ = std::make_unique<Strategy>(config_, host_);
  }
  const Decision& Decide(const char* situation) {
    return strategy_->Decide(WorldFromSituation(Json::parse(situation), "test", config_.field));
  }
  /// The same at time `time_s`.
  const Decision& Decide(const char* situation, double time_s) {
    sdk::World w = WorldFromSituation(Json::parse(situation), "test", config_.field);
    w.time_s = time_s;
    return strategy_->Decide(w);
  }
  Strategy& strategy() { return *strategy_; }

 private:
  StrategyConfig config_;
  PluginHost host_;
  std::unique_ptr<Strategy> strategy_;
};

const char* kSituation = R"({
  "team": [{"id": 1, "x": -10.4, "y": 0}, {"id": 2, "x": -3, "y": 1}, {"id": 3, "x": 1.5, "y": 3.5},
           {"id": 4, "x": 2.5, "y": -3}, {"id": 5, "x": 6, "y": 0.5}],
  "opponents": [{"x": 10.2, "y": -0.7}, {"x": 4, "y": 1.5}],
  "ball": {"x": -2.7, "y": 1.0, "owner": 2}
})";

const PluginFault* FaultOf(const Decision& d, const std::string& plugin) {
  for (const PluginFault& f : d.faults)
    if (f.plugin == plugin) return &f;
  return nullptr;
}

void ExpectEveryRobotCommanded(const Decision& d) {
  ASSERT_EQ(d.robots.size(), 5u);
  for (const RobotDecision& r : d.robots) {
    EXPECT_FALSE(r.skill.empty()) << r.id;
    for (double a : r.command.args) EXPECT_TRUE(std::isfinite(a)) << r.id;
  }
}

TEST(PluginFaults, WorkingFaultyPluginsMakeNoFaults) {
  FaultyStrategy s({});
  const Decision& d = s.Decide(kSituation);
  EXPECT_TRUE(d.faults.empty());
  EXPECT_EQ(d.game_leaf, test::kHoldsLeaf);
  EXPECT_EQ(d.play.Edge(1, 2), 0.5);
  EXPECT_FALSE(DecisionToJson(d, s.strategy()).contains("faults"));
}

struct FormulaCase {
  int mode;
  const char* what;
};
class FaultyFormula : public ::testing::TestWithParam<FormulaCase> {};

TEST_P(FaultyFormula, ItsEdgesScoreZeroAndTheTickCompletes) {
  FaultyStrategy s({.formula = GetParam().mode});
  const Decision& d = s.Decide(kSituation);
  const PluginFault* f = FaultOf(d, "faulty_formula");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->call, "Probability");
  EXPECT_EQ(f->what, GetParam().what);
  EXPECT_EQ(f->count, 20u);  // every pass of five robots, both ways (it is not symmetric)
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      if (i != j) {
        EXPECT_EQ(d.play.Edge(i, j), 0.0) << i << " -> " << j;
      }
  EXPECT_GT(d.play.Edge(1, sdk::kGoalNode), 0.0);  // the goal formula is another plugin
  ExpectEveryRobotCommanded(d);
  const Json j = DecisionToJson(d, s.strategy());
  ASSERT_TRUE(j.contains("faults"));
  EXPECT_EQ(j["faults"][0]["plugin"], "faulty_formula");
  EXPECT_EQ(j["faults"][0]["what"], GetParam().what);
  EXPECT_EQ(s.strategy().faults().by_plugin().at("faulty_formula"), f->count);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, FaultyFormula,
    ::testing::Values(FormulaCase{1, "threw std::runtime_error: the formula divided by zero"},
                      FormulaCase{2, "threw a non-standard exception (pbs::test_plugins::Tantrum)"},
                      FormulaCase{3, "returned nan, outside [0, 1]"},
                      FormulaCase{4, "returned 5, outside [0, 1]"},
                      FormulaCase{5, "returned -1, outside [0, 1]"},
                      FormulaCase{6, "returned inf, outside [0, 1]"}));

TEST(PluginFaults, AFaultingConditionDoesNotHoldAndKeepsItsMemory) {
  for (int mode : {1, 2}) {
    FaultyStrategy s({.condition = mode}, "condition" + std::to_string(mode));
    const Decision& d = s.Decide(kSituation);
    EXPECT_EQ(d.game_leaf, test::kFailsLeaf) << mode;
    const PluginFault* f = FaultOf(d, "faulty_condition");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->call, "Evaluate");
    EXPECT_EQ(f->what, mode == 1 ? "threw std::runtime_error: the condition lost its place"
                                 : "threw a non-standard exception (pbs::test_plugins::Tantrum)");
    ExpectEveryRobotCommanded(d);
  }
  // The memory the condition wrote before it threw is put back.
  PluginHost host;
  host.ScanDir(test::TestPluginDir("faulty"), true);
  host.AddStaticPlugins();  // the skills the leaves name
  PluginFaults faults;
  TreeOptions options{&host, {}, nullptr, nullptr, &faults};
  const auto tree = Tree::Parse(
      R"({"condition": "faulty_condition", "A": {"skills": ["Move"]}, "!A": {"skills": ["Stop"]}})",
      "t.json", TreeKind::kGame, options);
  sdk::World world;
  sdk::PlaySummary play;
  sdk::BallHistory history;
  sdk::Field field;
  sdk::ConditionContext ctx{&world, &field, &play, &history, -1, 0, nullptr};
  TreeMemory memory;
  EXPECT_EQ(tree->Evaluate(ctx, memory).name, "!A");
  ASSERT_EQ(memory.tests.size(), 1u);
  EXPECT_EQ(memory.tests[0].value, 0.0);
  EXPECT_EQ(faults.total(), 1u);
}

struct MapCase {
  int mode;
  const char* call;
  const char* what;
};
class FaultyMap : public ::testing::TestWithParam<MapCase> {};

TEST_P(FaultyMap, ItContributesNothing) {
  FaultyStrategy faulty({.map = GetParam().mode}, "faulty");
  FaultyStrategy without({.map = 0, .map_weight = 0}, "without");
  const Decision& d = faulty.Decide(kSituation);
  without.Decide(kSituation);
  const PluginFault* f = FaultOf(d, "faulty_map");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->call, GetParam().call);
  EXPECT_THAT(f->what, ::testing::MatchesRegex(GetParam().what));
  ExpectEveryRobotCommanded(d);
  for (int id = 2; id <= 5; ++id) {
    MapSnapshot a, b;
    ASSERT_TRUE(faulty.strategy().MapOf(id, "", a));
    ASSERT_TRUE(without.strategy().MapOf(id, "", b));
    EXPECT_EQ(a.values, b.values) << "robot " << id;
    EXPECT_EQ(a.target, b.target) << "robot " << id;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, FaultyMap,
    ::testing::Values(
        MapCase{1, "Placements", "threw std::runtime_error: the map lost the robot"},
        MapCase{2, "Placements", "threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"},
        MapCase{3, "Placements",
                "returned a stamp at \\(nan, 0\\) with scale 1, not finite numbers within 1e6 m"},
        MapCase{4, "StampValue",
                "returned nan at \\(-1, -1\\) of variant 0, not a finite number \\(mode = 4\\)"},
        MapCase{5, "StampValue", "threw std::runtime_error: the stamp has no value here"}));

TEST(PluginFaults, AMapWhosePrecomputeFailedStaysOutUntilItsParametersChange) {
  FaultyStrategy s({.map = 4});
  EXPECT_EQ(s.Decide(kSituation).faults.size(), 1u);
  EXPECT_TRUE(s.Decide(kSituation).faults.empty());  // not tried again: still left out
  EXPECT_EQ(s.strategy().faults().total(), 1u);
  HeatMapEngine& maps = s.strategy().heat_maps();
  const int index = maps.IndexOf("faulty_map");
  sdk::Params fine = maps.params(index);
  fine.Set(0, 0);
  maps.SetParams(index, fine);
  EXPECT_TRUE(s.Decide(kSituation).faults.empty());
  MapSnapshot snap;
  ASSERT_TRUE(s.strategy().MapOf(3, "", snap));
  ASSERT_TRUE(snap.has_target);
  EXPECT_LT(sdk::Distance(snap.target, {1.5, 3.5}), 0.1);  // the warm disc on robot 3 is back
}

TEST(PluginFaults, AFaultingSkillKeepsTheRobotsLastGoodCommandForAMomentThenHalts) {
  // FaultyMove (tests/plugins/faulty/faulty_skill.cpp) on the game leaf's any-robot listings: it
  // works until 1 s, then throws.
  FaultyStrategy s({.skill = 1, .skill_from_s = 1.0}, "skill_hold");
  Strategy& strategy = s.strategy();
  auto at = [&](double t) -> const Decision& { return s.Decide(kSituation, t); };
  auto movers = [](const Decision& d) {
    std::map<int, sdk::SkillCommand> out;
    for (const RobotDecision& r : d.robots)
      if (r.skill == "FaultyMove") out[r.id] = r.command;
    return out;
  };
  movers(at(0.5));
  const std::map<int, sdk::SkillCommand> good = movers(at(0.9));
  ASSERT_FALSE(good.empty());
  EXPECT_TRUE(strategy.last().faults.empty());
  // 0.3 s after its last good command a robot whose skill faults keeps that command ...
  const Decision& held = at(1.2);
  const PluginFault* f = FaultOf(held, "faulty_skill");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->call, "Arguments");
  EXPECT_EQ(f->what, "threw std::runtime_error: the skill forgot the way");
  EXPECT_EQ(f->count, good.size());
  for (const RobotDecision& r : held.robots) {
    if (!good.count(r.id)) continue;
    EXPECT_TRUE(r.skill_fault) << r.id;
    EXPECT_EQ(r.skill, "FaultyMove") << r.id;
    EXPECT_EQ(r.command, good.at(r.id)) << r.id;
    EXPECT_EQ(r.intent.kind, sdk::BallIntent::Kind::kNone) << r.id;
  }
  int flagged = 0;
  const Json record = DecisionToJson(held, strategy);
  for (const Json& r : record["robots"])
    flagged += r.contains("skill_fault") && r["skill_fault"] == true;
  EXPECT_EQ(flagged, static_cast<int>(good.size()));
  ASSERT_TRUE(record.contains("faults"));
  EXPECT_EQ(record["faults"][0]["plugin"], "faulty_skill");
  // ... and 0.6 s after it (more than TickParams::skill_fault_hold_s) it gets the halt skill.
  for (const RobotDecision& r : at(1.5).robots) {
    if (!good.count(r.id)) continue;
    EXPECT_TRUE(r.skill_fault) << r.id;
    EXPECT_EQ(r.skill, "Stop") << r.id;
    EXPECT_EQ(r.command.skill_id, sdk::kSkillStop) << r.id;
    EXPECT_EQ(r.command.args, sdk::SkillCommand{}.args) << r.id;
  }
  EXPECT_EQ(strategy.faults().by_plugin().at("faulty_skill"), 2 * good.size());
}

struct SkillFaultCase {
  int mode;
  const char* what;  // regex
};
class SkillFaults : public ::testing::TestWithParam<SkillFaultCase> {};

TEST_P(SkillFaults, AreNamedAndTheRobotHalts) {
  FaultyStrategy s({.skill = GetParam().mode}, "skill_" + std::to_string(GetParam().mode));
  const Decision& d = s.Decide(kSituation);
  ExpectEveryRobotCommanded(d);
  const PluginFault* f = FaultOf(d, "faulty_skill");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->call, "Arguments");
  EXPECT_THAT(f->what, ::testing::MatchesRegex(GetParam().what));
  int halted = 0;
  for (const RobotDecision& r : d.robots) {
    if (!r.skill_fault) continue;
    ++halted;
    EXPECT_EQ(r.skill, "Stop") << r.id;  // no good command before: the halt skill at once
    EXPECT_EQ(r.intent.kind, sdk::BallIntent::Kind::kNone) << r.id;
  }
  EXPECT_EQ(static_cast<std::uint64_t>(halted), f->count);
  EXPECT_GE(halted, 3);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, SkillFaults,
    ::testing::Values(
        SkillFaultCase{2, "threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"},
        SkillFaultCase{3, "returned argument 2 = nan, not a finite number"},
        SkillFaultCase{4, "returned argument 3 = 5 \\('Ori'\\), outside its declared \\[0, 1\\]"},
        SkillFaultCase{5,
                       "returned a pass intent to \\(.*\\), receiver -1 of 5, which is not a "
                       "kick the tick can follow"},
        SkillFaultCase{6, "returned argument 5 = inf, not a finite number"}),
    [](const auto& info) { return "mode" + std::to_string(info.param.mode); });

}  // namespace
}  // namespace pbs
