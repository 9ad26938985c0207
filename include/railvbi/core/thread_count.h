#ifndef RAILVBI_CORE_THREAD_COUNT_H_
#define RAILVBI_CORE_THREAD_COUNT_H_

#include <sched.h>

#include <algorithm>
#include <thread>

namespace railvbi {

// The threads to use for a `requested` count: itself when positive, else the CPUs this process
// may run on (its affinity mask: a batch scheduler's allocation, taskset, a container's cpuset),
// else the hardware's (at least 1, also where neither says).
inline int ThreadCount(int requested) {
  if (requested > 0) return requested;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof(allowed), &allowed) == 0 && CPU_COUNT(&allowed) > 0)
    return CPU_COUNT(&allowed);
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace railvbi

#endif  // RAILVBI_CORE_THREAD_COUNT_H_
