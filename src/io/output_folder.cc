#include "railvbi/io/output_folder.h"

#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <system_error>

#include "railvbi/core/input_error.h"

namespace railvbi {

namespace fs = std::filesystem;

namespace {

// What a signal handler removes: temporary files and the folders made for them, in the order
// they were made (the handler removes files first, then folders deepest first). Fixed storage:
// a handler may not allocate; registrations beyond it are not recorded.
constexpr int kMaxCleanupPaths = 4096;
constexpr size_t kMaxCleanupPathLength = 1024;
struct CleanupPath {
  char path[kMaxCleanupPathLength];
  bool is_directory;
};
CleanupPath g_cleanup[kMaxCleanupPaths];
std::atomic<int> g_cleanup_count{0};
std::mutex g_cleanup_mutex;  // writers from several threads

void RegisterForCleanup(const std::string& path, bool is_directory) {
  std::lock_guard<std::mutex> lock(g_cleanup_mutex);
  const int i = g_cleanup_count.load(std::memory_order_relaxed);
  if (i >= kMaxCleanupPaths || path.size() >= kMaxCleanupPathLength) return;
  std::memcpy(g_cleanup[i].path, path.c_str(), path.size() + 1);
  g_cleanup[i].is_directory = is_directory;
  g_cleanup_count.store(i + 1, std::memory_order_release);
}

}  // namespace

void OutputFolder::RemoveUncommittedOnSignal() {
  const int n = g_cleanup_count.load(std::memory_order_acquire);
  for (int i = 0; i < n; ++i)
    if (!g_cleanup[i].is_directory) ::unlink(g_cleanup[i].path);
  for (int i = n - 1; i >= 0; --i)
    if (g_cleanup[i].is_directory) ::rmdir(g_cleanup[i].path);
}

OutputFolder::OutputFolder(std::string dir, const std::vector<std::string>& files, bool force)
    : dir_(std::move(dir)), files_(files) {
  if (fs::exists(dir_) && !fs::is_directory(dir_)) {
    throw InputError(dir_ + ": cannot use it as the output folder (it is a file)");
  }
  if (force) return;
  for (const std::string& name : files) {
    if (fs::exists(fs::path(dir_) / name)) {
      throw InputError((fs::path(dir_) / name).string() +
                       ": exists; expected a fresh output folder (pass --force to replace it)");
    }
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ignored;
  for (const std::string& name : written_) fs::remove(TemporaryPath(name), ignored);
}

std::string OutputFolder::TemporaryPath(const std::string& name) const {
  const fs::path final_path = fs::path(dir_) / name;
  return (final_path.parent_path() /
          ("." + final_path.filename().string() + ".tmp-" + std::to_string(::getpid())))
      .string();
}

std::string OutputFolder::PrepareTemporary(const std::string& name) {
  std::error_code error;
  const fs::path parent = (fs::path(dir_) / name).parent_path();
  std::vector<fs::path> made;  // the folders this write makes, the outermost last
  for (fs::path p = parent; !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    made.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = made.rbegin(); it != made.rend(); ++it) RegisterForCleanup(it->string(), true);
  fs::create_directories(parent, error);
  if (error) {
    throw InputError(parent.string() + ": cannot create the output folder (" + error.message() +
                     ")");
  }
  written_.push_back(name);
  RegisterForCleanup(TemporaryPath(name), false);
  return TemporaryPath(name);
}

void OutputFolder::WriteFile(const std::string& name,
                             const std::function<void(const std::string& path)>& write) {
  write(PrepareTemporary(name));
}

void OutputFolder::Write(const std::string& name, const std::function<void(std::ostream&)>& write) {
  const std::string path = PrepareTemporary(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path + ": cannot create the file");
  write(out);
  out.flush();
  if (!out) throw InputError(path + ": writing failed (disk full?)");
}

void OutputFolder::RemoveEarlierOutputs() {
  std::error_code ignored;
  for (const std::string& name : files_) fs::remove(fs::path(dir_) / name, ignored);
  if (fs::is_directory(dir_, ignored) && fs::is_empty(dir_, ignored)) fs::remove(dir_, ignored);
}

void OutputFolder::Commit() {
  for (const std::string& name : written_) {
    std::error_code error;
    fs::rename(TemporaryPath(name), fs::path(dir_) / name, error);
    if (error) throw InputError((fs::path(dir_) / name).string() + ": " + error.message());
  }
  committed_ = true;
}

}  // namespace railvbi
