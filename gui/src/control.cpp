#include "pbs/gui/control.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "pbs/core/error.h"

namespace pbs::gui {
namespace {

static_assert(sizeof(js_event) == JsEventParser::kRecordBytes, "js_event is 8 bytes on Linux");

double Deadzone(double v, double deadzone) {
  v = std::clamp(v, -1.0, 1.0);
  if (std::abs(v) <= deadzone) return 0;
  // Rescaled so the output still spans 0..1 past the deadzone (no jump at its edge).
  return std::copysign((std::abs(v) - deadzone) / (1 - deadzone), v);
}

}  // namespace

sdk::SkillCommand ControlCommand(const ControlInput& input, double heading_rad, int team,
                                 const ControlTuning& tuning) {
  sdk::Vec2 d{std::clamp(input.move_x, -1.0, 1.0), std::clamp(input.move_y, -1.0, 1.0)};
  if (d.Norm() > 1) d = d * (1 / d.Norm());
  d = d * tuning.displacement_m;
  double ori = heading_rad;
  if (team == 1) {  // its own frame is ours turned by pi
    d = d * -1.0;
    ori += std::numbers::pi;
  }
  sdk::SkillCommand c;
  c.skill_id = sdk::kSkillControl;
  c.args = {d.x, d.y, sdk::WrapAngle(ori), static_cast<double>(std::clamp(input.kick, 0, 2)), 0,
            0,   0};
  return c;
}

ControlDriver::ControlDriver(int team, int robot_id, double heading_rad, ControlTuning tuning)
    : team_(team),
      robot_id_(robot_id),
      heading_rad_(sdk::WrapAngle(heading_rad)),
      tuning_(tuning) {}

sdk::SkillCommand ControlDriver::Step(const ControlInput& input, double dt_s) {
  const double dt = std::clamp(dt_s, 0.0, 0.2);
  heading_rad_ = sdk::WrapAngle(heading_rad_ +
                                std::clamp(input.turn, -1.0, 1.0) * tuning_.turn_rate_rad_s * dt);
  return ControlCommand(input, heading_rad_, team_, tuning_);
}

void DriveKeys::Set(DriveKey key, bool down) {
  const auto bit = static_cast<std::uint16_t>(1u << static_cast<unsigned>(key));
  bits_ = down ? static_cast<std::uint16_t>(bits_ | bit) : static_cast<std::uint16_t>(bits_ & ~bit);
}

bool DriveKeys::down(DriveKey key) const {
  return (bits_ >> static_cast<unsigned>(key)) & 1u;
}

ControlInput DriveKeys::Input() const {
  ControlInput in;
  in.move_x = (down(DriveKey::kRight) ? 1.0 : 0.0) - (down(DriveKey::kLeft) ? 1.0 : 0.0);
  in.move_y = (down(DriveKey::kUp) ? 1.0 : 0.0) - (down(DriveKey::kDown) ? 1.0 : 0.0);
  if (in.move_x != 0 && in.move_y != 0) {
    in.move_x *= std::numbers::sqrt2 / 2;
    in.move_y *= std::numbers::sqrt2 / 2;
  }
  in.turn = (down(DriveKey::kTurnLeft) ? 1.0 : 0.0) - (down(DriveKey::kTurnRight) ? 1.0 : 0.0);
  in.kick = down(DriveKey::kStrongKick) ? 2 : down(DriveKey::kWeakKick) ? 1 : 0;
  return in;
}

ControlInput GamepadInput(const JoystickState& s, const GamepadMapping& m, double deadzone) {
  ControlInput in;
  in.move_x = Deadzone(s.axis(m.move_x_axis), deadzone);
  in.move_y = -Deadzone(s.axis(m.move_y_axis), deadzone);
  // Right stick to the right turns clockwise (negative); shoulder buttons add a full turn.
  double turn = -Deadzone(s.axis(m.turn_axis), deadzone);
  if (s.button(m.turn_left_button)) turn += 1;
  if (s.button(m.turn_right_button)) turn -= 1;
  in.turn = std::clamp(turn, -1.0, 1.0);
  in.kick = s.button(m.strong_kick_button) ? 2 : s.button(m.weak_kick_button) ? 1 : 0;
  return in;
}

std::size_t JsEventParser::Feed(std::span<const std::uint8_t> bytes) {
  std::size_t applied = 0;
  std::size_t i = 0;
  if (pending_size_ > 0) {
    const std::size_t n = std::min(kRecordBytes - pending_size_, bytes.size());
    std::memcpy(pending_ + pending_size_, bytes.data(), n);
    pending_size_ += n;
    i = n;
    if (pending_size_ < kRecordBytes) return 0;
    Apply(pending_);
    pending_size_ = 0;
    ++applied;
  }
  for (; i + kRecordBytes <= bytes.size(); i += kRecordBytes) {
    Apply(bytes.data() + i);
    ++applied;
  }
  pending_size_ = bytes.size() - i;
  if (pending_size_ > 0) std::memcpy(pending_, bytes.data() + i, pending_size_);
  return applied;
}

void JsEventParser::Apply(const std::uint8_t* record) {
  js_event e;
  std::memcpy(&e, record, sizeof e);
  ++records_;
  // JS_EVENT_INIT marks the driver's synthetic events that report the state at open: they
  // carry a state like any other.
  const int type = e.type & ~JS_EVENT_INIT;
  auto drop = [&](std::string why) {
    ++dropped_;
    last_drop_ = std::move(why);
  };
  if (type == JS_EVENT_AXIS) {
    if (e.number >= kMaxAxes)
      return drop("axis " + std::to_string(e.number) + " is beyond the interface's " +
                  std::to_string(kMaxAxes));
    if (state_.axes.size() <= e.number) state_.axes.resize(e.number + 1u, 0.0);
    state_.axes[e.number] = std::clamp(e.value / 32767.0, -1.0, 1.0);
  } else if (type == JS_EVENT_BUTTON) {
    // `number` is 8 bits: every button number is one the interface can have (up to 512).
    if (state_.buttons.size() <= e.number) state_.buttons.resize(e.number + 1u, false);
    state_.buttons[e.number] = e.value != 0;
  } else {
    drop("event type " + std::to_string(e.type) + " is neither a button (1) nor an axis (2)");
  }
}

Joystick::Joystick(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw Error("cannot open " + path_ + ": " + std::strerror(errno));
  char name[128] = {};
  if (::ioctl(fd_, JSIOCGNAME(sizeof name - 1), name) >= 0) name_ = name;
}

Joystick::Joystick(int fd, std::string name) : path_(name), name_(std::move(name)), fd_(fd) {
  if (fd_ < 0) throw Error("joystick " + path_ + ": not an open descriptor");
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) < 0)
    throw Error("joystick " + path_ + ": cannot make it non-blocking: " + std::strerror(errno));
}

Joystick::~Joystick() {
  if (fd_ >= 0) ::close(fd_);
}

void Joystick::Close(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  error_ = path_ + ": " + why;
}

std::size_t Joystick::Poll() {
  std::size_t applied = 0;
  std::uint8_t buffer[64 * JsEventParser::kRecordBytes];
  while (fd_ >= 0) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      applied += parser_.Feed({buffer, static_cast<std::size_t>(n)});
      continue;
    }
    if (n == 0) {
      Close("closed (end of the event stream)");
    } else if (errno == EINTR) {
      continue;
    } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
      Close(errno == ENODEV ? "unplugged" : std::strerror(errno));
    }
    break;
  }
  return applied;
}

std::vector<std::string> FindJoysticks(const std::string& dir) {
  std::vector<std::pair<int, std::string>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 3 || name.size() > 6 || name.compare(0, 2, "js") != 0) continue;
    if (!std::all_of(name.begin() + 2, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    found.emplace_back(std::stoi(name.substr(2)), entry.path().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& [n, path] : found) out.push_back(std::move(path));
  return out;
}

}  // namespace pbs::gui
