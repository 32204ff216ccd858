// The robot link over real UDP sockets on loopback (free ports; nothing leaves the machine: the
// network refuses any destination outside 127.0.0.0/8).
#include <algorithm>
#include <chrono>

#include "core/link_rig.h"
#include "core/link_test_util.h"
#include "pbs/core/error.h"
#include "test_util.h"

namespace pbs::link {
namespace {

constexpr std::uint32_t kLocalhost = 0x7F000001;

/// Polls `link` until `done()` or a deadline (the kernel delivers loopback datagrams within
/// microseconds, so the deadline is only hit when something is wrong).
template <typename Done>
bool PollUntil(RobotLink& link, Network& net, std::vector<RobotReport>& out, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    net.Wait(0.01);
    link.Poll(out);
  }
  return true;
}

class LinkUdpFaults : public ::testing::TestWithParam<const char*> {};

INSTANTIATE_TEST_SUITE_P(Codecs, LinkUdpFaults, ::testing::Values("native", "lar-text"),
                         [](const auto& info) {
                           return std::string(info.param) == "native" ? "native" : "lar_text";
                         });

TEST_P(LinkUdpFaults, FiveRobotsAt25HzThroughLossDuplicationAndReordering) {
  UdpNetwork udp(/*loopback_only=*/true);
  ManualClock clock(10.0);  // simulated 25 Hz: the test runs as fast as the sockets do
  FaultConfig f;
  f.loss = 0.3;
  f.duplicate = 0.3;
  f.reorder = 0.3;
  f.reorder_delay_s = 0.1;  // overtaken by the next two or three reports
  FaultyNetwork faulty(udp, f, 2026, clock.clock());
  NetworkConfig config = test::RigConfig(GetParam(), 5);
  config.timing.rate_window_s = 2;
  test::Rig rig(config, udp, faulty, clock.clock());
  RobotLink& link = *rig.link;

  constexpr int kTicks = 100;
  std::vector<RobotReport> out;
  std::uint64_t sent = 0;
  for (int tick = 0; tick < kTicks; ++tick) {
    for (auto& robot : rig.robots) {
      robot->SendReport(test::SampleReport());
      ++sent;
    }
    // Wait until the fault layer has taken every datagram off the sockets.
    ASSERT_TRUE(PollUntil(link, faulty, out,
                          [&] { return faulty.counts().passed + faulty.counts().lost == sent; }))
        << "tick " << tick;
    clock.Advance(0.04);
    link.Poll(out);
  }
  for (int id = 1; id <= 5; ++id) EXPECT_NEAR(link.stats(id).rate_hz, 25 * 0.7, 6) << id;
  clock.Advance(0.3);  // let the held-back datagrams out
  link.Poll(out);

  const FaultCounts& fc = faulty.counts();
  std::uint64_t received = 0, duplicates = 0, accepted = 0, late = 0, stale = 0, lost = 0;
  for (int id = 1; id <= 5; ++id) {
    const RobotLinkStats s = link.stats(id);
    EXPECT_EQ(s.state, LinkState::kConnected) << id;
    EXPECT_NEAR(s.loss_pct, 30, 15) << id;
    EXPECT_EQ(s.drops_total(), s.drop(DropReason::kDuplicate) + s.drop(DropReason::kStale)) << id;
    received += s.received;
    duplicates += s.drop(DropReason::kDuplicate);
    accepted += s.accepted;
    late += s.late;
    stale += s.drop(DropReason::kStale);
    lost += s.lost;
  }
  EXPECT_EQ(received, fc.passed + fc.duplicated);
  EXPECT_EQ(duplicates, fc.duplicated);        // each copy after the first
  EXPECT_EQ(stale, late);                      // every stale report filled a gap
  EXPECT_EQ(accepted + late, sent - fc.lost);  // every report that survived, once
  EXPECT_GT(stale, 0u);
  // Losses at the very start or end of a robot's run are not visible as gaps.
  EXPECT_LE(lost, fc.lost);
  EXPECT_GE(lost + 15, fc.lost);
}

TEST(LinkUdp, AReportFromAnotherLoopbackAddressIsDroppedAndCounted) {
  UdpNetwork udp(/*loopback_only=*/true);
  test::Rig rig(test::RigConfig("lar-text", 2), udp, udp, SteadyClock());
  RobotLink& link = *rig.link;
  std::vector<std::uint8_t> bytes;
  link.codec().EncodeReport(test::SampleReport(), bytes);
  auto stray = udp.Open(Endpoint{0x7F000002, 0});  // 127.0.0.2 is loopback too
  stray->SendTo(bytes, link.report_endpoint(1));
  std::vector<RobotReport> out;
  ASSERT_TRUE(PollUntil(link, udp, out, [&] { return link.stats(1).received == 1; }));
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(link.stats(1).drop(DropReason::kWrongSender), 1u);
  // The real robot gets through, and its command comes back.
  rig.robot(1).SendReport(test::SampleReport());
  ASSERT_TRUE(PollUntil(link, udp, out, [&] { return !out.empty(); }));
  EXPECT_EQ(out[0].robot_id, 1);
  RobotCommand c;
  c.robot_id = 1;
  c.command.skill_id = sdk::kSkillAttack;
  c.command.args = {1.5, 2.25, 1, 0, 0, 0, 0};
  ASSERT_TRUE(link.Send(c));
  std::vector<RobotCommand> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    udp.Wait(0.01);
    rig.robot(1).PollCommands(got);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command.skill_id, sdk::kSkillAttack);
  EXPECT_NEAR(got[0].command.args[1], 2.25, 1e-9);
}

