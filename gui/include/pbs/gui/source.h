// Where the GUI's pictures come from: a Source runs the base station's loop (the embedded
// simulated match, a Station on UDP, or a log played back) and fills Frames, the plain snapshots
// every tab draws from. A Frame holds only what the core computed (the decision record as its
// JSON, the robots' reports, the link figures, the RefBox state, the heat map asked for): the
// GUI shows it and sends commands back through the Source; no strategy logic lives in gui/.
// No Qt here: sources run on the runner's worker thread (runner.h) and in tests without a window.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/messages.h"
#include "pbs/core/strategy.h"
#include "pbs/sdk/geometry.h"
#include "pbs/sdk/skill.h"
#include "pbs/sdk/world.h"

namespace pbs {
class TreeWeightEditor;
}

namespace pbs::gui {

/// What the window shows now, so a source computes only that (a tab renders only what it shows).
struct ViewRequest {
  int selected_robot = 1;  ///< 1..5
  bool want_map = false;   ///< the Heat Maps tab is visible
  /// Show the selected robot's map in this player state instead of its own ("" for its own).
  std::string map_state;
};

/// One opponent robot as the simulator knows it (the simulator's truth; only the embedded
/// match has it, and only people playing against PBS use it).
struct TruthRobot {
  int team = 0, id = 0;
  sdk::Pose pose;
};

/// Where a replay is in its log (Frame::replay; replay.h has the source).
struct ReplayPosition {
  std::int64_t tick = -1;  ///< index of the tick shown (-1 before the first)
  std::int64_t tick_count = 0;
  double start_s = 0, end_s = 0;  ///< log times of the first and the last tick
  bool rerun = false;             ///< rerun_decision is filled (the comparison is on)
  /// The weights changed since the re-run started (it restarts when re-run is pressed again).
  bool rerun_stale = false;
  std::string note;      ///< what the replay cannot show as recorded ("" when nothing)
  std::string log_path;  ///< the log replayed (the Plots tab reads its kicks)
};

/// One moment of the base station, as the window draws it.
struct Frame {
  std::uint64_t serial = 0;  ///< counts frames of one source; 0: nothing yet
  std::string source;        ///< "sim", "udp", "replay"
  double time_s = 0;         ///< of the tick (simulated time in the embedded match)
  sdk::Field field;
  /// The decision record of the tick as JSON: DecisionToJson plus the station's keys (the same
  /// text a log records). Null before the first tick.
  Json decision;
  /// In replay with a re-run: the decision the current strategy makes on the same inputs.
  Json rerun_decision;
  /// The newest report of every robot heard from (kept when a robot goes quiet, so its box
  /// shows the last diagnostics), in robot id order.
  std::vector<RobotReport> reports;
  std::vector<link::RobotLinkStats> link;  ///< per configured robot
  std::array<link::PidStatus, 5> pid{};    ///< by robot id - 1 (empty without a debug channel)
  // The RefBox.
  /// "embedded", "connected", "silent", "disconnected", "off", "replay"; a station adds how
  /// many RefBox messages it refused (" (3 rejected)")
  std::string refbox_state;
  std::string refbox_last_command;
  std::array<int, 2> score{};  ///< ours, theirs
  int half = 0;
  double game_time_s = 0;  ///< since the match started
  // The loop.
  double tick_us = 0;             ///< the strategy tick (Decision::timing.total)
  double loop_us = 0;             ///< a whole step of the source (physics included in the sim)
  double real_time_factor = 0;    ///< simulated seconds per wall second (sim), 1 live
  std::string log_path;           ///< "" when not recording
  std::string log_error;          ///< why logging stopped (a full disk); the match goes on
  std::string tree_reload_error;  ///< the last refusal of an edited tree file
  /// Plugin calls of our strategy that failed since the start (they fall back; the match goes
  /// on), and the newest fault as one line ("" before the first). A replay has none of its own:
  /// the recorded decision's "faults" say what failed at that tick.
  std::uint64_t plugin_faults = 0;
  std::string last_plugin_fault;
  bool finished = false;  ///< the match or the log is over
  /// The selected robot's heat map (ViewRequest::want_map), and for which robot.
  bool has_map = false;
  int map_robot = 0;
  MapSnapshot map;
  std::string map_error;  ///< why there is no map for ViewRequest::map_state ("" when none)
  /// The Heat Maps tab's live tuning (only with ViewRequest::want_map, so other tabs pay
  /// nothing): read from the source's TreeWeightEditor on the worker, where it lives.
  struct Tuning {
    bool available = false;                  ///< the editor exists; else `error` says why
    std::string error;                       ///< the editor could not be made or read
    std::string path;                        ///< the player tree's file
    std::string save_path;                   ///< where Save writes (TreeWeightEditor::save_path)
    std::vector<std::string> player_states;  ///< TreeWeightEditor::States()
    std::vector<std::string> base_maps;      ///< TreeWeightEditor::BaseMaps()
    /// The state the map shows (ViewRequest::map_state, or the robot's own) and its weights as
    /// its leaf names them (a base map it does not name weighs 0).
    std::string shown_state;
    std::vector<std::pair<std::string, double>> shown_weights;
    bool dirty = false;  ///< edits not saved yet
  } tuning;
  /// The base maps' parameters as the strategy's heat-map engine uses them (with
  /// ViewRequest::want_map): the Heat Maps tab's parameter trackbars. A change is precomputed on
  /// the engine's worker thread and swapped in at a later tick (HeatMapEngine::
  /// SetParamsInBackground), so the tick never waits for it.
  struct MapParameter {
    std::string name, unit, description;
    bool whole = false;    ///< an integer or a boolean (0 or 1): whole steps only
    bool boolean = false;  ///< a boolean: a config writes it true or false
    double min = 0, max = 0, value = 0;
  };
  struct MapParams {
    std::string map;
    std::vector<MapParameter> parameters;
  };
  /// The maps that have parameters, in the engine's order; each value as last asked for (in use,
  /// or being precomputed: map_params_pending).
  std::vector<MapParams> map_params;
  bool map_params_pending = false;
  /// The strategy's top config layer (StrategyConfig::file): "Save parameters" writes to
  /// DefaultParamsSavePath of it.
  std::string strategy_config_file;
  /// Refused changes since the start (HeatMapEngine::param_error_count) and the last few
  /// messages: a window that skips frames still sees each refusal once.
  std::uint64_t map_param_error_count = 0;
  std::vector<std::string> map_param_errors;
  /// Manual commands in force (Skills tab, Control), by robot id - 1.
  std::array<std::optional<sdk::SkillCommand>, 5> manual{};
  /// The opponent robots as the simulator knows them (the embedded match only, empty
  /// otherwise): where a person who starts driving one takes its heading from.
  std::vector<TruthRobot> truth;
  /// Set by a replay only.
  std::optional<ReplayPosition> replay;
  /// Where each robot serves its cameras ("HOST:PORT", the vision service, docs/vision.md), by
  /// robot id - 1; "" where it does not, and `vision_note` says why (no vision_port in the
  /// network config, a replay, a build without gRPC).
  std::array<std::string, 5> vision{};
  std::string vision_note;
  /// The skills the source's strategy knows (names, roles, arguments, how to draw them); null
  /// before a strategy is loaded.
  std::shared_ptr<const SkillRegistry> skills;
};

/// The base station loop behind the window. Every method is called from one thread (the
/// runner's worker), except where said.
class Source {
 public:
  virtual ~Source() = default;
  /// One tick (the robots' period). False once the match or the log is over.
  virtual bool Step() = 0;
  /// The snapshot of the last tick, with what `view` asks for.
  virtual void Fill(Frame& frame, const ViewRequest& view) = 0;
  /// Seconds between ticks at normal speed.
  virtual double period_s() const { return 0.04; }
  /// Between two ticks, waits at most `timeout_s` doing what the source needs done meanwhile
  /// (a station reads its robots' sockets, so a flood cannot overflow them) and returns true;
  /// false when it has nothing to do (the runner then simply sleeps).
  virtual bool Idle(double /*timeout_s*/) { return false; }

