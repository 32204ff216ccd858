// The heat-map engine: composition (eq 7.11, 7.12), clip, rules and exclusion, caching of
// stamps and static sums, weights, the grid, and strict weight files.
#include "pbs/core/heat_map.h"

#include <atomic>
#include <cmath>
#include <limits>

#include "pbs/core/error.h"
#include "pbs/core/map_weights.h"
#include "tests/maps/map_fixture.h"

namespace pbs {
namespace {

using test::MapFixture;
constexpr float kEps = 1e-5f;

// A robot stamp that counts how often the engine asks it for anything.
class CountingMap : public sdk::BaseMap {
 public:
  static inline std::atomic<int> placements{0}, values{0};
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("radius_m", 1.0, 0.1, 5.0, "m", "stamp radius")};
  }
  sdk::MapScope Scope() const override { return sdk::MapScope::kRobot; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kInfluence; }
  double StampRadius(const sdk::Params& p) const override { return p.Get("radius_m"); }
  float StampValue(double, double, int, const sdk::Params&) const override {
    ++values;
    return 0.25f;
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params&,
                  std::vector<sdk::Placement>& out) const override {
    ++placements;
    out.push_back({ctx.self().pose.position()});
  }
};

int AddCounting(MapFixture& f) {
  CountingMap::placements = 0;
  CountingMap::values = 0;
  auto map = std::make_shared<CountingMap>();
  sdk::Params p(map->Parameters(), {1.0});
  return f.engine.AddMap("counting", map, p);
}

TEST(HeatMapEngine, GridCoversTheFieldAndItsBorder) {
  MapFixture f;
  EXPECT_EQ(f.engine.grid().cols, 240);
  EXPECT_EQ(f.engine.grid().rows, 160);
  EXPECT_DOUBLE_EQ(f.engine.grid().origin_x, -12.0);
  EXPECT_DOUBLE_EQ(f.engine.grid().origin_y, -8.0);
  HeatMapEngine fine(sdk::Field{}, 0.05, 1e-3);
  EXPECT_EQ(fine.grid().cols, 480);
  EXPECT_EQ(fine.grid().rows, 320);
  const sdk::GridSpec& g = f.engine.grid();
  EXPECT_EQ(g.Col(-12.0), 0);
  EXPECT_EQ(g.Col(11.99), 239);
  EXPECT_EQ(g.Row(-8.01), -1);
  EXPECT_DOUBLE_EQ(g.CellCentre(0, 0).x, -11.95);
  EXPECT_DOUBLE_EQ(g.CellCentre(g.Index(3, 2)).y, -7.75);
}

TEST(HeatMapEngine, RefusesAResolutionThatDoesNotFit) {
  EXPECT_THROW_MSG(HeatMapEngine(sdk::Field{}, 0.07, 1e-3), Error,
                   "grid.cell_m 0.07 m does not divide the field plus its border \\(24 x 16 m\\)");
  EXPECT_THROW_MSG(LoadStrategyConfig(test::DataPath("configs/bad_cell.json")), Error,
                   "bad_cell.json: /grid/cell_m: 0.07 m does not divide the field plus its border");
}

TEST(HeatMapEngine, SumsWeightedInfluencesThenClips) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"forward_field", 0.5}, {"radius_with_ball", 0.8}});
  f.Compute();
  const double fwd = (0.05 + 11) / 22, fwd_far = (5.05 + 11) / 22;
  EXPECT_NEAR(f.At(0, {1.55, 0.05}), 0.5 * (1.55 + 11) / 22 + 0.8 * 0.75, kEps);
  EXPECT_NEAR(f.At(0, {5.05, 0.05}), 0.5 * fwd_far, kEps);
  f.Weights({{"forward_field", 1.0}, {"radius_with_ball", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), 1.0f, kEps);  // 1 + 0.5 clipped
  (void)fwd;
  f.Weights({{"opponents_circle", 1.0}, {"teammates", 1.0}});
  f.AddOpponent({3.05, 0.05});
  f.AddRobot({3.05, 0.05});
  f.Weights({{"opponents_circle", 1.0}, {"teammates", 1.0}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {3.05, 0.05}), -1.0f, kEps);  // -2 clipped
}

