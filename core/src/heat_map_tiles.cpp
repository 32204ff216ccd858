// The heat maps' arithmetic: composing a robot's map over a rectangle of cells (the whole grid,
// or one tile), bounds of each term per tile, and the tick's target search over tiles
// (heat_map_internal.h explains it). Built with the same finite-math options as heat_map.cpp
// (core/CMakeLists.txt), so a cell composed here and there is the same float.
#include <bit>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "heat_map_internal.h"

namespace pbs::heat {
namespace {

constexpr float kNone = std::numeric_limits<float>::lowest();
// The tile search gives way to the whole map when more than this percentage of tiles are in doubt.
constexpr std::size_t kWholeMapShare = 60;

// Windows down the columns of a rows x cols array: lo_out[y][x] is the min of
// lo_in[y .. min(y + w - 1, rows - 1)][x], hi_out the max of hi_in (van Herk / Gil-Werman: per
// block of w rows, running extremes from the block's start and from its end; a window is the
// tail of one block and the head of the next). Whole rows at a time, so it vectorises.
void WindowDownColumns(const float* lo_in, const float* hi_in, int rows, int cols, int w,
                       float* lo_out, float* hi_out, std::vector<float>& scratch) {
  const std::size_t row = static_cast<std::size_t>(cols);
  const std::size_t all = static_cast<std::size_t>(rows) * row;
  scratch.resize(4 * all);
  float* glo = scratch.data();
  float* ghi = glo + all;
  float* hlo = ghi + all;
  float* hhi = hlo + all;
  auto min_rows = [cols](const float* a, const float* b, float* out) {
    for (int x = 0; x < cols; ++x) out[x] = std::min(a[x], b[x]);
  };
  auto max_rows = [cols](const float* a, const float* b, float* out) {
    for (int x = 0; x < cols; ++x) out[x] = std::max(a[x], b[x]);
  };
  for (int y = 0; y < rows; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * row;
    if (y % w == 0) {
      std::memcpy(glo + at, lo_in + at, sizeof(float) * row);
      std::memcpy(ghi + at, hi_in + at, sizeof(float) * row);
    } else {
      min_rows(glo + at - row, lo_in + at, glo + at);
      max_rows(ghi + at - row, hi_in + at, ghi + at);
    }
  }
  for (int y = rows - 1; y >= 0; --y) {
    const std::size_t at = static_cast<std::size_t>(y) * row;
    if (y == rows - 1 || (y + 1) % w == 0) {
      std::memcpy(hlo + at, lo_in + at, sizeof(float) * row);
      std::memcpy(hhi + at, hi_in + at, sizeof(float) * row);
    } else {
      min_rows(hlo + at + row, lo_in + at, hlo + at);
      max_rows(hhi + at + row, hi_in + at, hhi + at);
    }
  }
  for (int y = 0; y < rows; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * row;
    const int j = std::min(y + w - 1, rows - 1);
    if (y % w != 0 && j / w != y / w) {  // the window reaches into the next block
      const std::size_t end = static_cast<std::size_t>(j) * row;
      min_rows(hlo + at, glo + end, lo_out + at);
      max_rows(hhi + at, ghi + end, hi_out + at);
    } else {
      std::memcpy(lo_out + at, hlo + at, sizeof(float) * row);
      std::memcpy(hi_out + at, hhi + at, sizeof(float) * row);
    }
  }
}

void Transpose(const float* in, int rows, int cols, float* out) {
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) out[x * rows + y] = in[y * cols + x];
}

}  // namespace

Tiling Tiling::For(const sdk::GridSpec& grid, const sdk::Field& field) {
  Tiling t;
  t.cols = grid.cols;
  t.rows = grid.rows;
  // The first column and row inside the field's lines; tiles start there.
  const long bx = std::lround((-field.half_length() - grid.origin_x) / grid.cell_m);
  const long by = std::lround((-field.half_width() - grid.origin_y) / grid.cell_m);
  const int ox = bx > 0 && bx < grid.cols ? static_cast<int>(bx % kTile) : 0;
  const int oy = by > 0 && by < grid.rows ? static_cast<int>(by % kTile) : 0;
  t.shift_x = (kTile - ox) % kTile;
  t.shift_y = (kTile - oy) % kTile;
  t.nx = grid.cols > 0 ? t.TileCol(grid.cols - 1) + 1 : 0;
  t.ny = grid.rows > 0 ? t.TileRow(grid.rows - 1) + 1 : 0;
  return t;
}

