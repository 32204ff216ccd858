#include <cmath>
#include <cstring>

#include "core/link_test_util.h"
#include "core/src/link/wire.h"
#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "test_util.h"

namespace pbs::link {
namespace {

class Native : public ::testing::Test {
 protected:
  std::unique_ptr<Codec> codec = MakeCodec("native");

  std::vector<std::uint8_t> Report(const RobotReport& r = test::SampleReport()) {
    std::vector<std::uint8_t> b;
    codec->EncodeReport(r, b);
    return b;
  }
  /// Rewrites the trailing CRC-32 so a deliberately changed datagram passes the checksum.
  static void Reseal(std::vector<std::uint8_t>& b) {
    b.resize(b.size() - 4);
    const std::uint32_t crc = wire::Crc32(b);
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  }
  DropReason Reason(const std::vector<std::uint8_t>& b) {
    RobotReport r;
    return codec->DecodeReport(b, r).reason;
  }
};

TEST_F(Native, Crc32IsTheIeeeOne) {
  const std::string check = "123456789";
  EXPECT_EQ(wire::Crc32(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), 9)),
            0xCBF43926u);
}

TEST_F(Native, ReportRoundTripAndHeaderBytes) {
  const RobotReport in = test::SampleReport(2, 0xDEADBEEF);
  const auto b = Report(in);
  // 9 header + 15 fixed + 3 seen robots x 4 + 39 diagnostics + 4 CRC.
  EXPECT_EQ(b.size(), 9u + 15 + 12 + 39 + 4);
  EXPECT_EQ(b[0], 'P');
  EXPECT_EQ(b[1], 'B');
  EXPECT_EQ(b[2], 1);     // version
  EXPECT_EQ(b[3], 1);     // report
  EXPECT_EQ(b[4], 2);     // robot id
  EXPECT_EQ(b[5], 0xEF);  // sequence, little-endian
  EXPECT_EQ(b[8], 0xDE);
  RobotReport out;
  ASSERT_TRUE(codec->DecodeReport(b, out).ok());
  EXPECT_EQ(out.robot_id, 2);
  EXPECT_EQ(out.sequence, 0xDEADBEEFu);
  EXPECT_NEAR(out.pose.x, in.pose.x, 1e-9);
  EXPECT_NEAR(out.pose.y, in.pose.y, 1e-9);
  EXPECT_NEAR(out.pose.theta, in.pose.theta, 1e-9);
  EXPECT_EQ(out.ball.seen, true);
  EXPECT_EQ(out.ball.held, false);
  EXPECT_EQ(out.ball.dribbler_status, 3);
  EXPECT_NEAR(out.ball.relative.x, 1.525, 1e-9);
  EXPECT_NEAR(out.ball.relative.y, -0.3, 1e-9);
  EXPECT_NEAR(out.ball.confidence, 0.6, 0.5 / 255);
  ASSERT_EQ(out.teammates.size(), 2u);
  EXPECT_NEAR(out.teammates[1].relative.x, -1.2, 1e-9);  // seen robots: 1 cm resolution
  EXPECT_NEAR(out.teammates[1].relative.y, 3.4, 1e-9);
  EXPECT_NEAR(out.teammates[0].relative.y, -0.85, 1e-9);
  EXPECT_NEAR(out.teammates[1].confidence, 0.2, 0.5 / 255);
  ASSERT_EQ(out.opponents.size(), 1u);
  EXPECT_EQ(out.opponents[0].confidence, 1.0);
  const Diagnostics& d = out.diagnostics;
  const Diagnostics& e = in.diagnostics;
  EXPECT_TRUE(out.has_diagnostics);
  EXPECT_EQ(d.battery_pct, e.battery_pct);
  EXPECT_EQ(d.battery24_pct, e.battery24_pct);
  EXPECT_EQ(d.qc1_pct, e.qc1_pct);
  EXPECT_EQ(d.qcomni_pct, e.qcomni_pct);
  EXPECT_EQ(d.capacitor_pct, e.capacitor_pct);
  EXPECT_NEAR(d.compass_deg, e.compass_deg, 1e-9);
  EXPECT_NEAR(d.linear_velocity, e.linear_velocity, 1e-9);
  EXPECT_NEAR(d.angular_velocity, e.angular_velocity, 1e-9);
  EXPECT_NEAR(d.direction_deg, e.direction_deg, 1e-9);
  EXPECT_NEAR(d.dribbler_velocity_right, e.dribbler_velocity_right, 1e-9);
  EXPECT_NEAR(d.dribbler_velocity_left, e.dribbler_velocity_left, 1e-9);
  EXPECT_NEAR(d.dribbler_distance_right_mm, e.dribbler_distance_right_mm, 1e-9);
  EXPECT_NEAR(d.dribbler_distance_left_mm, e.dribbler_distance_left_mm, 1e-9);
  EXPECT_NEAR(d.motor_temperature_c, e.motor_temperature_c, 1e-9);
  EXPECT_EQ(d.buttons, e.buttons);
  EXPECT_EQ(d.cpu_pct, e.cpu_pct);
  EXPECT_EQ(d.gpu_pct, e.gpu_pct);
  EXPECT_NEAR(d.cpu_temperature_c, e.cpu_temperature_c, 1e-9);
  EXPECT_NEAR(d.gpu_temperature_c, e.gpu_temperature_c, 1e-9);
  EXPECT_EQ(d.pc_battery_pct, e.pc_battery_pct);
  EXPECT_EQ(d.pc_discharging, e.pc_discharging);
  EXPECT_EQ(d.loop_ms, e.loop_ms);
  EXPECT_EQ(d.commit, e.commit);
  EXPECT_EQ(d.since_command_ms, e.since_command_ms);
}

