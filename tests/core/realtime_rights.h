// What the test process may get of pbs/core/realtime.h, for tests that expect exactly that.
#pragma once

#include <sys/resource.h>

#include "pbs/core/realtime.h"

namespace pbs::test {

/// What this process may get of pbs/core/realtime.h: SCHED_FIFO `priority` (CAP_SYS_NICE, or an
/// rtprio limit that high) and a memory lock (CAP_IPC_LOCK, or an unlimited memlock limit). Root
/// in a container may have neither.
struct RealtimeRights {
  bool fifo = false, lock = false;
};
inline RealtimeRights RealtimeRightsOf(int priority) {
  rlimit rtprio{}, memlock{};
  getrlimit(RLIMIT_RTPRIO, &rtprio);
  getrlimit(RLIMIT_MEMLOCK, &memlock);
  RealtimeRights r;
  r.fifo = HasCapability(23) || rtprio.rlim_cur == RLIM_INFINITY ||
           rtprio.rlim_cur >= static_cast<rlim_t>(priority);
  r.lock = HasCapability(14) || memlock.rlim_cur == RLIM_INFINITY;
  return r;
}

}  // namespace pbs::test
