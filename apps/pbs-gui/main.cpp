// `pbs-gui`: the base station window. By default it opens on the embedded simulated match (PBS
// against a second PBS), so a new user sees PBS play at once; `--backend udp` drives real robots
// or `pbs sim` through the network config; `--replay LOG` plays a match log back (also from
// File > Open log...). `--screenshots DIR` saves every tab after a few seconds of the match
// (embedded, replayed, or over UDP in real time) and exits (the pictures in docs/screenshots/
// come from it).
#include <QApplication>
#include <QDir>
#include <QRegularExpression>
#include <QScreen>
#include <QTabWidget>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/recorder.h"
#include "pbs/gui/main_window.h"
#include "pbs/gui/replay.h"
#include "pbs/gui/replay_bar.h"
#include "pbs/gui/runner.h"
#include "pbs/gui/source.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnStopSignal(int) {
  g_stop.store(true);
}

struct Size {
  int w = 0, h = 0;
};

Size ParseSize(const std::string& v) {
  // strtol, not sscanf's %d: a width beyond int must be refused, not undefined.
  const char* p = v.c_str();
  char* end = nullptr;
  const long w = std::strtol(p, &end, 10);
  long h = 0;
  bool ok = end != p && *end == 'x';
  if (ok) {
    p = end + 1;
    h = std::strtol(p, &end, 10);
    ok = end != p && *end == '\0';
  }
  if (!ok || w < 320 || h < 240 || w > 7680 || h > 4320)
    throw pbs::UsageError("--size: expected WIDTHxHEIGHT such as 1920x1080, not '" + v + "'");
  return Size{static_cast<int>(w), static_cast<int>(h)};
}

