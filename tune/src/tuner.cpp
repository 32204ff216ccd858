#include "pbs/tune/tuner.h"

#include <algorithm>
#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <random>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/png.h"
#include "pbs/core/text_file.h"
#include "pbs/sim/opponents.h"

namespace pbs::tune {

namespace fs = std::filesystem;

namespace {

constexpr int kCheckpointVersion = 1;

// pagmo's cmaes asks for one fitness at a time, but draws a generation's candidates all at once
// before it asks for any: the tuner runs the generation first on a copy of the algorithm in
// kRecord mode (every fitness 0) to learn the candidates, plays all their matches in parallel,
// then runs the real generation in kLookup mode, which answers from the results.
struct Context {
  enum class Mode { kRecord, kLookup } mode = Mode::kRecord;
  std::vector<pagmo::vector_double> recorded;
  std::map<pagmo::vector_double, double> results;
  std::size_t misses = 0;
};

struct TuneProblem {
  std::shared_ptr<Context> context;
  std::size_t dimension = 1;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (!context) return {0.0};
    if (context->mode == Context::Mode::kRecord) {
      context->recorded.push_back(x);
      return {0.0};
    }
    const auto it = context->results.find(x);
    if (it == context->results.end()) {
      ++context->misses;
      return {0.0};
    }
    return {it->second};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  std::string get_name() const { return "pbs tune"; }
};

struct PanelEntry {
  std::string name;
  sim::OpponentKind kind = sim::OpponentKind::kBallChaser;
  std::string id;
  std::vector<double> values;
};

std::uint64_t Mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string Duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  std::ostringstream o;
  if (t >= 3600)
    o << t / 3600 << " h " << (t % 3600) / 60 << " min";
  else if (t >= 60)
    o << t / 60 << " min " << t % 60 << " s";
  else
    o << t << " s";
  return o.str();
}

std::string SaveAlgorithm(const pagmo::algorithm& algo) {
  std::ostringstream s;
  {
    boost::archive::text_oarchive oa(s);
    oa << algo;
  }
  return s.str();
}

pagmo::algorithm LoadAlgorithm(const std::string& text) {
  pagmo::algorithm algo;
  std::istringstream s(text);
  boost::archive::text_iarchive ia(s);
  ia >> algo;
  return algo;
}

// --- the report's picture ----------------------------------------------------------------

struct Canvas {
  int w, h;
  std::vector<std::uint8_t> rgb;
  Canvas(int width, int height) : w(width), h(height), rgb(width * height * 3, 255) {}
  void Dot(int x, int y, std::array<std::uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::copy(c.begin(), c.end(), rgb.begin() + (static_cast<std::size_t>(y) * w + x) * 3);
  }
  void Line(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (;;) {
      Dot(x0, y0, c);
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) err += dy, x0 += sx;
      if (e2 <= dx) err += dx, y0 += sy;
    }
  }
  void Rect(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    Line(x0, y0, x1, y0, c), Line(x1, y0, x1, y1, c), Line(x1, y1, x0, y1, c),
        Line(x0, y1, x0, y0, c);
  }
  void Fill(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) Dot(x, y, c);
  }
};

