// The RefBox protocol without sockets: framing, parsing relative to our team, the state, the
// world state we send back, the send schedule and the emulator's scripts.
#include <string>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/script.h"
#include "pbs/core/refbox/world_state.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs::refbox {
namespace {

using sdk::RefboxCommand;
using sdk::TeamSide;

std::string Msg(const std::string& json) {
  return json + std::string(1, '\0');
}

TEST(RefboxFramer, SplitsOnNulWhateverTheReadBoundaries) {
  const std::string stream = Msg(R"({"command": "STOP", "targetTeam": ""})") +
                             Msg("{\n  \"command\": \"START\",\n  \"targetTeam\": \"\"\n}") +
                             Msg(R"({"robotID":3,"command":"SUBSTITUTION","targetTeam":"x"})");
  // Every split of the stream into two reads gives the same three messages.
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    Framer f;
    std::vector<std::string> out;
    f.Feed(std::string_view(stream).substr(0, cut), &out);
    f.Feed(std::string_view(stream).substr(cut), &out);
    ASSERT_EQ(out.size(), 3u) << "cut at " << cut;
    EXPECT_EQ(out[0], R"({"command": "STOP", "targetTeam": ""})");
    EXPECT_EQ(out[2], R"({"robotID":3,"command":"SUBSTITUTION","targetTeam":"x"})");
    EXPECT_EQ(f.buffered_bytes(), 0u);
  }
  // One byte a read.
  Framer f;
  std::vector<std::string> out;
  for (const char c : stream) f.Feed(std::string_view(&c, 1), &out);
  EXPECT_EQ(out.size(), 3u);
}

TEST(RefboxFramer, OversizeMessageIsDroppedCountedAndTheNextOneReadsWhole) {
  Framer f;
  std::vector<std::string> out;
  const std::string garbage(kMaxMessageBytes + 1, 'x');
  f.Feed(garbage, &out);
  EXPECT_EQ(f.dropped_oversize(), 1u);
  EXPECT_EQ(f.buffered_bytes(), 0u);
  f.Feed(std::string(5000, 'y'), &out);  // still the same garbage message: discarded
  EXPECT_EQ(f.buffered_bytes(), 0u);
  f.Feed(Msg("") + Msg(R"({"command":"STOP","targetTeam":""})"), &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], R"({"command":"STOP","targetTeam":""})");
  EXPECT_EQ(f.dropped_oversize(), 1u);
  // Exactly the limit is still a message; a complete one over it is dropped.
  Framer g;
  out.clear();
  g.Feed(Msg(std::string(kMaxMessageBytes, ' ') + "1"), &out);
  EXPECT_EQ(g.dropped_oversize(), 1u);
  g.Feed(Msg(std::string(kMaxMessageBytes - 1, ' ') + "1"), &out);
  EXPECT_EQ(out.size(), 1u);
  // Keep-alive NULs and whitespace-only frames are not messages.
  g.Feed(std::string("\0\0 \n\0", 5), &out);
  EXPECT_EQ(out.size(), 1u);
}

TEST(RefboxParser, EveryCommandMapsToItsTeam) {
  Parser parser("224.16.32.49");
  for (const auto& name : CommandNames()) {
    const auto cmd = *RefboxCommandFromString(name);
    const bool team = IsTeamCommand(cmd);
    for (const std::string target : {"", "224.16.32.49", "224.16.32.49:1", "224.16.32.7"}) {
      std::string text = R"({"command": ")" + name + R"(", "targetTeam": ")" + target + "\"";
      if (cmd == RefboxCommand::kSubstitution || cmd == RefboxCommand::kIsAlive)
        text += R"(, "robotID": 4)";
      text += "}";
      const auto e = parser.Parse(text);
      ASSERT_TRUE(e) << text << ": " << parser.last_error();
      EXPECT_EQ(e->command, cmd);
      EXPECT_EQ(e->raw, text);
      EXPECT_EQ(e->target_team, target);
      TeamSide expected = TeamSide::kBoth;
      if (team && target.rfind("224.16.32.49", 0) == 0) expected = TeamSide::kOurs;
      if (team && target == "224.16.32.7") expected = TeamSide::kTheirs;
      EXPECT_EQ(e->team, expected) << text;
    }
  }
  EXPECT_EQ(parser.rejected(), 0u);
  const auto s =
      parser.Parse(R"({ "robotID": 3, "command": "SUBSTITUTION", "targetTeam": "224.16.32.49" })");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->robot_id, 3);
  EXPECT_EQ(parser.Parse(R"({"command":"GAME_OVER","targetTeam":""})")->command,
            RefboxCommand::kGameOver);
}

