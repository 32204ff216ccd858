#include "pbs/core/map_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string_view>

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

using Rgb = std::array<std::uint8_t, 3>;

// An RGB image drawn into, clipped at its edges.
struct Canvas {
  int width, height;
  std::vector<std::uint8_t> rgb;
  Canvas(int w, int h, Rgb fill) : width(w), height(h) {
    rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), &rgb[i]);
  }
  void Set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)) *
                           3;
    std::copy(c.begin(), c.end(), &rgb[at]);
  }
  void Rect(int x0, int y0, int w, int h, Rgb c) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) Set(x, y, c);
  }
  // Pixels whose centres are within `r` of (cx, cy); with `inner` > 0 only those beyond it.
  void Disc(double cx, double cy, double r, Rgb c, double inner = 0) {
    for (int y = static_cast<int>(std::floor(cy - r)); y <= static_cast<int>(std::ceil(cy + r));
         ++y)
      for (int x = static_cast<int>(std::floor(cx - r)); x <= static_cast<int>(std::ceil(cx + r));
           ++x) {
        const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
        if (d <= r && d >= inner) Set(x, y, c);
      }
  }
  // A cross of two diagonals, `half` pixels each way, `thick` pixels wide.
  void Cross(double cx, double cy, double half, int thick, Rgb c) {
    const int px = static_cast<int>(std::floor(cx)), py = static_cast<int>(std::floor(cy));
    const int h = static_cast<int>(std::lround(half));
    for (int k = -h; k <= h; ++k)
      for (int t = 0; t < thick; ++t) {
        Set(px + k + t, py + k, c);
        Set(px + k + t, py - k, c);
      }
  }
};

// A 5 x 7 pixel font for the legend: the characters it writes. Each row is 5 bits, the most
// significant on the left.
struct Glyph {
  char c;
  std::uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x19, 0x15, 0x13, 0x11, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
};
constexpr int kGlyphScale = 2;                  // each font pixel is 2 x 2
constexpr int kGlyphAdvance = 6 * kGlyphScale;  // 5 columns and a gap
constexpr int kGlyphHeight = 7 * kGlyphScale;

// Writes `text` with its top-left at (x, y); returns the x after it. A character the font lacks
// is a programming error (the legend's texts are fixed).
int Text(Canvas& canvas, int x, int y, std::string_view text, Rgb colour) {
  for (const char ch : text) {
    if (ch != ' ') {
      const Glyph* g = std::find_if(std::begin(kFont), std::end(kFont),
                                    [ch](const Glyph& f) { return f.c == ch; });
      if (g == std::end(kFont)) throw Error(std::string("map legend: no glyph for '") + ch + "'");
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 5; ++c)
          if (g->rows[r] & (0x10 >> c))
            canvas.Rect(x + c * kGlyphScale, y + r * kGlyphScale, kGlyphScale, kGlyphScale, colour);
    }
    x += kGlyphAdvance;
  }
  return x;
}

int TextWidth(std::string_view text) {
  return static_cast<int>(text.size()) * kGlyphAdvance;
}

constexpr int kLegendPad = 6;
constexpr int kLegendBarHeight = 12;
constexpr int kLegendSwatch = 14;  // the key's marker samples are this many pixels wide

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

int AnnotatedPngCellPixels(const sdk::GridSpec& grid) {
  return static_cast<int>(std::clamp<long>(std::lround(grid.cell_m / 0.033), 1, 8));
}

int AnnotatedPngLegendPixels() {
  // The bar, its values, then the marker key.
  return kLegendPad + kLegendBarHeight + 3 + kGlyphHeight + kLegendPad + kLegendSwatch + kLegendPad;
}