TEST_F(Native, DiagnosticsAreOptional) {
  RobotReport in = test::SampleReport();
  in.has_diagnostics = false;
  const auto b = Report(in);
  EXPECT_EQ(b.size(), 9u + 15 + 12 + 4);
  RobotReport out;
  ASSERT_TRUE(codec->DecodeReport(b, out).ok());
  EXPECT_FALSE(out.has_diagnostics);
  EXPECT_EQ(out.teammates.size(), 2u);
}

TEST_F(Native, CarriesAnySkillIdWithItsSevenArguments) {
  // A team's own skill (the SDK's Wave is id 8) goes over the wire like a built-in.
  for (const int id : {8, 200, sdk::kMaxSkillId}) {
    RobotCommand c;
    c.robot_id = 2;
    c.command.skill_id = id;
    c.command.args = {-3.25, 4.5, 1, -0.75, 2, 1, 0.5};
    std::vector<std::uint8_t> b;
    codec->EncodeCommand(c, b);
    RobotCommand back;
    ASSERT_TRUE(codec->DecodeCommand(b, back).ok()) << id;
    EXPECT_EQ(back.command.skill_id, id);
    for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(back.command.args[i], c.command.args[i], 1e-9);
  }
  RobotCommand too_big;
  too_big.command.skill_id = sdk::kMaxSkillId + 1;
  std::vector<std::uint8_t> b;
  EXPECT_THROW_MSG(codec->EncodeCommand(too_big, b), Error, "skill id 256");
}

TEST_F(Native, CommandAndPidRoundTrips) {
  RobotCommand c;
  c.robot_id = 4;
  c.sequence = 99;
  c.command.skill_id = sdk::kSkillKick;
  c.command.args = {4.0, 1.0, 1, 0.2, -0.1, 0, 0.5};
  c.side = 1;
  c.shirt = 1;
  std::vector<std::uint8_t> b;
  codec->EncodeCommand(c, b);
  EXPECT_EQ(b.size(), 13u + 2 + 7 * 2);
  RobotCommand kick = c;
  kick.command.args = {4.0, 1.0, 1, 0.2, -0.1, 0, 0};
  codec->EncodeCommand(kick, b);
  EXPECT_EQ(b.size(), 13u + 2 + 5 * 2);  // trailing zero arguments are left out
  EXPECT_EQ(b[9 + 1], 1 | 2 | (5 << 2));
  RobotCommand stop;
  codec->EncodeCommand(stop, b);
  EXPECT_EQ(b.size(), 13u + 2);
  codec->EncodeCommand(c, b);
  RobotCommand back;
  ASSERT_TRUE(codec->DecodeCommand(b, back).ok());
  EXPECT_EQ(back.robot_id, 4);
  EXPECT_EQ(back.sequence, 99u);
  EXPECT_EQ(back.command.skill_id, sdk::kSkillKick);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(back.command.args[i], c.command.args[i], 1e-9);
  EXPECT_EQ(back.side, 1);
  EXPECT_EQ(back.shirt, 1);

  for (auto type : {PidMessage::Type::kGet, PidMessage::Type::kSet, PidMessage::Type::kSave,
                    PidMessage::Type::kGains, PidMessage::Type::kAck}) {
    PidMessage m;
    m.type = type;
    m.robot_id = 3;
    m.skill = 5;
    m.gains = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0.125};
    for (std::size_t k = 0; k < 7; ++k) m.all_gains[k].fill(static_cast<double>(k) + 0.5);
    codec->EncodePid(m, b);
    const bool to_robot = type == PidMessage::Type::kGet || type == PidMessage::Type::kSet ||
                          type == PidMessage::Type::kSave;
    PidMessage out;
    ASSERT_TRUE(
        codec->DecodePid(b, to_robot ? PidDirection::kToRobot : PidDirection::kFromRobot, out)
            .ok());
    EXPECT_EQ(out.type, type);
    EXPECT_EQ(out.robot_id, 3);
    if (type == PidMessage::Type::kSet || type == PidMessage::Type::kAck) {
      EXPECT_EQ(out.skill, 5);
      EXPECT_EQ(out.gains, m.gains);
    }
    if (type == PidMessage::Type::kGains) {
      EXPECT_EQ(out.all_gains, m.all_gains);
    }
    EXPECT_EQ(codec->DecodePid(b, to_robot ? PidDirection::kFromRobot : PidDirection::kToRobot, out)
                  .reason,
              DropReason::kBadType);
  }
}

