// Samples from logs, the maximum-likelihood fit (NLopt) and the scores (pbs/core/calibration.h).
#include "pbs/core/calibration.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/png.h"
#include "pbs/core/world_json.h"

namespace pbs {
namespace {

constexpr int kNobody = 0;
constexpr int kOpponent = -1;
constexpr double kClampP = 1e-6;

/// What the outcome of a kick needs from each decision record.
struct Tick {
  bool playing = false;
  int score_ours = 0;
  int owner = kNobody;  ///< our robot's id, kOpponent or kNobody
};

bool ParseTick(const std::string& text, Tick& t) {
  Json d;
  if (!TryParseJson(text, d) || !d.is_object()) return false;
  t.playing = d.value("phase", std::string()) == "playing";
  const auto w = d.find("world");
  if (w == d.end() || !w->is_object()) return false;
  if (const auto rb = w->find("refbox"); rb != w->end() && rb->is_object())
    if (const auto s = rb->find("score_ours"); s != rb->end() && s->is_number_integer())
      t.score_ours = s->get<int>();
  if (const auto b = w->find("ball"); b != w->end() && b->is_object())
    if (const auto o = b->find("owner"); o != b->end()) {
      if (o->is_number_integer())
        t.owner = o->get<int>();
      else if (o->is_string())
        t.owner = kOpponent;
    }
  return true;
}

sdk::Vec2 PointOf(const Json& j, const char* what) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw Error(std::string("expected ") + what + " as [x, y]");
  return {j[0].get<double>(), j[1].get<double>()};
}

struct Kick {
  CalibrationSample sample;
  int kicker = 0, receiver = -1;
  std::size_t tick = 0;  ///< index of the first decision after it was decided (the kick tick)
};

/// The kick record's JSON as a sample without outcome; throws pbs::Error saying what is wrong.
Kick ParseKick(const std::string& text) {
  Json j;
  if (!TryParseJson(text, j) || !j.is_object()) throw Error("not a JSON object");
  Kick k;
  CalibrationSample& s = k.sample;
  const std::string kind = j.value("kind", std::string());
  if (kind != "pass" && kind != "shot")
    throw Error("\"kind\": expected \"pass\" or \"shot\", got \"" + kind + "\"");
  s.kind = kind == "shot" ? SampleKind::kShot : SampleKind::kPass;
  if (!j.contains("formula") || !j["formula"].is_string() || !j.contains("kicker") ||
      !j["kicker"].is_number_integer() || !j.contains("probability") ||
      !j["probability"].is_number())
    throw Error("expected \"kicker\" (integer), \"formula\" (string) and \"probability\"");
  s.formula = j["formula"].get<std::string>();
  k.kicker = j["kicker"].get<int>();
  s.probability = j["probability"].get<double>();
  if (!(s.probability >= 0 && s.probability <= 1))
    throw Error("\"probability\": expected a number in [0, 1]");
  if (s.kind == SampleKind::kPass) {
    if (!j.contains("receiver") || !j["receiver"].is_number_integer())
      throw Error("\"receiver\": a pass names its receiver's id");
    k.receiver = j["receiver"].get<int>();
  }
  const auto q = j.find("query");
  if (q == j.end() || !q->is_object()) throw Error("\"query\": expected an object");
  s.from = PointOf(q->value("from", Json()), "/query/from");
  s.to = PointOf(q->value("to", Json()), "/query/to");
  const Json ops = q->value("opponents", Json::array());
  if (!ops.is_array()) throw Error("\"query/opponents\": expected an array");
  for (const Json& o : ops) s.opponents.push_back(PointOf(o, "/query/opponents/N"));
  s.time_s = j.value("kick_s", j.value("decided_s", 0.0));
  return k;
}

sdk::Field FieldOf(const LogHeader& header) {
  if (header.strategy_config_text.empty()) return {};
  Json c;
  if (!TryParseJson(header.strategy_config_text, c) || !c.is_object() || !c.contains("field"))
    return {};
  try {
    return FieldFromJson(JsonObject(c["field"], header.strategy_config_path, "/field"));
  } catch (const Error&) {
    return {};
  }
}

/// The outcome of kick `k` from the ticks after it: 1, 0, or -1 when the log ends first.
int Outcome(const Kick& k, const std::vector<Tick>& ticks) {
  if (k.tick >= ticks.size()) return -1;
  const int score0 = k.tick > 0 ? ticks[k.tick - 1].score_ours : ticks[k.tick].score_ours;
  const bool shot = k.sample.kind == SampleKind::kShot;
  for (std::size_t j = k.tick; j < ticks.size(); ++j) {
    const Tick& t = ticks[j];
    if (t.score_ours > score0) return shot ? 1 : 0;
    if (!t.playing) {
      if (!shot) return 0;
      // Play stopped: a goal when the RefBox gives it before play resumes.
      for (std::size_t m = j; m < ticks.size(); ++m) {
        if (ticks[m].score_ours > score0) return 1;
        if (ticks[m].playing) return 0;
      }
      return -1;
    }
    if (t.owner != kNobody) return !shot && t.owner == k.receiver ? 1 : 0;
  }
  return -1;
}

}  // namespace