std::string MapToAnnotatedPng(const sdk::GridSpec& grid, const float* values,
                              const MapMarkers& markers) {
  const int s = AnnotatedPngCellPixels(grid);
  const int field_w = grid.cols * s, field_h = grid.rows * s;
  // Wide enough for the key even on a small grid.
  const int key_w = 2 * kLegendPad + 5 * (kLegendSwatch + 4) +
                    TextWidth("THIS ROBOT  OURS  OPPONENTS  BALL  TARGET") + 4 * kGlyphAdvance;
  const int width = std::max(field_w, key_w);
  Canvas img(width, field_h + AnnotatedPngLegendPixels(), kLegendBackground);
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
      img.Rect(c * s, (grid.rows - 1 - r) * s, s, s, HeatColour(values[grid.Index(c, r)]));

  // Field metres to image pixels (+y up).
  const double px_per_m = s / grid.cell_m;
  auto px = [&](sdk::Vec2 p) {
    return std::pair<double, double>{(p.x - grid.origin_x) * px_per_m,
                                     field_h - (p.y - grid.origin_y) * px_per_m};
  };
  const double robot_r = std::max(3.0, kMarkerRobotRadiusM * px_per_m);
  const double ball_r = std::max(2.0, kMarkerBallRadiusM * px_per_m);
  for (const sdk::Vec2& t : markers.teammates) {
    const auto [x, y] = px(t);
    img.Disc(x, y, robot_r, kMarkerTeammate, robot_r - std::max(1.0, robot_r / 4));
  }
  for (const sdk::Vec2& o : markers.opponents) {
    const auto [x, y] = px(o);
    img.Disc(x, y, robot_r, kMarkerOpponent);
  }
  if (markers.has_self) {
    const auto [x, y] = px(markers.self);
    img.Disc(x, y, robot_r, kMarkerSelf);
  }
  if (markers.has_ball) {
    const auto [x, y] = px(markers.ball);
    img.Disc(x, y, ball_r, kMarkerBall);
  }
  if (markers.has_target) {
    const auto [x, y] = px(markers.target);
    img.Cross(x, y, robot_r, std::max(1, s / 2 + 1), kMarkerTarget);
  }

  // The legend: the colour scale with its values...
  const Rgb ink{255, 255, 255};
  int y = field_h + kLegendPad;
  const int bar_x = kLegendPad + TextWidth("MAP VALUE "), bar_w = width - bar_x - 2 * kLegendPad;
  Text(img, kLegendPad, y, "MAP VALUE", ink);
  for (int x = 0; x < bar_w; ++x) {
    const float v = -1.0f + 2.0f * static_cast<float>(x) / static_cast<float>(bar_w - 1);
    img.Rect(bar_x + x, y, 1, kLegendBarHeight, HeatColour(v));
  }
  y += kLegendBarHeight + 3;
  const std::pair<float, const char*> ticks[] = {
      {-1.0f, "-1"}, {-0.5f, "-0.5"}, {0.0f, "0"}, {0.5f, "+0.5"}, {1.0f, "+1"}};
  for (const auto& [v, label] : ticks) {
    const int at = bar_x + static_cast<int>(std::lround((v + 1) / 2 * (bar_w - 1)));
    img.Rect(at, y - 3 - 4, 1, 4, ink);  // a tick over the bar's lower edge
    const int w = TextWidth(label) - kGlyphScale;
    Text(img, std::clamp(at - w / 2, bar_x, bar_x + bar_w - w), y, label, ink);
  }
  // ...and the marker key.
  y += kGlyphHeight + kLegendPad;
  int x = kLegendPad;
  const double r = kLegendSwatch / 2.0;
  auto key = [&](const char* label, auto draw) {
    draw(x + r, y + r);
    x = Text(img, x + kLegendSwatch + 4, y, label, ink) + 2 * kGlyphAdvance;
  };
  key("THIS ROBOT", [&](double cx, double cy) { img.Disc(cx, cy, r, kMarkerSelf); });
  key("OURS", [&](double cx, double cy) {
    img.Disc(cx, cy, r, kMarkerTeammate, r - std::max(1.0, r / 4));
  });
  key("OPPONENTS", [&](double cx, double cy) {
    img.Disc(cx, cy, r, {90, 90, 90});  // a grey rim: black on the dark strip
    img.Disc(cx, cy, r - 1, kMarkerOpponent);
  });
  key("BALL", [&](double cx, double cy) { img.Disc(cx, cy, r * 0.6, kMarkerBall); });
  key("TARGET", [&](double cx, double cy) { img.Cross(cx, cy, r, 2, kMarkerTarget); });
  return EncodePngRgb(img.width, img.height, img.rgb);
}

MapMarkers MarkersFor(const sdk::World& world, int robot_id, bool has_target, sdk::Vec2 target) {
  MapMarkers m;
  for (const sdk::TeamRobot& t : world.team) {
    if (t.id == robot_id) {
      m.has_self = true;
      m.self = t.pose.position();
    } else {
      m.teammates.push_back(t.pose.position());
    }
  }
  for (const sdk::Opponent& o : world.opponents) m.opponents.push_back(o.position);
  m.has_ball = world.ball.known;
  m.ball = world.ball.position;
  m.has_target = has_target;
  m.target = target;
  return m;
}

double MaxPlateauShare(const sdk::GridSpec& grid, const float* values, float tolerance) {
  const int n = grid.size();
  if (n <= 0) return 0;
  const float max = *std::max_element(values, values + n);
  const long at = std::count_if(values, values + n, [&](float v) { return v >= max - tolerance; });
  return static_cast<double>(at) / n;
}

std::string PlateauWarning(int robot_id, const std::string& player_state, double share) {
  if (share <= kPlateauWarnShare) return "";
  char pct[32];
  std::snprintf(pct, sizeof pct, "%.1f %%", 100 * share);
  return "robot " + std::to_string(robot_id) + " (" + player_state + "): " + pct +
         " of the field is at its map's maximum (more than " +
         std::to_string(static_cast<int>(std::lround(100 * kPlateauWarnShare))) +
         " %): the target is the centre of a flat plateau; lower the weights of that state's "
         "leaf (docs/heat_maps.md, Looking at maps)";
}

void WriteMapFiles(const std::string& dir, const std::string& stem, const sdk::GridSpec& grid,
                   const float* values, const MapExportInfo& info) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create folder: " + ec.message());
  const fs::path base = fs::path(dir) / stem;
  WriteFile(base.string() + ".csv", MapToCsv(grid, values));
  WriteFile(base.string() + ".png",
            MapToAnnotatedPng(grid, values, info.markers ? *info.markers : MapMarkers{}));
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
            {"png_top", "+y: the PNG's top row is the CSV's last line (the field as drawn)"},
            {"png_cell_px", AnnotatedPngCellPixels(grid)},
            {"png_legend_px", AnnotatedPngLegendPixels()},
            {"max_plateau_share", MaxPlateauShare(grid, values, info.target_tolerance)}};
  side["target"] = info.has_target ? Json{info.target.x, info.target.y} : Json(nullptr);
  WriteFile(base.string() + ".json", side.dump(2) + "\n");
}

}  // namespace pbs
