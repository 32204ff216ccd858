// `pbs tune`: the spec (expansion, bounds, every refusal with its message), candidates written
// in the GUI's format and read back by the strategy, matches that do not depend on the thread
// that played them, and the search: outputs, checkpoint and resume, budget, Ctrl-C.
#include <atomic>
#include <filesystem>
#include <sstream>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/strategy.h"
#include "pbs/core/trees.h"
#include "pbs/tune/evaluate.h"
#include "pbs/tune/spec.h"
#include "pbs/tune/tuner.h"
#include "test_util.h"

namespace pbs::tune {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PBS_SOURCE_DIR;

StrategyConfig Shipped() {
  return LoadStrategyConfig(kSource + "/config/strategy.json");
}

class TuneTest : public ::testing::Test {
 protected:
  void SetUp() override { host_.AddStaticPlugins(); }
  TuningSpec Parse(const std::string& text) {
    return ParseTuningSpec(ParseJson(text, "spec.json"), "spec.json", start_, host_);
  }
  PlayerSetup Setup(const TuningSpec& spec, const std::string& dir) {
    PlayerSetup s;
    s.spec = &spec;
    s.start = start_;
    s.work_dir = dir;
    s.prepare_host = [](PluginHost& h, const StrategyConfig&) { h.AddStaticPlugins(); };
    return s;
  }
  PluginHost host_;
  StrategyConfig start_ = Shipped();
};

TEST_F(TuneTest, DefaultSpecCoversEveryNonZeroWeightAndTheShotAndPassHysteresis) {
  const TuningSpec spec = LoadTuningSpec(kSource + "/config/tuning/default.json", start_, host_);
  Strategy strategy(start_, host_);
  std::size_t nonzero = 0;
  for (const TreeLeaf& leaf : strategy.player_tree().tree()->leaves())
    for (const auto& [map, w] : leaf.weights) {
      if (w == 0 || map == "outside_field") continue;
      ++nonzero;
      const std::string name = leaf.name + ":" + map;
      const auto it = std::find_if(spec.params.begin(), spec.params.end(),
                                   [&](const TunedParam& p) { return p.Name() == name; });
      ASSERT_NE(it, spec.params.end()) << name;
      EXPECT_EQ(it->start, w);
      EXPECT_EQ(it->min, 0);
      EXPECT_EQ(it->max, 1);
    }
  ASSERT_EQ(spec.params.size(), nonzero + 4);
  const TunedParam& margin = spec.params[nonzero + 1];
  EXPECT_EQ(margin.Name(), "goal.margin");
  EXPECT_EQ(margin.start, 0.04);
  EXPECT_EQ(margin.max, 0.5);  // the declared range
  EXPECT_EQ(spec.params[nonzero + 2].Name(), "pass.threshold");
}

TEST_F(TuneTest, SpecEntriesTakeBoundsInsideTheDeclaredRange) {
  const TuningSpec spec = Parse(R"({"parameters": [
      {"state": "OurBall/InPath/MyBall/Goal", "map": "zone", "max": 0.5},
      {"plugin": "pass", "param": "margin", "min": 0.01, "max": 0.2}]})");
  ASSERT_EQ(spec.params.size(), 2u);
  EXPECT_EQ(spec.params[0].start, 0);  // a weight the state does not name yet
  EXPECT_EQ(spec.params[0].max, 0.5);
  EXPECT_EQ(spec.params[1].min, 0.01);
  const std::vector<double> unit = spec.ToUnit({0.25, 0.105});
  EXPECT_DOUBLE_EQ(unit[0], 0.5);
  EXPECT_DOUBLE_EQ(unit[1], 0.5);
  EXPECT_DOUBLE_EQ(spec.FromUnit({1, 0})[0], 0.5);
}

