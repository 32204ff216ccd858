#include <cstring>
#include <limits>
#include "core/link_rig.h"
#include "core/link_test_util.h"
#include "core/src/link/wire.h"

#include "pbs/core/error.h"
#include "pbs/core/link/robot_link.h"
#include "test_util.h"

namespace pbs::link {
namespace {

using test::Bytes;

constexpr std::uint32_t kLocalhost = 0x7F000001;
constexpr std::uint32_t kStray = 0x7F000002;  // 127.0.0.2

class Link : public ::testing::TestWithParam<const char*>, protected test::MemoryRig {
 protected:
  void Build(int robots = 2, LinkTiming timing = {}) {
    NetworkConfig c = test::RigConfig(GetParam(), robots);
    c.timing = timing;
    Wire(c);
  }
  /// Sends robot `id`'s report with a chosen sequence number from `from` (raw socket).
  void SendRaw(int id, std::uint32_t sequence, std::uint32_t from = kLocalhost) {
    RobotReport r = test::SampleReport(id, sequence);
    std::vector<std::uint8_t> b;
    link().codec().EncodeReport(r, b);
    SendBytes(id, b, from);
  }
};

INSTANTIATE_TEST_SUITE_P(Codecs, Link, ::testing::Values("native", "lar-text"),
                         [](const auto& info) {
                           return std::string(info.param) == "native" ? "native" : "lar_text";
                         });

TEST_P(Link, ReportsArriveStampedAndTheRobotGoesFromNeverSeenToConnectedToLost) {
  Build();
  EXPECT_EQ(link().stats(1).state, LinkState::kNeverSeen);
  rig->robot(1).SendReport(test::SampleReport());
  const auto reports = Poll();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].robot_id, 1);
  EXPECT_EQ(reports[0].time_s, 100.0);
  EXPECT_NEAR(reports[0].pose.x, -4.203, 1e-9);
  RobotLinkStats s = link().stats(1);
  EXPECT_EQ(s.state, LinkState::kConnected);
  EXPECT_EQ(s.accepted, 1u);
  EXPECT_EQ(s.age_s, 0);
  clock.Advance(0.9);
  EXPECT_EQ(link().stats(1).state, LinkState::kConnected);
  EXPECT_NEAR(link().stats(1).age_s, 0.9, 1e-9);
  clock.Advance(0.2);
  EXPECT_EQ(link().stats(1).state, LinkState::kLost);
  EXPECT_EQ(link().stats(2).state, LinkState::kNeverSeen);
}

TEST_P(Link, NewestWinsWithinOnePoll) {
  Build();
  for (int i = 0; i < 3; ++i) rig->robot(2).SendReport(test::SampleReport());
  const auto reports = Poll();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].robot_id, 2);
  EXPECT_EQ(reports[0].sequence, 3u);
  EXPECT_EQ(link().stats(2).accepted, 3u);
  EXPECT_EQ(link().stats(2).superseded, 2u);
}

TEST_P(Link, DuplicatesStaleAndLossFromSequenceNumbers) {
  Build();
  for (std::uint32_t seq : {1, 2, 2, 5, 3, 3, 6}) SendRaw(1, seq);
  const auto reports = Poll();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].sequence, 6u);
  const RobotLinkStats s = link().stats(1);
  EXPECT_EQ(s.received, 7u);
  EXPECT_EQ(s.accepted, 4u);                      // 1, 2, 5, 6
  EXPECT_EQ(s.drop(DropReason::kDuplicate), 2u);  // the second 2 and the second 3
  EXPECT_EQ(s.drop(DropReason::kStale), 1u);      // 3 after 5
  EXPECT_EQ(s.late, 1u);
  EXPECT_EQ(s.lost, 1u);  // 4 never came
  EXPECT_NEAR(s.loss_pct, 100.0 / 6, 1e-9);
}

