// Real-time scheduling (pbs/core/realtime.h). Each case runs in a child process (a death test):
// locking the memory lasts for the whole process, and the test binary's other cases should not
// run with it.

#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "pbs/core/realtime.h"
#include "realtime_rights.h"

namespace pbs {
namespace {

// Ends the child: 0 when `ok`, else 1 with `why` on stderr (what the death test matches).
[[noreturn]] void Exit(bool ok, const std::string& why) {
  if (!ok) std::fprintf(stderr, "%s\n", why.c_str());
  std::fflush(stderr);
  std::_Exit(ok ? 0 : 1);
}

TEST(RealtimeDeathTest, EnterRealtimeGivesTheThreadFifoOrSaysWhyNot) {
  const test::RealtimeRights may = test::RealtimeRightsOf(kRealtimePriority);
  EXPECT_EXIT(
      {
        const RealtimeResult r = EnterRealtime(kRealtimePriority);
        const std::string policy = ThreadSchedulingName();
        const std::string got = r.Describe(kRealtimePriority) + ", policy " + policy;
        // What the process may have, it gets; what it may not, is said.
        if (r.fifo != may.fifo || r.locked != may.lock) Exit(false, "rights differ: " + got);
        if (r.fifo != (policy == "SCHED_FIFO 20")) Exit(false, "policy: " + got);
        if (!r.fifo && r.error.find("SCHED_FIFO 20 refused: ") == std::string::npos)
          Exit(false, "no reason: " + got);
        if (!r.locked && r.error.find("memory lock") == std::string::npos)
          Exit(false, "no reason: " + got);
        Exit(!r.ok() || (r.error.empty() &&
                         r.Describe(kRealtimePriority) == "SCHED_FIFO 20, memory locked"),
             got);
      },
      testing::ExitedWithCode(0), "");
}

TEST(RealtimeDeathTest, AnImpossiblePriorityIsRefusedWithTheReason) {
  EXPECT_EXIT(
      {
        const RealtimeResult r = EnterRealtime(100);
        // Refused before anything changed: the memory is not locked either.
        Exit(!r.fifo && !r.locked && r.error == "SCHED_FIFO 100 refused: Invalid argument" &&
                 ThreadSchedulingName() == "SCHED_OTHER",
             r.Describe(100) + ", policy " + ThreadSchedulingName());
      },
      testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace pbs
