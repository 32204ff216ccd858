#include "pbs/core/pi_mutex.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "realtime_rights.h"

namespace pbs {
namespace {

TEST(PiMutex, IsALockableThatExcludesOtherThreads) {
  PiMutex m;
  EXPECT_TRUE(m.inherits_priority());
  {
    std::lock_guard lock(m);
    bool other_got_it = true;
    std::thread([&] { other_got_it = m.try_lock(); }).join();
    EXPECT_FALSE(other_got_it);
  }
  EXPECT_TRUE(m.try_lock());
  m.unlock();
}

// The scheduling priority a thread runs at now, boosts included: field 18 of its stat line
// (-1 - rt_priority for a real-time thread, 20 + nice for an ordinary one).
int EffectivePriority(pid_t tid) {
  std::ifstream in("/proc/self/task/" + std::to_string(tid) + "/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));  // after "(name) "
  std::string f;
  for (int i = 3; i <= 18; ++i) fields >> f;
  return std::stoi(f);
}

// A thread of ordinary scheduling holds `M`; a SCHED_FIFO thread of priority 20 then waits for
// it. Returns the holder's priority while the real-time thread waits, or nullopt when the system
// refused the waiter SCHED_FIFO (a control group without real-time time, say).
template <class M>
std::optional<int> HolderPriorityWhileARealtimeThreadWaits() {
  M m;
  std::atomic<pid_t> holder_tid{0};
  std::atomic<bool> release{false};
  std::thread holder([&] {
    std::lock_guard lock(m);
    holder_tid = static_cast<pid_t>(::syscall(SYS_gettid));
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  while (holder_tid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::atomic<bool> started{false}, fifo{false};
  std::thread waiter([&] {
    const sched_param p{20};
    fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    started = true;
    if (fifo) {
      std::lock_guard lock(m);  // blocks until the holder lets go
    }
  });
  while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!fifo) {
    release = true;
    holder.join();
    waiter.join();
    return std::nullopt;
  }
  int seen = EffectivePriority(holder_tid);
  for (int i = 0; i < 200 && seen >= 0; ++i) {  // the waiter may not have blocked yet
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    seen = EffectivePriority(holder_tid);
  }
  release = true;
  holder.join();
  waiter.join();
  return seen;
}

// What the real-time station relies on: the log recorder's holder, of ordinary priority, runs
// at the tick's priority while the tick waits for it. A plain mutex leaves it where it was.
TEST(PiMutex, AHolderRunsAtThePriorityOfARealtimeWaiter) {
  if (!test::RealtimeRightsOf(20).fifo) GTEST_SKIP() << "no right to SCHED_FIFO here";
  if (!PiMutex().inherits_priority()) GTEST_SKIP() << "the C library refused PTHREAD_PRIO_INHERIT";
  const std::optional<int> inherited = HolderPriorityWhileARealtimeThreadWaits<PiMutex>();
  if (!inherited) GTEST_SKIP() << "SCHED_FIFO refused by the system";
  EXPECT_EQ(*inherited, -1 - 20);
  EXPECT_GE(HolderPriorityWhileARealtimeThreadWaits<std::mutex>().value_or(0), 0);
}

}  // namespace
}  // namespace pbs