void BuildWindowBounds(Prepared& p) {
  if (!p.is_stamp) return;
  const int side = p.side;
  p.anchor_step = std::max(1, (side + 63) / 64);
  p.window = kTile + p.anchor_step - 1;
  p.anchors = (side + p.anchor_step - 1) / p.anchor_step;
  const std::size_t per_variant =
      static_cast<std::size_t>(p.anchors) * static_cast<std::size_t>(p.anchors);
  p.window_lo.assign(per_variant * static_cast<std::size_t>(p.variants), 0.0f);
  p.window_hi.assign(per_variant * static_cast<std::size_t>(p.variants), 0.0f);
  const std::size_t area = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  // Windows down the columns, then (transposed) down the columns of those: rows then columns.
  std::vector<float> down_lo(area), down_hi(area), t_lo(area), t_hi(area), w_lo(area), w_hi(area),
      scratch;
  for (int v = 0; v < p.variants; ++v) {
    const float* s = p.Stamp(v);
    WindowDownColumns(s, s, side, side, p.window, down_lo.data(), down_hi.data(), scratch);
    Transpose(down_lo.data(), side, side, t_lo.data());
    Transpose(down_hi.data(), side, side, t_hi.data());
    WindowDownColumns(t_lo.data(), t_hi.data(), side, side, p.window, w_lo.data(), w_hi.data(),
                      scratch);
    // w_lo[x][y]: the window whose first cell is (x, y).
    float* lo = p.window_lo.data() + p.WindowIndex(v, 0, 0);
    float* hi = p.window_hi.data() + p.WindowIndex(v, 0, 0);
    if (p.anchor_step == 1) {
      Transpose(w_lo.data(), side, side, lo);
      Transpose(w_hi.data(), side, side, hi);
      continue;
    }
    for (int ay = 0; ay < p.anchors; ++ay)
      for (int ax = 0; ax < p.anchors; ++ax) {
        const std::size_t from =
            static_cast<std::size_t>(ax * p.anchor_step * side + ay * p.anchor_step);
        lo[ay * p.anchors + ax] = w_lo[from];
        hi[ay * p.anchors + ax] = w_hi[from];
      }
  }
  p.stamp_abs_max = 0;
  for (const float v : p.stamps) p.stamp_abs_max = std::max(p.stamp_abs_max, std::abs(v));
}

PBS_HEAT_KERNEL void FieldTileBounds(const float* values, const Tiling& tiling, TileBounds& out) {
  const std::size_t n = static_cast<std::size_t>(tiling.count());
  out.lo.assign(n, std::numeric_limits<float>::max());
  out.hi.assign(n, kNone);
  for (int r = 0; r < tiling.rows; ++r) {
    const float* row = values + static_cast<std::size_t>(r) * static_cast<std::size_t>(tiling.cols);
    const std::size_t base = static_cast<std::size_t>(tiling.TileRow(r) * tiling.nx);
    for (int tx = 0; tx < tiling.nx; ++tx) {
      float lo = out.lo[base + static_cast<std::size_t>(tx)];
      float hi = out.hi[base + static_cast<std::size_t>(tx)];
      for (int c = tiling.X0(tx), c1 = tiling.X1(tx); c <= c1; ++c) {
        lo = std::min(lo, row[c]);
        hi = std::max(hi, row[c]);
      }
      out.lo[base + static_cast<std::size_t>(tx)] = lo;
      out.hi[base + static_cast<std::size_t>(tx)] = hi;
    }
  }
  out.varies.resize(n);
  out.abs_max = 0;
  for (std::size_t t = 0; t < n; ++t) {
    out.varies[t] = out.lo[t] != out.hi[t];
    out.abs_max = std::max({out.abs_max, std::abs(out.lo[t]), std::abs(out.hi[t])});
  }
}

PBS_HEAT_KERNEL void Resolve(const Prepared& p, const std::vector<sdk::Placement>& placements,
                             const sdk::GridSpec& grid, std::vector<Placed>& out) {
  out.clear();
  for (const sdk::Placement& pl : placements)
    out.push_back(
        {grid.Col(pl.centre.x), grid.Row(pl.centre.y), p.Stamp(p.Variant(pl.variant)), pl.scale});
}

namespace {

// Calls f(tile, window_lo, window_hi, full) for every tile the stamp of `pl` touches: the bounds
// of the stamp over the part of the tile it covers, and whether it covers all of the tile.
template <class F>
void ForEachTileOfStamp(const Prepared& p, const Placed& pl, const Tiling& tiling, F&& f) {
  const int h = p.half;
  const int gx0 = std::max(0, pl.col - h), gx1 = std::min(tiling.cols - 1, pl.col + h);
  const int gy0 = std::max(0, pl.row - h), gy1 = std::min(tiling.rows - 1, pl.row + h);
  if (gx0 > gx1 || gy0 > gy1) return;
  const int variant = static_cast<int>((pl.stamp - p.stamps.data()) /
                                       (static_cast<std::ptrdiff_t>(p.side) * p.side));
  const float* wlo = p.window_lo.data() + p.WindowIndex(variant, 0, 0);
  const float* whi = p.window_hi.data() + p.WindowIndex(variant, 0, 0);
  const int step = p.anchor_step;
  for (int ty = tiling.TileRow(gy0), ty1 = tiling.TileRow(gy1); ty <= ty1; ++ty) {
    const int y0 = std::max(gy0, tiling.Y0(ty)), y1 = std::min(gy1, tiling.Y1(ty));
    const int sy = step == 1 ? y0 - (pl.row - h) : (y0 - (pl.row - h)) / step;
    const bool rows_full = y0 == tiling.Y0(ty) && y1 == tiling.Y1(ty);
    for (int tx = tiling.TileCol(gx0), tx1 = tiling.TileCol(gx1); tx <= tx1; ++tx) {
      const int x0 = std::max(gx0, tiling.X0(tx)), x1 = std::min(gx1, tiling.X1(tx));
      const int sx = step == 1 ? x0 - (pl.col - h) : (x0 - (pl.col - h)) / step;
      const std::size_t at = static_cast<std::size_t>(sy * p.anchors + sx);
      const bool full = rows_full && x0 == tiling.X0(tx) && x1 == tiling.X1(tx);
      f(static_cast<std::size_t>(ty * tiling.nx + tx), wlo[at], whi[at], full);
    }
  }
}

}  // namespace

