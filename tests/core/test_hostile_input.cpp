// Hostile input to every JSON loader and to the command line: nesting deep enough to exhaust the
// stack, numbers beyond a double, a key twice, unbounded reads, folders where files belong, and
// values no field, robot or clock has. Each is refused with the file, the place (line and column
// or JSON pointer) and what was expected; each test holds the input that showed the problem.
#include <filesystem>
#include <fstream>
#include <string>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/formation.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/script.h"
#include "pbs/core/situation_stream.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "test_util.h"
#include "trees/tree_test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  return test::FreshPath("pbs_hostile", name);
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = Fresh(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string Repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The campaign's input: a value nested 100,000 levels deep.
std::string DeepArray(std::size_t levels) {
  return Repeat("[", levels) + Repeat("]", levels);
}

// {"key": DEEP} as the first key of an object, on the second line.
std::string DeepUnder(const std::string& key, std::size_t levels = 100000) {
  return "{\n  \"" + key + "\": " + DeepArray(levels) + "\n}\n";
}

// Line and column of the bracket that goes past the limit in DeepUnder(key).
std::string DeepPlace(const std::string& key) {
  // Line 2 is `  "KEY": [[[...`: the object is level 1, so the 128th '[' is level 129.
  return ":2:" + std::to_string(2 + key.size() + 2 + 2 + 128) +
         ": arrays and objects nested deeper "
         "than 128 levels";
}

TEST(HostileJson, NestingIsBoundedAndTheRefusalSaysWhere) {
  EXPECT_THROW_MSG(ParseJson(DeepArray(100000), "deep.json"), Error,
                   "^deep\\.json:1:129: arrays and objects nested deeper than 128 levels \\(the "
                   "limit for a document PBS reads\\)$");
  EXPECT_THROW_MSG(ParseJson(DeepUnder("a"), "deep.json"), Error, "^deep\\.json" + DeepPlace("a"));
  // Objects count as arrays do; strings holding brackets do not.
  std::string objects;
  for (int i = 0; i < 200; ++i) objects += "{\"[\":";
  objects += "1" + Repeat("}", 200);
  EXPECT_THROW_MSG(
      ParseJson(objects, "o.json"), Error,
      "^o\\.json:1:" + std::to_string(1 + 128 * 5) + ": arrays and objects nested deeper");
  // The limit itself is fine, and such a document copies and prints (recursive in nlohmann).
  const Json at_limit = ParseJson(DeepArray(128), "ok.json");
  const Json copy = at_limit;
  EXPECT_EQ(copy.dump(), DeepArray(128));
  EXPECT_THROW_MSG(ParseJson(DeepArray(129), "over.json"), Error, "^over\\.json:1:129: ");
}

TEST(HostileJson, ANumberBeyondADoubleNamesTheFileAndPlace) {
  EXPECT_THROW_MSG(ParseJson("{\"x\": 1e400}", "n.json"), Error,
                   "^n\\.json:1:7: not valid JSON: number 1e400 is out of range \\(a double holds "
                   "magnitudes up to about 1\\.8e308\\)$");
  EXPECT_THROW_MSG(ParseJson("[1,\n 2,\n -1e999]", "n.json"), Error,
                   "^n\\.json:3:2: not valid JSON: number -1e999 is out of range");
  // Big but finite numbers, and integers beyond 64 bits (read as doubles), are numbers.
  EXPECT_DOUBLE_EQ(ParseJson("[1e308]", "n.json")[0].get<double>(), 1e308);
  EXPECT_TRUE(ParseJson("[123456789012345678901234567890]", "n.json")[0].is_number_float());
}

TEST(HostileJson, AKeyTwiceIsRefusedWithItsPointer) {
  EXPECT_THROW_MSG(ParseJson("{\"a\": {\"b\": 1, \"b\": 2}}", "d.json"), Error,
                   "^d\\.json: /a/b: duplicate key 'b' \\(a key may appear once in an object\\)$");
  EXPECT_THROW_MSG(
      ParseJson("{\"team\": [{\"id\": 1}, {\"x\": [1, 2], \"id\": 2, \"id\": 3}]}", "d.json"),
      Error, "^d\\.json: /team/1/id: duplicate key 'id'");
  EXPECT_THROW_MSG(ParseJson("{\"a/b\": 1, \"a/b\": 2}", "d.json"), Error,
                   "^d\\.json: /a~1b: duplicate key 'a/b'");
  // A large object (its keys go to a set): still found, at the end.
  std::string big = "{";
  for (int i = 0; i < 5000; ++i)
    big += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",";
  EXPECT_EQ(ParseJson(big + "\"last\": 0}", "big.json").size(), 5001u);
  EXPECT_THROW_MSG(ParseJson(big + "\"k4999\": 0}", "big.json"), Error,
                   "^big\\.json: /k4999: duplicate key 'k4999'");
  // The same key in two objects is not a repeat; key order is kept.
  const Json j = ParseJson("{\"b\": {\"x\": 1}, \"a\": {\"x\": 2}}", "ok.json");
  EXPECT_EQ(j.dump(), "{\"b\":{\"x\":1},\"a\":{\"x\":2}}");
  nlohmann::json sorted;
  ASSERT_TRUE(TryParseJson("{\"b\": 1, \"a\": [true, null, \"s\", 2.5]}", sorted));
  EXPECT_EQ(sorted.dump(), "{\"a\":[true,null,\"s\",2.5],\"b\":1}");
}

TEST(HostileJson, TheNumberOfValuesIsBounded) {
  JsonParseError e;
  Json out;
  EXPECT_FALSE(TryParseJson("[1,2,3,4,5,6,7,8,9,10]", out, &e, JsonLimits{128, 10}));
  EXPECT_EQ(e.Describe("v.json"),
            "v.json: more than 10 values (the limit for a document PBS reads)");
  EXPECT_TRUE(TryParseJson("[1,2,3,4,5,6,7,8,9]", out, &e, JsonLimits{128, 10}));
}

TEST(HostileJson, ReadingIsBoundedAndAFolderIsNotAFile) {
  // The campaign's /dev/zero grew to 4 GB before bad_alloc.
  EXPECT_THROW_MSG(ReadTextFile("/dev/zero"), Error,
                   "^/dev/zero: more than 16 MiB; refusing to read further");
  EXPECT_THROW_MSG(ReadTextFile("/dev/zero", 1u << 20), Error, "^/dev/zero: more than 1 MiB");
  const fs::path dir = test::FreshDir("pbs_hostile", "folder");
  EXPECT_THROW_MSG(LoadJsonFile(dir.string()), Error, "folder: is a folder, expected a file$");
  EXPECT_THROW_MSG(LoadJsonFile(Fresh("missing.json")), Error,
                   "missing\\.json: cannot open: No such file");
}

TEST(HostileJson, AnIntegerBeyondIntIsOutOfRangeNotUndefined) {
  const Json j = ParseJson("{\"n\": 1e300, \"m\": -3000000000, \"k\": 7}", "i.json");
  JsonObject o(j, "i.json", "");
  EXPECT_THROW_MSG(o.Integer("n"), Error, "^i\\.json: /n: 1e\\+300 is out of range of an integer$");
  EXPECT_THROW_MSG(o.Integer("m"), Error,
                   "^i\\.json: /m: -3000000000 is out of range of an integer");
  EXPECT_EQ(o.Integer("k"), 7);
}

// Every file the program reads, with the 100,000-level value in it: refused by name and place.
TEST(HostileJson, EveryLoaderRefusesTheDeepDocument) {
  const std::string text = DeepUnder("x");
  const std::string config = Write("config.json", text);
  EXPECT_THROW_MSG(LoadStrategyConfig(config), Error, "config\\.json" + DeepPlace("x"));
  const std::string formations = Write("formations.json", text);
  EXPECT_THROW_MSG(LoadFormations(formations, sdk::Field{}), Error,
                   "formations\\.json" + DeepPlace("x"));
  const std::string network = Write("network.json", text);
  EXPECT_THROW_MSG(link::LoadNetworkConfig(network), Error, "network\\.json" + DeepPlace("x"));
  const std::string tree = Write("tree.json", text);
  EXPECT_THROW_MSG(Tree::Load(tree, TreeKind::kGame, test::Options()), Error,
                   "tree\\.json" + DeepPlace("x"));
  const fs::path plugins = test::FreshDir("pbs_hostile", "plugins");
  std::ofstream(plugins / "deep.json") << text;
  PluginHost host;
  EXPECT_THROW_MSG(host.ScanDir(plugins.string(), true), Error, "deep\\.json" + DeepPlace("x"));
  const std::string weights = Write("weights.json", text);
  EXPECT_THROW_MSG(LoadJsonFile(weights), Error, "weights\\.json" + DeepPlace("x"));
  auto ignore = [](const Json&, const std::string&) {};
  EXPECT_THROW_MSG(ForEachSituation(text, "s.json", ignore), Error, "^s\\.json" + DeepPlace("x"));
  // In JSON Lines, on the line where it is.
  EXPECT_THROW_MSG(
      ForEachSituation("{\"team\": []}\n{\"x\": " + DeepArray(1000) + "}\n", "s.jsonl", ignore),
      Error, "^s\\.jsonl:2:134: arrays and objects nested deeper than 128 levels");
  EXPECT_THROW_MSG(ForEachSituation("{\"team\": []}\n{\"a\": 1, \"a\": 2}\n", "s.jsonl", ignore),
                   Error, "^s\\.jsonl:2: /a: duplicate key 'a'");
  EXPECT_THROW_MSG(ForEachSituation("{\"a\": 1e400}\n{}\n", "s.jsonl", ignore), Error,
                   "^s\\.jsonl:1:7: not valid JSON: number 1e400 is out of range");
}

// A game tree of `levels` tests, each true branch holding the next: valid, only deep.
std::string DeepTree(int levels) {
  std::string open, close;
  for (int i = 0; i < levels; ++i) {
    open += "{\"condition\": \"ball\", \"!B\": {\"skills\": [\"Move\"]}, \"B\": ";
    close += "}";
  }
  return open + "{\"skills\": [\"Defend\"]}" + close;
}

TEST(HostileTrees, AValidTree5500LevelsDeepIsRefusedNotACrash) {
  EXPECT_THROW_MSG(Tree::Parse(DeepTree(5500), "deep_tree.json", TreeKind::kGame, test::Options()),
                   Error, "^deep_tree\\.json:1:[0-9]+: arrays and objects nested deeper than 128");
  // Within the JSON limit, the tree's own: a leaf keeps its path, the parser recurses per level.
  EXPECT_THROW_MSG(Tree::Parse(DeepTree(100), "tall.json", TreeKind::kGame, test::Options()), Error,
                   "^tall\\.json: " + Repeat("/B", 65) +
                       ": the tree is deeper than 64 levels \\(the seed's trees have 5");
  EXPECT_NO_THROW(Tree::Parse(DeepTree(64), "ok.json", TreeKind::kGame, test::Options()));
}

TEST(HostileTrees, AStationsTreeOverwrittenWithHostileJsonKeepsTheOldTree) {
  const std::string path = Fresh("game.json");
  fs::copy_file(test::DataPath("trees/valid_game.json"), path);
  TreeSource source(path, TreeKind::kGame, test::Options());
  const auto before = source.tree();
  // Each of the campaign's files, written over the tree the station runs.
  for (const std::string& text :
       {DeepUnder("condition"), DeepTree(5500), std::string("{\"a\": 1e400}"),
        std::string("{\"condition\": \"ball\", \"condition\": \"x\"}")}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(1));
    const TreeReload r = source.ReloadIfChanged();
    EXPECT_FALSE(r.ok);
    EXPECT_THAT(r.error, ::testing::StartsWith(path));
    EXPECT_EQ(source.tree(), before) << "the old tree stays";
  }
}

