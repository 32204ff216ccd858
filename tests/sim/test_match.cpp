// Whole simulated matches: goals against the ball chaser, statistics that add up, determinism
// (the same seed gives the same log records, statistics and final state), both codecs on the
// link, and `pbs match` on the command line.
#include "pbs/sim/match.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "match_test_util.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/strategy.h"
#include "test_util.h"

namespace pbs::sim {
namespace {

namespace fs = std::filesystem;

class MatchTest : public ::testing::Test {
 protected:
  void SetUp() override { host_.AddStaticPlugins(); }
  PluginHost host_;
};

TEST_F(MatchTest, ShortMatchAgainstTheBallChaserHasGoalsAndStatisticsThatAddUp) {
  Match match(test::ShippedMatch(3, 120, OpponentKind::kBallChaser), host_, host_);
  match.Run();
  ASSERT_TRUE(match.finished());
  EXPECT_FALSE(match.Tick());
  const MatchStats& s = match.stats();
  EXPECT_GT(s.teams[0].goals + s.teams[1].goals, 0);
  EXPECT_EQ(s.teams[0].goals, match.referee().score()[0]);
  EXPECT_EQ(s.teams[1].goals, match.referee().score()[1]);
  EXPECT_NEAR(s.sim_s, 120, 0.05);
  EXPECT_LE(s.in_play_s, s.sim_s);
  EXPECT_LE(s.teams[0].possession_s + s.teams[1].possession_s, s.in_play_s + 1e-9);
  EXPECT_NEAR(s.possession_pct(0) + s.possession_pct(1), 100, 1e-9);
  double phases = 0, leaves = 0;
  for (const auto& [k, v] : s.phase_s) phases += v;
  for (const auto& [k, v] : s.leaf_s) leaves += v;
  EXPECT_NEAR(phases, s.sim_s, 0.05);  // one tick per 1/25 s
  EXPECT_NEAR(leaves, phases, 1e-6);
  EXPECT_GT(s.phase_s.at("playing"), 60);
  EXPECT_GT(s.phase_s.at("set_piece"), 2);  // at least the first kickoff's wait
  for (const TeamStats& t : s.teams) {
    EXPECT_LE(t.passes_completed, t.passes_tried);
    EXPECT_LE(t.shots + t.passes_tried, t.kicks);
  }
  EXPECT_EQ(s.teams[1].passes_tried, 0);  // the ball chaser only shoots
  EXPECT_GT(s.teams[1].shots, 0);
  EXPECT_EQ(s.ticks, 3000u);  // 25 Hz for 120 s, PBS only
  EXPECT_GT(s.tick_p99_us, 0);
  EXPECT_GE(s.tick_p99_us, s.tick_mean_us * 0.5);
  EXPECT_EQ(s.refbox_rejected, 0u);
  EXPECT_EQ(s.link_drops, 0u);
  EXPECT_GT(s.reports_delivered, 5u * 25 * 100);
  EXPECT_EQ(s.commands_delivered, 5u * 3000);
  const Json j = MatchStatsToJson(s, match.options());
  EXPECT_EQ(j["score"][0], s.teams[0].goals);
  EXPECT_EQ(j["teams"][1]["player"], "ball-chaser");
  EXPECT_THAT(FormatMatchStats(s, match.options()), ::testing::HasSubstr("possession %"));
}

TEST_F(MatchTest, StaticOpponentNeverKicksNorHoldsTheBall) {
  Match match(test::ShippedMatch(2, 60, OpponentKind::kStatic), host_, host_);
  match.Run();
  const MatchStats& s = match.stats();
  EXPECT_EQ(s.teams[1].kicks, 0);
  EXPECT_EQ(s.teams[1].goals, 0);
  EXPECT_EQ(s.teams[1].possession_s, 0);
  EXPECT_GT(s.teams[0].possession_s, 0);
  EXPECT_GT(s.teams[0].goals, 0);  // PBS gets the ball and scores past a team that stands still
}

struct Logged {
  MatchStats stats;
  SimState state;
  std::vector<LogRecord> records;  ///< packets and RefBox messages
  int decisions = 0;
};

Logged PlayLogged(const std::string& name, std::uint32_t seed, const std::string& codec,
                  OpponentKind opponent, bool team_threads = false, double duration_s = 20) {
  PluginHost host;
  host.AddStaticPlugins();
  const fs::path path = fs::path(::testing::TempDir()) / name;
  fs::remove(path);
  Logged out;
  {
    Recorder recorder({.path = path.string()}, LogHeader{});
    MatchOptions o = test::ShippedMatch(seed, duration_s, opponent);
    o.codec = codec;
    o.team_threads = team_threads;
    o.recorder = &recorder;
    Match match(o, host, host);
    match.Run();
    out.stats = match.stats();
    out.state = match.state();
  }
  LogReader reader(path.string());
  for (LogRecord r; reader.Next(&r);) {
    r.offset = 0;  // the header (its start time) may differ in length
    if (r.type == LogRecordType::kDecision)
      ++out.decisions;
    else
      out.records.push_back(r);
  }
  EXPECT_EQ(reader.tail_problem(), "");
  return out;
}

bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST_F(MatchTest, SameSeedSameLogStatisticsAndFinalState) {
  const Logged a = PlayLogged("a.pbslog", 5, "native", OpponentKind::kPbs);
  const Logged b = PlayLogged("b.pbslog", 5, "native", OpponentKind::kPbs);
  ASSERT_FALSE(a.records.empty());
  EXPECT_EQ(a.records.size(), b.records.size());
  EXPECT_TRUE(a.records == b.records);
  EXPECT_EQ(a.decisions, 500);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(a.stats.teams[0].possession_s, b.stats.teams[0].possession_s);
  EXPECT_EQ(a.stats.teams[0].kicks, b.stats.teams[0].kicks);
  EXPECT_EQ(a.stats.leaf_s, b.stats.leaf_s);
  EXPECT_TRUE(SameBits(a.state.ball.position.x, b.state.ball.position.x));
  EXPECT_TRUE(SameBits(a.state.robot(1, 4).pose.y, b.state.robot(1, 4).pose.y));
  // Both halves' kickoffs and STARTs were recorded as RefBox protocol messages.
  int refbox = 0;
  for (const LogRecord& r : a.records) refbox += r.type == LogRecordType::kRefbox;
  EXPECT_GE(refbox, 6);
  const Logged c = PlayLogged("c.pbslog", 6, "native", OpponentKind::kPbs);
  EXPECT_FALSE(a.records == c.records);
}

// The second team's tick on its own thread changes the wall time, nothing else: the same
// records, statistics (but the timings) and final state as one thread, tick by tick.
TEST_F(MatchTest, TeamThreadsPlayTheSameMatch) {
  const Logged one = PlayLogged("one.pbslog", 11, "native", OpponentKind::kPbs, false, 90);
  const Logged two = PlayLogged("two.pbslog", 11, "native", OpponentKind::kPbs, true, 90);
  ASSERT_FALSE(one.records.empty());
  EXPECT_TRUE(one.records == two.records);
  EXPECT_EQ(one.decisions, two.decisions);
  EXPECT_EQ(two.stats.ticks, 2u * 25 * 90);  // both teams' ticks are counted and timed
  EXPECT_GT(two.stats.cpu_s, 0);
  EXPECT_GT(two.stats.tick_mean_us, 0);
  EXPECT_GT(two.stats.tick_max_cpu_us, 0);
  EXPECT_LE(two.stats.tick_max_cpu_us, two.stats.tick_max_us * 1.05 + 50);  // CPU within wall
  MatchOptions o = test::ShippedMatch(11, 90, OpponentKind::kPbs);
  Json a = MatchStatsToJson(one.stats, o);
  o.team_threads = true;
  Json b = MatchStatsToJson(two.stats, o);
  EXPECT_EQ(b["team_threads"], true);
  EXPECT_EQ(a["team_threads"], false);
  for (const char* k :
       {"wall_s", "cpu_s", "real_time_factor", "cpu_real_time_factor", "tick_mean_us",
        "tick_p99_us", "tick_max_us", "tick_max_cpu_us", "team_threads"}) {
    a.erase(k);
    b.erase(k);
  }
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_GT(one.stats.teams[0].kicks + one.stats.teams[1].kicks, 0);
  EXPECT_TRUE(SameBits(one.state.ball.position.x, two.state.ball.position.x));
  EXPECT_TRUE(SameBits(one.state.robot(1, 3).pose.x, two.state.robot(1, 3).pose.x));
  EXPECT_TRUE(SameBits(one.state.robot(0, 2).pose.y, two.state.robot(0, 2).pose.y));
}

TEST_F(MatchTest, LarTextCodecCarriesTheLinkToo) {
  const Logged a = PlayLogged("lar.pbslog", 5, "lar-text", OpponentKind::kBallChaser);
  EXPECT_EQ(a.stats.link_drops, 0u);
  EXPECT_EQ(a.stats.commands_delivered, 5u * 500);
  // The recorded report bytes are lar-text datagrams (text), not native ones.
  bool text_report = false;
  for (const LogRecord& r : a.records)
    if (r.type == LogRecordType::kPacket && r.direction == LogDirection::kIn && !r.payload.empty())
      text_report = text_report || r.payload.find("PBS") == std::string::npos;
  EXPECT_TRUE(text_report);
  EXPECT_NE(a.records.size(), 0u);
}

TEST_F(MatchTest, RefusesBadOptions) {
  MatchOptions o = test::ShippedMatch(1, 0, OpponentKind::kStatic);
  EXPECT_THROW_MSG(Match(o, host_, host_), Error, "duration must be a positive");
  o = test::ShippedMatch(1, 10, OpponentKind::kStatic);
  o.codec = "nativ";
  EXPECT_THROW_MSG(Match(o, host_, host_), Error, "native");
  o = test::ShippedMatch(1, 10, OpponentKind::kStatic);
  o.half_s = 20;
  EXPECT_THROW_MSG(Match(o, host_, host_), Error, "a half must be between");
}

using test::CliRun;
TEST(MatchCli, HelpAndBadFlagsExitTwo) {
  CliRun r = test::RunPbs("match --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.out, ::testing::HasSubstr("--opponent"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("--matches"));
  r = test::RunPbs("match --seeed 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("did you mean '--seed'"));
  r = test::RunPbs("match --opponent ball-chasr");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("did you mean 'ball-chaser'"));
  r = test::RunPbs("match --codec lar");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("expected native or lar-text"));
  r = test::RunPbs("match --duration -5");
  EXPECT_EQ(r.status, 2);
  r = test::RunPbs("match --matches 2 --log x.pbslog");
  EXPECT_EQ(r.status, 2);
}

// The log never overwrites: a second match with the same --log goes to NAME-2, and says so.
TEST(MatchCli, LogNamesTheFileItWrote) {
  const std::string dir = test::FreshDir("match_cli", "log").string();
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/m.pbslog";
  CliRun r = test::RunPbs("match --duration 2 --log " + log);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("recorded " + log + "\n"));
  r = test::RunPbs("match --duration 2 --json --log " + log);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("recorded " + dir + "/m-2.pbslog"));
  EXPECT_NO_THROW(Json::parse(r.out)) << "stdout stays JSON";
  EXPECT_TRUE(std::filesystem::exists(dir + "/m-2.pbslog"));
  std::filesystem::remove_all(dir);
}