TEST(LinkUdp, PidAckOverRealSockets) {
  UdpNetwork udp(/*loopback_only=*/true);
  test::Rig rig(test::RigConfig("lar-text", 1), udp, udp, SteadyClock());
  RobotLink& link = *rig.link;
  ASSERT_TRUE(link.SetGains(1, 7, SkillGains{0.5, 0.25}));
  std::vector<RobotReport> out;
  ASSERT_TRUE(PollUntil(link, udp, out, [&] {
    rig.robot(1).ServicePid();
    return link.pid(1).set[6].state == PidState::kAcknowledged;
  }));
  EXPECT_EQ(rig.robot(1).gains()[6][1], 0.25);
}

TEST(LinkUdp, BindingAPortInUseNamesIt) {
  UdpNetwork udp(/*loopback_only=*/true);
  auto a = udp.Open(Endpoint{kLocalhost, 0});
  EXPECT_THROW_MSG(udp.Open(a->local()), Error,
                   "cannot bind UDP 127.0.0.1:" + std::to_string(a->local().port) + ": ");
}

TEST(LinkUdp, LoopbackOnlyRefusesOtherDestinations) {
  UdpNetwork udp(/*loopback_only=*/true);
  auto a = udp.Open(Endpoint{kLocalhost, 0});
  EXPECT_THROW_MSG(
      a->SendTo(std::vector<std::uint8_t>{1}, Endpoint{*ParseIpv4("172.16.49.11"), 20110}), Error,
      "refusing to send to 172.16.49.11:20110: this network is loopback only");
}

// A station sleeps in Wait until its next tick is due: to the microsecond, not in whole
// milliseconds rounded up (poll's), which started every tick up to 1 ms late. The least of a few
// waits, so that a preempted one does not decide.
TEST(LinkUdp, WaitWithNothingToReadReturnsAtItsTimeoutToTheMicrosecond) {
  UdpNetwork udp(/*loopback_only=*/true);
  auto a = udp.Open(Endpoint{kLocalhost, 0});
  double least_s = 1;
  for (int i = 0; i < 8; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(udp.Wait(0.0002));
    least_s = std::min(
        least_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_GE(least_s, 0.0002);
  EXPECT_LT(least_s, 0.0008);  // poll(2) waited at least 1 ms
}

}  // namespace
}  // namespace pbs::link
