// Hostile command lines: every numeric flag of `pbs` and `pbs-gui` is finite and in range, or
// one clear line on stderr and exit status 2 (the campaign's `--duration nan` never stopped,
// `--from nan` printed nothing and exited 0). And inputs the commands read whole: /dev/zero, a
// folder, a config whose trees are broken.
#include <filesystem>
#include <fstream>

#include "test_util.h"

namespace pbs {
namespace {

namespace fs = std::filesystem;

struct FlagCase {
  const char* program;
  const char* args;
  const char* error;  // the whole of stderr, without its newline
};

const FlagCase kCampaign[] = {
    FlagCase{"pbs", "station --duration nan",
             "pbs station: --duration expects a finite number, got 'nan'"},
    FlagCase{"pbs", "station --duration -1",
             "pbs station: --duration expects seconds in [0, 1e+07], got '-1'"},
    FlagCase{"pbs", "station --rate inf", "pbs station: --rate expects a finite number, got 'inf'"},
    FlagCase{"pbs", "station --rate 0",
             "pbs station: --rate expects ticks per second in [1, 1000], got '0'"},
    FlagCase{"pbs", "replay none.pbslog --from nan",
             "pbs replay: --from expects a finite number, got 'nan'"},
    FlagCase{"pbs", "replay none.pbslog --to -5",
             "pbs replay: --to expects seconds in [0, 1e+07], got '-5'"},
    FlagCase{"pbs", "replay none.pbslog --speed nan",
             "pbs replay: --speed expects a finite number, got 'nan'"},
    FlagCase{"pbs", "replay none.pbslog --speed 1e-9",
             "pbs replay: --speed expects 0 or a factor in [0.01, 1000], got '1e-9'"},
    FlagCase{"pbs", "replay none.pbslog --speed 1e400",
             "pbs replay: --speed expects a finite number, got '1e400'"},
    FlagCase{"pbs", "match --duration nan",
             "pbs match: --duration expects a finite number, got 'nan'"},
    FlagCase{"pbs", "match --duration 1e9",
             "pbs match: --duration expects simulated seconds in [1, 1e+06], got '1e9'"},
    FlagCase{"pbs", "match --half 5000",
             "pbs match: --half expects seconds (at most the duration) in [0, 1200], got "
             "'5000'"},
    FlagCase{"pbs", "match --seed -1",
             "pbs match: --seed expects an integer in [0, 4294967295], got '-1'"},
    FlagCase{"pbs", "match --matches 0",
             "pbs match: --matches expects an integer in [1, 100000], got '0'"},
    FlagCase{"pbs", "sim --duration nan", "pbs sim: --duration expects a finite number, got 'nan'"},
    FlagCase{"pbs", "sim --seed 99999999999",
             "pbs sim: --seed expects an integer in [0, 4294967295], got '99999999999'"},
    FlagCase{"pbs", "refbox --port 99999",
             "pbs refbox: --port expects an integer in [0, 65535], got '99999'"},
    FlagCase{"pbs", "refbox --linger nan",
             "pbs refbox: --linger expects a finite number, got 'nan'"},
    FlagCase{"pbs", "refbox --team 300.16.32.1",
             "pbs refbox: --team expects a team address like 224.16.32.49, got '300.16.32.1'"},
    FlagCase{"pbs", "refbox --clients -1",
             "pbs refbox: --clients expects an integer in [0, 1000], got '-1'"},
    FlagCase{"pbs", "eval none.json --repeat 0",
             "pbs eval: --repeat expects a count of at least 1 (and at most 1000000), got 0"},
    FlagCase{"pbs", "log stats none.pbslog --rate nan",
             "pbs log stats: --rate expects a finite number, got 'nan'"},
    FlagCase{"pbs", "log stats none.pbslog --gap-ms 0",
             "pbs log stats: --gap-ms expects milliseconds in [1, 1e+06], got '0'"},
    FlagCase{"pbs-gui", "--speed nan", "pbs-gui: --speed expects a finite number, got 'nan'"},
    FlagCase{"pbs-gui", "--speed 1e-300",
             "pbs-gui: --speed expects 0 or a factor in [0.01, 1000], got '1e-300'"},
    FlagCase{"pbs-gui", "--duration nan", "pbs-gui: --duration expects a finite number, got 'nan'"},
    FlagCase{"pbs-gui", "--robot 9", "pbs-gui: --robot expects an integer in [1, 5], got '9'"},
    FlagCase{"pbs-gui", "--size 99999999999x480",
             "pbs-gui: --size: expected WIDTHxHEIGHT such as 1920x1080, not "
             "'99999999999x480'"},
};

TEST(HostileCli, EveryBadNumericFlagIsOneLineAndExitTwo) {
  for (const FlagCase& c : kCampaign) {
    SCOPED_TRACE(std::string(c.program) + " " + c.args);
    if (!fs::exists(std::string(PBS_BUILD_BIN_DIR) + "/" + c.program)) continue;  // no GUI built
    // The flags are read before any file: a log or situation that is not there does not matter.
    const test::CliRun r = test::RunBuilt(c.program, c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, std::string(c.error) + "\n");
    EXPECT_EQ(r.out, "");
  }
}

TEST(HostileCli, DevZeroAndAFolderAsASituationAreRefusedByName) {
  test::CliRun r = test::RunPbs("eval /dev/zero");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "pbs eval: /dev/zero: more than 64 MiB; refusing to read further (the limit for a file "
            "PBS reads)\n");
  r = test::RunPbs("eval - < /dev/zero");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::StartsWith("pbs eval: <stdin>: more than 64 MiB"));
  const fs::path dir = test::FreshDir("pbs_hostile_cli", "situation");
  r = test::RunPbs("eval " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs eval: " + dir.string() + ": is a folder, expected a file\n");
}

TEST(HostileCli, PluginsWithAConfigChecksItsTreesFormationsAndFormulae) {
  const fs::path dir = test::FreshDir("pbs_hostile_cli", "plugins");
  const std::string tree = (dir / "game.json").string();
  std::ofstream(tree)
      << R"({"condition": "bal", "B": {"skills": ["Move"]}, "!B": {"skills": ["Move"]}})";
  const std::string config = (dir / "strategy.json").string();
  std::ofstream(config) << R"({"trees": {"game": "game.json"}})";
  test::CliRun r = test::RunPbs("plugins --config " + config);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr(tree + ": /condition: no condition plugin 'bal' (did you "
                                                 "mean 'ball'?)"));
  std::ofstream(config, std::ios::trunc) << R"({"formulas": {"pass": "pas_probability"}})";
  r = test::RunPbs("plugins --config " + config);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("pas_probability"));
  const std::string formations = (dir / "formations.json").string();
  std::ofstream(formations) << R"({"formations": {"a": {"zones": [{"x": 90, "y": 0}]}}, )"
                               R"("offensive": "a", "defensive": "a"})";
  std::ofstream(config, std::ios::trunc) << R"({"formations": "formations.json"})";
  r = test::RunPbs("plugins --config " + config);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr(formations + ": /formations/a/zones/0/x: zone (90, 0) m "
                                                       "is outside the field"));
  std::ofstream(config, std::ios::trunc) << "{}";
  r = test::RunPbs("plugins --config " + config);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr(config + ": its formulae, base maps, trees and "
                                                   "formations load"));
}

}  // namespace
}  // namespace pbs
