#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#include "test_util.h"

namespace pbs::link {
namespace {

std::string Preset(const std::string& name) {
  return std::string(PBS_SOURCE_DIR) + "/config/network/" + name;
}
std::string Bad(const std::string& name) {
  return test::DataPath("network/" + name);
}

TEST(NetworkConfig, LoopbackPresetIsNativeOnLocalhost) {
  const NetworkConfig c = LoadNetworkConfig(Preset("loopback.json"));
  EXPECT_EQ(c.codec, "native");
  EXPECT_EQ(c.base_station, 0x7F000001u);
  EXPECT_EQ(c.refbox, 0x7F000001u);
  EXPECT_EQ(c.refbox_port, 28097);
  ASSERT_EQ(c.robots.size(), 5u);
  for (const RobotAddress& r : c.robots) EXPECT_TRUE(IsLoopback(r.address));
  EXPECT_EQ(c.Find(3)->report_port, 23030);
  EXPECT_EQ(c.Find(6), nullptr);
}

TEST(NetworkConfig, LarRealPresetHasTheSeedTeamsAddressesAndPorts) {
  // Parsed only: nothing in the tests ever sends to these addresses.
  const NetworkConfig c = LoadNetworkConfig(Preset("lar-real.json"));
  EXPECT_EQ(c.codec, "lar-text");
  EXPECT_EQ(FormatIpv4(c.base_station), "172.16.49.16");
  EXPECT_EQ(FormatIpv4(c.refbox), "172.16.1.2");
  EXPECT_EQ(c.refbox_port, 28097);
  ASSERT_EQ(c.robots.size(), 5u);
  NetworkConfig resolved = c;
  ResolveHosts(resolved);  // "robotN" where it resolves, its fixed address where not
  for (int n = 1; n <= 5; ++n) {
    const RobotAddress& r = *c.Find(n);
    EXPECT_EQ(r.hosts, (std::vector<std::string>{"robot" + std::to_string(n),
                                                 "172.16.49.1" + std::to_string(n)}));
    EXPECT_NE(resolved.Find(n)->address, 0u);
    EXPECT_EQ(r.report_port, 21000 + n * 10);
    EXPECT_EQ(r.report_source_port, 21001 + n * 10);
    EXPECT_EQ(r.command_port, 20100 + n * 10);
    EXPECT_EQ(r.command_source_port, 20101 + n * 10);
    EXPECT_EQ(r.debug_port, 30000 + n);
    EXPECT_EQ(r.debug_robot_port, 30010 + n);
  }
}

TEST(NetworkConfig, LarSimPresetUsesTheSimulatorPortsOnLocalhost) {
  const NetworkConfig c = LoadNetworkConfig(Preset("lar-sim.json"));
  EXPECT_EQ(c.codec, "lar-text");
  for (int n = 1; n <= 5; ++n) {
    const RobotAddress& r = *c.Find(n);
    EXPECT_TRUE(IsLoopback(r.address));
    EXPECT_EQ(r.report_port, 22000 + n * 10);
    EXPECT_EQ(r.report_source_port, 22001 + n * 10);
    EXPECT_EQ(r.command_port, 20200 + n * 10);
    EXPECT_EQ(r.command_source_port, 20201 + n * 10);
  }
}

TEST(NetworkConfig, StrictErrorsNameFilePointerAndWhatWasExpected) {
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("typo.json")), Error,
                   "typo.json: /robots/0/comand_port: unknown key 'comand_port' \\(did you mean "
                   "'command_port'\\?\\)");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("bad_address.json")), Error,
                   "bad_address.json: /robots/0/address: '172.16.49.311' is not a dotted IPv4 "
                   "address \\(four numbers 0..255");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("bad_host.json")), Error,
                   "bad_host.json: /robots/0/address/0: 'robot one' is neither a dotted IPv4 "
                   "address \\(like 172.16.49.11\\) nor a host name \\(like robot1\\)");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("port_clash.json")), Error,
                   "port_clash.json: /robots/1/report_port: 127.0.0.1:23010 is already used by "
                   "/robots/0/report_port");
  EXPECT_THROW_MSG(
      LoadNetworkConfig(Bad("bad_codec.json")), Error,
      "bad_codec.json: /codec: unknown codec 'lartext' \\(did you mean 'lar-text'\\?\\)");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("bad_port.json")), Error,
                   "bad_port.json: /robots/0/report_port: expected a port 1..65535, got 70000");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("duplicate_id.json")), Error,
                   "duplicate_id.json: /robots/1/id: robot id 1 is already used by /robots/0/id");
  {
    NetworkConfig unresolvable = LoadNetworkConfig(Bad("unresolvable.json"));
    EXPECT_THROW_MSG(ResolveHosts(unresolvable), Error,
                     "unresolvable.json: /robots/0/address: none of 'no-such-robot.invalid', "
                     "'also-missing.invalid' resolves to an IPv4 address");
  }
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("no_robots.json")), Error,
                   "no_robots.json: /: missing required key 'robots'");
  EXPECT_THROW_MSG(LoadNetworkConfig(Bad("missing.json")), Error, "missing.json: cannot open");
}

