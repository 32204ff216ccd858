#include "pbs/core/heat_map.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "heat_map_internal.h"
#include "map_calls.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/plugin_host.h"

namespace pbs {

using heat::Prepared;

namespace {

// The passes are built with finite math, so a NaN or infinity from a plugin must never get in
// (tested on the bits: under -ffinite-math-only std::isfinite may fold to true); rules must stay
// in [0, 1] for the product to mean "how much is allowed".
bool Finite(float value) {
  return (std::bit_cast<std::uint32_t>(value) & 0x7F800000u) != 0x7F800000u;
}

bool IsValid(bool rule, float value) {
  if (!Finite(value)) return false;
  return !rule || (value >= 0.0f && value <= 1.0f);
}

std::string ParamsText(const sdk::Params& p) {
  std::string text;
  for (std::size_t i = 0; i < p.size(); ++i)
    text += (i ? ", " : "") + p.decls()[i].name + " = " + FormatNumber(p.values()[i]);
  return text.empty() ? "no parameters" : text;
}

// A plugin call of the precompute that failed: which call, and how. A fault when the map is
// added with a sink (SetFaults), a refusal (pbs::Error, Message()) otherwise.
struct PrepareFault {
  const char* call;
  std::string what;

  std::string Message(const std::string& name) const {
    return "base map '" + name + "': " + call + "() " + what;
  }
};

// A call into the map while precomputing: whatever it throws becomes a PrepareFault.
template <class F>
auto Call(const char* call, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    throw PrepareFault{call, DescribeCurrentException()};
  }
}

// The shape of a map, asked when it is added: a throw there is the map's refusal, named like a
// load error.
template <class F>
auto Ask(const std::string& name, const char* call, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    throw Error("base map '" + name + "': " + call + "() " + DescribeCurrentException());
  }
}

// What a base map is asked while precomputing, with the checks on what it answers.
struct MapToPrepare {
  const sdk::BaseMap& map;
  bool rule;
  const sdk::Params& params;

  void Check(float value, const char* call, const std::string& where) const {
    if (IsValid(rule, value)) return;
    throw PrepareFault{
        call, "returned " + FormatNumber(value) + where + ", " +
                  (Finite(value) ? "outside [0, 1], the range of a rule" : "not a finite number") +
                  " (" + ParamsText(params) + ")"};
  }
};

void PrepareStamps(const MapToPrepare& m, double radius, const sdk::GridSpec& grid, Prepared& p) {
  if (std::string why = detail::StampRadiusProblem(radius); !why.empty())
    throw PrepareFault{"StampRadius", std::move(why)};
  p.half = std::min(grid.StampHalfCells(radius), std::max(grid.cols, grid.rows));
  p.side = 2 * p.half + 1;
  p.variants = std::max(1, Call("StampVariants", [&] { return m.map.StampVariants(m.params); }));
  if (p.variants > 3600)
    throw PrepareFault{"StampVariants",
                       "returned " + std::to_string(p.variants) + ", more than 3600"};
  const std::size_t area = static_cast<std::size_t>(p.side) * static_cast<std::size_t>(p.side);
  p.stamps.assign(area * static_cast<std::size_t>(p.variants), 0.0f);
  const float shift = m.rule ? 0.0f : p.background;
  for (int v = 0; v < p.variants; ++v) {
    float* out = p.stamps.data() + area * static_cast<std::size_t>(v);
    for (int j = -p.half; j <= p.half; ++j)
      for (int i = -p.half; i <= p.half; ++i) {
        const double dx = i * grid.cell_m, dy = j * grid.cell_m;
        const float value =
            Call("StampValue", [&] { return m.map.StampValue(dx, dy, v, m.params); });
        if (!IsValid(m.rule, value))
          m.Check(value, "StampValue",
                  " at (" + FormatNumber(dx) + ", " + FormatNumber(dy) + ") of variant " +
                      std::to_string(v));
        *out++ = value - shift;
      }
  }
  heat::BuildWindowBounds(p);
}

void PrepareStaticField(const MapToPrepare& m, const sdk::GridSpec& grid, const sdk::Field& field,
                        Prepared& p) {
  p.field.assign(static_cast<std::size_t>(grid.size()), 0.0f);
  sdk::MapContext ctx;
  ctx.field = &field;
  ctx.grid = &grid;
  Call("FillField", [&] { m.map.FillField(ctx, m.params, sdk::MapView{p.field.data(), &grid}); });
  for (int i = 0; i < grid.size(); ++i) {
    const float value = p.field[static_cast<std::size_t>(i)];
    if (IsValid(m.rule, value)) continue;
    const sdk::Vec2 at = grid.CellCentre(i);
    m.Check(value, "FillField", " at (" + FormatNumber(at.x) + ", " + FormatNumber(at.y) + ")");
  }
}