TEST(HeatMapEngine, ExcludedCellsReadMinusOneAndAreNeverTheTarget) {
  // An all-negative map: without the exclusion the multiplied-out border (0) would beat every
  // cell of the field (< 0).
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"circle_field", 0.5}, {"outside_field", 1.0}});
  f.world.team[0].pose = {-30.0, 0.0, 0};  // its disc is off the grid: every cell is -0.5
  f.Compute();
  EXPECT_NEAR(f.At(0, {-11.55, 7.55}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {0.05, 0.05}), -0.5f, kEps);
  const TargetResult& t = f.engine.target(0);
  ASSERT_TRUE(t.found);
  EXPECT_FLOAT_EQ(t.max_value, -0.5f);
  EXPECT_EQ(t.region_cells, 220 * 140);  // the whole field, none of the border
  EXPECT_NEAR(t.target.x, 0.0, 1e-9);
  EXPECT_NEAR(t.target.y, 0.0, 1e-9);
  // Every cell excluded: no target.
  f.Weights({{"dribble_radius", 1.0}, {"outside_field", 1.0}});
  f.world.team[0].holds_ball = true;
  f.anchors[0].has_grab_point = true;
  f.anchors[0].grab_point = {-30, 0};  // a circle off the grid
  f.Compute();
  EXPECT_FALSE(f.engine.target(0).found);
}

TEST(HeatMapEngine, ZeroWeightMapsCostNothingInATick) {
  MapFixture f;
  const int counting = AddCounting(f);
  EXPECT_EQ(CountingMap::values, 21 * 21);  // precomputed when added, not in a tick
  f.AddRobot({0.05, 0.05});
  f.Weights({{"forward_field", 1.0}});
  f.Compute();
  f.Compute();
  EXPECT_EQ(CountingMap::placements, 0);
  EXPECT_EQ(CountingMap::values, 21 * 21);
  f.weights[0].Set(static_cast<std::size_t>(counting), 1.0f);
  f.Compute();
  EXPECT_EQ(CountingMap::placements, 1);
  EXPECT_EQ(CountingMap::values, 21 * 21);
  EXPECT_NEAR(f.At(0, {0.55, 0.05}), std::min(1.0, (0.55 + 11) / 22 + 0.25), kEps);
}

TEST(HeatMapEngine, PrecomputesWhenAddedAndOncePerParameterChange) {
  MapFixture f;
  const int builtins = f.engine.map_count();
  EXPECT_EQ(f.engine.precompute_count(), builtins);
  const int counting = AddCounting(f);
  EXPECT_EQ(f.engine.precompute_count(), builtins + 1);
  f.AddRobot({0.05, 0.05});
  f.AddOpponent({2.05, 2.05});
  f.Weights({{"opponents_cone", 1.0}, {"ideal_goal", 0.3}, {"counting", 1.0}});
  const int values = CountingMap::values;
  for (int i = 0; i < 5; ++i) f.Compute();  // no tick precomputes, not even the first
  EXPECT_EQ(f.engine.precompute_count(), builtins + 1);
  EXPECT_EQ(CountingMap::values, values);
  // Setting the same values again changes nothing; changing one map's redoes that map only, at
  // once.
  f.engine.SetParams(counting, f.engine.params(counting));
  EXPECT_EQ(f.engine.precompute_count(), builtins + 1);
  sdk::Params p = f.engine.params(counting);
  p.Set(0, 2.0);
  f.engine.SetParams(counting, p);
  EXPECT_EQ(f.engine.precompute_count(), builtins + 2);
  EXPECT_EQ(CountingMap::values, values + 41 * 41);
  f.Compute();
  EXPECT_EQ(CountingMap::values, values + 41 * 41);
  EXPECT_NEAR(f.At(0, {-1.85, 0.05}), 0.25f, 1e-4);  // 1.9 m out: inside the 2 m stamp only
  // A static map's change shows in the next tick (its cached weighted sum is dropped).
  const float before = f.At(0, {6.05, 0.05});
  const int goal = f.engine.IndexOf("ideal_goal");
  sdk::Params g = f.engine.params(goal);
  g.Set(0, 8.0);
  f.engine.SetParams(goal, g);
  f.Compute();
  EXPECT_NE(f.At(0, {6.05, 0.05}), before);
  EXPECT_EQ(f.engine.precompute_count(), builtins + 3);
}

