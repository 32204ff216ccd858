// Under the GUI too the station reads its robots' sockets between two ticks, so that a flood on
// a robot's port cannot fill the receive buffer while the worker waits for its next tick
// (docs/network.md, "A flood on a robot's port").
#include <atomic>
#include <chrono>
#include <thread>

#include "gui_test_util.h"
#include "pbs/core/link/robot_link.h"

namespace pbs {
namespace {

TEST(GuiStationIdle, AStationSourceReadsItsSocketsWhileItWaits) {
  test::UdpRobots robots(1);
  gui::StationSourceOptions o;
  o.config_path = test::ShippedConfig();
  o.network_path = robots.path;
  o.record = false;
  std::unique_ptr<gui::Source> source = gui::MakeStationSource(o);
  ASSERT_NE(source->link(), nullptr);
  link::UdpNetwork udp(/*loopback_only=*/true);
  auto stranger = udp.Open({0x7F000002, 0});
  const std::vector<std::uint8_t> junk(64, 0xAB);
  for (int i = 0; i < 3; ++i) stranger->SendTo(junk, source->link()->report_endpoint(1));
  // No tick: the waiting alone reads them, and judges them.
  for (int i = 0; i < 100 && source->link()->stats(1).received < 3; ++i)
    EXPECT_TRUE(source->Idle(0.01));
  const link::RobotLinkStats s = source->link()->stats(1);
  EXPECT_EQ(s.received, 3u);
  EXPECT_EQ(s.drop(link::DropReason::kWrongSender), 3u);
}

// A source that counts how the runner spends the time between its ticks.
class CountingSource : public gui::Source {
 public:
  bool Step() override {
    ++steps;
    return true;
  }
  void Fill(gui::Frame& f, const gui::ViewRequest&) override { f.source = "counting"; }
  bool Idle(double timeout_s) override {
    ++idles;
    if (timeout_s > 0.0051) longest_ok = false;
    std::this_thread::sleep_for(std::chrono::duration<double>(timeout_s));
    return true;
  }
  Strategy* strategy() override { return nullptr; }
  std::string SendRefbox(sdk::RefboxCommand, int) override { return "none"; }
  std::string SetManualCommand(int, int, std::optional<sdk::SkillCommand>) override {
    return "none";
  }
  std::atomic<int> steps{0};
  std::atomic<int> idles{0};
  std::atomic<bool> longest_ok{true};
};

TEST(GuiStationIdle, TheRunnerHandsTheWaitBetweenTicksToTheSourceInShortSlices) {
  auto owned = std::make_unique<CountingSource>();
  CountingSource& source = *owned;
  gui::Runner runner(std::move(owned));
  runner.Start();
  while (source.steps < 3) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  runner.Stop();
  // Three ticks 40 ms apart: the two waits between them are spent in the source, 5 ms at most
  // each time so that a stop is seen at once.
  EXPECT_GE(source.idles, 2);
  EXPECT_TRUE(source.longest_ok);
}

}  // namespace
}  // namespace pbs
