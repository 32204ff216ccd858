#include "pbs/core/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace pbs {

namespace {

std::string Reason(int err) {
  std::string r = std::strerror(err);
  if (err == EPERM) r += " (needs root, CAP_SYS_NICE or an rtprio limit)";
  return r;
}

// mlockall once per process; its outcome is kept for later callers. Future pages are locked
// only where no limit can be reached (CAP_IPC_LOCK or an unlimited memlock limit): with a
// limit, a later allocation past it would fail, and the station would stop rather than play on.
struct MemoryLock {
  bool locked = false;
  std::string error;
};

const MemoryLock& LockMemoryOnce() {
  static const MemoryLock lock = [] {
    MemoryLock m;
    constexpr int kCapIpcLock = 14;
    rlimit limit{};
    const bool unlimited =
        getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
    if (!unlimited && !HasCapability(kCapIpcLock)) {
      m.error = "memory lock skipped: the memlock limit is " +
                std::to_string(limit.rlim_cur / 1024) +
                " KiB (needs root with CAP_IPC_LOCK, or `memlock unlimited`)";
      return m;
    }
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      m.locked = true;
    else
      m.error = std::string("memory lock refused: ") + std::strerror(errno);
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
  if (priority < sched_get_priority_min(SCHED_FIFO) ||
      priority > sched_get_priority_max(SCHED_FIFO)) {
    r.error.append("SCHED_FIFO ").append(std::to_string(priority)).append(" refused: ");
    r.error += Reason(EINVAL);
    return r;  // nothing changed, the memory not locked either
  }
  const MemoryLock& lock = LockMemoryOnce();
  r.locked = lock.locked;
  r.error = lock.error;
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (err == 0) {
    r.fifo = true;
  } else {
    if (!r.error.empty()) r.error += "; ";
    r.error.append("SCHED_FIFO ").append(std::to_string(priority)).append(" refused: ");
    r.error += Reason(err);
  }
  return r;
}

bool HasCapability(int bit) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("CapEff:", 0) == 0) {
      try {
        return (std::stoull(line.substr(7), nullptr, 16) >> bit) & 1;
      } catch (const std::exception&) {
        return false;
      }
    }
  return false;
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

}  // namespace pbs