TEST(RefboxParser, SameTeamAcceptsTheConnectionSuffixOnly) {
  EXPECT_TRUE(SameTeam("224.16.32.49", "224.16.32.49"));
  EXPECT_TRUE(SameTeam("224.16.32.49:1", "224.16.32.49"));
  EXPECT_TRUE(SameTeam("224.16.32.49:12", "224.16.32.49"));
  EXPECT_FALSE(SameTeam("224.16.32.4", "224.16.32.49"));
  EXPECT_FALSE(SameTeam("224.16.32.490", "224.16.32.49"));
  EXPECT_FALSE(SameTeam("224.16.32.49:", "224.16.32.49"));
  EXPECT_FALSE(SameTeam("224.16.32.49:x", "224.16.32.49"));
  EXPECT_FALSE(SameTeam("", "224.16.32.49"));
}

TEST(RefboxParser, BadMessagesAreCountedDescribedAndIgnored) {
  Parser p("224.16.32.49");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hello", "RefBox message 1: not JSON: 'hello'"},
      {"[1, 2]", "RefBox message 2: expected a JSON object, got array"},
      {R"({"targetTeam": ""})", "RefBox message 3: missing 'command'"},
      {R"({"command": "STOP"})", "RefBox message 4: missing 'targetTeam'"},
      {R"({"command": 5, "targetTeam": ""})",
       "RefBox message 5: 'command' must be a string, got number"},
      {R"({"command": "STOP", "targetTeam": 49})",
       "RefBox message 6: 'targetTeam' must be a string, got number"},
      {R"({"command": "KIKOFF", "targetTeam": ""})",
       "RefBox message 7: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)"},
      {R"({"command": "SUBSTITUTION", "targetTeam": "224.16.32.49"})",
       "RefBox message 8: SUBSTITUTION without 'robotID'"},
      {R"({"command": "IS_ALIVE", "targetTeam": "x", "robotID": 0})",
       "RefBox message 9: IS_ALIVE: 'robotID' 0 is outside 1..99"},
      {R"({"command": "IS_ALIVE", "targetTeam": "x", "robotID": "3"})",
       "RefBox message 10: IS_ALIVE: 'robotID' must be an integer 1..99, got string"},
  };
  for (const auto& [text, error] : cases) {
    EXPECT_FALSE(p.Parse(text)) << text;
    EXPECT_EQ(p.last_error(), error);
  }
  EXPECT_EQ(p.rejected(), cases.size());
  EXPECT_EQ(p.accepted(), 0u);
  EXPECT_TRUE(p.Parse(R"({"command":"STOP","targetTeam":""})"));
  EXPECT_EQ(p.accepted(), 1u);
}

RefboxEvent Ev(RefboxCommand c, TeamSide t = TeamSide::kBoth) {
  RefboxEvent e;
  e.command = c;
  e.team = t;
  return e;
}

