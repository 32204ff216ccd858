// What the Plots tab draws, kept apart from the drawing: one sample per frame the window takes
// (live or replayed) of every robot's packet rate, loss, duplicates, late reports and battery,
// and of the strategy tick's time per stage. The window feeds it every frame, also while the
// Plots tab is hidden, so the plots have their past when the tab is opened. Bounded: the oldest
// samples go first. A frame earlier than the last one (a replay seeking backwards) drops the
// samples from its time on, so the history always reads forwards in time.
// Not for computing link figures (the robot link does that; a sample copies Frame::link) nor for
// drawing (plots_tab.cpp). No Qt: unit-tested without a window.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace pbs::gui {

struct Frame;

/// The figures a sample holds. Per robot (index: robot id - 1) unless said.
enum class PlotSeries : std::uint8_t {
  kRateHz,      ///< distinct reports per second (RobotLinkStats::rate_hz)
  kLossPct,     ///< RobotLinkStats::loss_pct (none until the robot is first heard)
  kLost,        ///< sequence numbers never received, since the link's last reset
  kLate,        ///< reports that came after a newer one (dropped as stale)
  kDuplicates,  ///< datagrams dropped as DropReason::kDuplicate
  kBatteryPct,  ///< the newest report's diagnostics.battery_pct (none while lost)
  kTickUs,      ///< per stage (index: PlotStage), from the decision's "timing_us"
};

/// The strategy tick's stages, in the decision record's "timing_us" order.
enum class PlotStage : std::uint8_t { kFusion, kPlay, kTrees, kMaps, kAssignment, kTotal };
inline constexpr int kPlotStages = 6;
/// The key of a stage in "timing_us" ("fusion", ..., "total").
const char* PlotStageKey(PlotStage stage);

inline constexpr int kPlotRobots = 5;

/// One point of a series.
struct PlotPoint {
  double time_s = 0;
  double value = 0;
};

/// One moment. NaN marks a figure the frame did not have (no point is drawn for it).
struct PlotSample {
  double time_s = 0;
  std::array<float, kPlotRobots> rate_hz{}, loss_pct{}, battery_pct{};
  std::array<std::uint32_t, kPlotRobots> lost{}, late{}, duplicates{};
  std::array<bool, kPlotRobots> has_link{};  ///< the frame had link figures of this robot
  std::array<float, kPlotStages> tick_us{};
};

class PlotHistory {
 public:
  /// 15000 samples: the last 10 minutes at the robots' 25 Hz.
  explicit PlotHistory(std::size_t max_samples = 15000);

  /// Appends the frame's sample. A frame at the time of the last sample replaces it (the
  /// window shows one tick again when the view changes); an earlier one first drops every
  /// sample from its time on. A frame of another source (Frame::source: a log opened while
  /// live) starts the history afresh: two clocks do not share an axis.
  void Add(const Frame& frame);
  void Clear();

  std::size_t size() const { return samples_.size(); }
  bool empty() const { return samples_.empty(); }
  std::size_t max_samples() const { return max_samples_; }
  const PlotSample& at(std::size_t i) const { return samples_[i]; }
  /// Time of the first / newest sample (0 when empty).
  double first_time_s() const;
  double last_time_s() const;

  /// The points of one series from `from_s` on (index: robot id - 1, or the stage for kTickUs),
  /// skipping samples without the figure. With `max_points` > 1 and more samples than that, the
  /// series is thinned to the smallest and largest value of each of max_points / 2 equal
  /// stretches of samples, so a short drop (a robot lost for a moment) still shows.
  std::vector<PlotPoint> Points(PlotSeries series, int index, double from_s = -1e300,
                                std::size_t max_points = 0) const;
  /// The mean of a series from `from_s` on (NaN without points): the bar of seed Figure 71.
  double Mean(PlotSeries series, int index, double from_s = -1e300) const;
  /// The newest value of a series (NaN without one).
  double Last(PlotSeries series, int index) const;

  /// One figure of one sample (NaN when the sample lacks it).
  static double Value(const PlotSample& sample, PlotSeries series, int index);

 private:
  std::size_t First(double from_s) const;

  std::size_t max_samples_;
  std::deque<PlotSample> samples_;
  std::string source_;
};

}  // namespace pbs::gui
