#include "pbs/gui/plots_tab.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QShowEvent>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "pbs/gui/plots_reliability.h"
#include "pbs/gui/tabs.h"

namespace pbs::gui {

namespace {

// One colour per robot, the same in every chart.
const std::array<QColor, kPlotRobots> kRobotColours = {QColor(31, 119, 180), QColor(255, 127, 14),
                                                       QColor(44, 160, 44), QColor(214, 39, 40),
                                                       QColor(148, 103, 189)};
const std::array<QColor, kPlotStages> kStageColours = {QColor(31, 119, 180),  QColor(255, 127, 14),
                                                       QColor(44, 160, 44),   QColor(214, 39, 40),
                                                       QColor(148, 103, 189), QColor(30, 30, 30)};

// Points drawn per series at most: a 10-minute window is thinned (min/max) to this.
constexpr std::size_t kMaxDrawn = 1200;
// The charts are redrawn at most this often (a redraw of all of them costs a few ms).
constexpr qint64 kRedrawMs = 250;

const char* const kChartFiles[] = {"packet-rate", "loss-duplicates", "tick-time", "battery"};

QString Num(double v, int decimals) {
  return std::isnan(v) ? QStringLiteral("-") : QString::number(v, 'f', decimals);
}

struct ChartParts {
  QChart* chart = nullptr;
  QChartView* view = nullptr;
  QValueAxis* x = nullptr;
  QValueAxis* y = nullptr;
  QValueAxis* y2 = nullptr;  // the loss chart's duplicates
  std::vector<QLineSeries*> series;
};

}  // namespace

struct PlotsTab::Impl {
  PlotHistory history;
  double window_s = 60;
  std::array<ChartParts, kChartCount> charts;
  QComboBox* window_box = nullptr;
  QComboBox* export_box = nullptr;
  QLabel* summary = nullptr;
  ReliabilityPanel* reliability = nullptr;
  QElapsedTimer since_render;
  int renders = 0;
  bool dirty = true;
  bool force = true;
};

namespace {

QLineSeries* AddSeries(ChartParts& c, const QColor& colour, Qt::PenStyle style, double width,
                       QValueAxis* y) {
  auto* s = new QLineSeries(c.chart);
  QPen pen(colour);
  pen.setWidthF(width);
  pen.setStyle(style);
  s->setPen(pen);
  s->setUseOpenGL(false);
  c.chart->addSeries(s);
  s->attachAxis(c.x);
  s->attachAxis(y);
  c.series.push_back(s);
  return s;
}

ChartParts MakeChart(const QString& title, const QString& y_title, QWidget* parent) {
  ChartParts c;
  c.chart = new QChart;
  c.chart->setTitle(title);
  QFont tf = c.chart->titleFont();
  tf.setPointSizeF(10);
  tf.setBold(true);
  c.chart->setTitleFont(tf);
  c.chart->setMargins(QMargins(4, 2, 4, 2));
  c.chart->setBackgroundRoundness(0);
  c.chart->setAnimationOptions(QChart::NoAnimation);
  c.chart->legend()->setAlignment(Qt::AlignRight);
  QFont lf = c.chart->legend()->font();
  lf.setPointSizeF(8.5);
  c.chart->legend()->setFont(lf);
  c.x = new QValueAxis;
  c.x->setTitleText(QObject::tr("time (s)"));
  c.x->setLabelFormat("%.0f");
  c.x->setTickType(QValueAxis::TicksDynamic);
  c.y = new QValueAxis;
  c.y->setTitleText(y_title);
  c.y->setTickCount(5);
  c.y->setLabelFormat("%.0f");
  for (QValueAxis* a : {c.x, c.y}) {
    QFont f = a->labelsFont();
    f.setPointSizeF(8);
    a->setLabelsFont(f);
    QFont t = a->titleFont();
    t.setPointSizeF(8);
    t.setBold(false);
    a->setTitleFont(t);
  }
  c.chart->addAxis(c.x, Qt::AlignBottom);
  c.chart->addAxis(c.y, Qt::AlignLeft);
  c.view = new QChartView(c.chart, parent);
  c.view->setRenderHint(QPainter::Antialiasing);
  c.view->setMinimumSize(300, 160);
  return c;
}

// A y range from 0 that holds every value drawn, at least `floor`.
void FitY(QValueAxis* y, const std::vector<QLineSeries*>& series, std::size_t from, std::size_t to,
          double floor) {
  double top = floor;
  for (std::size_t i = from; i < to && i < series.size(); ++i)
    for (const QPointF& p : series[i]->points()) top = std::max(top, p.y() * 1.15);
  y->setRange(0, top);
  y->applyNiceNumbers();
}

// The tick chart's y range: one slow tick (a plugin warming up, the machine busy) would flatten
// every other, so the scale holds 98 % of the totals with room to spare, and the title names
// the peak it leaves off the scale.
void FitTick(ChartParts& c, const QString& title) {
  const QList<QPointF> total = c.series[static_cast<std::size_t>(PlotStage::kTotal)]->points();
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(total.size()));
  for (const QPointF& p : total) v.push_back(p.y());
  double top = 100, peak = 0, peak_t = 0;
  if (!v.empty()) {
    const auto q =
        v.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), q, v.end());
    top = std::max(top, 1.5 * *q);
    for (const QPointF& p : total)
      if (p.y() > peak) peak = p.y(), peak_t = p.x();
  }
  c.y->setRange(0, top);
  c.y->applyNiceNumbers();
  c.chart->setTitle(peak > c.y->max() ? QObject::tr("%1 (off scale: %2 us at %3 s)")
                                            .arg(title)
                                            .arg(peak, 0, 'f', 0)
                                            .arg(peak_t, 0, 'f', 1)
                                      : title);
}

}  // namespace

