#include "railvbi/core/thread_count.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <thread>

namespace railvbi {
namespace {

TEST(ThreadCount, APositiveRequestIsKept) {
  EXPECT_EQ(ThreadCount(3), 3);
  EXPECT_EQ(ThreadCount(1), 1);
}

// Issue 26: a batch scheduler's job (or taskset, a container's cpuset) may run on fewer CPUs than
// the machine has; "the hardware's" count is then the process's own.
TEST(ThreadCount, TheDefaultIsTheCpusThisProcessMayRunOn) {
  cpu_set_t original;
  ASSERT_EQ(sched_getaffinity(0, sizeof(original), &original), 0);
  EXPECT_EQ(ThreadCount(0), CPU_COUNT(&original));
  EXPECT_LE(ThreadCount(0), static_cast<int>(std::thread::hardware_concurrency()));
  // Pinned to one of them: one thread.
  int first = 0;
  while (!CPU_ISSET(first, &original)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  EXPECT_EQ(ThreadCount(0), 1);
  ASSERT_EQ(sched_setaffinity(0, sizeof(original), &original), 0);
  EXPECT_EQ(ThreadCount(0), CPU_COUNT(&original));
}

}  // namespace
}  // namespace railvbi