  /// Our strategy (trees, maps, live tuning); null where there is none.
  virtual Strategy* strategy() = 0;
  /// The tuning editor of our player tree (null without a strategy).
  virtual TreeWeightEditor* weights() { return nullptr; }
  /// A RefBox command from the GUI's buttons, for team 0 (ours), 1 (theirs) or -1 (both).
  /// Sent through the RefBox protocol (the emulator's TCP server for a station). Returns "" or
  /// why it cannot be sent.
  virtual std::string SendRefbox(sdk::RefboxCommand command, int team) = 0;
  /// Replaces the strategy's command of our robot `id` until cleared (nullopt); `team` 1 drives
  /// an opponent robot (the embedded match only). Returns "" or why not.
  virtual std::string SetManualCommand(int team, int id,
                                       std::optional<sdk::SkillCommand> command) = 0;
  /// The robot link's PID debug channel (null where there is none).
  virtual link::RobotLink* link() { return nullptr; }
  /// F12: forget every robot's link state.
  virtual void ResetCommunication() {}
  /// F6 / Esc: flush and close the log. Returns its path ("" when not recording).
  virtual std::string CloseLog() { return ""; }
};

/// The embedded default: the in-process simulated match (PBS against `opponent`).
struct SimSourceOptions {
  std::uint32_t seed = 1;
  std::string opponent = "pbs";  ///< "pbs", "ball-chaser", "static"
  double duration_s = 1200;
  std::string config_path;  ///< "" for the shipped config
  std::string codec = "native";
  bool record = false;
  std::string log_folder = ".";
};
/// Throws pbs::Error for a bad option or config.
std::unique_ptr<Source> MakeSimSource(const SimSourceOptions& options);

/// `--backend udp`: a Station on UDP (real robots or `pbs sim`), with the RefBox emulator the
/// RefBox buttons speak through, or a real RefBox at `refbox`.
struct StationSourceOptions {
  std::string config_path;
  std::string network_path;
  std::string refbox;  ///< "HOST:PORT" of a real RefBox; "" runs the local emulator
  /// Added to every port of the network config (link::ApplyPortOffset), as `pbs station
  /// --port-offset` does: the GUI of a second team or simulator on the same machine.
  int port_offset = 0;
  bool record = true;
  std::string log_folder = ".";
};
std::unique_ptr<Source> MakeStationSource(const StationSourceOptions& options);

}  // namespace pbs::gui
