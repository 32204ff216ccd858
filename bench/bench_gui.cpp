// What the window costs per frame, so it can redraw at the robots' 25 Hz (or more) without
// slowing the strategy tick: filling a Frame on the worker (the decision record as JSON, the
// reports, the link figures, the selected robot's heat map when the Heat Maps tab shows), and
// painting the field, with and without the heat map, and the robot boxes on the GUI thread.
// Runs on the offscreen platform.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <cstdlib>
#include <memory>

#include "pbs/gui/field_widget.h"
#include "pbs/gui/runner.h"
#include "pbs/gui/source.h"
#include "pbs/gui/widgets.h"

namespace {

std::unique_ptr<pbs::gui::Source> WarmSource() {
  pbs::gui::SimSourceOptions o;
  o.seed = 1;
  o.config_path = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
  auto s = pbs::gui::MakeSimSource(o);
  for (int i = 0; i < 250; ++i) s->Step();  // ten seconds in
  return s;
}

void BM_FillFrame(benchmark::State& state) {
  auto source = WarmSource();
  pbs::gui::ViewRequest view;
  view.selected_robot = 3;
  view.want_map = state.range(0) != 0;
  for (auto _ : state) {
    pbs::gui::Frame f;
    source->Fill(f, view);
    benchmark::DoNotOptimize(f.decision);
  }
}
BENCHMARK(BM_FillFrame)->Arg(0)->Arg(1)->ArgNames({"map"})->Unit(benchmark::kMicrosecond);

void BM_PaintField(benchmark::State& state) {
  auto source = WarmSource();
  pbs::gui::ViewRequest view;
  view.selected_robot = 3;
  view.want_map = state.range(0) != 0;
  auto f = std::make_shared<pbs::gui::Frame>();
  source->Fill(*f, view);
  f->serial = 1;
  pbs::gui::FieldWidget field;
  field.resize(1500, 960);
  field.SetShowHeatMap(view.want_map);
  QImage image(field.size(), QImage::Format_ARGB32_Premultiplied);
  std::uint64_t serial = 1;
  for (auto _ : state) {
    auto g = std::make_shared<pbs::gui::Frame>(*f);
    g->serial = ++serial;  // a new frame each time: the heat-map image is rebuilt too
    field.SetFrame(g);
    QPainter p(&image);
    field.render(&p);
  }
}
BENCHMARK(BM_PaintField)->Arg(0)->Arg(1)->ArgNames({"map"})->Unit(benchmark::kMicrosecond);

void BM_RobotBoxes(benchmark::State& state) {
  auto source = WarmSource();
  pbs::gui::Frame f;
  source->Fill(f, {});
  pbs::gui::RobotBoxes boxes;
  boxes.resize(1900, 160);
  QImage image(boxes.size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    boxes.Update(f, 1, "");
    QPainter p(&image);
    boxes.render(&p);
  }
}
BENCHMARK(BM_RobotBoxes)->Unit(benchmark::kMicrosecond);

void BM_SimSourceStep(benchmark::State& state) {
  auto source = WarmSource();
  for (auto _ : state) source->Step();
}
BENCHMARK(BM_SimSourceStep)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  setenv("QT_QPA_PLATFORM", "offscreen", 0);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
