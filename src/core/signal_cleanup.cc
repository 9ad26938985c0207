#include "railvbi/core/signal_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>

namespace railvbi {
namespace {

// Fixed storage: a signal handler may not allocate.
constexpr int kMaxPaths = 4096;
constexpr size_t kMaxPathLength = 1024;
struct RecordedPath {
  char path[kMaxPathLength];
  bool is_directory;
};
RecordedPath g_paths[kMaxPaths];
std::atomic<int> g_count{0};
std::mutex g_mutex;  // writers from several threads

// One hold at a time (the commits run on the main thread); lock-free atomics are
// async-signal-safe.
std::atomic<bool> g_held{false};
std::atomic<int> g_deferred{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

}  // namespace

void RemoveOnSignal(const std::string& path, bool is_directory) {
  std::lock_guard<std::mutex> lock(g_mutex);
  const int i = g_count.load(std::memory_order_relaxed);
  if (i >= kMaxPaths || path.size() >= kMaxPathLength) return;
  std::memcpy(g_paths[i].path, path.c_str(), path.size() + 1);
  g_paths[i].is_directory = is_directory;
  g_count.store(i + 1, std::memory_order_release);
}

void RemoveRecordedOnSignal() {
  const int n = g_count.load(std::memory_order_acquire);
  for (int i = 0; i < n; ++i)
    if (!g_paths[i].is_directory) ::unlink(g_paths[i].path);
  for (int i = n - 1; i >= 0; --i)
    if (g_paths[i].is_directory) ::rmdir(g_paths[i].path);
}

StopSignalHold::StopSignalHold() { g_held.store(true); }

StopSignalHold::~StopSignalHold() {
  g_held.store(false);
  // A signal after the store above runs its handler in full; one before it was deferred.
  const int deferred = g_deferred.exchange(0);
  if (deferred != 0) raise(deferred);
}

bool DeferStopSignal(int signal_number) {
  if (!g_held.load()) return false;
  g_deferred.store(signal_number);
  return true;
}

}  // namespace railvbi