TEST(RefboxState, ScoreHalvesPlayRepairsAndCards) {
  RefboxState s;
  EXPECT_FALSE(s.last_command);
  s.Apply(Ev(RefboxCommand::kFirstHalf));
  EXPECT_EQ(s.half, 1);
  s.Apply(Ev(RefboxCommand::kKickoff, TeamSide::kOurs));
  EXPECT_FALSE(s.playing);
  s.Apply(Ev(RefboxCommand::kStart));
  EXPECT_TRUE(s.playing);
  s.Apply(Ev(RefboxCommand::kRepair, TeamSide::kTheirs));
  s.Apply(Ev(RefboxCommand::kYellowCard, TeamSide::kOurs));
  EXPECT_TRUE(s.playing);  // cards and repairs do not stop the game by themselves
  s.Apply(Ev(RefboxCommand::kStop));
  EXPECT_FALSE(s.playing);
  s.Apply(Ev(RefboxCommand::kGoal, TeamSide::kOurs));
  s.Apply(Ev(RefboxCommand::kGoal, TeamSide::kOurs));
  s.Apply(Ev(RefboxCommand::kGoal, TeamSide::kTheirs));
  s.Apply(Ev(RefboxCommand::kSubgoal, TeamSide::kOurs));
  s.Apply(Ev(RefboxCommand::kSubgoal, TeamSide::kTheirs));
  s.Apply(Ev(RefboxCommand::kSubgoal, TeamSide::kTheirs));  // never below zero
  s.Apply(Ev(RefboxCommand::kGoal, TeamSide::kBoth));       // no team: no score
  EXPECT_EQ(s.score_ours, 1);
  EXPECT_EQ(s.score_theirs, 0);
  s.Apply(Ev(RefboxCommand::kRedCard, TeamSide::kTheirs));
  s.Apply(Ev(RefboxCommand::kDoubleYellow, TeamSide::kOurs));
  EXPECT_EQ(s.repairs_theirs, 1);
  EXPECT_EQ(s.yellow_ours, 1);
  EXPECT_EQ(s.red_theirs, 1);
  EXPECT_EQ(s.double_yellow_ours, 1);
  s.Apply(Ev(RefboxCommand::kHalfTime));
  EXPECT_TRUE(s.half_time);
  s.Apply(Ev(RefboxCommand::kSecondHalf));
  EXPECT_EQ(s.half, 2);
  EXPECT_FALSE(s.half_time);
  s.Apply(Ev(RefboxCommand::kCorner, TeamSide::kTheirs));
  const sdk::GameState g = s.ToGameState();
  EXPECT_EQ(g.command, RefboxCommand::kCorner);
  EXPECT_EQ(g.team, TeamSide::kTheirs);
  EXPECT_EQ(g.score_ours, 1);
  s.Apply(Ev(RefboxCommand::kTestmodeOn));
  EXPECT_TRUE(s.test_mode);
  s.Apply(Ev(RefboxCommand::kGameOver));
  EXPECT_TRUE(s.game_over);
  s.Apply(Ev(RefboxCommand::kReset));
  EXPECT_EQ(s.score_ours, 0);
  EXPECT_EQ(s.half, 0);
  EXPECT_FALSE(s.game_over);
  EXPECT_EQ(s.events, 21u);
}

TEST(RefboxPeer, TheSlash24Rule) {
  EXPECT_EQ(TeamAddressForPeer("127.0.0.1"), "224.16.32.127");
  EXPECT_EQ(TeamAddressForPeer("127.0.0.77"), "224.16.32.127");
  EXPECT_EQ(TeamAddressForPeer("172.16.49.16"), "224.16.32.49");
  EXPECT_EQ(TeamAddressForPeer("172.16.1.2"), "224.16.32.1");
  EXPECT_EQ(TeamAddressForPeer("192.168.1.5"), "");
  EXPECT_EQ(TeamAddressForPeer("172.17.49.16"), "");
  EXPECT_EQ(TeamAddressForPeer("::1"), "");
  EXPECT_EQ(TeamAddressForPeer("172.16.300.1"), "");
}

TEST(RefboxMessages, CommandMessageRoundTrips) {
  Parser p("224.16.32.49");
  const auto e = p.Parse(CommandMessage(RefboxCommand::kIsAlive, "224.16.32.49", 5));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->command, RefboxCommand::kIsAlive);
  EXPECT_EQ(e->team, TeamSide::kOurs);
  EXPECT_EQ(e->robot_id, 5);
  EXPECT_EQ(CommandMessage(RefboxCommand::kStart, ""), R"({"command":"START","targetTeam":""})");
}