// Everything `map` precomputes at `params`: its stamps (with their tile bounds) or its static
// field. Reads only its arguments, so it runs on any thread. Throws PrepareFault when the map
// throws or answers what the engine cannot use.
std::shared_ptr<const Prepared> PrepareMap(const sdk::BaseMap& map, sdk::MapKind kind,
                                           sdk::Params params, const sdk::GridSpec& grid,
                                           const sdk::Field& field) {
  try {
    auto p = std::make_shared<Prepared>();
    p->params = std::move(params);
    const MapToPrepare m{map, kind == sdk::MapKind::kRule, p->params};
    const double radius = Call("StampRadius", [&] { return map.StampRadius(p->params); });
    p->is_stamp = radius > 0;
    p->is_static = !p->is_stamp && Call("IsStatic", [&] { return map.IsStatic(); });
    p->background = Call("Background", [&] { return map.Background(p->params); });
    m.Check(p->background, "Background", "");
    if (p->is_stamp)
      PrepareStamps(m, radius, grid, *p);
    else if (p->is_static)
      PrepareStaticField(m, grid, field, *p);
    return p;
  } catch (const PrepareFault&) {
    throw;
  } catch (...) {  // what the engine itself could not do with the map's answers (memory)
    throw PrepareFault{"precompute", DescribeCurrentException()};
  }
}

// What is installed for a map whose precompute failed: its parameters, nothing to use.
std::shared_ptr<const Prepared> Failed(sdk::Params params) {
  auto p = std::make_shared<Prepared>();
  p->params = std::move(params);
  p->failed = true;
  return p;
}

}  // namespace

struct HeatMapEngine::Slot {
  std::string name;
  std::shared_ptr<const sdk::BaseMap> map;
  sdk::MapScope scope = sdk::MapScope::kTeam;
  sdk::MapKind kind = sdk::MapKind::kInfluence;
  std::shared_ptr<const Prepared> prep;
  std::uint64_t serial = 0;       // of the latest parameters asked for (see Background)
  std::vector<double> requested;  // their values
  // A precompute that failed when the map was added: reported in the next Compute().
  std::string pending_call, pending_what;

  // This tick.
  bool used = false;
  bool team_failed = false;  // this tick's team FillField() failed: the map sits the tick out
  std::vector<sdk::Placement> team_placements;
  std::vector<heat::Placed> team_placed;
  std::vector<float> team_field;
  heat::TileBounds team_bounds;

  bool rule() const { return kind == sdk::MapKind::kRule; }
  bool team() const { return scope == sdk::MapScope::kTeam; }
  bool stamp() const { return prep->is_stamp; }
  bool is_static() const { return prep->is_static; }
  bool failed() const { return prep->failed; }

  // The engine's only calls into a base map during a tick, contained (map_calls.h): false, with
  // a fault reported, when the call threw or gave what the engine cannot use (`out` empty).
  bool Placements(PluginFaults* faults, const sdk::MapContext& ctx,
                  std::vector<sdk::Placement>& out) const {
    return detail::PlaceStamps(faults, name, *map, ctx, prep->params, out);
  }
  bool FillField(PluginFaults* faults, const sdk::MapContext& ctx, const sdk::GridSpec& grid,
                 float* out) const {
    return detail::FillWholeField(faults, name, *map, rule(), ctx, prep->params,
                                  sdk::MapView{out, &grid});
  }
};

// The worker thread of SetParamsInBackground(): one job at a time, the newest request per map.
struct HeatMapEngine::Background {
  struct Job {
    int index;
    std::uint64_t serial;
    const Slot* slot;  // name, map and kind never change
    sdk::Params params;
  };
  struct Done {
    int index;
    std::uint64_t serial;
    std::shared_ptr<const Prepared> prep;
    std::string error;
  };
  std::mutex mutex;
  std::condition_variable wake, idle;
  std::vector<Job> queue;
  std::vector<Done> done;
  /// Precomputations a swap-in replaced, freed here rather than in the tick: the opponents'
  /// cone's 360 stamps are 5 MB, whose release cost the swapping tick about 1 ms.
  std::vector<std::shared_ptr<const Prepared>> retired;
  bool running = false;
  bool stop = false;
  std::thread thread;

  void Run(const sdk::GridSpec& grid, const sdk::Field& field, std::atomic<int>& count) {
    // A thread inherits its creator's policy: started by a real-time tick thread (a station's
    // --realtime), the 37 ms of a cone's stamps would hold its core against everything else.
    sched_param ordinary{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &ordinary);
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return stop || !queue.empty() || !retired.empty(); });
      if (stop) return;
      if (!retired.empty()) {
        std::vector<std::shared_ptr<const Prepared>> old;
        old.swap(retired);
        lock.unlock();
        old.clear();
        lock.lock();
        continue;
      }
      Job job = std::move(queue.front());
      queue.erase(queue.begin());
      running = true;
      lock.unlock();
      Done d{job.index, job.serial, nullptr, {}};
      try {
        d.prep = PrepareMap(*job.slot->map, job.slot->kind, job.params, grid, field);
        ++count;
      } catch (const PrepareFault& f) {
        d.error = f.Message(job.slot->name);
      }
      lock.lock();
      done.push_back(std::move(d));
      running = false;
      idle.notify_all();
    }
  }
};

