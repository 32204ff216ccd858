// The base station loop (pbs::Station, `pbs station`) end to end: real UDP on loopback with fake
// robots (RobotSide), the in-process RefBox emulator, the real strategy tick with the shipped
// config, the recorder; and the re-run of its logs (pbs::StationRerun, `pbs replay --config`).
// Nothing leaves the machine: every UdpNetwork here refuses destinations outside 127.0.0.0/8.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <thread>

#include "link_test_util.h"
#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/server.h"
#include "pbs/core/station.h"
#include "pbs/core/station_rerun.h"
#include "realtime_rights.h"
#include "station_test_util.h"
#include "test_util.h"
#include "wave_skill_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_station", name);
}

std::string Source(const std::string& rel) {
  return std::string(PBS_SOURCE_DIR) + "/" + rel;
}

using test::FakeTeam;
using test::FillStationPorts;
using test::FreePortTeam;
using test::ReportOf;
using test::RunPbs;

// A network whose sockets keep a copy of every datagram they receive: what the robots got on the
// wire, byte for byte.
class TapNetwork final : public link::Network {
 public:
  explicit TapNetwork(link::Network& inner) : inner_(inner) {}
  std::unique_ptr<link::DatagramSocket> Open(const link::Endpoint& local) override {
    return std::make_unique<Socket>(inner_.Open(local), *this);
  }
  bool Wait(double timeout_s) override { return inner_.Wait(timeout_s); }
  /// Datagrams received on a socket bound to `port`, oldest first.
  std::vector<std::string> Received(std::uint16_t port) {
    std::lock_guard lock(mu_);
    return received_[port];
  }
  void Clear() {
    std::lock_guard lock(mu_);
    received_.clear();
  }

 private:
  class Socket final : public link::DatagramSocket {
   public:
    Socket(std::unique_ptr<link::DatagramSocket> inner, TapNetwork& net)
        : inner_(std::move(inner)), net_(net) {}
    link::Endpoint local() const override { return inner_->local(); }
    bool Receive(link::Datagram& out) override {
      if (!inner_->Receive(out)) return false;
      std::lock_guard lock(net_.mu_);
      net_.received_[local().port].emplace_back(out.bytes.begin(), out.bytes.end());
      return true;
    }
    bool SendTo(std::span<const std::uint8_t> bytes, const link::Endpoint& to) override {
      return inner_->SendTo(bytes, to);
    }

   private:
    std::unique_ptr<link::DatagramSocket> inner_;
    TapNetwork& net_;
  };
  link::Network& inner_;
  std::mutex mu_;
  std::map<std::uint16_t, std::vector<std::string>> received_;
};

StrategyConfig ShippedConfig() {
  return LoadStrategyConfig(Source("config/strategy.json"));
}

void Pause() {
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
}

// One tick with the robots: they report, the station steps, they take their commands.
std::map<int, std::vector<RobotCommand>> TickWithRobots(Station& station, FakeTeam& team) {
  team.Report();
  Pause();  // loopback delivers within microseconds; this is margin
  station.Step();
  Pause();
  return team.Commands();
}