WorldStateInput SampleInput() {
  WorldStateInput in;
  in.team_name = "LAR \"PBS\"";
  in.intention = "attack";
  sdk::TeamRobot r1;
  r1.id = 1;
  r1.pose = {-10.5, 0.0, 0.0};
  sdk::TeamRobot r2;
  r2.id = 2;
  r2.pose = {-3.0, 1.23456, 1.5707963};
  r2.velocity = {0.5, -0.25};
  r2.holds_ball = true;
  in.world.team = {r1, r2};
  in.world.ball.position = {-2.8, 1.0};
  in.world.ball.confidence = 0.9;
  sdk::Opponent o;
  o.position = {2.0, -1.0};
  o.confidence = 0.75;
  in.world.opponents = {o};
  RobotIntent i2;
  i2.id = 2;
  i2.target = {4.0, 1.0, 0.0};
  i2.intention = "Kick";
  i2.omega_rad_s = -0.1;
  i2.battery_pct = 87.5;
  in.robots = {i2};
  return in;
}

TEST(WorldState, CarriesEveryRequiredFieldWithThreeDecimals) {
  const std::string text = BuildWorldStateMessage(SampleInput(), 12.4);
  EXPECT_EQ(ValidateWorldState(text), "");
  const Json j = Json::parse(text);
  EXPECT_EQ(j["type"], "worldstate");
  EXPECT_EQ(j["teamName"], "LAR \"PBS\"");
  EXPECT_EQ(j["intention"], "attack");
  EXPECT_EQ(j["ageMs"], 12);
  ASSERT_EQ(j["robots"].size(), 2u);
  const Json& r2 = j["robots"][1];
  EXPECT_EQ(r2["id"], 2);
  EXPECT_EQ(r2["pose"], Json::parse("[-3.0, 1.235, 1.571]"));
  EXPECT_EQ(r2["targetPose"], Json::parse("[4.0, 1.0, 0.0]"));
  EXPECT_EQ(r2["velocity"], Json::parse("[0.5, -0.25, -0.1]"));
  EXPECT_EQ(r2["intention"], "Kick");
  EXPECT_EQ(r2["batteryLevel"], 87.5);
  EXPECT_EQ(r2["ballEngaged"], 1);
  // A robot with no intent aims where it stands.
  EXPECT_EQ(j["robots"][0]["targetPose"], j["robots"][0]["pose"]);
  EXPECT_EQ(j["robots"][0]["ballEngaged"], 0);
  ASSERT_EQ(j["balls"].size(), 1u);
  EXPECT_EQ(j["balls"][0]["position"], Json::parse("[-2.8, 1.0, 0.0]"));
  EXPECT_EQ(j["balls"][0]["confidence"], 0.9);
  ASSERT_EQ(j["obstacles"].size(), 1u);
  EXPECT_EQ(j["obstacles"][0]["radius"], 0.25);
  EXPECT_EQ(j["obstacles"][0]["confidence"], 0.75);
  // Three decimals, written out.
  EXPECT_THAT(text, ::testing::HasSubstr(R"("pose":[-3.000,1.235,1.571])"));
  EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("-0.000")));
  // An unknown ball is not sent.
  WorldStateInput in = SampleInput();
  in.world.ball.known = false;
  EXPECT_EQ(Json::parse(BuildWorldStateMessage(in, 0))["balls"].size(), 0u);
  EXPECT_EQ(ValidateWorldState(BuildWorldStateMessage(WorldStateInput{}, 0)), "");
}

