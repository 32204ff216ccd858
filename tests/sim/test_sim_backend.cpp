// The `sim` backend plugin, loaded from its real .so: report datagrams in the codec's bytes,
// commands decoded and obeyed, simulated time, junk and bad options refused, and a session that
// keeps the backend's library loaded after the host and the backend object are gone.
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sdk/backend.h"
#include "test_util.h"

namespace pbs {
namespace {

class SimBackendBase : public ::testing::Test {
 protected:
  void SetUp() override { host_.ScanDir(PBS_BUILD_PLUGIN_DIR, /*must_exist=*/true); }
  std::shared_ptr<sdk::BackendSession> Open(const std::string& options) {
    return OpenBackendSession(host_, "sim", options, host_.ResolveParams("sim"));
  }
  PluginHost host_;
};

class SimBackendTest : public SimBackendBase, public ::testing::WithParamInterface<const char*> {};

TEST_P(SimBackendTest, ReportsInTheCodecAndCommandsObeyed) {
  const std::string codec_name = GetParam();
  auto codec = link::MakeCodec(codec_name);
  auto session = Open(R"({"codec": ")" + codec_name + R"(", "seed": 3, "opponent": "static"})");
  EXPECT_DOUBLE_EQ(session->Now(), 0);
  session->Advance(1.0);
  EXPECT_NEAR(session->Now(), 1.0, 1e-9);
  std::vector<sdk::Datagram> got;
  session->Poll(got);
  ASSERT_EQ(got.size(), 125u);  // five robots, 25 Hz, one second
  RobotReport r;
  for (const sdk::Datagram& d : got) {
    ASSERT_TRUE(codec->DecodeReport(d.bytes, r).ok());
    if (codec->carries_robot_id()) {
      EXPECT_EQ(r.robot_id, d.robot_id);
    }
  }
  got.clear();
  session->Poll(got);
  EXPECT_TRUE(got.empty());  // handed over once

  // Robot 3 is told to Move to (-1, 5); six seconds later its reports say it is on the way.
  RobotCommand c;
  c.robot_id = 3;
  c.command = {sdk::kSkillMove, {-1, 5, 0, 0, 0, 0, 0}};
  std::vector<std::uint8_t> bytes;
  codec->EncodeCommand(c, bytes);
  session->Send(3, bytes);
  session->Send(3, {0x01, 0x02});  // junk is ignored
  session->Advance(6.0);
  session->Poll(got);
  sdk::Pose last;
  for (const sdk::Datagram& d : got)
    if (d.robot_id == 3) {
      ASSERT_TRUE(codec->DecodeReport(d.bytes, r).ok());
      last = r.pose;
    }
  EXPECT_NEAR(last.x, -1, 0.3);
  EXPECT_NEAR(last.y, 5, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Codecs, SimBackendTest, ::testing::Values("native", "lar-text"));

TEST(SimBackend, ASessionKeepsItsLibraryLoadedAfterTheHostAndTheBackendAreGone) {
  std::shared_ptr<sdk::BackendSession> session;
  {
    PluginHost host;
    host.ScanDir(PBS_BUILD_PLUGIN_DIR, /*must_exist=*/true);
    session =
        OpenBackendSession(host, "sim", R"({"opponent": "static"})", host.ResolveParams("sim"));
  }
  // Nothing but the session refers to the library now: its code must still be mapped.
  session->Advance(0.2);
  std::vector<sdk::Datagram> got;
  session->Poll(got);
  EXPECT_EQ(got.size(), 25u);  // five robots, 25 Hz, 0.2 s
  session.reset();             // its destructor runs in the library, which then goes
}

TEST_F(SimBackendBase, RefusesBadOptions) {
  EXPECT_THROW_MSG(Open(R"({"opponent": "pbs"})"), Error, "expected ball-chaser or static");
  EXPECT_THROW_MSG(Open(R"({"codec": "nativ"})"), Error, "native");
  EXPECT_THROW_MSG(Open(R"({"sede": 1})"), Error, "sede");
}

}  // namespace
}  // namespace pbs
