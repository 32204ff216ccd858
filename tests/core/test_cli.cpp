#include <cstdio>
#include <cstdlib>
#include <string>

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
