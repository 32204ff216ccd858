#include "pbs/core/heat_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "map_calls.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/plugin_host.h"

namespace pbs {

struct HeatMapEngine::Slot {
  std::string name;
  std::shared_ptr<const sdk::BaseMap> map;
  sdk::Params params;
  sdk::MapScope scope = sdk::MapScope::kTeam;
  sdk::MapKind kind = sdk::MapKind::kInfluence;
  bool is_stamp = false;
  bool is_static = false;

  // Precomputed once per parameter change.
  bool ready = false;
  bool broken = false;  // the precompute failed (a fault): left out until the parameters change
  int half = 0;         // stamp half-width in cells
  int side = 1;
  int variants = 1;
  float background = 0;
  std::vector<float> stamps;  // variants x side x side; influences store value - background
  std::vector<float> field;   // static whole-field values

  // This tick.
  bool used = false;
  bool team_failed = false;  // this tick's team FillField() failed: the map sits the tick out
  std::vector<sdk::Placement> team_placements;
  std::vector<float> team_field;

  bool rule() const { return kind == sdk::MapKind::kRule; }
  bool team() const { return scope == sdk::MapScope::kTeam; }
};

struct HeatMapEngine::Impl {
  struct Cached {
    std::vector<float> key;
    std::vector<float> values;
  };
  static constexpr std::size_t kCacheEntries = 32;
  std::vector<Cached> influence_cache, rule_cache;
  std::vector<int> static_influences, static_rules;

  struct Group {
    const MapWeights* weights = nullptr;
    std::vector<int> members;
    std::vector<float> sum;
    float offset = 0;
  };
  std::vector<Group> groups;
  std::size_t group_count = 0;
  std::vector<std::vector<float>> finals;
  std::vector<std::vector<float>> robot_rules;  // per robot, when it has rules placed this tick
  std::vector<const float*> rules;              // per robot: its rule product, or null
  std::vector<std::vector<float>> row_max;
  std::vector<TargetResult> targets;
  std::vector<float> layer, fill;
  std::vector<sdk::Placement> placements;
  std::vector<float> key;
  PositioningScratch positioning;
};

namespace {

float EffectiveRule(float weight, float value) {
  return 1.0f - weight * (1.0f - value);
}

// The passes are built with finite math, so a NaN or infinity from a plugin must never get in
// (tested on the bits: under -ffinite-math-only std::isfinite may fold to true); rules must stay
// in [0, 1] for the product to mean "how much is allowed".
bool Finite(float value) {
  return (std::bit_cast<std::uint32_t>(value) & 0x7F800000u) != 0x7F800000u;
}

template <class Slot>
bool IsValid(const Slot& s, float value) {
  if (!Finite(value)) return false;
  return !s.rule() || (value >= 0.0f && value <= 1.0f);
}

std::string ParamsText(const sdk::Params& p) {
  std::string text;
  for (std::size_t i = 0; i < p.size(); ++i)
    text += (i ? ", " : "") + p.decls()[i].name + " = " + FormatNumber(p.values()[i]);
  return text.empty() ? "no parameters" : text;
}

// A plugin call of the precompute that failed: which call, and how.
struct PrepareFault {
  const char* call;
  std::string what;
};

template <class F>
auto Call(const char* call, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    throw PrepareFault{call, DescribeCurrentException()};
  }
}

template <class Slot>
void CheckValue(const Slot& s, float value, const char* call, const std::string& where) {
  if (IsValid(s, value)) return;
  throw PrepareFault{
      call, "returned " + FormatNumber(value) + where + ", " +
                (Finite(value) ? "outside [0, 1], the range of a rule" : "not a finite number") +
                " (" + ParamsText(s.params) + ")"};
}

// The shape of a map, asked when it is added or its parameters change: a throw there is the
// map's refusal, named like a load error.
template <class F>
auto Ask(const std::string& name, const char* call, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    throw Error("base map '" + name + "': " + call + "() " + DescribeCurrentException());
  }
}

}  // namespace