TEST_F(TuneTest, BadSpecsAreRefusedWithWhereAndWhy) {
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"state": "OurBall/Transiton", "map": "zone"}]})"),
                   Error,
                   "spec.json: /parameters/0/state: no player state 'OurBall/Transiton'.*"
                   "did you mean 'OurBall/Transition'");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"state": "OurBall/Transition", "map": "zon"}]})"),
                   Error, "/parameters/0/map: no base map 'zon'.*did you mean 'zone'");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "pass", "param": "treshold"}]})"), Error,
                   "/parameters/0/param: plugin 'pass' has no parameter 'treshold'.*threshold");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "paas", "param": "margin"}]})"), Error,
                   "/parameters/0/plugin: no plugin 'paas'");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "our_ball", "param": "closest"}]})"), Error,
                   "'our_ball.closest' is a boolean: only numbers can be tuned");
  EXPECT_THROW_MSG(
      Parse(R"({"parameters": [{"plugin": "pass", "param": "margin", "max": 0.9}]})"), Error,
      "/parameters/0/max: bounds \\[0, 0.9\\] of 'pass.margin' leave its declared range "
      "\\[0, 0.5\\]");
  EXPECT_THROW_MSG(
      Parse(R"({"parameters": [{"plugin": "pass", "param": "margin", "min": 0.3, "max": 0.2}]})"),
      Error, "expected min < max for 'pass.margin'");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "pass", "param": "margin", "min": 0.1}]})"),
                   Error,
                   "/parameters/0: the starting value 0.04 of 'pass.margin' is outside its bounds "
                   "\\[0.1, 0.5\\]");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "pass", "param": "margin"},
                                             {"plugin": "pass", "param": "margin"}]})"),
                   Error, "/parameters/1: 'pass.margin' is tuned twice");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"weights": "all"}]})"), Error,
                   "/parameters/0/weights: expected \"non-zero\"");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"plugin": "pass", "param": "margin", "mx": 1}]})"),
                   Error, "/parameters/0/mx: unknown key 'mx'");
  EXPECT_THROW_MSG(Parse(R"({"parameters": [{"map": "zone"}]})"), Error,
                   "/parameters/0: expected \"weights\": \"non-zero\", a \"state\"");
  EXPECT_THROW_MSG(Parse(R"({"parameters": []})"), Error, "nothing to tune");
}

TEST_F(TuneTest, CandidatesAreWrittenInTheGuiFormatAndReadBackByTheStrategy) {
  const TuningSpec spec = Parse(R"({"parameters": [
      {"state": "OurBall/InPath/MyBall/Goal", "map": "forward_field"},
      {"state": "OurBall/InPath/MyBall/Goal", "map": "zone"},
      {"plugin": "goal", "param": "threshold"}]})");
  CandidateWriter writer(spec, start_);
  const fs::path dir = test::FreshDir("tune", "candidate");
  const StrategyConfig c = writer.Write({0.123456, 2.0, 0.3}, dir.string());
  EXPECT_EQ(writer.Written({0.123456, 2.0, 0.3}), (std::vector<double>{0.1235, 1, 0.3}));
  EXPECT_EQ(c.player_tree, (dir / "player.json").string());
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(c, host);
  const std::vector<TreeLeaf>& leaves = strategy.player_tree().tree()->leaves();
  const auto goal = std::find_if(leaves.begin(), leaves.end(), [](const TreeLeaf& l) {
    return l.name == "OurBall/InPath/MyBall/Goal";
  });
  ASSERT_NE(goal, leaves.end());
  std::map<std::string, double> w(goal->weights.begin(), goal->weights.end());
  EXPECT_EQ(w.at("forward_field"), 0.1235);
  EXPECT_EQ(w.at("zone"), 1);           // clamped to the bounds
  EXPECT_EQ(w.at("ideal_goal"), 0.65);  // not tuned: as it was
  EXPECT_EQ(host.ResolveParams("goal", c.OverridesFor("goal")).Get("threshold"), 0.3);
  EXPECT_EQ(c.game_tree, fs::canonical(start_.game_tree).string());
  // The descriptions stay, and the whole number is written as the shipped files write it.
  const std::string text = ReadTextFile((dir / "player.json").string());
  EXPECT_THAT(text, ::testing::HasSubstr("Shoot at the goal"));
  EXPECT_THAT(text, ::testing::HasSubstr("\"zone\": 1,"));
}

