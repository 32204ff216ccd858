// The robot link under attack, on real UDP sockets over loopback: a flood of garbage on one
// robot's report port (10,000 datagrams a second, from another address and from the robot's own)
// must not cut that robot off, and a forged report with the robot's address and a sequence
// number 2^31 - 1 ahead must not be believed nor bend the loss figures.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

#include "core/link_rig.h"
#include "core/link_test_util.h"
#include "pbs/core/link/robot_link.h"
#include "test_util.h"

namespace pbs::link {
namespace {

using Steady = std::chrono::steady_clock;

std::string Describe(const RobotLinkStats& s) {
  std::string out = "received " + std::to_string(s.received) + ", accepted " +
                    std::to_string(s.accepted) + ", lost " + std::to_string(s.times_lost) +
                    " times, most in one drain " + std::to_string(s.max_burst) + ", drops:";
  for (std::size_t i = 1; i < s.drops.size(); ++i)
    if (s.drops[i])
      out += std::string(" ") + DropReasonName(static_cast<DropReason>(i)) + " " +
             std::to_string(s.drops[i]);
  return out;
}

struct FloodResult {
  int ticks = 0;
  int reports_sent = 0;
  int ticks_connected = 0;  ///< ticks after the first report at which robot 1 was connected
  int ticks_after_first = 0;
  std::size_t commands_received = 0;
  std::uint64_t garbage_sent = 0;
  RobotLinkStats stats;
};

/// Robot 1 reports at 25 Hz and the base station ticks at 25 Hz for `seconds`, while a flooder
/// sends 10 garbage datagrams every millisecond to robot 1's report port. With `drain` the base
/// station reads its sockets while it waits for the next tick, as pbs::Station does.
FloodResult Flood(double seconds, bool drain, int receive_buffer_bytes) {
  NetworkConfig config = test::RigConfig("native", 2);
  UdpNetwork station_udp(/*loopback_only=*/true, receive_buffer_bytes);
  UdpNetwork robot_udp(/*loopback_only=*/true);
  test::Rig rig(config, robot_udp, station_udp, SteadyClock());
  const Endpoint target = rig.link->report_endpoint(1);

  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> garbage{0};
  std::thread flooder([&] {
    UdpNetwork udp(/*loopback_only=*/true);
    auto stranger = udp.Open({0x7F000002, 0});  // anywhere on the network
    auto spoofer = udp.Open({0x7F000001, 0});   // the robot's own address
    std::mt19937 rng(7);
    std::vector<std::uint8_t> junk(120);
    auto next = Steady::now();
    while (!stop) {
      for (int i = 0; i < 10; ++i) {
        for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
        (i % 2 ? spoofer : stranger)->SendTo(junk, target);
        ++garbage;
      }
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
    }
  });

  FloodResult r;
  std::vector<RobotReport> reports;
  std::vector<RobotCommand> commands;
  const auto start = Steady::now();
  auto next_tick = start;
  bool first_sent = false;
  // The robot's clock is not the base station's: its report comes 30 ms into the station's
  // 40 ms period, when 300 datagrams of flood have arrived since the last tick.
  auto wait_until = [&](Steady::time_point t) {
    while (Steady::now() < t) {
      const double left = std::chrono::duration<double>(t - Steady::now()).count();
      if (drain)
        rig.link->WaitAndDrain(std::min(left, 0.01));
      else
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, left)));
    }
  };
  while (Steady::now() - start < std::chrono::duration<double>(seconds)) {
    wait_until(next_tick + std::chrono::milliseconds(30));
    rig.robot(1).SendReport(test::SampleReport(1));
    ++r.reports_sent;
    first_sent = true;
    next_tick += std::chrono::milliseconds(40);
    wait_until(next_tick);
    reports.clear();
    rig.link->Poll(reports);
    ++r.ticks;
    if (first_sent && r.ticks > 1) {
      ++r.ticks_after_first;
      if (rig.link->stats(1).state == LinkState::kConnected) ++r.ticks_connected;
    }
    RobotCommand c;
    c.robot_id = 1;
    c.command.skill_id = sdk::kSkillStop;
    rig.link->Send(c);
    commands.clear();
    r.commands_received += rig.robot(1).PollCommands(commands);
  }
  stop = true;
  flooder.join();
  r.garbage_sent = garbage;
  r.stats = rig.link->stats(1);
  return r;
}