// The scenario of a preset: five fake robots on the preset's own loopback ports, play, then a
// RefBox STOP: every robot must then be told skill 0.
void RunPreset(const std::string& preset, const std::string& codec) {
  const std::string net_path = Source("config/network/" + preset);
  const link::NetworkConfig net = link::LoadNetworkConfig(net_path);
  ASSERT_EQ(net.codec, codec);
  ASSERT_EQ(net.robots.size(), 5u);
  for (const auto& a : net.robots) ASSERT_TRUE(link::IsLoopback(a.address)) << a.id;
  ASSERT_TRUE(link::IsLoopback(net.base_station));

  std::mutex world_states_mu;
  std::vector<std::string> world_states;
  refbox::ServerOptions server_options;
  server_options.port = 0;
  server_options.on_world_state = [&](const refbox::WorldStateReport& w) {
    std::lock_guard lock(world_states_mu);
    world_states.push_back(w.text);
  };
  refbox::Server server(server_options);
  const std::uint16_t port = server.Start();
  auto last_world_state = [&] {
    std::lock_guard lock(world_states_mu);
    return world_states.empty() ? std::string() : world_states.back();
  };
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  StationOptions options;
  options.refbox_host = "127.0.0.1";
  options.refbox_port = port;
  options.log_path = Fresh("preset.pbslog");
  options.strategy_config_path = Source("config/strategy.json");
  options.network_config_path = net_path;

  link::UdpNetwork station_udp(/*loopback_only=*/true);
  link::UdpNetwork robot_udp(/*loopback_only=*/true);
  TapNetwork robot_net(robot_udp);
  FakeTeam team(net, robot_net);
  Station station(options, net, strategy, station_udp);
  ASSERT_TRUE(server.WaitForConnections(1, 5.0));

  // Play: every robot gets a command each tick, and not everyone stands still.
  std::map<int, std::vector<RobotCommand>> got;
  for (int i = 0; i < 10; ++i) got = TickWithRobots(station, team);
  std::set<int> skills;
  for (const auto& a : net.robots) {
    ASSERT_EQ(got[a.id].size(), 1u) << "robot " << a.id;
    skills.insert(got[a.id][0].command.skill_id);
  }
  EXPECT_TRUE(skills.count(sdk::kSkillDefend)) << "the goalkeeper defends";
  EXPECT_GE(skills.size(), 2u);
  for (const auto& s : station.link().AllStats()) {
    EXPECT_EQ(s.state, link::LinkState::kConnected) << s.robot_id;
    EXPECT_EQ(s.commands_sent, 10u) << s.robot_id;
    EXPECT_EQ(s.drops_total(), 0u) << s.robot_id;
  }

  // What crossed the wire is the robots' own format.
  for (const auto& a : net.robots) {
    const auto raw = robot_net.Received(a.command_port);
    ASSERT_EQ(raw.size(), 10u) << "robot " << a.id;
    for (const std::string& bytes : raw) {
      if (codec == "lar-text") {
        EXPECT_TRUE(std::regex_match(bytes, std::regex(R"(\[-?[0-9]+(, -?[0-9]+){7}\])"))) << bytes;
      } else {
        EXPECT_NE(bytes.front(), '[');  // binary, checked by the codec when decoded above
      }
    }
  }

  // The RefBox hears our world state: the robots' skills as their intentions, their batteries.
  for (int i = 0; i < 200 && last_world_state().find("Defend") == std::string::npos; ++i)
    TickWithRobots(station, team);
  EXPECT_THAT(last_world_state(), ::testing::HasSubstr("\"intention\":\"Defend\""));
  EXPECT_THAT(last_world_state(), ::testing::HasSubstr("\"batteryLevel\":81.000"));

  server.Send(sdk::RefboxCommand::kStop, "");
  for (int i = 0; i < 200 && station.TakeStatus().refbox_last_command != "STOP"; ++i)
    TickWithRobots(station, team);
  ASSERT_EQ(station.TakeStatus().refbox_last_command, "STOP");
  robot_net.Clear();
  got = TickWithRobots(station, team);
  for (const auto& a : net.robots) {
    ASSERT_EQ(got[a.id].size(), 1u) << "robot " << a.id;
    EXPECT_EQ(got[a.id][0].command.skill_id, sdk::kSkillStop) << "robot " << a.id;
    const auto raw = robot_net.Received(a.command_port);
    ASSERT_EQ(raw.size(), 1u);
    if (codec == "lar-text") {
      EXPECT_EQ(raw[0].substr(0, 4), "[0, ") << raw[0];
    }
  }
  for (int i = 0;
       i < 200 && last_world_state().find("\"intention\":\"Defend\"") != std::string::npos; ++i)
    TickWithRobots(station, team);
  EXPECT_THAT(last_world_state(), ::testing::HasSubstr("\"intention\":\"Stop\""));
  EXPECT_GT(server.stats().world_states_valid, 0u);
  EXPECT_EQ(server.stats().world_states_invalid, 0u);
}

TEST(Station, LarTextSimPresetDrivesFiveRobotsInTheirTextFormat) {
  RunPreset("lar-sim.json", "lar-text");
}

TEST(Station, NativeLoopbackPresetDrivesFiveRobots) {
  RunPreset("loopback.json", "native");
}