TEST_F(TuneTest, ObjectiveIsGoalDifferenceWithPointsAsTieBreak) {
  const Score s = Objective({{3, 1, 0, 0}, {0, 0, 0, 0}, {1, 2, 0, 0}});
  EXPECT_DOUBLE_EQ(s.goal_difference, 1.0 / 3);
  EXPECT_DOUBLE_EQ(s.points, 4.0 / 3);
  EXPECT_DOUBLE_EQ(s.fitness, -(1.0 / 3 + 4.0 / 3000));
  // Same goal difference: more points is better.
  EXPECT_LT(Objective({{1, 0, 0, 0}, {0, 0, 0, 0}}).fitness,
            Objective({{2, 0, 0, 0}, {0, 1, 0, 0}}).fitness);
}

TEST_F(TuneTest, SearchSeedsAreCommonWithinAGenerationAndBelowTheHeldOutOnes) {
  EXPECT_EQ(SearchSeed(1, 3, 2, 0, 900000), SearchSeed(1, 3, 2, 0, 900000));
  EXPECT_NE(SearchSeed(1, 3, 2, 0, 900000), SearchSeed(1, 4, 2, 0, 900000));
  EXPECT_NE(SearchSeed(1, 3, 2, 0, 900000), SearchSeed(1, 3, 1, 0, 900000));
  for (int g = 0; g < 200; ++g) EXPECT_LT(SearchSeed(7, g, g % 5, g % 3, 1000), 1000u);
}

std::vector<MatchJob> SomeJobs(const TuningSpec& spec) {
  std::vector<MatchJob> jobs;
  std::vector<double> other = spec.StartValues();
  for (double& v : other) v = std::min(v + 0.2, 1.0);
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    MatchJob j;
    j.ours_id = "start";
    j.ours = spec.StartValues();
    j.opponent = seed % 2 ? sim::OpponentKind::kBallChaser : sim::OpponentKind::kPbs;
    j.theirs_id = "other";
    j.theirs = other;
    j.seed = seed;
    j.duration_s = 120;
    jobs.push_back(j);
  }
  return jobs;
}

TEST_F(TuneTest, ResultsDoNotDependOnHowManyThreadsPlayThem) {
  const TuningSpec spec = LoadTuningSpec(kSource + "/config/tuning/default.json", start_, host_);
  const std::vector<MatchJob> jobs = SomeJobs(spec);
  std::atomic<bool> stop{false};
  LocalRunner one(Setup(spec, test::FreshDir("tune", "one").string()), 1);
  LocalRunner three(Setup(spec, test::FreshDir("tune", "three").string()), 3);
  std::size_t last = 0;
  const std::vector<MatchResult> a = one.Run(
      jobs, [&](std::size_t d) { last = d; }, stop);
  const std::vector<MatchResult> b = three.Run(jobs, {}, stop);
  ASSERT_EQ(a.size(), jobs.size());
  ASSERT_EQ(b.size(), jobs.size());
  EXPECT_EQ(last, jobs.size());
  int goals = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(a[i].goals_for, b[i].goals_for) << i;
    EXPECT_EQ(a[i].goals_against, b[i].goals_against) << i;
    EXPECT_GT(a[i].cpu_s, 0);
    goals += a[i].goals_for + a[i].goals_against;
  }
  EXPECT_GT(goals,
            0);  // 2 x 120 s against the ball-chaser: somebody scores (about 1.4 goals a minute)
  stop = true;
  EXPECT_TRUE(three.Run(jobs, {}, stop).empty());
}