// A player tree's states' static sums are made when the tree is loaded (PrepareWeights), so no
// tick makes one; they outlast the cache's bound and are made again, at once, when a static
// map's parameters change.
TEST(HeatMapEngine, PreparedWeightsLeaveNoStaticSumToATick) {
  MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"forward_field", 0.6}, {"ideal_goal", 0.3}, {"outside_field", 1.0}});
  const MapWeights prepared = f.weights[0];
  f.engine.PrepareWeights(std::span<const MapWeights>(&prepared, 1));
  const int made = f.engine.static_sums_made();
  EXPECT_EQ(made, 2);  // the static influences' sum and the static rules' product
  f.Compute();
  EXPECT_EQ(f.engine.static_sums_made(), made);
  const std::vector<float> first(f.engine.final_map(0),
                                 f.engine.final_map(0) + f.engine.grid().size());
  const auto forward = static_cast<std::size_t>(f.engine.IndexOf("forward_field"));
  for (int i = 1; i <= 40; ++i) {  // other weights, made by the ticks, past the cache's bound
    f.weights[0].Set(forward, 0.01f * static_cast<float>(i));
    f.Compute();
  }
  EXPECT_EQ(f.engine.static_sums_made(), made + 40);
  f.weights[0] = prepared;
  f.Compute();
  EXPECT_EQ(f.engine.static_sums_made(), made + 40);
  for (int i = 0; i < f.engine.grid().size(); ++i)
    ASSERT_EQ(f.engine.final_map(0)[i], first[static_cast<std::size_t>(i)]);
  const int goal = f.engine.IndexOf("ideal_goal");
  sdk::Params g = f.engine.params(goal);
  g.Set(0, 8.0);
  f.engine.SetParams(goal, g);
  const int after_params = f.engine.static_sums_made();
  EXPECT_EQ(after_params, made + 40 + 2);
  f.Compute();
  EXPECT_EQ(f.engine.static_sums_made(), after_params);
}

TEST(HeatMapEngine, RobotsSharingWeightsGetTheSameMapsAsAlone) {
  MapFixture f;
  f.AddRobot({-3.05, 1.05});
  f.AddRobot({2.05, -2.05});
  f.AddOpponent({0.05, 0.05});
  f.Weights({{"opponents_circle", 0.7},
             {"distance", 0.6},
             {"forward_field", 0.2},
             {"outside_field", 1.0}});
  f.Compute();  // both robots point at equal weights: one group
  std::vector<float> shared(f.engine.final_map(1), f.engine.final_map(1) + f.engine.grid().size());
  const TargetResult t = f.engine.target(1);
  RobotMapInput alone{1, &f.weights[1], &f.anchors[1]};
  f.engine.Compute(f.world, std::span<const RobotMapInput>(&alone, 1));
  for (int i = 0; i < f.engine.grid().size(); ++i)
    ASSERT_EQ(f.engine.final_map(0)[i], shared[static_cast<std::size_t>(i)]);
  EXPECT_EQ(f.engine.target(0).target, t.target);
}

