// The information boxes' colour code (seed 8.2.2) and the spoken alerts (8.2.7), without a
// window: thresholds, the pink of what is not connected, and "once per occurrence".
#include "pbs/gui/diagnostics.h"

#include <gtest/gtest.h>

namespace pbs::gui {
namespace {

RobotReport Healthy(int id) {
  RobotReport r;
  r.robot_id = id;
  r.diagnostics.battery_pct = 90;
  r.diagnostics.battery12_pct = 90;
  r.diagnostics.qc1_pct = 100;
  r.diagnostics.qcomni_pct = 100;
  r.diagnostics.capacitor_pct = 95;
  r.diagnostics.commit = "abc1234";
  r.diagnostics.loop_ms = 20;
  r.diagnostics.cpu_pct = 40;
  r.diagnostics.cpu_temperature_c = 50;
  r.diagnostics.pc_discharging = true;
  r.diagnostics.pc_battery_pct = 80;
  return r;
}

link::RobotLinkStats Up(int id) {
  link::RobotLinkStats s;
  s.robot_id = id;
  s.state = link::LinkState::kConnected;
  s.rate_hz = 25;
  return s;
}

const BoxItem& Item(const RobotBox& b, const std::string& key) {
  for (const BoxItem& i : b.items)
    if (i.key == key) return i;
  static BoxItem none;
  ADD_FAILURE() << "no item " << key;
  return none;
}

TEST(RobotBox, HealthyRobotIsWhiteAndEveryTable3ValueIsShown) {
  const RobotReport r = Healthy(2);
  const link::RobotLinkStats s = Up(2);
  const RobotBox b = MakeRobotBox(2, &r, &s, "abc1234");
  EXPECT_EQ(b.level, Level::kNormal);
  for (const char* key : {"link", "battery", "qc1", "capacitor", "compass", "velocity", "dribbler",
                          "omni_temp", "buttons", "cpu", "cpu_temp", "gpu", "gpu_temp",
                          "pc_battery", "loop", "commit", "since_command"})
    EXPECT_EQ(Item(b, key).level, Level::kNormal) << key;
  EXPECT_EQ(Item(b, "battery").text, "90 %");
  EXPECT_EQ(Item(b, "commit").text, "abc1234");
  EXPECT_EQ(Item(b, "link").text, "25.0 Hz 0.0 % lost");
}

TEST(RobotBox, WarningsAlertsAndWhatIsNotConnected) {
  RobotReport r = Healthy(3);
  const link::RobotLinkStats s = Up(3);
  r.diagnostics.capacitor_pct = 20;  // warning
  RobotBox b = MakeRobotBox(3, &r, &s, "abc1234");
  EXPECT_EQ(Item(b, "capacitor").level, Level::kWarning);
  EXPECT_EQ(b.level, Level::kWarning);
  r.diagnostics.battery_pct = 12;  // alert
  b = MakeRobotBox(3, &r, &s, "abc1234");
  EXPECT_EQ(Item(b, "battery").level, Level::kAlert);
  EXPECT_EQ(b.level, Level::kAlert);
  r = Healthy(3);
  r.diagnostics.commit = "0ddba11";  // outdated code
  b = MakeRobotBox(3, &r, &s, "abc1234");
  EXPECT_EQ(Item(b, "commit").level, Level::kAlert);
  r = Healthy(3);
  r.diagnostics.battery12_pct = 0;  // the pack is not connected: pink, the box only warns
  b = MakeRobotBox(3, &r, &s, "abc1234");
  EXPECT_EQ(Item(b, "battery12").level, Level::kDisconnected);
  EXPECT_EQ(b.level, Level::kWarning);
}

TEST(RobotBox, RobotNotConnectedIsPink) {
  link::RobotLinkStats lost = Up(4);
  lost.state = link::LinkState::kLost;
  lost.age_s = 2.5;
  const RobotReport r = Healthy(4);
  RobotBox b = MakeRobotBox(4, &r, &lost, "");
  EXPECT_EQ(b.level, Level::kDisconnected);
  EXPECT_EQ(Item(b, "link").text, "lost 2.5 s ago");
  b = MakeRobotBox(5, nullptr, nullptr, "");
  EXPECT_EQ(b.level, Level::kDisconnected);
  EXPECT_TRUE(b.items.empty());
}

TEST(RobotBox, MajorityCommitIsTheReference) {
  std::vector<RobotReport> rs = {Healthy(1), Healthy(2), Healthy(3)};
  rs[2].diagnostics.commit = "0ddba11";
  EXPECT_EQ(MajorityCommit(rs), "abc1234");
  EXPECT_EQ(MajorityCommit({}), "");
}

TEST(Alerts, EachIsSaidOncePerOccurrence) {
  AlertTracker t;
  RobotReport r = Healthy(2);
  link::RobotLinkStats s = Up(2);
  auto said = [&](bool slow = false) {
    std::vector<std::string> out;
    for (const Alert& a : t.Update({MakeRobotBox(2, &r, &s, "abc1234")}, slow))
      out.push_back(a.sentence);
    return out;
  };
  EXPECT_EQ(said(), std::vector<std::string>{"Robot number two connected"});
  EXPECT_TRUE(said().empty());
  r.diagnostics.battery_pct = 10;
  EXPECT_EQ(said(), std::vector<std::string>{"Robot number two low battery"});
  EXPECT_TRUE(said().empty());  // still low: not again
  r.diagnostics.battery_pct = 80;
  EXPECT_TRUE(said().empty());
  r.diagnostics.battery_pct = 10;  // a new occurrence
  EXPECT_EQ(said(), std::vector<std::string>{"Robot number two low battery"});
  r = Healthy(2);
  r.diagnostics.commit = "0ddba11";
  r.diagnostics.loop_ms = 150;
  r.diagnostics.cpu_temperature_c = 95;
  r.diagnostics.gpu_pct = 99;
  EXPECT_EQ(said(), (std::vector<std::string>{
                        "Robot number two outdated code version", "Robot number two slow loop",
                        "Robot number two hot CPU", "Robot number two busy GPU"}));
  EXPECT_EQ(said(true), std::vector<std::string>{"Base station slow loop"});
  s.state = link::LinkState::kLost;
  EXPECT_EQ(said(true), std::vector<std::string>{"Robot number two disconnected"});
}

TEST(Alerts, NumberWords) {
  EXPECT_EQ(NumberWord(5), "five");
  EXPECT_EQ(NumberWord(11), "11");
}

}  // namespace
}  // namespace pbs::gui