PlotsTab::PlotsTab(Controller& controller, QWidget* parent)
    : Tab(controller, parent), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);

  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Time window"), this));
  m.window_box = new QComboBox(this);
  m.window_box->setObjectName("plots-window");
  for (int s : {10, 30, 60, 120, 300, 600})
    m.window_box->addItem(s < 120 ? tr("%1 s").arg(s) : tr("%1 min").arg(s / 60), s);
  m.window_box->setCurrentIndex(2);
  m.window_box->setFocusPolicy(Qt::NoFocus);
  bar->addWidget(m.window_box);
  bar->addSpacing(16);
  m.summary = new QLabel(this);
  m.summary->setObjectName("plots-summary");
  bar->addWidget(m.summary, 1);
  m.export_box = new QComboBox(this);
  m.export_box->setObjectName("plots-export-chart");
  m.export_box->addItems(
      {tr("Packet rate"), tr("Loss and duplicates"), tr("Tick time"), tr("Battery")});
  m.export_box->setFocusPolicy(Qt::NoFocus);
  bar->addWidget(m.export_box);
  auto* export_button = new QPushButton(tr("Export PNG..."), this);
  export_button->setObjectName("plots-export");
  export_button->setFocusPolicy(Qt::NoFocus);
  bar->addWidget(export_button);
  layout->addLayout(bar);

  auto* grid = new QGridLayout;
  grid->setSpacing(4);
  m.charts[kRateChart] =
      MakeChart(tr("Packet rate received per robot (seed Fig. 71)"), tr("Hz"), this);
  m.charts[kLossChart] =
      MakeChart(tr("Loss per robot (solid, %) and duplicates (dashed, count)"), tr("loss %"), this);
  m.charts[kTickChart] = MakeChart(tr("Strategy tick time per stage"), tr("us"), this);
  m.charts[kBatteryChart] = MakeChart(tr("Battery per robot"), tr("%"), this);

  ChartParts& loss = m.charts[kLossChart];
  loss.y->setLabelFormat("%.1f");
  loss.y2 = new QValueAxis;
  loss.y2->setTitleText(tr("duplicates"));
  loss.y2->setLabelFormat("%.0f");
  {
    QFont f = loss.y2->labelsFont();
    f.setPointSizeF(8);
    loss.y2->setLabelsFont(f);
    QFont t = loss.y2->titleFont();
    t.setPointSizeF(8);
    t.setBold(false);
    loss.y2->setTitleFont(t);
  }
  loss.chart->addAxis(loss.y2, Qt::AlignRight);

  for (int r = 0; r < kPlotRobots; ++r) {
    const QColor c = kRobotColours[static_cast<std::size_t>(r)];
    AddSeries(m.charts[kRateChart], c, Qt::SolidLine, 1.6, m.charts[kRateChart].y);
    AddSeries(loss, c, Qt::SolidLine, 1.6, loss.y);
    AddSeries(m.charts[kBatteryChart], c, Qt::SolidLine, 1.6, m.charts[kBatteryChart].y);
  }
  for (int r = 0; r < kPlotRobots; ++r) {
    QLineSeries* s =
        AddSeries(loss, kRobotColours[static_cast<std::size_t>(r)], Qt::DashLine, 1.2, loss.y2);
    s->setName(tr("R%1 duplicates").arg(r + 1));
    // One legend entry per robot: the solid line's says the duplicates too.
    for (QLegendMarker* marker : loss.chart->legend()->markers(s)) marker->setVisible(false);
  }
  for (int k = 0; k < kPlotStages; ++k)
    AddSeries(m.charts[kTickChart], kStageColours[static_cast<std::size_t>(k)], Qt::SolidLine,
              k == static_cast<int>(PlotStage::kTotal) ? 2.2 : 1.4, m.charts[kTickChart].y);
  m.charts[kBatteryChart].y->setRange(0, 100);

  grid->addWidget(m.charts[kRateChart].view, 0, 0);
  grid->addWidget(m.charts[kLossChart].view, 0, 1);
  grid->addWidget(m.charts[kTickChart].view, 1, 0);
  grid->addWidget(m.charts[kBatteryChart].view, 1, 1);
  m.reliability = new ReliabilityPanel(this);
  grid->addWidget(m.reliability, 2, 0, 1, 2);
  // The charts and the reliability diagram scroll together: their minimum heights add up to
  // more than a 1280 x 720 window leaves the tab, and a tab must not make the window taller.
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("plots-scroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scroll);
  content->setLayout(grid);
  scroll->setWidget(content);
  layout->addWidget(scroll, 1);

  connect(m.window_box, &QComboBox::currentIndexChanged, this, [this] {
    impl_->window_s = impl_->window_box->currentData().toDouble();
    Render();
  });
  connect(export_button, &QPushButton::clicked, this, [this] {
    const int chart = impl_->export_box->currentIndex();
    const QString path = QFileDialog::getSaveFileName(this, tr("Export chart"),
                                                      QString("pbs-%1.png").arg(kChartFiles[chart]),
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    const QString error = ExportPng(static_cast<Chart>(chart), path);
    controller_.Say(error.isEmpty() ? tr("chart saved to %1").arg(path) : error);
  });
  Render();
}

PlotsTab::~PlotsTab() = default;

const PlotHistory& PlotsTab::history() const {
  return impl_->history;
}

double PlotsTab::window_s() const {
  return impl_->window_s;
}

void PlotsTab::SetWindow(double seconds) {
  const int i = impl_->window_box->findData(static_cast<int>(seconds));
  if (i >= 0) {
    impl_->window_box->setCurrentIndex(i);  // renders through the signal
  } else {
    impl_->window_s = std::max(1.0, seconds);
    Render();
  }
}

int PlotsTab::renders() const {
  return impl_->renders;
}

void PlotsTab::Collect(const Frame& frame) {
  impl_->history.Add(frame);
  impl_->dirty = true;
}

void PlotsTab::showEvent(QShowEvent* event) {
  Tab::showEvent(event);
  impl_->force = true;  // opened: draw the next frame at once, however recent the last redraw
}

ReliabilityPanel& PlotsTab::reliability() {
  return *impl_->reliability;
}

void PlotsTab::WaitForContent(int timeout_ms) {
  const QDeadlineTimer deadline(timeout_ms);
  while (impl_->reliability->loading() && !deadline.hasExpired()) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    impl_->reliability->Poll();
  }
}