PBS_HEAT_KERNEL void StampTileBounds(const Prepared& p, bool rule,
                                     const std::vector<Placed>& placed, const Tiling& tiling,
                                     TileBounds& out) {
  const std::size_t n = static_cast<std::size_t>(tiling.count());
  const float bg = p.background, neutral = rule ? bg : 0.0f;
  // A rule's layer is its background, or one of the stamp values over the cell: `lo`/`hi` hold
  // the hull of the stamps seen, `maybe_bg` whether a cell may be left at the background.
  out.lo.assign(n, rule ? std::numeric_limits<float>::max() : 0.0f);
  out.hi.assign(n, rule ? kNone : 0.0f);
  // A stamp leaves a tile uniform when it covers all of it with one value, or when what it adds
  // (an influence's 0, a rule's background) changes no cell.
  out.varies.assign(n, 0);
  std::vector<std::uint8_t>& maybe_bg = out.maybe_background;
  if (rule) maybe_bg.assign(n, 1);
  for (const Placed& pl : placed)
    ForEachTileOfStamp(p, pl, tiling, [&](std::size_t t, float lo, float hi, bool full) {
      if (lo != hi || (!full && lo != neutral)) out.varies[t] = 1;
      if (rule) {
        out.lo[t] = std::min(out.lo[t], lo);
        out.hi[t] = std::max(out.hi[t], hi);
        if (full && (lo > bg || hi < bg)) maybe_bg[t] = 0;
        return;
      }
      const float a = pl.scale * lo, b = pl.scale * hi;
      out.lo[t] += full ? std::min(a, b) : std::min({a, b, 0.0f});
      out.hi[t] += full ? std::max(a, b) : std::max({a, b, 0.0f});
    });
  out.abs_max = 0;
  for (std::size_t t = 0; t < n; ++t) {
    if (rule && maybe_bg[t]) {
      out.lo[t] = std::min(out.lo[t], bg);
      out.hi[t] = std::max(out.hi[t], bg);
    }
    out.abs_max = std::max({out.abs_max, std::abs(out.lo[t]), std::abs(out.hi[t])});
  }
}

PBS_HEAT_KERNEL void AddStampsRect(const Prepared& p, const std::vector<Placed>& placed,
                                   float weight, const Rect& rect, float* dst, int stride) {
  const int h = p.half, side = p.side;
  for (const Placed& pl : placed) {
    const int r0 = std::max(rect.y0, pl.row - h), r1 = std::min(rect.y1, pl.row + h);
    const int c0 = std::max(rect.x0, pl.col - h), c1 = std::min(rect.x1, pl.col + h);
    if (r0 > r1 || c0 > c1) continue;
    const float ws = weight * pl.scale;
    const int width = c1 - c0 + 1;
    for (int r = r0; r <= r1; ++r) {
      const float* __restrict src = pl.stamp + (r - pl.row + h) * side + (c0 - pl.col + h);
      float* __restrict out = dst + (r - rect.y0) * stride + (c0 - rect.x0);
      for (int k = 0; k < width; ++k) out[k] += ws * src[k];
    }
  }
}

PBS_HEAT_KERNEL void StampLayerRect(const Prepared& p, const std::vector<Placed>& placed,
                                    const Rect& rect, float* dst, int stride) {
  const float bg = p.background;
  for (int r = 0; r < rect.height(); ++r)
    std::fill(dst + r * stride, dst + r * stride + rect.width(), bg);
  const int h = p.half, side = p.side;
  for (const Placed& pl : placed) {
    const int r0 = std::max(rect.y0, pl.row - h), r1 = std::min(rect.y1, pl.row + h);
    const int c0 = std::max(rect.x0, pl.col - h), c1 = std::min(rect.x1, pl.col + h);
    for (int r = r0; r <= r1; ++r) {
      const float* src = pl.stamp + (r - pl.row + h) * side + (c0 - pl.col + h);
      float* out = dst + (r - rect.y0) * stride + (c0 - rect.x0);
      for (int k = 0; k <= c1 - c0; ++k)
        if (std::abs(src[k] - bg) > std::abs(out[k] - bg)) out[k] = src[k];
    }
  }
}