int Run(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  pbs::ArgParser p(
      "pbs-gui",
      "The base station window: the match on the field, the robots' information boxes, the "
      "strategy's trees and heat maps with live tuning, skills and PID by hand, the local RefBox.",
      "[--backend sim|udp | --replay LOG] [--config FILE] [--network FILE [--port-offset N]] "
      "[--refbox HOST:PORT] "
      "[--seed N] [--opponent KIND] [--duration S] [--speed X] [--log-dir DIR | --no-log] "
      "[--robot-commit HASH] [--mute] [--robot N] [--size WxH] [--screenshots DIR [--at S]]");
  p.Option("--backend", "KIND",
           "sim (default): the embedded simulated match; udp: robots or `pbs sim` over UDP")
      .Option("--replay", "LOG",
              "play a match log back (seek, events, re-run the strategy with edited weights)")
      .Option("--config", "FILE",
              "strategy config (default: the shipped config/strategy.json; for --replay the "
              "log's own)")
      .Option("--network", "FILE", "network config for --backend udp (default: loopback)")
      .Option("--port-offset", "N",
              "with --backend udp: add N to every port of the network config, as `pbs station "
              "--port-offset` (a second team or simulator on this machine)")
      .Option("--refbox", "HOST:PORT",
              "a real RefBox for --backend udp (default: the window's own RefBox emulator)")
      .Option("--seed", "N", "seed of the embedded match (default 1)")
      .Option("--opponent", "KIND", "the embedded match's opponent: pbs, ball-chaser, static")
      .Option("--duration", "S", "length of the embedded match in simulated seconds (default 1200)")
      .Option("--speed", "X",
              "embedded match or replay speed, 1 = real time (default 1; 0 as fast as it goes)")
      .Option("--log-dir", "DIR",
              "record the match into a new dated log in DIR (default: ~/.local/state/pbs/logs, "
              "or $XDG_STATE_HOME/pbs/logs)")
      .Switch("--no-log", "do not record")
      .Option("--robot-commit", "HASH",
              "the code version the robots should run (default: the one most robots report)")
      .Switch("--mute", "start with the spoken alerts muted")
      .Option("--robot", "N", "the robot selected at the start, 1-5 (default 1)")
      .Option("--size", "WxH", "window size (default: most of the screen)")
      .Option("--screenshots", "DIR",
              "run the match (embedded, replayed, or over UDP in real time) for --at seconds, "
              "save every tab as PNG into DIR, exit")
      .Option("--at", "S", "seconds of the match (or the log) before --screenshots (default 30)")
      .Positionals(0, 0);
  if (!p.Parse(args)) return 0;
  const std::string backend = p.Value("--backend", "sim");
  if (backend != "sim" && backend != "udp")
    throw pbs::UsageError("--backend: expected sim or udp, not '" + backend + "'" +
                          pbs::DidYouMean(backend, {"sim", "udp"}));
  if (p.Has("--no-log") && p.Has("--log-dir")) throw pbs::UsageError("--no-log excludes --log-dir");
  const bool screenshots = p.Has("--screenshots");
  const double speed = p.Number("--speed", 1, 0, 1000, "a factor");
  if (speed > 0 && speed < 0.01)
    throw pbs::UsageError("pbs-gui: --speed expects 0 or a factor in [0.01, 1000], got '" +
                          p.Value("--speed") + "'");
  const long seed = p.Integer("--seed", 1, 0, 0xFFFFFFFFL);
  Size size;
  if (p.Has("--size")) size = ParseSize(p.Value("--size"));
  const long robot = p.Integer("--robot", 1, 1, 5);

  std::unique_ptr<pbs::gui::Source> source;
  if (p.Has("--replay")) {
    for (const char* o : {"--backend", "--network", "--port-offset", "--refbox", "--seed",
                          "--opponent", "--duration", "--log-dir", "--no-log"})
      if (p.Has(o)) throw pbs::UsageError(std::string("--replay excludes ") + o);
    pbs::gui::ReplaySourceOptions o;
    o.log_path = p.Value("--replay");
    o.config_path = p.Value("--config");
    source = std::make_unique<pbs::gui::ReplaySource>(o);
  } else if (backend == "sim") {
    if (p.Has("--port-offset")) throw pbs::UsageError("--port-offset is for --backend udp");
    pbs::gui::SimSourceOptions o;
    o.seed = static_cast<std::uint32_t>(seed);
    o.opponent = p.Value("--opponent", "pbs");
    o.duration_s = p.Number("--duration", 1200, 1, 1e6, "simulated seconds");
    o.config_path = p.Value("--config");
    o.record = !p.Has("--no-log") && !screenshots;
    if (o.record)
      o.log_folder = p.Has("--log-dir") ? p.Value("--log-dir") : pbs::DefaultLogFolder();
    source = pbs::gui::MakeSimSource(o);
  } else {
    if (p.Has("--opponent") || p.Has("--seed"))
      throw pbs::UsageError("--opponent and --seed are for --backend sim");
    pbs::gui::StationSourceOptions o;
    o.config_path = p.Value("--config");
    o.network_path = p.Value("--network");
    o.refbox = p.Value("--refbox");
    o.port_offset = static_cast<int>(p.Integer("--port-offset", 0, -65535, 65535));
    o.record = !p.Has("--no-log");
    if (o.record)
      o.log_folder = p.Has("--log-dir") ? p.Value("--log-dir") : pbs::DefaultLogFolder();
    source = pbs::gui::MakeStationSource(o);
  }

  QApplication app(argc, argv);
  pbs::gui::WindowOptions wo;
  wo.expected_commit = p.Value("--robot-commit");
  wo.speech = !screenshots;
  pbs::gui::WindowHost host(std::move(source), wo);
  pbs::gui::Runner& runner = host.runner();
  pbs::gui::MainWindow& window = host.window();
  if (p.Has("--mute")) window.SetMuted(true);
  window.controller().SelectRobot(static_cast<int>(robot));
  if (size.w > 0) {
    window.resize(size.w, size.h);
  } else if (QScreen* screen = app.primaryScreen()) {
    const QRect r = screen->availableGeometry();
    window.resize(r.width() * 9 / 10, r.height() * 9 / 10);
  }
  window.show();

  if (screenshots) {
    // Deterministic: tick the match on this thread to the moment, then grab every tab.
    const double at_s = p.Number("--at", 30, 0, 1e5, "seconds");
    const QString dir = QString::fromStdString(p.Value("--screenshots"));
    if (!QDir().mkpath(dir)) throw pbs::Error("--screenshots: cannot create " + dir.toStdString());
    // Every frame is shown, as it would be live, so the Plots tab has its history. Over UDP the
    // robots (or `pbs sim`) run in real time: the ticks are paced at 25 Hz.
    const bool udp = backend == "udp" && !p.Has("--replay");
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < static_cast<int>(at_s * 25) && runner.Step(); ++i) {
      window.Pump();
      if (udp) std::this_thread::sleep_until(start + std::chrono::milliseconds(40 * (i + 1)));
    }
    runner.Refresh();
    if (udp && (!runner.frame() || runner.frame()->reports.empty()))
      std::cerr << "pbs-gui: warning: no robot reported over UDP in " << at_s
                << " s (is `pbs sim` or are the robots running, with the same network config and "
                   "--port-offset?)\n";
    const QString suffix = size.w > 0 ? QString("-%1x%2").arg(size.w).arg(size.h) : QString();
    const QString prefix = p.Has("--replay") ? "replay-" : "";
    for (int i = 0; i < window.tabs()->count(); ++i) {
      window.tabs()->setCurrentIndex(i);
      runner.Refresh();
      window.Pump();
      app.processEvents();
      static_cast<pbs::gui::Tab*>(window.tabs()->widget(i))->WaitForContent(10000);
      QString name = window.tabs()->tabText(i).section(' ', 1).toLower();
      name.replace(QRegularExpression("[^a-z0-9]+"), "-");
      const QString file = dir + "/" + prefix + name + suffix + ".png";
      if (!window.grab().save(file)) throw pbs::Error("cannot write " + file.toStdString());
      std::cout << file.toStdString() << "\n";
    }
    return 0;
  }
  if (auto* bar = dynamic_cast<pbs::gui::ReplayBar*>(window.replay_bar()))
    bar->SetSpeed(speed);  // the bar's speed box shows it
  else
    runner.SetSpeed(speed);
  runner.Start();
  // Ctrl-C or SIGTERM closes the window as F6 does: the log is flushed and named.
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  QTimer stop_poll;
  QObject::connect(&stop_poll, &QTimer::timeout, [&] {
    if (g_stop.load()) window.close();
  });
  stop_poll.start(50);
  return app.exec();
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit stops the log, not the window
  try {
    return Run(argc, argv);
  } catch (const pbs::Error& e) {
    // A bad flag or a bad file (config, network config, log) is the user's to fix: exit 2. The
    // flag parser's own messages already start with the program's name.
    const std::string what = e.what();
    std::cerr << (what.rfind("pbs-gui: ", 0) == 0 ? "" : "pbs-gui: ") << what << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pbs-gui: " << e.what() << "\n";
    return 1;
  }
}
