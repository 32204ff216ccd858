// `pbs eval` end to end: the built binary, its JSON output keys, JSON Lines, --repeat,
// --explain, the no-holder case and bad input (one line on stderr, exit 2).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/situation_stream.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;
using test::DataPath;

using test::CliRun;
TEST(EvalCli, PrintsTheDecisionWithTheKeysOfTheSpec) {
  const CliRun r = test::RunPbs("eval " + DataPath("situations/one.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.out_lines().size(), 1u);
  const Json d = Json::parse(r.out);
  for (const char* key : {"holder", "play", "edges", "parameters", "timing_us"})
    EXPECT_TRUE(d.contains(key)) << key;
  EXPECT_EQ(d["holder"], 2);
  const Json& play = d["play"];
  for (const char* key : {"path", "probability", "alternative", "alternative_probability"})
    EXPECT_TRUE(play.contains(key)) << key;
  EXPECT_EQ(play["path"].front(), 2);
  EXPECT_EQ(play["path"].back(), "goal");
  EXPECT_EQ(play["alternative"].front(), 2);
  EXPECT_GT(play["probability"].get<double>(), 0.0);
  EXPECT_GE(play["probability"].get<double>(), play["alternative_probability"].get<double>());
  // 5 robots: 10 pairs once, then 5 shots.
  ASSERT_EQ(d["edges"].size(), 15u);
  EXPECT_EQ(d["edges"][0]["from"], 1);
  EXPECT_EQ(d["edges"][0]["to"], 2);
  EXPECT_EQ(d["edges"][14]["to"], "goal");
  for (const auto& e : d["edges"]) {
    for (const char* key : {"from", "to", "probability", "weight"})
      EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_FALSE(e.contains("influences"));
  }
  EXPECT_EQ(d["parameters"]["pass_probability"]["best_distance_m"], 5.0);
  EXPECT_EQ(d["parameters"]["pass_probability"]["deviation_m"], 8.0);
  // The shipped config shoots with the open-angle formula (a keeper on the goal's centre line
  // would block every shot of the plain one).
  EXPECT_EQ(d["parameters"]["goal_open_angle"]["robot_size_m"], 0.5);
  EXPECT_FALSE(d["parameters"].contains("goal_probability"));
  EXPECT_TRUE(d["timing_us"].contains("play"));
  EXPECT_TRUE(d["timing_us"].contains("total"));
  EXPECT_FALSE(d["timing_us"].contains("mean_us"));
}

TEST(EvalCli, JsonLinesInGiveOneDecisionPerLineAndNoHolderGivesNoPlay) {
  const CliRun r = test::RunPbs("eval " + DataPath("situations/several.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = r.out_lines();
  ASSERT_EQ(lines.size(), 3u);  // the blank line is skipped
  const Json first = Json::parse(lines[0]);
  EXPECT_EQ(first["play"]["path"].front(), 2);
  EXPECT_EQ(first["edges"].size(), 6u);  // 3 pairs + 3 shots
  const Json second = Json::parse(lines[1]);
  EXPECT_TRUE(second["play"].is_null());
  EXPECT_TRUE(second["holder"].is_null());
  EXPECT_EQ(second["edges"].size(), 3u);
  const Json third = Json::parse(lines[2]);
  EXPECT_TRUE(third["play"].is_null());  // the opponent holds the ball
  EXPECT_EQ(third["edges"][0]["from"], 4);
  EXPECT_EQ(third["edges"][0]["to"], 7);
}

TEST(EvalCli, PrettyIndentsTheSameDecision) {
  const CliRun r = test::RunPbs("eval --pretty " + DataPath("situations/one.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(r.out_lines().size(), 10u);
  EXPECT_EQ(Json::parse(r.out)["play"]["path"].front(), 2);
}

TEST(EvalCli, ReadsStandardInput) {
  const CliRun r = test::RunPbs("eval - < " + DataPath("situations/several.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out_lines().size(), 3u);
}

TEST(EvalCli, RepeatAddsTheMeanTickTime) {
  const CliRun r = test::RunPbs("eval --repeat 50 " + DataPath("situations/several.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.out_lines().size(), 3u);
  for (const auto& line : r.out_lines()) {
    const Json t = Json::parse(line)["timing_us"];
    ASSERT_TRUE(t.contains("mean_us"));
    EXPECT_GT(t["mean_us"].get<double>(), 0.0);
    EXPECT_EQ(t["repeat"], 50);
  }
  const CliRun bad = test::RunPbs("eval --repeat 0 " + DataPath("situations/one.json"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, ::testing::HasSubstr("--repeat expects a count of at least 1"));
}

TEST(EvalCli, ExplainAddsTheInfluencesOfEachEdge) {
  const CliRun r = test::RunPbs("eval --explain " + DataPath("situations/several.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Json d = Json::parse(r.out_lines()[0]);
  // Robots 2 (0, 0) and 3 (5, 1), the opponent at (2.5, 0.7): delta ~0.2 m from the line, blocked.
  const Json& pass = d["edges"][2];
  ASSERT_EQ(pass["from"], 2);
  ASSERT_EQ(pass["to"], 3);
  ASSERT_EQ(pass["influences"].size(), 1u);
  EXPECT_EQ(pass["influences"][0]["opponent"], 0);
  EXPECT_EQ(pass["influences"][0]["factor"], 0.0);
  EXPECT_LT(pass["influences"][0]["distance_m"].get<double>(), 0.5);
  EXPECT_EQ(pass["probability"], 0.0);
  EXPECT_EQ(pass["weight"], 100.0);
  for (const auto& e : d["edges"]) EXPECT_TRUE(e.contains("influences"));
}

TEST(EvalCli, ConfigSelectsTheFormulae) {
  const fs::path cfg = fs::path(::testing::TempDir()) / "pbs_eval_open_angle.json";
  std::ofstream(cfg) << R"({"formulas": {"goal": "goal_open_angle"}})";
  const CliRun r =
      test::RunPbs("eval --config " + cfg.string() + " " + DataPath("situations/one.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Json d = Json::parse(r.out);
  EXPECT_TRUE(d["parameters"].contains("goal_open_angle"));
  EXPECT_FALSE(d["parameters"].contains("goal_probability"));
}

TEST(EvalCli, BadSituationIsOneLineOnStderrAndExitTwo) {
  const CliRun line = test::RunPbs("eval " + DataPath("situations/bad_line.jsonl"));
  EXPECT_EQ(line.status, 2);
  ASSERT_EQ(line.err_lines().size(), 1u) << line.err;
  EXPECT_THAT(line.err,
              ::testing::ContainsRegex("bad_line\\.jsonl:2: /team/0/x: expected a number"));
  EXPECT_EQ(line.out_lines().size(), 1u);  // the good first line was decided

  const CliRun syntax = test::RunPbs("eval " + DataPath("situations/bad_syntax.jsonl"));
  EXPECT_EQ(syntax.status, 2);
  ASSERT_EQ(syntax.err_lines().size(), 1u) << syntax.err;
  EXPECT_THAT(syntax.err, ::testing::ContainsRegex("bad_syntax\\.jsonl:2:[0-9]+: not valid JSON"));

  const CliRun pretty = test::RunPbs("eval " + DataPath("situations/bad_pretty.json"));
  EXPECT_EQ(pretty.status, 2);
  ASSERT_EQ(pretty.err_lines().size(), 1u) << pretty.err;
  EXPECT_THAT(pretty.err,
              ::testing::ContainsRegex("bad_pretty\\.json: /ball/owner: robot 3 is not in /team"));

  const CliRun missing = test::RunPbs("eval " + DataPath("situations/nope.json"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err_lines().size(), 1u);
  EXPECT_THAT(missing.err, ::testing::HasSubstr("nope.json: cannot open"));
}

TEST(SituationStream, OneDocumentOrJsonLinesWithLabels) {
  std::vector<std::string> labels;
  auto collect = [&](const Json&, const std::string& label) { labels.push_back(label); };
  ForEachSituation("{\n  \"a\": 1\n}\n", "f.json", collect);
  EXPECT_EQ(labels, (std::vector<std::string>{"f.json"}));
  labels.clear();
  ForEachSituation("{\"a\": 1}\n\n  \n{\"a\": 2}\n{\"a\": 3}", "f.jsonl", collect);
  EXPECT_EQ(labels, (std::vector<std::string>{"f.jsonl:1", "f.jsonl:4", "f.jsonl:5"}));
  EXPECT_THROW_MSG(ForEachSituation("{\"a\": 1}\n{\"a\" 2}\n", "g.jsonl", collect), Error,
                   "^g\\.jsonl:2:6: not valid JSON");
  EXPECT_THROW_MSG(ForEachSituation("{\n  \"a\": 1,\n  \"b\": ]\n}\n", "h.json", collect), Error,
                   "^h\\.json:3:8: not valid JSON");
  EXPECT_THROW_MSG(ForEachSituation(" \n\n", "e.jsonl", collect), Error, "e\\.jsonl: no situation");
}

}  // namespace
}  // namespace pbs
