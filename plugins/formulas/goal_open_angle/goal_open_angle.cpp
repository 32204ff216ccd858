#include "goal_open_angle.h"

#include <algorithm>
#include <array>

namespace pbs::formulas {
namespace {

struct Interval {
  double lo, hi;
};

// Shadows are kept on the stack for the usual number of opponents; beyond that (a crowd in
// front of the goal) a heap buffer takes over, so any number of opponents works.
constexpr std::size_t kStackIntervals = 32;

double CoveredLength(Interval* shadows, std::size_t count) {
  std::sort(shadows, shadows + count,
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  double covered = 0;
  double lo = 0, hi = 0;
  bool open = false;
  for (std::size_t i = 0; i < count; ++i) {
    if (open && shadows[i].lo <= hi) {
      hi = std::max(hi, shadows[i].hi);
      continue;
    }
    if (open) covered += hi - lo;
    lo = shadows[i].lo;
    hi = shadows[i].hi;
    open = true;
  }
  if (open) covered += hi - lo;
  return covered;
}

}  // namespace

double GoalOpenAngle::OpenFraction(const sdk::ActionQuery& q, double r,
                                   std::vector<sdk::Influence>* explain) {
  const sdk::Field default_field;
  const double w = (q.field ? *q.field : default_field).goal_width_m;
  const double ahead = q.to.x - q.from.x;
  if (!(ahead > 0)) return 0;
  const double mouth_lo = std::atan2(q.to.y - w / 2 - q.from.y, ahead);
  const double mouth_hi = std::atan2(q.to.y + w / 2 - q.from.y, ahead);
  const double mouth = mouth_hi - mouth_lo;
  if (!(mouth > 0)) return 0;
  const sdk::Vec2 to_goal = q.to - q.from;

  std::array<Interval, kStackIntervals> stack;
  std::vector<Interval> heap;
  Interval* shadows = stack.data();
  if (q.opponents.size() > kStackIntervals) {
    heap.resize(q.opponents.size());
    shadows = heap.data();
  }
  std::size_t count = 0;
  for (std::size_t i = 0; i < q.opponents.size(); ++i) {
    const sdk::Vec2 o = q.opponents[i];
    if (!(o.x < q.to.x)) continue;
    const sdk::Vec2 v = o - q.from;
    if (!(v.Dot(to_goal) > 0)) continue;
    const double dist = std::sqrt(v.SquaredNorm());
    Interval s{mouth_lo, mouth_hi};
    if (dist > r) {
      const double phi = std::atan2(v.y, v.x);
      const double half = std::asin(r / dist);
      s = {std::max(phi - half, mouth_lo), std::min(phi + half, mouth_hi)};
      if (!(s.hi > s.lo)) continue;
    }
    shadows[count++] = s;
    if (explain) explain->push_back({static_cast<int>(i), dist, 1 - (s.hi - s.lo) / mouth});
  }
  if (count == 0) return 1;
  return std::clamp(1 - CoveredLength(shadows, count) / mouth, 0.0, 1.0);
}

double GoalOpenAngle::Probability(const sdk::ActionQuery& q, const sdk::Params& p,
                                  std::vector<sdk::Influence>* explain) const {
  const double tp =
      p[kPeak] * sdk::IdealDistanceCurve(sdk::ActionLength(q), p[kBestDistance], p[kDeviation]);
  return tp * OpenFraction(q, p[kRobotSize], explain);
}

}  // namespace pbs::formulas

PBS_REGISTER_PLUGIN(pbs::formulas::GoalOpenAngle, "goal_open_angle")
