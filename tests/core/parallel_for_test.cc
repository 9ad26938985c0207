// ParallelFor runs every index once, on up to the threads asked for, and in order on one.

#include "railvbi/core/parallel_for.h"

#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace railvbi {
namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
  for (const int threads : {1, 2, 3, 8}) {
    for (const int count : {0, 1, 5, 100}) {
      std::vector<int> runs(count, 0);
      std::mutex mutex;
      std::set<std::thread::id> workers;
      ParallelFor(count, threads, [&](int i) {
        std::lock_guard<std::mutex> lock(mutex);
        ++runs[i];
        workers.insert(std::this_thread::get_id());
      });
      EXPECT_EQ(std::vector<int>(count, 1), runs) << threads << " threads, " << count;
      EXPECT_LE(static_cast<int>(workers.size()), std::min(threads, std::max(count, 1)));
    }
  }
}

TEST(ParallelFor, OneThreadRunsInOrderOnTheCaller) {
  std::vector<int> order;
  const std::thread::id caller = std::this_thread::get_id();
  ParallelFor(4, 1, [&](int i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace railvbi