HeatMapEngine::HeatMapEngine(const sdk::Field& field, double cell_m, double target_tolerance)
    : field_(field), tolerance_(static_cast<float>(target_tolerance)), impl_(new Impl) {
  if (!sdk::GridSpec::Fits(field, cell_m))
    throw Error("grid.cell_m " + FormatNumber(cell_m) + " m does not divide the field plus its " +
                "border (" + FormatNumber(field.length_m + 2 * field.border_m) + " x " +
                FormatNumber(field.width_m + 2 * field.border_m) + " m) into whole cells");
  if (!(target_tolerance >= 0))
    throw Error("grid.target_tolerance " + FormatNumber(target_tolerance) + " must be >= 0");
  grid_ = sdk::GridSpec::ForField(field, cell_m);
}

HeatMapEngine::~HeatMapEngine() = default;

int HeatMapEngine::AddMap(std::string name, std::shared_ptr<const sdk::BaseMap> map,
                          sdk::Params params) {
  if (IndexOf(name) >= 0) throw Error("base map '" + name + "' added twice");
  auto slot = std::make_unique<Slot>();
  slot->name = std::move(name);
  slot->scope = Ask(slot->name, "Scope", [&] { return map->Scope(); });
  slot->kind = Ask(slot->name, "Kind", [&] { return map->Kind(); });
  if (slot->scope != sdk::MapScope::kTeam && slot->scope != sdk::MapScope::kRobot)
    throw Error("base map '" + slot->name + "': Scope() returned " +
                std::to_string(static_cast<int>(slot->scope)) + ", neither kTeam nor kRobot");
  if (slot->kind != sdk::MapKind::kInfluence && slot->kind != sdk::MapKind::kRule)
    throw Error("base map '" + slot->name + "': Kind() returned " +
                std::to_string(static_cast<int>(slot->kind)) + ", neither kInfluence nor kRule");
  slot->params = std::move(params);
  slot->map = std::move(map);
  const Slot& sl = *slot;
  slot->is_stamp = Ask(sl.name, "StampRadius", [&] { return sl.map->StampRadius(sl.params); }) > 0;
  slot->is_static = !slot->is_stamp && Ask(sl.name, "IsStatic", [&] { return sl.map->IsStatic(); });
  const int index = static_cast<int>(slots_.size());
  if (slot->is_static) {
    (slot->rule() ? impl_->static_rules : impl_->static_influences).push_back(index);
    impl_->influence_cache.clear();
    impl_->rule_cache.clear();
  }
  slots_.push_back(std::move(slot));
  return index;
}

int HeatMapEngine::IndexOf(std::string_view name) const {
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i]->name == name) return static_cast<int>(i);
  return -1;
}

const std::string& HeatMapEngine::name(int index) const {
  return slots_.at(index)->name;
}
const sdk::BaseMap& HeatMapEngine::map(int index) const {
  return *slots_.at(index)->map;
}
const sdk::Params& HeatMapEngine::params(int index) const {
  return slots_.at(index)->params;
}

void HeatMapEngine::SetParams(int index, sdk::Params params) {
  Slot& s = *slots_.at(static_cast<std::size_t>(index));
  if (params.values() == s.params.values()) return;  // what is cached is still right
  s.params = std::move(params);
  s.ready = false;
  s.broken = false;
  // A stamp map may become a whole-field map or back when its radius changes.
  const bool was_static = s.is_static;
  bool stamp = false, fixed = false;
  if (!Contain(faults_, s.name, "StampRadius", [&] { stamp = s.map->StampRadius(s.params) > 0; }) ||
      !Contain(faults_, s.name, "IsStatic", [&] { fixed = !stamp && s.map->IsStatic(); })) {
    s.broken = true;  // its shape is unknown with these parameters: left out until they change
    fixed = was_static;
    stamp = s.is_stamp;
  }
  s.is_stamp = stamp;
  s.is_static = fixed;
  if (was_static != s.is_static) {
    auto& list = s.rule() ? impl_->static_rules : impl_->static_influences;
    if (s.is_static) {
      list.push_back(index);
      std::sort(list.begin(), list.end());
    } else {
      list.erase(std::remove(list.begin(), list.end(), index), list.end());
    }
  }
  if (was_static || s.is_static) {
    impl_->influence_cache.clear();
    impl_->rule_cache.clear();
  }
}