TEST_P(Link, SequenceNumbersWrapAround) {
  Build();
  const bool lar = std::string(GetParam()) == "lar-text";
  const std::uint32_t top = lar ? 127 : 0xFFFFFFFF;
  for (std::uint32_t seq : {top - 1, top, 0u, 1u}) SendRaw(1, seq);
  SendRaw(1, top);  // reordered from before the wrap
  EXPECT_EQ(Poll().at(0).sequence, 1u);
  const RobotLinkStats s = link().stats(1);
  EXPECT_EQ(s.accepted, 4u);
  EXPECT_EQ(s.lost, 0u);
  EXPECT_EQ(s.drop(DropReason::kDuplicate), 1u);
}

TEST_P(Link, ALostRobotIsResynchronisedOnItsNextReport) {
  Build();
  SendRaw(1, 50);
  Poll();
  clock.Advance(2.0);  // lost; it restarted and counts from 1 again
  SendRaw(1, 1);
  ASSERT_EQ(Poll().size(), 1u);
  EXPECT_EQ(link().stats(1).accepted, 2u);
  EXPECT_EQ(link().stats(1).lost, 0u);
}

TEST_P(Link, StraySendersAreDroppedAndCounted) {
  Build();
  SendRaw(1, 1, kStray);
  EXPECT_TRUE(Poll().empty());
  EXPECT_EQ(link().stats(1).drop(DropReason::kWrongSender), 1u);
  EXPECT_EQ(link().stats(1).state, LinkState::kNeverSeen);
  EXPECT_THAT(link().FormatStats(), ::testing::HasSubstr("robot 1: never_seen"));
  EXPECT_THAT(link().FormatStats(), ::testing::HasSubstr("dropped: wrong_sender 1"));
}

TEST_P(Link, AFloodIsReadAtMostABudgetATickAndSaysSo) {
  Build(1);
  const std::vector<std::uint8_t> garbage(40, 0xAB);
  for (std::size_t i = 0; i < RobotLink::kDrainBudget + 10; ++i) SendBytes(1, garbage);
  Poll();
  RobotLinkStats s = link().stats(1);
  EXPECT_EQ(s.received, RobotLink::kDrainBudget) << "the rest waits for the next tick";
  EXPECT_EQ(s.budget_hits, 1u);
  EXPECT_EQ(s.max_burst, RobotLink::kDrainBudget);
  EXPECT_THAT(link().FormatStats(),
              ::testing::HasSubstr(", 1 drains cut at 1024 datagrams (a flood)"));
  Poll();
  s = link().stats(1);
  EXPECT_EQ(s.received, RobotLink::kDrainBudget + 10);
  EXPECT_EQ(s.budget_hits, 1u);
}

TEST_P(Link, ASourcePortIsCheckedWhenConfigured) {
  NetworkConfig c = test::RigConfig(GetParam(), 1);
  c.robots[0].report_source_port = 40001;
  Wire(c);
  SendRaw(1, 1);  // from a free port, not 40001
  EXPECT_TRUE(Poll().empty());
  EXPECT_EQ(link().stats(1).drop(DropReason::kWrongSender), 1u);
  rig->robot(1).SendReport(test::SampleReport());  // the robot's socket is bound to 40001
  EXPECT_EQ(Poll().size(), 1u);
}

TEST_P(Link, DiagnosticsLeftOutAreCarriedOver) {
  Build();
  rig->robot(1).SendReport(test::SampleReport());
  Poll();
  RobotReport light = test::SampleReport();
  light.has_diagnostics = false;
  light.diagnostics = Diagnostics{};
  rig->robot(1).SendReport(light);
  const auto reports = Poll();
  ASSERT_EQ(reports.size(), 1u);
  if (std::string(GetParam()) == "native") {  // it may leave them out: the last ones stay
    EXPECT_FALSE(reports[0].has_diagnostics);
    EXPECT_EQ(reports[0].diagnostics.commit, "a1b2c3d");
    EXPECT_EQ(reports[0].diagnostics.battery12_pct, 23.5);
  } else {  // lar-text always carries them: these are the new ones
    EXPECT_TRUE(reports[0].has_diagnostics);
    EXPECT_EQ(reports[0].diagnostics.commit, "0000000");
  }
}