void ExtractSamples(LogReader& reader, SampleSet& out,
                    const std::function<void(double)>& progress) {
  const std::string& path = reader.path();
  if (out.logs == 0) out.field = FieldOf(reader.header());
  ++out.logs;
  std::vector<Tick> ticks;
  std::vector<Kick> kicks;
  int kick_records = 0, bad_ticks = 0;
  std::uint64_t n = 0;
  for (LogRecord r; reader.Next(&r);) {
    if (progress && (++n & 1023) == 0 && reader.file_size() > 0)
      progress(static_cast<double>(r.offset) / static_cast<double>(reader.file_size()));
    if (r.type == LogRecordType::kDecision) {
      Tick t;
      if (ParseTick(r.payload, t))
        ticks.push_back(t);
      else
        ++bad_ticks;
    } else if (r.type == LogRecordType::kKick) {
      ++kick_records;
      try {
        Kick k = ParseKick(r.payload);
        k.tick = ticks.empty() ? 0 : ticks.size() - 1;  // written after its tick's decision
        k.sample.log = path;
        Json j = Json::parse(r.payload);
        auto& recorded = out.recorded_params[k.sample.formula];
        if (const auto p = j.find("params"); p != j.end() && p->is_object())
          for (const auto& [name, value] : p->items())
            if (value.is_number()) recorded[name] = value.get<double>();
        kicks.push_back(std::move(k));
      } catch (const Error& e) {
        ++out.bad_records;
        out.problems.push_back(path + ": kick record at byte " + std::to_string(r.offset) +
                               " dropped: " + e.what());
      }
    }
  }
  if (progress) progress(1.0);
  out.kick_records += kick_records;
  if (!reader.tail_problem().empty()) out.problems.push_back(path + ": " + reader.tail_problem());
  if (bad_ticks > 0)
    out.problems.push_back(path + ": " + std::to_string(bad_ticks) +
                           " decision records did not parse (ignored)");
  if (kick_records == 0) {
    out.problems.push_back(
        path + (reader.header().format_minor < 1
                    ? ": no kick records (written before logs recorded kicks, format minor 0)"
                    : ": no kick records (nobody of ours passed or shot)"));
    return;
  }
  for (Kick& k : kicks) {
    const int o = Outcome(k, ticks);
    if (o < 0) {
      ++out.unresolved;
      continue;
    }
    k.sample.success = o == 1;
    out.samples.push_back(std::move(k.sample));
  }
}

Scores Evaluate(const std::vector<double>& p, const std::vector<bool>& y, int bins) {
  if (p.empty() || p.size() != y.size()) throw Error("no samples to score");
  Scores s;
  s.samples = static_cast<int>(p.size());
  s.bins.resize(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    s.bins[static_cast<std::size_t>(b)].lo = static_cast<double>(b) / bins;
    s.bins[static_cast<std::size_t>(b)].hi = static_cast<double>(b + 1) / bins;
  }
  std::vector<double> hits(s.bins.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double pc = std::clamp(p[i], kClampP, 1 - kClampP);
    const double yi = y[i] ? 1.0 : 0.0;
    s.log_loss -= y[i] ? std::log(pc) : std::log(1 - pc);
    s.brier += (p[i] - yi) * (p[i] - yi);
    s.base_rate += yi;
    const int b = std::clamp(static_cast<int>(p[i] * bins), 0, bins - 1);
    ReliabilityBin& bin = s.bins[static_cast<std::size_t>(b)];
    ++bin.count;
    bin.predicted += p[i];
    hits[static_cast<std::size_t>(b)] += yi;
  }
  const double n = static_cast<double>(p.size());
  s.log_loss /= n;
  s.brier /= n;
  s.base_rate /= n;
  for (std::size_t b = 0; b < s.bins.size(); ++b) {
    ReliabilityBin& bin = s.bins[b];
    if (bin.count == 0) continue;
    const double c = bin.count;
    bin.predicted /= c;
    bin.observed = hits[b] / c;
    s.ece += c / n * std::abs(bin.predicted - bin.observed);
    // Wilson score interval, z = 1.96.
    const double z = 1.96, z2 = z * z, ph = bin.observed;
    const double centre = (ph + z2 / (2 * c)) / (1 + z2 / c);
    const double half = z / (1 + z2 / c) * std::sqrt(ph * (1 - ph) / c + z2 / (4 * c * c));
    bin.ci_lo = std::max(0.0, centre - half);
    bin.ci_hi = std::min(1.0, centre + half);
  }
  return s;
}