// "port_offset" (and --port-offset) moves every port, so a second team or simulator on the same
// machine takes ports of its own; a port the offset moves off 1..65535 is refused by name.
TEST(NetworkConfig, PortOffsetMovesEveryPort) {
  Json j = Json::parse(R"({"refbox": {"port": 28097}, "port_offset": 1000, "robots": [
      {"id": 1, "address": "127.0.0.1", "report_port": 23010, "command_port": 23110,
       "debug_port": 23201, "debug_robot_port": 23211, "vision_port": 23301}]})");
  NetworkConfig c = ParseNetworkConfig(j, "net.json");
  EXPECT_EQ(c.port_offset, 1000);
  EXPECT_EQ(c.refbox_port, 29097);
  const RobotAddress& r = *c.Find(1);
  EXPECT_EQ(r.report_port, 24010);
  EXPECT_EQ(r.command_port, 24110);
  EXPECT_EQ(r.debug_port, 24201);
  EXPECT_EQ(r.debug_robot_port, 24211);
  EXPECT_EQ(r.vision_port, 24301);
  EXPECT_EQ(r.report_source_port, 0) << "0, any port, stays any";
  ApplyPortOffset(c, 500);
  EXPECT_EQ(c.port_offset, 1500);
  EXPECT_EQ(c.Find(1)->report_port, 24510);
  EXPECT_THROW_MSG(ApplyPortOffset(c, 40000), Error,
                   "^port offset 40000 moves the RefBox port 29597 to 69597, outside 1..65535$");
  j["port_offset"] = 42000;
  EXPECT_THROW_MSG(ParseNetworkConfig(j, "net.json"), Error,
                   "^net.json: /port_offset: port offset 42000 moves the RefBox port 28097 to "
                   "70097, outside 1..65535$");
  j["port_offset"] = "1000";
  EXPECT_THROW_MSG(ParseNetworkConfig(j, "net.json"), Error, "^net.json: /port_offset: ");
}

TEST(NetworkConfig, Ipv4Parsing) {
  EXPECT_EQ(ParseIpv4("127.0.0.2"), 0x7F000002u);
  EXPECT_EQ(ParseIpv4("255.255.255.255"), 0xFFFFFFFFu);
  for (const char* bad :
       {"", "1.2.3", "1.2.3.4.5", "256.1.1.1", "1.2.3.x", "01234.1.1.1", " 1.2.3.4"})
    EXPECT_FALSE(ParseIpv4(bad).has_value()) << bad;
  EXPECT_EQ((Endpoint{0x7F000001, 80}).ToString(), "127.0.0.1:80");
}

}  // namespace
}  // namespace pbs::link
