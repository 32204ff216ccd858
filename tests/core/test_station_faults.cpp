// `pbs station` as a process, on UDP with five fake robots on loopback, running a strategy whose
// plugins fail (the deliberately faulty test libraries, tests/plugins/faulty/): the station keeps
// ticking at the robots' rate, every robot keeps being commanded, its status names each failing
// plugin and call, and the log's decision records list the faults. Also what the station and
// `pbs plugins` do with a folder of libraries that break the contract at load, and that the
// station never maps the simulator's libraries.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "faulty_config.h"
#include "link_test_util.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "station_test_util.h"
#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;
using test::FaultModes;

struct StationRun {
  int status = -1;
  std::string out, err;
  std::vector<Json> statuses;   // with --json, one per line
  std::map<int, int> commands;  // by robot id, received over UDP
  std::string log;
  bool simbody_mapped = false;  // libSimTK* in its /proc/PID/maps while it ran
  bool maps_read = false;
};

// Runs `pbs station` on the faulty plugins for `duration_s`, its five robots reporting at 25 Hz.
StationRun RunFaultyStation(const FaultModes& modes, double duration_s, const std::string& name,
                            bool json = true) {
  StationRun run;
  const fs::path dir = test::FreshDir("station_faults", name);
  const std::string config = test::WriteFaultyConfig(dir, modes);
  link::UdpNetwork udp(/*loopback_only=*/true);
  // --no-refbox: the config's RefBox port is never dialled.
  test::FreePortTeam robots("native", udp, 28097, (dir / "network.json").string());
  run.log = (dir / "faults.pbslog").string();
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string bin = std::string(PBS_BUILD_BIN_DIR) + "/pbs";
  const std::string duration = std::to_string(duration_s);
  const pid_t pid = ::fork();
  if (pid < 0) return run;
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
      std::_Exit(127);
    std::vector<const char*> argv = {bin.c_str(),         "station",         "--network",
                                     robots.path.c_str(), "--config",        config.c_str(),
                                     "--no-refbox",       "--loopback-only", "--log",
                                     run.log.c_str(),     "--duration",      duration.c_str()};
    if (json) argv.push_back("--json");
    argv.push_back(nullptr);
    ::execv(bin.c_str(), const_cast<char* const*>(argv.data()));
    std::_Exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  int status = -1;
  for (;;) {
    robots.team->Report();
    for (const auto& [id, commands] : robots.team->Commands())
      run.commands[id] += static_cast<int>(commands.size());
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!run.maps_read && t > 1.0) {
      std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
      const std::string text((std::istreambuf_iterator<char>(maps)), {});
      run.maps_read = text.find("libpbs_test_faulty_map.so") != std::string::npos;
      run.simbody_mapped = text.find("libSimTK") != std::string::npos;
    }
    if (::waitpid(pid, &status, WNOHANG) == pid) break;
    if (t > duration_s + 20) {  // hung: a failure, not a wait forever
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = test::ReadFile(out);
  run.err = test::ReadFile(err);
  if (json) {
    std::istringstream lines(run.out);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) run.statuses.push_back(Json::parse(line));
  }
  return run;
}

// The faults the log's decision records list: how many records name each plugin, and every
// distinct "plugin 'P' CALL: WHAT" line among them.
struct Logged {
  std::uint64_t decisions = 0;
  std::map<std::string, int> records_by_plugin;
  std::set<std::string> lines;
};
Logged LoggedFaults(const std::string& log) {
  Logged out;
  LogReader reader(log);
  for (LogRecord r; reader.Next(&r);) {
    if (r.type != LogRecordType::kDecision) continue;
    ++out.decisions;
    const Json d = Json::parse(r.payload);
    if (!d.contains("faults")) continue;
    std::set<std::string> named;
    for (const Json& f : d["faults"]) {
      named.insert(f["plugin"].get<std::string>());
      out.lines.insert("plugin '" + f["plugin"].get<std::string>() + "' " +
                       f["call"].get<std::string>() + ": " + f["what"].get<std::string>());
    }
    for (const std::string& p : named) ++out.records_by_plugin[p];
  }
  return out;
}

void ExpectKeptPlaying(const StationRun& run, double duration_s) {
  ASSERT_EQ(run.status, 0) << run.err;
  const int expected_ticks = static_cast<int>(25 * duration_s);
  for (int id = 1; id <= 5; ++id)
    EXPECT_GE(run.commands.count(id) ? run.commands.at(id) : 0, expected_ticks * 6 / 10)
        << "robot " << id << " was not commanded every tick";
}

struct StationCase {
  const char* name;
  FaultModes modes;
  std::vector<std::pair<const char*, const char*>> faults;  // plugin, "Call: what" regex
};
class FaultyStation : public ::testing::TestWithParam<StationCase> {};