TEST_F(Native, EncoderRefusesWhatItCannotCarry) {
  std::vector<std::uint8_t> b;
  RobotCommand c;
  c.command.args[0] = 40;  // beyond +-32.767
  EXPECT_THROW_MSG(codec->EncodeCommand(c, b), Error, "outside \\[-32.767, 32.767\\]");
  c.command.args[0] = std::nan("");
  EXPECT_THROW_MSG(codec->EncodeCommand(c, b), Error, "skill argument is not finite");
  RobotReport r = test::SampleReport();
  r.diagnostics.commit = "xyz";
  EXPECT_THROW_MSG(codec->EncodeReport(r, b), Error, "commit 'xyz' is not 7 hex digits");
  r = test::SampleReport();
  r.robot_id = 300;
  EXPECT_THROW_MSG(codec->EncodeReport(r, b), Error, "robot id 300 is outside 0..255");
}

TEST_F(Native, EveryRejectionHasItsReason) {
  const auto good = Report();
  ASSERT_EQ(Reason(good), DropReason::kNone);

  EXPECT_EQ(Reason({}), DropReason::kTruncated);
  EXPECT_EQ(Reason({'P', 'B', 1}), DropReason::kTruncated);
  auto cut = good;
  cut.resize(cut.size() - 10);
  Reseal(cut);
  EXPECT_EQ(Reason(cut), DropReason::kTruncated);

  EXPECT_EQ(Reason(std::vector<std::uint8_t>(513, 'P')), DropReason::kOversized);

  auto magic = good;
  magic[0] = 'X';
  EXPECT_EQ(Reason(magic), DropReason::kBadMagic);

  auto version = good;
  version[2] = 2;
  Reseal(version);
  EXPECT_EQ(Reason(version), DropReason::kBadVersion);

  auto type = good;
  type[3] = 2;  // a command's type on the report channel
  Reseal(type);
  EXPECT_EQ(Reason(type), DropReason::kBadType);
  type[3] = 77;
  Reseal(type);
  PidMessage m;
  EXPECT_EQ(codec->DecodePid(type, PidDirection::kFromRobot, m).reason, DropReason::kBadType);

  auto checksum = good;
  checksum[12] ^= 0x10;
  EXPECT_EQ(Reason(checksum), DropReason::kBadChecksum);

  auto trailing = good;
  trailing.insert(trailing.end() - 4, 0);
  Reseal(trailing);
  EXPECT_EQ(Reason(trailing), DropReason::kMalformed);
  auto flags = good;
  flags[9] |= 0x80;
  Reseal(flags);
  EXPECT_EQ(Reason(flags), DropReason::kMalformed);

  auto heading = good;
  heading[9 + 5] = 0xFF;  // theta = 0x7FFF x 1e-4 rad > pi
  heading[9 + 6] = 0x7F;
  Reseal(heading);
  EXPECT_EQ(Reason(heading), DropReason::kOutOfRange);
  auto count = good;
  count[9 + 13] = 33;
  Reseal(count);
  EXPECT_EQ(Reason(count), DropReason::kOutOfRange);
  auto commit = good;
  commit[commit.size() - 4 - 2 - 1] = 0xF0;  // the commit's top byte
  Reseal(commit);
  EXPECT_EQ(Reason(commit), DropReason::kOutOfRange);

  PidMessage set;
  set.type = PidMessage::Type::kAck;
  set.skill = 1;
  std::vector<std::uint8_t> pid;
  codec->EncodePid(set, pid);
  const float nan = std::nanf("");
  std::memcpy(&pid[9 + 1], &nan, 4);
  Reseal(pid);
  EXPECT_EQ(codec->DecodePid(pid, PidDirection::kFromRobot, m).reason, DropReason::kNotFinite);
  pid[9] = 8;  // skill 8
  Reseal(pid);
  EXPECT_EQ(codec->DecodePid(pid, PidDirection::kFromRobot, m).reason, DropReason::kOutOfRange);

  RobotCommand c;
  std::vector<std::uint8_t> cmd;
  codec->EncodeCommand(c, cmd);
  cmd[9 + 1] = 0x20;  // the argument count's unused top bits
  Reseal(cmd);
  EXPECT_EQ(codec->DecodeCommand(cmd, c).reason, DropReason::kOutOfRange);
  cmd[9 + 1] = 3 << 2;  // three arguments announced, none there
  Reseal(cmd);
  EXPECT_EQ(codec->DecodeCommand(cmd, c).reason, DropReason::kTruncated);
}

}  // namespace
}  // namespace pbs::link