struct HeatMapEngine::Impl {
  struct Cached {
    std::vector<float> key;
    std::vector<float> values;
    heat::TileBounds bounds;
    bool prepared = false;  // made for PrepareWeights: never dropped to bound the cache
  };
  // The robots of the last Compute(), copied.
  struct Robot {
    int robot_index = -1;
    MapWeights weights;
    sdk::RobotAnchors anchors;
  };
  static constexpr std::size_t kCacheEntries = 32;
  // Refused background precomputations whose messages are kept (recent_param_errors()).
  static constexpr std::size_t kMaxRecentErrors = 8;
  // Robots whose whole-map buffers are made with the maps: an MSL team's five (a sixth or more,
  // as in 11 v 11, on the first tick that has them).
  static constexpr std::size_t kReservedRobots = 5;

  Impl(const sdk::Field& f, const sdk::GridSpec& g, float tol)
      : field(f), grid(g), tolerance(tol), tiling(heat::Tiling::For(g, f)) {}

  sdk::Field field;
  sdk::GridSpec grid;
  float tolerance;
  heat::Tiling tiling;
  std::vector<std::unique_ptr<Slot>> slots;
  std::vector<int> static_influences, static_rules;
  std::vector<std::unique_ptr<Cached>> influence_cache, rule_cache;
  std::vector<MapWeights> prepared;  // PrepareWeights'
  int static_sums_made = 0;
  std::atomic<int> precompute_count{0};
  PluginFaults* faults = nullptr;  // where the tick's base-map faults go (SetFaults)
  std::uint64_t serial = 0;
  Background background;
  std::vector<std::string> recent_param_errors;  // the last kMaxRecentErrors, oldest first
  std::uint64_t param_error_count = 0;
  std::uint64_t param_errors_taken = 0;  // param_error_count at the last TakeParamErrors()

  sdk::World world;
  std::vector<Robot> robots;
  std::size_t count = 0;
  std::vector<TargetResult> targets;
  std::vector<int> composed_tiles;
  std::vector<std::uint8_t> whole_ready, whole_has_rules;
  std::vector<std::vector<float>> finals, robot_rules;

  heat::RobotPlan plan;
  std::vector<std::vector<sdk::Placement>> placement_pool;
  std::vector<std::vector<heat::Placed>> placed_pool;
  std::vector<std::vector<float>> field_pool;
  std::vector<heat::TileBounds> bound_pool;
  heat::TileScratch tiles;
  PositioningScratch positioning;
  std::vector<float> layer, key, row_max;

  std::size_t cells() const { return static_cast<std::size_t>(grid.size()); }
  sdk::MapContext TeamContext() const {
    sdk::MapContext ctx;
    ctx.world = &world;
    ctx.field = &field;
    ctx.grid = &grid;
    return ctx;
  }
  /// Puts `prep` in use for map `index`; returns the one it replaced.
  std::shared_ptr<const Prepared> Install(int index, std::shared_ptr<const Prepared> prep);
  void SwapInFinished();
  void ReportPending();
  Cached& CachedStatic(bool rule, const MapWeights& w);
  Cached& StaticInfluenceSum(const MapWeights& w);
  Cached* StaticRuleProduct(const MapWeights& w);
  void MakePrepared();
  void Reserve();
  void ReserveRobots(std::size_t n);
  static void Bound(std::vector<std::unique_ptr<Cached>>& cache);
  void TeamWork();
  bool BuildPlan(std::size_t k, bool with_bounds);
  void RobotTerm(const Slot& s, float weight, const sdk::MapContext& ctx, std::size_t& pool,
                 bool with_bounds, bool rule);
  void ComposeWhole(std::size_t k, bool plan_built = false);
};

std::shared_ptr<const Prepared> HeatMapEngine::Impl::Install(int index,
                                                             std::shared_ptr<const Prepared> prep) {
  Slot& s = *slots[static_cast<std::size_t>(index)];
  const bool was_static = s.prep && s.prep->is_static;
  std::shared_ptr<const Prepared> old = std::exchange(s.prep, std::move(prep));
  if (was_static != s.prep->is_static) {
    auto& list = s.rule() ? static_rules : static_influences;
    if (s.prep->is_static) {
      list.push_back(index);
      std::sort(list.begin(), list.end());
    } else {
      list.erase(std::remove(list.begin(), list.end(), index), list.end());
    }
  }
  if (was_static || s.prep->is_static) {
    influence_cache.clear();
    rule_cache.clear();
    MakePrepared();
  }
  return old;
}

