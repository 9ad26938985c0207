#ifndef RAILVBI_CORE_PARALLEL_FOR_H_
#define RAILVBI_CORE_PARALLEL_FOR_H_

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace railvbi {

// Runs body(0) ... body(count - 1) on up to `threads` threads (the calling thread among them),
// each taking the next index when it is free. With one thread (or one index), in order on the
// calling thread. `body` must not throw.
inline void ParallelFor(int count, int threads, const std::function<void(int)>& body) {
  const int workers = std::min(threads, count);
  if (workers <= 1) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) body(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace railvbi

#endif  // RAILVBI_CORE_PARALLEL_FOR_H_
