#include "pbs/core/map_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/png.h"

namespace fs = std::filesystem;

namespace pbs {
namespace {

void WriteFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(path.string() + ": cannot write");
}

}  // namespace

std::array<std::uint8_t, 3> HeatColour(float value) {
  const float v = std::clamp(std::isnan(value) ? 0.0f : value, -1.0f, 1.0f);
  return {static_cast<std::uint8_t>(std::lround(128.0f + 127.0f * v)), 0,
          static_cast<std::uint8_t>(std::lround(127.0f - 127.0f * v))};
}

std::string MapToCsv(const sdk::GridSpec& grid, const float* values) {
  std::string out;
  out.reserve(static_cast<std::size_t>(grid.size()) * 8);
  char buf[32];
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      if (c) out.push_back(',');
      const auto res = std::to_chars(buf, buf + sizeof buf, values[grid.Index(c, r)]);
      out.append(buf, res.ptr);
    }
    out.push_back('\n');
  }
  return out;
}

std::string MapToPng(const sdk::GridSpec& grid, const float* values) {
  std::vector<std::uint8_t> rgb;
  rgb.reserve(static_cast<std::size_t>(grid.size()) * 3);
  for (int r = grid.rows - 1; r >= 0; --r)
    for (int c = 0; c < grid.cols; ++c) {
      const auto px = HeatColour(values[grid.Index(c, r)]);
      rgb.insert(rgb.end(), px.begin(), px.end());
    }
  return EncodePngRgb(grid.cols, grid.rows, rgb);
}

void WriteMapFiles(const std::string& dir, const std::string& stem, const sdk::GridSpec& grid,
                   const float* values, const MapExportInfo& info) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create folder: " + ec.message());
  const fs::path base = fs::path(dir) / stem;
  WriteFile(base.string() + ".csv", MapToCsv(grid, values));
  WriteFile(base.string() + ".png", MapToPng(grid, values));
  Json side{{"robot", info.robot_id},
            {"player_state", info.player_state},
            {"map", info.map},
            {"weight", info.weight},
            {"origin_m", {grid.origin_x, grid.origin_y}},
            {"cell_m", grid.cell_m},
            {"rows", grid.rows},
            {"cols", grid.cols},
            {"row_order",
             "+y: CSV line 1 is row 0, the cells from y = origin_y to origin_y + "
             "cell_m; each next line is cell_m further towards +y"},
            {"column_order", "+x: value 1 of a line is column 0, from x = origin_x"},
            {"png_top", "+y: the PNG's top row is the CSV's last line (the field as drawn)"}};
  side["target"] = info.has_target ? Json{info.target.x, info.target.y} : Json(nullptr);
  WriteFile(base.string() + ".json", side.dump(2) + "\n");
}

}  // namespace pbs