TuneOptions Small(const fs::path& out) {
  TuneOptions o;
  o.out_dir = out.string();
  o.duration_s = 20;
  o.population = 5;
  o.yardsticks = {sim::OpponentKind::kBallChaser};
  o.validation_matches = 0;
  return o;
}

TEST_F(TuneTest, SearchWritesTunedConfigReportAndCheckpointAndResumesWhereItStopped) {
  const TuningSpec spec =
      Parse(R"({"parameters": [{"weights": "non-zero", "except_maps": ["outside_field"]},
      {"plugin": "goal", "param": "threshold"}]})");
  std::atomic<bool> stop{false};
  LocalRunner runner(Setup(spec, test::FreshDir("tune", "candidates").string()), 2);
  std::ostringstream log;

  // Two generations in one go ...
  const fs::path whole = test::FreshDir("tune", "whole");
  TuneOptions o = Small(whole);
  o.max_generations = 2;
  const TuneResult a = RunTuner(spec, start_, o, runner, stop, log);
  ASSERT_EQ(a.generations.size(), 2u);
  // (5 candidates + the incumbent [+ a challenger]) x (ball-chaser, incumbent)
  const long gen2 = (a.generations[0].challenger.empty() ? 6 : 7) * 2;
  EXPECT_EQ(a.matches, 12 + gen2);
  EXPECT_THAT(log.str(), ::testing::ContainsRegex("\\] gen 2: " + std::to_string(gen2) + "/" +
                                                  std::to_string(gen2) + " matches \\(" +
                                                  std::to_string(12 + gen2) +
                                                  " in all\\), [0-9.]+ matches/s, ETA 0 s"));
  EXPECT_THAT(log.str(), ::testing::HasSubstr("search ended (generations): 2 generations, " +
                                              std::to_string(12 + gen2) + " matches"));
  for (const char* f :
       {"checkpoint.json", "report.json", "report.png", "tuned/strategy.json", "tuned/player.json"})
    EXPECT_TRUE(fs::exists(whole / f)) << f;
  const Json report = LoadJsonFile((whole / "report.json").string());
  EXPECT_EQ(report["generations"].size(), 2u);
  EXPECT_EQ(report["parameters"].size(), spec.params.size());
  EXPECT_EQ(report["generations"][1]["incumbent"].get<std::vector<double>>(), a.best);
  // A candidate that beat the incumbent is only the challenger; it takes over by beating the
  // incumbent again on the next generation's seeds.
  EXPECT_FALSE(a.generations[0].incumbent_replaced);
  EXPECT_FALSE(a.generations[0].challenger_fitness);
  const double best0 =
      *std::min_element(a.generations[0].fitness.begin(), a.generations[0].fitness.end());
  EXPECT_EQ(a.generations[0].challenger.empty(), !(best0 < a.generations[0].incumbent_fitness));
  EXPECT_EQ(a.generations[1].challenger_fitness.has_value(), !a.generations[0].challenger.empty());
  for (const GenerationRecord& g : a.generations) {
    EXPECT_EQ(g.incumbent_replaced,
              g.challenger_fitness && *g.challenger_fitness < g.incumbent_fitness);
    EXPECT_EQ(g.best_fitness, g.incumbent_replaced ? *g.challenger_fitness : g.incumbent_fitness);
  }
  // The tuned config is the best's, and loads.
  const StrategyConfig tuned = LoadStrategyConfig((whole / "tuned/strategy.json").string());
  EXPECT_EQ(host_.ResolveParams("goal", tuned.OverridesFor("goal")).Get("threshold"),
            a.best.back());

  // ... and one, then a resumed second: the same search.
  const fs::path split = test::FreshDir("tune", "split");
  TuneOptions first = Small(split);
  first.max_generations = 1;
  RunTuner(spec, start_, first, runner, stop, log);
  TuneOptions second = Small(split);
  second.max_generations = 2;
  second.resume = true;
  std::ostringstream log2;
  const TuneResult b = RunTuner(spec, start_, second, runner, stop, log2);
  EXPECT_THAT(log2.str(), ::testing::HasSubstr("after generation 1 (12 matches)"));
  EXPECT_EQ(b.generations[1].challenger_fitness, a.generations[1].challenger_fitness);
  ASSERT_EQ(b.generations.size(), 2u);
  EXPECT_EQ(b.matches, a.matches);
  for (int g = 0; g < 2; ++g) {
    EXPECT_EQ(b.generations[g].fitness, a.generations[g].fitness) << g;
    EXPECT_EQ(b.generations[g].incumbent, a.generations[g].incumbent) << g;
  }
  EXPECT_EQ(b.best, a.best);

  // A checkpoint of another spec is refused.
  const TuningSpec other = Parse(R"({"parameters": [{"plugin": "goal", "param": "threshold"}]})");
  EXPECT_THROW_MSG(RunTuner(other, start_, second, runner, stop, log2), Error,
                   "checkpoint.json: /parameters: the checkpoint tunes other parameters");
}