void PlotsTab::ShowFrame(const std::shared_ptr<const Frame>& frame) {
  Impl& m = *impl_;
  // The history has the frame already (Collect); the reliability panel follows the replay.
  if (frame && frame->replay) m.reliability->Follow(frame->replay->log_path);
  if (!m.force && (!m.dirty || m.since_render.elapsed() < kRedrawMs)) return;
  Render();
}

void PlotsTab::Render() {
  Impl& m = *impl_;
  m.since_render.start();
  m.dirty = false;
  m.force = false;
  ++m.renders;
  const PlotHistory& h = m.history;
  // The time axis follows the newest frame; until the window is full it starts at the first.
  const double lo = h.empty() ? 0 : std::max(h.first_time_s(), h.last_time_s() - m.window_s);
  const double hi = lo + m.window_s;
  auto fill = [&](QLineSeries* s, PlotSeries series, int index, double scale) {
    const std::vector<PlotPoint> points = h.Points(series, index, lo, kMaxDrawn);
    QList<QPointF> list;
    list.reserve(static_cast<qsizetype>(points.size()));
    for (const PlotPoint& p : points) list.append(QPointF(p.time_s, p.value * scale));
    s->replace(list);
    // A robot the frames have no figures of (not configured) takes no room in the legend.
    if (s->pen().style() == Qt::SolidLine)
      for (QLegendMarker* marker : s->chart()->legend()->markers(s))
        marker->setVisible(!list.isEmpty());
  };
  // Labels at whole multiples of a round step (0, 10, 20 ... for a minute).
  const double step = m.window_s <= 10    ? 2
                      : m.window_s <= 30  ? 5
                      : m.window_s <= 60  ? 10
                      : m.window_s <= 120 ? 20
                      : m.window_s <= 300 ? 60
                                          : 120;
  for (ChartParts& c : m.charts) {
    c.x->setRange(lo, hi);
    c.x->setTickAnchor(0);
    c.x->setTickInterval(step);
  }

  ChartParts& rate = m.charts[kRateChart];
  ChartParts& loss = m.charts[kLossChart];
  ChartParts& tick = m.charts[kTickChart];
  ChartParts& battery = m.charts[kBatteryChart];
  QStringList summary;
  for (int r = 0; r < kPlotRobots; ++r) {
    const auto i = static_cast<std::size_t>(r);
    fill(rate.series[i], PlotSeries::kRateHz, r, 1);
    fill(loss.series[i], PlotSeries::kLossPct, r, 1);
    fill(loss.series[kPlotRobots + i], PlotSeries::kDuplicates, r, 1);
    fill(battery.series[i], PlotSeries::kBatteryPct, r, 1);
    // The legend carries the window's figures: the mean rate is seed Figure 71's bar.
    const double mean_rate = h.Mean(PlotSeries::kRateHz, r, lo);
    rate.series[i]->setName(tr("R%1  %2 Hz").arg(r + 1).arg(Num(mean_rate, 1)));
    loss.series[i]->setName(tr("R%1  %2%  dup %3  late %4")
                                .arg(r + 1)
                                .arg(Num(h.Last(PlotSeries::kLossPct, r), 1))
                                .arg(Num(h.Last(PlotSeries::kDuplicates, r), 0))
                                .arg(Num(h.Last(PlotSeries::kLate, r), 0)));
    battery.series[i]->setName(
        tr("R%1  %2%").arg(r + 1).arg(Num(h.Last(PlotSeries::kBatteryPct, r), 0)));
    if (!std::isnan(mean_rate)) summary << tr("R%1 %2 Hz").arg(r + 1).arg(Num(mean_rate, 1));
  }
  for (int k = 0; k < kPlotStages; ++k) {
    QLineSeries* s = tick.series[static_cast<std::size_t>(k)];
    fill(s, PlotSeries::kTickUs, k, 1);
    s->setName(tr("%1  %2 us")
                   .arg(PlotStageKey(PlotStage(k)))
                   .arg(Num(h.Mean(PlotSeries::kTickUs, k, lo), 0)));
  }
  FitY(rate.y, rate.series, 0, kPlotRobots, 30);
  FitY(loss.y, loss.series, 0, kPlotRobots, 5);
  FitY(loss.y2, loss.series, kPlotRobots, 2 * kPlotRobots, 5);
  FitTick(tick, tr("Strategy tick time per stage"));
  m.summary->setText(h.empty() ? tr("no frames yet")
                               : tr("mean packet rate over the window: %1")
                                     .arg(summary.isEmpty() ? tr("no link figures")
                                                            : summary.join(QStringLiteral(", "))));
}