MapWeights HeatMapEngine::MakeWeights(const std::vector<WeightEntry>& entries,
                                      const std::string& file) const {
  MapWeights w(std::vector<float>(slots_.size(), 0.0f));
  for (const WeightEntry& e : entries) {
    const int index = IndexOf(e.map);
    if (index < 0) {
      std::vector<std::string> names;
      for (const auto& s : slots_) names.push_back(s->name);
      JsonFail(file, e.pointer, "no base map '" + e.map + "'" + DidYouMean(e.map, names));
    }
    if (!(e.weight >= 0 && e.weight <= 1))
      JsonFail(file, e.pointer,
               "weight " + FormatNumber(e.weight) + " of '" + e.map + "' is out of [0, 1]");
    w.Set(static_cast<std::size_t>(index), static_cast<float>(e.weight));
  }
  return w;
}

void HeatMapEngine::Prepare(Slot& s) {
  if (s.ready) return;
  ++precompute_count_;
  s.background = Call("Background", [&] { return s.map->Background(s.params); });
  if (s.is_stamp) {
    const double radius = Call("StampRadius", [&] { return s.map->StampRadius(s.params); });
    if (std::string why = detail::StampRadiusProblem(radius); !why.empty())
      throw PrepareFault{"StampRadius", std::move(why)};
    s.half = std::min(grid_.StampHalfCells(radius), std::max(grid_.cols, grid_.rows));
    s.side = 2 * s.half + 1;
    s.variants = std::max(1, Call("StampVariants", [&] { return s.map->StampVariants(s.params); }));
    if (s.variants > 3600)
      throw PrepareFault{"StampVariants",
                         "returned " + std::to_string(s.variants) + ", more than 3600"};
    const std::size_t area = static_cast<std::size_t>(s.side) * static_cast<std::size_t>(s.side);
    s.stamps.assign(area * static_cast<std::size_t>(s.variants), 0.0f);
    CheckValue(s, s.background, "Background", "");
    const float shift = s.rule() ? 0.0f : s.background;
    for (int v = 0; v < s.variants; ++v) {
      float* out = s.stamps.data() + area * static_cast<std::size_t>(v);
      for (int j = -s.half; j <= s.half; ++j)
        for (int i = -s.half; i <= s.half; ++i) {
          const double dx = i * grid_.cell_m, dy = j * grid_.cell_m;
          const float value =
              Call("StampValue", [&] { return s.map->StampValue(dx, dy, v, s.params); });
          if (!IsValid(s, value))
            CheckValue(s, value, "StampValue",
                       " at (" + FormatNumber(dx) + ", " + FormatNumber(dy) + ") of variant " +
                           std::to_string(v));
          *out++ = value - shift;
        }
    }
  } else if (s.is_static) {
    s.field.assign(static_cast<std::size_t>(grid_.size()), 0.0f);
    sdk::MapContext ctx;
    ctx.field = &field_;
    ctx.grid = &grid_;
    Call("FillField", [&] {
      s.map->FillField(ctx, s.params, sdk::MapView{s.field.data(), &grid_});
    });
    for (int i = 0; i < grid_.size(); ++i) {
      const float value = s.field[static_cast<std::size_t>(i)];
      if (IsValid(s, value)) continue;
      const sdk::Vec2 at = grid_.CellCentre(i);
      CheckValue(s, value, "FillField",
                 " at (" + FormatNumber(at.x) + ", " + FormatNumber(at.y) + ")");
    }
  }
  s.ready = true;
}