TEST_P(Link, ARobotMaySendItsDiagnosticsLessOften) {
  Build();
  rig->robot(1).set_diagnostics_every(5);
  std::vector<bool> carried;
  for (int i = 0; i < 10; ++i) {
    rig->robot(1).SendReport(test::SampleReport());
    const auto reports = Poll();
    ASSERT_EQ(reports.size(), 1u);
    carried.push_back(reports[0].has_diagnostics);
    EXPECT_EQ(reports[0].diagnostics.commit, "a1b2c3d");  // always there for the strategy
  }
  const bool native = std::string(GetParam()) == "native";
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(carried[static_cast<std::size_t>(i)], !native || i % 5 == 0) << i;
}

TEST_P(Link, PacketRateOverTheSlidingWindow) {
  Build();
  for (int i = 0; i < 50; ++i) {  // 2 s at 25 Hz
    rig->robot(1).SendReport(test::SampleReport());
    Poll();
    clock.Advance(0.04);
  }
  EXPECT_NEAR(link().stats(1).rate_hz, 25, 1.01);
  clock.Advance(0.5);
  EXPECT_NEAR(link().stats(1).rate_hz, 12.5, 1.01);
}

TEST_P(Link, CommsQualityAsTheSeedComputesIt) {
  Build();
  // Ids 1..127 with every fourth missing, then the wrap: the seed marks what came.
  int marked = 0;
  for (std::uint32_t id = 1; id < 128; ++id) {
    if (id % 4 == 0) continue;
    SendRaw(1, id);
    ++marked;
    Poll();
  }
  EXPECT_LT(link().stats(1).comms_quality_pct, 0);            // no round closed yet
  SendRaw(1, std::string(GetParam()) == "native" ? 128 : 0);  // native: 128 is 0 mod 128
  Poll();
  EXPECT_NEAR(link().stats(1).comms_quality_pct, marked / 128.0 * 100.0, 1e-9);
}

TEST_P(Link, CommandsReachTheRobot) {
  Build();
  RobotCommand c;
  c.robot_id = 2;
  c.command.skill_id = sdk::kSkillMove;
  c.command.args = {3.5, -1.2, 1, 0.2, 0.3, 0, 0};
  c.side = 1;
  ASSERT_TRUE(link().Send(c));
  std::vector<RobotCommand> got;
  EXPECT_EQ(rig->robot(2).PollCommands(got), 1u);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command.skill_id, sdk::kSkillMove);
  EXPECT_NEAR(got[0].command.args[0], 3.5, 1e-9);
  EXPECT_NEAR(got[0].command.args[1], -1.2, 1e-9);
  EXPECT_EQ(got[0].side, 1);
  EXPECT_EQ(rig->robot(1).PollCommands(got), 0u);
  EXPECT_EQ(link().stats(2).commands_sent, 1u);

  c.command.args[0] = std::nan("");
  EXPECT_FALSE(link().Send(c));
  EXPECT_EQ(link().stats(2).commands_refused, 1u);
  c.robot_id = 9;
  EXPECT_THROW_MSG(link().Send(c), Error, "no robot 9 in the network config");
}