TEST_P(FaultyStation, KeepsTickingAtTheRobotsRateAndSaysWhichPluginFailed) {
  const StationCase& c = GetParam();
  const double duration_s = 3;
  const StationRun run = RunFaultyStation(c.modes, duration_s, c.name);
  ExpectKeptPlaying(run, duration_s);
  ASSERT_GE(run.statuses.size(), 3u) << run.out;
  const Json& last = run.statuses.back();
  EXPECT_GE(last["ticks"].get<int>(), static_cast<int>(25 * duration_s * 6 / 10));
  const Json& faults = last["plugin_faults"];
  EXPECT_GT(faults["total"].get<std::uint64_t>(), 0u);
  const Logged logged = LoggedFaults(run.log);
  EXPECT_EQ(logged.decisions, last["ticks"].get<std::uint64_t>());
  std::string lines;
  for (const std::string& l : logged.lines) lines += l + "\n";
  for (const auto& [plugin, what] : c.faults) {
    ASSERT_TRUE(faults["by_plugin"].contains(plugin)) << faults.dump();
    EXPECT_GT(faults["by_plugin"][plugin].get<std::uint64_t>(), 0u);
    // Every tick's record names it (a map whose precompute failed: only the first).
    ASSERT_TRUE(logged.records_by_plugin.count(plugin)) << plugin;
    EXPECT_GE(logged.records_by_plugin.at(plugin),
              std::string(what).rfind("StampValue", 0) == 0 ? 1 : 20)
        << plugin;
    EXPECT_THAT(lines, ::testing::ContainsRegex(std::string("plugin '") + plugin + "' " + what))
        << lines;
  }
  // The status names the newest fault, one of them.
  ASSERT_TRUE(last["plugin_faults"]["last"].is_string());
  EXPECT_THAT(last["plugin_faults"]["last"].get<std::string>(),
              ::testing::StartsWith("plugin 'faulty_"));
  EXPECT_TRUE(run.maps_read);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FaultyStation,
    ::testing::Values(
        StationCase{
            "std_exceptions",
            {.formula = 1, .condition = 1, .map = 1, .skill = 1},
            {{"faulty_formula",
              "Probability: threw std::runtime_error: the formula divided by zero"},
             {"faulty_skill", "Arguments: threw std::runtime_error: the skill forgot the way"},
             {"faulty_condition",
              "Evaluate: threw std::runtime_error: the condition lost its place"},
             {"faulty_map", "Placements: threw std::runtime_error: the map lost the robot"}}},
        StationCase{
            "other_exceptions",
            {.formula = 2, .condition = 2, .map = 2, .skill = 2},
            {{"faulty_skill",
              "Arguments: threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"},
             {"faulty_formula",
              "Probability: threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"},
             {"faulty_condition",
              "Evaluate: threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"},
             {"faulty_map",
              "Placements: threw a non-standard exception \\(pbs::test_plugins::Tantrum\\)"}}},
        StationCase{"nan",
                    {.formula = 3, .map = 3, .skill = 3},
                    {{"faulty_formula", "Probability: returned nan, outside \\[0, 1\\]"},
                     {"faulty_skill", "Arguments: returned argument 2 = nan, not a finite number"},
                     {"faulty_map", "Placements: returned a stamp at \\(nan, 0\\)"}}},
        StationCase{
            "five",
            {.formula = 4, .skill = 4},
            {{"faulty_formula", "Probability: returned 5, outside"},
             {"faulty_skill",
              "Arguments: returned argument 3 = 5 \\('Ori'\\), outside its declared \\[0, 1\\]"}}},
        StationCase{"minus_one",
                    {.formula = 5, .map = 4, .skill = 5},
                    {{"faulty_formula", "Probability: returned -1, outside"},
                     {"faulty_skill", "Arguments: returned a pass intent to .*, receiver -1 of 5"},
                     {"faulty_map", "StampValue: returned nan at"}}},
        StationCase{"infinity",
                    {.formula = 6, .map = 5, .skill = 6},
                    {{"faulty_formula", "Probability: returned inf, outside"},
                     {"faulty_skill", "Arguments: returned argument 5 = inf, not a finite number"},
                     {"faulty_map", "StampValue: threw std::runtime_error"}}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(FaultyStation, ItsTextStatusNamesTheFailingPlugins) {
  const StationRun run = RunFaultyStation({.formula = 1, .condition = 2}, 2.2, "text", false);
  ExpectKeptPlaying(run, 2.2);
  EXPECT_THAT(run.out, ::testing::ContainsRegex(
                           "  plugin faults [0-9]+ \\(faulty_condition [0-9]+, faulty_formula "
                           "[0-9]+\\), the tick goes on; last: plugin 'faulty_"));
}

TEST(PbsStation, NeverMapsTheSimulator) {
  // The plugins run fine here; what matters is which libraries the process has mapped.
  const StationRun run = RunFaultyStation({}, 2.2, "maps");
  ExpectKeptPlaying(run, 2.2);
  ASSERT_TRUE(run.maps_read) << "could not read the station's /proc/PID/maps";
  EXPECT_FALSE(run.simbody_mapped) << "pbs station has a libSimTK library mapped";
  EXPECT_EQ(run.statuses.back()["plugin_faults"]["total"], 0);
  EXPECT_TRUE(run.statuses.back()["plugin_faults"]["last"].is_null());
}

// A folder on PBS_PLUGIN_PATH with one library that breaks the contract at load (a copy of one
// of tests/plugins/broken/, or a truncated copy of a good one): pbs station stops before its
// first tick, exit 2, naming that library and the reason; never a crash.
class BrokenOnThePath : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BrokenOnThePath, StopsPbsStationBeforeItsFirstTickNamingTheLibrary) {
  const auto& [name, reason] = GetParam();
  const fs::path dir = test::FreshDir("station_faults", std::string("broken_") + name);
  const fs::path plugins = dir / "plugins";
  fs::create_directories(plugins);
  const std::string library = "libpbs_test_broken_" + std::string(name) + ".so";
  if (std::string(name) == "truncated") {
    const std::string good = test::ReadFile(test::TestPluginDir("good/libpbs_test_good_map.so"));
    std::ofstream(plugins / library, std::ios::binary) << good.substr(0, good.size() / 3);
  } else {
    fs::copy_file(test::TestPluginDir("broken/" + library), plugins / library);
  }
  std::ofstream(plugins / "broken.json")
      << R"({"name": ")" << name << R"(", "kind": "base_map", "version": "1", )"
      << R"("library": ")" << library << R"("})";
  const int status =
      std::system(("PBS_PLUGIN_PATH=" + plugins.string() + " " + PBS_BUILD_BIN_DIR +
                   "/pbs station --no-refbox --no-log " + "--duration 1 --loopback-only >" +
                   (dir / "out").string() + " 2>" + (dir / "err").string())
                      .c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "pbs station died of a signal";
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_THAT(test::ReadFile((dir / "err").string()),
              ::testing::MatchesRegex("pbs station: plugin '" + std::string(name) + "' \\(" +
                                      plugins.string() + "/" + library + "\\): " + reason + "\n"));
  EXPECT_EQ(test::ReadFile((dir / "out").string()), "");
}

INSTANTIATE_TEST_SUITE_P(
    Libraries, BrokenOnThePath,
    ::testing::Values(
        std::pair{"truncated",
                  "cannot load library: truncated: [0-9]+ bytes, its segment [0-9]+ "
                  "ends at [0-9]+ bytes"},
        std::pair{"null_create", "the entry point has no create function"},
        std::pair{"create_null", "create\\(\\) returned null"},
        std::pair{"null_name", "the entry point has no implementation name .*"},
        std::pair{"create_throws_int", "create\\(\\) threw a non-standard exception \\(int\\)"},
        std::pair{"abi_major", "ABI version 99\\.3, this pbs expects 2\\.x .*"},
        std::pair{"compiler", "built with Clang 99 .*"},
        std::pair{"nan_default", "parameter 'radius_m': default nan is not a number"},
        std::pair{"min_above_max", "parameter 'radius_m': min 10 is above max 0"},
        std::pair{"default_outside", "parameter 'radius_m': default 12 is outside \\[0, 10\\]"},
        std::pair{"duplicate_name", "parameter 'radius_m' is declared twice"}),
    [](const auto& info) { return std::string(info.param.first); });

TEST(PbsPlugins, ListsEveryPluginAndEachRefusalOfABrokenFolder) {
  const fs::path dir = test::FreshDir("station_faults", "plugins");
  const std::string env = "PBS_PLUGIN_PATH=" + test::TestPluginDir("broken") + " ";
  const int status = std::system((env + PBS_BUILD_BIN_DIR + "/pbs plugins --json >" +
                                  (dir / "out").string() + " 2>" + (dir / "err").string())
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "pbs plugins died of a signal";
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const Json list = Json::parse(test::ReadFile((dir / "out").string()));
  int refused = 0, loaded = 0;
  for (const Json& p : list) {
    if (p.contains("error")) {
      ++refused;
      EXPECT_THAT(p["error"].get<std::string>(),
                  ::testing::HasSubstr("libpbs_test_broken_" + p["name"].get<std::string>()));
    } else {
      ++loaded;
    }
  }
  EXPECT_EQ(refused, 20);
  EXPECT_GT(loaded, 30);  // the built-ins
  const std::string err = test::ReadFile((dir / "err").string());
  EXPECT_THAT(err, ::testing::HasSubstr("pbs plugins: plugin 'abi_major' ("));
  EXPECT_THAT(err, ::testing::HasSubstr("): ABI version 99.3, this pbs expects 2.x"));
  EXPECT_THAT(err, ::testing::HasSubstr("): create() returned null\n"));
  // Text mode lists the refused ones too.
  const int text = std::system(
      (env + PBS_BUILD_BIN_DIR + "/pbs plugins >" + (dir / "text").string() + " 2>/dev/null")
          .c_str());
  EXPECT_EQ(WEXITSTATUS(text), 2);
  EXPECT_THAT(test::ReadFile((dir / "text").string()),
              ::testing::HasSubstr("    REFUSED: plugin 'null_name' ("));
}

}  // namespace
}  // namespace pbs