/// Top: each generation's candidate fitness (grey: min to max, blue: mean +- one standard
/// deviation) and the incumbent's after it (red), as goal difference per match (-fitness). Bottom:
/// each parameter of the incumbent in its unit box, one coloured line per parameter.
std::string ReportPng(const TuningSpec& spec, const std::vector<GenerationRecord>& gens) {
  const int W = 900, H = 640, L = 40, R = W - 20, T1 = 20, B1 = 300, T2 = 330, B2 = H - 20;
  Canvas c(W, H);
  c.Rect(L, T1, R, B1, {0, 0, 0});
  c.Rect(L, T2, R, B2, {0, 0, 0});
  if (gens.empty()) return EncodePngRgb(W, H, c.rgb);
  double lo = 0, hi = 0;
  for (const GenerationRecord& g : gens) {
    for (double f : g.fitness) lo = std::min(lo, -f), hi = std::max(hi, -f);
    lo = std::min(lo, -g.best_fitness), hi = std::max(hi, -g.best_fitness);
  }
  if (hi - lo < 1e-9) hi = lo + 1;
  const int n = static_cast<int>(gens.size());
  const auto gx = [&](int i) { return n == 1 ? (L + R) / 2 : L + 10 + i * (R - L - 20) / (n - 1); };
  const auto fy = [&](double v) {
    return B1 - 5 - static_cast<int>(std::lround((v - lo) / (hi - lo) * (B1 - T1 - 10)));
  };
  c.Line(L, fy(0), R, fy(0), {200, 200, 200});  // goal difference 0
  int px = -1, py = -1;
  for (int i = 0; i < n; ++i) {
    const GenerationRecord& g = gens[i];
    std::vector<double> v;
    for (double f : g.fitness) v.push_back(-f);
    if (!v.empty()) {
      const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
      const Interval m = MeanInterval(v);
      c.Line(gx(i), fy(*mn), gx(i), fy(*mx), {150, 150, 150});
      c.Fill(gx(i) - 3, fy(m.mean - m.sd), gx(i) + 3, fy(m.mean + m.sd), {90, 140, 230});
    }
    const int x = gx(i), y = fy(-g.best_fitness);
    c.Fill(x - 2, y - 2, x + 2, y + 2, {220, 30, 30});
    if (px >= 0) c.Line(px, py, x, y, {220, 30, 30});
    px = x, py = y;
  }
  const std::size_t p = spec.params.size();
  for (std::size_t j = 0; j < p; ++j) {
    // Hues around the colour wheel, one per parameter.
    const double h = 6.0 * static_cast<double>(j) / static_cast<double>(p);
    const double f = h - std::floor(h);
    const std::uint8_t up = static_cast<std::uint8_t>(200 * f),
                       down = static_cast<std::uint8_t>(200 * (1 - f));
    static constexpr std::uint8_t kOn = 200;
    const std::array<std::array<std::uint8_t, 3>, 6> wheel = {
        {{kOn, up, 0}, {down, kOn, 0}, {0, kOn, up}, {0, down, kOn}, {up, 0, kOn}, {kOn, 0, down}}};
    const std::array<std::uint8_t, 3> colour = wheel[static_cast<int>(h) % 6];
    int qx = -1, qy = -1;
    for (int i = 0; i < n; ++i) {
      const std::vector<double> u = spec.ToUnit(gens[i].incumbent);
      const int x = gx(i), y = B2 - 5 - static_cast<int>(std::lround(u[j] * (B2 - T2 - 10)));
      if (qx >= 0) c.Line(qx, qy, x, y, colour);
      c.Dot(x, y, colour);
      qx = x, qy = y;
    }
  }
  return EncodePngRgb(W, H, c.rgb);
}

Json IntervalJson(const Interval& i) {
  return {{"n", i.n}, {"mean", i.mean}, {"sd", i.sd}, {"ci95", {i.low, i.high}}};
}

Json SeriesJson(const std::vector<MatchResult>& r) {
  int w = 0, d = 0, l = 0, gf = 0, ga = 0;
  std::vector<double> gd;
  for (const MatchResult& m : r) {
    w += m.goals_for > m.goals_against;
    d += m.goals_for == m.goals_against;
    l += m.goals_for < m.goals_against;
    gf += m.goals_for;
    ga += m.goals_against;
    gd.push_back(m.GoalDifference());
  }
  return {{"matches", r.size()},
          {"won", w},
          {"drawn", d},
          {"lost", l},
          {"goals_for", gf},
          {"goals_against", ga},
          {"goal_difference", IntervalJson(MeanInterval(gd))}};
}

}  // namespace

