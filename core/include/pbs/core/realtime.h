// Real-time scheduling for the threads that tick a strategy: a station whose 40 ms period must
// not slip when the laptop's desktop, a compiler or a log rotation wants the same core, and a
// match whose tick times should measure the strategy rather than its neighbours.
//
// EnterRealtime() locks the process's memory (mlockall: no page of it is paged out, so no tick
// waits for one to come back) and puts the calling thread under SCHED_FIFO: it runs whenever it
// is ready, before every ordinary thread, until it sleeps. Both need privilege: root,
// CAP_SYS_NICE and CAP_IPC_LOCK, or an rtprio and memlock limit (/etc/security/limits.conf,
// e.g. `@robots - rtprio 20` and `@robots - memlock unlimited`). What was refused is said, with
// the reason, and the thread goes on as it was: a station that cannot have real time still
// plays.
//
// The priority (1-99) is kept below the kernel's interrupt threads (50): the station's own
// datagrams must still be received. A SCHED_FIFO thread that never sleeps (a match played as
// fast as possible) leaves ordinary threads only what the kernel reserves for them (5 % of a
// core): meant for one measuring run, not for a batch on every core.
//
// @code
//   const pbs::RealtimeResult r = pbs::EnterRealtime(pbs::kRealtimePriority);
//   if (!r.ok()) std::cerr << "pbs station: " << r.error << "\n";  // plays on without it
// @endcode
#pragma once

#include <string>

namespace pbs {

/// The SCHED_FIFO priority the command line's --realtime asks for.
inline constexpr int kRealtimePriority = 20;

/// What EnterRealtime did.
struct RealtimeResult {
  bool fifo = false;    ///< the calling thread now runs under SCHED_FIFO
  bool locked = false;  ///< the process's memory is locked (now or by an earlier call)
  /// What was refused and why ("" when both held): "SCHED_FIFO 20 refused: Operation not
  /// permitted (needs root, CAP_SYS_NICE or an rtprio limit)".
  std::string error;
  bool ok() const { return fifo && locked; }
  /// "SCHED_FIFO 20, memory locked", or what held and what was refused.
  std::string Describe(int priority) const;
};

/// Locks the process's memory (once; current and future pages, where no memlock limit can be
/// reached: CAP_IPC_LOCK or an unlimited limit, else it is skipped and said) and puts the calling
/// thread under SCHED_FIFO at `priority` (1-99; another is refused with EINVAL, and then nothing
/// changes). Threads the caller starts afterwards inherit its policy. Never throws.
RealtimeResult EnterRealtime(int priority);

/// The calling thread's policy as text: "SCHED_FIFO 20", "SCHED_OTHER", ...
std::string ThreadSchedulingName();

/// True when the process's effective capabilities hold capability `bit` (linux/capability.h:
/// CAP_IPC_LOCK 14, CAP_SYS_NICE 23), from /proc/self/status.
bool HasCapability(int bit);

}  // namespace pbs
