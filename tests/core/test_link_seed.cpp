// What the robot link does for the seed team's robots and simulator (LARobotics/LAR-MSL): the
// start command their Webots controller waits for, the pose of a robot whose vision does not run
// yet, their 3 s timeout with 7-bit ids, host names with fallbacks, the RefBox addresses their
// base station takes as its own, and sequence jumps that one datagram cannot make believed.
#include "core/link_rig.h"
#include "core/link_test_util.h"
#include "pbs/core/error.h"
#include "pbs/core/link/robot_link.h"
#include "test_util.h"

namespace pbs::link {
namespace {

constexpr std::uint32_t kLocalhost = 0x7F000001;

class SeedLink : public ::testing::Test, protected test::MemoryRig {
 protected:
  void Build(const std::string& codec, LinkTiming timing = {}) {
    NetworkConfig c = test::RigConfig(codec, 2);
    c.timing = timing;
    Wire(c);
  }
  void SendRaw(int id, const RobotReport& r) {
    std::vector<std::uint8_t> b;
    link().codec().EncodeReport(r, b);
    SendBytes(id, b);
  }
  std::size_t Commands(int id) {
    std::vector<RobotCommand> got;
    return rig->robot(id).PollCommands(got);
  }
  /// Start commands robot `id` has received so far.
  std::uint64_t Starts(int id) {
    Commands(id);
    return rig->robot(id).start_commands();
  }
};

TEST_F(SeedLink, RobotsNotConnectedAreSentTheStartCommandAtALowRate) {
  Build("lar-text");
  Poll();  // nobody has reported: both get the seed's all -1 command
  EXPECT_EQ(Starts(1), 1u);
  EXPECT_EQ(Starts(2), 1u);
  EXPECT_EQ(Commands(1), 0u);  // it carries no skill
  clock.Advance(0.1);
  Poll();
  EXPECT_EQ(Starts(1), 1u);  // not before start_period_s (0.25 s)
  clock.Advance(0.16);
  Poll();
  EXPECT_EQ(Starts(1), 2u);
  // Robot 1 answers (as the Webots controller does); it is connected and gets no more.
  rig->robot(1).SendReport(test::SampleReport());
  for (int i = 0; i < 5; ++i) {
    clock.Advance(0.5);
    rig->robot(1).SendReport(test::SampleReport());
    Poll();
  }
  EXPECT_EQ(Starts(1), 2u);
  EXPECT_EQ(Starts(2), 7u);
  EXPECT_EQ(link().stats(2).starts_sent, 7u);
  EXPECT_EQ(link().stats(1).commands_sent, 0u);  // starts are not commands
  // Lost again: the starts resume.
  clock.Advance(1.5);
  Poll();
  EXPECT_EQ(Starts(1), 3u);
}

TEST_F(SeedLink, NoStartCommandInTheNativeCodecOrWhenSwitchedOff) {
  Build("native");
  Poll();
  EXPECT_EQ(Starts(1), 0u);
  EXPECT_EQ(link().stats(1).starts_sent, 0u);
  LinkTiming off;
  off.start_period_s = 0;
  rig.reset();
  Build("lar-text", off);
  Poll();
  EXPECT_EQ(Starts(1), 0u);
}

TEST_F(SeedLink, AReportWithoutAPoseGetsTheLastOne) {
  for (const char* codec : {"lar-text", "native"}) {
    rig.reset();
    Build(codec);
    RobotReport none = test::SampleReport(1, 1);
    none.has_pose = false;
    none.teammates.clear();
    SendRaw(1, none);
    auto reports = Poll();
    ASSERT_EQ(reports.size(), 1u) << codec;  // taken: ball, diagnostics, id
    EXPECT_FALSE(reports[0].has_pose) << codec;
    EXPECT_EQ(link().stats(1).state, LinkState::kConnected);
    SendRaw(1, test::SampleReport(1, 2));
    Poll();
    none.sequence = 3;
    SendRaw(1, none);
    reports = Poll();
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_TRUE(reports[0].has_pose) << codec;
    EXPECT_NEAR(reports[0].pose.x, -4.203, 1e-9) << codec;  // where it last said it was
  }
}

TEST_F(SeedLink, ASequenceJumpIsNotBelievedOnOneDatagram) {
  Build("native");
  for (std::uint32_t s = 1001; s <= 1005; ++s) SendRaw(1, test::SampleReport(1, s));
  ASSERT_EQ(Poll().size(), 1u);
  RobotReport forged = test::SampleReport(1, 1005u + 0x7FFFFFFFu);
  forged.pose = {8, 5, 0};
  SendRaw(1, forged);
  EXPECT_TRUE(Poll().empty());
  for (std::uint32_t s = 1006; s <= 1030; ++s) {
    SendRaw(1, test::SampleReport(1, s));
    const auto reports = Poll();
    ASSERT_EQ(reports.size(), 1u) << s;
    EXPECT_NEAR(reports[0].pose.x, -4.203, 1e-9);
  }
  const RobotLinkStats st = link().stats(1);
  EXPECT_EQ(st.drop(DropReason::kJump), 1u);
  EXPECT_EQ(st.drop(DropReason::kStale), 0u);
  EXPECT_EQ(st.lost, 0u);
  EXPECT_EQ(st.jumps, 1u);
  EXPECT_EQ(st.resyncs, 0u);
  // A robot that restarts while still connected: its second report confirms the jump.
  SendRaw(1, test::SampleReport(1, 1));
  EXPECT_TRUE(Poll().empty());
  SendRaw(1, test::SampleReport(1, 2));
  ASSERT_EQ(Poll().size(), 1u);
  EXPECT_EQ(link().stats(1).resyncs, 1u);
  EXPECT_EQ(link().stats(1).lost, 0u);
}

TEST_F(SeedLink, SevenBitIdsAfterASilenceLongerThanHalfTheirRange) {
  // Their base station calls a robot gone after 3 s; 3 s at 25 Hz is 75 ids, more than the 64
  // that tell newer from older. A robot silent past 2.05 s is re-synchronised on its next report.
  LinkTiming timing;
  timing.timeout_s = 3.0;
  Build("lar-text", timing);
  SendRaw(1, test::SampleReport(1, 10));
  Poll();
  clock.Advance(2.9);  // still connected
  EXPECT_EQ(link().stats(1).state, LinkState::kConnected);
  SendRaw(1, test::SampleReport(1, 83));  // 73 ids on: looks 55 older
  EXPECT_EQ(Poll().size(), 1u);
  EXPECT_EQ(link().stats(1).lost, 0u);
}

TEST_F(SeedLink, TheWebotsControllersLeapingIdsAreTaken) {
  // RobotControllerV5 numbers its reports by simulation step: tens apart between two commands.
  Build("lar-text");
  std::uint32_t id = 3;
  std::size_t taken = 0;
  for (int i = 0; i < 40; ++i) {
    id = (id + 41 + 9 * (i % 3)) % 128;  // 41, 50, 59 steps
    clock.Advance(0.04);
    SendRaw(1, test::SampleReport(1, id));
    taken += Poll().size();
  }
  EXPECT_EQ(taken, 40u);
  EXPECT_EQ(link().stats(1).state, LinkState::kConnected);
}

TEST_F(SeedLink, TimeOutOfTheWorldIsCounted) {
  Build("native");
  SendRaw(1, test::SampleReport(1, 1));
  Poll();
  clock.Advance(2.5);  // lost at 1.0 s
  EXPECT_EQ(link().stats(1).times_lost, 1u);
  EXPECT_NEAR(link().stats(1).lost_s, 1.5, 1e-9);
  SendRaw(1, test::SampleReport(1, 2));
  Poll();
  clock.Advance(0.5);
  EXPECT_EQ(link().stats(1).times_lost, 1u);
  EXPECT_NEAR(link().stats(1).lost_s, 1.5, 1e-9);
  EXPECT_NE(link().FormatStats().find("lost 1 times (1.5 s)"), std::string::npos)
      << link().FormatStats();
}

TEST(SeedLinkUdp, TheGoRobotsPaddedPidEchoIsAnAcknowledgement) {
  // skills.go recieveCalibration over real sockets: "68" answers the 77 gains, anything else is
  // echoed as the whole 1024-byte receive buffer, NUL padding included.
  NetworkConfig c = test::RigConfig("lar-text", 1);
  UdpNetwork udp(/*loopback_only=*/true);
  auto go = udp.Open({kLocalhost, 0});
  c.robots[0].debug_robot_port = go->local().port;
  c.robots[0].command_port = udp.Open({kLocalhost, 0})->local().port;
  RobotLink link(c, udp);
  auto serve = [&] {
    Datagram d;
    for (int i = 0; i < 200 && !go->Receive(d); ++i) udp.Wait(0.01);
    ASSERT_FALSE(d.bytes.empty());
    std::vector<std::uint8_t> buffer = d.bytes;
    buffer.resize(1024, 0);
    if (buffer[0] == '6' && buffer[1] == '8') {
      std::string gains = "[";
      for (int g = 0; g < 77; ++g) {
        if (g) gains += ',';
        gains += std::to_string(g);
      }
      gains += "]";
      go->SendTo(test::Bytes(gains), link.debug_endpoint(1));
    } else {
      go->SendTo(buffer, link.debug_endpoint(1));
    }
  };
  const SkillGains gains = {0.045, 0.035, 0.015, 0.8, 1, 2, 0.5, 0, 0, 0, 0};
  ASSERT_TRUE(link.SetGains(1, 2, gains));
  serve();
  std::vector<RobotReport> out;
  for (int i = 0; i < 100 && link.pid(1).set[1].state != PidState::kAcknowledged; ++i) {
    udp.Wait(0.01);
    link.Poll(out);
  }
  EXPECT_EQ(link.pid(1).set[1].state, PidState::kAcknowledged);
  EXPECT_EQ(link.stats(1).pid_retries, 0u);
  link.RequestGains(1);
  serve();
  for (int i = 0; i < 100 && link.pid(1).get.state != PidState::kAcknowledged; ++i) {
    udp.Wait(0.01);
    link.Poll(out);
  }
  ASSERT_EQ(link.pid(1).get.state, PidState::kAcknowledged);
  EXPECT_EQ((*link.pid(1).known[6])[10], 76);
}

NetworkConfig Parse(const std::string& text) {
  return ParseNetworkConfig(ParseJson(text, "net.json"), "net.json");
}

std::string OneRobot(const std::string& address, const std::string& extra = "") {
  return R"({)" + extra + R"("robots": [{"id": 1, "address": )" + address +
         R"(, "report_port": 23010, "command_port": 23110, "debug_port": 23201,
             "debug_robot_port": 23211}]})";
}

