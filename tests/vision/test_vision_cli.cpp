// `pbs vision` end to end against `pbs sim` (both real processes, gRPC and UDP on loopback):
// the list, one frame of each kind into a file, and every bad command line, file or request
// as one line on stderr with its exit status.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/link_test_util.h"
#include "pbs/core/link/network_config.h"
#include "vision_test_util.h"

namespace pbs::test {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A network config on free ports of its own, the robots' cameras on free TCP ports.
std::string Network(std::vector<int>* vision_ports = nullptr) {
  const auto udp = FreeUdpPorts(20);
  const std::vector<int> tcp = FreeTcpPorts(5);
  link::NetworkConfig c;
  for (int id = 1; id <= 5; ++id) {
    link::RobotAddress a;
    a.id = id;
    a.address = 0x7F000001;
    const std::size_t k = static_cast<std::size_t>(4 * (id - 1));
    a.report_port = udp[k];
    a.command_port = udp[k + 1];
    a.debug_port = udp[k + 2];
    a.debug_robot_port = udp[k + 3];
    a.vision_port = static_cast<std::uint16_t>(tcp[static_cast<std::size_t>(id - 1)]);
    c.robots.push_back(a);
  }
  c.refbox_port = 1;
  if (vision_ports) *vision_ports = tcp;
  const std::string path = FreshPath("vision-cli", "network.json");
  std::ofstream(path) << NetworkConfigText(c);
  return path;
}

TEST(VisionCli, BadCommandLinesAndFilesAreOneLineAndExitTwo) {
  struct Case {
    std::string args, err;
  };
  const std::string lar = std::string(PBS_SOURCE_DIR) + "/config/network/lar-real.json";
  const Case cases[] = {
      {"--list", "pbs vision: --robot N is required\n"},
      {"--robot 1", "pbs vision: expected --list or --camera NAME (one of them)\n"},
      {"--robot 1 --list --camera omni",
       "pbs vision: expected --list or --camera NAME (one of them)\n"},
      {"--robot 1 --camera omni", "pbs vision: --camera needs --out FRAME.png (or .jpg)\n"},
      {"--robot 1 --camera omni --out f.bmp",
       "--out: expected a file name ending in .png, .jpg or .jpeg, not 'f.bmp'\n"},
      {"--robot 0 --list", "--robot: expected 1 .. 255\n"},
      {"--robot 1 --list --overlay lines", "pbs vision: --list takes no --out or --overlay\n"},
      {"--robot 1 --list --address 127.0.0.1:1 --network " + lar,
       "pbs vision: --address excludes --network\n"},
      {"--robot 1 --list --network " + lar,
       "pbs vision: " + lar +
           ": robot 1 has no vision_port (where it serves its cameras, docs/network.md)\n"},
      {"--robot 9 --list", "pbs vision: " + std::string(PBS_BUILD_BIN_DIR) +
                               "/../share/pbs/config/network/loopback.json: /robots: no robot 9\n"},
  };
  for (const Case& c : cases) {
    const CliRun r = RunPbs("vision " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    // The default network config's path is printed as found (ShareDir), not normalised.
    if (c.args == "--robot 9 --list")
      EXPECT_THAT(r.err, ::testing::MatchesRegex(
                             "pbs vision: .*/share/pbs/config/network/loopback.json: /robots: "
                             "no robot 9\n"));
    else
      EXPECT_EQ(r.err, c.err) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST(VisionCli, AnUnreachableRobotExitsOne) {
  const std::vector<int> ports = FreeTcpPorts(1);
  const std::string at = "127.0.0.1:" + std::to_string(ports[0]);
  const CliRun r = RunPbs("vision --address " + at + " --robot 1 --list --timeout 2");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, ::testing::StartsWith("pbs vision: " + at + ": UNAVAILABLE: "));
  EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
}

TEST(VisionCli, ListsAndGrabsEveryCameraOfPbsSim) {
  std::vector<int> ports;
  const std::string net = Network(&ports);
  const std::string sim_cmd = std::string(PBS_BUILD_BIN_DIR) +
                              "/pbs sim --duration 10 --json --network " + net + " 2>/dev/null";
  FILE* sim = popen(sim_cmd.c_str(), "r");
  ASSERT_NE(sim, nullptr);
  // Wait for the simulator to serve.
  CliRun list;
  for (int i = 0; i < 50; ++i) {
    list = RunPbs("vision --network " + net + " --robot 2 --list");
    if (list.status == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(list.status, 0) << list.err;
  const auto lines = list.out_lines();
  ASSERT_EQ(lines.size(), 8u) << list.out;
  EXPECT_EQ(lines[0], "robot 2 at 127.0.0.1:" + std::to_string(ports[1]) + ": 4 cameras");
  EXPECT_EQ(lines[1],
            "  omni  480x480 RGB8, up to 30 Hz, PNG JPEG: omnidirectional (catadioptric) camera: "
            "360 degrees, forward up");
  EXPECT_THAT(lines[2], ::testing::StartsWith("    --overlay detections: "));
  EXPECT_THAT(lines[7],
              ::testing::StartsWith("  front_depth  320x240 DEPTH16, up to 30 Hz, PNG: "));
  const CliRun json = RunPbs("vision --network " + net + " --robot 4 --list --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const Json j = ParseJson(json.out, "stdout");
  EXPECT_EQ(j["robot"], 4);
  ASSERT_EQ(j["cameras"].size(), 4u);
  EXPECT_EQ(j["cameras"][3]["depth_unit_m"], 0.001);

  struct Grab {
    std::string args, file;
    int width, height;
    vision::PixelFormat format;
    vision::Encoding encoding;
  };
  const fs::path dir = FreshDir("vision-cli", "frames");
  const Grab grabs[] = {
      {"--robot 1 --camera omni --overlay detections,lines", "omni.png", 480, 480,
       vision::PixelFormat::kRgb8, vision::Encoding::kPng},
      {"--robot 2 --camera lines", "lines.png", 480, 480, vision::PixelFormat::kGray8,
       vision::Encoding::kPng},
      {"--robot 3 --camera front_rgb --overlay detections", "front.jpg", 320, 240,
       vision::PixelFormat::kRgb8, vision::Encoding::kJpeg},
      {"--robot 5 --camera front_depth", "depth.png", 320, 240, vision::PixelFormat::kDepth16,
       vision::Encoding::kPng},
  };
  for (const Grab& g : grabs) {
    const std::string out = (dir / g.file).string();
    const CliRun r = RunPbs("vision --network " + net + " " + g.args + " --out " + out);
    ASSERT_EQ(r.status, 0) << g.args << ": " << r.err;
    EXPECT_THAT(r.out, ::testing::StartsWith(out + ": robot ")) << r.out;
    EXPECT_THAT(r.out, ::testing::HasSubstr(" bytes, ")) << r.out;
    const std::string bytes = ReadFile(out);
    EXPECT_EQ(vision::SniffEncoding(bytes), g.encoding) << g.file;
    const vision::Image img = vision::DecodeImage(bytes);
    EXPECT_EQ(img.width, g.width) << g.file;
    EXPECT_EQ(img.height, g.height) << g.file;
    EXPECT_EQ(img.format, g.format) << g.file;
  }
  // A request the robot refuses: its reason, exit 2, no file.
  const std::string bad = (dir / "depth.jpg").string();
  CliRun r = RunPbs("vision --network " + net + " --robot 5 --camera front_depth --out " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err,
              ::testing::MatchesRegex("pbs vision: 127.0.0.1:[0-9]+: INVALID_ARGUMENT: robot "
                                      "5 camera 'front_depth' cannot send JPEG \\(it sends "
                                      "PNG\\)\n"));
  EXPECT_FALSE(fs::exists(bad));
  r = RunPbs("vision --network " + net + " --robot 1 --camera omni --overlay boxes --out " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("has no overlay 'boxes'"));

  std::string text;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, sim)) > 0;) text.append(buf, n);
  EXPECT_EQ(pclose(sim), 0);
  const Json closing = ParseJson(text, "pbs sim --json");
  EXPECT_EQ(closing["camera_frames_sent"], 4);
  EXPECT_GT(closing["reports_sent"].get<int>(), 100);
}

}  // namespace
}  // namespace pbs::test
