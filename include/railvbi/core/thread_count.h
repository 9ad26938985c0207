#ifndef RAILVBI_CORE_THREAD_COUNT_H_
#define RAILVBI_CORE_THREAD_COUNT_H_

#include <algorithm>
#include <thread>

namespace railvbi {

// The threads to use for a `requested` count: itself when positive, else the hardware's (at
// least 1, also where the hardware does not say).
inline int ThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace railvbi

#endif  // RAILVBI_CORE_THREAD_COUNT_H_