TEST(Station, TheRealFieldPresetParsesAndIsNotLoopback) {
  // lar-real.json is parsed only: no test sends to the field's addresses.
  const link::NetworkConfig net = link::LoadNetworkConfig(Source("config/network/lar-real.json"));
  EXPECT_EQ(net.codec, "lar-text");
  EXPECT_EQ(net.robots.size(), 5u);
  EXPECT_FALSE(link::IsLoopback(net.robots[0].address));
  EXPECT_EQ(TeamAddressFor(net.base_station), "224.16.32.49");
  EXPECT_EQ(TeamAddressFor(0x7F000001), refbox::kLoopbackTeam);
  EXPECT_EQ(TeamAddressFor(0x0A000001), refbox::kLoopbackTeam);  // outside the /24 rule
}

// A couple of seconds of the real loop (Station::Run at 25 Hz) with robots reporting at 25 Hz
// from another thread and a referee: STOP, KICKOFF ours, START. Returns the log's path.
std::string RecordShortMatch(const std::string& codec) {
  refbox::Server server({.port = 0});
  const std::uint16_t port = server.Start();
  link::UdpNetwork udp(/*loopback_only=*/true);
  FreePortTeam robots(codec, udp, port, Fresh("network.json"));
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  StationOptions options;
  options.log_path = Fresh("match.pbslog");
  options.strategy_config_path = Source("config/strategy.json");
  options.network_config_path = robots.path;
  Station station(options, robots.config, strategy, udp);
  robots.Aim(station);
  EXPECT_TRUE(server.WaitForConnections(1, 5.0));

  std::atomic<bool> done{false};
  std::thread field([&] {
    const auto t0 = std::chrono::steady_clock::now();
    int step = 0;
    while (!done) {
      robots.team->Report();
      robots.team->Commands();
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (step == 0 && t > 0.6) server.Send(sdk::RefboxCommand::kStop, ""), ++step;
      if (step == 1 && t > 1.0)
        server.Send(sdk::RefboxCommand::kKickoff, refbox::kLoopbackTeam), ++step;
      if (step == 2 && t > 1.4) server.Send(sdk::RefboxCommand::kStart, ""), ++step;
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  });
  std::vector<StationStatus> statuses;
  station.Run(nullptr, 2.2, [&](const StationStatus& s) { statuses.push_back(s); });
  done = true;
  field.join();
  EXPECT_GE(statuses.size(), 3u);  // two periods and the final one
  EXPECT_GE(statuses.back().ticks, 45u);
  EXPECT_EQ(statuses.back().refbox_events, 4u);  // WELCOME and the three commands
  EXPECT_EQ(statuses.back().refbox_last_command, "START");
  return options.log_path;
}

TEST(Station, LogOfAShortRunReplaysToTheSameDecisions) {
  const std::string log = RecordShortMatch("native");

  LogReader reader(log);
  EXPECT_EQ(reader.header().pbs_version, PbsVersion());
  EXPECT_EQ(reader.header().git_commit, GitCommit());
  EXPECT_EQ(reader.header().strategy_config_path, Source("config/strategy.json"));
  EXPECT_NE(reader.header().strategy_config_text.find("\"formulas\""), std::string::npos);
  EXPECT_NE(reader.header().network_config_text.find("\"codec\": \"native\""), std::string::npos);
  EXPECT_EQ(reader.header().note, "pbs station");

  // Everything is there: packets both ways, RefBox traffic both ways, a decision per tick.
  std::map<std::pair<int, int>, int> kinds;
  std::uint64_t events = 0;
  for (LogRecord r; reader.Next(&r);) {
    ++kinds[{static_cast<int>(r.type), static_cast<int>(r.direction)}];
    if (r.type == LogRecordType::kDecision)
      events += Json::parse(r.payload)[kRefboxEventsKey].get<int>();
  }
  EXPECT_TRUE(reader.tail_problem().empty());
  EXPECT_GT((kinds[{2, 1}]), 150);  // reports in
  EXPECT_GT((kinds[{2, 2}]), 150);  // commands out
  EXPECT_EQ((kinds[{3, 1}]), 4);    // WELCOME, STOP, KICKOFF, START
  EXPECT_GT((kinds[{3, 2}]), 10);   // world states at 12.5 Hz
  EXPECT_GE((kinds[{4, 0}]), 45);
  EXPECT_EQ(events, 4u);

  // In process: the same config decides the same, tick by tick.
  reader.Rewind();
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  StationRerun rerun(reader.header(), strategy);
  std::vector<std::string> phases;
  const RerunSummary s = RerunTicks(
      reader, {}, [&](const RecordedTick& in) { return rerun.Tick(in); },
      [&](const RecordedTick& in, const std::string& fresh, bool same) {
        EXPECT_TRUE(same) << "tick " << in.index << ": "
                          << DiffToJson(DiffDecisions(in.recorded_decision, fresh)).dump();
        const std::string phase = Json::parse(fresh)["phase"];
        if (phases.empty() || phases.back() != phase) phases.push_back(phase);
      });
  EXPECT_EQ(s.different, 0u);
  EXPECT_GE(s.same, 45u);
  EXPECT_GE(phases.size(), 2u) << "the referee's commands changed the game phase";

  // The command line says the same.
  std::string out, err;
  ASSERT_EQ(RunPbs("replay " + log + " --config " + Source("config/strategy.json") + " --json",
                   &out, &err),
            0)
      << err;
  const Json summary = Json::parse(out.substr(out.rfind("{\"summary\"")))["summary"];
  EXPECT_EQ(summary["different"], 0) << out;
  EXPECT_EQ(summary["same"], s.same);
  ASSERT_EQ(RunPbs("replay " + log + " --config " + Source("config/strategy.json"), &out, &err), 0);
  EXPECT_THAT(out,
              ::testing::HasSubstr("0 of " + std::to_string(s.same) + " ticks decide otherwise"));

  // Another formula parameter: the decisions change, and the replay says where.
  const std::string changed = Fresh("changed.json");
  std::ofstream(changed)
      << Json{{"formulas", {{"pass", "pass_probability"}, {"goal", "goal_probability"}}},
              {"plugins", {{"pass_probability", {{"best_distance_m", 1.0}}}}},
              {"grid", {{"cell_m", 0.1}}},
              {"trees",
               {{"game", Source("trees/game.json")}, {"player", Source("trees/player.json")}}},
              {"formations", Source("config/formations.json")}}
             .dump(2);
  ASSERT_EQ(RunPbs("replay " + log + " --config " + changed + " --json", &out, &err), 0) << err;
  const Json changed_summary = Json::parse(out.substr(out.rfind("{\"summary\"")))["summary"];
  EXPECT_GT(changed_summary["different"].get<int>(), 0) << out;
  // The pass probabilities on the play's edges follow the formula's new peak.
  EXPECT_GT(changed_summary["changes"]["edges"].get<int>(), 0) << out;
  EXPECT_EQ(changed_summary["config"], changed);
  const Json first = Json::parse(out.substr(0, out.find('\n')));
  EXPECT_TRUE(first.contains("tick"));
  const Json& other = first["diff"]["other"];  // the formula's values are in "parameters"
  EXPECT_NE(std::find(other.begin(), other.end(), "parameters"), other.end()) << first.dump();

  // Another player-tree weight (forward_field in every leaf): the field robots go elsewhere.
  Json tree = LoadJsonFile(Source("trees/player.json"));
  tree.erase("$schema");
  std::function<void(Json&)> reweigh = [&](Json& node) {
    if (node.is_object()) {
      for (auto& [key, value] : node.items()) {
        if (key == "weights" && value.is_object())
          value["forward_field"] = 1.0;
        else
          reweigh(value);
      }
    } else if (node.is_array()) {
      for (Json& item : node) reweigh(item);
    }
  };
  reweigh(tree);
  const std::string tree_path = Fresh("player.json"), weights = Fresh("weights.json");
  std::ofstream(tree_path) << tree.dump(1);
  std::ofstream(weights) << Json{{"formulas",
                                  {{"pass", "pass_probability"}, {"goal", "goal_probability"}}},
                                 {"grid", {{"cell_m", 0.1}}},
                                 {"trees",
                                  {{"game", Source("trees/game.json")}, {"player", tree_path}}},
                                 {"formations", Source("config/formations.json")}}
                                .dump(2);
  ASSERT_EQ(RunPbs("replay " + log + " --config " + weights, &out, &err), 0) << err;
  EXPECT_THAT(out,
              ::testing::ContainsRegex("tick [0-9]+ at [0-9.]+ s: .*robot [2-5]: [a-z ]*target;"));
  EXPECT_THAT(out, ::testing::ContainsRegex("[1-9][0-9]* of " + std::to_string(s.same) +
                                            " ticks decide otherwise"));
  EXPECT_THAT(out, ::testing::ContainsRegex("robot [2-5]: [1-9][0-9]* ticks changed"));
}

TEST(Station, LarTextLogReplaysAndACutLogReplaysUpToTheCut) {
  const std::string log = RecordShortMatch("lar-text");
  std::ifstream in(log, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::string cut = Fresh("cut.pbslog");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3 + 7);

  std::uint64_t whole_ticks = 0;
  for (const std::string& path : {log, cut}) {
    LogReader reader(path);
    PluginHost host;
    host.AddStaticPlugins();
    Strategy strategy(ShippedConfig(), host);
    StationRerun rerun(reader.header(), strategy);
    const RerunSummary s =
        RerunTicks(reader, {}, [&](const RecordedTick& t) { return rerun.Tick(t); });
    EXPECT_EQ(s.different, 0u) << path;
    if (path == log) {
      whole_ticks = s.same;
      EXPECT_TRUE(s.replay.tail_problem.empty());
    } else {
      EXPECT_GT(s.same, whole_ticks / 2);
      EXPECT_LT(s.same, whole_ticks);
      EXPECT_THAT(s.replay.tail_problem, ::testing::HasSubstr("record at byte"));
    }
  }
  std::string out, err;
  ASSERT_EQ(RunPbs("replay " + cut + " --config " + Source("config/strategy.json"), &out, &err), 0);
  EXPECT_THAT(out, ::testing::HasSubstr(" ticks decide otherwise"));
  EXPECT_THAT(err, ::testing::HasSubstr("the log ends early: "));
}

TEST(StationReplay, ALogWithoutANetworkConfigIsRefused) {
  const std::string path = Fresh("plain.pbslog");
  {
    Recorder rec({.path = path}, {});
    rec.Decision("{}", 0.1);
  }
  LogReader reader(path);
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  EXPECT_THROW_MSG(StationRerun(reader.header(), strategy), Error,
                   "the log's header has no network config \\(not written by pbs station\\?\\)");
  std::string out, err;
  EXPECT_EQ(RunPbs("replay " + path + " --config " + Source("config/strategy.json"), &out, &err),
            2);
  EXPECT_THAT(err, ::testing::HasSubstr("the log's header has no network config"));
  // --network supplies one (or replaces the header's).
  const std::string missing = Fresh("missing.json");
  EXPECT_EQ(RunPbs("replay " + path + " --config " + Source("config/strategy.json") +
                       " --network " + missing,
                   &out, &err),
            2);
  EXPECT_EQ(err, "pbs replay: " + missing + ": cannot read the network config\n");
  ASSERT_EQ(RunPbs("replay " + path + " --config " + Source("config/strategy.json") +
                       " --network " + Source("config/network/loopback.json") + " --json",
                   &out, &err),
            0)
      << err;
  EXPECT_THAT(out, ::testing::HasSubstr("\"ticks\":1,\"same\":0,\"different\":1"));
}

TEST(StationReplay, DiffNamesTheRobotsFieldsAndLeaf) {
  const std::string a =
      R"({"time": 1, "game_tree": {"leaf": "Attack", "path": []}, "play": {"path": [1]},
          "robots": [{"id": 1, "skill": "Move", "args": [1, 2], "target": [0, 0]},
                     {"id": 2, "skill": "Kick", "args": [3], "target": null}],
          "timing_us": {"total": 10}})";
  const std::string b =
      R"({"time": 1, "game_tree": {"leaf": "Defend", "path": []}, "play": {"path": [1]},
          "robots": [{"id": 1, "skill": "Move", "args": [1, 2], "target": [0, 0]},
                     {"id": 2, "skill": "Receive", "args": [3], "target": [1, 1]}],
          "timing_us": {"total": 99}})";
  const DecisionDiff d = DiffDecisions(a, b);
  EXPECT_TRUE(d.game_leaf_changed);
  EXPECT_EQ(d.game_leaf_recorded, "Attack");
  EXPECT_EQ(d.game_leaf_fresh, "Defend");
  EXPECT_FALSE(d.play_changed);
  ASSERT_EQ(d.robots.size(), 1u);
  EXPECT_EQ(d.robots[0].id, 2);
  EXPECT_EQ(d.robots[0].changed, (std::vector<std::string>{"skill", "target"}));
  EXPECT_TRUE(d.other_keys.empty());  // timing_us never counts
  const Json j = DiffToJson(d);
  EXPECT_EQ(j["robots"][0]["skill"]["recorded"], "Kick");
  EXPECT_EQ(j["robots"][0]["skill"]["now"], "Receive");
  EXPECT_TRUE(DiffDecisions(a, a).empty());
  EXPECT_EQ(DiffDecisions(a, "not json").other_keys, (std::vector<std::string>{"(not JSON)"}));
}

