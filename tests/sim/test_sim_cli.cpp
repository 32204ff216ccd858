// `pbs sim` as its own process: a fake base station (the real RobotLink over loopback UDP and
// the real RefBox client over TCP) drives the simulated robots in both codecs.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/client.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

/// A network config on ports of its own (so parallel tests do not collide).
std::string WriteNetwork(const std::string& codec, int base_port, int refbox_port) {
  Json robots = Json::array();
  for (int id = 1; id <= 5; ++id)
    robots.push_back({{"id", id},
                      {"address", "127.0.0.1"},
                      {"report_port", base_port + id},
                      {"command_port", base_port + 10 + id},
                      {"debug_port", base_port + 20 + id},
                      {"debug_robot_port", base_port + 30 + id}});
  const Json j = {{"codec", codec},
                  {"base_station", {{"address", "127.0.0.1"}}},
                  {"refbox", {{"address", "127.0.0.1"}, {"port", refbox_port}}},
                  {"robots", robots}};
  const fs::path path = fs::path(::testing::TempDir()) / ("sim_net_" + codec + ".json");
  std::ofstream(path) << j.dump(2);
  return path.string();
}

class SimCli : public ::testing::TestWithParam<const char*> {};

TEST_P(SimCli, ServesAFakeBaseStationOverLoopbackUdpAndTheRefboxOverTcp) {
  const std::string codec = GetParam();
  const int base = codec == "native" ? 25100 : 25200;
  const int refbox_port = codec == "native" ? 28191 : 28192;
  const std::string net_path = WriteNetwork(codec, base, refbox_port);
  const link::NetworkConfig net = link::LoadNetworkConfig(net_path);
  link::UdpNetwork udp(/*loopback_only=*/true);
  link::RobotLink station(net, udp);

  const std::string cmd = std::string(PBS_BUILD_BIN_DIR) +
                          "/pbs sim --duration 4 --referee --json --network " + net_path +
                          " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  refbox::ClientOptions co;
  co.port = static_cast<std::uint16_t>(refbox_port);
  co.reconnect_initial_s = 0.05;
  co.reconnect_max_s = 0.1;
  refbox::Client client(co);
  client.Start();

  std::vector<RobotReport> reports;
  std::array<int, 6> per_robot{};
  double last_y3 = -100;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(4500)) {
    udp.Wait(0.04);
    reports.clear();
    station.Poll(reports);
    for (const RobotReport& r : reports) {
      ++per_robot[static_cast<std::size_t>(r.robot_id)];
      if (r.robot_id == 3) last_y3 = r.pose.y;
    }
    RobotCommand c;
    c.robot_id = 3;
    c.command = {sdk::kSkillMove, {-5.5, -2, 1, 0, 0, 0, 0}};
    station.Send(c);
  }
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  client.Stop();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  const Json j = Json::parse(out);
  EXPECT_EQ(j["codec"], codec);
  EXPECT_GT(j["commands_received"].get<int>(), 20);
  EXPECT_EQ(j["undecodable_received"], 0);
  EXPECT_GE(j["refbox_commands_sent"].get<int>(), 3);
  for (int id = 1; id <= 5; ++id) EXPECT_GT(per_robot[static_cast<std::size_t>(id)], 40) << id;
  // Robot 3 went where the station sent it (1 m from where the second half put it back).
  EXPECT_NEAR(last_y3, -2, 0.3);
  bool refbox_heard = false;
  for (const refbox::RefboxEvent& e : client.TakeEvents())
    refbox_heard = refbox_heard || !e.raw.empty();
  EXPECT_TRUE(refbox_heard);  // the referee's commands came over TCP
}

INSTANTIATE_TEST_SUITE_P(Codecs, SimCli, ::testing::Values("native", "lar-text"));

TEST(SimCliFlags, BadFlagsExitTwo) {
  const std::string bin = std::string(PBS_BUILD_BIN_DIR) + "/pbs";
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " sim --opponent pbs 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " sim --seeed 1 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " sim --help >/dev/null").c_str())), 0);
}

// Two simulators on one machine, each with its base station, on the loopback preset's ports moved
// by --port-offset: nothing collides, and each prints its closing summary (the score, the link).
TEST(SimCliFlags, PortOffsetsLetTwoSimulatorsAndStationsShareAMachine) {
  const std::string bin = std::string(PBS_BUILD_BIN_DIR) + "/pbs ";
  const std::string dir = ::testing::TempDir();
  std::vector<std::string> outs;
  std::vector<FILE*> pipes;
  for (int offset : {4000, 4500}) {
    const std::string o = std::to_string(offset);
    const std::string sim_out = dir + "/offset_sim_" + o + ".txt";
    const std::string station_out = dir + "/offset_station_" + o + ".txt";
    outs.push_back(sim_out);
    outs.push_back(station_out);
    pipes.push_back(popen(
        (bin + "sim --duration 3 --port-offset " + o + " >" + sim_out + " 2>&1; echo $?").c_str(),
        "r"));
    pipes.push_back(popen((bin + "station --duration 2.5 --no-refbox --no-log --loopback-only " +
                           "--port-offset " + o + " >" + station_out + " 2>&1; echo $?")
                              .c_str(),
                          "r"));
  }
  for (FILE* p : pipes) {
    ASSERT_NE(p, nullptr);
    char status[16] = {0};
    ASSERT_NE(std::fgets(status, sizeof status, p), nullptr);
    pclose(p);
    EXPECT_STREQ(status, "0\n");
  }
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (std::size_t i = 0; i < outs.size(); i += 2) {
    const std::string sim = slurp(outs[i]), station = slurp(outs[i + 1]);
    EXPECT_THAT(sim, ::testing::ContainsRegex("pbs sim: score [0-9]+ : [0-9]+ \\(ours : "
                                              "ball-chaser\\)\n"))
        << sim;
    EXPECT_THAT(sim, ::testing::Not(::testing::HasSubstr("cannot bind"))) << sim;
    EXPECT_THAT(station, ::testing::HasSubstr(i == 0 ? "(ports +4000)" : "(ports +4500)"));
    EXPECT_THAT(station,
                ::testing::ContainsRegex("pbs station: stopped after [0-9.]+ s, [0-9]+ "
                                         "ticks \\([0-9]+ late, started at most [0-9.]+ ms "
                                         "after their time\\); score 0 : 0"))
        << station;
    EXPECT_THAT(station, ::testing::HasSubstr("  robot 1: connected, ")) << station;
    EXPECT_THAT(station, ::testing::HasSubstr("  log: none\n")) << station;
  }
  EXPECT_EQ(WEXITSTATUS(std::system((bin + "sim --port-offset 60000 2>/dev/null").c_str())), 2);
}

}  // namespace
}  // namespace pbs
