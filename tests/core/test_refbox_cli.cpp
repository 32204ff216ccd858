// `pbs refbox`, the emulator as a process: script errors, and a scripted session with a real
// client over loopback.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pbs/core/json.h"
#include "pbs/core/refbox/client.h"
#include "test_util.h"

namespace pbs::refbox {
namespace {

using test::RunPbs;

namespace fs = std::filesystem;
using sdk::RefboxCommand;
using sdk::TeamSide;

// A name of this test's own: ctest runs tests in parallel processes.
std::string Own(const std::string& name) {
  return std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + name;
}

std::string Script(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pbs_refbox_cli";
  fs::create_directories(dir);
  const fs::path p = dir / Own(name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(PbsRefbox, BadScriptLinesExitTwoBeforeServing) {
  std::string out, err;
  const std::string bad = Script("bad.txt", "# opening\nSTOP\nKIKOFF ours\nSTART\n");
  EXPECT_EQ(RunPbs("refbox " + bad + " --port 0", &out, &err), 2);
  EXPECT_EQ(err, "pbs refbox: " + bad + ":3: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)\n");
  EXPECT_EQ(out, "");  // never started serving
  const std::string team = Script("team.txt", "STOP\n\nSUBSTITUTION ours\n");
  EXPECT_EQ(RunPbs("refbox " + team, &out, &err), 2);
  EXPECT_EQ(err,
            "pbs refbox: " + team + ":3: SUBSTITUTION needs a robot id (1..99) after the team\n");
  EXPECT_EQ(RunPbs("refbox " + team + " --team localhost", &out, &err), 2);
  EXPECT_EQ(err, "pbs refbox: --team expects a team address like 224.16.32.49, got 'localhost'\n");
  EXPECT_EQ(RunPbs("refbox /nonexistent.txt", &out, &err), 2);
  EXPECT_THAT(err, ::testing::StartsWith("pbs refbox: /nonexistent.txt: cannot open"));
}

TEST(PbsRefbox, StandardInputLinesRunAsTheyComeAndBadOnesAreSkipped) {
  const std::string in = Script("stdin.txt", "KIKOFF ours\nSTOP\nwait 0\n");
  std::string out, err;
  EXPECT_EQ(RunPbs("refbox - --port 0 --clients 0 --linger 0 < " + in, &out, &err), 0);
  EXPECT_EQ(err, "pbs refbox: -:1: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)\n");
  EXPECT_THAT(out, ::testing::HasSubstr("\nsent STOP\n"));
  EXPECT_THAT(out, ::testing::HasSubstr("1 commands sent to 0 connection(s)"));
}

// Sends one NUL-terminated message on a plain socket, as a broken base station would.
void SendRawWorldState(std::uint16_t port, const std::string& text) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string bytes = text + std::string(1, '\0');
  ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  ::usleep(100 * 1000);
  ::close(fd);
}

TEST(PbsRefbox, ScriptedSessionWithARealClient) {
  const std::string script = Script("match.txt",
                                    "STOP   # everyone\n"
                                    "KICKOFF ours\n"
                                    "GOAL theirs\n"
                                    "SUBSTITUTION ours 3\n"
                                    "wait 0.2\n"
                                    "raw {\"command\": \"NOPE\", \"targetTeam\": \"\"}\n"
                                    "START\n");
  const std::string cmd =
      std::string(PBS_BUILD_BIN_DIR) + "/pbs refbox " + script + " --port 0 --json --linger 1.3";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[4096];
  ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
  const Json listening = Json::parse(line);
  ASSERT_EQ(listening["event"], "listening");
  EXPECT_EQ(listening["ours"], "224.16.32.127");
  const auto port = listening["port"].get<std::uint16_t>();

  ClientOptions o;
  o.port = port;
  Client client(o);
  client.Start();
  std::vector<RefboxEvent> got;
  for (int i = 0; i < 100 && got.size() < 6; ++i) {
    client.WaitForEvent(0.05);
    for (auto& e : client.TakeEvents()) got.push_back(std::move(e));
  }
  ASSERT_EQ(got.size(), 6u);
  EXPECT_EQ(got[0].command, RefboxCommand::kWelcome);
  EXPECT_EQ(got[1].command, RefboxCommand::kStop);
  EXPECT_EQ(got[2].command, RefboxCommand::kKickoff);
  EXPECT_EQ(got[2].team, TeamSide::kOurs);
  EXPECT_EQ(got[3].command, RefboxCommand::kGoal);
  EXPECT_EQ(got[3].team, TeamSide::kTheirs);
  EXPECT_EQ(got[4].robot_id, 3);
  EXPECT_EQ(got[5].command, RefboxCommand::kStart);
  EXPECT_EQ(client.stats().rejected, 1u);  // the raw NOPE
  EXPECT_EQ(client.state().score_theirs, 1);
  SendRawWorldState(port, R"({"type": "worldstate", "intention": ""})");

  std::vector<Json> lines;
  while (std::fgets(line, sizeof line, pipe)) lines.push_back(Json::parse(line));
  client.Stop();
  EXPECT_EQ(::pclose(pipe), 0);
  ASSERT_FALSE(lines.empty());
  const Json& summary = lines.back();
  EXPECT_EQ(summary["event"], "summary");
  EXPECT_EQ(summary["commands_sent"], 5);
  EXPECT_EQ(summary["world_states_invalid"], 1);
  EXPECT_GE(summary["world_states_valid"].get<int>(), 9);  // 12.5 Hz for well over a second
  bool saw_invalid = false;
  for (const auto& j : lines)
    if (j["event"] == "world_state" && !j["valid"].get<bool>()) {
      saw_invalid = true;
      EXPECT_EQ(j["reason"], "/teamName: missing");
      EXPECT_EQ(j["team"], "224.16.32.127:1");
    }
  EXPECT_TRUE(saw_invalid);
}

}  // namespace
}  // namespace pbs::refbox