TEST(StationReplay, RefboxEventsBecomeTickInputs) {
  refbox::RefboxEvent stop, sub;
  stop.command = sdk::RefboxCommand::kStop;
  sub.command = sdk::RefboxCommand::kSubstitution;
  sub.team = sdk::TeamSide::kTheirs;
  sub.robot_id = 3;
  const auto in = ToRefboxInputs({stop, sub});
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[0].command, sdk::RefboxCommand::kStop);
  EXPECT_EQ(in[0].robot_id, -1);
  EXPECT_EQ(in[1].team, sdk::TeamSide::kTheirs);
  EXPECT_EQ(in[1].robot_id, 3);
}

// The GUI's Skills tab: a manual command replaces the strategy's for one robot until cleared,
// on the wire; the others keep the strategy's.
TEST(Station, ManualCommandReplacesTheStrategysForOneRobotUntilCleared) {
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  link::MemoryNetwork net;
  link::NetworkConfig config;
  for (int id = 1; id <= 3; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = 0x7F000001;
    a.report_port = static_cast<std::uint16_t>(24000 + id);
    a.command_port = static_cast<std::uint16_t>(24100 + id);
    a.debug_port = static_cast<std::uint16_t>(24200 + id);
    a.debug_robot_port = static_cast<std::uint16_t>(24300 + id);
    config.robots.push_back(a);
  }
  FakeTeam team(config, net);
  StationOptions options;
  options.record = false;
  options.use_refbox = false;
  Station station(options, config, strategy, net);
  sdk::SkillCommand manual;
  manual.skill_id = sdk::kSkillMove;
  manual.args = {1.5, -2.0, 1, 3.0, 0, 0, 0};
  station.SetManualCommand(2, manual);
  auto got = TickWithRobots(station, team);
  ASSERT_EQ(got[2].size(), 1u);
  EXPECT_EQ(got[2][0].command.skill_id, sdk::kSkillMove);
  EXPECT_NEAR(got[2][0].command.args[0], 1.5, 1e-3);
  EXPECT_NEAR(got[2][0].command.args[1], -2.0, 1e-3);
  EXPECT_NEAR(got[2][0].command.args[3], 3.0, 1e-3);
  ASSERT_EQ(got[1].size(), 1u);
  EXPECT_EQ(got[1][0].command.skill_id, strategy.last().robots[0].command.skill_id);
  station.SetManualCommand(2, std::nullopt);
  got = TickWithRobots(station, team);
  ASSERT_EQ(got[2].size(), 1u);
  EXPECT_EQ(got[2][0].command.skill_id, strategy.last().robots[1].command.skill_id);
}