bool HeatMapEngine::Ready(Slot& s) {
  if (s.ready) return true;
  if (s.broken) return false;
  try {
    Prepare(s);
    return true;
  } catch (const PrepareFault& f) {
    s.broken = true;
    s.stamps.clear();
    s.field.clear();
    ReportFault(faults_, s.name, f.call, f.what);
  } catch (...) {  // what the engine itself could not do with the map's answers (memory)
    s.broken = true;
    s.stamps.clear();
    s.field.clear();
    ReportFault(faults_, s.name, "precompute", DescribeCurrentException());
  }
  return false;
}

const float* HeatMapEngine::StaticInfluenceSum(const MapWeights& w) {
  Impl& m = *impl_;
  m.key.clear();
  for (int i : m.static_influences) m.key.push_back(w[static_cast<std::size_t>(i)]);
  for (const auto& c : m.influence_cache)
    if (c.key == m.key) return c.values.data();
  if (m.influence_cache.size() >= Impl::kCacheEntries)
    m.influence_cache.erase(m.influence_cache.begin());
  Impl::Cached c;
  c.key = m.key;
  c.values.assign(static_cast<std::size_t>(grid_.size()), 0.0f);
  for (std::size_t k = 0; k < m.static_influences.size(); ++k) {
    const float weight = m.key[k];
    if (weight == 0) continue;
    Slot& s = *slots_[static_cast<std::size_t>(m.static_influences[k])];
    if (!Ready(s)) continue;
    const float* src = s.field.data();
    float* dst = c.values.data();
    for (int i = 0, n = grid_.size(); i < n; ++i) dst[i] += weight * src[i];
  }
  m.influence_cache.push_back(std::move(c));
  return m.influence_cache.back().values.data();
}

const float* HeatMapEngine::StaticRuleProduct(const MapWeights& w) {
  Impl& m = *impl_;
  m.key.clear();
  bool any = false;
  for (int i : m.static_rules) {
    m.key.push_back(w[static_cast<std::size_t>(i)]);
    any = any || m.key.back() > 0;
  }
  if (!any) return nullptr;
  for (const auto& c : m.rule_cache)
    if (c.key == m.key) return c.values.data();
  // Bounded like the influence cache: live tuning makes a new key per trackbar step.
  if (m.rule_cache.size() >= Impl::kCacheEntries) m.rule_cache.erase(m.rule_cache.begin());
  Impl::Cached c;
  c.key = m.key;
  c.values.assign(static_cast<std::size_t>(grid_.size()), 1.0f);
  for (std::size_t k = 0; k < m.static_rules.size(); ++k) {
    const float weight = m.key[k];
    if (weight == 0) continue;
    Slot& s = *slots_[static_cast<std::size_t>(m.static_rules[k])];
    if (!Ready(s)) continue;
    for (int i = 0, n = grid_.size(); i < n; ++i)
      c.values[static_cast<std::size_t>(i)] *=
          EffectiveRule(weight, s.field[static_cast<std::size_t>(i)]);
  }
  m.rule_cache.push_back(std::move(c));
  return m.rule_cache.back().values.data();
}

void HeatMapEngine::AddStamps(const Slot& s, const std::vector<sdk::Placement>& placements,
                              float weight, float* dst) const {
  const int cols = grid_.cols, rows = grid_.rows, h = s.half, side = s.side;
  const std::size_t area = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  for (const sdk::Placement& p : placements) {
    const int variant = ((p.variant % s.variants) + s.variants) % s.variants;
    const float* stamp = s.stamps.data() + area * static_cast<std::size_t>(variant);
    const int cc = grid_.Col(p.centre.x), cr = grid_.Row(p.centre.y);
    const int r0 = std::max(0, cr - h), r1 = std::min(rows - 1, cr + h);
    const int c0 = std::max(0, cc - h), c1 = std::min(cols - 1, cc + h);
    if (r0 > r1 || c0 > c1) continue;
    const float ws = weight * p.scale;
    const int width = c1 - c0 + 1;
    for (int r = r0; r <= r1; ++r) {
      const float* __restrict src = stamp + (r - cr + h) * side + (c0 - cc + h);
      float* __restrict out = dst + r * cols + c0;
      for (int k = 0; k < width; ++k) out[k] += ws * src[k];
    }
  }
}

