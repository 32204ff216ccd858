// F5, the Plots tab (issue 10; seed 9.2, Figure 71): over a time window that follows the newest
// frame, every robot's packet rate, its loss and duplicates, the strategy tick's time per stage
// and every robot's battery, live and in replay; any chart exported as a PNG. The history lives
// in a PlotHistory fed by Collect() with every frame (the tab may be hidden); the charts are
// redrawn from it only while the tab is visible, a few times a second. Below them, the
// reliability diagram of the replayed log's passes and shots, or of a log opened there
// (ReliabilityPanel, pbs/gui/plots_reliability.h).
// Not for computing figures: they come from the frames (link stats, reports, decision record).
// Qt Charts stays in plots_tab.cpp: this header names none of its types.
#pragma once

#include <QList>
#include <QPointF>
#include <QSize>
#include <QString>
#include <memory>
#include <utility>

#include "pbs/gui/main_window.h"
#include "pbs/gui/plot_history.h"

namespace pbs::gui {

class ReliabilityPanel;

class PlotsTab : public Tab {
  Q_OBJECT
 public:
  /// The charts, top-left to bottom-right.
  enum Chart : int { kRateChart, kLossChart, kTickChart, kBatteryChart, kChartCount };

  explicit PlotsTab(Controller& controller, QWidget* parent = nullptr);
  ~PlotsTab() override;

  void ShowFrame(const std::shared_ptr<const Frame>& frame) override;
  void Collect(const Frame& frame) override;
  /// Waits, handling events, until the reliability panel has read its log.
  void WaitForContent(int timeout_ms) override;

  /// The reliability diagram under the charts (it follows the replayed log when shown).
  ReliabilityPanel& reliability();

  const PlotHistory& history() const;
  /// Seconds of history the time axes show (the window control).
  double window_s() const;
  void SetWindow(double seconds);
  /// Redraws every chart from the history now (ShowFrame does it a few times a second).
  void Render();
  /// How many times the charts were redrawn.
  int renders() const;

  /// The points one series of a chart shows now. Series: robot id - 1 (rate, battery; loss,
  /// then 5 + robot id - 1 for its duplicates), PlotStage (tick time, in us).
  QList<QPointF> DrawnPoints(Chart chart, int series) const;
  /// The legend text of that series.
  QString SeriesName(Chart chart, int series) const;
  /// The chart's title now (the tick chart names a peak it leaves off its scale).
  QString Title(Chart chart) const;
  /// The y axis' top now (the loss chart's loss axis).
  double YTop(Chart chart) const;
  /// The time axis' range now.
  std::pair<double, double> TimeRange(Chart chart) const;
  /// The chart's size on screen (what an export writes).
  QSize ChartSize(Chart chart) const;
  /// Writes the chart, as shown, to `path` as a PNG. Returns "" or why it could not.
  QString ExportPng(Chart chart, const QString& path);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::gui