TEST_P(Link, EveryDecodeRejectionIsCountedPerRobotAndReason) {
  Build();
  const bool lar = std::string(GetParam()) == "lar-text";
  std::vector<std::pair<std::vector<std::uint8_t>, DropReason>> bad;
  if (lar) {
    bad = {{Bytes(""), DropReason::kTruncated},
           {std::vector<std::uint8_t>(1025, '['), DropReason::kOversized},
           {Bytes("[1]x"), DropReason::kMalformed},
           {Bytes("[a,0,0,0,0,3];[[0,0,0,0,0,0],];[];[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0];[0,0,0,0,0,"
                  "0,0000000,1,0]"),
            DropReason::kNotANumber},
           {Bytes("[0,0,0,0,0,3];[[0,nan,0,0,0,0],];[];[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0];[0,0,0,0,"
                  "0,0,0000000,1,0]"),
            DropReason::kNotFinite},
           {Bytes("[0,0,0,0,0,3];[[0,100000,0,0,0,0],];[];[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0];[0,0,0,"
                  "0,0,0,0000000,1,0]"),
            DropReason::kOutOfRange}};
  } else {
    std::vector<std::uint8_t> good;
    link().codec().EncodeReport(test::SampleReport(1, 1), good);
    auto magic = good, version = good, checksum = good, type = good;
    magic[0] = 0;
    version[2] = 9;
    checksum[20] ^= 1;
    std::vector<std::uint8_t> cmd;
    link().codec().EncodeCommand(RobotCommand{1, 1, {}, 0, 0}, cmd);
    std::vector<std::uint8_t> other_robot;
    link().codec().EncodeReport(test::SampleReport(2, 1), other_robot);
    auto reseal = [](std::vector<std::uint8_t> b) {
      b.resize(b.size() - 4);
      const std::uint32_t crc = wire::Crc32(b);
      for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
      return b;
    };
    auto trailing = good, count = good;
    trailing.insert(trailing.end() - 4, 0);
    count[9 + 13] = 40;  // 40 teammates
    bad = {{{}, DropReason::kTruncated},
           {reseal(trailing), DropReason::kMalformed},
           {reseal(count), DropReason::kOutOfRange},
           {std::vector<std::uint8_t>(600, 'P'), DropReason::kOversized},
           {magic, DropReason::kBadMagic},
           {version, DropReason::kBadVersion},
           {checksum, DropReason::kBadChecksum},
           {cmd, DropReason::kBadType},
           {other_robot, DropReason::kWrongRobot}};
  }
  for (const auto& [bytes, reason] : bad) {
    const std::uint64_t before = link().stats(1).drop(reason);
    SendBytes(1, bytes);
    EXPECT_TRUE(Poll().empty()) << DropReasonName(reason);
    EXPECT_EQ(link().stats(1).drop(reason), before + 1) << DropReasonName(reason);
  }
  EXPECT_EQ(link().stats(1).drops_total(), bad.size());
  EXPECT_EQ(link().stats(2).drops_total(), 0u);
  EXPECT_EQ(link().stats(1).accepted, 0u);
}

TEST_P(Link, PidSetIsAcknowledgedAndIdenticalGainsSendNothing) {
  Build();
  const SkillGains g = {1, 0.5, 0.25, 0, 0, 0, 0, 0, 0, 0, 2};
  EXPECT_TRUE(link().SetGains(1, 2, g));
  EXPECT_EQ(link().pid(1).set[1].state, PidState::kPending);
  EXPECT_FALSE(link().SetGains(1, 2, g));  // already on its way
  EXPECT_EQ(rig->robot(1).ServicePid(), 1u);
  EXPECT_EQ(rig->robot(1).gains()[1], g);
  Poll();
  EXPECT_EQ(link().pid(1).set[1].state, PidState::kAcknowledged);
  ASSERT_TRUE(link().pid(1).known[1].has_value());
  EXPECT_EQ(*link().pid(1).known[1], g);
  EXPECT_FALSE(link().SetGains(1, 2, g));  // the robot has them
  EXPECT_EQ(link().stats(1).pid_sent, 1u);
  SkillGains h = g;
  h[3] = 7;
  EXPECT_TRUE(link().SetGains(1, 2, h));
  EXPECT_EQ(link().stats(1).pid_sent, 2u);

  link().SaveGains(1);
  rig->robot(1).ServicePid();
  EXPECT_EQ(rig->robot(1).saves(), 1);
  EXPECT_THROW_MSG(link().SetGains(1, 8, g), Error, "PID skill 8 is outside 1..7");
}

