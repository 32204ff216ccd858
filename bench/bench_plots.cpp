// The Plots tab's history costs (gui/plot_history.h, no Qt): one frame into a full history (the
// window does it for every frame it takes, the tab hidden or not) and the points of one series
// over a minute and over the full ten minutes, thinned as a chart takes them (27 series per
// redraw, at most four redraws a second while the tab is visible).
#include <benchmark/benchmark.h>

#include "pbs/gui/plot_history.h"
#include "pbs/gui/source.h"

namespace {

using namespace pbs;
using namespace pbs::gui;

Frame MakeFrame(double t) {
  Frame f;
  f.time_s = t;
  for (int id = 1; id <= 5; ++id) {
    link::RobotLinkStats s;
    s.robot_id = id;
    s.state = link::LinkState::kConnected;
    s.rate_hz = 24 + id * 0.1;
    s.loss_pct = 1.5;
    s.lost = 10;
    f.link.push_back(s);
    RobotReport r;
    r.robot_id = id;
    r.diagnostics.battery_pct = 90 - t / 60;
    f.reports.push_back(r);
  }
  f.decision = Json{{"timing_us",
                     {{"fusion", 20},
                      {"play", 900},
                      {"trees", 40},
                      {"maps", 20000},
                      {"assignment", 5},
                      {"total", 21000 + static_cast<int>(t) % 7 * 300}}}};
  return f;
}

PlotHistory FullHistory() {
  PlotHistory h;
  for (std::size_t i = 0; i < h.max_samples(); ++i) h.Add(MakeFrame(static_cast<double>(i) * 0.04));
  return h;
}

void BM_PlotHistoryAdd(benchmark::State& state) {
  PlotHistory h = FullHistory();  // full: every Add also drops the oldest
  double t = h.last_time_s();
  const Frame f = MakeFrame(0);
  Frame g = f;
  for (auto _ : state) {
    t += 0.04;
    g.time_s = t;
    h.Add(g);
  }
}
BENCHMARK(BM_PlotHistoryAdd);

void BM_PlotHistoryPoints(benchmark::State& state) {
  const PlotHistory h = FullHistory();
  const double from = h.last_time_s() - static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(h.Points(PlotSeries::kRateHz, 2, from, 1200));
}
BENCHMARK(BM_PlotHistoryPoints)->Arg(60)->Arg(600)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