// The values of one rule map over the whole grid into `dst`: its background, then its stamps
// (the value furthest from the background wins where they overlap), or its field.
bool HeatMapEngine::RuleLayer(const Slot& s, const sdk::MapContext& ctx, float* dst) {
  const int n = grid_.size();
  if (s.is_static) {
    std::memcpy(dst, s.field.data(), sizeof(float) * static_cast<std::size_t>(n));
    return true;
  }
  if (!s.is_stamp) {
    if (detail::FillWholeField(faults_, s.name, *s.map, true, ctx, s.params,
                               sdk::MapView{dst, &grid_}))
      return true;
    std::fill(dst, dst + n, 1.0f);  // a failed rule does not apply
    return false;
  }
  const std::vector<sdk::Placement>& placements = s.team() ? s.team_placements : impl_->placements;
  std::fill(dst, dst + n, s.background);
  const int cols = grid_.cols, rows = grid_.rows, h = s.half, side = s.side;
  const std::size_t area = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  const float bg = s.background;
  for (const sdk::Placement& p : placements) {
    const int variant = ((p.variant % s.variants) + s.variants) % s.variants;
    const float* stamp = s.stamps.data() + area * static_cast<std::size_t>(variant);
    const int cc = grid_.Col(p.centre.x), cr = grid_.Row(p.centre.y);
    const int r0 = std::max(0, cr - h), r1 = std::min(rows - 1, cr + h);
    const int c0 = std::max(0, cc - h), c1 = std::min(cols - 1, cc + h);
    for (int r = r0; r <= r1; ++r) {
      const float* src = stamp + (r - cr + h) * side + (c0 - cc + h);
      float* out = dst + r * cols + c0;
      for (int k = 0; k <= c1 - c0; ++k)
        if (std::abs(src[k] - bg) > std::abs(out[k] - bg)) out[k] = src[k];
    }
  }
  return true;
}

// Multiplies `rules` by a stamp rule without a whole-grid layer: the cells outside the stamps'
// bounding box all take the background (one scalar), only the box is built cell by cell. For the
// dribble radius (background 0) that is a cleared grid and one small square.
void HeatMapEngine::ApplyStampRule(const Slot& s, const std::vector<sdk::Placement>& placements,
                                   float weight, float* rules) {
  const int cols = grid_.cols, rows = grid_.rows, h = s.half, side = s.side;
  int br0 = rows, br1 = -1, bc0 = cols, bc1 = -1;
  for (const sdk::Placement& p : placements) {
    const int cc = grid_.Col(p.centre.x), cr = grid_.Row(p.centre.y);
    br0 = std::min(br0, std::max(0, cr - h));
    br1 = std::max(br1, std::min(rows - 1, cr + h));
    bc0 = std::min(bc0, std::max(0, cc - h));
    bc1 = std::max(bc1, std::min(cols - 1, cc + h));
  }
  const float bg = s.background, outside = EffectiveRule(weight, bg);
  if (outside != 1.0f) {
    for (int r = 0; r < rows; ++r) {
      float* row = rules + r * cols;
      if (r < br0 || r > br1 || bc0 > bc1) {
        for (int c = 0; c < cols; ++c) row[c] *= outside;
      } else {
        for (int c = 0; c < bc0; ++c) row[c] *= outside;
        for (int c = bc1 + 1; c < cols; ++c) row[c] *= outside;
      }
    }
  }
  if (br0 > br1 || bc0 > bc1) return;
  const int bw = bc1 - bc0 + 1, bh = br1 - br0 + 1;
  std::vector<float>& box = impl_->layer;
  box.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), bg);
  const std::size_t area = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  for (const sdk::Placement& p : placements) {
    const int variant = ((p.variant % s.variants) + s.variants) % s.variants;
    const float* stamp = s.stamps.data() + area * static_cast<std::size_t>(variant);
    const int cc = grid_.Col(p.centre.x), cr = grid_.Row(p.centre.y);
    const int r0 = std::max(0, cr - h), r1 = std::min(rows - 1, cr + h);
    const int c0 = std::max(0, cc - h), c1 = std::min(cols - 1, cc + h);
    for (int r = r0; r <= r1; ++r) {
      const float* src = stamp + (r - cr + h) * side + (c0 - cc + h);
      float* out = box.data() + (r - br0) * bw + (c0 - bc0);
      for (int k = 0; k <= c1 - c0; ++k)
        if (std::abs(src[k] - bg) > std::abs(out[k] - bg)) out[k] = src[k];
    }
  }
  for (int r = br0; r <= br1; ++r) {
    float* row = rules + r * cols + bc0;
    const float* b = box.data() + (r - br0) * bw;
    for (int k = 0; k < bw; ++k) row[k] *= EffectiveRule(weight, b[k]);
  }
}