namespace {

// Multiplies the rule product `q` over `rect` by a stamp rule: the cells outside its stamps'
// bounding box all take the background (one factor), only the box is built cell by cell.
void ApplyStampRule(const Term& t, const Rect& rect, float* q, int stride,
                    std::vector<float>& layer) {
  const Prepared& p = *t.prep;
  const int h = p.half;
  Rect box{rect.x1 + 1, rect.y1 + 1, rect.x0 - 1, rect.y0 - 1};
  for (const Placed& pl : *t.placed) {
    box.x0 = std::min(box.x0, std::max(rect.x0, pl.col - h));
    box.x1 = std::max(box.x1, std::min(rect.x1, pl.col + h));
    box.y0 = std::min(box.y0, std::max(rect.y0, pl.row - h));
    box.y1 = std::max(box.y1, std::min(rect.y1, pl.row + h));
  }
  const bool any = box.x0 <= box.x1 && box.y0 <= box.y1;
  const float outside = EffectiveRule(t.weight, p.background);
  if (outside != 1.0f) {
    for (int r = rect.y0; r <= rect.y1; ++r) {
      float* row = q + (r - rect.y0) * stride - rect.x0;
      if (!any || r < box.y0 || r > box.y1) {
        for (int c = rect.x0; c <= rect.x1; ++c) row[c] *= outside;
      } else {
        for (int c = rect.x0; c < box.x0; ++c) row[c] *= outside;
        for (int c = box.x1 + 1; c <= rect.x1; ++c) row[c] *= outside;
      }
    }
  }
  if (!any) return;
  const int bw = box.width();
  layer.resize(static_cast<std::size_t>(bw) * static_cast<std::size_t>(box.height()));
  StampLayerRect(p, *t.placed, box, layer.data(), bw);
  for (int r = box.y0; r <= box.y1; ++r) {
    float* row = q + (r - rect.y0) * stride + (box.x0 - rect.x0);
    const float* b = layer.data() + (r - box.y0) * bw;
    for (int k = 0; k < bw; ++k) row[k] *= EffectiveRule(t.weight, b[k]);
  }
}

// The rule product of a plan over `rect` into `q`.
void ComposeRules(const RobotPlan& plan, const sdk::GridSpec& grid, const Rect& rect, float* q,
                  int stride, std::vector<float>& layer) {
  const int w = rect.width();
  for (int r = rect.y0; r <= rect.y1; ++r) {
    float* row = q + (r - rect.y0) * stride;
    if (plan.static_rules)
      std::memcpy(row, plan.static_rules + r * grid.cols + rect.x0,
                  sizeof(float) * static_cast<std::size_t>(w));
    else
      std::fill(row, row + w, 1.0f);
  }
  for (const Term& t : plan.rules) {
    if (t.placed) {
      ApplyStampRule(t, rect, q, stride, layer);
      continue;
    }
    for (int r = rect.y0; r <= rect.y1; ++r) {
      float* __restrict row = q + (r - rect.y0) * stride;
      const float* __restrict f = t.field + r * grid.cols + rect.x0;
      for (int k = 0; k < w; ++k) row[k] *= EffectiveRule(t.weight, f[k]);
    }
  }
}

}  // namespace

PBS_HEAT_KERNEL float ComposeRect(const RobotPlan& plan, const sdk::GridSpec& grid,
                                  const Rect& rect, float* values, float* q, int stride,
                                  std::vector<float>& layer, float* row_max) {
  const int w = rect.width();
  for (int r = rect.y0; r <= rect.y1; ++r)
    std::memcpy(values + (r - rect.y0) * stride, plan.static_sum + r * grid.cols + rect.x0,
                sizeof(float) * static_cast<std::size_t>(w));
  for (const Term& t : plan.influences) {
    if (t.placed) {
      AddStampsRect(*t.prep, *t.placed, t.weight, rect, values, stride);
      continue;
    }
    for (int r = rect.y0; r <= rect.y1; ++r) {
      float* __restrict v = values + (r - rect.y0) * stride;
      const float* __restrict f = t.field + r * grid.cols + rect.x0;
      for (int k = 0; k < w; ++k) v[k] += t.weight * f[k];
    }
  }
  const bool rules = plan.has_rules();
  if (rules) ComposeRules(plan, grid, rect, q, stride, layer);

  // One pass: clip, rules, exclusion and each row's maximum, branch-free so that it vectorises.
  const float offset = plan.offset;
  float best_all = kNone;
  for (int r = 0; r < rect.height(); ++r) {
    float best = kNone;
    float* __restrict v = values + r * stride;
    if (rules) {
      const float* __restrict qr = q + r * stride;
      for (int c = 0; c < w; ++c) {
        const float x = std::min(1.0f, std::max(-1.0f, v[c] + offset)) * qr[c];
        const bool allowed = qr[c] > 0.0f;
        v[c] = allowed ? x : -1.0f;
        best = std::max(best, allowed ? x : kNone);
      }
    } else {
      for (int c = 0; c < w; ++c) {
        const float x = std::min(1.0f, std::max(-1.0f, v[c] + offset));
        v[c] = x;
        best = std::max(best, x);
      }
    }
    if (row_max) row_max[r] = best;
    best_all = std::max(best_all, best);
  }
  return best_all;
}