TEST(WorldState, ValidationNamesTheFirstProblem) {
  Json good = Json::parse(BuildWorldStateMessage(SampleInput(), 0));
  auto with = [&](const std::string& pointer, const Json& value) {
    Json j = good;
    j[Json::json_pointer(pointer)] = value;
    return ValidateWorldState(j.dump());
  };
  auto without = [&](const std::string& parent, const std::string& key) {
    Json j = good;
    j[Json::json_pointer(parent)].erase(key);
    return ValidateWorldState(j.dump());
  };
  EXPECT_EQ(ValidateWorldState("{"), "not JSON");
  EXPECT_EQ(ValidateWorldState("[]"), "expected a JSON object, got array");
  EXPECT_EQ(with("/type", "world"), "/type: expected \"worldstate\", got \"world\"");
  EXPECT_EQ(without("", "teamName"), "/teamName: missing");
  EXPECT_EQ(with("/intention", 3), "/intention: expected a string, got number");
  EXPECT_EQ(with("/ageMs", 1.5), "/ageMs: expected an integer, got a fraction");
  EXPECT_EQ(with("/ageMs", -1), "/ageMs: expected >= 0, got -1");
  EXPECT_EQ(without("", "obstacles"), "/obstacles: missing");
  EXPECT_EQ(with("/robots", Json::object()), "/robots: expected an array, got object");
  EXPECT_EQ(with("/robots/0", 1), "/robots/0: expected an object, got number");
  EXPECT_EQ(with("/robots/1/pose", Json::parse("[1, 2]")),
            "/robots/1/pose: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(with("/robots/1/velocity/2", "x"),
            "/robots/1/velocity/2: expected a number, got string");
  EXPECT_EQ(without("/robots/0", "targetPose"), "/robots/0/targetPose: missing");
  EXPECT_EQ(with("/robots/0/ballEngaged", 2), "/robots/0/ballEngaged: 2 is outside [0, 1]");
  EXPECT_EQ(with("/robots/0/batteryLevel", "full"),
            "/robots/0/batteryLevel: expected a number, got string");
  EXPECT_EQ(with("/balls/0/confidence", 1.5), "/balls/0/confidence: 1.5 is outside [0, 1]");
  EXPECT_EQ(with("/balls/0/position", Json::parse("[1, 2]")),
            "/balls/0/position: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(with("/obstacles/0/position", Json::parse("[1, 2, 3]")),
            "/obstacles/0/position: expected an array of 2 numbers, got an array of 3");
  EXPECT_EQ(without("/obstacles/0", "radius"), "/obstacles/0/radius: missing");
}

TEST(SendSchedule, AtLeastTenHzOnAnInjectedClock) {
  SendSchedule schedule(0.08);
  // A clock polled every millisecond for one second: one send every 80 ms, the first at once.
  std::vector<double> sends;
  for (int ms = 0; ms < 1000; ++ms)
    if (schedule.Due(ms / 1000.0)) sends.push_back(ms / 1000.0);
  ASSERT_EQ(sends.size(), 13u);
  for (std::size_t i = 1; i < sends.size(); ++i) EXPECT_NEAR(sends[i] - sends[i - 1], 0.08, 1.5e-3);
  // A timer that wakes 30 ms late every time still sends once per wake-up, more than 10 Hz,
  // and a long stall catches up with one message, not a burst.
  SendSchedule late(0.08);
  int n = 0;
  for (double t = 0; t < 1.0;) {
    if (late.Due(t)) ++n;
    t = late.next_s() + 0.03;
  }
  EXPECT_GE(n, 9);
  SendSchedule stall(0.08);
  EXPECT_TRUE(stall.Due(0));
  EXPECT_TRUE(stall.Due(5.0));
  EXPECT_FALSE(stall.Due(5.01));
  EXPECT_DOUBLE_EQ(stall.next_s(), 5.08);
  stall.Restart();
  EXPECT_TRUE(stall.Due(5.02));
}

