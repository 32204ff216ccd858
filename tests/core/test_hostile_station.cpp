// The station under faults, with real parts: a flood of garbage on a robot's port over loopback
// UDP is logged as counts, not copies (the campaign's flood wrote 134 MB in 61 s), and a full disk
// (a file-size limit) stops the log while the robots keep getting their commands.
#include <signal.h>
#include <sys/resource.h>

#include <chrono>
#include <thread>

#include "link_test_util.h"
#include "pbs/core/error.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/log_stats.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/station.h"
#include "test_util.h"

namespace pbs {
namespace {

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_hostile_station", name);
}

StrategyConfig ShippedConfig() {
  return LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
}

RobotReport ReportOf(int id) {
  RobotReport r;
  r.pose = {-4.0 + 1.5 * id, id % 2 ? 1.0 : -1.0, 0};
  r.ball.seen = true;
  r.ball.relative = {1.0, 0.2};
  r.ball.confidence = 0.9;
  return r;
}

// Robots `ids` on loopback: every port free, the station's and the robots'.
link::NetworkConfig LoopbackConfig(int robots) {
  link::NetworkConfig c;
  c.codec = "native";
  const auto ports = test::FreeUdpPorts(4 * static_cast<std::size_t>(robots));
  for (int id = 1; id <= robots; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = 0x7F000001;
    const std::size_t k = 4 * static_cast<std::size_t>(id - 1);
    a.report_port = ports[k];
    a.command_port = ports[k + 1];
    a.debug_port = ports[k + 2];
    a.debug_robot_port = ports[k + 3];
    c.robots.push_back(a);
  }
  return c;
}

void Pause() {
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
}

TEST(HostileStation, AFloodOfGarbageIsLoggedAsCountsNotCopies) {
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  const link::NetworkConfig config = LoopbackConfig(2);
  link::UdpNetwork station_udp(/*loopback_only=*/true), robot_udp(/*loopback_only=*/true);
  std::vector<std::unique_ptr<link::RobotSide>> robots;
  for (const auto& a : config.robots)
    robots.push_back(std::make_unique<link::RobotSide>(config, a.id, robot_udp));
  StationOptions options;
  options.use_refbox = false;
  options.log_path = Fresh("flood.pbslog");
  std::uint64_t link_drops = 0;
  {
    Station station(options, config, strategy, station_udp);
    const auto attacker = robot_udp.Open({0x7F000001, 0});
    const std::vector<std::uint8_t> junk = test::Bytes("junk, not a report");
    for (int tick = 0; tick < 25; ++tick) {
      for (std::size_t i = 0; i < robots.size(); ++i)
        robots[i]->SendReport(ReportOf(config.robots[i].id));
      for (int k = 0; k < 200; ++k) attacker->SendTo(junk, station.link().report_endpoint(1));
      Pause();
      station.Step();
      for (auto& r : robots) {
        std::vector<RobotCommand> commands;
        r->PollCommands(commands);
      }
    }
    link_drops = station.link().stats(1).drops_total();
  }
  ASSERT_GT(link_drops, 1000u);
  LogReader reader(options.log_path);
  std::uint64_t packets_in = 0, copies = 0, drop_records = 0;
  for (LogRecord r; reader.Next(&r);) {
    if (r.type == LogRecordType::kPacket && r.direction == LogDirection::kIn) {
      ++packets_in;
      copies += r.payload == "junk, not a report";
    }
    drop_records += r.type == LogRecordType::kDrops;
  }
  EXPECT_EQ(copies, 0u);
  EXPECT_LE(packets_in, 50u);  // the genuine reports of two robots, 25 ticks
  EXPECT_GE(drop_records, 1u);
  EXPECT_LE(drop_records, 25u);  // at most one a tick for the flooded robot
  const LogStats stats = ComputeLogStats(reader);
  ASSERT_EQ(stats.robots.size(), 2u);
  EXPECT_EQ(stats.robots[0].dropped, link_drops);  // every drop the link counted, in the log
  EXPECT_EQ(stats.robots[0].dropped_by_reason.size(), 1u);
  EXPECT_EQ(stats.robots[1].dropped, 0u);
}

TEST(HostileStation, AFullDiskStopsTheLogAndTheRobotsKeepTheirCommands) {
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  link::MemoryNetwork net;
  const link::NetworkConfig config = LoopbackConfig(3);
  std::vector<std::unique_ptr<link::RobotSide>> robots;
  for (const auto& a : config.robots)
    robots.push_back(std::make_unique<link::RobotSide>(config, a.id, net));
  StationOptions options;
  options.use_refbox = false;
  options.log_path = Fresh("full.pbslog");
  Station station(options, config, strategy, net);

  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 32 * 1024;  // a handful of ticks' decision records
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  int commanded_ticks = 0;
  for (int tick = 0; tick < 60; ++tick) {
    for (std::size_t i = 0; i < robots.size(); ++i)
      robots[i]->SendReport(ReportOf(config.robots[i].id));
    EXPECT_NO_THROW(station.Step());
    bool all = true;
    for (auto& r : robots) {
      std::vector<RobotCommand> commands;
      r->PollCommands(commands);
      all = all && commands.size() == 1;
    }
    commanded_ticks += all;
  }
  const StationStatus status = station.TakeStatus();
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
  signal(SIGXFSZ, old_handler);

  EXPECT_EQ(commanded_ticks, 60);
  EXPECT_THAT(status.log_error,
              ::testing::MatchesRegex(".*full\\.pbslog: cannot write the log: File too large "
                                      "\\(logging stopped at record [0-9]+\\)"));
  EXPECT_THAT(FormatStatus(status),
              ::testing::HasSubstr("  LOG STOPPED (the match goes on): " + status.log_error));
  EXPECT_EQ(StatusToJson(status)["log"]["error"], status.log_error);
}

}  // namespace
}  // namespace pbs