PBS_HEAT_KERNEL float ComposeCell(const RobotPlan& plan, const sdk::GridSpec& grid, int c, int r,
                                  bool& allowed) {
  const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.cols) +
                        static_cast<std::size_t>(c);
  auto stamp_at = [c, r](const Prepared& p, const Placed& pl, float& out) {
    const int dc = c - pl.col, dr = r - pl.row;
    if (std::abs(dc) > p.half || std::abs(dr) > p.half) return false;
    out = pl.stamp[(dr + p.half) * p.side + (dc + p.half)];
    return true;
  };
  float v = plan.static_sum[i];
  for (const Term& t : plan.influences) {
    if (!t.placed) {
      v += t.weight * t.field[i];
      continue;
    }
    float src;
    for (const Placed& pl : *t.placed)
      if (stamp_at(*t.prep, pl, src)) v += t.weight * pl.scale * src;
  }
  const float x = std::min(1.0f, std::max(-1.0f, v + plan.offset));
  allowed = true;
  if (!plan.has_rules()) return x;
  float q = plan.static_rules ? plan.static_rules[i] : 1.0f;
  for (const Term& t : plan.rules) {
    if (!t.placed) {
      q *= EffectiveRule(t.weight, t.field[i]);
      continue;
    }
    const float bg = t.prep->background;
    float layer = bg, src;
    for (const Placed& pl : *t.placed)
      if (stamp_at(*t.prep, pl, src) && std::abs(src - bg) > std::abs(layer - bg)) layer = src;
    q *= EffectiveRule(t.weight, layer);
  }
  allowed = q > 0.0f;
  return allowed ? x * q : -1.0f;
}