TEST(HeatMapEngine, ContributionsAddUpToTheFinalMap) {
  MapFixture f;
  f.AddRobot({-2.05, 1.05});
  f.AddRobot({3.05, -1.05});
  f.AddOpponent({0.05, 0.05});
  f.world.ball.position = {-1.0, 1.0};
  f.Weights({{"opponents_cone", 0.4},
             {"distance", 0.3},
             {"centre_field", 0.2},
             {"teammates", 0.5},
             {"circle_field", 0.1}});
  f.Compute();
  std::vector<std::vector<float>> parts;
  for (const char* name :
       {"opponents_cone", "distance", "centre_field", "teammates", "circle_field"}) {
    parts.emplace_back();
    f.engine.Contribution(f.world, {0, &f.weights[0], &f.anchors[0]}, f.engine.IndexOf(name),
                          parts.back());
  }
  for (int i = 0; i < f.engine.grid().size(); i += 37) {
    float sum = 0;
    for (const auto& p : parts) sum += p[static_cast<std::size_t>(i)];
    ASSERT_NEAR(f.engine.final_map(0)[i], std::clamp(sum, -1.0f, 1.0f), kEps) << "cell " << i;
  }
}

TEST(HeatMapEngine, WeightsAreCheckedByName) {
  MapFixture f;
  EXPECT_THROW_MSG(
      f.engine.MakeWeights({{"opponnets_circle", 1, "/Pass/opponnets_circle"}}, "w.json"), Error,
      "^w.json: /Pass/opponnets_circle: no base map 'opponnets_circle' \\(did you mean "
      "'opponents_circle'\\?\\)");
  EXPECT_THROW_MSG(f.engine.MakeWeights({{"distance", 1.5, "/Pass/distance"}}, "w.json"), Error,
                   "^w.json: /Pass/distance: weight 1.5 of 'distance' is out of \\[0, 1\\]");
  EXPECT_THROW_MSG(f.engine.MakeWeights({{"distance", -0.1, "/Pass/distance"}}, "w.json"), Error,
                   "weight -0.1 of 'distance' is out of \\[0, 1\\]");
  const MapWeights w = f.engine.MakeWeights({{"distance", 0.25, "/x"}}, "w.json");
  EXPECT_FLOAT_EQ(w[static_cast<std::size_t>(f.engine.IndexOf("distance"))], 0.25f);
  EXPECT_FLOAT_EQ(w[static_cast<std::size_t>(f.engine.IndexOf("zone"))], 0.0f);
}

TEST(HeatMapEngine, WeightFilesAreStrict) {
  MapFixture f;
  const auto table =
      LoadWeightsFile(std::string(PBS_SOURCE_DIR) + "/config/weights-default.json", f.engine);
  EXPECT_EQ(table.size(), 12u);
  const MapWeights* pass = FindWeights(table, "OurBall/InPath/MyBall/Pass");
  ASSERT_NE(pass, nullptr);
  EXPECT_FLOAT_EQ((*pass)[static_cast<std::size_t>(f.engine.IndexOf("radius_with_ball"))], 0.81f);
  EXPECT_EQ(FindWeights(table, "Nope"), nullptr);
  EXPECT_THROW_MSG(LoadWeightsFile(test::DataPath("weights/typo.json"), f.engine), Error,
                   "typo.json: /OurBall~1InPath~1MyBall~1Pass/opponnets_circle: no base map "
                   "'opponnets_circle' \\(did you mean 'opponents_circle'\\?\\)");
  EXPECT_THROW_MSG(LoadWeightsFile(test::DataPath("weights/out_of_range.json"), f.engine), Error,
                   "out_of_range.json: /OurBall~1InPath~1MyBall~1Pass/forward_field: weight 1.5 of "
                   "'forward_field' is out of \\[0, 1\\]");
  EXPECT_THROW_MSG(LoadWeightsFile(test::DataPath("weights/not_number.json"), f.engine), Error,
                   "not_number.json: /Defending/forward_field: expected a number, got string");
}

}  // namespace
}  // namespace pbs

