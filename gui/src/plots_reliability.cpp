#include "pbs/gui/plots_reliability.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QPushButton>
#include <QScatterSeries>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "pbs/core/calibration.h"
#include "pbs/core/error.h"
#include "pbs/core/recorder.h"

namespace pbs::gui {

namespace {

/// One read of a log, shared by the panel and the thread that reads it.
struct Job {
  std::string path;
  std::atomic<double> fraction{0};
  std::atomic<bool> cancel{false};
  std::atomic<bool> done{false};
  // Written by the thread before `done`, read by the panel after.
  std::vector<RecordedReliability> formulas;
  SampleSet set;
  std::string error;
};

struct Cancelled {};

void Read(Job& job) {
  try {
    LogReader reader(job.path);
    ExtractSamples(reader, job.set, [&job](double f) {
      if (job.cancel.load()) throw Cancelled{};
      job.fraction.store(f);
    });
    job.formulas = RecordedReliabilities(job.set);
  } catch (const Cancelled&) {
    job.error = "abandoned";
  } catch (const std::exception& e) {
    job.error = e.what();
  }
  job.done.store(true);
}

QString Num(double v, int decimals) {
  return QString::number(v, 'f', decimals);
}

}  // namespace

struct ReliabilityPanel::Impl {
  std::shared_ptr<Job> job;  // the newest read
  std::thread thread;
  std::vector<RecordedReliability> shown;
  QString path, status;
  std::string followed;  // the replayed log Follow() opened last
  QComboBox* formula_box = nullptr;
  QLabel* status_label = nullptr;
  QChart* chart = nullptr;
  QChartView* view = nullptr;
  QValueAxis* x = nullptr;
  QValueAxis* y = nullptr;
  QLineSeries* diagonal = nullptr;
  QScatterSeries* observed = nullptr;
  std::vector<QLineSeries*> bars;  // one interval bar per drawn bin
  QTableWidget* table = nullptr;
  QTimer* timer = nullptr;
  QList<QPointF> points;
  QList<std::pair<double, double>> intervals;
  QList<int> counts;

  void Stop() {
    if (job) job->cancel.store(true);
    if (thread.joinable()) thread.join();
  }
};

ReliabilityPanel::ReliabilityPanel(QWidget* parent)
    : QWidget(parent), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Reliability of the log's passes and shots"), this));
  m.formula_box = new QComboBox(this);
  m.formula_box->setObjectName("plots-reliability-formula");
  m.formula_box->setFocusPolicy(Qt::NoFocus);
  m.formula_box->setMinimumContentsLength(24);
  bar->addWidget(m.formula_box);
  auto* open = new QPushButton(tr("Open log..."), this);
  open->setObjectName("plots-reliability-open");
  open->setFocusPolicy(Qt::NoFocus);
  bar->addWidget(open);
  m.status_label = new QLabel(tr("no log: replay one, or open one here"), this);
  m.status_label->setObjectName("plots-reliability-status");
  bar->addWidget(m.status_label, 1);
  layout->addLayout(bar);

