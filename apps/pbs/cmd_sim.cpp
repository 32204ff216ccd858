#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/server.h"
#include "pbs/sim/camera.h"
#include "pbs/sim/sim_session.h"
#ifdef PBS_HAVE_VISION
#include "pbs/vision/server.h"
#endif

namespace pbs::app {

namespace {
std::atomic<bool> g_sim_stop{false};
extern "C" void OnSimStopSignal(int) {
  g_sim_stop.store(true);
}
}  // namespace

int RunSim(const Args& args) {
  ArgParser p("pbs sim",
              "The simulator as its own process, in real time: our five robots speak the robot "
              "link over UDP where the network config puts real robots, so `pbs station` drives "
              "them as it would drive real ones; the opponent team is driven in-process.",
              "[--network FILE [--port-offset N]] [--config FILE] [--seed N] "
              "[--opponent ball-chaser|static] "
              "[--duration SECONDS] [--referee] [--json]");
  p.Option("--network", "FILE", "network config (default config/network/loopback.json)")
      .Option("--port-offset", "N",
              "add N to every port of the network config (a second simulator on this machine: "
              "1000; give its pbs station the same)")
      .Option("--config", "FILE",
              "strategy config whose plugin folders and skill parameters our robots use "
              "(default: the built-in one)")
      .Option("--seed", "N", "random seed (default 1)")
      .Option("--opponent", "KIND", "ball-chaser (default) or static")
      .Option("--duration", "SECONDS",
              "stop after this long (default: until Ctrl-C or SIGTERM; either way the score "
              "and figures are printed)")
      .Switch("--referee",
              "run the automatic referee and serve its commands as a RefBox (TCP, the network "
              "config's refbox port) to the base stations that connect")
      .Switch("--json", "print the closing figures as JSON");
  if (!p.Parse(args)) return 0;
  link::NetworkConfig net = link::LoadNetworkConfigOrDefault(p.Value("--network"));
  link::ApplyPortOffset(net, static_cast<int>(p.Integer("--port-offset", 0, -65535, 65535)));
  link::ResolveHosts(net);
  sim::SimSessionOptions o;
  o.seed = static_cast<std::uint32_t>(p.Integer("--seed", 1, 0, 0xFFFFFFFFL));
  const std::string opponent = p.Value("--opponent", "ball-chaser");
  if (opponent == "ball-chaser")
    o.opponent = sim::OpponentKind::kBallChaser;
  else if (opponent == "static")
    o.opponent = sim::OpponentKind::kStatic;
  else
    throw UsageError("--opponent: expected ball-chaser or static, not '" + opponent + "'" +
                     DidYouMean(opponent, {"ball-chaser", "static"}));
  const double duration_s = p.Number("--duration", 0, 0, 1e7, "seconds");
  o.referee = p.Has("--referee");
  if (o.referee) o.referee_config.duration_s = duration_s > 0 ? duration_s : 1200;

  // The robots' cameras (docs/vision.md): rendered only for the streams a client asks for.
  sim::CameraFeed feed;
  o.cameras = &feed;
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  sim::SimSession session(o, sim::LoadSkills(host, config), sim::LoadSkills(host));
  sim::SimCameras cameras(feed);
  std::string vision_note;
#ifdef PBS_HAVE_VISION
  std::unique_ptr<vision::Server> vision_server;
  {
    vision::ServerOptions vo;
    for (const link::RobotAddress& a : net.robots)
      if (a.vision_port != 0 && a.id >= 1 && a.id <= sim::kRobotsPerTeam)
        vo.listen.push_back(link::FormatIpv4(a.vision_address) + ":" +
                            std::to_string(a.vision_port));
    if (vo.listen.empty()) {
      vision_note = ", no cameras (no vision_port in the network config)";
    } else {
      vision_server = std::make_unique<vision::Server>(cameras, vo);
      vision_note = ", cameras on " + vo.listen.front() +
                    (vo.listen.size() > 1 ? " .. " + vo.listen.back() : "");
    }
  }
#else
  vision_note = ", no cameras (built without gRPC)";
#endif
  link::UdpNetwork udp;
  std::vector<std::unique_ptr<link::RobotSide>> robots;
  for (int id = 1; id <= sim::kRobotsPerTeam; ++id) {
    if (!net.Find(id))
      throw Error(net.file + ": /robots: no robot " + std::to_string(id) +
                  " (the simulator has five)");
    robots.push_back(std::make_unique<link::RobotSide>(net, id, udp));
  }
  std::unique_ptr<refbox::Server> refbox_server;
  const std::string our_team = refbox::TeamAddressForPeer(link::FormatIpv4(net.base_station));
  if (o.referee) {
    refbox::ServerOptions so;
    so.bind_address = link::FormatIpv4(net.refbox);
    so.port = net.refbox_port;
    refbox_server = std::make_unique<refbox::Server>(so);
    refbox_server->Start();
  }
  std::cerr << "pbs sim: " << net.robots.size() << " robots (" << net.codec << ") from "
            << (net.file.empty() ? "the default network" : net.file) << ", opponent " << opponent
            << (o.referee ? ", referee on RefBox port " + std::to_string(net.refbox_port) : "")
            << vision_note << "\n";

  // Real time: the world is advanced to the wall clock in 5 ms slices; reports go out as the
  // robots' 25 Hz frames come due, commands are read as they arrive.
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<RobotReport> reports;
  std::vector<RobotCommand> commands;
  std::uint64_t sent = 0, received = 0, calls_sent = 0;
  // The score as the world saw the ball cross a goal line (ours first), for the closing summary.
  std::array<int, 2> score{};
  int goals_seen = 0;
  const double slice_s = 0.005;
  // Ctrl-C or SIGTERM ends the run as --duration does: the summary is printed.
  g_sim_stop.store(false);
  std::signal(SIGINT, OnSimStopSignal);
  std::signal(SIGTERM, OnSimStopSignal);
  while ((duration_s <= 0 || session.now_s() < duration_s - 1e-9) && !g_sim_stop.load()) {
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (session.now_s() + slice_s > wall_s) {
      udp.Wait(session.now_s() + slice_s - wall_s);
    }
    for (auto& r : robots) {
      commands.clear();
      r->PollCommands(commands);
      for (const RobotCommand& c : commands) {
        session.SetCommand(c.robot_id, c.command);
        ++received;
      }
      r->ServicePid();
    }
    const double now_wall = std::chrono::duration<double>(Clock::now() - start).count();
    if (session.now_s() + slice_s <= now_wall + 1e-9) {
      reports.clear();
      session.Advance(slice_s, reports);
      for (const RobotReport& r : reports) {
        robots[static_cast<std::size_t>(r.robot_id - 1)]->SendReport(r);
        ++sent;
      }
      const sim::GoalEvent& goal = session.state().last_goal;
      if (goal.count > goals_seen) {
        goals_seen = goal.count;
        if (goal.scoring_team == 0 || goal.scoring_team == 1)
          ++score[static_cast<std::size_t>(goal.scoring_team)];
      }
      for (const sim::RefereeCall& call : session.TakeRefereeCalls()) {
        const std::string target = call.team < 0    ? ""
                                   : call.team == 0 ? our_team
                                                    : std::string("224.16.32.254");
        refbox_server->Send(call.command, target);
        ++calls_sent;
      }
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (refbox_server) refbox_server->Stop();
#ifdef PBS_HAVE_VISION
  if (vision_server) vision_server->Stop();
#endif
  std::uint64_t drops = 0;
  for (const auto& r : robots)
    for (std::uint64_t n : r->drops()) drops += n;
  std::uint64_t frames_sent = 0;
#ifdef PBS_HAVE_VISION
  if (vision_server) frames_sent = vision_server->frames_sent();
#endif
  const sim::SimState& s = session.state();
  if (p.Has("--json")) {
    Json j = {{"sim_s", s.time_s},
              {"score", {score[0], score[1]}},
              {"opponent", opponent},
              {"reports_sent", sent},
              {"commands_received", received},
              {"undecodable_received", drops},
              {"refbox_commands_sent", calls_sent},
              {"camera_frames_sent", frames_sent},
              {"codec", net.codec}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "pbs sim: score " << score[0] << " : " << score[1] << " (ours : " << opponent
              << ")\n";
    std::cout << "pbs sim: " << s.time_s << " s simulated; " << sent << " reports sent, "
              << received << " commands received, " << drops << " undecodable datagrams"
              << (o.referee ? ", " + std::to_string(calls_sent) + " RefBox commands sent" : "")
              << ", " << frames_sent << " camera frames sent\n";
  }
  return 0;
}

}  // namespace pbs::app