TEST_F(TuneTest, BudgetAndCtrlCStopTheSearchAndStillWriteTheOutputs) {
  const TuningSpec spec = Parse(R"({"parameters": [{"plugin": "goal", "param": "threshold"},
      {"plugin": "pass", "param": "threshold"}]})");
  std::atomic<bool> stop{false};
  LocalRunner runner(Setup(spec, test::FreshDir("tune", "candidates").string()), 2);
  std::ostringstream log;
  const fs::path out = test::FreshDir("tune", "budget");
  TuneOptions o = Small(out);
  o.budget_matches = 11;  // a generation is 12
  const TuneResult r = RunTuner(spec, start_, o, runner, stop, log);
  EXPECT_TRUE(r.generations.empty());
  EXPECT_THAT(log.str(), ::testing::HasSubstr("search ended (budget): 0 generations"));
  EXPECT_EQ(r.best, spec.StartValues());
  EXPECT_EQ(LoadJsonFile((out / "report.json").string())["stopped_by"], "budget");

  stop = true;
  const fs::path out2 = test::FreshDir("tune", "interrupted");
  const TuneResult i = RunTuner(spec, start_, Small(out2), runner, stop, log);
  EXPECT_TRUE(i.interrupted);
  EXPECT_TRUE(fs::exists(out2 / "tuned/strategy.json"));
  EXPECT_EQ(LoadJsonFile((out2 / "report.json").string())["stopped_by"], "interrupted");
}

}  // namespace
}  // namespace pbs::tune

namespace pbs::tune {
namespace {

TEST(TuneCli, BadFlagsAreOneLineAndExitTwo) {
  const test::CliRun time = test::RunPbs("tune --time 1x --out /nonexistent/x");
  EXPECT_EQ(time.status, 2);
  EXPECT_THAT(time.err, ::testing::HasSubstr(
                            "--time: expected a duration such as 3600, 90s, 30m, 1h or 1h30m, "
                            "not '1x'"));
  const test::CliRun panel = test::RunPbs("tune --panel ball-chaser,zonee");
  EXPECT_EQ(panel.status, 2);
  EXPECT_THAT(panel.err, ::testing::HasSubstr("--panel: unknown opponent 'zonee'"));
  EXPECT_THAT(panel.err, ::testing::HasSubstr("did you mean 'zone'"));
  const test::CliRun spec = test::RunPbs("tune --spec " + test::DataPath("no-such-spec.json"));
  EXPECT_EQ(spec.status, 2);
  EXPECT_THAT(spec.err, ::testing::HasSubstr("no-such-spec.json"));
  const test::CliRun resume =
      test::RunPbs("tune --resume --out " + test::FreshDir("tune", "empty").string());
  EXPECT_EQ(resume.status, 2);
  EXPECT_THAT(resume.err, ::testing::HasSubstr("checkpoint.json: no checkpoint to resume from"));
}

}  // namespace
}  // namespace pbs::tune
