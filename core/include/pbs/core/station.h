// The base station loop without a window (`pbs station`, and what the GUI wraps): at the robots'
// rate it polls the robot link, takes the RefBox's events, runs the strategy tick on them, sends
// every robot its command, hands the RefBox our world state, and records all of it (every packet
// in and out, the RefBox traffic both ways, each tick's decision record) in a match log. Its
// status says how the loop keeps time, how each robot's link is, and which plugins failed.
// The other half of a log is elsewhere: station_rerun.h re-runs the strategy on a station's
// recorded inputs, decision_diff.h says how the new decisions differ from the recorded ones.
// Not for windows, plots or people: the GUI draws what StationStatus and the decisions say.
//
// Threading: one thread drives a Station (Step or Run); the RefBox client and the recorder have
// their own locking.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pbs/core/calibration.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/recorder.h"
#include "pbs/core/strategy.h"

namespace pbs {

namespace refbox {
class Client;
struct RefboxEvent;
}  // namespace refbox

/// The key a station adds to each decision record: how many RefBox events that tick consumed
/// (they are in the log as RefBox traffic; a re-run takes the same number, since a message can
/// arrive between a tick's taking its events and its record being written).
inline constexpr const char* kRefboxEventsKey = "refbox_events";

struct StationOptions {
  double rate_hz = 25;  ///< ticks per second (the robots report at 25 Hz)
  /// Connect to the RefBox at this address ("" host: the network config's refbox address and
  /// port). With use_refbox false the station runs without one (RefBox state stays at START).
  bool use_refbox = true;
  std::string refbox_host;
  std::uint16_t refbox_port = 0;
  /// Record a log: `log_path`, or a new dated file in `log_folder`.
  bool record = true;
  std::string log_path;
  std::string log_folder = ".";
  /// The files the run used, named (with their text) in the log header.
  std::string strategy_config_path;
  std::string network_config_path;
};

/// The station's figures over the last status period.
struct StationStatus {
  double time_s = 0;        ///< seconds since the station started
  std::uint64_t ticks = 0;  ///< since the start
  int period_ticks = 0;     ///< in this period
  double tick_mean_us = 0;  ///< the strategy tick (Decision::timing.total), this period
  double tick_max_us = 0;
  double loop_mean_us = 0;  ///< a whole step: poll, tick, send, world state, record
  double loop_max_us = 0;
  std::uint64_t late_ticks = 0;  ///< since the start: steps that started a whole period late
  /// How long after its due time a step started: the largest this period, and since the start
  /// (what a busy machine or an ordinary priority costs the period; `--realtime` is the cure).
  double start_lag_max_us = 0;
  double start_lag_run_max_us = 0;
  std::vector<link::RobotLinkStats> robots;
  std::string refbox;               ///< "off", "disconnected", "connecting", "connected", "silent"
  std::string refbox_last_command;  ///< "" before the first
  std::uint64_t refbox_events = 0;  ///< since the start
  std::uint64_t refbox_messages = 0;  ///< RefBox messages received since the start
  std::uint64_t refbox_rejected = 0;  ///< of them refused (not JSON, unknown command, oversize)
  std::string refbox_last_error;      ///< why the last one was refused ("" when none)
  std::string log_path;               ///< "" when not recording
  std::uint64_t log_records = 0;
  /// Why logging stopped (a full disk: Recorder::failure()); "" while the log is written. The
  /// station goes on playing without it.
  std::string log_error;
  std::string game_leaf;          ///< of the last tick
  std::string tree_reload_error;  ///< the last refusal of a changed tree file ("" when none)
  /// Plugin calls that failed since the start (plugin_faults.h), in all and by plugin, and the
  /// newest fault as one line ("" before the first). The tick goes on through them.
  std::uint64_t plugin_faults = 0;
  std::map<std::string, std::uint64_t> plugin_faults_by_plugin;
  std::string last_plugin_fault;
};

/// One JSON object (`pbs station --json` prints one a line).
Json StatusToJson(const StationStatus& status);
/// A few lines for people: one for the station, one per robot.
std::string FormatStatus(const StationStatus& status);

/// The RefBox events as the strategy tick takes them.
std::vector<RefboxInput> ToRefboxInputs(const std::vector<refbox::RefboxEvent>& events);

/// Our team's RefBox address for a base station at `base_station` (the /24 rule; the loopback
/// team for anything the rule does not cover).
std::string TeamAddressFor(std::uint32_t base_station);

/// @code
///   pbs::link::UdpNetwork udp;
///   pbs::Station station(options, network_config, strategy, udp);
///   station.Run([&] { return !stop; }, 0, [](const StationStatus& s) { Print(s); });
/// @endcode
class Station {
 public:
  /// Opens the robot link on `network`, creates the log (header: version, commit, both configs)
  /// and starts the RefBox client. `strategy` and `network` must outlive the station. Throws
  /// pbs::Error when a socket cannot be bound or the log cannot be created.
  Station(StationOptions options, link::NetworkConfig network_config, Strategy& strategy,
          link::Network& network);
  ~Station();  ///< stops the RefBox client, flushes and closes the log
  Station(const Station&) = delete;
  Station& operator=(const Station&) = delete;