TEST(Station, RefusesABadRate) {
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  link::MemoryNetwork net;
  StationOptions options;
  options.rate_hz = 0;
  options.record = false;
  options.use_refbox = false;
  EXPECT_THROW_MSG(Station(options, link::NetworkConfig{}, strategy, net), Error,
                   "the station's rate must be in \\(0, 1000\\] Hz, got 0.0+");
}

// How late a tick started is measured: a step held up by 60 ms (here by the stop check, on the
// station's thread) shows as a start lag of about that, in its period and in the run's maximum,
// and a period that followed without delay shows its own small lag.
TEST(Station, StartLagSaysHowLateATickStarted) {
  PluginHost host;
  host.AddStaticPlugins();
  Strategy strategy(ShippedConfig(), host);
  link::MemoryNetwork net;
  StationOptions options;
  options.rate_hz = 25;
  options.record = false;
  options.use_refbox = false;
  Station station(options, link::NetworkConfig{}, strategy, net);
  bool held = false;
  std::vector<StationStatus> statuses;
  station.Run(
      [&] {
        if (!held && station.Now() >= 0.3) {
          held = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(60));
        }
        return true;
      },
      2.1, [&](const StationStatus& s) { statuses.push_back(s); });
  ASSERT_TRUE(held);
  ASSERT_GE(statuses.size(), 3u);
  EXPECT_GE(statuses[0].start_lag_max_us, 20000);  // 60 ms less the rest of its period
  EXPECT_GE(statuses[0].late_ticks, 1u);
  EXPECT_EQ(statuses.back().start_lag_run_max_us, statuses[0].start_lag_max_us);
  EXPECT_LT(statuses[1].start_lag_max_us, statuses[0].start_lag_max_us);
  EXPECT_EQ(StatusToJson(statuses[0])["start_lag_us"]["max"], statuses[0].start_lag_max_us);
}