TEST(MatchCli, OpponentFromAStrategyConfigFilePlaysPbsWithThatConfig) {
  const CliRun r = test::RunPbs("match --duration 8 --json --codec lar-text --opponent " +
                                std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["opponent"], "pbs");
  EXPECT_EQ(j["codec"], "lar-text");
  EXPECT_EQ(j["ticks"], 2 * 200);  // both teams tick at 25 Hz
  EXPECT_EQ(j["link_drops"], 0);
}

TEST(MatchCli, JsonTotalsOfSeededMatches) {
  const CliRun r =
      test::RunPbs("match --opponent static --duration 20 --matches 2 --seed 4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["matches"].size(), 2u);
  EXPECT_EQ(j["matches"][1]["seed"], 5);
  const Json& t = j["totals"];
  EXPECT_EQ(t["wins"].get<int>() + t["draws"].get<int>() + t["losses"].get<int>(), 2);
  int gf = 0;
  for (const Json& m : j["matches"]) gf += m["score"][0].get<int>();
  EXPECT_EQ(t["goals_for"], gf);
  EXPECT_EQ(t["goal_difference"], t["goals_for"].get<int>() - t["goals_against"].get<int>());
  // The mean difference per match and its 95 % interval (t with 1 degree of freedom: 12.706).
  const double d0 = j["matches"][0]["score"][0].get<int>() - j["matches"][0]["score"][1].get<int>();
  const double d1 = j["matches"][1]["score"][0].get<int>() - j["matches"][1]["score"][1].get<int>();
  const double mean = (d0 + d1) / 2, half = 12.706 * std::abs(d0 - d1) / 2;
  EXPECT_DOUBLE_EQ(t["goal_difference_per_match"].get<double>(), mean);
  EXPECT_NEAR(t["goal_difference_ci95"][0].get<double>(), mean - half, 1e-9);
  EXPECT_NEAR(t["goal_difference_ci95"][1].get<double>(), mean + half, 1e-9);
  EXPECT_GT(t["real_time_factor"].get<double>(), 0);
}

// Each PBS team is named by its config: the "name" key, else the file name; and a user's
// --config plays against the shipped config, not against itself.
TEST(MatchCli, TeamsAreNamedByTheirConfigsAndTheOpponentIsTheShippedOne) {
  const std::filesystem::path dir = test::FreshDir("pbs_match_names", "configs");
  std::ofstream(dir / "alpha.json") << R"({"grid": {"cell_m": 0.1}})";
  std::ofstream(dir / "beta.json") << R"({"name": "B-team", "tick": {"park_margin_m": 0.6}})";
  CliRun r = test::RunPbs("match --duration 4 --json --config " + (dir / "alpha.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  Json j = Json::parse(r.out);
  EXPECT_EQ(j["teams"][0]["name"], "alpha");
  EXPECT_EQ(j["teams"][1]["name"], "shipped");
  EXPECT_EQ(j["teams"][1]["player"], "pbs");
  r = test::RunPbs("match --duration 4 --config " + (dir / "alpha.json").string() + " --opponent " +
                   (dir / "beta.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::ContainsRegex("^alpha [0-9]+ : [0-9]+ B-team   \\(seed 1,"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("\n                     alpha  B-team\n"));
  r = test::RunPbs("match --duration 4 --opponent static --matches 2 --config " +
                   (dir / "beta.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("seed 2: B-team "));
  EXPECT_THAT(r.out, ::testing::HasSubstr("2 matches, B-team against static: "));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("\ngoal difference per match [-+][0-9.]+, 95% "
                                              "confidence interval [-+][0-9.]+ \\.\\. "
                                              "[-+][0-9.]+: "));
  // Without --config both sides play the shipped config.
  r = test::RunPbs("match --duration 4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = Json::parse(r.out);
  EXPECT_EQ(j["teams"][0]["name"], "shipped");
  EXPECT_EQ(j["teams"][1]["name"], "shipped");
}

}  // namespace
}  // namespace pbs::sim
