#include <cmath>

#include "core/link_test_util.h"
#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "test_util.h"

namespace pbs::link {
namespace {

using test::Bytes;
using test::Text;

constexpr double kPi = 3.14159265358979323846;
// The constructed example of protocols/lar-text.md, byte for byte.
const std::string kExample =
    "[152.5,-30,87,-11,155,3];[[-420.3,110,0,90,0,0],[230,-85,60,0,-20,245],];[];"
    "[24,23,90,88,97,182,40,-5,270,120,118,3,4,35,0];[23,51,17,48,-63,33,a1b2c3d,42,40]";

class LarText : public ::testing::Test {
 protected:
  std::unique_ptr<Codec> codec = MakeCodec("lar-text");
  DropReason Reason(const std::string& text) {
    RobotReport r;
    return codec->DecodeReport(Bytes(text), r).reason;
  }
};

TEST_F(LarText, ExampleDatagramDecodesToTheRightNumbers) {
  RobotReport r;
  ASSERT_TRUE(codec->DecodeReport(Bytes(kExample), r).ok());
  // Ball: their (X 152.5, Y -30) cm is our (x forward = Y, y left = X) in metres.
  EXPECT_TRUE(r.ball.seen);
  EXPECT_NEAR(r.ball.relative.x, -0.30, 1e-12);
  EXPECT_NEAR(r.ball.relative.y, 1.525, 1e-12);
  EXPECT_NEAR(r.ball.confidence, 0.87, 1e-12);
  EXPECT_EQ(r.ball.dribbler_status, 3);
  EXPECT_FALSE(r.ball.held);
  // Entry 0 of the team group is the robot itself, absolute cm and degrees.
  EXPECT_NEAR(r.pose.x, -4.203, 1e-12);
  EXPECT_NEAR(r.pose.y, 1.10, 1e-12);
  EXPECT_NEAR(r.pose.theta, kPi / 2, 1e-12);
  ASSERT_EQ(r.teammates.size(), 1u);
  EXPECT_NEAR(r.teammates[0].relative.x, -0.85, 1e-12);
  EXPECT_NEAR(r.teammates[0].relative.y, 2.30, 1e-12);
  EXPECT_NEAR(r.teammates[0].confidence, 0.60, 1e-12);
  EXPECT_TRUE(r.opponents.empty());
  const Diagnostics& d = r.diagnostics;
  EXPECT_EQ(d.battery_pct, 24);
  EXPECT_EQ(d.battery24_pct, 23);
  EXPECT_EQ(d.qc1_pct, 90);
  EXPECT_EQ(d.qcomni_pct, 88);
  EXPECT_EQ(d.capacitor_pct, 97);
  EXPECT_EQ(d.compass_deg, 182);
  EXPECT_EQ(d.linear_velocity, 40);
  EXPECT_EQ(d.angular_velocity, -5);
  EXPECT_EQ(d.direction_deg, 270);
  EXPECT_EQ(d.dribbler_velocity_right, 120);
  EXPECT_EQ(d.dribbler_velocity_left, 118);
  EXPECT_EQ(d.dribbler_distance_right_mm, 3);
  EXPECT_EQ(d.dribbler_distance_left_mm, 4);
  EXPECT_EQ(d.motor_temperature_c, 35);
  EXPECT_EQ(d.buttons, 0);
  EXPECT_EQ(d.cpu_pct, 23);
  EXPECT_EQ(d.cpu_temperature_c, 51);
  EXPECT_EQ(d.gpu_pct, 17);
  EXPECT_EQ(d.gpu_temperature_c, 48);
  EXPECT_EQ(d.pc_battery_pct, 63);
  EXPECT_TRUE(d.pc_discharging);
  EXPECT_EQ(d.loop_ms, 33);
  EXPECT_EQ(d.commit, "a1b2c3d");
  EXPECT_EQ(r.sequence, 42u);
  EXPECT_EQ(d.since_command_ms, 40);
}

TEST_F(LarText, RelativeDetectionsFollowTheirHeadingZeroRule) {
  // At heading 0, world dx = yr and world dy = xr: our relative vector rotated by the heading
  // and added to the pose gives the same point.
  RobotReport r;
  ASSERT_TRUE(codec
                  ->DecodeReport(Bytes("[0,0,0,0,0,3];[[100,200,0,0,0,0],[30,-70,50,0,0,0],];[];"
                                       "[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0];[0,0,0,0,0,0,0000000,1,0]"),
                                 r)
                  .ok());
  const sdk::Vec2 world = r.pose.position() + sdk::Rotate(r.teammates[0].relative, r.pose.theta);
  EXPECT_NEAR(world.x, 1.0 + (-0.70), 1e-12);  // dx = yr
  EXPECT_NEAR(world.y, 2.0 + 0.30, 1e-12);     // dy = xr
}

TEST_F(LarText, WebotsListsWithSpacesExtraBallElementAndQuotedCommitDecode) {
  const std::string webots =
      "[152.5, -30, 87, -11, 155, 3, 0.25]; [[-420.3, 110, 0, 90, 0, 0], [230, -85, 60, 0, -20, "
      "245]]; []; [24, 23, 90, 88, 97, 182, 40, -5, 270, 120, 118, 3, 4, 35, 0]; [23, 51, 17, 48, "
      "-63, 33, 'a1b2c3d', 42, 40]";
  RobotReport a, b;
  ASSERT_TRUE(codec->DecodeReport(Bytes(webots), a).ok());
  ASSERT_TRUE(codec->DecodeReport(Bytes(kExample), b).ok());
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.ball.relative, b.ball.relative);
  ASSERT_EQ(a.teammates.size(), 1u);
  EXPECT_EQ(a.teammates[0].relative, b.teammates[0].relative);
  EXPECT_EQ(a.diagnostics.commit, "a1b2c3d");
  EXPECT_EQ(a.sequence, 42u);
}

TEST_F(LarText, EmptyGroupsAndHeldBallAndChargingPc) {
  RobotReport r;
  ASSERT_TRUE(codec
                  ->DecodeReport(Bytes("[0,0,0,0,0,1];[[0,0,0,-90,0,0],];[[10,20,100,0,0,0],[1,2,"
                                       "3,0,0,0],];[0,0,0,0,0,0,0,0,0,0,0,0,0,0,7];[0,0,0,0,55,0,"
                                       "FFFFFFF,0,0]"),
                                 r)
                  .ok());
  EXPECT_FALSE(r.ball.seen);
  EXPECT_TRUE(r.ball.held);
  EXPECT_TRUE(r.teammates.empty());
  EXPECT_EQ(r.opponents.size(), 2u);
  EXPECT_NEAR(r.pose.theta, -kPi / 2, 1e-12);
  EXPECT_FALSE(r.diagnostics.pc_discharging);
  EXPECT_EQ(r.diagnostics.pc_battery_pct, 55);
  EXPECT_EQ(r.diagnostics.commit, "fffffff");
  EXPECT_EQ(r.diagnostics.buttons, 7);
  EXPECT_EQ(r.sequence, 0u);
}

TEST_F(LarText, ReportRoundTrip) {
  const RobotReport in = test::SampleReport();
  std::vector<std::uint8_t> bytes;
  codec->EncodeReport(in, bytes);
  RobotReport out;
  ASSERT_TRUE(codec->DecodeReport(bytes, out).ok()) << Text(bytes);
  EXPECT_EQ(out.sequence, in.sequence);
  EXPECT_NEAR(out.pose.x, in.pose.x, 1e-9);
  EXPECT_NEAR(out.pose.y, in.pose.y, 1e-9);
  EXPECT_NEAR(out.pose.theta, in.pose.theta, 1e-4);
  EXPECT_NEAR(out.ball.relative.x, in.ball.relative.x, 1e-9);
  EXPECT_NEAR(out.ball.relative.y, in.ball.relative.y, 1e-9);
  EXPECT_NEAR(out.ball.confidence, in.ball.confidence, 1e-9);
  ASSERT_EQ(out.teammates.size(), in.teammates.size());
  for (std::size_t i = 0; i < in.teammates.size(); ++i) {
    EXPECT_NEAR(out.teammates[i].relative.x, in.teammates[i].relative.x, 1e-9);
    EXPECT_NEAR(out.teammates[i].relative.y, in.teammates[i].relative.y, 1e-9);
    EXPECT_NEAR(out.teammates[i].confidence, in.teammates[i].confidence, 1e-9);
  }
  ASSERT_EQ(out.opponents.size(), 1u);
  EXPECT_NEAR(out.opponents[0].relative.x, 4.0, 1e-9);
  EXPECT_EQ(out.diagnostics.commit, "a1b2c3d");
  EXPECT_EQ(out.diagnostics.compass_deg, 182.25);
  EXPECT_EQ(out.diagnostics.loop_ms, 33.25);
  EXPECT_TRUE(out.diagnostics.pc_discharging);
  EXPECT_EQ(out.diagnostics.pc_battery_pct, 63);
  EXPECT_EQ(out.diagnostics.buttons, 5);
  // No spaces from "Go robots", the id wraps at 128.
  EXPECT_EQ(Text(bytes).find(' '), std::string::npos);
  RobotReport wrapped = in;
  wrapped.sequence = 130;
  codec->EncodeReport(wrapped, bytes);
  ASSERT_TRUE(codec->DecodeReport(bytes, out).ok());
  EXPECT_EQ(out.sequence, 2u);
}

TEST_F(LarText, EncodedReportIsTheirText) {
  RobotReport r;
  r.pose = {-4.203, 1.1, kPi / 2};
  r.ball = {true, {-0.3, 1.525}, 0.87, false, 3};
  r.teammates = {{{-0.85, 2.3}, 0.6}};
  r.diagnostics.commit = "a1b2c3d";
  r.sequence = 42;
  std::vector<std::uint8_t> bytes;
  codec->EncodeReport(r, bytes);
  EXPECT_EQ(Text(bytes),
            "[152.5,-30,87,-11.13,155.42,3];[[-420.3,110,0,90,0,0],[230,-85,60,0,-20.28,245.2],];[]"
            ";[100,100,100,100,0,0,0,0,0,0,0,0,0,0,0];[0,0,0,0,100,0,a1b2c3d,42,0]");
}

TEST_F(LarText, CommandsAreTheRobotsText) {
  RobotCommand c;
  c.command.skill_id = sdk::kSkillMove;
  c.command.args = {3.5, -1.2, 1, 0.2, 0.3, 0, 0};
  c.side = 1;
  c.shirt = 0;
  std::vector<std::uint8_t> bytes;
  codec->EncodeCommand(c, bytes);
  EXPECT_EQ(Text(bytes), "[1, 350, -120, 1, 20, 30, 0, 2]");

  struct Case {
    int skill;
    std::array<double, 7> args;
    int side, shirt;
    const char* text;
  };
  const Case cases[] = {
      {0, {}, 0, 0, "[0, 0, 0, 0, 0, 0, 0, 0]"},
      {1, {0.29, -0.999, 0, 1.0, -2.0, 1, 0}, 0, 1, "[1, 29, -99, 0, 100, -200, 1, 1]"},
      {2, {1.5, 2.25, 1, 0, 0, 0, 0}, 1, 1, "[2, 150, 225, 0, 0, 0, 1, 3]"},
      {3, {11, 0, 1, 0.2, 0.1, 0, 0}, 0, 0, "[3, 1100, 0, 1, 20, 10, 0, 0]"},
      {4, {-3, 4, 0, 0, 0, 0, 0}, 0, 0, "[4, -300, 400, 0, 0, 0, 0, 0]"},
      {5, {1, 2, 3, 4, 0.5, 0, 0}, 0, 0, "[5, 100, 200, 300, 400, 50, 0, 0]"},
      {6, {-10, 0.5, 1, 0, 0, 0, 0}, 0, 0, "[6, -1000, 50, 0, 0, 0, 1, 0]"},
      {7, {0.1, -0.2, kPi / 2, 2, 0, 0, 0}, 0, 0, "[7, 10, -20, 90, 2, 0, 0, 0]"},
  };
  for (const Case& k : cases) {
    RobotCommand cmd;
    cmd.command.skill_id = k.skill;
    cmd.command.args = k.args;
    cmd.side = k.side;
    cmd.shirt = k.shirt;
    codec->EncodeCommand(cmd, bytes);
    EXPECT_EQ(Text(bytes), k.text) << "skill " << k.skill;
    RobotCommand back;
    ASSERT_TRUE(codec->DecodeCommand(bytes, back).ok()) << k.text;
    EXPECT_EQ(back.command.skill_id, k.skill);
    EXPECT_EQ(back.side, k.side);
    EXPECT_EQ(back.shirt, k.shirt);
    // Round trip up to the cm / degree truncation.
    for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(back.command.args[i], k.args[i], 0.02) << i;
  }
}

TEST_F(LarText, CommandsItCannotCarryAreRefused) {
  std::vector<std::uint8_t> bytes;
  RobotCommand c;
  c.command.skill_id = 8;  // a team's own skill (the SDK's Wave): the seed team's robots lack it
  EXPECT_THROW_MSG(codec->EncodeCommand(c, bytes), Error,
                   "skill id 8 has no lar-text number: the seed team's robots know skills 0..7 "
                   "\\(Stop .. Control\\) only; a team's own skill needs the native codec");
  c.command.skill_id = -1;
  EXPECT_THROW_MSG(codec->EncodeCommand(c, bytes), Error, "skill id -1 has no lar-text number");
  c.command.skill_id = 1;
  c.command.args[0] = std::nan("");
  EXPECT_THROW_MSG(codec->EncodeCommand(c, bytes), Error, "not finite");
  c.command.args[0] = 1e9;
  EXPECT_THROW_MSG(codec->EncodeCommand(c, bytes), Error, "absurd");
}

TEST_F(LarText, PidTexts) {
  std::vector<std::uint8_t> bytes;
  PidMessage m;
  m.type = PidMessage::Type::kGet;
  codec->EncodePid(m, bytes);
  EXPECT_EQ(Text(bytes), "68");
  m.type = PidMessage::Type::kSave;
  codec->EncodePid(m, bytes);
  EXPECT_EQ(Text(bytes), "69");
  m.type = PidMessage::Type::kSet;
  m.skill = 3;
  m.gains = {1, 0.5, 0.125, 2, 3, 4, 5, 6, 7, 8, -9.75};
  codec->EncodePid(m, bytes);
  EXPECT_EQ(Text(bytes), "3[1, 0.5, 0.125, 2, 3, 4, 5, 6, 7, 8, -9.75]");

  PidMessage back;
  ASSERT_TRUE(codec->DecodePid(bytes, PidDirection::kToRobot, back).ok());
  EXPECT_EQ(back.type, PidMessage::Type::kSet);
  EXPECT_EQ(back.skill, 3);
  EXPECT_EQ(back.gains, m.gains);
  // The robot's echo of the same text is the acknowledgement.
  ASSERT_TRUE(codec->DecodePid(bytes, PidDirection::kFromRobot, back).ok());
  EXPECT_EQ(back.type, PidMessage::Type::kAck);
  ASSERT_TRUE(codec->DecodePid(Bytes("68"), PidDirection::kToRobot, back).ok());
  EXPECT_EQ(back.type, PidMessage::Type::kGet);
  ASSERT_TRUE(codec->DecodePid(Bytes("69"), PidDirection::kToRobot, back).ok());
  EXPECT_EQ(back.type, PidMessage::Type::kSave);

  PidMessage all;
  all.type = PidMessage::Type::kGains;
  for (std::size_t k = 0; k < 7; ++k)
    for (std::size_t i = 0; i < 11; ++i) all.all_gains[k][i] = static_cast<double>(k * 11 + i) / 4;
  codec->EncodePid(all, bytes);
  const std::string text = Text(bytes);
  EXPECT_EQ(text.substr(0, 16), "[0, 0.25, 0.5, 0");
  EXPECT_EQ(std::count(text.begin(), text.end(), ','), 76);
  ASSERT_TRUE(codec->DecodePid(bytes, PidDirection::kFromRobot, back).ok());
  EXPECT_EQ(back.type, PidMessage::Type::kGains);
  EXPECT_EQ(back.all_gains, all.all_gains);
  // Requests never come from a robot, gains never go to one.
  EXPECT_EQ(codec->DecodePid(Bytes("68"), PidDirection::kFromRobot, back).reason,
            DropReason::kBadType);
  EXPECT_EQ(codec->DecodePid(bytes, PidDirection::kToRobot, back).reason, DropReason::kBadType);
}

TEST_F(LarText, EveryRejectionHasItsReason) {
  const std::string low = "[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]";
  const std::string pc = "[0,0,0,0,0,0,0000000,1,0]";
  auto report = [&](const std::string& ball, const std::string& team, const std::string& opp,
                    const std::string& l, const std::string& p) {
    return ball + ";" + team + ";" + opp + ";" + l + ";" + p;
  };
  const std::string ball = "[0,0,0,0,0,3]", team = "[[0,0,0,0,0,0],]";
  ASSERT_EQ(Reason(report(ball, team, "[]", low, pc)), DropReason::kNone);

  EXPECT_EQ(Reason(""), DropReason::kTruncated);
  EXPECT_EQ(Reason("   "), DropReason::kTruncated);
  EXPECT_EQ(Reason(kExample.substr(0, 60)), DropReason::kTruncated);
  EXPECT_EQ(Reason(ball + ";" + team), DropReason::kTruncated);
  EXPECT_EQ(Reason(kExample + std::string(1024 - kExample.size() + 1, ' ')),
            DropReason::kOversized);
  EXPECT_EQ(Reason(report(ball, team, "[]", low, pc) + ";[]"), DropReason::kMalformed);
  EXPECT_EQ(Reason(report("[0,0,0,0,0]", team, "[]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report("[0,0,,0,0,3]", team, "[]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, "[]", "[]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, "[[0,0,0,0,0],]", "[]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, team, "[[[[1]]]]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, team, "[]", "[0,0]", pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, team, "[]", low, "[0,0,0,0,0,0,a1b2c3,1,0]")),
            DropReason::kMalformed);
  EXPECT_EQ(Reason(report(ball, team, "[]", low, "[0,0,0,0,0,0,zzzzzzz,1,0]")),
            DropReason::kMalformed);
  EXPECT_EQ(Reason(report("[0,0,0,0,0,3]x", team, "[]", low, pc)), DropReason::kMalformed);
  EXPECT_EQ(Reason(report("[abc,0,0,0,0,3]", team, "[]", low, pc)), DropReason::kNotANumber);
  EXPECT_EQ(Reason(report("[0,0,0,0,0,2.5]", team, "[]", low, pc)), DropReason::kNotANumber);
  EXPECT_EQ(Reason(report(ball, "[[0,0,0,0x10,0,0],]", "[]", low, pc)), DropReason::kNotANumber);
  EXPECT_EQ(Reason(report("[nan,0,0,0,0,3]", team, "[]", low, pc)), DropReason::kNotFinite);
  EXPECT_EQ(Reason(report(ball, team, "[]", "[inf,0,0,0,0,0,0,0,0,0,0,0,0,0,0]", pc)),
            DropReason::kNotFinite);
  EXPECT_EQ(Reason(report(ball, team, "[[-infinity,0,0,0,0,0],]", low, pc)),
            DropReason::kNotFinite);
  // A robot 1 km away, a confidence above 100 %, an id above 127, a negative status.
  EXPECT_EQ(Reason(report(ball, "[[100000,0,0,0,0,0],]", "[]", low, pc)), DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report("[0,0,101,0,0,3]", team, "[]", low, pc)), DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report(ball, team, "[[0,0,-1,0,0,0],]", low, pc)), DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report(ball, team, "[]", low, "[0,0,0,0,0,0,0000000,128,0]")),
            DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report("[0,0,0,0,0,-1]", team, "[]", low, pc)), DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report(ball, team, "[]", "[1e300,0,0,0,0,0,0,0,0,0,0,0,0,0,0]", pc)),
            DropReason::kOutOfRange);
  EXPECT_EQ(Reason(report(ball, team, "[]", low, "[0,0,0,0,0,0,0000000,1,1e999]")),
            DropReason::kOutOfRange);
  std::string many = "[";
  for (int i = 0; i < 33; ++i) many += "[1,1,1,0,0,0],";
  many += "]";
  EXPECT_EQ(Reason(report(ball, team, many, low, pc)), DropReason::kOutOfRange);

  RobotCommand c;
  EXPECT_EQ(codec->DecodeCommand(Bytes("[1, 2, 3]"), c).reason, DropReason::kMalformed);
  EXPECT_EQ(codec->DecodeCommand(Bytes("[9, 0, 0, 0, 0, 0, 0, 0]"), c).reason,
            DropReason::kOutOfRange);
  EXPECT_EQ(codec->DecodeCommand(Bytes("[1, 0, 0, 0, 0, 0, 0, 4]"), c).reason,
            DropReason::kOutOfRange);
  EXPECT_EQ(codec->DecodeCommand(Bytes("[1, 0.5, 0, 0, 0, 0, 0, 0]"), c).reason,
            DropReason::kNotANumber);
  EXPECT_EQ(codec->DecodeCommand(Bytes(""), c).reason, DropReason::kTruncated);
  PidMessage m;
  EXPECT_EQ(codec->DecodePid(Bytes("70"), PidDirection::kToRobot, m).reason,
            DropReason::kMalformed);
  EXPECT_EQ(codec->DecodePid(Bytes("8[1,2,3,4,5,6,7,8,9,10,11]"), PidDirection::kToRobot, m).reason,
            DropReason::kOutOfRange);
  EXPECT_EQ(codec->DecodePid(Bytes("1[1,2,3]"), PidDirection::kToRobot, m).reason,
            DropReason::kMalformed);
  EXPECT_EQ(
      codec->DecodePid(Bytes("1[1,2,3,4,5,6,7,8,9,10,nan]"), PidDirection::kToRobot, m).reason,
      DropReason::kNotFinite);
}

TEST(Codec, UnknownNameSuggestsTheNearest) {
  EXPECT_THROW_MSG(MakeCodec("lar_text"), Error,
                   "unknown codec 'lar_text' \\(did you mean 'lar-text'\\?\\)");
  EXPECT_STREQ(DropReasonName(DropReason::kBadChecksum), "bad_checksum");
  EXPECT_STREQ(DropReasonName(DropReason::kWrongSender), "wrong_sender");
}

}  // namespace
}  // namespace pbs::link