QList<QPointF> PlotsTab::DrawnPoints(Chart chart, int series) const {
  const ChartParts& c = impl_->charts[chart];
  if (series < 0 || static_cast<std::size_t>(series) >= c.series.size()) return {};
  return c.series[static_cast<std::size_t>(series)]->points();
}

QString PlotsTab::SeriesName(Chart chart, int series) const {
  const ChartParts& c = impl_->charts[chart];
  if (series < 0 || static_cast<std::size_t>(series) >= c.series.size()) return {};
  return c.series[static_cast<std::size_t>(series)]->name();
}

QString PlotsTab::Title(Chart chart) const {
  return impl_->charts[chart].chart->title();
}

double PlotsTab::YTop(Chart chart) const {
  return impl_->charts[chart].y->max();
}

std::pair<double, double> PlotsTab::TimeRange(Chart chart) const {
  const ChartParts& c = impl_->charts[chart];
  return {c.x->min(), c.x->max()};
}

QSize PlotsTab::ChartSize(Chart chart) const {
  return impl_->charts[chart].view->size();
}

QString PlotsTab::ExportPng(Chart chart, const QString& path) {
  if (chart < 0 || chart >= kChartCount) return tr("no chart %1").arg(static_cast<int>(chart));
  if (impl_->dirty) Render();
  const QPixmap picture = impl_->charts[chart].view->grab();
  if (picture.isNull()) return tr("cannot draw the chart");
  if (!picture.save(path, "PNG")) return tr("cannot write %1").arg(path);
  return {};
}

Tab* MakePlotsTab(Controller& controller) {
  return new PlotsTab(controller);
}

}  // namespace pbs::gui