namespace {

// kUniform: every cell of the tile has one value (f_lo = f_hi = it), known exactly.
enum TileState : std::uint8_t { kUnknown, kExcluded, kUniform, kComposed, kEmpty, kFull };

// The rule product's bounds per tile (q_lo, q_hi), and with them the final value's (the clipped
// sum in f_lo, f_hi times the product), the excluded tiles, those whose cells all may be chosen,
// and those where the product is exactly 1. Rule values and weights are in [0, 1] (the caller
// checks), so every factor is.
void RuleBounds(const RobotPlan& plan, std::size_t n, TileScratch& ts) {
  float* __restrict ql = ts.q_lo.data();
  float* __restrict qu = ts.q_hi.data();
  std::uint8_t* __restrict varies = ts.uniform.data();
  std::uint8_t* __restrict one = ts.q_one.data();
  if (plan.static_rules) {
    const TileBounds& rb = *plan.static_rule_bounds;
    for (std::size_t t = 0; t < n; ++t) {
      ql[t] = rb.lo[t];
      qu[t] = rb.hi[t];
      varies[t] |= rb.varies[t];
      one[t] = rb.lo[t] == 1.0f && rb.hi[t] == 1.0f;
    }
  } else {
    std::fill(ql, ql + n, 1.0f);
    std::fill(qu, qu + n, 1.0f);
    std::fill(one, one + n, 1);
  }
  for (const Term& term : plan.rules) {
    const float w = term.weight;
    const float* __restrict a = term.bounds->lo.data();
    const float* __restrict b = term.bounds->hi.data();
    const std::uint8_t* __restrict v = term.bounds->varies.data();
    for (std::size_t t = 0; t < n; ++t) {
      const float fl = EffectiveRule(w, a[t]), fu = EffectiveRule(w, b[t]);
      ql[t] *= fl;
      qu[t] *= fu;  // exactly 0 when every cell's factor is
      varies[t] |= v[t];
      one[t] &= fl == 1.0f && fu == 1.0f;
    }
  }
  const float margin_q =
      static_cast<float>(8.0 * static_cast<double>(plan.rules.size() + 2) * 0x1p-24);
  for (std::size_t t = 0; t < n; ++t) {
    if (qu[t] <= 0.0f) {
      ts.state[t] = kExcluded;
      continue;
    }
    ts.all_allowed[t] = ql[t] - margin_q > 0.0f;
    const float l = std::max(0.0f, ql[t] - margin_q), u = std::min(1.0f, qu[t] + margin_q);
    const float cl = ts.f_lo[t], cu = ts.f_hi[t];
    ts.f_hi[t] = std::min(1.0f, (cu >= 0 ? cu * u : cu * l) + 0x1p-22f);
    ts.f_lo[t] = (cl >= 0 ? cl * l : cl * u) - 0x1p-22f;
  }
}

// Adds the bounds of a robot's own stamp influence, placement by placement, to the sums.
void AddStampBounds(const Term& term, const Tiling& tiling, float* lo, float* hi,
                    std::uint8_t* varies, double& magnitude) {
  const Prepared& p = *term.prep;
  for (const Placed& pl : *term.placed) {
    const float ws = term.weight * pl.scale;
    magnitude += std::abs(static_cast<double>(ws)) * p.stamp_abs_max;
    ForEachTileOfStamp(p, pl, tiling, [&](std::size_t t, float wl, float wh, bool full) {
      const float a = ws * wl, b = ws * wh;
      lo[t] += full ? std::min(a, b) : std::min({a, b, 0.0f});
      hi[t] += full ? std::max(a, b) : std::max({a, b, 0.0f});
      varies[t] |= wl != wh || (!full && wl != 0.0f);
    });
  }
}

// Per tile, bounds of the final value over the cells that may be chosen (f_lo, f_hi), which
// tiles have no such cell (kExcluded) or only such cells (`all_allowed`), over which nothing
// varies (`uniform`), and which are saturated (every cell exactly 1, the highest value there is).
// The bounds widen the sums by a margin that covers float rounding (of the composition and of
// the bounds themselves), so they hold for the composed floats. Term by term over all tiles, so
// the loops vectorise.
void FinalBounds(const RobotPlan& plan, const Tiling& tiling, TileScratch& ts) {
  const std::size_t n = static_cast<std::size_t>(tiling.count());
  for (auto* v : {&ts.f_lo, &ts.f_hi, &ts.q_lo, &ts.q_hi}) v->resize(n);
  for (auto* v : {&ts.uniform, &ts.q_one, &ts.saturated}) v->resize(n);
  ts.state.assign(n, kUnknown);
  ts.all_allowed.assign(n, 1);
  float* __restrict lo = ts.f_lo.data();
  float* __restrict hi = ts.f_hi.data();
  std::uint8_t* __restrict varies = ts.uniform.data();  // its opposite until the end
  const TileBounds& sb = *plan.static_sum_bounds;
  for (std::size_t t = 0; t < n; ++t) {
    lo[t] = sb.lo[t] + plan.offset;
    hi[t] = sb.hi[t] + plan.offset;
    varies[t] = sb.varies[t];
  }
  double magnitude = 1.0 + std::abs(plan.offset) + sb.abs_max;
  std::size_t ops = 2;
  for (const Term& term : plan.influences) {
    ops += term.placed ? term.placed->size() : 1;
    if (!term.bounds) {
      AddStampBounds(term, tiling, lo, hi, varies, magnitude);
      continue;
    }
    magnitude += std::abs(static_cast<double>(term.weight)) * term.bounds->abs_max;
    const float w = term.weight;
    const float* __restrict a = (w >= 0 ? term.bounds->lo : term.bounds->hi).data();
    const float* __restrict b = (w >= 0 ? term.bounds->hi : term.bounds->lo).data();
    const std::uint8_t* __restrict v = term.bounds->varies.data();
    for (std::size_t t = 0; t < n; ++t) {
      lo[t] += w * a[t];
      hi[t] += w * b[t];
      varies[t] |= v[t];
    }
  }
  const float margin_s = static_cast<float>(8.0 * static_cast<double>(ops) * magnitude * 0x1p-24);
  std::uint8_t* __restrict saturated = ts.saturated.data();
  ts.priority.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    ts.priority[t] = lo[t] + hi[t];           // where the search for the maximum looks first
    saturated[t] = lo[t] - margin_s >= 1.0f;  // the clip makes every cell exactly 1
    lo[t] = std::clamp(lo[t] - margin_s, -1.0f, 1.0f);
    hi[t] = std::clamp(hi[t] + margin_s, -1.0f, 1.0f);
  }
  if (plan.has_rules()) {
    RuleBounds(plan, n, ts);
    for (std::size_t t = 0; t < n; ++t) saturated[t] &= ts.q_one[t];
  }
  for (std::size_t t = 0; t < n; ++t) varies[t] = !varies[t];
}

// The bits of one tile row's cells in the binary map: v >= threshold and (no rules or q > 0).
std::uint64_t RowMask(const float* v, const float* q, int width, float threshold, bool rules) {
  std::uint64_t mask = 0;
  int k = 0;
#if defined(__SSE2__)
  const __m128 t = _mm_set1_ps(threshold), zero = _mm_setzero_ps();
  for (; k + 4 <= width; k += 4) {
    __m128 in = _mm_cmpge_ps(_mm_loadu_ps(v + k), t);
    if (rules) in = _mm_and_ps(in, _mm_cmpgt_ps(_mm_loadu_ps(q + k), zero));
    mask |= static_cast<std::uint64_t>(_mm_movemask_ps(in)) << k;
  }
#endif
  for (; k < width; ++k) {
    const bool in = v[k] >= threshold && (!rules || q[k] > 0.0f);
    mask |= static_cast<std::uint64_t>(in) << k;
  }
  return mask;
}

// ORs `mask` (at most 64 - 1 bits wide) into the row's bits from column `at` on.
void OrBits(std::uint64_t* bits, int at, std::uint64_t mask) {
  const int word = at >> 6, shift = at & 63;
  bits[word] |= mask << shift;
  if (shift != 0 && (mask >> (64 - shift)) != 0) bits[word + 1] |= mask >> (64 - shift);
}

