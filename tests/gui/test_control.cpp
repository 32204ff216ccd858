// People driving with the Control skill, without a window: held keys and gamepad state become
// Control commands (in the driven team's frame), and the joystick interface's js_event records
// are parsed from a pipe and a file (no real gamepad on this machine: the bytes are the
// kernel's documented layout, written here).
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/gui/control.h"
#include "test_util.h"

namespace pbs::gui {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<std::uint8_t> Record(std::uint8_t type, std::uint8_t number, std::int16_t value,
                                 std::uint32_t time_ms = 0) {
  js_event e{};
  e.time = time_ms;
  e.value = value;
  e.type = type;
  e.number = number;
  std::vector<std::uint8_t> out(sizeof e);
  std::memcpy(out.data(), &e, sizeof e);
  return out;
}

std::vector<std::uint8_t> Cat(std::initializer_list<std::vector<std::uint8_t>> parts) {
  std::vector<std::uint8_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(GuiControl, CommandCarriesDisplacementHeadingAndKick) {
  ControlInput in;
  in.move_y = 1;
  in.kick = 2;
  const sdk::SkillCommand c = ControlCommand(in, 0.5, 0);
  EXPECT_EQ(c.skill_id, sdk::kSkillControl);
  EXPECT_DOUBLE_EQ(c.args[0], 0);
  EXPECT_DOUBLE_EQ(c.args[1], 1.0);  // a full push: the tuning's 1 m
  EXPECT_DOUBLE_EQ(c.args[2], 0.5);
  EXPECT_DOUBLE_EQ(c.args[3], 2);
  for (std::size_t i = 4; i < 7; ++i) EXPECT_EQ(c.args[i], 0);
  // More than a full push is a full push; the kick is 0..2.
  in = {3, 4, 0, 7};
  const sdk::SkillCommand d = ControlCommand(in, 0, 0, ControlTuning{2.0, 3, 0.1});
  EXPECT_NEAR(std::hypot(d.args[0], d.args[1]), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.args[3], 2);
}

TEST(GuiControl, OpponentCommandIsInItsOwnFrame) {
  // Team 1's frame is ours turned by pi: "up on the screen" is its -y, and its heading is ours
  // plus pi.
  ControlInput in;
  in.move_x = 1;
  in.move_y = 0;
  const sdk::SkillCommand c = ControlCommand(in, 0.25, 1);
  EXPECT_NEAR(c.args[0], -1.0, 1e-12);
  EXPECT_NEAR(c.args[1], 0.0, 1e-12);
  EXPECT_NEAR(c.args[2], 0.25 - kPi, 1e-12);  // wrapped into (-pi, pi]
}

TEST(GuiControl, HeldKeysBecomeInput) {
  DriveKeys k;
  EXPECT_EQ(k.Input(), ControlInput{});
  k.Set(DriveKey::kUp, true);
  EXPECT_EQ(k.Input().move_y, 1);
  k.Set(DriveKey::kRight, true);  // a diagonal is no faster than a straight line
  EXPECT_NEAR(std::hypot(k.Input().move_x, k.Input().move_y), 1.0, 1e-12);
  EXPECT_GT(k.Input().move_x, 0);
  k.Set(DriveKey::kDown, true);  // up and down cancel
  EXPECT_EQ(k.Input().move_y, 0);
  EXPECT_EQ(k.Input().move_x, 1);
  k.Set(DriveKey::kTurnLeft, true);
  EXPECT_EQ(k.Input().turn, 1);
  k.Set(DriveKey::kTurnRight, true);
  EXPECT_EQ(k.Input().turn, 0);
  k.Set(DriveKey::kTurnLeft, false);
  EXPECT_EQ(k.Input().turn, -1);
  k.Set(DriveKey::kWeakKick, true);
  EXPECT_EQ(k.Input().kick, 1);
  k.Set(DriveKey::kStrongKick, true);
  EXPECT_EQ(k.Input().kick, 2);
  EXPECT_TRUE(k.any());
  k.Clear();
  EXPECT_FALSE(k.any());
  EXPECT_EQ(k.Input(), ControlInput{});
}

TEST(GuiControl, DriverHoldsAndTurnsTheHeading) {
  ControlDriver d(0, 3, 1.0);
  EXPECT_EQ(d.robot_id(), 3);
  EXPECT_DOUBLE_EQ(d.Step({}, 0.04).args[2], 1.0);  // no turn: it keeps where it faced
  ControlInput left;
  left.turn = 1;
  EXPECT_NEAR(d.Step(left, 0.1).args[2], 1.3, 1e-12);  // 3 rad/s for 0.1 s
  // A stalled GUI (2 s between ticks) turns it by at most 0.2 s worth.
  EXPECT_NEAR(d.Step(left, 2.0).args[2], 1.9, 1e-12);
  ControlInput right;
  right.turn = -1;
  for (int i = 0; i < 10; ++i) d.Step(right, 0.2);  // 6 rad clockwise: wraps
  EXPECT_NEAR(d.heading_rad(), sdk::WrapAngle(1.9 - 6), 1e-9);
  EXPECT_GT(d.heading_rad(), -kPi);
  // An opponent's driver turns the same way on the screen; its command is in its frame.
  ControlDriver o(1, 2, 0.0);
  EXPECT_NEAR(o.Step(left, 0.1).args[2], sdk::WrapAngle(0.3 + kPi), 1e-12);
}

TEST(GuiControl, GamepadStateBecomesInput) {
  JoystickState s;
  s.axes = {0.5, -1.0, 0, -0.1};
  s.buttons = {false, false, false, false, false, false};
  ControlInput in = GamepadInput(s);
  EXPECT_NEAR(in.move_x, (0.5 - 0.15) / 0.85, 1e-12);  // past the deadzone, rescaled
  EXPECT_NEAR(in.move_y, 1.0, 1e-12);                  // stick pushed up: the field's +y
  EXPECT_EQ(in.turn, 0);                               // -0.1 is inside the deadzone
  EXPECT_EQ(in.kick, 0);
  s.axes[3] = 1.0;  // right stick to the right: clockwise
  EXPECT_NEAR(GamepadInput(s).turn, -1.0, 1e-12);
  s.axes[3] = 0;
  s.buttons[4] = true;  // LB
  EXPECT_EQ(GamepadInput(s).turn, 1);
  s.buttons[0] = true;
  EXPECT_EQ(GamepadInput(s).kick, 1);
  s.buttons[1] = true;
  EXPECT_EQ(GamepadInput(s).kick, 2);
  // A pad with fewer axes / buttons than the mapping names reads them as at rest.
  EXPECT_EQ(GamepadInput(JoystickState{}), ControlInput{});
}

TEST(GuiControl, ParserTakesRecordsSplitAnywhere) {
  const std::vector<std::uint8_t> bytes =
      Cat({Record(JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0), Record(JS_EVENT_AXIS, 1, -32767),
           Record(JS_EVENT_BUTTON, 2, 1), Record(JS_EVENT_AXIS, 0, 16384),
           Record(JS_EVENT_AXIS, 3, -32768)});
  // Every split point: the state must come out the same.
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    JsEventParser p;
    std::size_t applied = p.Feed({bytes.data(), cut});
    applied += p.Feed({bytes.data() + cut, bytes.size() - cut});
    EXPECT_EQ(applied, 5u) << cut;
    ASSERT_EQ(p.state().axes.size(), 4u) << cut;
    EXPECT_NEAR(p.state().axes[0], 16384 / 32767.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.state().axes[1], -1.0);
    EXPECT_DOUBLE_EQ(p.state().axes[3], -1.0);  // -32768 clipped to -1
    EXPECT_TRUE(p.state().button(2));
    EXPECT_FALSE(p.state().button(0));
    EXPECT_EQ(p.dropped(), 0u);
  }
  // Byte by byte.
  JsEventParser p;
  std::size_t applied = 0;
  for (std::uint8_t b : bytes) applied += p.Feed({&b, 1});
  EXPECT_EQ(applied, 5u);
  EXPECT_TRUE(p.state().button(2));
  // A release.
  const auto up = Record(JS_EVENT_BUTTON, 2, 0);
  p.Feed(up);
  EXPECT_FALSE(p.state().button(2));
}

TEST(GuiControl, ParserDropsAndCountsMalformedRecords) {
  JsEventParser p;
  p.Feed(Record(0x04, 0, 1));
  EXPECT_EQ(p.dropped(), 1u);
  EXPECT_EQ(p.last_drop(), "event type 4 is neither a button (1) nor an axis (2)");
  p.Feed(Record(JS_EVENT_AXIS, 200, 5));
  EXPECT_EQ(p.dropped(), 2u);
  EXPECT_EQ(p.last_drop(), "axis 200 is beyond the interface's 64");
  EXPECT_TRUE(p.state().axes.empty());
  p.Feed(Record(JS_EVENT_BUTTON | JS_EVENT_INIT, 255, 1));  // the highest number is a button
  EXPECT_TRUE(p.state().button(255));
  EXPECT_EQ(p.records(), 3u);
  EXPECT_EQ(p.dropped(), 2u);
}

TEST(GuiControl, JoystickReadsAPipeWithoutBlockingAndSeesItClose) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  Joystick j(fds[0], "pipe");
  EXPECT_TRUE(j.connected());
  EXPECT_EQ(j.Poll(), 0u);  // nothing yet: no wait
  EXPECT_TRUE(j.connected());
  const auto bytes = Cat({Record(JS_EVENT_AXIS, 0, 32767), Record(JS_EVENT_BUTTON, 1, 1)});
  ASSERT_EQ(::write(fds[1], bytes.data(), 12), 12);  // one and a half records
  EXPECT_EQ(j.Poll(), 1u);
  EXPECT_DOUBLE_EQ(j.state().axis(0), 1.0);
  EXPECT_FALSE(j.state().button(1));
  ASSERT_EQ(::write(fds[1], bytes.data() + 12, 4), 4);
  EXPECT_EQ(j.Poll(), 1u);
  EXPECT_TRUE(j.state().button(1));
  ::close(fds[1]);
  EXPECT_EQ(j.Poll(), 0u);
  EXPECT_FALSE(j.connected());
  EXPECT_EQ(j.error(), "pipe: closed (end of the event stream)");
  EXPECT_TRUE(j.state().button(1));  // the last state is kept
  EXPECT_EQ(j.Poll(), 0u);           // polling a closed pad is harmless
}