  auto* row = new QHBoxLayout;
  m.chart = new QChart;
  m.chart->setMargins(QMargins(4, 2, 4, 2));
  m.chart->setBackgroundRoundness(0);
  m.chart->setAnimationOptions(QChart::NoAnimation);
  m.chart->legend()->setAlignment(Qt::AlignRight);
  QFont tf = m.chart->titleFont();
  tf.setPointSizeF(10);
  tf.setBold(true);
  m.chart->setTitleFont(tf);
  m.x = new QValueAxis;
  m.x->setTitleText(tr("predicted (the formula at the kick)"));
  m.y = new QValueAxis;
  m.y->setTitleText(tr("observed"));
  for (QValueAxis* a : {m.x, m.y}) {
    a->setRange(0, 1);
    a->setTickCount(6);
    a->setLabelFormat("%.1f");
    QFont f = a->labelsFont();
    f.setPointSizeF(8);
    a->setLabelsFont(f);
    QFont t = a->titleFont();
    t.setPointSizeF(8);
    t.setBold(false);
    a->setTitleFont(t);
  }
  m.chart->addAxis(m.x, Qt::AlignBottom);
  m.chart->addAxis(m.y, Qt::AlignLeft);
  m.diagonal = new QLineSeries(m.chart);
  m.diagonal->setName(tr("perfectly calibrated"));
  QPen grey(QColor(150, 150, 150));
  grey.setStyle(Qt::DashLine);
  m.diagonal->setPen(grey);
  m.diagonal->append(0, 0);
  m.diagonal->append(1, 1);
  m.chart->addSeries(m.diagonal);
  m.observed = new QScatterSeries(m.chart);
  m.observed->setName(tr("observed per bin (95 % interval)"));
  m.observed->setColor(QColor(30, 60, 200));
  m.observed->setMarkerSize(9);
  m.chart->addSeries(m.observed);
  for (QAbstractSeries* s :
       {static_cast<QAbstractSeries*>(m.diagonal), static_cast<QAbstractSeries*>(m.observed)}) {
    s->attachAxis(m.x);
    s->attachAxis(m.y);
  }
  m.view = new QChartView(m.chart, this);
  m.view->setRenderHint(QPainter::Antialiasing);
  m.view->setMinimumSize(300, 200);
  row->addWidget(m.view, 3);
  m.table = new QTableWidget(0, 5, this);
  m.table->setObjectName("plots-reliability-table");
  m.table->setHorizontalHeaderLabels(
      {tr("bin"), tr("count"), tr("predicted"), tr("observed"), tr("95 % interval")});
  m.table->verticalHeader()->setVisible(false);
  m.table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m.table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m.table->setMinimumWidth(300);
  row->addWidget(m.table, 2);
  layout->addLayout(row, 1);

  m.timer = new QTimer(this);
  m.timer->setInterval(100);
  connect(m.timer, &QTimer::timeout, this, &ReliabilityPanel::Poll);
  connect(m.formula_box, &QComboBox::currentIndexChanged, this, [this] { Draw(); });
  connect(open, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getOpenFileName(this, tr("Open a log"), QString(), tr("PBS logs (*.pbslog)"));
    if (!file.isEmpty()) Open(file);
  });
  Draw();
}

ReliabilityPanel::~ReliabilityPanel() {
  impl_->Stop();
}

void ReliabilityPanel::Open(const QString& path) {
  Impl& m = *impl_;
  m.Stop();
  m.job = std::make_shared<Job>();
  m.job->path = path.toStdString();
  m.path = path;
  m.status = tr("reading %1 ...").arg(path);
  m.status_label->setText(m.status);
  m.thread = std::thread([job = m.job] { Read(*job); });
  m.timer->start();
}

void ReliabilityPanel::Follow(const std::string& replay_log_path) {
  if (replay_log_path.empty() || replay_log_path == impl_->followed) return;
  impl_->followed = replay_log_path;
  Open(QString::fromStdString(replay_log_path));
}

void ReliabilityPanel::Poll() {
  Impl& m = *impl_;
  if (!m.job) return;
  if (!m.job->done.load()) {
    m.status =
        tr("reading %1 ... %2 %").arg(m.path).arg(static_cast<int>(m.job->fraction.load() * 100));
    m.status_label->setText(m.status);
    return;
  }
  m.timer->stop();
  if (m.thread.joinable()) m.thread.join();
  const Job& j = *m.job;
  m.shown = j.formulas;
  if (!j.error.empty()) {
    m.status = QString::fromStdString(j.error);
  } else if (m.shown.empty()) {
    // Why there are none: the problems ExtractSamples named (a log without kick records...).
    QStringList why;
    for (const std::string& p : j.set.problems) why << QString::fromStdString(p);
    m.status = tr("no pass or shot samples in %1%2")
                   .arg(m.path)
                   .arg(why.isEmpty() ? QString() : QStringLiteral(": ") + why.join("; "));
  } else {
    int samples = 0;
    for (const auto& f : m.shown) samples += f.scores.samples;
    m.status = tr("%1: %2 kick records, %3 samples (%4 without an outcome, %5 dropped)")
                   .arg(m.path)
                   .arg(j.set.kick_records)
                   .arg(samples)
                   .arg(j.set.unresolved)
                   .arg(j.set.bad_records);
  }
  m.status_label->setText(m.status);
  m.job.reset();
  const QSignalBlocker block(m.formula_box);
  m.formula_box->clear();
  for (const auto& f : m.shown)
    m.formula_box->addItem(
        QString("%1 (%2)").arg(QString::fromStdString(f.name)).arg(ToString(f.kind)));
  Draw();
}