// Scratch as large as a tick may need, made (and its pages touched) when a map is added, not
// in a tick: the first tick that needs a new buffer would otherwise fault in its pages one by
// one, which costs several hundred microseconds on a virtual machine.
void HeatMapEngine::Impl::Reserve() {
  // One pool entry per robot map at most; a tick's terms point into them.
  placement_pool.resize(slots.size());
  placed_pool.resize(slots.size());
  bound_pool.resize(slots.size());
  field_pool.resize(slots.size());
  // A robot's terms take pool entries in turn, so any entry up to the number of robot maps may
  // hold a field.
  std::size_t robot_maps = 0;
  bool robot_fields = false;
  for (const auto& slot : slots)
    if (!slot->team()) {
      ++robot_maps;
      robot_fields = robot_fields || !slot->stamp();
    }
  if (robot_fields)
    for (std::size_t i = 0; i < robot_maps; ++i) field_pool[i].resize(cells());
  // Tiles are composed at most once each, in stretches that may overshoot by one stretch.
  tiles.values.resize(std::max(tiles.values.size(), 2 * cells()));
  tiles.q.resize(std::max(tiles.q.size(), 2 * cells()));
  tiles.layer.resize(std::max(tiles.layer.size(), cells()));
  layer.resize(std::max(layer.size(), cells()));
  row_max.resize(static_cast<std::size_t>(grid.rows));
  ReserveRobots(kReservedRobots);
}

// The same for robots' whole maps, when Compute() first sees `n` robots.
void HeatMapEngine::Impl::ReserveRobots(std::size_t n) {
  const std::size_t had = robots.size();
  if (had >= n) return;
  robots.resize(n);
  finals.resize(n);
  robot_rules.resize(n);
  for (std::size_t k = had; k < n; ++k) {
    finals[k].resize(cells());
    robot_rules[k].resize(cells());
  }
}

void HeatMapEngine::Impl::MakePrepared() {
  for (const MapWeights& w : prepared) {
    StaticInfluenceSum(w).prepared = true;
    if (Cached* rules = StaticRuleProduct(w)) rules->prepared = true;
  }
}

// Drops the sums no PrepareWeights asked for once there are kCacheEntries of them (between
// ticks only, so a tick's pointers stay valid).
void HeatMapEngine::Impl::Bound(std::vector<std::unique_ptr<Cached>>& cache) {
  const auto others = std::count_if(cache.begin(), cache.end(),
                                    [](const std::unique_ptr<Cached>& c) { return !c->prepared; });
  if (static_cast<std::size_t>(others) < kCacheEntries) return;
  std::erase_if(cache, [](const std::unique_ptr<Cached>& c) { return !c->prepared; });
}

void HeatMapEngine::Impl::SwapInFinished() {
  std::vector<Background::Done> done;
  {
    std::lock_guard lock(background.mutex);
    if (background.done.empty()) return;
    done.swap(background.done);
  }
  std::vector<std::shared_ptr<const Prepared>> old;
  for (Background::Done& d : done) {
    Slot& s = *slots[static_cast<std::size_t>(d.index)];
    if (!d.error.empty()) {
      ++param_error_count;
      recent_param_errors.push_back(std::move(d.error));
      if (recent_param_errors.size() > kMaxRecentErrors)
        recent_param_errors.erase(recent_param_errors.begin());
      if (d.serial == s.serial) s.requested = s.prep->params.values();
      continue;
    }
    // A superseded one is freed with the replaced ones, on the worker too.
    old.push_back(d.serial == s.serial ? Install(d.index, std::move(d.prep)) : std::move(d.prep));
  }
  if (old.empty()) return;
  {
    std::lock_guard lock(background.mutex);
    for (auto& p : old) background.retired.push_back(std::move(p));
  }
  background.wake.notify_all();
}

// The faults of precomputes that failed when their maps were added, in the tick's list.
void HeatMapEngine::Impl::ReportPending() {
  for (const auto& slot : slots) {
    Slot& s = *slot;
    if (s.pending_call.empty()) continue;
    const std::string call = std::move(s.pending_call), what = std::move(s.pending_what);
    s.pending_call.clear();
    s.pending_what.clear();
    ReportFault(faults, s.name, call, what);
  }
}

HeatMapEngine::HeatMapEngine(const sdk::Field& field, double cell_m, double target_tolerance)
    : field_(field), tolerance_(static_cast<float>(target_tolerance)) {
  if (!sdk::GridSpec::Fits(field, cell_m))
    throw Error("grid.cell_m " + FormatNumber(cell_m) + " m does not divide the field plus its " +
                "border (" + FormatNumber(field.length_m + 2 * field.border_m) + " x " +
                FormatNumber(field.width_m + 2 * field.border_m) + " m) into whole cells");
  if (!(target_tolerance >= 0))
    throw Error("grid.target_tolerance " + FormatNumber(target_tolerance) + " must be >= 0");
  grid_ = sdk::GridSpec::ForField(field, cell_m);
  impl_ = std::make_unique<Impl>(field_, grid_, tolerance_);
}

