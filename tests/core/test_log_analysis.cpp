// `pbs log analyse`: a scripted log whose every figure is known (a back pass to the keeper,
// intercepted, and the goal that follows; a leaf and two skill flips; a Kick restarted during a
// hold), bad records counted, and the command on a real match log.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/log_analysis.h"
#include "pbs/core/recorder.h"
#include "test_util.h"

namespace pbs {
namespace {

struct R {
  int id;
  double x, y;
  int skill;
  std::array<double, 7> args{};
};

std::string Decision(double t, const char* phase, int theirs, sdk::Vec2 ball, sdk::Vec2 v,
                     const Json& owner, const std::string& leaf, const std::vector<R>& robots) {
  Json team = Json::array(), rs = Json::array();
  for (const R& r : robots) {
    team.push_back({{"id", r.id}, {"x", r.x}, {"y", r.y}, {"theta", 0}, {"goalkeeper", r.id == 1}});
    rs.push_back({{"id", r.id}, {"skill_id", r.skill}, {"args", r.args}});
  }
  Json b = {{"x", ball.x}, {"y", ball.y}, {"vx", v.x}, {"vy", v.y}, {"known", true}};
  b["owner"] = owner;
  const Json d = {
      {"time", t},
      {"phase", phase},
      {"game_tree", {{"leaf", leaf}}},
      {"robots", rs},
      {"world",
       {{"team", team},
        {"ball", b},
        {"refbox", {{"command", "START"}, {"score_ours", 0}, {"score_theirs", theirs}}}}}};
  return d.dump();
}

constexpr int kMove = 1, kAttack = 2, kKick = 3, kDefend = 6;

// 0 - 0.96 s: robot 3 holds the ball and aims a pass at the keeper (a one-tick leaf flip at
// tick 10, robot 2 Attacks for one tick at 12, robot 3 Moves for one tick at 5: Kick starts
// twice in the hold). 1.0 - 1.16 s: the pass travels, robot 2 Attacks it. 1.2 - 1.96 s: an
// opponent has it at (-8, 0.5). 2.0 - 2.2 s: its shot travels, nobody of ours contests it.
// 2.24 s: stopped, the opponents' score is 1.
std::string ScriptedLog() {
  const std::string path = test::FreshPath("pbs_log_analysis", "scripted.pbslog");
  Recorder rec({.path = path}, {});
  const std::array<double, 7> pass_to_keeper{-10.4, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k <= 56; ++k) {
    const double t = k * 0.04;
    std::vector<R> robots = {{1, -10.4, 0, kDefend}, {2, -3, 2, kMove}, {3, -5, 0, kKick}};
    std::string text;
    if (k < 25) {
      robots[2].args = pass_to_keeper;
      if (k == 5) robots[2].skill = kMove;
      if (k == 12) robots[1].skill = kAttack;
      text = Decision(t, "playing", 0, {-4.7, 0}, {}, 3,
                      k == 10 ? "Ball/!Shoot/!Pass" : "Ball/!Shoot/Pass", robots);
    } else if (k < 30) {
      robots[1].skill = kAttack;
      robots[2].skill = kMove;
      text = Decision(t, "playing", 0, {-5.0 - 5 * (t - 1.0), 0}, {-5, 0}, nullptr,
                      "!Ball/KnownBall/Transition/Pass", robots);
    } else if (k < 50) {
      robots[2].skill = kMove;
      text =
          Decision(t, "playing", 0, {-8, 0.5}, {}, "opponent", "!Ball/KnownBall/Opponent", robots);
    } else if (k < 56) {
      robots[2].skill = kMove;
      text = Decision(t, "playing", 0, {-8 - 6 * (t - 2.0), 0.5}, {-6, 0}, nullptr,
                      "!Ball/KnownBall/Opponent", robots);
    } else {
      text =
          Decision(t, "stopped", 1, {-11.3, 0.4}, {}, nullptr, "!Ball/KnownBall/Opponent", robots);
    }
    rec.Decision(text, t);
  }
  rec.Decision("{\"tick\": 57}", 2.28);  // not a decision record: counted, skipped
  return path;
}

TEST(LogAnalysis, ABackPassToTheKeeperInterceptedAndTheGoalItCost) {
  LogReader reader(ScriptedLog());
  LogAnalysis a;
  AnalyseLog(reader, {}, a);
  EXPECT_EQ(a.logs, 1);
  EXPECT_EQ(a.ticks, 57u);
  ASSERT_EQ(a.problems.size(), 1u);
  EXPECT_NE(a.problems[0].find("1 decision records are not decision JSON"), std::string::npos);
  EXPECT_EQ(a.goals_for, 0);
  EXPECT_EQ(a.goals_against, 1);
  ASSERT_EQ(a.goals.size(), 1u);
  const GoalRecord& g = a.goals[0];
  EXPECT_FALSE(g.scored);
  EXPECT_EQ(g.how, "back pass to keeper");
  EXPECT_NEAR(g.origin.x, -8, 1e-9);
  EXPECT_NEAR(g.distance_m, std::hypot(3.0, 0.5), 1e-9);
  EXPECT_NEAR(g.since_s, 2.24 - 0.96, 1e-9);
  EXPECT_FALSE(g.last_touch_ours);

  ASSERT_EQ(a.passes_by_receiver.count(1), 1u);
  EXPECT_EQ(a.passes_by_receiver.at(1).tried, 1);
  EXPECT_EQ(a.passes_by_receiver.at(1).intercepted, 1);
  EXPECT_EQ(a.passes_to_keeper, 1);
  EXPECT_EQ(a.shots, 0);
  EXPECT_EQ(a.ours.count, 1);
  EXPECT_EQ(a.ours.ended.at("back pass to keeper"), 1);
  EXPECT_EQ(a.theirs.count, 1);
  EXPECT_EQ(a.theirs.ended.at("goal"), 1);
  EXPECT_NEAR(a.ours.held_s, 1.0, 1e-9);
  EXPECT_NEAR(a.theirs.held_s, 0.8, 1e-9);

  EXPECT_NEAR(a.in_play_s, 2.24, 1e-9);
  EXPECT_NEAR(a.loose_s, 0.2 + 0.24, 1e-9);
  EXPECT_NEAR(a.loose_uncontested_s, 0.24, 1e-9);
  EXPECT_EQ(a.leaf_changes, 4);
  EXPECT_EQ(a.leaf_flips, 1);
  EXPECT_EQ(a.leaf_flip_pairs.at("Ball/!Shoot/!Pass <-> Ball/!Shoot/Pass"), 1);
  EXPECT_EQ(a.skill_flips, 2);
  EXPECT_EQ(a.holds, 1);
  EXPECT_EQ(a.holds_kick_restarted, 1);

  const Json j = LogAnalysisToJson(a);
  EXPECT_EQ(j["conceded"]["how"]["back pass to keeper"], 1);
  EXPECT_EQ(j["passes_by_receiver"]["1"]["intercepted"], 1);
  EXPECT_EQ(j["oscillation"]["leaf_one_tick_flips"], 1);
  const std::string table = FormatLogAnalysis(a);
  EXPECT_NE(table.find("goals: 0 scored, 1 conceded"), std::string::npos) << table;
  EXPECT_NE(table.find("to our goalkeeper: 1 (100.0 %)"), std::string::npos) << table;
}

TEST(LogAnalysis, TwoLogsAddUpAndTheGoalMapIsAPng) {
  const std::string log = ScriptedLog();
  LogAnalysis a;
  for (int i = 0; i < 2; ++i) {
    LogReader reader(log);
    AnalyseLog(reader, {}, a);
  }
  EXPECT_EQ(a.logs, 2);
  EXPECT_EQ(a.goals_against, 2);
  EXPECT_EQ(a.passes_to_keeper, 2);
  const std::string png = test::FreshPath("pbs_log_analysis", "goals.png");
  WriteGoalMapPng(a, png);
  std::ifstream in(png, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, "\x89PNG\r\n\x1a\n");
  EXPECT_THROW_MSG(WriteGoalMapPng(a, "/nonexistent-dir/goals.png"), Error,
                   "/nonexistent-dir/goals.png: cannot write the goal map");
}

TEST(LogAnalysisCli, AnalysesALogAsJsonAndRefusesBadFlags) {
  const std::string log = ScriptedLog();
  const test::CliRun r = test::RunPbs("log analyse " + log + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["goals_against"], 1);
  EXPECT_EQ(j["goals"][0]["how"], "back pass to keeper");
  const test::CliRun bad = test::RunPbs("log analyse " + log + " --kick-speed 0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--kick-speed expects a speed > 0 m/s"), std::string::npos) << bad.err;
  const test::CliRun none = test::RunPbs("log analyse /nonexistent.pbslog");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("/nonexistent.pbslog"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace pbs