double Rescore(const sdk::Formula& formula, const sdk::Params& params,
               const CalibrationSample& sample, const sdk::Field& field) {
  sdk::ActionQuery q;
  q.from = sample.from;
  q.to = sample.to;
  q.opponents = sample.opponents;
  q.field = &field;
  q.shot = sample.kind == SampleKind::kShot;
  const double p = formula.Probability(q, params, nullptr);
  if (!(p > 0)) return 0;
  return p > 1 ? 1 : p;
}

namespace {

struct Objective {
  const sdk::Formula* formula;
  sdk::Params params;
  std::vector<std::size_t> free;  ///< indices of the fitted parameters
  const std::vector<CalibrationSample>* samples;
  const sdk::Field* field;
  int evaluations = 0;

  double LogLoss(const std::vector<double>& x) {
    for (std::size_t i = 0; i < free.size(); ++i) params.Set(free[i], x[i]);
    ++evaluations;
    double sum = 0;
    for (const CalibrationSample& s : *samples) {
      const double p = std::clamp(Rescore(*formula, params, s, *field), kClampP, 1 - kClampP);
      sum -= s.success ? std::log(p) : std::log(1 - p);
    }
    return sum / static_cast<double>(samples->size());
  }
};

double Thunk(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  (void)grad;  // derivative-free algorithm: never asked for
  return static_cast<Objective*>(data)->LogLoss(x);
}

}  // namespace

FitResult FitFormula(const std::string& name, const sdk::Formula& formula, const sdk::Params& start,
                     const std::vector<CalibrationSample>& samples, const sdk::Field& field) {
  if (samples.empty()) throw Error(name + ": no samples to fit (no pass or shot it scored)");
  Objective obj{&formula, start, {}, &samples, &field};
  FitResult r;
  std::vector<double> lo, hi, x0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const sdk::ParamDecl& d = start.decls()[i];
    FittedParam fp{d.name, start.values()[i], start.values()[i], d.min, d.max, false};
    if (d.type == sdk::ParamType::kNumber && d.max > d.min) {
      fp.fitted = true;
      obj.free.push_back(i);
      lo.push_back(d.min);
      hi.push_back(d.max);
      x0.push_back(std::clamp(start.values()[i], d.min, d.max));
    }
    r.params.push_back(fp);
  }
  if (obj.free.empty())
    throw Error(name + ": the formula declares no number parameter to fit (" +
                std::to_string(start.size()) + " declared)");
  r.train_log_loss_before = obj.LogLoss(x0);
  // Subplex (Rowan's subspace-searching simplex): derivative-free and robust to the kinks the
  // formulae have (an opponent that starts or stops blocking), with bound constraints. Two
  // starts, the recorded values and the middle of the ranges; the better one wins.
  std::vector<double> best = x0;
  double best_f = r.train_log_loss_before;
  std::vector<double> mid(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) mid[i] = (lo[i] + hi[i]) / 2;
  for (const std::vector<double>& from : {x0, mid}) {
    nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(x0.size()));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(Thunk, &obj);
    opt.set_xtol_rel(1e-6);
    opt.set_ftol_abs(1e-9);
    opt.set_maxeval(4000);
    std::vector<double> x = from;
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception& e) {
      // NLopt throws on a roundoff-limited stop; x then holds its best point.
      f = obj.LogLoss(x);
    }
    if (f < best_f) {
      best_f = f;
      best = x;
    }
  }
  r.algorithm = "NLopt LN_SBPLX";
  r.evaluations = obj.evaluations;
  r.train_log_loss_after = best_f;
  r.values = start.values();
  for (std::size_t i = 0; i < obj.free.size(); ++i) {
    r.values[obj.free[i]] = best[i];
    r.params[obj.free[i]].after = best[i];
  }
  return r;
}