HeatMapEngine::~HeatMapEngine() {
  Background& b = impl_->background;
  if (!b.thread.joinable()) return;
  {
    std::lock_guard lock(b.mutex);
    b.stop = true;
    b.queue.clear();
  }
  b.wake.notify_all();
  b.thread.join();
}

int HeatMapEngine::AddMap(std::string name, std::shared_ptr<const sdk::BaseMap> map,
                          sdk::Params params) {
  if (IndexOf(name) >= 0) throw Error("base map '" + name + "' added twice");
  Impl& m = *impl_;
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
  slot->map = std::move(map);
  slot->requested = params.values();
  const int index = static_cast<int>(m.slots.size());
  std::shared_ptr<const Prepared> prep;
  try {
    prep = PrepareMap(*slot->map, slot->kind, params, grid_, field_);
  } catch (const PrepareFault& f) {
    // Contained: the map is there, left out until its parameters change; the first tick says so.
    if (!m.faults) throw PluginError(f.Message(slot->name));
    slot->pending_call = f.call;
    slot->pending_what = f.what;
    prep = Failed(std::move(params));
  }
  ++m.precompute_count;
  m.slots.push_back(std::move(slot));
  m.Install(index, std::move(prep));
  m.Reserve();
  return index;
}

void HeatMapEngine::SetFaults(PluginFaults* faults) {
  impl_->faults = faults;
}

int HeatMapEngine::map_count() const {
  return static_cast<int>(impl_->slots.size());
}

int HeatMapEngine::IndexOf(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->slots.size(); ++i)
    if (impl_->slots[i]->name == name) return static_cast<int>(i);
  return -1;
}

const std::string& HeatMapEngine::name(int index) const {
  return impl_->slots.at(static_cast<std::size_t>(index))->name;
}
const sdk::BaseMap& HeatMapEngine::map(int index) const {
  return *impl_->slots.at(static_cast<std::size_t>(index))->map;
}
const sdk::Params& HeatMapEngine::params(int index) const {
  return impl_->slots.at(static_cast<std::size_t>(index))->prep->params;
}

int HeatMapEngine::precompute_count() const {
  return impl_->precompute_count.load();
}

int HeatMapEngine::static_sums_made() const {
  return impl_->static_sums_made;
}

void HeatMapEngine::SetParams(int index, sdk::Params params) {
  Impl& m = *impl_;
  Slot& s = *m.slots.at(static_cast<std::size_t>(index));
  m.SwapInFinished();
  if (params.values() == s.prep->params.values()) {  // what is precomputed is still right
    if (s.requested != s.prep->params.values()) {    // drop a background request
      s.serial = ++m.serial;
      s.requested = s.prep->params.values();
    }
    return;
  }
  std::shared_ptr<const Prepared> prep;
  try {
    prep = PrepareMap(*s.map, s.kind, std::move(params), grid_, field_);
  } catch (const PrepareFault& f) {
    throw Error(f.Message(s.name));
  }
  ++m.precompute_count;
  s.serial = ++m.serial;  // a background result still to come is stale now
  s.requested = prep->params.values();
  m.Install(index, std::move(prep));
}

void HeatMapEngine::SetParamsInBackground(int index, sdk::Params params) {
  Impl& m = *impl_;
  Slot& s = *m.slots.at(static_cast<std::size_t>(index));
  if (params.values() == s.requested) return;
  s.requested = params.values();
  s.serial = ++m.serial;
  Background& b = m.background;
  {
    std::lock_guard lock(b.mutex);
    std::erase_if(b.queue, [index](const Background::Job& j) { return j.index == index; });
    b.queue.push_back({index, s.serial, &s, std::move(params)});
    if (!b.thread.joinable())
      b.thread =
          std::thread([this] { impl_->background.Run(grid_, field_, impl_->precompute_count); });
  }
  b.wake.notify_all();
}

bool HeatMapEngine::params_pending() const {
  Background& b = impl_->background;
  std::lock_guard lock(b.mutex);
  return !b.queue.empty() || b.running || !b.done.empty();
}

void HeatMapEngine::WaitForParams() {
  Background& b = impl_->background;
  {
    std::unique_lock lock(b.mutex);
    b.idle.wait(lock, [&] { return b.queue.empty() && !b.running; });
  }
  impl_->SwapInFinished();
}

void HeatMapEngine::SwapInParams() {
  impl_->SwapInFinished();
}

const std::vector<double>& HeatMapEngine::requested_params(int index) const {
  return impl_->slots.at(static_cast<std::size_t>(index))->requested;
}

std::uint64_t HeatMapEngine::param_error_count() const {
  return impl_->param_error_count;
}

