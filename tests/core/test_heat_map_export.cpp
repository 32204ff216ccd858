// Heat-map files: eq 8.1 colours, the PNG container (chunks, CRCs, the deflated image data,
// Adler-32), the CSV layout and the sidecar, and `pbs eval --maps` end to end.
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cmath>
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

// Pixel (x, y) of a decoded image, y = 0 its top row.
std::array<std::uint8_t, 3> Pixel(const DecodedPng& d, int x, int y) {
  const std::size_t at = static_cast<std::size_t>(y) * (1 + 3 * std::size_t{d.width}) + 1 +
                         static_cast<std::size_t>(x) * 3;
  return {std::uint8_t(d.raw[at]), std::uint8_t(d.raw[at + 1]), std::uint8_t(d.raw[at + 2])};
}

// The pixel at the centre of the field point (x, y) m of an annotated PNG of `g`.
std::array<std::uint8_t, 3> FieldPixel(const DecodedPng& d, const sdk::GridSpec& g, double x,
                                       double y) {
  const double per_m = AnnotatedPngCellPixels(g) / g.cell_m;
  return Pixel(
      d, static_cast<int>(std::floor((x - g.origin_x) * per_m)),
      static_cast<int>(std::floor(g.rows * AnnotatedPngCellPixels(g) - (y - g.origin_y) * per_m)));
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

TEST(HeatMapExport, AnnotatedPngDrawsTheMarkersAndALegend) {
  const sdk::GridSpec g = sdk::GridSpec::ForField(sdk::Field{}, 0.1);
  ASSERT_EQ(AnnotatedPngCellPixels(g), 3);
  std::vector<float> v(static_cast<std::size_t>(g.size()), 0.0f);
  v[static_cast<std::size_t>(g.Index(0, 0))] = 1.0f;  // bottom-left cell
  MapMarkers m;
  m.has_self = true;
  m.self = {1.0, 2.0};
  m.teammates = {{-3.0, 0.0}};
  m.opponents = {{4.0, -2.0}, {-8.0, 5.0}};
  m.has_ball = true;
  m.ball = {0.0, -4.0};
  m.has_target = true;
  m.target = {-6.0, 3.0};
  const DecodedPng d = Decode(MapToAnnotatedPng(g, v.data(), m));
  ASSERT_EQ(d.width, 720u);
  ASSERT_EQ(d.height, 480u + static_cast<unsigned>(AnnotatedPngLegendPixels()));
  // The field: cell (0, 0) is the 3 x 3 square at the bottom-left of the field part.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(Pixel(d, k, 479 - k), HeatColour(1.0f));
    EXPECT_EQ(Pixel(d, 3, 479 - k), HeatColour(0.0f));
  }
  EXPECT_EQ(FieldPixel(d, g, 5.0, 5.0), HeatColour(0.0f));  // no marker there
  EXPECT_EQ(FieldPixel(d, g, 1.0, 2.0), kMarkerSelf);
  EXPECT_EQ(FieldPixel(d, g, 1.2, 2.0), kMarkerSelf);  // a disc of the robot's radius
  EXPECT_EQ(FieldPixel(d, g, 1.35, 2.0), HeatColour(0.0f));
  EXPECT_EQ(FieldPixel(d, g, -3.0, 0.0), HeatColour(0.0f));        // a teammate is a ring...
  EXPECT_EQ(FieldPixel(d, g, -3.0 + 0.21, 0.0), kMarkerTeammate);  // ...of the robot's radius
  EXPECT_EQ(FieldPixel(d, g, 4.0, -2.0), kMarkerOpponent);
  EXPECT_EQ(FieldPixel(d, g, -8.0, 5.0), kMarkerOpponent);
  EXPECT_EQ(FieldPixel(d, g, -8.0, 5.2), kMarkerOpponent);
  EXPECT_EQ(FieldPixel(d, g, 0.0, -4.0), kMarkerBall);
  EXPECT_EQ(FieldPixel(d, g, 0.0, -4.2), HeatColour(0.0f));  // the ball is smaller
  EXPECT_EQ(FieldPixel(d, g, -6.0, 3.0), kMarkerTarget);
  EXPECT_EQ(FieldPixel(d, g, -6.1, 3.1), kMarkerTarget);  // a cross
  EXPECT_EQ(FieldPixel(d, g, -6.1, 3.0), HeatColour(0.0f));
  // The legend under the field: a colour bar from -1 on the left to +1 on the right (its row
  // is found by its extremes), white value labels under it and the marker key with the same
  // colours as the field.
  int bar_y = -1, bar_x0 = -1, bar_x1 = -1;
  for (int y = 480; y < static_cast<int>(d.height) && bar_y < 0; ++y)
    for (int x = 0; x < 720; ++x)
      if (Pixel(d, x, y) == HeatColour(-1.0f)) {
        bar_y = y;
        bar_x0 = x;
        break;
      }
  ASSERT_GE(bar_y, 480);
  for (int x = 719; x > bar_x0; --x)
    if (Pixel(d, x, bar_y) == HeatColour(1.0f)) {
      bar_x1 = x;
      break;
    }
  ASSERT_GT(bar_x1, bar_x0 + 400);
  EXPECT_EQ(Pixel(d, (bar_x0 + bar_x1) / 2, bar_y), HeatColour(0.0f));
  int white_below_bar = 0, green = 0, orange = 0, black = 0;
  for (int y = bar_y + 1; y < static_cast<int>(d.height); ++y)
    for (int x = 0; x < 720; ++x) {
      const auto p = Pixel(d, x, y);
      white_below_bar += p == std::array<std::uint8_t, 3>{255, 255, 255};
      green += p == kMarkerTarget;
      orange += p == kMarkerBall;
      black += p == kMarkerOpponent;
    }
  EXPECT_GT(white_below_bar, 500);  // text of 5 values and 5 key labels
  EXPECT_GT(green, 10);
  EXPECT_GT(orange, 10);
  EXPECT_GT(black, 10);
  // Without markers the field is the map alone.
  const DecodedPng bare = Decode(MapToAnnotatedPng(g, v.data(), MapMarkers{}));
  EXPECT_EQ(FieldPixel(bare, g, 1.0, 2.0), HeatColour(0.0f));
  EXPECT_EQ(FieldPixel(bare, g, -6.0, 3.0), HeatColour(0.0f));
}

