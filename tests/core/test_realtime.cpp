// Real-time scheduling (pbs/core/realtime.h). Each case runs in a child process (a death test):
// locking the memory lasts for the whole process, and the test binary's other cases should not
// run with it.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "pbs/core/realtime.h"

namespace pbs {
namespace {

// Ends the child: 0 when `ok`, else 1 with `why` on stderr (what the death test matches).
[[noreturn]] void Exit(bool ok, const std::string& why) {
  if (!ok) std::fprintf(stderr, "%s\n", why.c_str());
  std::fflush(stderr);
  std::_Exit(ok ? 0 : 1);
}

TEST(RealtimeDeathTest, EnterRealtimeGivesTheThreadFifoOrSaysWhyNot) {
  EXPECT_EXIT(
      {
        const RealtimeResult r = EnterRealtime(kRealtimePriority);
        const std::string policy = ThreadSchedulingName();
        if (geteuid() == 0)  // root may: both must hold
          Exit(r.ok() && r.error.empty() && policy == "SCHED_FIFO 20" &&
                   r.Describe(kRealtimePriority) == "SCHED_FIFO 20, memory locked",
               "as root: " + r.Describe(kRealtimePriority) + ", policy " + policy);
        // Without privilege: what was refused, and the thread as it was.
        Exit(!r.ok() && r.error.find("refused") != std::string::npos &&
                 (r.fifo || policy == "SCHED_OTHER"),
             "unprivileged: " + r.Describe(kRealtimePriority) + ", policy " + policy);
      },
      testing::ExitedWithCode(0), "");
}

TEST(RealtimeDeathTest, AnImpossiblePriorityIsRefusedWithTheReason) {
  EXPECT_EXIT(
      {
        const RealtimeResult r = EnterRealtime(100);
        Exit(!r.fifo && !r.ok() &&
                 r.error.find("SCHED_FIFO 100 refused: Invalid argument") != std::string::npos &&
                 ThreadSchedulingName() == "SCHED_OTHER",
             r.Describe(100) + ", policy " + ThreadSchedulingName());
      },
      testing::ExitedWithCode(0), "");
}

TEST(RealtimeDeathTest, ScopedRealtimeGivesTheThreadItsPolicyBack) {
  EXPECT_EXIT(
      {
        std::string inside;
        {
          const ScopedRealtime scope(kRealtimePriority);
          inside = ThreadSchedulingName();
          if (scope.result().fifo != (inside == "SCHED_FIFO 20")) Exit(false, "inside: " + inside);
        }
        if (geteuid() == 0 && inside != "SCHED_FIFO 20") Exit(false, "as root, inside: " + inside);
        Exit(ThreadSchedulingName() == "SCHED_OTHER", "after: " + ThreadSchedulingName());
      },
      testing::ExitedWithCode(0), "");
}

TEST(Realtime, PriorityZeroLeavesTheThreadAlone) {
  const ScopedRealtime scope(0);
  EXPECT_FALSE(scope.result().fifo);
  EXPECT_FALSE(scope.result().locked);
  EXPECT_EQ(scope.result().error, "");
  EXPECT_EQ(ThreadSchedulingName(), "SCHED_OTHER");
}

}  // namespace
}  // namespace pbs