const std::vector<std::string>& HeatMapEngine::recent_param_errors() const {
  return impl_->recent_param_errors;
}

std::vector<std::string> HeatMapEngine::TakeParamErrors() {
  Impl& m = *impl_;
  m.SwapInFinished();
  const auto& recent = m.recent_param_errors;
  const auto fresh = static_cast<std::ptrdiff_t>(
      std::min<std::uint64_t>(m.param_error_count - m.param_errors_taken, recent.size()));
  m.param_errors_taken = m.param_error_count;
  return {recent.end() - fresh, recent.end()};
}

MapWeights HeatMapEngine::MakeWeights(const std::vector<WeightEntry>& entries,
                                      const std::string& file) const {
  MapWeights w(std::vector<float>(impl_->slots.size(), 0.0f));
  for (const WeightEntry& e : entries) {
    const int index = IndexOf(e.map);
    if (index < 0) {
      std::vector<std::string> names;
      for (const auto& s : impl_->slots) names.push_back(s->name);
      JsonFail(file, e.pointer, "no base map '" + e.map + "'" + DidYouMean(e.map, names));
    }
    if (!(e.weight >= 0 && e.weight <= 1))
      JsonFail(file, e.pointer,
               "weight " + FormatNumber(e.weight) + " of '" + e.map + "' is out of [0, 1]");
    w.Set(static_cast<std::size_t>(index), static_cast<float>(e.weight));
  }
  return w;
}

// The weighted sum of the static influences, or product of the static rules, for the weights
// `w`: looked up by the weights of those maps, made and cached by PrepareWeights or else on the
// first tick that uses them.
HeatMapEngine::Impl::Cached& HeatMapEngine::Impl::CachedStatic(bool rule, const MapWeights& w) {
  const std::vector<int>& indices = rule ? static_rules : static_influences;
  auto& cache = rule ? rule_cache : influence_cache;
  key.clear();
  for (int i : indices) key.push_back(w[static_cast<std::size_t>(i)]);
  for (const auto& c : cache)
    if (c->key == key) return *c;
  ++static_sums_made;
  auto c = std::make_unique<Cached>();
  c->key = key;
  c->values.assign(cells(), rule ? 1.0f : 0.0f);
  float* dst = c->values.data();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const float weight = c->key[k];
    if (weight == 0) continue;
    const float* src = slots[static_cast<std::size_t>(indices[k])]->prep->field.data();
    if (rule) {
      for (int i = 0, n = grid.size(); i < n; ++i) dst[i] *= heat::EffectiveRule(weight, src[i]);
    } else {
      for (int i = 0, n = grid.size(); i < n; ++i) dst[i] += weight * src[i];
    }
  }
  heat::FieldTileBounds(c->values.data(), tiling, c->bounds);
  cache.push_back(std::move(c));
  return *cache.back();
}

HeatMapEngine::Impl::Cached& HeatMapEngine::Impl::StaticInfluenceSum(const MapWeights& w) {
  return CachedStatic(false, w);
}

HeatMapEngine::Impl::Cached* HeatMapEngine::Impl::StaticRuleProduct(const MapWeights& w) {
  for (int i : static_rules)
    if (w[static_cast<std::size_t>(i)] > 0) return &CachedStatic(true, w);
  return nullptr;  // no static rule applies
}

// Which maps any robot uses, and the team maps' placements or fields for this tick.
void HeatMapEngine::Impl::TeamWork() {
  const sdk::MapContext ctx = TeamContext();
  for (std::size_t i = 0; i < slots.size(); ++i) {
    Slot& s = *slots[i];
    s.used = false;
    s.team_failed = false;
    s.team_placements.clear();
    for (std::size_t k = 0; k < count; ++k)
      if (robots[k].weights[i] != 0) s.used = true;
    if (!s.used || s.failed() || !s.team() || s.is_static()) continue;
    if (s.stamp()) {
      s.Placements(faults, ctx, s.team_placements);  // none on a fault
      heat::Resolve(*s.prep, s.team_placements, grid, s.team_placed);
      heat::StampTileBounds(*s.prep, s.rule(), s.team_placed, tiling, s.team_bounds);
    } else {
      s.team_field.resize(cells());
      s.team_failed = !s.FillField(faults, ctx, grid, s.team_field.data());
      if (!s.team_failed) heat::FieldTileBounds(s.team_field.data(), tiling, s.team_bounds);
    }
  }
}

