// The status bar says what the RefBox sent that the station refused: a station on UDP against a
// RefBox (the emulator, over real TCP) that sends garbage among its commands.
#include <chrono>
#include <thread>

#include "gui_test_util.h"
#include "pbs/core/refbox/server.h"
#include "pbs/gui/widgets.h"

namespace pbs {
namespace {

TEST(GuiRefboxStatus, RejectedRefboxMessagesShowInTheStatusBar) {
  refbox::ServerOptions so;
  so.port = 0;
  refbox::Server server(so);
  const std::uint16_t port = server.Start();
  test::UdpRobots robots(1);
  gui::StationSourceOptions o;
  o.config_path = test::ShippedConfig();
  o.network_path = robots.path;
  o.refbox = "127.0.0.1:" + std::to_string(port);
  o.record = false;
  gui::Runner runner(gui::MakeStationSource(o));
  auto window = test::QuietWindow(runner);
  ASSERT_TRUE(server.WaitForConnections(1, 5.0));
  const std::string nul(1, '\0');
  server.SendRaw("garbage" + nul + R"({"command":"KIKOFF","targetTeam":""})" + nul +
                 R"({"command":"STOP","targetTeam":""})" + nul);
  for (int i = 0; i < 200; ++i) {
    runner.Step();
    window->Pump();
    const auto f = runner.frame();
    if (f && f->refbox_last_command == "STOP" &&
        f->refbox_state.find("rejected") != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(runner.frame()->refbox_state, "connected (2 rejected)");
  const QString status = window->status_line()->text();
  EXPECT_NE(status.indexOf("RefBox connected (2 rejected) STOP"), -1) << status.toStdString();
  server.Stop();
}

}  // namespace
}  // namespace pbs