TEST(HeatMapExport, MarkersComeFromTheWorld) {
  sdk::World w;
  w.team.push_back({});
  w.team.back().id = 2;
  w.team.back().pose = {1, 2, 0};
  w.team.push_back({});
  w.team.back().id = 3;
  w.team.back().pose = {-1, -2, 0};
  w.opponents.push_back({});
  w.opponents.back().position = {4, 4};
  w.ball.position = {0.5, 0.5};
  MapMarkers m = MarkersFor(w, 3, true, {7, 1});
  EXPECT_TRUE(m.has_self);
  EXPECT_EQ(m.self.x, -1);
  ASSERT_EQ(m.teammates.size(), 1u);
  EXPECT_EQ(m.teammates[0].x, 1);
  ASSERT_EQ(m.opponents.size(), 1u);
  EXPECT_TRUE(m.has_ball);
  EXPECT_TRUE(m.has_target);
  EXPECT_EQ(m.target.x, 7);
  w.ball.known = false;
  m = MarkersFor(w, 9, false, {});
  EXPECT_FALSE(m.has_self);
  EXPECT_EQ(m.teammates.size(), 2u);
  EXPECT_FALSE(m.has_ball);
  EXPECT_FALSE(m.has_target);
}

TEST(HeatMapExport, PlateauShareAndItsWarning) {
  sdk::GridSpec g;
  g.cols = 20;
  g.rows = 10;
  std::vector<float> v(200);
  for (int i = 0; i < 200; ++i) v[static_cast<std::size_t>(i)] = -1.0f + 0.001f * i;
  EXPECT_DOUBLE_EQ(MaxPlateauShare(g, v.data(), 1e-4f), 1.0 / 200);  // a slope: one cell
  for (int i = 0; i < 20; ++i) v[static_cast<std::size_t>(i * 7)] = 1.0f;
  EXPECT_DOUBLE_EQ(MaxPlateauShare(g, v.data(), 1e-3f), 20.0 / 200);
  EXPECT_EQ(PlateauWarning(4, "!OurBall/NearBall", 0.05), "");
  EXPECT_EQ(PlateauWarning(4, "!OurBall/NearBall", 0.1),
            "robot 4 (!OurBall/NearBall): 10.0 % of the field is at its map's maximum (more than "
            "5 %): the target is the centre of a flat plateau; lower the weights of that state's "
            "leaf (docs/heat_maps.md, Looking at maps)");
}

