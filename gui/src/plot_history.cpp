#include "pbs/gui/plot_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pbs/gui/source.h"

namespace pbs::gui {

namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

float Number(const Json& object, const char* key) {
  if (!object.is_object()) return kNone;
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return kNone;
  return static_cast<float>(it->get<double>());
}

std::uint32_t Count(std::uint64_t n) {
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(n, 0xFFFFFFFFu));
}

PlotSample SampleOf(const Frame& frame) {
  PlotSample s;
  s.time_s = frame.time_s;
  s.rate_hz.fill(kNone);
  s.loss_pct.fill(kNone);
  s.battery_pct.fill(kNone);
  s.tick_us.fill(kNone);
  std::array<link::LinkState, kPlotRobots> state{};
  for (const link::RobotLinkStats& l : frame.link) {
    if (l.robot_id < 1 || l.robot_id > kPlotRobots) continue;
    const auto i = static_cast<std::size_t>(l.robot_id - 1);
    s.has_link[i] = true;
    state[i] = l.state;
    s.rate_hz[i] = static_cast<float>(l.rate_hz);
    // A robot never heard from has no loss to speak of (the link says 0).
    if (l.state != link::LinkState::kNeverSeen) s.loss_pct[i] = static_cast<float>(l.loss_pct);
    s.lost[i] = Count(l.lost);
    s.late[i] = Count(l.late);
    s.duplicates[i] = Count(l.drop(link::DropReason::kDuplicate));
  }
  // The frame keeps a quiet robot's last report: its battery is not known while it is lost.
  for (const RobotReport& r : frame.reports) {
    if (r.robot_id < 1 || r.robot_id > kPlotRobots) continue;
    const auto i = static_cast<std::size_t>(r.robot_id - 1);
    if (s.has_link[i] && state[i] != link::LinkState::kConnected) continue;
    s.battery_pct[i] = static_cast<float>(r.diagnostics.battery_pct);
  }
  if (frame.decision.is_object()) {
    const auto it = frame.decision.find("timing_us");
    if (it != frame.decision.end())
      for (int k = 0; k < kPlotStages; ++k)
        s.tick_us[static_cast<std::size_t>(k)] = Number(*it, PlotStageKey(PlotStage(k)));
  }
  return s;
}

}  // namespace

const char* PlotStageKey(PlotStage stage) {
  switch (stage) {
    case PlotStage::kFusion:
      return "fusion";
    case PlotStage::kPlay:
      return "play";
    case PlotStage::kTrees:
      return "trees";
    case PlotStage::kMaps:
      return "maps";
    case PlotStage::kAssignment:
      return "assignment";
    case PlotStage::kTotal:
      return "total";
  }
  return "?";
}

PlotHistory::PlotHistory(std::size_t max_samples)
    : max_samples_(std::max<std::size_t>(1, max_samples)) {}

void PlotHistory::Clear() {
  samples_.clear();
  source_.clear();
}

void PlotHistory::Add(const Frame& frame) {
  if (frame.source != source_) {
    samples_.clear();
    source_ = frame.source;
  }
  // Going back in time (a replay seek, or the same tick shown again): what came after it did
  // not happen yet.
  while (!samples_.empty() && samples_.back().time_s >= frame.time_s) samples_.pop_back();
  samples_.push_back(SampleOf(frame));
  while (samples_.size() > max_samples_) samples_.pop_front();
}

double PlotHistory::first_time_s() const {
  return samples_.empty() ? 0 : samples_.front().time_s;
}

double PlotHistory::last_time_s() const {
  return samples_.empty() ? 0 : samples_.back().time_s;
}

double PlotHistory::Value(const PlotSample& s, PlotSeries series, int index) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const int n = series == PlotSeries::kTickUs ? kPlotStages : kPlotRobots;
  if (index < 0 || index >= n) return kNan;
  const auto i = static_cast<std::size_t>(index);
  switch (series) {
    case PlotSeries::kRateHz:
      return s.rate_hz[i];
    case PlotSeries::kLossPct:
      return s.loss_pct[i];
    case PlotSeries::kLost:
      return s.has_link[i] ? s.lost[i] : kNan;
    case PlotSeries::kLate:
      return s.has_link[i] ? s.late[i] : kNan;
    case PlotSeries::kDuplicates:
      return s.has_link[i] ? s.duplicates[i] : kNan;
    case PlotSeries::kBatteryPct:
      return s.battery_pct[i];
    case PlotSeries::kTickUs:
      return s.tick_us[i];
  }
  return kNan;
}

std::size_t PlotHistory::First(double from_s) const {
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), from_s,
                                   [](const PlotSample& s, double t) { return s.time_s < t; });
  return static_cast<std::size_t>(it - samples_.begin());
}

std::vector<PlotPoint> PlotHistory::Points(PlotSeries series, int index, double from_s,
                                           std::size_t max_points) const {
  const std::size_t first = First(from_s), n = samples_.size() - first;
  std::vector<PlotPoint> out;
  if (max_points < 2 || n <= max_points) {
    out.reserve(n);
    for (std::size_t i = first; i < samples_.size(); ++i) {
      const double v = Value(samples_[i], series, index);
      if (!std::isnan(v)) out.push_back({samples_[i].time_s, v});
    }
    return out;
  }
  // Smallest and largest of each stretch of samples, in time order.
  const std::size_t buckets = max_points / 2;
  out.reserve(2 * buckets);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = first + b * n / buckets, hi = first + (b + 1) * n / buckets;
    std::size_t mn = hi, mx = hi;
    double vmn = 0, vmx = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const double v = Value(samples_[i], series, index);
      if (std::isnan(v)) continue;
      if (mn == hi || v < vmn) mn = i, vmn = v;
      if (mx == hi || v > vmx) mx = i, vmx = v;
    }
    if (mn == hi) continue;
    const std::size_t a = std::min(mn, mx), z = std::max(mn, mx);
    out.push_back({samples_[a].time_s, a == mn ? vmn : vmx});
    if (z != a) out.push_back({samples_[z].time_s, z == mn ? vmn : vmx});
  }
  return out;
}

double PlotHistory::Mean(PlotSeries series, int index, double from_s) const {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = First(from_s); i < samples_.size(); ++i) {
    const double v = Value(samples_[i], series, index);
    if (std::isnan(v)) continue;
    sum += v;
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(n);
}

double PlotHistory::Last(PlotSeries series, int index) const {
  for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
    const double v = Value(*it, series, index);
    if (!std::isnan(v)) return v;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace pbs::gui