TEST_P(Link, PidGetReadsAllGains) {
  Build();
  for (std::size_t k = 0; k < 7; ++k) rig->robot(2).gains()[k].fill(static_cast<double>(k) / 8);
  link().RequestGains(2);
  rig->robot(2).ServicePid();
  Poll();
  EXPECT_EQ(link().pid(2).get.state, PidState::kAcknowledged);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(*link().pid(2).known[k], rig->robot(2).gains()[k]);
  // Known gains count as "the robot has them".
  EXPECT_FALSE(link().SetGains(2, 3, rig->robot(2).gains()[2]));
  EXPECT_EQ(link().stats(2).pid_answers, 1u);
}

TEST_P(Link, ARobotThatNeverAnswersIsRetriedThenReported) {
  LinkTiming t;
  t.pid_ack_timeout_s = 0.1;
  t.pid_retries = 2;
  Build(2, t);
  link().SetGains(1, 1, SkillGains{1, 2, 3});
  link().RequestGains(1);
  for (int i = 0; i < 10; ++i) {
    clock.Advance(0.1);
    Poll();
  }
  const RobotLinkStats s = link().stats(1);
  EXPECT_EQ(s.pid_sent, 6u);  // 2 requests x (1 + 2 retries)
  EXPECT_EQ(s.pid_retries, 4u);
  EXPECT_EQ(s.pid_failures, 2u);
  EXPECT_EQ(link().pid(1).set[0].state, PidState::kNoAnswer);
  EXPECT_EQ(link().pid(1).get.state, PidState::kNoAnswer);
  EXPECT_THAT(link().pid(1).last_error,
              ::testing::MatchesRegex("robot 1 did not (acknowledge the Move gains|answer the "
                                      "request for its gains) after 3 tries"));
  // A robot that then wakes up: the same gains are sent again (they were never confirmed).
  EXPECT_TRUE(link().SetGains(1, 1, SkillGains{1, 2, 3}));
  rig->robot(1).ServicePid();
  Poll();
  EXPECT_EQ(link().pid(1).set[0].state, PidState::kAcknowledged);
}

TEST_P(Link, ALostAckIsRetried) {
  LinkTiming t;
  t.pid_ack_timeout_s = 0.1;
  Build(1, t);
  link().SetGains(1, 4, SkillGains{4});
  // The robot reads the set, but its answer goes nowhere (to a port nobody listens on).
  rig->robot(1).set_debug_target(Endpoint{kLocalhost, 9});
  rig->robot(1).ServicePid();
  rig->robot(1).set_debug_target(link().debug_endpoint(1));
  clock.Advance(0.15);
  Poll();  // retry goes out
  EXPECT_EQ(link().stats(1).pid_retries, 1u);
  rig->robot(1).ServicePid();
  Poll();
  EXPECT_EQ(link().pid(1).set[3].state, PidState::kAcknowledged);
}

TEST_P(Link, UndecodableDebugAnswersAreCounted) {
  Build();
  link().RequestGains(1);
  PidMessage ack;
  ack.type = PidMessage::Type::kAck;
  ack.robot_id = 1;
  ack.skill = 1;
  ack.gains[0] = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> b;
  if (std::string(GetParam()) == "native") {
    ack.gains[0] = 0;
    link().codec().EncodePid(ack, b);
    const float inf = std::numeric_limits<float>::infinity();
    std::memcpy(&b[9 + 1], &inf, 4);
    b.resize(b.size() - 4);
    const std::uint32_t crc = wire::Crc32(b);
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  } else {
    b = Bytes("1[inf, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]");
  }
  // From the robot's own debug port, so only the content is wrong.
  rig->robots[0].reset();
  auto from = net.Open(Endpoint{kLocalhost, link().config().robots[0].debug_robot_port});
  from->SendTo(b, link().debug_endpoint(1));
  Poll();
  EXPECT_EQ(link().stats(1).drop(DropReason::kNotFinite), 1u);
  EXPECT_EQ(link().stats(1).pid_answers, 0u);
}