TEST(SeedNetworkConfig, HostNamesAreResolvedInTurnWithAClearError) {
  NetworkConfig c = Parse(OneRobot(R"(["no-such-robot.invalid", "localhost", "127.0.0.9"])"));
  EXPECT_FALSE(c.resolved());
  EXPECT_EQ(c.robots[0].address, 0u);
  ResolveHosts(c);
  EXPECT_EQ(c.robots[0].address, kLocalhost);  // localhost, the first that resolves
  c = Parse(OneRobot(R"(["no-such-robot.invalid", "127.0.0.9"])"));
  ResolveHosts(c);
  EXPECT_EQ(c.robots[0].address, 0x7F000009u);
  c = Parse(OneRobot(R"("no-such-robot.invalid")"));
  EXPECT_THROW_MSG(ResolveHosts(c), Error,
                   "net.json: /robots/0/address: none of 'no-such-robot.invalid' resolves to an "
                   "IPv4 address \\(no-such-robot.invalid: .+\\)");
  NetworkConfig offline = c;
  ResolveHosts(offline, /*offline=*/true);
  EXPECT_EQ(offline.robots[0].address, 0x7FFF0001u);
  // A link resolves its own config; the error says where.
  MemoryNetwork net;
  EXPECT_THROW_MSG(RobotLink(c, net), Error, "none of 'no-such-robot.invalid' resolves");
  EXPECT_THROW_MSG(Parse(OneRobot(R"("robot one")")), Error,
                   "net.json: /robots/0/address: 'robot one' is neither a dotted IPv4 address");
  EXPECT_THROW_MSG(Parse(OneRobot(R"([])")), Error,
                   "net.json: /robots/0/address: expected at least one address or host name");
  EXPECT_THROW_MSG(Parse(OneRobot(R"(7)")), Error,
                   "net.json: /robots/0/address: expected a dotted IPv4 address or a host name, "
                   "got number");
}