// The first column at or after `from` whose bit is `set` (words * 64 when there is none).
int NextBit(const std::uint64_t* bits, int words, int from, bool set) {
  int word = from >> 6;
  if (word >= words) return words * 64;
  std::uint64_t x = (set ? bits[word] : ~bits[word]) & (~std::uint64_t{0} << (from & 63));
  while (x == 0) {
    if (++word >= words) return words * 64;
    x = set ? bits[word] : ~bits[word];
  }
  return (word << 6) + std::countr_zero(x);
}

// The binary map (cells at the maximum that may be chosen) as maximal runs per row, in scan
// order: whole tiles in it, composed tiles cell by cell, as bits of the row first. Tile rows
// with no tile in the map are skipped whole.
void BuildRuns(TileScratch& ts, const Tiling& tiling, float threshold, bool rules,
               PositioningScratch& out) {
  const int words = (tiling.cols + 63) / 64;
  ts.bits.resize(static_cast<std::size_t>(words) + 1);
  std::uint64_t* bits = ts.bits.data();
  out.runs.clear();
  ts.full_bits.resize(ts.bits.size());
  std::vector<int>& active = ts.active;  // the tile row's composed tiles
  for (int ty = 0; ty < tiling.ny; ++ty) {
    // The whole tiles in the map give every row of the tile row the same bits: once.
    active.clear();
    std::fill(ts.full_bits.begin(), ts.full_bits.end(), 0);
    bool any = false;
    for (int tx = 0; tx < tiling.nx; ++tx) {
      const std::uint8_t state = ts.state[static_cast<std::size_t>(ty * tiling.nx + tx)];
      if (state == kComposed) active.push_back(tx);
      if (state != kFull) continue;
      const int x0 = tiling.X0(tx), width = tiling.X1(tx) - x0 + 1;
      OrBits(ts.full_bits.data(), x0, (std::uint64_t{1} << width) - 1);
      any = true;
    }
    if (!any && active.empty()) continue;
    const int y0 = tiling.Y0(ty), y1 = tiling.Y1(ty);
    const std::size_t first = out.runs.size();
    for (int r = y0; r <= y1; ++r) {
      if (active.empty() && r > y0) {  // only whole tiles: the first row's runs again
        for (std::size_t i = first, n = out.runs.size(); i < n && out.runs[i].row == y0; ++i)
          out.AddRun(r, out.runs[i].c0, out.runs[i].c1);
        continue;
      }
      std::copy(ts.full_bits.begin(), ts.full_bits.end(), ts.bits.begin());
      for (const int tx : active) {
        const std::size_t t = static_cast<std::size_t>(ty * tiling.nx + tx);
        const int x0 = tiling.X0(tx), width = tiling.X1(tx) - x0 + 1;
        const std::size_t at = ts.offset[t] + static_cast<std::size_t>((r - y0) * ts.stride[t]);
        OrBits(bits, x0, RowMask(ts.values.data() + at, ts.q.data() + at, width, threshold, rules));
      }
      for (int c = NextBit(bits, words, 0, true); c < tiling.cols;
           c = NextBit(bits, words, c, true)) {
        const int end = std::min(NextBit(bits, words, c, false), tiling.cols);
        out.AddRun(r, c, end - 1);
        c = end;
      }
    }
  }
}

// Composes tiles tx0..tx1 of tile row ty as one rectangle (longer rows, less overhead per
// row); returns the maximum over their cells that may be chosen.
float ComposeTiles(const RobotPlan& plan, const sdk::GridSpec& grid, const Tiling& tiling, int ty,
                   int tx0, int tx1, TileScratch& ts) {
  const Rect rect{tiling.X0(tx0), tiling.Y0(ty), tiling.X1(tx1), tiling.Y1(ty)};
  const std::size_t at = ts.used, size = static_cast<std::size_t>(rect.width() * rect.height());
  ts.used += size;
  if (ts.values.size() < ts.used) {
    ts.values.resize(ts.used + size);
    ts.q.resize(ts.used + size);
  }
  const float max =
      ComposeRect(plan, grid, rect, ts.values.data() + at,
                  plan.has_rules() ? ts.q.data() + at : nullptr, rect.width(), ts.layer);
  for (int tx = tx0; tx <= tx1; ++tx) {
    const std::size_t t = static_cast<std::size_t>(ty * tiling.nx + tx);
    ts.offset[t] = at + static_cast<std::size_t>(tiling.X0(tx) - rect.x0);
    ts.stride[t] = rect.width();
    ts.state[t] = kComposed;
  }
  ts.composed += tx1 - tx0 + 1;
  return max;
}

// Tile t alone: one cell when nothing varies over it, else every cell. Returns its maximum.
float ComposeOne(const RobotPlan& plan, const sdk::GridSpec& grid, const Tiling& tiling,
                 std::size_t t, TileScratch& ts) {
  const int tx = static_cast<int>(t) % tiling.nx, ty = static_cast<int>(t) / tiling.nx;
  if (ts.uniform[t]) {
    bool allowed = true;
    const float v = ComposeCell(plan, grid, tiling.X0(tx), tiling.Y0(ty), allowed);
    ts.state[t] = allowed ? kUniform : kExcluded;
    ts.f_lo[t] = ts.f_hi[t] = v;
    return ts.tile_max[t] = allowed ? v : kNone;
  }
  return ts.tile_max[t] = ComposeTiles(plan, grid, tiling, ty, tx, tx, ts);
}

