// The CPU time of the calling thread, for figures that must not count time it was not running
// (a match's cost per core, a tick that was preempted rather than slow).
#pragma once

#include <ctime>

namespace pbs {

/// Seconds of CPU the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace pbs
