#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "test_util.h"

namespace pbs {
namespace {

ArgParser Parser() {
  ArgParser p("pbs eval", "Runs one tick.", "SITUATION [--json]");
  p.Switch("--json", "JSON").Option("--repeat", "N", "times").Positionals(1, 1);
  return p;
}

TEST(ArgParser, FlagsValuesAndPositionals) {
  ArgParser p = Parser();
  ASSERT_TRUE(p.Parse({"s.json", "--json", "--repeat", "5"}));
  EXPECT_TRUE(p.Has("--json"));
  EXPECT_EQ(p.Integer("--repeat", 1), 5);
  EXPECT_EQ(p.positionals().at(0), "s.json");
  ArgParser q = Parser();
  ASSERT_TRUE(q.Parse({"--repeat=7", "-"}));
  EXPECT_EQ(q.Integer("--repeat", 1), 7);
}

TEST(ArgParser, BadCommandLinesAreOneClearLine) {
  EXPECT_THROW_MSG(
      Parser().Parse({"s", "--jsn"}), UsageError,
      "^pbs eval: unknown flag '--jsn' \\(did you mean '--json'\\?\\) \\(see pbs eval --help\\)$");
  EXPECT_THROW_MSG(Parser().Parse({"s", "--repeat"}), UsageError,
                   "^pbs eval: --repeat needs a value \\(N\\)$");
  EXPECT_THROW_MSG(Parser().Parse({}), UsageError, "^pbs eval: missing argument");
  EXPECT_THROW_MSG(Parser().Parse({"a", "b"}), UsageError, "^pbs eval: unexpected argument 'b'");
  ArgParser p = Parser();
  p.Parse({"s", "--repeat", "x"});
  EXPECT_THROW_MSG(p.Integer("--repeat", 1), UsageError,
                   "^pbs eval: --repeat expects an integer, got 'x'$");
}

// The real executable: an unknown command or flag is one line on stderr and exit status 2.
TEST(PbsCommand, UnknownCommandAndFlagExitTwoWithOneLine) {
  std::string err;
  EXPECT_EQ(test::RunPbs("evl", nullptr, &err), 2);
  EXPECT_EQ(err, "pbs: unknown command 'evl' (did you mean 'eval'?) (see pbs --help)\n");
  EXPECT_EQ(test::RunPbs("plugins --jsonn", nullptr, &err), 2);
  EXPECT_EQ(
      err,
      "pbs plugins: unknown flag '--jsonn' (did you mean '--json'?) (see pbs plugins --help)\n");
  EXPECT_EQ(test::RunPbs("plugins --config /no/such.json", nullptr, &err), 2);
  EXPECT_EQ(err, "pbs plugins: /no/such.json: cannot open: No such file or directory\n");
}

TEST(PbsCommand, EveryCommandExplainsItself) {
  std::string err;
  for (const char* c : {"match", "eval", "station", "sim", "refbox", "replay", "plugins"}) {
    EXPECT_EQ(test::RunPbs(std::string(c) + " --help", nullptr, &err), 0) << c;
    EXPECT_EQ(err, "") << c;
  }
  EXPECT_EQ(test::RunPbs("--help", nullptr, &err), 0);
}

// The names listed under `heading:` in a --help text ("commands:", "subcommands:").
std::vector<std::string> ListedNames(const std::string& help, const std::string& heading) {
  std::vector<std::string> names;
  bool in = false;
  for (const std::string& line : test::CliRun::Lines(help)) {
    if (line == heading) {
      in = true;
    } else if (in && line.rfind("  ", 0) == 0) {
      std::istringstream words(line);
      std::string name;
      words >> name;
      names.push_back(name);
    } else if (in) {
      break;
    }
  }
  return names;
}

// The flags a --help text lists that its usage line (the first line) leaves out. A flag counts as
// named when it appears whole: "--log" is not named by "--log-dir".
std::vector<std::string> FlagsMissingFromUsage(const std::string& help) {
  const std::vector<std::string> lines = test::CliRun::Lines(help);
  if (lines.empty()) return {"<no help text>"};
  const std::string usage = lines[0] + " ";
  std::vector<std::string> missing;
  for (const std::string& line : lines) {
    if (line.rfind("  --", 0) != 0) continue;
    std::istringstream words(line);
    std::string flag;
    words >> flag;
    if (flag == "--help") continue;
    bool named = false;
    for (std::size_t at = usage.find(flag); at != std::string::npos && !named;
         at = usage.find(flag, at + 1)) {
      const char next = usage[at + flag.size()];
      named = !(std::isalnum(static_cast<unsigned char>(next)) || next == '-' || next == '_');
    }
    if (!named) missing.push_back(flag);
  }
  return missing;
}

TEST(PbsCommand, EveryUsageLineNamesEveryFlag) {
  const test::CliRun top = test::RunPbs("--help");
  ASSERT_EQ(top.status, 0);
  std::vector<std::string> commands = ListedNames(top.out, "commands:");
  ASSERT_GE(commands.size(), 8u) << top.out;
  std::vector<std::string> with_subs;
  for (const std::string& c : commands) {
    const test::CliRun help = test::RunPbs(c + " --help");
    for (const std::string& sub : ListedNames(help.out, "subcommands:"))
      with_subs.push_back(c + " " + sub);
  }
  ASSERT_FALSE(with_subs.empty()) << "pbs log lists its subcommands";
  commands.insert(commands.end(), with_subs.begin(), with_subs.end());
  for (const std::string& c : commands) {
    const test::CliRun help = test::RunPbs(c + " --help");
    EXPECT_EQ(help.status, 0) << c;
    EXPECT_THAT(FlagsMissingFromUsage(help.out), ::testing::IsEmpty()) << "pbs " << c;
  }
#ifdef PBS_TEST_HAS_GUI
  const test::CliRun gui = test::RunBuilt("pbs-gui", "--help");
  EXPECT_EQ(gui.status, 0);
  EXPECT_THAT(gui.out, ::testing::StartsWith("usage: pbs-gui "));
  EXPECT_THAT(FlagsMissingFromUsage(gui.out), ::testing::IsEmpty()) << "pbs-gui";
#endif
}

// The check itself: a flag the usage line leaves out, or names only as a prefix, is found.
TEST(PbsCommand, UsageCheckFindsAFlagLeftOut) {
  EXPECT_THAT(FlagsMissingFromUsage("usage: pbs x [--log-dir DIR] [--json]\n\nflags:\n"
                                    "  --log FILE   a\n  --log-dir DIR   b\n  --json   c\n"
                                    "  --help   this text\n"),
              ::testing::ElementsAre("--log"));
}

#ifdef PBS_TEST_HAS_GUI
// The window's errors carry its name once.
TEST(PbsCommand, GuiErrorsNameTheProgramOnce) {
  const test::CliRun r = test::RunBuilt("pbs-gui", "--frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs-gui: unknown flag '--frobnicate' (see pbs-gui --help)\n");
  const test::CliRun s = test::RunBuilt("pbs-gui", "--speed 0.001");
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, "pbs-gui: --speed expects 0 or a factor in [0.01, 1000], got '0.001'\n");
  const test::CliRun b = test::RunBuilt("pbs-gui", "--backend upd");
  EXPECT_EQ(b.status, 2);
  EXPECT_EQ(b.err, "pbs-gui: --backend: expected sim or udp, not 'upd' (did you mean 'udp'?)\n");
}
#endif

TEST(PbsCommand, PluginsListsBuiltInsAsJson) {
  const std::string file = ::testing::TempDir() + "/plugins_list.json";
  const std::string cmd =
      std::string(PBS_BUILD_BIN_DIR) + "/pbs plugins --json --kind base_map > " + file;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  FILE* f = std::fopen(file.c_str(), "r");
  ASSERT_TRUE(f);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  std::fclose(f);
  EXPECT_THAT(out, ::testing::HasSubstr("\"name\": \"forward_field\""));
  EXPECT_THAT(out, ::testing::HasSubstr("\"unit\": \"1\""));
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("\"kind\": \"formula\"")));
}

}  // namespace
}  // namespace pbs
