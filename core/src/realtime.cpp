#include "pbs/core/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace pbs {

namespace {

std::string Reason(int err) {
  std::string r = std::strerror(err);
  if (err == EPERM) r += " (needs root, CAP_SYS_NICE or an rtprio limit)";
  return r;
}

// mlockall once per process; its outcome is kept for later callers.
struct MemoryLock {
  bool locked = false;
  int error = 0;
};

const MemoryLock& LockMemoryOnce() {
  static const MemoryLock lock = [] {
    MemoryLock m;
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      m.locked = true;
    else
      m.error = errno;
    return m;
  }();
  return lock;
}

std::string PolicyName(int policy) {
  switch (policy) {
    case SCHED_OTHER:
      return "SCHED_OTHER";
    case SCHED_FIFO:
      return "SCHED_FIFO";
    case SCHED_RR:
      return "SCHED_RR";
    case SCHED_BATCH:
      return "SCHED_BATCH";
    case SCHED_IDLE:
      return "SCHED_IDLE";
    default:
      return std::string("policy ").append(std::to_string(policy));
  }
}

}  // namespace

std::string RealtimeResult::Describe(int priority) const {
  std::string out;
  if (fifo) out = std::string("SCHED_FIFO ").append(std::to_string(priority));
  if (locked) out += std::string(out.empty() ? "" : ", ") + "memory locked";
  if (!error.empty()) out += std::string(out.empty() ? "" : "; ") + error;
  return out;
}

RealtimeResult EnterRealtime(int priority) {
  RealtimeResult r;
  const MemoryLock& lock = LockMemoryOnce();
  r.locked = lock.locked;
  if (!lock.locked)
    r.error = std::string("memory lock refused: ") + std::strerror(lock.error) +
              (lock.error == ENOMEM || lock.error == EPERM
                   ? " (needs root, CAP_IPC_LOCK or a memlock limit)"
                   : "");
  sched_param p{};
  p.sched_priority = priority;
  const int err = priority >= sched_get_priority_min(SCHED_FIFO) &&
                          priority <= sched_get_priority_max(SCHED_FIFO)
                      ? pthread_setschedparam(pthread_self(), SCHED_FIFO, &p)
                      : EINVAL;
  if (err == 0) {
    r.fifo = true;
  } else {
    if (!r.error.empty()) r.error += "; ";
    r.error.append("SCHED_FIFO ").append(std::to_string(priority)).append(" refused: ");
    r.error += Reason(err);
  }
  return r;
}

std::string ThreadSchedulingName() {
  int policy = 0;
  sched_param p{};
  if (pthread_getschedparam(pthread_self(), &policy, &p) != 0) return "unknown";
  std::string out = PolicyName(policy);
  if (policy == SCHED_FIFO || policy == SCHED_RR)
    out.append(" ").append(std::to_string(p.sched_priority));
  return out;
}

ScopedRealtime::ScopedRealtime(int priority) {
  if (priority <= 0) return;
  sched_param p{};
  if (pthread_getschedparam(pthread_self(), &old_policy_, &p) == 0) {
    old_priority_ = p.sched_priority;
    restore_ = true;
  }
  result_ = EnterRealtime(priority);
  restore_ = restore_ && result_.fifo;
}

ScopedRealtime::~ScopedRealtime() {
  if (!restore_) return;
  sched_param p{};
  p.sched_priority = old_priority_;
  pthread_setschedparam(pthread_self(), old_policy_, &p);
}

}  // namespace pbs
