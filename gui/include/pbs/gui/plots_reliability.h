// The Plots tab's reliability diagram: for the log the window replays (or one opened in the
// panel), every pass and shot its kick records hold, per formula, the probability the formula
// returned against what happened: per bin of the predicted probability the mean predicted, the
// observed fraction with its Wilson 95 % interval, and the count. The samples and the scores
// come from the calibration code `pbs calibrate` uses (pbs/core/calibration.h: ExtractSamples,
// RecordedReliabilities); the log is read on a thread of its own, so a long log does not stop the
// window. Not a fit: `pbs calibrate` fits and scores a held-out part (docs/calibration.md).
// Qt Charts stays in plots_reliability.cpp: this header names none of its types.
#pragma once

#include <QList>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <utility>

namespace pbs::gui {

class ReliabilityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ReliabilityPanel(QWidget* parent = nullptr);
  ~ReliabilityPanel() override;

  /// Starts reading `path`'s kicks (the previous read, if any, is abandoned).
  void Open(const QString& path);
  /// Opens the replayed log when the replay's log is new to the panel (the tab calls it with
  /// every replay frame it shows; a log opened since in the panel stays); "" does nothing.
  void Follow(const std::string& replay_log_path);
  /// Takes a finished read into the panel now (a timer does it a few times a second).
  void Poll();

  /// The log shown or being read ("" before any).
  QString path() const;
  bool loading() const;
  /// One line: reading (with the fraction), the samples found, or why there are none.
  QString status() const;
  /// One entry per formula the log's kicks name: "NAME (pass|shot)".
  QStringList formulas() const;
  int formula() const;
  void SelectFormula(int index);
  /// The drawn bins of the selected formula: (mean predicted, observed) per bin with samples,
  /// their intervals (low, high) and counts, in bin order.
  QList<QPointF> points() const;
  QList<std::pair<double, double>> intervals() const;
  QList<int> counts() const;
  /// The chart's title now (formula, samples, success rate, ECE).
  QString title() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void Draw();
};

}  // namespace pbs::gui