TEST(LinkFlood, ARobotStaysInTheWorldUnderTenThousandGarbageDatagramsASecond) {
  // The system's default receive buffer: draining between ticks is what saves the robot.
  const FloodResult r = Flood(3.0, /*drain=*/true, /*receive_buffer_bytes=*/0);
  ASSERT_GT(r.garbage_sent, 15000u);  // the flood ran (>= 5,000/s even on a busy machine)
  EXPECT_EQ(r.ticks_connected, r.ticks_after_first) << Describe(r.stats);
  EXPECT_EQ(r.stats.times_lost, 0u);
  EXPECT_GE(r.stats.accepted, static_cast<std::uint64_t>(r.reports_sent * 9 / 10));
  EXPECT_GE(r.commands_received, static_cast<std::size_t>(r.ticks * 9 / 10));
  // Every garbage datagram that was read is counted, by reason.
  EXPECT_GT(r.stats.drop(DropReason::kWrongSender), 5000u);
  EXPECT_GT(r.stats.drop(DropReason::kBadMagic) + r.stats.drop(DropReason::kTruncated) +
                r.stats.drop(DropReason::kBadVersion) + r.stats.drop(DropReason::kBadChecksum),
            5000u);
}

TEST(LinkFlood, ALargeReceiveBufferAloneHoldsATickOfTheFlood) {
  UdpNetwork probe(/*loopback_only=*/true);
  auto s = probe.Open({0x7F000001, 0});
  if (probe.granted_receive_buffer_bytes() < 1000000)
    GTEST_SKIP() << "net.core.rmem_max grants only " << probe.granted_receive_buffer_bytes()
                 << " bytes here; see docs/network.md";
  const FloodResult r = Flood(2.0, /*drain=*/false, UdpNetwork::kReceiveBufferBytes);
  EXPECT_GE(r.stats.accepted, static_cast<std::uint64_t>(r.reports_sent * 9 / 10))
      << Describe(r.stats);
  EXPECT_EQ(r.stats.times_lost, 0u);
}

// The figures of docs/network.md (not run by CTest): each combination of draining and buffer,
// 3 s of flood. build/bin/pbs_unit_tests --gtest_also_run_disabled_tests
//   --gtest_filter=LinkFlood.DISABLED_Figures
TEST(LinkFlood, DISABLED_Figures) {
  for (bool drain : {false, true})
    for (int buffer : {0, UdpNetwork::kReceiveBufferBytes}) {
      UdpNetwork probe(/*loopback_only=*/true, buffer);
      auto s = probe.Open({0x7F000001, 0});
      const FloodResult r = Flood(3.0, drain, buffer);
      std::printf(
          "drain %-3s buffer %7d B: garbage %6llu, reports %3d sent %3llu accepted, connected "
          "%3d of %3d ticks, lost %llu times (%.2f s), commands %3zu of %3d, most in one drain "
          "%llu\n",
          drain ? "yes" : "no", probe.granted_receive_buffer_bytes(),
          static_cast<unsigned long long>(r.garbage_sent), r.reports_sent,
          static_cast<unsigned long long>(r.stats.accepted), r.ticks_connected, r.ticks_after_first,
          static_cast<unsigned long long>(r.stats.times_lost), r.stats.lost_s, r.commands_received,
          r.ticks, static_cast<unsigned long long>(r.stats.max_burst));
    }
}

TEST(LinkForgery, AForgedJumpOfTwoToTheThirtyOneIsNotBelieved) {
  // loopback.json's robots do not name their source port: anyone on the robot's address can
  // send as it. The forger sends one report with the robot's next number + 2^31 - 1.
  NetworkConfig config = test::RigConfig("native", 1);
  UdpNetwork udp(/*loopback_only=*/true);
  test::Rig rig(config, udp, udp, SteadyClock());
  std::vector<RobotReport> reports;
  auto settle = [] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); };
  for (int i = 0; i < 5; ++i) rig.robot(1).SendReport(test::SampleReport(1));
  settle();
  rig.link->Poll(reports);
  ASSERT_EQ(reports.size(), 1u);
  const std::uint32_t genuine = reports[0].sequence;

  auto forger = udp.Open({0x7F000001, 0});
  RobotReport forged = test::SampleReport(1, genuine + 0x7FFFFFFFu);
  forged.pose = {8.0, 5.0, 0};
  std::vector<std::uint8_t> bytes;
  rig.link->codec().EncodeReport(forged, bytes);
  forger->SendTo(bytes, rig.link->report_endpoint(1));
  settle();
  for (int i = 0; i < 26; ++i) {
    rig.robot(1).SendReport(test::SampleReport(1));
    settle();
    reports.clear();
    rig.link->Poll(reports);
    ASSERT_EQ(reports.size(), 1u) << "genuine report " << i << " dropped";
    EXPECT_NEAR(reports[0].pose.x, -4.203, 1e-9) << "the forged pose reached the strategy";
  }
  const RobotLinkStats s = rig.link->stats(1);
  EXPECT_EQ(s.drop(DropReason::kJump), 1u);
  EXPECT_EQ(s.drop(DropReason::kStale), 0u);
  EXPECT_EQ(s.lost, 0u);
  EXPECT_EQ(s.loss_pct, 0.0);
  EXPECT_EQ(s.accepted, 31u);
}

}  // namespace
}  // namespace pbs::link
