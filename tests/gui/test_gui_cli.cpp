// `pbs-gui` on the command line: help, one clear line and exit 2 for a bad flag or file, and
// --screenshots (every tab of a seeded embedded match saved as PNG at the asked size).
#include <unistd.h>

#include <QImage>
#include <cstdio>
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
  EXPECT_EQ(r.err, "pbs-gui: --opponent and --seed are for --backend sim\n");
  r = Gui("--port-offset 1000");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "pbs-gui: --port-offset is for --backend udp\n");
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

// Over UDP, as a team runs it at the venue: `pbs sim` and the window on their own ports (a port
// offset, so other simulators on this machine do not collide), the window's tabs saved after
// two real seconds. Without a simulator the window says nobody reported.
TEST(GuiCli, ScreenshotsOverUdpFromPbsSimOnOffsetPorts) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / OwnName("udp_screenshots");
  std::filesystem::remove_all(dir);
  const std::string offset = std::to_string(5000 + getpid() % 2000);
  const std::string gui_args = "--backend udp --port-offset " + offset +
                               " --no-log --screenshots " + dir.string() + " --size 1024x640 --at ";

  const CliRun alone = Gui(gui_args + "1");
  ASSERT_EQ(alone.status, 0) << alone.err;
  EXPECT_NE(alone.err.find("pbs-gui: warning: no robot reported over UDP in 1 s"),
            std::string::npos)
      << alone.err;

  FILE* sim = popen((std::string(PBS_BUILD_BIN_DIR) + "/pbs sim --port-offset " + offset +
                     " --duration 6 --seed 3 2>&1")
                        .c_str(),
                    "r");
  ASSERT_NE(sim, nullptr);
  const CliRun r = Gui(gui_args + "2.5");
  std::string sim_out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, sim)) > 0;) sim_out.append(buf, n);
  pclose(sim);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("no robot reported"), std::string::npos) << r.err;
  const auto files = r.out_lines();
  ASSERT_GE(files.size(), 4u) << r.out;
  EXPECT_NE(files[0].find("game-refbox-1024x640.png"), std::string::npos) << files[0];
  for (const std::string& f : files) {
    QImage image(QString::fromStdString(f));
    ASSERT_FALSE(image.isNull()) << f;
    EXPECT_EQ(image.width(), 1024) << f;
    EXPECT_GT(DistinctColours(image), 20) << f;
  }
  EXPECT_NE(sim_out.find("pbs sim: score"), std::string::npos) << sim_out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pbs::test
