// A mutex with priority inheritance, for locks that a real-time thread shares with ordinary ones.
#pragma once

#include <pthread.h>

namespace pbs {

/// A mutex whose holder runs at the priority of the highest thread waiting for it (POSIX
/// PTHREAD_PRIO_INHERIT). With `pbs station --realtime` the tick runs SCHED_FIFO and shares the
/// log recorder and the RefBox client's state with threads of ordinary scheduling: with a plain
/// mutex, a holder of ordinary priority can be kept off its CPU by any other ordinary thread
/// while the tick waits for it (priority inversion). Lockable, so std::lock_guard and
/// std::unique_lock take it, and std::condition_variable_any waits on it.
class PiMutex {
 public:
  PiMutex();
  ~PiMutex();
  PiMutex(const PiMutex&) = delete;
  PiMutex& operator=(const PiMutex&) = delete;

  void lock();
  void unlock();
  bool try_lock();
  /// Whether the mutex was made with priority inheritance (false only where the C library
  /// refused the protocol; it is then an ordinary mutex).
  bool inherits_priority() const { return inherits_; }

 private:
  pthread_mutex_t m_;
  bool inherits_ = false;
};

}  // namespace pbs
