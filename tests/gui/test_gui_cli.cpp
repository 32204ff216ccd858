// `pbs-gui` on the command line: help, one clear line and exit 2 for a bad flag or file, and
// --screenshots (every tab of a seeded embedded match saved as PNG at the asked size).
#include <QImage>
#include <filesystem>

#include "gui_test_util.h"

namespace pbs::test {
namespace {

CliRun Gui(const std::string& args) {
  return RunBuilt("pbs-gui", args);
}

TEST(GuiCli, HelpAndBadFlagsExitTwoWithOneLine) {
  const CliRun help = Gui("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--backend"), std::string::npos);
  CliRun r = Gui("--backend simm");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs-gui: --backend: expected sim or udp, not 'simm' (did you mean 'sim'?)\n");
  r = Gui("--size 12x");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs-gui: --size: expected WIDTHxHEIGHT such as 1920x1080, not '12x'\n");
  r = Gui("--backend udp --seed 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs-gui: --opponent, --seed and --screenshots are for --backend sim\n");
  r = Gui("--opponent chaser --screenshots /tmp/x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--opponent: expected pbs, ball-chaser or static, not 'chaser'"),
            std::string::npos)
      << r.err;
  r = Gui("--config /nonexistent/strategy.json --screenshots /tmp/x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/strategy.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
}

TEST(GuiCli, ScreenshotsOfEveryTabAtTheAskedSize) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / OwnName("screenshots");
  std::filesystem::remove_all(dir);
  const CliRun r = Gui("--screenshots " + dir.string() + " --at 4 --size 1280x720 --seed 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto files = r.out_lines();
  ASSERT_GE(files.size(), 4u);
  EXPECT_NE(files[0].find("game-refbox-1280x720.png"), std::string::npos) << files[0];
  for (const std::string& f : files) {
    QImage image(QString::fromStdString(f));
    ASSERT_FALSE(image.isNull()) << f;
    EXPECT_EQ(image.width(), 1280) << f;
    EXPECT_EQ(image.height(), 720) << f;
    EXPECT_GT(DistinctColours(image), 20) << f;
  }
}

}  // namespace
}  // namespace pbs::test