// The command: SIGTERM stops it cleanly with a whole log; --json prints a status object a line;
// --realtime is granted or refused with the reason.
TEST(PbsStation, StopsOnSigtermWithAWholeLogAndPrintsJsonStatus) {
  link::NetworkConfig c;
  c.codec = "native";
  for (int id = 1; id <= 2; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = 0x7F000001;
    c.robots.push_back(a);
  }
  const auto robot_ports = test::FreeUdpPorts(4);
  for (std::size_t i = 0; i < 2; ++i) {
    c.robots[i].command_port = robot_ports[2 * i];
    c.robots[i].debug_robot_port = robot_ports[2 * i + 1];
  }
  FillStationPorts(c);
  const std::string net = Fresh("net.json");
  std::ofstream(net) << test::NetworkConfigText(c);
  const std::string log = Fresh("sigterm.pbslog"), out = Fresh("stdout.txt");
  const std::string bin = std::string(PBS_BUILD_BIN_DIR) + "/pbs";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout)) std::_Exit(127);
    ::execl(bin.c_str(), bin.c_str(), "station", "--network", net.c_str(), "--no-refbox",
            "--loopback-only", "--json", "--log", log.c_str(), "--realtime",
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // Status lines every second, then the signal. Waited for rather than slept for: on a loaded
  // machine the station's start (plugins, trees) can take longer than a fixed sleep allows.
  auto complete_lines = [&] {
    std::ifstream in(out);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::count(text.begin(), text.end(), '\n');
  };
  // Three lines: over 2 s of ticks for the check of their count below, however late they began.
  for (int i = 0; i < 600 && complete_lines() < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_GE(complete_lines(), 3) << "no three status lines in 30 s";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = -1;
  pid_t done = 0;
  for (int i = 0; i < 200 && (done = ::waitpid(pid, &status, WNOHANG)) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (done == 0) {  // not stopped in 2 s: not left running after the test
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << "pbs station did not stop within 2 s of SIGTERM";
  }
  ASSERT_TRUE(WIFEXITED(status)) << "not stopped cleanly by SIGTERM";
  EXPECT_EQ(WEXITSTATUS(status), 0);

  std::ifstream in(out);
  std::vector<Json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));
  ASSERT_GE(lines.size(), 3u);  // two periods and the final status
  EXPECT_EQ(lines[0]["refbox"]["connection"], "off");
  EXPECT_EQ(lines[0]["robots"].size(), 2u);
  EXPECT_EQ(lines[0]["robots"][0]["state"], "never_seen");
  EXPECT_EQ(lines[0]["log"]["path"], log);
  EXPECT_GT(lines.back()["ticks"].get<int>(), 50);
  // The last line is the final status with the closing summary added.
  ASSERT_TRUE(lines.back().contains("summary"));
  EXPECT_EQ(lines.back()["summary"]["ticks"], lines.back()["ticks"]);
  EXPECT_EQ(lines.back()["summary"]["log"], log);
  // --realtime: granted where the process may have it (root with its capabilities, as in CI),
  // else what was refused is said.
  const std::string rt = lines.back()["summary"]["realtime"].get<std::string>();
  const test::RealtimeRights may = test::RealtimeRightsOf(20);
  if (may.fifo && may.lock)
    EXPECT_EQ(rt, "SCHED_FIFO 20, memory locked");
  else
    EXPECT_THAT(rt, ::testing::ContainsRegex("refused|skipped")) << rt;
  EXPECT_GE(lines.back()["summary"]["start_lag_max_us"].get<double>(), 0);
  LogReader reader(log);
  std::uint64_t decisions = 0;
  for (LogRecord r; reader.Next(&r);) decisions += r.type == LogRecordType::kDecision;
  EXPECT_TRUE(reader.tail_problem().empty());
  EXPECT_EQ(decisions, lines.back()["ticks"].get<std::uint64_t>());
}