TEST(GuiControl, JoystickOpensAPathAndSaysWhyNot) {
  const std::string path = test::FreshPath("gui", "js-records");
  {
    std::ofstream out(path, std::ios::binary);
    const auto bytes = Cat({Record(JS_EVENT_AXIS, 1, -32767), Record(JS_EVENT_BUTTON, 0, 1)});
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  Joystick j(path);
  EXPECT_EQ(j.name(), "");  // a file is not a joystick device: no JSIOCGNAME
  EXPECT_EQ(j.Poll(), 2u);
  EXPECT_EQ(GamepadInput(j.state()).move_y, 1.0);
  EXPECT_EQ(GamepadInput(j.state()).kick, 1);
  EXPECT_THROW_MSG(Joystick("/nonexistent/js0"), pbs::Error,
                   "^cannot open /nonexistent/js0: No such file or directory$");
}

TEST(GuiControl, JoysticksAreFoundInNumberOrder) {
  const std::filesystem::path dir = test::FreshDir("gui", "input");
  for (const char* name : {"js10", "js2", "event0", "js0", "jsx", "js", "mouse0"})
    std::ofstream(dir / name) << "";
  const std::vector<std::string> found = FindJoysticks(dir.string());
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], (dir / "js0").string());
  EXPECT_EQ(found[1], (dir / "js2").string());
  EXPECT_EQ(found[2], (dir / "js10").string());
  EXPECT_TRUE(FindJoysticks((dir / "none").string()).empty());
}

}  // namespace
}  // namespace pbs::gui