TEST(RefboxScript, ParsesCommandsTeamsRobotsWaitsAndComments) {
  const auto steps = ParseScript(
      "# a test match\n"
      "STOP\n"
      "\n"
      "KICKOFF ours   # our kickoff\n"
      "kickoff theirs\n"
      "SUBSTITUTION ours 3\n"
      "CORNER 224.16.32.49:1\n"
      "wait 1.5\n"
      "raw {\"command\": \"START\"}\n"
      "START\r\n",
      "m.txt");
  ASSERT_EQ(steps.size(), 8u);
  EXPECT_EQ(steps[0].command, RefboxCommand::kStop);
  EXPECT_EQ(steps[0].team, "");
  EXPECT_EQ(steps[1].command, RefboxCommand::kKickoff);
  EXPECT_EQ(steps[1].team, "ours");
  EXPECT_EQ(steps[1].line, 4);
  EXPECT_EQ(steps[2].team, "theirs");
  EXPECT_EQ(steps[3].robot_id, 3);
  EXPECT_EQ(steps[4].team, "224.16.32.49:1");
  EXPECT_EQ(steps[5].kind, ScriptStep::Kind::kWait);
  EXPECT_DOUBLE_EQ(steps[5].wait_s, 1.5);
  EXPECT_EQ(steps[6].kind, ScriptStep::Kind::kRaw);
  EXPECT_EQ(steps[6].raw, "{\"command\": \"START\"}");
  EXPECT_EQ(steps[7].command, RefboxCommand::kStart);
}

TEST(RefboxScript, BadLinesNameFileLineAndWhatWasExpected) {
  auto bad = [](const std::string& line) {
    try {
      ParseScript("STOP\n" + line + "\n", "m.txt");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(bad("KIKOFF ours"), "m.txt:2: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)");
  EXPECT_EQ(bad("wiat 2"), "m.txt:2: unknown command 'wiat' (did you mean 'wait'?)");
  EXPECT_EQ(bad("FROBNICATE"), "m.txt:2: unknown command 'FROBNICATE'");
  EXPECT_EQ(bad("KICKOFF"), "m.txt:2: KICKOFF needs a team: ours, theirs or an address");
  EXPECT_EQ(bad("KICKOFF our"),
            "m.txt:2: unknown team 'our' for KICKOFF (did you mean 'ours'?); expected ours, "
            "theirs or an address like 224.16.32.49");
  EXPECT_EQ(bad("GOAL ours 3"), "m.txt:2: unexpected '3' after the team of GOAL");
  EXPECT_EQ(bad("STOP ours"), "m.txt:2: STOP is for both teams and takes no argument, got 'ours'");
  EXPECT_EQ(bad("SUBSTITUTION ours"),
            "m.txt:2: SUBSTITUTION needs a robot id (1..99) after the team");
  EXPECT_EQ(bad("IS_ALIVE theirs 100"), "m.txt:2: robot id must be an integer 1..99, got '100'");
  EXPECT_EQ(bad("IS_ALIVE theirs 2 x"), "m.txt:2: unexpected 'x' after the robot id");
  EXPECT_EQ(bad("wait"), "m.txt:2: wait expects one number of seconds, e.g. 'wait 1.5'");
  EXPECT_EQ(bad("wait -1"), "m.txt:2: wait expects seconds (0..86400), got '-1'");
  EXPECT_EQ(bad("wait 1s"), "m.txt:2: wait expects seconds (0..86400), got '1s'");
  EXPECT_EQ(bad("raw   "), "m.txt:2: raw needs the text to send");
}

}  // namespace
}  // namespace pbs::refbox

namespace pbs::refbox {
namespace {

TEST(RefboxAddress, HostPortFlag) {
  ClientOptions o;
  ParseRefboxAddress("172.16.1.2:28097", &o);
  EXPECT_EQ(o.host, "172.16.1.2");
  EXPECT_EQ(o.port, 28097);
  ParseRefboxAddress("localhost", &o);
  EXPECT_EQ(o.host, "localhost");
  EXPECT_EQ(o.port, kDefaultPort);
  ParseRefboxAddress(":4000", &o);
  EXPECT_EQ(o.host, "127.0.0.1");
  EXPECT_EQ(o.port, 4000);
  EXPECT_THROW_MSG(ParseRefboxAddress("host:x", &o), UsageError,
                   "^--refbox expects HOST:PORT \\(port 1..65535\\), got 'host:x'$");
  EXPECT_THROW_MSG(ParseRefboxAddress("host:70000", &o), UsageError, "got 'host:70000'");
}

}  // namespace
}  // namespace pbs::refbox