void HeatMapEngine::Compute(const sdk::World& world, std::span<const RobotMapInput> robots) {
  Impl& m = *impl_;
  const int n = grid_.size();
  const std::size_t nn = static_cast<std::size_t>(n);
  const std::size_t count = robots.size();
  if (m.finals.size() < count) {
    m.finals.resize(count);
    m.robot_rules.resize(count);
    m.row_max.resize(count);
  }
  for (const RobotMapInput& r : robots)
    if (r.robot_index < 0 || r.robot_index >= static_cast<int>(world.team.size()))
      throw Error("heat maps: robot index " + std::to_string(r.robot_index) +
                  " is not in the team (" + std::to_string(world.team.size()) + " robots)");
  m.rules.assign(count, nullptr);
  // Cached sums are only dropped between ticks, so this tick's pointers stay valid.
  if (m.influence_cache.size() >= Impl::kCacheEntries) m.influence_cache.clear();
  if (m.rule_cache.size() >= Impl::kCacheEntries) m.rule_cache.clear();
  m.targets.assign(count, TargetResult{});
  for (std::size_t k = 0; k < count; ++k) {
    m.finals[k].resize(nn);
    m.row_max[k].resize(static_cast<std::size_t>(grid_.rows));
  }

  // Which maps any robot uses, and the team maps' work for this tick.
  sdk::MapContext team_ctx;
  team_ctx.world = &world;
  team_ctx.field = &field_;
  team_ctx.grid = &grid_;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = *slots_[i];
    s.used = false;
    s.team_failed = false;
    s.team_placements.clear();
    for (const RobotMapInput& r : robots)
      if (r.weights && (*r.weights)[i] > 0) s.used = true;
    if (!s.used) continue;
    if (!Ready(s)) continue;
    if (!s.team() || s.is_static) continue;
    if (s.is_stamp) {
      detail::PlaceStamps(faults_, s.name, *s.map, team_ctx, s.params, s.team_placements);
    } else {
      s.team_field.resize(nn);
      s.team_failed = !detail::FillWholeField(faults_, s.name, *s.map, s.rule(), team_ctx, s.params,
                                              sdk::MapView{s.team_field.data(), &grid_});
    }
  }

  // Robots sharing a player state's weights share the team part of their map.
  m.group_count = 0;
  for (std::size_t k = 0; k < count; ++k) {
    static const MapWeights kNoWeights;
    const MapWeights* w = robots[k].weights ? robots[k].weights : &kNoWeights;
    std::size_t g = 0;
    while (g < m.group_count && !(m.groups[g].weights == w || *m.groups[g].weights == *w)) ++g;
    if (g == m.group_count) {
      if (m.groups.size() <= g) m.groups.emplace_back();
      m.groups[g].weights = w;
      m.groups[g].members.clear();
      ++m.group_count;
    }
    m.groups[g].members.push_back(static_cast<int>(k));
  }

  for (std::size_t g = 0; g < m.group_count; ++g) {
    Impl::Group& group = m.groups[g];
    const MapWeights& w = *group.weights;
    const bool shared = group.members.size() > 1;
    if (shared) group.sum.resize(nn);
    float* sum =
        shared ? group.sum.data() : m.finals[static_cast<std::size_t>(group.members[0])].data();
    std::memcpy(sum, StaticInfluenceSum(w), sizeof(float) * nn);
    group.offset = 0;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const Slot& s = *slots_[i];
      const float weight = w[i];
      if (weight == 0 || s.rule() || !s.team() || s.is_static || s.broken || s.team_failed)
        continue;
      if (s.is_stamp) {
        if (s.team_placements.empty()) continue;
        AddStamps(s, s.team_placements, weight, sum);
        group.offset += weight * s.background;
      } else {
        for (std::size_t c = 0; c < nn; ++c) sum[c] += weight * s.team_field[c];
      }
    }

    for (int member : group.members) {
      const std::size_t k = static_cast<std::size_t>(member);
      const RobotMapInput& in = robots[k];
      float* out = m.finals[k].data();
      if (shared) std::memcpy(out, sum, sizeof(float) * nn);
      sdk::MapContext ctx = team_ctx;
      ctx.robot_index = in.robot_index;
      static const sdk::RobotAnchors kNoAnchors;
      ctx.anchors = in.anchors ? in.anchors : &kNoAnchors;
      float offset = group.offset;

      // Robot influences, over their footprints only.
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        const Slot& s = *slots_[i];
        const float weight = w[i];
        if (weight == 0 || s.rule() || s.team() || s.broken) continue;
        if (s.is_stamp) {
          detail::PlaceStamps(faults_, s.name, *s.map, ctx, s.params, m.placements);
          if (m.placements.empty()) continue;
          AddStamps(s, m.placements, weight, out);
          offset += weight * s.background;
        } else {
          m.fill.resize(nn);
          if (!detail::FillWholeField(faults_, s.name, *s.map, false, ctx, s.params,
                                      sdk::MapView{m.fill.data(), &grid_}))
            continue;
          for (std::size_t c = 0; c < nn; ++c) out[c] += weight * m.fill[c];
        }
      }

      // Rules: the cached product of the static ones, times the ones placed this tick.
      const float* rules = StaticRuleProduct(w);
      bool copied = false;
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        const Slot& s = *slots_[i];
        const float weight = w[i];
        if (weight == 0 || !s.rule() || s.is_static || s.broken || s.team_failed) continue;
        if (s.is_stamp) {
          if (s.team()) {
            if (s.team_placements.empty()) continue;
          } else {
            detail::PlaceStamps(faults_, s.name, *s.map, ctx, s.params, m.placements);
            if (m.placements.empty()) continue;
          }
        }
        std::vector<float>& rule_buf = m.robot_rules[k];
        if (!copied) {
          rule_buf.resize(nn);
          if (rules)
            std::memcpy(rule_buf.data(), rules, sizeof(float) * nn);
          else
            std::fill(rule_buf.begin(), rule_buf.end(), 1.0f);
          copied = true;
        }
        if (s.is_stamp) {
          ApplyStampRule(s, s.team() ? s.team_placements : m.placements, weight, rule_buf.data());
          continue;
        }
        m.layer.resize(nn);
        if (s.team())
          std::memcpy(m.layer.data(), s.team_field.data(), sizeof(float) * nn);
        else if (!RuleLayer(s, ctx, m.layer.data()))
          continue;
        for (std::size_t c = 0; c < nn; ++c) rule_buf[c] *= EffectiveRule(weight, m.layer[c]);
      }
      if (copied) rules = m.robot_rules[k].data();
      m.rules[k] = rules;

      // One pass: clip, rules, exclusion and each row's maximum. Written branch-free so that it
      // vectorises (this file is built with finite math, see core/CMakeLists.txt).
      constexpr float kNone = std::numeric_limits<float>::lowest();
      float* row_max = m.row_max[k].data();
      const int cols = grid_.cols;
      for (int r = 0; r < grid_.rows; ++r) {
        float best = kNone;
        float* __restrict v = out + r * cols;
        if (rules) {
          const float* __restrict q = rules + r * cols;
          for (int c = 0; c < cols; ++c) {
            const float x = std::min(1.0f, std::max(-1.0f, v[c] + offset)) * q[c];
            const bool allowed = q[c] > 0.0f;
            v[c] = allowed ? x : -1.0f;
            best = std::max(best, allowed ? x : kNone);
          }
        } else {
          for (int c = 0; c < cols; ++c) {
            const float x = std::min(1.0f, std::max(-1.0f, v[c] + offset));
            v[c] = x;
            best = std::max(best, x);
          }
        }
        row_max[r] = best;
      }
      const sdk::Vec2 self =
          in.robot_index >= 0 && in.robot_index < static_cast<int>(world.team.size())
              ? world.team[static_cast<std::size_t>(in.robot_index)].pose.position()
              : sdk::Vec2{};
      m.targets[k] = FindTarget(out, rules, grid_, tolerance_, self, m.positioning, row_max);
    }
  }
}