// One robot-scope term of robot `ctx.robot_index`: its placements or field into the next pool
// entry; nothing when a stamp map places nothing.
void HeatMapEngine::Impl::RobotTerm(const Slot& s, float weight, const sdk::MapContext& ctx,
                                    std::size_t& pool, bool with_bounds, bool rule) {
  heat::Term term{s.prep.get(), weight, nullptr, nullptr, &bound_pool[pool]};
  if (s.stamp()) {
    std::vector<sdk::Placement>& placements = placement_pool[pool];
    if (!s.Placements(faults, ctx, placements) || placements.empty()) return;
    heat::Resolve(*s.prep, placements, grid, placed_pool[pool]);
    term.placed = &placed_pool[pool];
    // A rule's bounds are a layer per tile; an influence's are added placement by placement.
    if (!rule) {
      term.bounds = nullptr;
      plan.offset += weight * s.prep->background;
    } else if (with_bounds) {
      heat::StampTileBounds(*s.prep, rule, placed_pool[pool], tiling, bound_pool[pool]);
    }
  } else {
    std::vector<float>& values = field_pool[pool];
    values.resize(cells());
    if (!s.FillField(faults, ctx, grid, values.data())) return;  // the map sits this robot out
    if (with_bounds) heat::FieldTileBounds(values.data(), tiling, bound_pool[pool]);
    term.field = values.data();
  }
  (rule ? plan.rules : plan.influences).push_back(term);
  ++pool;
}

// Robot k's terms in composition order: the static sum, the team influences, the robot
// influences; the static rule product, then every other rule in map order. False when the tile
// search cannot bound the map (a rule weight outside [0, 1]).
bool HeatMapEngine::Impl::BuildPlan(std::size_t k, bool with_bounds) {
  const Robot& in = robots[k];
  const MapWeights& w = in.weights;
  plan.influences.clear();
  plan.rules.clear();
  plan.offset = 0;
  const Cached& sum = StaticInfluenceSum(w);
  plan.static_sum = sum.values.data();
  plan.static_sum_bounds = &sum.bounds;
  const Cached* rules = StaticRuleProduct(w);
  plan.static_rules = rules ? rules->values.data() : nullptr;
  plan.static_rule_bounds = rules ? &rules->bounds : nullptr;
  bool bounded = true;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Slot& s = *slots[i];
    const float weight = w[i];
    if (weight == 0 || s.rule() || !s.team() || s.is_static() || s.failed() || s.team_failed)
      continue;
    if (s.stamp() && s.team_placements.empty()) continue;
    plan.influences.push_back({s.prep.get(), weight, s.stamp() ? &s.team_placed : nullptr,
                               s.stamp() ? nullptr : s.team_field.data(), &s.team_bounds});
    if (s.stamp()) plan.offset += weight * s.prep->background;
  }
  sdk::MapContext ctx = TeamContext();
  ctx.robot_index = in.robot_index;
  ctx.anchors = &in.anchors;
  std::size_t pool = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Slot& s = *slots[i];
    if (w[i] != 0 && !s.rule() && !s.team() && !s.failed())
      RobotTerm(s, w[i], ctx, pool, with_bounds, false);
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Slot& s = *slots[i];
    const float weight = w[i];
    if (weight == 0 || !s.rule() || s.failed()) continue;
    bounded = bounded && weight >= 0 && weight <= 1;
    if (s.is_static()) continue;
    if (!s.team()) {
      RobotTerm(s, weight, ctx, pool, with_bounds, true);
    } else if (s.stamp() ? !s.team_placements.empty() : !s.team_failed) {
      plan.rules.push_back({s.prep.get(), weight, s.stamp() ? &s.team_placed : nullptr,
                            s.stamp() ? nullptr : s.team_field.data(), &s.team_bounds});
    }
  }
  return bounded;
}

void HeatMapEngine::Impl::ComposeWhole(std::size_t k, bool plan_built) {
  if (!plan_built) BuildPlan(k, false);
  finals[k].resize(cells());
  const bool has_rules = plan.has_rules();
  if (has_rules) robot_rules[k].resize(cells());
  row_max.resize(static_cast<std::size_t>(grid.rows));
  heat::ComposeRect(plan, grid, heat::Rect{0, 0, grid.cols - 1, grid.rows - 1}, finals[k].data(),
                    has_rules ? robot_rules[k].data() : nullptr, grid.cols, layer, row_max.data());
  whole_has_rules[k] = has_rules;
  whole_ready[k] = 1;
}

void HeatMapEngine::PrepareWeights(std::span<const MapWeights> weights) {
  Impl& m = *impl_;
  m.prepared.assign(weights.begin(), weights.end());
  for (auto* cache : {&m.influence_cache, &m.rule_cache})
    for (auto& c : *cache) c->prepared = false;
  m.MakePrepared();
}