TEST(SeedNetworkConfig, TheRealRobotsPresetFollowsTheirNamesWithTheirAddressesAsFallbacks) {
  NetworkConfig c =
      LoadNetworkConfig(std::string(PBS_SOURCE_DIR) + "/config/network/lar-real.json");
  ASSERT_EQ(c.robots.size(), 5u);
  for (int n = 1; n <= 5; ++n) {
    const RobotAddress& a = c.robots[static_cast<std::size_t>(n - 1)];
    ASSERT_EQ(a.hosts.size(), 2u);
    EXPECT_EQ(a.hosts[0], "robot" + std::to_string(n));
    EXPECT_EQ(a.hosts[1], "172.16.49.1" + std::to_string(n));
  }
  EXPECT_EQ(c.timing.timeout_s, 3.0);  // their base station's
}

TEST(SeedNetworkConfig, TeamAddressesDefaultToTheLeaguesAndTheSeedsOwn) {
  NetworkConfig c =
      Parse(OneRobot(R"("127.0.0.1")", R"("base_station": {"address": "172.16.49.16"},)"));
  EXPECT_EQ(c.TeamAddresses(),
            (std::vector<std::string>{"224.16.32.49", "172.16.49.0", "172.16.49.1", "127.0.0.1",
                                      "224.16.32.127"}));
  c = Parse(OneRobot(R"("127.0.0.1")"));
  EXPECT_EQ(c.TeamAddresses().front(), "224.16.32.127");
  c = Parse(OneRobot(R"("127.0.0.1")",
                     R"("refbox": {"team_addresses": ["224.16.32.30", "224.16.32.30:1"]},)"));
  EXPECT_EQ(c.TeamAddresses(), (std::vector<std::string>{"224.16.32.30", "224.16.32.30:1"}));
  EXPECT_THROW_MSG(
      LoadNetworkConfig(std::string(PBS_TEST_DATA_DIR) + "/network/bad_team.json"), Error,
      "bad_team.json: /refbox/team_addresses/1: expected a RefBox team address, a dotted IPv4 "
      "address optionally with ':N' \\(like \"224.16.32.49\"\\), got 'team49'");
}

}  // namespace
}  // namespace pbs::link