// A team's own skill through a base station on UDP: the tutorial's Wave (a real library) named
// in a game-tree copy reaches its robot as skill 8 with the native codec; the lar-text codec
// refuses it (the seed team's robots do not know it), counts the refusal and keeps commanding
// the other robots.
TEST(Station, ATeamsOwnSkillGoesOutNativeAndIsRefusedByLarText) {
  const StrategyConfig config = LoadStrategyConfig(test::WriteWaveConfig());
  for (const std::string codec : {"native", "lar-text"}) {
    PluginHost host;
    PreparePluginHost(host, config);
    Strategy strategy(config, host);
    link::UdpNetwork udp(/*loopback_only=*/true);
    FreePortTeam robots(codec, udp, test::FreeUdpPorts(1)[0],  // a RefBox port, unused
                        Fresh("wave-" + codec + ".json"));
    StationOptions options;
    options.record = false;
    options.use_refbox = false;
    Station station(options, robots.config, strategy, udp);
    robots.Aim(station);
    std::set<int> waving;
    std::map<int, int> received;
    for (int i = 0; i < 10; ++i) {
      const auto got = TickWithRobots(station, *robots.team);
      std::set<int> now;  // waving in this tick
      for (const RobotDecision& r : strategy.last().robots)
        if (r.skill == "Wave") now.insert(r.id);
      waving.insert(now.begin(), now.end());
      for (const auto& [id, commands] : got)
        for (const RobotCommand& c : commands) {
          ++received[id];
          if (codec == "native" && now.count(id)) {
            EXPECT_EQ(c.command.skill_id, test::kWaveId) << "robot " << id;
          }
          if (codec == "lar-text") {
            EXPECT_NE(c.command.skill_id, test::kWaveId);
          }
        }
    }
    ASSERT_FALSE(waving.empty()) << codec;
    for (const auto& s : station.link().AllStats()) {
      if (codec == "native" || !waving.count(s.robot_id)) {
        EXPECT_EQ(s.commands_refused, 0u) << codec << " robot " << s.robot_id;
        EXPECT_EQ(received[s.robot_id], 10) << codec << " robot " << s.robot_id;
      } else {
        EXPECT_GT(s.commands_refused, 0u) << "robot " << s.robot_id;
      }
    }
  }
}

TEST(PbsStation, FlagErrors) {
  std::string out, err;
  EXPECT_EQ(RunPbs("station --refbox 1.2.3.4:5 --no-refbox", &out, &err), 2);
  EXPECT_EQ(err, "pbs station: --refbox and --no-refbox exclude each other\n");
  EXPECT_EQ(RunPbs("station --no-log --log x.pbslog", &out, &err), 2);
  EXPECT_EQ(err, "pbs station: --no-log excludes --log and --log-dir\n");
  EXPECT_EQ(RunPbs("station --network " + Fresh("missing.json"), &out, &err), 2);
  EXPECT_THAT(err, ::testing::HasSubstr("missing.json"));
}

}  // namespace
}  // namespace pbs
