// `pbs station`: the base station without a window. Loads the network config and the strategy
// config, connects to the RefBox, runs the strategy tick at the robots' rate on what they report,
// sends their commands, records the match and prints the link state once a second. The loop
// itself is pbs::Station (pbs/core/station.h), which the GUI wraps too.
#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/realtime.h"
#include "pbs/core/recorder.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/station.h"
#include "pbs/core/strategy.h"

namespace pbs::app {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnStopSignal(int) {
  g_stop.store(true);
}

}  // namespace

int RunStation(const Args& args) {
  ArgParser p(
      "pbs station",
      "The base station loop without a window: loads the network config, connects to the "
      "RefBox, runs the strategy tick on what the robots report, sends their commands and "
      "records the match. Stops on Ctrl-C (SIGINT) or SIGTERM, flushing the log.",
      "[--network FILE [--port-offset N]] [--config FILE] [--refbox HOST:PORT | --no-refbox] "
      "[--rate HZ] "
      "[--log FILE | --log-dir DIR | --no-log] [--duration S] [--realtime] [--loopback-only] "
      "[--json]");
  p.Option("--config", "FILE", "strategy config (default: the shipped config/strategy.json)")
      .Option("--network", "FILE",
              "network config (default: config/network/loopback.json of the share folder)")
      .Option("--port-offset", "N",
              "add N to every port of the network config (a second team or simulator on this "
              "machine: 1000)")
      .Option("--refbox", "HOST:PORT", "the RefBox (default: the network config's)")
      .Switch("--no-refbox", "run without a RefBox (play goes on as after START)")
      .Option("--rate", "HZ", "ticks per second (default 25, the robots' rate)")
      .Option("--log", "FILE", "record the match into FILE")
      .Option("--log-dir", "DIR",
              "record into a new dated file in DIR (default: ~/.local/state/pbs/logs, or "
              "$XDG_STATE_HOME/pbs/logs)")
      .Switch("--no-log", "do not record")
      .Option("--duration", "S", "stop by itself after S seconds")
      .Switch("--realtime",
              "tick under SCHED_FIFO with the memory locked (root, CAP_SYS_NICE or an rtprio "
              "limit), so that other processes cannot delay a tick; refused, it runs on and says "
              "why")
      .Switch("--loopback-only", "refuse to send anything outside 127.0.0.0/8 (tests)")
      .Switch("--json", "print the status as one JSON object per line")
      .Positionals(0, 0);
  if (!p.Parse(args)) return 0;
  if (p.Has("--refbox") && p.Has("--no-refbox"))
    throw UsageError("pbs station: --refbox and --no-refbox exclude each other");
  if (p.Has("--no-log") && (p.Has("--log") || p.Has("--log-dir")))
    throw UsageError("pbs station: --no-log excludes --log and --log-dir");
  const double duration_s = p.Number("--duration", 0, 0, 1e7, "seconds");

  const std::string network_path =
      p.Has("--network") ? p.Value("--network") : link::DefaultNetworkConfigPath();
  link::NetworkConfig network = link::LoadNetworkConfig(network_path);
  link::ApplyPortOffset(network, static_cast<int>(p.Integer("--port-offset", 0, -65535, 65535)));
  const std::string config_path = p.Value("--config");
  const StrategyConfig config = LoadStrategyConfigOrDefault(config_path);
  PluginHost host;
  PreparePluginHost(host, config);
  Strategy strategy(config, host);

  StationOptions options;
  options.rate_hz = p.Number("--rate", 25, 1, 1000, "ticks per second");
  options.use_refbox = !p.Has("--no-refbox");
  if (p.Has("--refbox")) {
    refbox::ClientOptions co;
    refbox::ParseRefboxAddress(p.Value("--refbox"), &co);
    options.refbox_host = co.host;
    options.refbox_port = co.port;
  }
  options.record = !p.Has("--no-log");
  options.log_path = p.Value("--log");
  if (options.record && options.log_path.empty())
    options.log_folder = p.Has("--log-dir") ? p.Value("--log-dir") : DefaultLogFolder();
  options.strategy_config_path = config.file;
  options.network_config_path = network_path;

  link::UdpNetwork udp(p.Has("--loopback-only"));
  Station station(options, network, strategy, udp);
  const bool json = p.Has("--json");
  if (!json)
    std::cout << "pbs station: " << network.robots.size() << " robots, codec " << network.codec
              << ", network " << network_path
              << (network.port_offset != 0 ? " (ports +" + std::to_string(network.port_offset) + ")"
                                           : std::string())
              << ", " << options.rate_hz << " Hz"
              << (station.recorder() ? ", log " + station.recorder()->path() : ", no log")
              << std::endl;

  // The tick runs on this thread (and writes the log's records): real-time scheduling, when
  // asked, from here on. The RefBox client's thread, started above, keeps its ordinary one.
  std::optional<RealtimeResult> realtime;
  if (p.Has("--realtime")) {
    realtime = EnterRealtime(kRealtimePriority);
    if (!realtime->ok())
      std::cerr << "pbs station: --realtime: " << realtime->Describe(kRealtimePriority)
                << "; running without it\n";
    else if (!json)
      std::cout << "pbs station: " << realtime->Describe(kRealtimePriority) << std::endl;
  }

  g_stop.store(false);
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  StationStatus last;
  station.Run([] { return !g_stop.load(); }, duration_s,
              [&](const StationStatus& s) {
                last = s;
                if (json)
                  std::cout << StatusToJson(s).dump() << std::endl;
                else
                  std::cout << FormatStatus(s) << std::flush;
              });
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  // The closing summary: how long it ran, the score as the RefBox counted it, each robot's link.
  const GameStateMachine& game = strategy.game_state();
  if (station.recorder()) station.recorder()->Flush();
  const std::string log = station.recorder() ? station.recorder()->path() : "";
  if (json) {
    Json robots = Json::array();
    for (const link::RobotLinkStats& r : last.robots)
      robots.push_back({{"id", r.robot_id},
                        {"state", link::LinkStateName(r.state)},
                        {"accepted", r.accepted},
                        {"loss_pct", r.loss_pct},
                        {"lost_s", r.lost_s}});
    // The last line stays a status (readers take the last line as the final status), with the
    // summary added to it.
    Json closing = StatusToJson(last);
    closing["summary"] = {
        {"time_s", last.time_s},
        {"ticks", last.ticks},
        {"late_ticks", last.late_ticks},
        {"start_lag_max_us", last.start_lag_run_max_us},
        {"score", {game.score_ours(), game.score_theirs()}},
        {"refbox_events", last.refbox_events},
        {"robots", robots},
        {"log", log},
        {"realtime", realtime ? Json(realtime->Describe(kRealtimePriority)) : Json(nullptr)}};
    std::cout << closing.dump() << std::endl;
  } else {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    out << "pbs station: stopped after " << last.time_s << " s, " << last.ticks << " ticks ("
        << last.late_ticks << " late, started at most " << last.start_lag_run_max_us / 1000
        << " ms after their time); score " << game.score_ours() << " : " << game.score_theirs()
        << " (ours : theirs, from the RefBox, " << last.refbox_events << " events)\n";
    for (const link::RobotLinkStats& r : last.robots)
      out << "  robot " << r.robot_id << ": " << link::LinkStateName(r.state) << ", " << r.accepted
          << " reports, loss " << r.loss_pct << "%, lost for " << r.lost_s << " s\n";
    out << "  log: "
        << (log.empty() ? "none" : log + " (" + std::to_string(last.log_records) + " records)")
        << "\n";
    std::cout << out.str() << std::flush;
  }
  return 0;
}

}  // namespace pbs::app