void SplitSamples(std::size_t n, double holdout, unsigned seed, std::vector<std::size_t>& train,
                  std::vector<std::size_t>& test) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(seed);
  for (std::size_t i = n; i > 1; --i)  // Fisher-Yates with the engine's own numbers: portable
    std::swap(order[i - 1], order[rng() % i]);
  const auto held = static_cast<std::size_t>(std::lround(holdout * static_cast<double>(n)));
  test.assign(order.end() - static_cast<std::ptrdiff_t>(std::min(held, n)), order.end());
  train.assign(order.begin(), order.end() - static_cast<std::ptrdiff_t>(std::min(held, n)));
}

int SamplesNeeded(double holdout, int min_part) {
  for (int n = 2 * min_part;; ++n) {
    const auto held = static_cast<int>(std::lround(holdout * n));
    if (held >= min_part && n - held >= min_part) return n;
  }
}

namespace {

struct Canvas {
  int w, h;
  std::vector<std::uint8_t> rgb;
  Canvas(int width, int height)
      : w(width), h(height), rgb(static_cast<std::size_t>(width * height * 3), 255) {}
  void Set(int x, int y, std::array<std::uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const std::size_t i = static_cast<std::size_t>((y * w + x) * 3);
    rgb[i] = c[0];
    rgb[i + 1] = c[1];
    rgb[i + 2] = c[2];
  }
  void Line(double x0, double y0, double x1, double y1, std::array<std::uint8_t, 3> c) {
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      Set(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
          static_cast<int>(std::lround(y0 + t * (y1 - y0))), c);
    }
  }
  void Rect(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) Set(x, y, c);
  }
};

}  // namespace

void WriteReliabilityPng(const Scores& before, const Scores& after, const std::string& path,
                         int size_px) {
  const int m = size_px / 12, side = size_px - 2 * m;
  Canvas c(size_px, size_px);
  auto px = [&](double p) { return m + p * side; };
  auto py = [&](double p) { return m + (1 - p) * side; };
  const std::array<std::uint8_t, 3> axis{0, 0, 0}, grid{225, 225, 225}, diag{150, 150, 150};
  for (int i = 1; i < 10; ++i) {
    c.Line(px(i / 10.0), py(0), px(i / 10.0), py(1), grid);
    c.Line(px(0), py(i / 10.0), px(1), py(i / 10.0), grid);
  }
  // Counts: grey bars along the bottom, up to a fifth of the height, before left, after right.
  int most = 1;
  for (const Scores* s : {&before, &after})
    for (const auto& b : s->bins) most = std::max(most, b.count);
  const std::array<std::array<std::uint8_t, 3>, 2> bar{{{240, 170, 170}, {170, 190, 240}}};
  const std::array<std::array<std::uint8_t, 3>, 2> ink{{{200, 30, 30}, {30, 60, 200}}};
  int which = 0;
  for (const Scores* s : {&before, &after}) {
    for (const auto& b : s->bins) {
      if (b.count == 0) continue;
      const double width = (b.hi - b.lo) / 2;
      const double x0 = b.lo + which * width;
      const double top = 0.2 * b.count / most;
      c.Rect(static_cast<int>(px(x0)) + 1, static_cast<int>(py(top)),
             static_cast<int>(px(x0 + width)) - 1, static_cast<int>(py(0)) - 1, bar[which]);
    }
    ++which;
  }
  c.Line(px(0), py(0), px(1), py(1), diag);
  which = 0;
  for (const Scores* s : {&before, &after}) {
    const auto col = ink[static_cast<std::size_t>(which)];
    for (const auto& b : s->bins) {
      if (b.count == 0) continue;
      const double x = px(b.predicted) + (which == 0 ? -2 : 2);
      c.Line(x, py(b.ci_lo), x, py(b.ci_hi), col);
      c.Line(x - 4, py(b.ci_lo), x + 4, py(b.ci_lo), col);
      c.Line(x - 4, py(b.ci_hi), x + 4, py(b.ci_hi), col);
      c.Rect(static_cast<int>(x) - 3, static_cast<int>(py(b.observed)) - 3, static_cast<int>(x) + 3,
             static_cast<int>(py(b.observed)) + 3, col);
    }
    ++which;
  }
  c.Line(px(0), py(0), px(1), py(0), axis);
  c.Line(px(0), py(0), px(0), py(1), axis);
  c.Line(px(1), py(0), px(1), py(1), axis);
  c.Line(px(0), py(1), px(1), py(1), axis);
  std::ofstream file(path, std::ios::binary);
  const std::string png = EncodePngRgb(c.w, c.h, c.rgb);
  file.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!file) throw Error(path + ": cannot write the reliability diagram");
}

}  // namespace pbs