namespace pbs {
namespace {

// A base map that returns what the test asks for, to check the engine's guard on plugin values.
class BadMap : public sdk::BaseMap {
 public:
  BadMap(sdk::MapKind kind, float value) : kind_(kind), value_(value) {}
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("radius_m", 0.2, 0.1, 5.0, "m", "stamp radius")};
  }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return kind_; }
  double StampRadius(const sdk::Params& p) const override { return p.Get("radius_m"); }
  float StampValue(double dx, double, int, const sdk::Params&) const override {
    return dx > 0.15 ? value_ : 0.5f;
  }
  void Placements(const sdk::MapContext&, const sdk::Params&,
                  std::vector<sdk::Placement>& out) const override {
    out.push_back({{0, 0}});
  }

 private:
  sdk::MapKind kind_;
  float value_;
};

// Refused when the map is added (at load), not in a tick, and again when its parameters change.
void ExpectRefused(sdk::MapKind kind, float value, const std::string& regex) {
  test::MapFixture f;
  auto map = std::make_shared<BadMap>(kind, value);
  EXPECT_THROW_MSG(f.engine.AddMap("bad", map, sdk::Params(map->Parameters(), {0.2})), Error,
                   regex);
  EXPECT_EQ(f.engine.IndexOf("bad"), -1);
  const int index = f.engine.AddMap("bad", map, sdk::Params(map->Parameters(), {0.1}));
  EXPECT_THROW_MSG(f.engine.SetParams(index, sdk::Params(map->Parameters(), {0.2})), Error, regex);
  EXPECT_EQ(f.engine.params(index).Get("radius_m"), 0.1);  // kept what it had
}

TEST(HeatMapEngine, RefusesPluginValuesItCannotUse) {
  // An engine without a fault sink (the strategy's contains these, docs/plugins.md) throws.
  ExpectRefused(
      sdk::MapKind::kInfluence, std::numeric_limits<float>::quiet_NaN(),
      "^base map 'bad': StampValue\\(\\) returned .* at \\(0.2, -0.2\\) of variant 0, not a "
      "finite number \\(radius_m = 0.2\\)$");
  ExpectRefused(sdk::MapKind::kInfluence, std::numeric_limits<float>::infinity(),
                "not a finite number");
  ExpectRefused(sdk::MapKind::kRule, 1.5f,
                "^base map 'bad': StampValue\\(\\) returned 1.5 at \\(0.2, -0.2\\) of variant 0, "
                "outside \\[0, 1\\], the range of a rule");
  ExpectRefused(sdk::MapKind::kRule, -0.5f, "returned -0.5 at .*, outside \\[0, 1\\]");
  // An influence may leave [-1, 1] (the sum is clipped after weighting).
  test::MapFixture f;
  auto map = std::make_shared<BadMap>(sdk::MapKind::kInfluence, 3.0f);
  f.engine.AddMap("big", map, sdk::Params(map->Parameters(), {0.2}));
  f.AddRobot({0.05, 0.05});
  f.Weights({{"big", 0.25}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.25, 0.05}), 0.75f, 1e-6);
}

}  // namespace
}  // namespace pbs

