// How a robot's information box reads (seed 8.2.2, Table 3) and which events are spoken
// (8.2.7): every diagnostic a robot reports, and its link figures, as short items with an icon
// and a level — white normal, orange warning, red alert, pink not connected — and the alerts
// worth saying aloud, each once per occurrence. Presentation rules only: the values come from
// the robots' reports and the robot link; thresholds are in docs/gui.md. No Qt, so tests check
// the rules without a window.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pbs/core/link/robot_link.h"
#include "pbs/core/messages.h"

namespace pbs::gui {

enum class Level { kNormal, kWarning, kAlert, kDisconnected };
/// "normal", "warning", "alert", "disconnected".
const char* ToString(Level level);

/// One line of a robot's box.
struct BoxItem {
  std::string key;   ///< stable name: "battery", "qc1", "commit", "link", ...
  std::string icon;  ///< a short symbol drawn before the text
  std::string text;  ///< "87 %", "3f95dad", "25.0 Hz 0.0 %"
  Level level = Level::kNormal;
};

/// What a box shows for one robot.
struct RobotBox {
  int robot_id = 0;
  Level level = Level::kNormal;  ///< the worst item (kDisconnected when the link is not up)
  link::LinkState link_state = link::LinkState::kNeverSeen;
  std::string skill;  ///< from the decision record ("" when none)
  std::string player_state;
  std::vector<BoxItem> items;
};

/// The box of a robot from its last report (null: never heard from) and its link figures.
/// `expected_commit` is the code version the robots should run ("" accepts any).
RobotBox MakeRobotBox(int robot_id, const RobotReport* report, const link::RobotLinkStats* link,
                      const std::string& expected_commit);

/// The commit most of the heard robots report (ties: the smallest), "" when none reported one:
/// the reference when no --robot-commit is given.
std::string MajorityCommit(const std::vector<RobotReport>& reports);

/// One spoken alert.
struct Alert {
  int robot_id = 0;      ///< 0: the base station
  std::string key;       ///< "connected", "disconnected", "battery", "commit", "loop", ...
  std::string sentence;  ///< "Robot number two low battery"
};

/// Turns boxes into alerts, each once per occurrence: an alert is said when its condition
/// starts and again only after the condition has ended and started anew.
class AlertTracker {
 public:
  /// The alerts that start with these boxes. `station_slow` is the base station's own slow-loop
  /// condition (its tick longer than the robots' period).
  std::vector<Alert> Update(const std::vector<RobotBox>& boxes, bool station_slow);

 private:
  std::map<std::string, bool> active_;         // "<robot>/<key>" -> condition held last time
  std::map<int, link::LinkState> last_state_;  // by robot id
};

/// "one" .. "ten", else the digits.
std::string NumberWord(int n);

}  // namespace pbs::gui