TEST_P(Link, DebugAnswersFromStraySendersAreDropped) {
  Build();
  link().RequestGains(1);
  PidMessage fake;
  fake.type = PidMessage::Type::kGains;
  fake.robot_id = 1;
  std::vector<std::uint8_t> b;
  link().codec().EncodePid(fake, b);
  auto s = net.Open(Endpoint{kStray, 0});
  s->SendTo(b, link().debug_endpoint(1));
  Poll();
  EXPECT_EQ(link().stats(1).drop(DropReason::kWrongSender), 1u);
  EXPECT_EQ(link().pid(1).get.state, PidState::kPending);
}

TEST_P(Link, ResetForgetsState) {
  Build();
  rig->robot(1).SendReport(test::SampleReport());
  SendRaw(1, 1, kStray);
  Poll();
  link().Reset();
  EXPECT_EQ(link().stats(1).state, LinkState::kNeverSeen);
  EXPECT_EQ(link().stats(1).drops_total(), 0u);
  rig->robot(1).SendReport(test::SampleReport());
  EXPECT_EQ(Poll().size(), 1u);
}

TEST_P(Link, PacketTapSeesEveryDatagram) {
  Build();
  std::vector<PacketEvent> events;
  std::vector<std::string> bytes;  // the event's bytes live only as long as the call
  link().SetPacketTap([&](const PacketEvent& e) {
    events.push_back(e);
    bytes.emplace_back(e.bytes.begin(), e.bytes.end());
  });
  rig->robot(1).SendReport(test::SampleReport());
  SendRaw(1, 5, kStray);
  Poll();
  link().Send(RobotCommand{1, 0, {}, 0, 0});
  // lar-text: robot 2, never heard from, was sent the start command in the poll.
  const bool lar = std::string(GetParam()) == "lar-text";
  ASSERT_EQ(events.size(), lar ? 4u : 3u);
  EXPECT_EQ(events[0].drop, DropReason::kNone);
  EXPECT_EQ(events[1].drop, DropReason::kWrongSender);
  if (lar) {
    EXPECT_TRUE(events[2].outgoing);
    EXPECT_EQ(events[2].robot_id, 2);
    EXPECT_EQ(bytes[2], "[-1, -1, -1, -1, -1, -1, -1, -1]");
  }
  EXPECT_TRUE(events.back().outgoing);
  EXPECT_EQ(events.back().robot_id, 1);
  EXPECT_EQ(events.back().channel, PacketEvent::Channel::kCommand);
}

TEST(SequenceTracker, HalfTheRangeDecidesNewerOrOlder) {
  SequenceTracker t(SequenceTracker::LimitsFor(128));
  EXPECT_EQ(t.Observe(10, false), SequenceTracker::Verdict::kNewer);
  EXPECT_EQ(t.Observe(73, false), SequenceTracker::Verdict::kNewer);  // 63 ahead
  EXPECT_EQ(t.lost(), 62u);
  EXPECT_EQ(t.Observe(65, false), SequenceTracker::Verdict::kStale);  // 8 behind: reordered
  EXPECT_EQ(t.lost(), 61u);
  // 64 behind is no reordering (16 is the deepest one): a jump, believed when the next one
  // continues from it.
  EXPECT_EQ(t.Observe(9, false), SequenceTracker::Verdict::kJump);
  EXPECT_EQ(t.Observe(11, false), SequenceTracker::Verdict::kNewer);
  EXPECT_EQ(t.lost(), 61u);
  EXPECT_EQ(t.jumps(), 1u);
  EXPECT_EQ(t.resyncs(), 1u);
  EXPECT_EQ(t.Observe(73, true), SequenceTracker::Verdict::kNewer);  // resync
  EXPECT_EQ(t.lost(), 61u);
}