  /// One tick now: Poll -> Tick -> Send every command -> world state to the RefBox -> record.
  const Decision& Step();

  /// Steps at rate_hz until `keep_running` says no or `duration_s` (> 0) has passed, calling
  /// `on_status` once a second (and once at the end). Missed ticks are skipped, not caught up.
  void Run(const std::function<bool()>& keep_running, double duration_s,
           const std::function<void(const StationStatus&)>& on_status);

  /// The figures since the last call (the period ones restart).
  StationStatus TakeStatus();

  /// Seconds since the station started (the clock of the link, the ticks and the log).
  double Now() const;
  link::RobotLink& link() { return *link_; }
  Strategy& strategy() { return strategy_; }
  /// From the next Step on, robot `id` is sent `command` in place of the strategy's, until
  /// cleared with nullopt (the GUI's Skills tab and the Control skill). The decision record
  /// still holds what the strategy decided.
  void SetManualCommand(int id, std::optional<sdk::SkillCommand> command);
  /// The reports the last Step took (the newest of each robot that sent one).
  const std::vector<RobotReport>& reports() const { return reports_; }
  /// nullptr when not recording / without a RefBox.
  Recorder* recorder() { return recorder_.get(); }
  refbox::Client* refbox() { return client_.get(); }
  const link::NetworkConfig& network_config() const { return network_config_; }

 private:
  StationOptions options_;
  link::NetworkConfig network_config_;
  Strategy& strategy_;
  double start_steady_s_ = 0;
  std::unique_ptr<Recorder> recorder_;
  KickEventLog kicks_;  // our kicks for the log's kick records (calibration)
  std::unique_ptr<link::RobotLink> link_;
  std::unique_ptr<refbox::Client> client_;
  std::vector<RobotReport> reports_;
  std::map<int, sdk::SkillCommand> manual_;  // by robot id
  std::map<int, double> battery_pct_;        // each robot's last reported battery, for the RefBox
  std::uint64_t ticks_ = 0, late_ticks_ = 0, refbox_events_ = 0;
  int period_ticks_ = 0;
  double tick_sum_us_ = 0, tick_max_us_ = 0, loop_sum_us_ = 0, loop_max_us_ = 0;
  double start_lag_max_us_ = 0, start_lag_run_max_us_ = 0;
  std::string tree_reload_error_;
  // Datagrams the link dropped since the last Step, by robot and log channel: they are logged
  // as counts (LogRecordType::kDrops), not copies, so a flood cannot fill the disk.
  std::map<std::pair<int, LogChannel>, link::DropCounts> pending_drops_;
};

}  // namespace pbs
