#include "pbs/gui/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace pbs::gui {
namespace {

std::string Fixed(double v, int decimals, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v, unit);
  return buf;
}

/// Low is bad: below `warn` a warning, below `alert` an alert.
Level Low(double v, double warn, double alert) {
  return v < alert ? Level::kAlert : v < warn ? Level::kWarning : Level::kNormal;
}
/// High is bad.
Level High(double v, double warn, double alert) {
  return v > alert ? Level::kAlert : v > warn ? Level::kWarning : Level::kNormal;
}

}  // namespace

const char* ToString(Level level) {
  switch (level) {
    case Level::kNormal:
      return "normal";
    case Level::kWarning:
      return "warning";
    case Level::kAlert:
      return "alert";
    case Level::kDisconnected:
      return "disconnected";
  }
  return "?";
}

RobotBox MakeRobotBox(int robot_id, const RobotReport* report, const link::RobotLinkStats* link,
                      const std::string& expected_commit) {
  RobotBox box;
  box.robot_id = robot_id;
  box.link_state = link ? link->state : link::LinkState::kNeverSeen;
  auto add = [&](std::string key, std::string icon, std::string text, Level level) {
    box.items.push_back({std::move(key), std::move(icon), std::move(text), level});
  };
  if (link) {
    const Level rate = link->state == link::LinkState::kConnected
                           ? std::max(Low(link->rate_hz, 20, 10), High(link->loss_pct, 5, 20))
                           : Level::kDisconnected;
    add("link", "\u21c4",
        link->state == link::LinkState::kConnected
            ? Fixed(link->rate_hz, 1, " Hz ") + Fixed(link->loss_pct, 1, " % lost")
        : link->state == link::LinkState::kLost ? "lost " + Fixed(link->age_s, 1, " s ago")
                                                : "never seen",
        rate);
  }
  if (report) {
    const Diagnostics& d = report->diagnostics;
    // A pack reading 0 % is not connected (the seed shows it pink), not empty.
    auto battery = [&](const char* key, const char* icon, double pct) {
      add(key, icon, Fixed(pct, 0, " %"), pct <= 0 ? Level::kDisconnected : Low(pct, 30, 15));
    };
    battery("battery", "\u26a1", d.battery_pct);
    battery("battery12", "\u26a112", d.battery12_pct);
    add("qc1", "QC", Fixed(d.qc1_pct, 0, " %"), Low(d.qc1_pct, 80, 50));
    add("qcomni", "QO", Fixed(d.qcomni_pct, 0, " %"), Low(d.qcomni_pct, 80, 50));
    add("capacitor", "\u21af", Fixed(d.capacitor_pct, 0, " %"), Low(d.capacitor_pct, 30, 10));
    add("compass", "\u2220", Fixed(d.compass_deg, 0, "\u00b0"), Level::kNormal);
    add("velocity", "\u2192",
        Fixed(d.linear_velocity, 0, " / ") + Fixed(d.angular_velocity, 0, " ") +
            Fixed(d.direction_deg, 0, "\u00b0"),
        Level::kNormal);
    add("dribbler", "\u25ce",
        Fixed(d.dribbler_velocity_left, 0, " / ") + Fixed(d.dribbler_velocity_right, 0, "  ") +
            Fixed(d.dribbler_distance_left_mm, 0, " / ") +
            Fixed(d.dribbler_distance_right_mm, 0, " mm"),
        Level::kNormal);
    add("omni_temp", "\u2668", Fixed(d.motor_temperature_c, 0, " \u00b0C"),
        High(d.motor_temperature_c, 60, 75));
    add("buttons", "\u25a3", std::to_string(d.buttons), Level::kNormal);
    add("cpu", "CPU", Fixed(d.cpu_pct, 0, " %"), High(d.cpu_pct, 85, 95));
    add("cpu_temp", "CPU\u2668", Fixed(d.cpu_temperature_c, 0, " \u00b0C"),
        High(d.cpu_temperature_c, 75, 90));
    add("gpu", "GPU", Fixed(d.gpu_pct, 0, " %"), High(d.gpu_pct, 85, 95));
    add("gpu_temp", "GPU\u2668", Fixed(d.gpu_temperature_c, 0, " \u00b0C"),
        High(d.gpu_temperature_c, 75, 90));
    add("pc_battery", d.pc_discharging ? "PC" : "PC\u21af", Fixed(d.pc_battery_pct, 0, " %"),
        d.pc_discharging ? Low(d.pc_battery_pct, 30, 15) : Level::kNormal);
    // The robots report at 25 Hz: a main loop slower than the period is a warning.
    add("loop", "dt", Fixed(d.loop_ms, 0, " ms"), High(d.loop_ms, 40, 100));
    add("commit", "#", d.commit,
        !expected_commit.empty() && d.commit != expected_commit ? Level::kAlert : Level::kNormal);
    add("since_command", "dtC", Fixed(d.since_command_ms, 0, " ms"),
        High(d.since_command_ms, 200, 1000));
  }
  box.level = Level::kNormal;
  for (const BoxItem& i : box.items) {
    // A pack that is not connected is pink on its own line; for the box it is a warning.
    box.level = std::max(box.level, i.level == Level::kDisconnected ? Level::kWarning : i.level);
  }
  if (box.link_state != link::LinkState::kConnected) box.level = Level::kDisconnected;
  return box;
}

