// Heat-map files: eq 8.1 colours, the PNG container (chunks, CRCs, the deflated image data,
// Adler-32), the CSV layout and the sidecar, and `pbs eval --maps` end to end.
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/map_export.h"
#include "pbs/core/png.h"
#include "tests/test_util.h"

namespace fs = std::filesystem;

namespace pbs {
namespace {

std::uint32_t U32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Reads our PNGs back: checks every chunk's CRC and inflates the image data.
struct DecodedPng {
  std::uint32_t width = 0, height = 0;
  std::string raw;  // filter byte + RGB per scanline
  std::size_t compressed_bytes = 0;
};
DecodedPng Decode(const std::string& png) {
  DecodedPng d;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  std::size_t at = 8;
  std::vector<std::string> types;
  while (at < png.size()) {
    const std::uint32_t len = U32(png, at);
    const std::string type = png.substr(at + 4, 4);
    const std::string data = png.substr(at + 8, len);
    const auto* p = reinterpret_cast<const std::uint8_t*>(png.data() + at + 4);
    EXPECT_EQ(Crc32(p, len + 4), U32(png, at + 8 + len)) << type;
    types.push_back(type);
    if (type == "IHDR") {
      d.width = U32(data, 0);
      d.height = U32(data, 4);
      EXPECT_EQ(data.substr(8), std::string("\x08\x02\x00\x00\x00", 5));
    }
    if (type == "IDAT") idat += data;
    at += 12 + len;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  EXPECT_EQ(std::uint8_t(idat[0]), 0x78);
  // Inflated by zlib (the same library that deflated it, but it checks the stream as any PNG
  // reader would: the header, every block, and the Adler-32 at its end).
  d.raw.resize(static_cast<std::size_t>(d.height) * (1 + 3 * static_cast<std::size_t>(d.width)));
  uLongf size = static_cast<uLongf>(d.raw.size());
  EXPECT_EQ(
      uncompress(reinterpret_cast<Bytef*>(d.raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())),
      Z_OK);
  EXPECT_EQ(size, d.raw.size());
  EXPECT_EQ(U32(idat, idat.size() - 4),
            Adler32(reinterpret_cast<const std::uint8_t*>(d.raw.data()), d.raw.size()));
  d.compressed_bytes = idat.size();
  return d;
}

TEST(HeatMapExport, ChecksumsMatchTheirStandards) {
  const std::string check = "123456789";
  EXPECT_EQ(Crc32(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0xCBF43926u);
  const std::string wiki = "Wikipedia";
  EXPECT_EQ(Adler32(reinterpret_cast<const std::uint8_t*>(wiki.data()), wiki.size()), 0x11E60398u);
}

TEST(HeatMapExport, ColoursFollowEq81) {
  EXPECT_EQ(HeatColour(1.0f), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(HeatColour(-1.0f), (std::array<std::uint8_t, 3>{1, 0, 254}));
  EXPECT_EQ(HeatColour(0.0f), (std::array<std::uint8_t, 3>{128, 0, 127}));
  EXPECT_EQ(HeatColour(0.5f),
            (std::array<std::uint8_t, 3>{192, 0, 64}));  // 191.5 and 63.5 round up
  EXPECT_EQ(HeatColour(3.0f), HeatColour(1.0f));         // clipped
}

TEST(HeatMapExport, PngHoldsThePixelsWithPlusYUp) {
  sdk::GridSpec g;
  g.cell_m = 0.1;
  g.cols = 200;
  g.rows = 150;  // 90 KB of pixels
  std::vector<float> v(static_cast<std::size_t>(g.size()), 0.0f);
  v[static_cast<std::size_t>(g.Index(0, 0))] = 1.0f;       // bottom-left of the field
  v[static_cast<std::size_t>(g.Index(199, 149))] = -1.0f;  // top-right
  const DecodedPng d = Decode(MapToPng(g, v.data()));
  EXPECT_EQ(d.width, 200u);
  EXPECT_EQ(d.height, 150u);
  ASSERT_EQ(d.raw.size(), 150u * (1 + 600));
  auto pixel = [&](int x, int y) {  // y = 0 is the image's top row
    const std::size_t at = static_cast<std::size_t>(y) * 601 + 1 + static_cast<std::size_t>(x) * 3;
    return std::array<std::uint8_t, 3>{std::uint8_t(d.raw[at]), std::uint8_t(d.raw[at + 1]),
                                       std::uint8_t(d.raw[at + 2])};
  };
  EXPECT_EQ(pixel(0, 149), HeatColour(1.0f));
  EXPECT_EQ(pixel(199, 0), HeatColour(-1.0f));
  EXPECT_EQ(pixel(5, 5), HeatColour(0.0f));
  for (int y = 0; y < 150; ++y) EXPECT_EQ(d.raw[static_cast<std::size_t>(y) * 601], 0);
  // A map flat but for two cells compresses to a small fraction of its pixels.
  EXPECT_LT(d.compressed_bytes, d.raw.size() / 20);
  EXPECT_THROW_MSG(EncodePngRgb(2, 2, std::vector<std::uint8_t>(5)), Error,
                   "5 bytes do not make 2 x 2");
}

TEST(HeatMapExport, CsvHasOneLinePerRowFromTheOriginUp) {
  sdk::GridSpec g;
  g.cols = 3;
  g.rows = 2;
  const std::vector<float> v{0.5f, -1.0f, 0.25f, 1.0f, 0.1f, 0.0f};
  EXPECT_EQ(MapToCsv(g, v.data()), "0.5,-1,0.25\n1,0.1,0\n");
}

TEST(HeatMapExport, WritesCsvSidecarAndPng) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbs_test_map_export_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const sdk::GridSpec g = sdk::GridSpec::ForField(sdk::Field{}, 0.1);
  std::vector<float> v(static_cast<std::size_t>(g.size()), 0.25f);
  MapExportInfo info;
  info.robot_id = 3;
  info.player_state = "OurBall/!InPath/LPass";
  info.has_target = true;
  info.target = {1.5, -2.0};
  WriteMapFiles(dir.string(), "robot-3", g, v.data(), info);
  const Json side = LoadJsonFile((dir / "robot-3.json").string());
  EXPECT_EQ(side["robot"], 3);
  EXPECT_EQ(side["player_state"], "OurBall/!InPath/LPass");
  EXPECT_EQ(side["origin_m"], Json({-12.0, -8.0}));
  EXPECT_EQ(side["cell_m"], 0.1);
  EXPECT_EQ(side["rows"], 160);
  EXPECT_EQ(side["cols"], 240);
  EXPECT_EQ(side["target"], Json({1.5, -2.0}));
  EXPECT_THAT(side["row_order"].get<std::string>(), ::testing::StartsWith("+y"));
  std::ifstream csv(dir / "robot-3.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) {
    ++lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 239);
  }
  EXPECT_EQ(lines, 160);
  EXPECT_TRUE(fs::exists(dir / "robot-3.png"));
  fs::remove_all(dir);
}

// `pbs eval --maps` writes every field robot's map; a weights typo in a tree is one clear line.
std::string RunPbs(const std::string& args, int* status) {
  const std::string cmd = std::string(PBS_BUILD_BIN_DIR) + "/pbs eval " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  *status = pclose(p);
  return out;
}

TEST(HeatMapExport, PbsEvalWritesEveryFieldRobotsMap) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbs_test_eval_maps_" + std::to_string(getpid()));
  fs::remove_all(dir);
  int status = 0;
  const std::string out =
      RunPbs(std::string(PBS_SOURCE_DIR) + "/config/situations/demo.json --maps " + dir.string() +
                 " --maps-detail",
             &status);
  ASSERT_EQ(status, 0) << out;
  const Json decision = ParseJson(out, "stdout");
  ASSERT_EQ(decision["robots"].size(), 5u);
  EXPECT_TRUE(decision["robots"][0]["target"].is_null());  // the goalkeeper has no map
  EXPECT_FALSE(fs::exists(dir / "robot-1.csv"));
  for (const Json& r : decision["robots"]) {
    if (r["id"] == 1) continue;
    const std::string id = std::to_string(r["id"].get<int>());
    ASSERT_TRUE(r["target"].is_array()) << r.dump();
    const double x = r["target"][0], y = r["target"][1];
    EXPECT_LE(std::abs(x), 11.0);
    EXPECT_LE(std::abs(y), 7.0);
    for (const char* ext : {".csv", ".json", ".png"})
      EXPECT_TRUE(fs::exists(dir / ("robot-" + id + ext))) << id << ext;
  }
  // The player tree's states (the play is 2 -> 5 -> goal).
  EXPECT_EQ(decision["robots"][1]["player_state"], "OurBall/InPath/MyBall/Pass");
  EXPECT_EQ(decision["robots"][4]["player_state"], "OurBall/InPath/FriendBall/Pass");
  // Detail: the holder's weighted contributions, e.g. the dribble rule.
  EXPECT_TRUE(fs::exists(dir / "robot-2-dribble_radius.csv"));
  EXPECT_TRUE(fs::exists(dir / "robot-2-opponents_cone.png"));
  EXPECT_FALSE(fs::exists(dir / "robot-2-zone.csv"));  // weight 0: not written
  fs::remove_all(dir);
}

TEST(HeatMapExport, PbsEvalRefusesAWeightsTypoInThePlayerTree) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbs_test_eval_typo_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "strategy.json")
      << R"({"trees": {"player": ")" << test::DataPath("trees/unknown_base_map.json") << R"("}})";
  int status = 0;
  const std::string out =
      RunPbs(std::string(PBS_SOURCE_DIR) + "/config/situations/demo.json --config " +
                 (dir / "strategy.json").string(),
             &status);
  EXPECT_NE(status, 0);
  EXPECT_THAT(out,
              ::testing::HasSubstr("unknown_base_map.json: /OurBall/InPath/weights/opponnets: no "
                                   "base map 'opponnets' (did you mean 'opponents_circle'?)"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pbs