namespace pbs {
namespace {

// A team rule with background 1 that forbids a 1 m disc around each opponent.
class KeepOff : public sdk::BaseMap {
 public:
  std::vector<sdk::ParamDecl> Parameters() const override {
    return {sdk::Number("radius_m", 1.0, 0.1, 5.0, "m", "forbidden disc")};
  }
  sdk::MapScope Scope() const override { return sdk::MapScope::kTeam; }
  sdk::MapKind Kind() const override { return sdk::MapKind::kRule; }
  double StampRadius(const sdk::Params& p) const override { return p.Get("radius_m"); }
  float StampValue(double dx, double dy, int, const sdk::Params& p) const override {
    return std::hypot(dx, dy) <= p.Get("radius_m") + 1e-9 ? 0.0f : 1.0f;
  }
  void Placements(const sdk::MapContext& ctx, const sdk::Params&,
                  std::vector<sdk::Placement>& out) const override {
    for (const auto& o : ctx.world->opponents) out.push_back({o.position});
  }
};

TEST(HeatMapEngine, ForbiddenDiscsOfOneRuleUniteAndPartialWeightsScale) {
  test::MapFixture f;
  auto map = std::make_shared<KeepOff>();
  f.engine.AddMap("keep_off", map, sdk::Params(map->Parameters(), {1.0}));
  f.AddRobot({-5.05, 0.05});
  f.AddOpponent({0.05, 0.05});
  f.AddOpponent({1.55, 0.05});  // the discs overlap: the overlap stays forbidden
  f.Weights({{"centre_field", 1.0}, {"keep_off", 1.0}});
  f.Compute();
  const float centre = 1 - 0.05f / 7;
  EXPECT_NEAR(f.At(0, {0.85, 0.05}), -1.0f, kEps);  // in both discs
  EXPECT_NEAR(f.At(0, {-0.85, 0.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {2.45, 0.05}), -1.0f, kEps);
  EXPECT_NEAR(f.At(0, {2.65, 0.05}), centre, kEps);  // 1.1 m from the second
  EXPECT_NEAR(f.At(0, {-5.05, 0.05}), centre, kEps);
  const TargetResult& t = f.engine.target(0);
  EXPECT_GT(std::abs(t.target.x - 0.8), 1.0);  // the target is not inside the discs
  f.Weights({{"centre_field", 1.0}, {"keep_off", 0.5}});
  f.Compute();
  EXPECT_NEAR(f.At(0, {0.85, 0.05}), 0.5 * centre, kEps);
  EXPECT_NEAR(f.At(0, {2.65, 0.05}), centre, kEps);
}

}  // namespace
}  // namespace pbs

namespace pbs {
namespace {

TEST(HeatMapEngine, SharedLibraryMapsGiveTheSameMapsAsTheStaticOnes) {
  // pbs loads the built-in maps as .so files; the unit tests link them statically.
  PluginHost so_host;
  so_host.ScanDir(PBS_BUILD_PLUGIN_DIR, true);
  StrategyConfig config;
  HeatMapEngine from_so(config.field, 0.1, 1e-3);
  LoadBaseMaps(so_host, config, from_so);
  test::MapFixture f;
  ASSERT_EQ(from_so.map_count(), f.engine.map_count());
  f.AddRobot({-3.05, 1.05});
  f.AddRobot({2.05, -2.05});
  f.world.team[0].holds_ball = true;
  f.AddOpponent({0.05, 0.05});
  f.AddOpponent({4.05, 3.05});
  f.world.ball.position = {-2.8, 1.0};
  std::vector<std::pair<std::string, double>> all;
  for (int i = 0; i < f.engine.map_count(); ++i) all.push_back({f.engine.name(i), 0.3});
  f.Weights(all);
  f.anchors[0].has_pass_partner = true;
  f.anchors[0].pass_partner = {2.05, -2.05};
  f.Compute();
  std::vector<WeightEntry> entries;
  for (const auto& [name, w] : all) entries.push_back({name, w, "/" + name});
  const MapWeights w = from_so.MakeWeights(entries, "test");
  std::vector<RobotMapInput> in{{0, &w, &f.anchors[0]}, {1, &w, &f.anchors[1]}};
  from_so.Compute(f.world, in);
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < f.engine.grid().size(); ++i)
      ASSERT_EQ(from_so.final_map(k)[i], f.engine.final_map(k)[i])
          << "robot " << k << " cell " << i;
    EXPECT_EQ(from_so.target(k).target, f.engine.target(k).target);
  }
}

TEST(HeatMapEngine, RefusesARobotNotInTheTeam) {
  test::MapFixture f;
  f.AddRobot({0.05, 0.05});
  f.Weights({{"distance", 1.0}});
  RobotMapInput bad{3, &f.weights[0], nullptr};
  EXPECT_THROW_MSG(f.engine.Compute(f.world, std::span<const RobotMapInput>(&bad, 1)), Error,
                   "heat maps: robot index 3 is not in the team \\(1 robots\\)");
}

}  // namespace
}  // namespace pbs