std::string MajorityCommit(const std::vector<RobotReport>& reports) {
  std::map<std::string, int> count;
  for (const RobotReport& r : reports) ++count[r.diagnostics.commit];
  std::string best;
  int best_n = 0;
  for (const auto& [commit, n] : count)
    if (n > best_n) best = commit, best_n = n;  // map order: ties keep the smallest
  return best;
}

std::string NumberWord(int n) {
  static const char* kWords[] = {"zero", "one",   "two",   "three", "four", "five",
                                 "six",  "seven", "eight", "nine",  "ten"};
  return n >= 0 && n <= 10 ? kWords[n] : std::to_string(n);
}

std::vector<Alert> AlertTracker::Update(const std::vector<RobotBox>& boxes, bool station_slow) {
  std::vector<Alert> out;
  auto edge = [&](int robot, const std::string& key, bool now, const std::string& what) {
    bool& was = active_[std::to_string(robot) + "/" + key];
    if (now && !was) {
      const std::string who = robot == 0 ? "Base station" : "Robot number " + NumberWord(robot);
      out.push_back({robot, key, who + " " + what});
    }
    was = now;
  };
  for (const RobotBox& b : boxes) {
    const link::LinkState before =
        last_state_.count(b.robot_id) ? last_state_[b.robot_id] : link::LinkState::kNeverSeen;
    last_state_[b.robot_id] = b.link_state;
    if (b.link_state != before) {
      if (b.link_state == link::LinkState::kConnected)
        out.push_back(
            {b.robot_id, "connected", "Robot number " + NumberWord(b.robot_id) + " connected"});
      else if (b.link_state == link::LinkState::kLost)
        out.push_back({b.robot_id, "disconnected",
                       "Robot number " + NumberWord(b.robot_id) + " disconnected"});
    }
    const bool up = b.link_state == link::LinkState::kConnected;
    auto level = [&](const char* key) {
      for (const BoxItem& i : b.items)
        if (i.key == key) return i.level;
      return Level::kNormal;
    };
    edge(b.robot_id, "battery", up && level("battery") == Level::kAlert, "low battery");
    edge(b.robot_id, "commit", up && level("commit") == Level::kAlert, "outdated code version");
    edge(b.robot_id, "loop", up && level("loop") == Level::kAlert, "slow loop");
    edge(b.robot_id, "cpu_temp", up && level("cpu_temp") == Level::kAlert, "hot CPU");
    edge(b.robot_id, "cpu", up && level("cpu") == Level::kAlert, "busy CPU");
    edge(b.robot_id, "gpu_temp", up && level("gpu_temp") == Level::kAlert, "hot GPU");
    edge(b.robot_id, "gpu", up && level("gpu") == Level::kAlert, "busy GPU");
  }
  edge(0, "loop", station_slow, "slow loop");
  return out;
}

}  // namespace pbs::gui