// `pbs eval --maps` writes every field robot's map; a weights typo in a tree is one clear line.
std::string RunPbs(const std::string& args, int* status, bool with_stderr = true) {
  const std::string cmd =
      std::string(PBS_BUILD_BIN_DIR) + "/pbs eval " + args + (with_stderr ? " 2>&1" : "");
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
                 " --maps-detail 2>/dev/null",
             &status, false);  // stdout alone: a plateau warning goes to stderr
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
  // Each robot's own map has the situation drawn on it: robot 4's PNG has it as the white disc,
  // robot 2 (the holder) as a ring, the ball, an opponent, and its target's cross.
  const sdk::GridSpec g = sdk::GridSpec::ForField(sdk::Field{}, 0.1);
  const DecodedPng d = Decode(ReadTextFile((dir / "robot-4.png").string()));
  EXPECT_EQ(FieldPixel(d, g, 2.5, -3.0), kMarkerSelf);
  EXPECT_EQ(FieldPixel(d, g, -3.0 - 0.21, 1.0), kMarkerTeammate);
  EXPECT_EQ(FieldPixel(d, g, -2.7, 1.0), kMarkerBall);
  EXPECT_EQ(FieldPixel(d, g, 0.5, -1.0), kMarkerOpponent);
  const Json t4 = decision["robots"][3]["target"];
  ASSERT_EQ(decision["robots"][3]["id"], 4);
  EXPECT_EQ(FieldPixel(d, g, t4[0], t4[1]), kMarkerTarget);
  // A contribution's PNG is marked alike: where the dribble rule pulls the holder, and where
  // the holder and its target are.
  const DecodedPng part = Decode(ReadTextFile((dir / "robot-2-dribble_radius.png").string()));
  EXPECT_EQ(FieldPixel(part, g, -3.0, 1.0), kMarkerSelf);
  EXPECT_EQ(FieldPixel(part, g, 0.5, -1.0), kMarkerOpponent);
  const Json t2 = decision["robots"][1]["target"];
  ASSERT_EQ(decision["robots"][1]["id"], 2);
  EXPECT_EQ(FieldPixel(part, g, t2[0], t2[1]), kMarkerTarget);
  const Json side = LoadJsonFile((dir / "robot-4.json").string());
  EXPECT_EQ(side["png_cell_px"], 3);
  EXPECT_EQ(side["png_legend_px"], AnnotatedPngLegendPixels());
  EXPECT_TRUE(side["max_plateau_share"].is_number());
  fs::remove_all(dir);
}

// A leaf whose weights saturate a large area gets one warning line per robot on stderr (the
// decision on stdout unchanged); a map with a peak gets none.
TEST(HeatMapExport, PbsEvalWarnsOfAMapFlatAtItsMaximum) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbs_test_eval_plateau_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* tree : {"flat", "peaked"})
    std::ofstream(dir / (std::string(tree) + ".json"))
        << R"({"trees": {"player": ")"
        << test::DataPath(std::string("trees/") + tree + "_weights.json") << R"("}})";
  const std::string demo = std::string(PBS_SOURCE_DIR) + "/config/situations/demo.json";
  int status = 0;
  const std::string flat_out =
      RunPbs(demo + " --config " + (dir / "flat.json").string() + " --maps " +
                 (dir / "flat").string() + " 2>" + (dir / "flat.err").string(),
             &status, false);
  ASSERT_EQ(status, 0);
  EXPECT_NO_THROW(ParseJson(flat_out, "stdout"));
  const std::string flat_err = ReadTextFile((dir / "flat.err").string());
  for (int id = 2; id <= 5; ++id)
    EXPECT_THAT(flat_err,
                ::testing::ContainsRegex("pbs eval: warning: robot " + std::to_string(id) +
                                         " \\(OurBall\\): [0-9.]+ % of the field is at its map's "
                                         "maximum \\(more than 5 %\\)"));
  EXPECT_THAT(flat_err, ::testing::Not(::testing::HasSubstr("robot 1 ")));  // the goalkeeper
  EXPECT_GT(LoadJsonFile((dir / "flat/robot-3.json").string())["max_plateau_share"].get<double>(),
            kPlateauWarnShare);

  RunPbs(demo + " --config " + (dir / "peaked.json").string() + " --maps " +
             (dir / "peaked").string() + " 2>" + (dir / "peaked.err").string(),
         &status, false);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(ReadTextFile((dir / "peaked.err").string()), "");
  EXPECT_LT(LoadJsonFile((dir / "peaked/robot-3.json").string())["max_plateau_share"].get<double>(),
            kPlateauWarnShare);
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
