// `pbs refbox`: the RefBox emulator. Serves the league's protocol on a TCP port, runs a script of
// commands (a file, checked whole before serving, or standard input, line by line), and checks
// and counts the world states the base stations send back.
#include <chrono>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/script.h"
#include "pbs/core/refbox/server.h"
#include "pbs/core/world_json.h"

namespace pbs::app {

namespace {

std::string CheckedAddress(const ArgParser& p, const std::string& flag,
                           const std::string& fallback) {
  const std::string value = p.Value(flag, fallback);
  if (!link::ParseIpv4(value))
    throw UsageError("pbs refbox: " + flag + " expects a team address like 224.16.32.49, got '" +
                     value + "'");
  return value;
}

}  // namespace

int RunRefbox(const Args& args) {
  ArgParser p("pbs refbox",
              "A RefBox emulator (server) speaking the MSL protocol, scripted from a file or "
              "standard input.",
              "[SCRIPT|-] [--port N] [--bind ADDR] [--team ADDR] [--opponent ADDR] [--clients N] "
              "[--linger SECONDS] [--json]");
  p.Option("--port", "N", "TCP port to listen on (default 28097; 0 picks a free one)")
      .Option("--bind", "ADDR", "address to listen on (default 127.0.0.1; 0.0.0.0 for a network)")
      .Option("--team", "ADDR", "the team 'ours' means (default 224.16.32.127, the loopback team)")
      .Option("--opponent", "ADDR", "the team 'theirs' means (default 224.16.32.126)")
      .Option("--clients", "N", "base stations to wait for before the script starts (default 1)")
      .Option("--linger", "SECONDS", "keep serving after the script ends (default 0.5)")
      .Switch("--json", "print one JSON object a line for machines")
      .Positionals(0, 1)
      .Epilog(
          "Script lines: a protocol command (STOP, START, DROP_BALL, ...); team commands name a\n"
          "team: 'KICKOFF ours', 'GOAL theirs', 'CORNER 224.16.32.49'; SUBSTITUTION and IS_ALIVE\n"
          "add a robot id: 'SUBSTITUTION ours 3'; 'wait 1.5' pauses; 'raw TEXT' sends TEXT as it\n"
          "is; '#' starts a comment. A base station gets WELCOME when it connects, with the team\n"
          "address of its IP (127.0.0.x -> 224.16.32.127, 172.16.N.x -> 224.16.32.N).\n"
          "A script file is checked whole before serving (a bad line exits 2); lines from\n"
          "standard input run as they come, and a bad one is reported and skipped.");
  if (!p.Parse(args)) return 0;
  const bool json = p.Has("--json");
  const std::string team = CheckedAddress(p, "--team", refbox::kLoopbackTeam);
  const std::string opponent = CheckedAddress(p, "--opponent", "224.16.32.126");
  const long port = p.Integer("--port", refbox::kDefaultPort, 0, 65535);
  const long clients = p.Integer("--clients", 1, 0, 1000);
  const double linger_s = p.Number("--linger", 0.5, 0, 86400, "seconds");
  const std::string script_path = p.positionals().empty() ? "-" : p.positionals()[0];
  std::vector<refbox::ScriptStep> steps;
  if (script_path != "-") steps = refbox::ParseScript(ReadTextFile(script_path), script_path);

  std::mutex out_mu;
  auto print = [&](const Json& j, const std::string& text) {
    std::lock_guard lock(out_mu);
    if (json)
      std::cout << j.dump() << std::endl;
    else
      std::cout << text << std::endl;
  };
  refbox::ServerOptions options;
  options.port = static_cast<std::uint16_t>(port);
  options.bind_address = p.Value("--bind", "127.0.0.1");
  options.on_world_state = [&](const refbox::WorldStateReport& r) {
    if (json) {
      Json j{{"event", "world_state"}, {"team", r.team}, {"valid", r.valid}, {"time_s", r.time_s}};
      if (!r.valid) j["reason"] = r.reason;
      print(j, "");
    } else if (!r.valid) {
      print({}, "invalid world state from " + r.team + ": " + r.reason);
    }
  };
  options.on_connection = [&](const std::string& t, bool connected) {
    print({{"event", connected ? "connected" : "disconnected"}, {"team", t}},
          std::string(connected ? "connected: " : "disconnected: ") + t);
  };
  refbox::Server server(options);
  const std::uint16_t bound = server.Start();
  print({{"event", "listening"},
         {"address", options.bind_address},
         {"port", bound},
         {"ours", team},
         {"theirs", opponent}},
        "RefBox emulator on " + options.bind_address + ":" + std::to_string(bound) + " (ours " +
            team + ", theirs " + opponent + ")");
  if (clients > 0) server.WaitForConnections(static_cast<std::size_t>(clients), 1e9);

  auto run = [&](const refbox::ScriptStep& step) {
    switch (step.kind) {
      case refbox::ScriptStep::Kind::kWait:
        std::this_thread::sleep_for(std::chrono::duration<double>(step.wait_s));
        break;
      case refbox::ScriptStep::Kind::kRaw:
        server.SendRaw(step.raw + '\0');
        print({{"event", "sent_raw"}, {"text", step.raw}}, "sent raw " + step.raw);
        break;
      case refbox::ScriptStep::Kind::kCommand: {
        const std::string target = step.team == "ours"     ? team
                                   : step.team == "theirs" ? opponent
                                                           : step.team;
        server.Send(step.command, target, step.robot_id);
        Json j{{"event", "sent"}, {"command", ToString(step.command)}, {"targetTeam", target}};
        if (step.robot_id) j["robotID"] = *step.robot_id;
        std::string text = std::string("sent ") + ToString(step.command);
        if (!target.empty()) text += " " + target;
        if (step.robot_id) text += " robot " + std::to_string(*step.robot_id);
        print(j, text);
        break;
      }
    }
  };
  if (script_path != "-") {
    for (const auto& step : steps) run(step);
  } else {
    int n = 0;
    for (std::string line; std::getline(std::cin, line);) {
      try {
        if (auto step = refbox::ParseScriptLine(line, "-", ++n)) run(*step);
      } catch (const Error& e) {
        std::lock_guard lock(out_mu);
        std::cerr << "pbs refbox: " << e.what() << std::endl;
      }
    }
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, linger_s)));
  server.Stop();
  const refbox::ServerStats s = server.stats();
  print({{"event", "summary"},
         {"connections", s.connections},
         {"commands_sent", s.commands_sent},
         {"world_states_valid", s.world_states_valid},
         {"world_states_invalid", s.world_states_invalid},
         {"dropped_oversize", s.dropped_oversize}},
        "world states: " + std::to_string(s.world_states_valid) + " valid, " +
            std::to_string(s.world_states_invalid) + " invalid; " +
            std::to_string(s.commands_sent) + " commands sent to " + std::to_string(s.connections) +
            " connection(s)");
  return 0;
}

}  // namespace pbs::app