TEST(SequenceTracker, AJumpIsForgottenWhenTheOldNumberingGoesOn) {
  SequenceTracker t(SequenceTracker::LimitsFor(std::uint64_t{1} << 32));
  EXPECT_EQ(t.Observe(100, false), SequenceTracker::Verdict::kNewer);
  EXPECT_EQ(t.Observe(100 + 0x7FFFFFFFu, false), SequenceTracker::Verdict::kJump);
  EXPECT_EQ(t.Observe(101, false), SequenceTracker::Verdict::kNewer);  // the robot goes on
  // A second forged datagram after the first does not confirm it: the candidate is gone.
  EXPECT_EQ(t.Observe(101 + 0x7FFFFFFFu, false), SequenceTracker::Verdict::kJump);
  EXPECT_EQ(t.Observe(102, false), SequenceTracker::Verdict::kNewer);
  EXPECT_EQ(t.lost(), 0u);
  EXPECT_EQ(t.jumps(), 2u);
  EXPECT_EQ(t.resyncs(), 0u);
  EXPECT_EQ(t.Observe(102 + 4096, false), SequenceTracker::Verdict::kNewer);  // at most 4096
  EXPECT_EQ(t.lost(), 4095u);
  EXPECT_EQ(t.Observe(102 + 4096 + 4097, false), SequenceTracker::Verdict::kJump);
}

TEST(FaultLayer, SeededFaultsAreRepeatable) {
  auto run = [](std::uint64_t seed) {
    MemoryNetwork net;
    ManualClock clock;
    FaultConfig f;
    f.loss = 0.3;
    f.duplicate = 0.2;
    f.reorder = 0.2;
    f.corrupt = 0.1;
    f.reorder_delay_s = 0.05;
    FaultyNetwork faulty(net, f, seed, clock.clock());
    auto rx = faulty.Open(Endpoint{kLocalhost, 0});
    auto tx = net.Open(Endpoint{kLocalhost, 0});
    std::vector<std::uint8_t> order;
    Datagram d;
    for (std::uint8_t i = 0; i < 200; ++i) {
      const std::vector<std::uint8_t> b(8, i);
      tx->SendTo(b, rx->local());
      clock.Advance(0.01);
      while (rx->Receive(d))
        if (!d.bytes.empty()) order.push_back(d.bytes.back());
    }
    clock.Advance(1);
    while (rx->Receive(d))
      if (!d.bytes.empty()) order.push_back(d.bytes.back());
    return std::make_pair(order, faulty.counts());
  };
  const auto [a, ca] = run(7);
  const auto [b, cb] = run(7);
  const auto [c, cc] = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(ca.lost + ca.passed, 200u);
  EXPECT_NEAR(static_cast<double>(ca.lost), 60, 25);
  EXPECT_GT(ca.duplicated, 10u);
  EXPECT_GT(ca.reordered, 10u);
  EXPECT_GT(ca.corrupted, 5u);
  EXPECT_FALSE(std::is_sorted(a.begin(), a.end()));  // reordered
}

TEST(FaultLayer, DelayHoldsDatagramsUntilDue) {
  MemoryNetwork net;
  ManualClock clock;
  FaultConfig f;
  f.delay_s = 0.05;
  FaultyNetwork faulty(net, f, 1, clock.clock());
  auto rx = faulty.Open(Endpoint{kLocalhost, 0});
  auto tx = net.Open(Endpoint{kLocalhost, 0});
  tx->SendTo(std::vector<std::uint8_t>{1}, rx->local());
  Datagram d;
  EXPECT_FALSE(rx->Receive(d));
  clock.Advance(0.05);
  EXPECT_TRUE(faulty.Wait(0));
  EXPECT_TRUE(rx->Receive(d));
  EXPECT_EQ(d.from, tx->local());
}

TEST(MemoryNetwork, BindingTwiceIsAnError) {
  MemoryNetwork net;
  auto a = net.Open(Endpoint{kLocalhost, 5000});
  EXPECT_THROW_MSG(net.Open(Endpoint{kLocalhost, 5000}), Error, "127.0.0.1:5000 is already bound");
}

}  // namespace
}  // namespace pbs::link