const float* HeatMapEngine::final_map(int k) const {
  return impl_->finals.at(static_cast<std::size_t>(k)).data();
}

const float* HeatMapEngine::rules(int k) const {
  return impl_->rules.at(static_cast<std::size_t>(k));
}

const TargetResult& HeatMapEngine::target(int k) const {
  return impl_->targets.at(static_cast<std::size_t>(k));
}

void HeatMapEngine::Contribution(const sdk::World& world, const RobotMapInput& robot, int index,
                                 std::vector<float>& out) {
  Slot& s = *slots_.at(static_cast<std::size_t>(index));
  const std::size_t nn = static_cast<std::size_t>(grid_.size());
  const float weight = robot.weights ? (*robot.weights)[static_cast<std::size_t>(index)] : 0.0f;
  out.assign(nn, s.rule() ? 1.0f : 0.0f);
  if (weight == 0) return;
  if (!Ready(s)) return;
  sdk::MapContext ctx;
  ctx.world = &world;
  ctx.field = &field_;
  ctx.grid = &grid_;
  static const sdk::RobotAnchors kNoAnchors;
  if (!s.team()) {
    ctx.robot_index = robot.robot_index;
    ctx.anchors = robot.anchors ? robot.anchors : &kNoAnchors;
  }
  std::vector<sdk::Placement>& placements = s.team() ? s.team_placements : impl_->placements;
  if (s.is_stamp) {
    detail::PlaceStamps(faults_, s.name, *s.map, ctx, s.params, placements);
    if (placements.empty()) return;
  }
  if (s.rule()) {
    if (!RuleLayer(s, ctx, out.data())) return;
    for (float& v : out) v = EffectiveRule(weight, v);
  } else if (s.is_stamp) {
    std::fill(out.begin(), out.end(), weight * s.background);
    AddStamps(s, placements, weight, out.data());
  } else {
    if (s.is_static) {
      out = s.field;
    } else if (!detail::FillWholeField(faults_, s.name, *s.map, false, ctx, s.params,
                                       sdk::MapView{out.data(), &grid_})) {
      std::fill(out.begin(), out.end(), 0.0f);
      return;
    }
    for (float& v : out) v *= weight;
  }
}

void LoadBaseMaps(PluginHost& host, const StrategyConfig& config, HeatMapEngine& engine) {
  for (const std::string& name : host.Names(sdk::PluginKind::kBaseMap)) {
    sdk::Params params = host.ResolveParams(name, config.OverridesFor(name));
    engine.AddMap(name, host.Create<sdk::BaseMap>(name), std::move(params));
  }
}

}  // namespace pbs