void HeatMapEngine::Compute(const sdk::World& world, std::span<const RobotMapInput> robots) {
  Impl& m = *impl_;
  for (const RobotMapInput& r : robots)
    if (r.robot_index < 0 || r.robot_index >= static_cast<int>(world.team.size()))
      throw Error("heat maps: robot index " + std::to_string(r.robot_index) +
                  " is not in the team (" + std::to_string(world.team.size()) + " robots)");
  m.SwapInFinished();
  m.ReportPending();
  Impl::Bound(m.influence_cache);
  Impl::Bound(m.rule_cache);
  m.world = world;
  m.count = robots.size();
  m.ReserveRobots(m.count);
  static const MapWeights kNoWeights;
  static const sdk::RobotAnchors kNoAnchors;
  for (std::size_t k = 0; k < m.count; ++k) {
    m.robots[k].robot_index = robots[k].robot_index;
    m.robots[k].weights = robots[k].weights ? *robots[k].weights : kNoWeights;
    m.robots[k].anchors = robots[k].anchors ? *robots[k].anchors : kNoAnchors;
  }
  m.targets.assign(m.count, TargetResult{});
  m.composed_tiles.assign(m.count, 0);
  m.whole_ready.assign(m.count, 0);
  m.whole_has_rules.assign(m.count, 0);
  m.TeamWork();
  for (std::size_t k = 0; k < m.count; ++k) {
    const sdk::Vec2 self =
        m.world.team[static_cast<std::size_t>(m.robots[k].robot_index)].pose.position();
    // The tile search, or the whole map when the bounds cannot help (see FindTargetByTiles).
    const bool bounded = m.BuildPlan(k, true);
    if (bounded) {
      if (auto found = heat::FindTargetByTiles(m.plan, grid_, m.tiling, tolerance_, self, m.tiles,
                                               m.positioning)) {
        m.targets[k] = *found;
        m.composed_tiles[k] = m.tiles.composed;
        continue;
      }
    }
    m.ComposeWhole(k, true);
    m.targets[k] =
        FindTarget(m.finals[k].data(), m.whole_has_rules[k] ? m.robot_rules[k].data() : nullptr,
                   grid_, tolerance_, self, m.positioning, m.row_max.data());
  }
}

const float* HeatMapEngine::final_map(int k) const {
  Impl& m = *impl_;
  const std::size_t i = static_cast<std::size_t>(k);
  if (k < 0 || i >= m.count) throw std::out_of_range("heat maps: no robot " + std::to_string(k));
  if (!m.whole_ready[i]) m.ComposeWhole(i);
  return m.finals[i].data();
}

const float* HeatMapEngine::rules(int k) const {
  final_map(k);
  const std::size_t i = static_cast<std::size_t>(k);
  return impl_->whole_has_rules[i] ? impl_->robot_rules[i].data() : nullptr;
}

const TargetResult& HeatMapEngine::target(int k) const {
  if (k < 0 || static_cast<std::size_t>(k) >= impl_->count)
    throw std::out_of_range("heat maps: no robot " + std::to_string(k));
  return impl_->targets[static_cast<std::size_t>(k)];
}

int HeatMapEngine::composed_tiles(int k) const {
  return impl_->composed_tiles.at(static_cast<std::size_t>(k));
}

int HeatMapEngine::robot_count() const {
  return static_cast<int>(impl_->count);
}

int HeatMapEngine::tile_count() const {
  return impl_->tiling.count();
}

void HeatMapEngine::Contribution(const sdk::World& world, const RobotMapInput& robot, int index,
                                 std::vector<float>& out) {
  Impl& m = *impl_;
  m.SwapInFinished();
  const Slot& s = *m.slots.at(static_cast<std::size_t>(index));
  const Prepared& p = *s.prep;
  const float weight = robot.weights ? (*robot.weights)[static_cast<std::size_t>(index)] : 0.0f;
  const float neutral = s.rule() ? 1.0f : 0.0f;
  out.assign(m.cells(), neutral);
  if (weight == 0 || s.failed()) return;
  sdk::MapContext ctx;
  ctx.world = &world;
  ctx.field = &field_;
  ctx.grid = &grid_;
  static const sdk::RobotAnchors kNoAnchors;
  if (!s.team()) {
    ctx.robot_index = robot.robot_index;
    ctx.anchors = robot.anchors ? robot.anchors : &kNoAnchors;
  }
  std::vector<sdk::Placement> placements;
  std::vector<heat::Placed> placed;
  if (p.is_stamp) {
    if (!s.Placements(m.faults, ctx, placements) || placements.empty()) return;
    heat::Resolve(p, placements, grid_, placed);
  } else if (!p.is_static && !s.FillField(m.faults, ctx, grid_, out.data())) {
    std::fill(out.begin(), out.end(), neutral);  // a failed map contributes nothing
    return;
  }
  const heat::Rect all{0, 0, grid_.cols - 1, grid_.rows - 1};
  if (s.rule()) {
    if (p.is_static)
      out = p.field;
    else if (p.is_stamp)
      heat::StampLayerRect(p, placed, all, out.data(), grid_.cols);
    for (float& v : out) v = heat::EffectiveRule(weight, v);
  } else if (p.is_stamp) {
    std::fill(out.begin(), out.end(), weight * p.background);
    heat::AddStampsRect(p, placed, weight, all, out.data(), grid_.cols);
  } else {
    if (p.is_static) out = p.field;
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
