// The network config's vision keys (docs/network.md): where each robot serves its cameras.
// Optional and additive: a config without them is as before.
#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#include "test_util.h"

namespace pbs::link {
namespace {

// One robot's entry with `extra` keys appended, as a whole config.
NetworkConfig WithRobots(const std::string& robots) {
  return ParseNetworkConfig(ParseJson("{\"robots\": [" + robots + "]}", "net.json"), "net.json");
}
std::string Robot(int id, const std::string& extra) {
  return "{\"id\": " + std::to_string(id) + ", \"address\": \"10.0.0." + std::to_string(id) +
         "\", \"report_port\": " + std::to_string(21000 + id) +
         ", \"command_port\": 22000, \"debug_port\": " + std::to_string(23000 + id) +
         ", \"debug_robot_port\": 24000" + extra + "}";
}

TEST(NetworkVision, TheLoopbackPresetServesEachRobotsCamerasOnItsOwnPort) {
  const NetworkConfig c =
      LoadNetworkConfig(std::string(PBS_SOURCE_DIR) + "/config/network/loopback.json");
  for (int id = 1; id <= 5; ++id) {
    EXPECT_EQ(c.Find(id)->vision_port, 23300 + id);
    EXPECT_EQ(FormatIpv4(c.Find(id)->vision_address), "127.0.0.1");
  }
}

TEST(NetworkVision, AbsentMeansNoVisionAndTheAddressDefaultsToTheRobots) {
  NetworkConfig c = WithRobots(Robot(1, "") + "," + Robot(2, ", \"vision_port\": 50051"));
  EXPECT_EQ(c.Find(1)->vision_port, 0);
  EXPECT_EQ(c.Find(2)->vision_port, 50051);
  EXPECT_EQ(FormatIpv4(c.Find(2)->vision_address), "10.0.0.2");
  c = WithRobots(Robot(3, ", \"vision_address\": \"10.0.1.3\", \"vision_port\": 50051"));
  EXPECT_EQ(FormatIpv4(c.Find(3)->vision_address), "10.0.1.3");
}

TEST(NetworkVision, BadVisionKeysNameTheFilePointerAndWhatWasExpected) {
  EXPECT_THROW_MSG(WithRobots(Robot(1, ", \"vision_port\": 0")), Error,
                   "^net.json: /robots/0/vision_port: expected a port 1..65535, got 0$");
  EXPECT_THROW_MSG(WithRobots(Robot(1, ", \"vision_port\": 70000")), Error,
                   "^net.json: /robots/0/vision_port: expected a port 1..65535, got 70000$");
  EXPECT_THROW_MSG(
      WithRobots(Robot(1, ", \"vision_address\": \"robot1.local\", \"vision_port\": 1")), Error,
      "^net.json: /robots/0/vision_address: 'robot1.local' is not a dotted IPv4 "
      "address");
  EXPECT_THROW_MSG(WithRobots(Robot(1, ", \"vision_address\": \"10.0.0.9\"")), Error,
                   "^net.json: /robots/0/vision_address: given without a vision_port$");
  EXPECT_THROW_MSG(WithRobots(Robot(1, ", \"vision_prot\": 50051")), Error,
                   "^net.json: /robots/0/vision_prot: unknown key 'vision_prot' \\(did you mean "
                   "'vision_port'\\?\\)");
  // Two robots cannot serve on one address and port; the same port on two hosts is fine.
  EXPECT_THROW_MSG(
      WithRobots(Robot(1, ", \"vision_address\": \"10.0.0.7\", \"vision_port\": 50051") + "," +
                 Robot(2, ", \"vision_address\": \"10.0.0.7\", \"vision_port\": 50051")),
      Error,
      "^net.json: /robots/1/vision_port: 10.0.0.7:50051 is already used by "
      "/robots/0/vision_port$");
  EXPECT_NO_THROW(WithRobots(Robot(1, ", \"vision_port\": 50051") + "," +
                             Robot(2, ", \"vision_port\": 50051")));
}

}  // namespace
}  // namespace pbs::link
