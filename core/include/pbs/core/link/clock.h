// The time source of the robot link: receive times, timeouts and packet rates all read it, so
// tests and the in-process simulator can drive time by hand. Not a scheduler.
#pragma once

#include <functional>

namespace pbs::link {

/// Seconds on a monotonic scale (the origin does not matter).
using Clock = std::function<double()>;

/// std::chrono::steady_clock in seconds.
Clock SteadyClock();

/// A clock that moves only when told (tests, simulated time).
class ManualClock {
 public:
  explicit ManualClock(double start_s = 0) : now_s_(start_s) {}
  double now() const { return now_s_; }
  void Set(double t_s) { now_s_ = t_s; }
  void Advance(double dt_s) { now_s_ += dt_s; }
  /// A Clock reading this object (which must outlive it).
  Clock clock() const {
    return [this] { return now_s_; };
  }

 private:
  double now_s_;
};

}  // namespace pbs::link