// What a situation may say about the world: bounded like the field, the robots and the clock.
TEST(HostileSituations, ValuesNoRobotOrClockHasAreRefused) {
  auto bad = [](const std::string& text) {
    try {
      WorldFromSituation(ParseJson(text, "s.json"), "s.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string robot = R"({"team": [{"id": 1, "x": 0, "y": 0, )";
  EXPECT_EQ(bad(robot + R"("theta": 1e308}]})"),
            "s.json: /team/0/theta: 1e+308 is out of range [-12.5664, 12.5664]");
  EXPECT_EQ(bad(robot + R"("theta": -1e308}]})"),
            "s.json: /team/0/theta: -1e+308 is out of range [-12.5664, 12.5664]");
  EXPECT_EQ(bad(robot + R"("vx": 1e308}]})"),
            "s.json: /team/0/vx: 1e+308 is out of range [-10, 10]");
  EXPECT_EQ(bad(R"({"opponents": [{"x": 0, "y": 0, "vy": -1e308}]})"),
            "s.json: /opponents/0/vy: -1e+308 is out of range [-10, 10]");
  EXPECT_EQ(bad(R"({"ball": {"x": 0, "y": 0, "vx": 1e308}})"),
            "s.json: /ball/vx: 1e+308 is out of range [-50, 50]");
  EXPECT_EQ(bad(R"({"time": 1e308})"), "s.json: /time: 1e+308 is out of range [0, 1e+07]");
  EXPECT_EQ(bad(R"({"time": -1})"), "s.json: /time: -1 is out of range [0, 1e+07]");
  std::string many = R"({"opponents": [)";
  for (int i = 0; i < 10000; ++i) many += std::string(i ? "," : "") + R"({"x": 1, "y": 1})";
  EXPECT_EQ(bad(many + "]}"),
            "s.json: /opponents: 10000 opponents are more than the 32 a situation may hold");
  std::string team = R"({"team": [)";
  for (int i = 1; i <= 17; ++i)
    team +=
        std::string(i > 1 ? "," : "") + R"({"id": )" + std::to_string(i) + R"(, "x": 0, "y": 0})";
  EXPECT_EQ(bad(team + "]}"), "s.json: /team: 17 robots are more than the 16 a situation may hold");
  // An owner id beyond int must not wrap onto robot 2.
  EXPECT_EQ(
      bad(R"({"team": [{"id": 2, "x": 0, "y": 0}], "ball": {"x": 0, "y": 0, "owner": 4294967298}})"),
      "s.json: /ball/owner: robot 4294967298 is not in /team");
  EXPECT_EQ(bad(robot + R"("theta": 3.1, "vx": 4.5}], "time": 12.5})"), "accepted");
}

TEST(HostileFormations, AThousandZonesAreRefused) {
  std::string zones;
  for (int i = 0; i < 1000; ++i)
    zones +=
        std::string(i ? "," : "") + R"({"x": )" + std::to_string(-5 + (i % 10)) + R"(, "y": 0})";
  const std::string path =
      Write("zones.json", R"({"formations": {"wall": {"zones": [)" + zones +
                              R"(]}}, "offensive": "wall", "defensive": "wall"})");
  EXPECT_THROW_MSG(LoadFormations(path, sdk::Field{}), Error,
                   "zones\\.json: /formations/wall/zones: 1000 zones are more than the 16 a "
                   "formation may have \\(one per field robot\\)$");
  std::string names;
  for (int i = 0; i < 65; ++i)
    names += std::string(i ? "," : "") + "\"f" + std::to_string(i) +
             R"(": {"zones": [{"x": 0, "y": 0}]})";
  const std::string many = Write(
      "many.json", R"({"formations": {)" + names + R"(}, "offensive": "f0", "defensive": "f1"})");
  EXPECT_THROW_MSG(LoadFormations(many, sdk::Field{}), Error,
                   "many\\.json: /formations: 65 formations are more than the 64 a file may hold");
}

// A file the config names that is not there is the config's error, at the key that names it.
TEST(HostileConfig, AMissingTreeFormationsOrPluginFolderNamesTheConfigKey) {
  const fs::path dir = test::FreshDir("pbs_hostile", "config");
  const std::string config = (dir / "strategy.json").string();
  auto load = [&](const std::string& text) {
    std::ofstream(config, std::ios::trunc) << text;
    try {
      LoadStrategyConfig(config);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  const std::string d = dir.string();
  EXPECT_EQ(load(R"({"trees": {"game": "nope.json"}})"),
            config + ": /trees/game: no file '" + d +
                "/nope.json' ('nope.json' is relative to the config's folder)");
  EXPECT_EQ(load(R"({"trees": {"player": "/no/such/player.json"}})"),
            config + ": /trees/player: no file '/no/such/player.json'");
  EXPECT_EQ(load(R"({"formations": "f.json"})"), config + ": /formations: no file '" + d +
                                                     "/f.json' ('f.json' is relative to the "
                                                     "config's folder)");
  EXPECT_EQ(load(R"({"plugin_paths": ["/no/plugins"]})"),
            config + ": /plugin_paths/0: no folder '/no/plugins'");
  fs::create_directories(dir / "sub");
  EXPECT_EQ(load(R"({"formations": "sub"})"),
            config + ": /formations: '" + d + "/sub' is a folder, expected a file");
  EXPECT_EQ(load(R"({"plugin_paths": ["strategy.json"]})"),
            config + ": /plugin_paths/0: '" + config + "' is a file, expected a folder of plugins");
  EXPECT_EQ(load(R"({"field": {}, "field": {}})"),
            config + ": /field: duplicate key 'field' (a key may appear once in an object)");
}

TEST(HostileConfig, APluginPathFolderThatIsNotThereIsRefused) {
  setenv("PBS_PLUGIN_PATH", (test::TestPluginDir("good") + "::/no/such/plugins").c_str(), 1);
  PluginHost host;
  try {
    host.ScanDefaultDirs();
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "PBS_PLUGIN_PATH: no folder '/no/such/plugins' (it holds ':'-separated plugin "
                 "folders; fix it or unset it)");
  }
  setenv("PBS_PLUGIN_PATH", test::TestPluginDir("good").c_str(), 1);
  PluginHost fine;
  EXPECT_NO_THROW(fine.ScanDefaultDirs());
  unsetenv("PBS_PLUGIN_PATH");
}

// Addresses are parsed strictly: sscanf's %d took "300.1.2.3" and is undefined past int.
TEST(HostileRefbox, AddressesOutOfRangeAreNoAddress) {
  EXPECT_EQ(refbox::TeamAddressForPeer("172.16.300.2"), "");
  EXPECT_EQ(refbox::TeamAddressForPeer("99999999999.16.1.2"), "");
  EXPECT_EQ(refbox::TeamAddressForPeer("172.16.49.2"), "224.16.32.49");
  EXPECT_THROW_MSG(refbox::ParseScriptLine("KICKOFF 300.16.32.49", "s.txt", 3), Error,
                   "^s\\.txt:3: unknown team '300\\.16\\.32\\.49' for KICKOFF");
  EXPECT_TRUE(refbox::ParseScriptLine("KICKOFF 224.16.32.49:2", "s.txt", 4).has_value());
  // A RefBox message with a key twice is refused, not "last wins".
  refbox::Parser parser;
  EXPECT_FALSE(parser.Parse(R"({"command": "STOP", "targetTeam": "", "command": "START"})"));
  EXPECT_EQ(parser.last_error(),
            "RefBox message 1: /command: duplicate key 'command' (a key may appear once in an "
            "object)");
  EXPECT_FALSE(parser.Parse(std::string(5000, '[')));
  EXPECT_EQ(parser.last_error(),
            "RefBox message 2: arrays and objects nested deeper than 128 levels (the limit for a "
            "document PBS reads)");
}

}  // namespace
}  // namespace pbs