// The maximum is at least the best lower bound of a tile whose cells all may be chosen; true
// when most tiles might reach that, so that composing tile by tile costs more than the whole map.
bool MostTilesInDoubt(const TileScratch& ts, std::size_t n, float tolerance) {
  float known = kNone;
  for (std::size_t t = 0; t < n; ++t)
    if (ts.state[t] == kUnknown && ts.all_allowed[t]) known = std::max(known, ts.f_lo[t]);
  std::size_t doubtful = 0;
  for (std::size_t t = 0; t < n; ++t)
    doubtful += ts.state[t] == kUnknown && !ts.uniform[t] && ts.f_hi[t] >= known - tolerance;
  return doubtful * 100 > n * kWholeMapShare;
}

// The maximum of the map (kNone when every cell is excluded): 1 if a tile is saturated (no
// value is higher); else from the tiles that might beat what is known, the most promising
// (highest sum of bounds) first.
float FindMaximum(const RobotPlan& plan, const sdk::GridSpec& grid, const Tiling& tiling,
                  std::size_t n, TileScratch& ts) {
  float max = kNone;
  for (std::size_t t = 0; t < n; ++t) {
    if (ts.state[t] != kUnknown || !ts.saturated[t]) continue;
    ts.state[t] = kUniform;
    ts.f_lo[t] = ts.f_hi[t] = ts.tile_max[t] = 1.0f;
    max = 1.0f;
  }
  for (std::size_t t = 0; t < n; ++t)  // a uniform tile costs one cell
    if (ts.state[t] == kUnknown && ts.uniform[t] && ts.f_hi[t] > max)
      max = std::max(max, ComposeOne(plan, grid, tiling, t, ts));
  ts.order.clear();
  for (std::size_t t = 0; t < n; ++t)
    if (ts.state[t] == kUnknown && ts.f_hi[t] > max) ts.order.push_back(static_cast<int>(t));
  std::sort(ts.order.begin(), ts.order.end(), [&](int a, int b) {
    return ts.priority[static_cast<std::size_t>(a)] > ts.priority[static_cast<std::size_t>(b)];
  });
  for (const int i : ts.order) {
    const std::size_t t = static_cast<std::size_t>(i);
    if (ts.state[t] == kUnknown && ts.f_hi[t] > max)
      max = std::max(max, ComposeOne(plan, grid, tiling, t, ts));
  }
  return max;
}

// Every tile not yet settled: wholly below the band from `threshold` up (kEmpty), wholly in it
// (kFull), or composed (neighbours in a tile row together).
void SettleTiles(const RobotPlan& plan, const sdk::GridSpec& grid, const Tiling& tiling,
                 float threshold, TileScratch& ts) {
  for (int ty = 0; ty < tiling.ny; ++ty) {
    int run = -1;  // first tile of a stretch still to compose
    for (int tx = 0; tx <= tiling.nx; ++tx) {
      const std::size_t t = static_cast<std::size_t>(ty * tiling.nx + tx);
      bool needs = false;
      if (tx < tiling.nx && ts.state[t] == kUnknown) {
        if (ts.f_hi[t] < threshold)
          ts.state[t] = kEmpty;
        else if (ts.all_allowed[t] && ts.f_lo[t] >= threshold)
          ts.state[t] = kFull;
        else if (ts.uniform[t])
          ComposeOne(plan, grid, tiling, t, ts);
        else
          needs = true;
      }
      if (tx < tiling.nx && ts.state[t] == kUniform)
        ts.state[t] = ts.tile_max[t] >= threshold ? kFull : kEmpty;
      if (needs && run < 0) run = tx;
      if (!needs && run >= 0) {
        ComposeTiles(plan, grid, tiling, ty, run, tx - 1, ts);
        run = -1;
      }
    }
  }
}

}  // namespace

PBS_HEAT_KERNEL std::optional<TargetResult> FindTargetByTiles(const RobotPlan& plan,
                                                              const sdk::GridSpec& grid,
                                                              const Tiling& tiling, float tolerance,
                                                              sdk::Vec2 robot, TileScratch& ts,
                                                              PositioningScratch& positioning) {
  const std::size_t n = static_cast<std::size_t>(tiling.count());
  ts.offset.resize(n);
  ts.stride.resize(n);
  ts.tile_max.assign(n, kNone);
  ts.composed = 0;
  ts.used = 0;
  FinalBounds(plan, tiling, ts);
  if (MostTilesInDoubt(ts, n, tolerance)) return std::nullopt;
  const float max = FindMaximum(plan, grid, tiling, n, ts);
  if (max == kNone) return TargetResult{};
  const float threshold = max - tolerance;
  SettleTiles(plan, grid, tiling, threshold, ts);
  BuildRuns(ts, tiling, threshold, plan.has_rules(), positioning);
  return TargetFromRuns(positioning, grid, max, robot);
}

}  // namespace pbs::heat