void ReliabilityPanel::Draw() {
  Impl& m = *impl_;
  for (QLineSeries* s : m.bars) {
    m.chart->removeSeries(s);
    delete s;
  }
  m.bars.clear();
  m.points.clear();
  m.intervals.clear();
  m.counts.clear();
  m.table->setRowCount(0);
  const int i = m.formula_box->currentIndex();
  if (i < 0 || i >= static_cast<int>(m.shown.size())) {
    m.observed->clear();
    m.chart->setTitle(tr("Reliability: no samples"));
    return;
  }
  const RecordedReliability& f = m.shown[static_cast<std::size_t>(i)];
  const QColor ink(30, 60, 200);
  for (const ReliabilityBin& b : f.scores.bins) {
    if (b.count == 0) continue;
    m.points << QPointF(b.predicted, b.observed);
    m.intervals << std::make_pair(b.ci_lo, b.ci_hi);
    m.counts << b.count;
    auto* bar = new QLineSeries(m.chart);
    QPen pen(ink);
    pen.setWidthF(1.5);
    bar->setPen(pen);
    bar->append(b.predicted, b.ci_lo);
    bar->append(b.predicted, b.ci_hi);
    m.chart->addSeries(bar);
    bar->attachAxis(m.x);
    bar->attachAxis(m.y);
    for (QLegendMarker* marker : m.chart->legend()->markers(bar)) marker->setVisible(false);
    m.bars.push_back(bar);
    const int row = m.table->rowCount();
    m.table->insertRow(row);
    const QStringList cells = {QString("[%1, %2)").arg(Num(b.lo, 1), Num(b.hi, 1)),
                               QString::number(b.count), Num(b.predicted, 3), Num(b.observed, 3),
                               QString("[%1, %2]").arg(Num(b.ci_lo, 3), Num(b.ci_hi, 3))};
    for (int c = 0; c < cells.size(); ++c) m.table->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  m.observed->replace(m.points);
  m.chart->setTitle(tr("%1 (%2): %3 samples, %4 % succeeded, ECE %5, Brier %6")
                        .arg(QString::fromStdString(f.name))
                        .arg(ToString(f.kind))
                        .arg(f.scores.samples)
                        .arg(Num(f.scores.base_rate * 100, 1))
                        .arg(Num(f.scores.ece, 3))
                        .arg(Num(f.scores.brier, 3)));
}

QString ReliabilityPanel::path() const {
  return impl_->path;
}
bool ReliabilityPanel::loading() const {
  return impl_->job != nullptr;
}
QString ReliabilityPanel::status() const {
  return impl_->status;
}
QStringList ReliabilityPanel::formulas() const {
  QStringList out;
  for (int i = 0; i < impl_->formula_box->count(); ++i) out << impl_->formula_box->itemText(i);
  return out;
}
int ReliabilityPanel::formula() const {
  return impl_->formula_box->currentIndex();
}
void ReliabilityPanel::SelectFormula(int index) {
  impl_->formula_box->setCurrentIndex(index);  // draws through the signal
}
QList<QPointF> ReliabilityPanel::points() const {
  return impl_->points;
}
QList<std::pair<double, double>> ReliabilityPanel::intervals() const {
  return impl_->intervals;
}
QList<int> ReliabilityPanel::counts() const {
  return impl_->counts;
}
QString ReliabilityPanel::title() const {
  return impl_->chart->title();
}

}  // namespace pbs::gui