Interval MeanInterval(const std::vector<double>& x) {
  Interval r;
  r.n = static_cast<int>(x.size());
  if (x.empty()) return r;
  for (double v : x) r.mean += v;
  r.mean /= r.n;
  double ss = 0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.sd = r.n > 1 ? std::sqrt(ss / (r.n - 1)) : 0;
  const double half = r.n > 1 ? 1.96 * r.sd / std::sqrt(static_cast<double>(r.n)) : 0;
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

std::uint32_t SearchSeed(std::uint32_t seed, int generation, int opponent, int k,
                         std::uint32_t validation_seed) {
  const std::uint64_t h =
      Mix(Mix(Mix(seed) ^ static_cast<std::uint64_t>(generation)) ^
          (static_cast<std::uint64_t>(opponent) << 32 | static_cast<std::uint32_t>(k)));
  const std::uint32_t span = std::max<std::uint32_t>(validation_seed, 2) - 1;
  return 1 + static_cast<std::uint32_t>(h % span);  // 1 .. validation_seed - 1
}

Json GenerationRecordToJson(const GenerationRecord& g) {
  const Interval f = MeanInterval(g.fitness);
  return {{"generation", g.generation},
          {"matches_total", g.matches_total},
          {"fitness", g.fitness},
          {"fitness_mean", f.mean},
          {"fitness_sd", f.sd},
          {"incumbent_fitness", g.incumbent_fitness},
          {"incumbent_replaced", g.incumbent_replaced},
          {"best_fitness", g.best_fitness},
          {"challenger_fitness", g.challenger_fitness ? Json(*g.challenger_fitness) : Json()},
          {"next_challenger", g.challenger},
          {"incumbent", g.incumbent},
          {"wall_s", g.wall_s},
          {"cpu_s", g.cpu_s}};
}

namespace {

GenerationRecord GenerationRecordFromJson(const Json& j) {
  GenerationRecord g;
  g.generation = j.at("generation").get<int>();
  g.matches_total = j.at("matches_total").get<long>();
  g.fitness = j.at("fitness").get<std::vector<double>>();
  g.incumbent_fitness = j.at("incumbent_fitness").get<double>();
  g.incumbent_replaced = j.at("incumbent_replaced").get<bool>();
  g.best_fitness = j.at("best_fitness").get<double>();
  if (!j.at("challenger_fitness").is_null())
    g.challenger_fitness = j.at("challenger_fitness").get<double>();
  g.challenger = j.at("next_challenger").get<std::string>();
  g.incumbent = j.at("incumbent").get<std::vector<double>>();
  g.wall_s = j.at("wall_s").get<double>();
  g.cpu_s = j.at("cpu_s").get<double>();
  return g;
}

}  // namespace

TuneResult RunTuner(const TuningSpec& spec, const StrategyConfig& start, const TuneOptions& o,
                    Runner& runner, const std::atomic<bool>& stop, std::ostream& log) {
  const fs::path out = o.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(o.out_dir + ": cannot create the folder: " + ec.message());
  const fs::path checkpoint_path = out / "checkpoint.json";
  const std::size_t n = spec.params.size();
  std::vector<std::string> names;
  for (const TunedParam& p : spec.params) names.push_back(p.Name());
  CandidateWriter writer(spec, start);

  auto context = std::make_shared<Context>();
  pagmo::problem problem{TuneProblem{context, n}};
  int lambda = o.population > 0
                   ? o.population
                   : std::max(5, 4 + static_cast<int>(std::floor(3 * std::log(double(n)))));
  if (lambda < 5) throw Error("--population: pagmo's CMA-ES needs at least 5 candidates");

  pagmo::algorithm algo;
  pagmo::population pop{problem};
  TuneResult result;
  std::vector<double> incumbent = writer.Written(spec.StartValues());
  std::string incumbent_id = "start";
  double incumbent_fitness = 0;
  std::vector<std::pair<std::string, std::vector<double>>> bests;  // earlier incumbents
  std::string challenger_id;                                       // "" when none
  std::vector<double> challenger;
  int generation = 0;
  double elapsed_before = 0;

  if (o.resume) {
    if (!fs::exists(checkpoint_path))
      throw Error(checkpoint_path.string() + ": no checkpoint to resume from");
    const Json c = LoadJsonFile(checkpoint_path.string());
    const std::string file = checkpoint_path.string();
    try {
      if (c.at("version").get<int>() != kCheckpointVersion)
        throw Error(file + ": /version: expected " + std::to_string(kCheckpointVersion));
      if (c.at("parameters").get<std::vector<std::string>>() != names)
        throw Error(file + ": /parameters: the checkpoint tunes other parameters than " +
                    spec.file + " (a checkpoint resumes only with the spec it was made with)");
      algo = LoadAlgorithm(c.at("algorithm").get<std::string>());
      const auto xs = c.at("population").at("x").get<std::vector<std::vector<double>>>();
      const auto fs_ = c.at("population").at("f").get<std::vector<double>>();
      for (std::size_t i = 0; i < xs.size(); ++i) pop.push_back(xs[i], {fs_[i]});
      lambda = static_cast<int>(pop.size());
      incumbent = c.at("incumbent").get<std::vector<double>>();
      incumbent_id = c.at("incumbent_id").get<std::string>();
      incumbent_fitness = c.at("incumbent_fitness").get<double>();
      challenger_id = c.at("challenger_id").get<std::string>();
      challenger = c.at("challenger").get<std::vector<double>>();
      for (const Json& b : c.at("bests"))
        bests.emplace_back(b.at("id").get<std::string>(),
                           b.at("values").get<std::vector<double>>());
      generation = c.at("generation").get<int>();
      result.matches = c.at("matches").get<long>();
      elapsed_before = c.at("elapsed_s").get<double>();
      for (const Json& g : c.at("generations"))
        result.generations.push_back(GenerationRecordFromJson(g));
    } catch (const nlohmann::json::exception& e) {
      throw Error(file + ": not a checkpoint of pbs tune: " + e.what());
    }
    log << "resuming " << file << " after generation " << generation << " (" << result.matches
        << " matches)\n";
  } else {
    // Memory on: the algorithm keeps its mean, step and covariance between the one-generation
    // evolve() calls. ftol and xtol 0: a generation whose candidates all score the same (common
    // with goal differences) must not end the search.
    pagmo::cmaes uda(1, -1, -1, -1, -1, o.sigma0, 0.0, 0.0, true, true, o.seed);
    algo = pagmo::algorithm{uda};
    // The first mean is the population's best: every individual is the starting config.
    const std::vector<double> x0 = spec.ToUnit(incumbent);
    for (int i = 0; i < lambda; ++i) pop.push_back(x0, {0.0});
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return elapsed_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto save_checkpoint = [&] {
    Json c = {{"version", kCheckpointVersion},
              {"spec", spec.file},
              {"parameters", names},
              {"generation", generation},
              {"matches", result.matches},
              {"elapsed_s", elapsed()},
              {"incumbent", incumbent},
              {"incumbent_id", incumbent_id},
              {"incumbent_fitness", incumbent_fitness},
              {"challenger_id", challenger_id},
              {"challenger", challenger},
              {"bests", Json::array()},
              {"population", {{"x", Json::array()}, {"f", Json::array()}}},
              {"generations", Json::array()},
              {"algorithm", SaveAlgorithm(algo)}};
    for (const auto& [id, v] : bests) c["bests"].push_back({{"id", id}, {"values", v}});
    for (std::size_t i = 0; i < pop.size(); ++i) {
      c["population"]["x"].push_back(pop.get_x()[i]);
      c["population"]["f"].push_back(pop.get_f()[i][0]);
    }
    for (const GenerationRecord& g : result.generations)
      c["generations"].push_back(GenerationRecordToJson(g));
    WriteTextFileAtomically(checkpoint_path.string(), c.dump(1) + "\n");
  };

  double last_generation_wall = 0;
  double cpu_total = 0, wall_total = 0;  // this run's search matches (not a resumed part)
  long run_matches = 0;
  std::string stop_reason = "generations";
  for (;;) {
    if (stop) {
      result.interrupted = true;
      stop_reason = "interrupted";
      break;
    }
    if (o.max_generations > 0 && generation >= o.max_generations) break;
    std::vector<PanelEntry> panel;
    for (sim::OpponentKind k : o.yardsticks) panel.push_back({sim::ToString(k), k, "", {}});
    if (o.play_incumbent) {
      panel.push_back({"incumbent", sim::OpponentKind::kPbs, incumbent_id, incumbent});
      for (const auto& [id, v] : bests)
        panel.push_back({"earlier best " + id, sim::OpponentKind::kPbs, id, v});
    }
    if (panel.empty()) throw Error("the panel has no opponent");
    const long generation_matches =
        static_cast<long>(lambda + 1 + (challenger_id.empty() ? 0 : 1)) *
        static_cast<long>(panel.size()) * o.matches_per_opponent;
    if (o.budget_matches > 0 && result.matches + generation_matches > o.budget_matches) {
      stop_reason = "budget";
      break;
    }
    if (o.time_s > 0 && elapsed() + last_generation_wall > o.time_s) {
      stop_reason = "time";
      break;
    }

    // The candidates of this generation (see Context).
    context->mode = Context::Mode::kRecord;
    context->recorded.clear();
    {
      pagmo::algorithm probe = algo;
      pagmo::population copy = pop;
      copy = probe.evolve(copy);
    }
    const std::vector<pagmo::vector_double> candidates = context->recorded;
    if (candidates.size() != static_cast<std::size_t>(lambda))
      throw Error("CMA-ES proposed " + std::to_string(candidates.size()) + " candidates, not " +
                  std::to_string(lambda));

    std::vector<MatchJob> jobs;
    std::vector<std::string> ids;
    std::vector<std::vector<double>> values;
    for (int c = 0; c < lambda; ++c) {
      std::string id = std::to_string(generation + 1);  // "g3-c5" (not one + chain: GCC 12
      id.insert(0, 1, 'g');                             // warns of a memcpy in it, wrongly)
      id += "-c";
      id += std::to_string(c);
      ids.push_back(std::move(id));
      values.push_back(writer.Written(spec.FromUnit(candidates[c])));
    }
    ids.push_back(incumbent_id);
    values.push_back(incumbent);
    const bool has_challenger = !challenger_id.empty();
    if (has_challenger) {
      ids.push_back(challenger_id);
      values.push_back(challenger);
    }
    for (std::size_t c = 0; c < ids.size(); ++c)
      for (std::size_t i = 0; i < panel.size(); ++i)
        for (int k = 0; k < o.matches_per_opponent; ++k) {
          MatchJob j;
          j.ours_id = ids[c];
          j.ours = values[c];
          j.opponent = panel[i].kind;
          j.theirs_id = panel[i].id;
          j.theirs = panel[i].values;
          j.seed = SearchSeed(o.seed, generation, static_cast<int>(i), k, o.validation_seed);
          j.duration_s = o.duration_s;
          jobs.push_back(std::move(j));
        }

    const auto g0 = std::chrono::steady_clock::now();
    const long before = result.matches;
    const auto progress = [&](std::size_t done) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
      const double rate = s > 0 ? static_cast<double>(done) / s : 0;
      const int width = 30;
      const int filled = static_cast<int>(width * done / std::max<std::size_t>(jobs.size(), 1));
      std::string eta = rate > 0 ? Duration((jobs.size() - done) / rate) : "?";
      if (rate > 0 && o.budget_matches > 0)
        eta += ", budget " + Duration((o.budget_matches - before - long(done)) / rate);
      log << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] gen "
          << generation + 1 << ": " << done << "/" << jobs.size() << " matches ("
          << before + static_cast<long>(done) << " in all), " << std::fixed << std::setprecision(2)
          << rate << " matches/s, ETA " << eta << "   " << std::flush;
      log.unsetf(std::ios::fixed);
    };
    const std::vector<MatchResult> results = runner.Run(jobs, progress, stop);
    if (results.size() != jobs.size()) {
      log << "\n";
      result.interrupted = true;
      stop_reason = "interrupted";
      break;
    }
    last_generation_wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    log << "\n";

    GenerationRecord record;
    record.generation = generation + 1;
    const std::size_t per = panel.size() * o.matches_per_opponent;
    std::vector<double> fitness(ids.size());
    for (std::size_t c = 0; c < ids.size(); ++c) {
      std::vector<MatchResult> mine(results.begin() + c * per, results.begin() + (c + 1) * per);
      fitness[c] = Objective(mine).fitness;
    }
    for (const MatchResult& r : results) record.cpu_s += r.cpu_s;
    record.wall_s = last_generation_wall;
    cpu_total += record.cpu_s;
    wall_total += record.wall_s;
    context->results.clear();
    for (int c = 0; c < lambda; ++c) context->results[candidates[c]] = fitness[c];
    context->mode = Context::Mode::kLookup;
    context->misses = 0;
    pop = algo.evolve(pop);
    if (context->misses)
      throw Error("CMA-ES asked for " + std::to_string(context->misses) +
                  " candidates it had not proposed (pagmo's cmaes changed?)");

    // The generation's best candidate that beat the incumbent becomes the challenger; it
    // replaces the incumbent only by beating it again on the next generation's fresh seeds, so
    // the luck of being the best of many on one set of seeds does not crown it.
    const int best = static_cast<int>(std::min_element(fitness.begin(), fitness.begin() + lambda) -
                                      fitness.begin());
    record.fitness.assign(fitness.begin(), fitness.begin() + lambda);
    record.incumbent_fitness = fitness[lambda];
    incumbent_fitness = fitness[lambda];
    if (has_challenger) {
      record.challenger_fitness = fitness[lambda + 1];
      if (fitness[lambda + 1] < fitness[lambda]) {
        bests.emplace_back(incumbent_id, incumbent);
        if (static_cast<int>(bests.size()) > o.earlier_bests) bests.erase(bests.begin());
        if (o.earlier_bests == 0) bests.clear();
        incumbent = challenger;
        incumbent_id = challenger_id;
        incumbent_fitness = fitness[lambda + 1];
        record.incumbent_replaced = true;
      }
    }
    challenger_id.clear();
    challenger.clear();
    if (fitness[best] < incumbent_fitness) {
      challenger_id = ids[best];
      challenger = values[best];
    }
    record.challenger = challenger_id;
    record.incumbent = incumbent;
    record.best_fitness = incumbent_fitness;
    result.matches += static_cast<long>(jobs.size());
    run_matches += static_cast<long>(jobs.size());
    record.matches_total = result.matches;
    ++generation;
    result.generations.push_back(record);
    save_checkpoint();
    const Interval f = MeanInterval(record.fitness);
    log << "generation " << generation << ": goal difference per match: candidates "
        << FormatNumber(-f.mean) << " +- " << FormatNumber(f.sd) << " (best "
        << FormatNumber(-fitness[best]) << "), incumbent " << FormatNumber(-fitness[lambda])
        << (has_challenger ? ", challenger " + FormatNumber(-fitness[lambda + 1]) : "")
        << (record.incumbent_replaced ? "; new incumbent " + incumbent_id : "")
        << (challenger_id.empty() ? "" : "; next challenger " + challenger_id) << "\n"
        << std::flush;
  }
  log << "search ended (" << stop_reason << "): " << generation << " generations, "
      << result.matches << " matches in " << Duration(elapsed()) << "\n";
  result.best = incumbent;

  // Final validation: held-out seeds, the tuned config and the start against the ball-chaser,
  // and the tuned config against the start head to head.
  const std::vector<double> start_values = writer.Written(spec.StartValues());
  if (!result.interrupted && o.validation_matches > 0) {
    std::vector<MatchJob> jobs;
    const auto add = [&](const std::string& id, const std::vector<double>& v,
                         sim::OpponentKind kind, const std::string& tid,
                         const std::vector<double>& tv) {
      for (int k = 0; k < o.validation_matches; ++k) {
        MatchJob j;
        j.ours_id = id;
        j.ours = v;
        j.opponent = kind;
        j.theirs_id = tid;
        j.theirs = tv;
        j.seed = o.validation_seed + static_cast<std::uint32_t>(k);
        j.duration_s = o.duration_s;
        jobs.push_back(j);
      }
    };
    add(incumbent_id, incumbent, sim::OpponentKind::kBallChaser, "", {});
    add("start", start_values, sim::OpponentKind::kBallChaser, "", {});
    add(incumbent_id, incumbent, sim::OpponentKind::kPbs, "start", start_values);
    log << "validating on held-out seeds " << o.validation_seed << ".."
        << o.validation_seed + o.validation_matches - 1 << "\n";
    const auto g0 = std::chrono::steady_clock::now();
    const auto progress = [&](std::size_t done) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
      log << "\rvalidation: " << done << "/" << jobs.size() << " matches, "
          << FormatNumber(std::round(done / std::max(s, 1e-9) * 100) / 100) << " matches/s   "
          << std::flush;
    };
    const std::vector<MatchResult> r = runner.Run(jobs, progress, stop);
    log << "\n";
    if (r.size() == jobs.size()) {
      const auto part = [&](int i) {
        return std::vector<MatchResult>(r.begin() + i * o.validation_matches,
                                        r.begin() + (i + 1) * o.validation_matches);
      };
      const std::vector<MatchResult> tuned_bc = part(0), start_bc = part(1), h2h = part(2);
      std::vector<double> paired;
      for (int k = 0; k < o.validation_matches; ++k)
        paired.push_back(tuned_bc[k].GoalDifference() - start_bc[k].GoalDifference());
      result.validation = {
          {"seeds", {o.validation_seed, o.validation_seed + o.validation_matches - 1}},
          {"duration_s", o.duration_s},
          {"tuned_vs_ball_chaser", SeriesJson(tuned_bc)},
          {"start_vs_ball_chaser", SeriesJson(start_bc)},
          {"tuned_minus_start_vs_ball_chaser", IntervalJson(MeanInterval(paired))},
          {"tuned_vs_start", SeriesJson(h2h)}};
      log << "tuned vs ball-chaser: " << result.validation["tuned_vs_ball_chaser"].dump() << "\n"
          << "start vs ball-chaser: " << result.validation["start_vs_ball_chaser"].dump() << "\n"
          << "tuned vs start:       " << result.validation["tuned_vs_start"].dump() << "\n";
    } else {
      result.interrupted = true;
    }
  }

  // Outputs: the tuned config in the GUI's format, the report and its picture.
  writer.Write(incumbent, (out / "tuned").string());
  Json report = {{"spec", spec.file},
                 {"start_config", start.file},
                 {"stopped_by", stop_reason},
                 {"interrupted", result.interrupted},
                 {"generations_run", generation},
                 {"matches", result.matches},
                 {"elapsed_s", elapsed()},
                 {"population", lambda},
                 {"matches_per_opponent", o.matches_per_opponent},
                 {"duration_s", o.duration_s},
                 {"seed", o.seed},
                 {"objective", "fitness = -(mean goal difference + mean points / 1000)"},
                 {"parameters", Json::array()},
                 {"generations", Json::array()},
                 {"validation", result.validation}};
  if (wall_total > 0 && run_matches > 0)
    report["throughput"] = {{"matches", run_matches},
                            {"wall_s", wall_total},
                            {"matches_per_wall_s", run_matches / wall_total},
                            {"cpu_s_per_match", cpu_total / run_matches},
                            {"parallelism", runner.parallelism()}};
  for (std::size_t i = 0; i < n; ++i) {
    const TunedParam& p = spec.params[i];
    report["parameters"].push_back({{"name", p.Name()},
                                    {"min", p.min},
                                    {"max", p.max},
                                    {"start", start_values[i]},
                                    {"tuned", incumbent[i]}});
  }
  for (const GenerationRecord& g : result.generations)
    report["generations"].push_back(GenerationRecordToJson(g));
  WriteTextFileAtomically((out / "report.json").string(), report.dump(2) + "\n");
  WriteTextFileAtomically((out / "report.png").string(), ReportPng(spec, result.generations));
  log << "wrote " << (out / "tuned/strategy.json").string() << ", "
      << (out / "report.json").string() << ", " << (out / "report.png").string() << "\n";
  return result;
}

}  // namespace pbs::tune
