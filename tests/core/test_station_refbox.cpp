// What the station says of its RefBox (`pbs station` status lines and --json, and the GUI's
// status bar, which shows the same): the messages it refused, counted; a RefBox that has not
// spoken on its connection, not "connected". Real TCP on loopback, the shipped strategy.
#include <chrono>
#include <thread>

#include "core/link_rig.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/refbox/server.h"
#include "pbs/core/station.h"
#include "test_util.h"

namespace pbs {
namespace {

StationStatus Until(Station& station, const std::function<bool(const StationStatus&)>& done) {
  StationStatus s;
  for (int i = 0; i < 300; ++i) {
    station.Step();
    s = station.TakeStatus();
    if (done(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return s;
}

TEST(StationRefbox, RejectedMessagesAreCountedInTheStatus) {
  refbox::ServerOptions so;
  so.port = 0;
  refbox::Server server(so);
  const std::uint16_t port = server.Start();
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json"),
                    host);
  StationOptions options;
  options.refbox_host = "127.0.0.1";
  options.refbox_port = port;
  options.record = false;
  link::UdpNetwork udp(/*loopback_only=*/true);
  Station station(options, test::RigConfig("native", 1), strategy, udp);
  ASSERT_TRUE(server.WaitForConnections(1, 5.0));
  const std::string nul(1, '\0');
  server.SendRaw("not json" + nul + R"({"command":"KIKOFF","targetTeam":""})" + nul +
                 R"({"command":"START","targetTeam":""})" + nul);
  const StationStatus s = Until(station, [](const StationStatus& st) {
    return st.refbox_rejected >= 2 && st.refbox_last_command == "START";
  });
  EXPECT_EQ(s.refbox, "connected");
  EXPECT_EQ(s.refbox_rejected, 2u);
  EXPECT_EQ(s.refbox_messages, 4u);  // WELCOME, the two refused, START
  EXPECT_THAT(s.refbox_last_error, ::testing::HasSubstr("unknown command 'KIKOFF'"));
  EXPECT_THAT(FormatStatus(s), ::testing::HasSubstr("refbox connected (START) 2 rejected"));
  const Json j = StatusToJson(s);
  EXPECT_EQ(j["refbox"]["rejected"], 2);
  EXPECT_EQ(j["refbox"]["messages"], 4);
  EXPECT_THAT(j["refbox"]["last_error"].get<std::string>(), ::testing::HasSubstr("KIKOFF"));
  server.Stop();
}

}  // namespace
}  // namespace pbs
