#include "huge_pages.h"

#include <malloc.h>
#include <sys/auxv.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace railvbi::app {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";
constexpr const char* kRestarted = "RAILVBI_RESTARTED";

// Whether /proc/self/exe is the file this code was loaded from. Under a launcher (valgrind, the
// dynamic loader run as a program) it is the launcher, and exec'ing it would run the launcher
// with this program's arguments.
bool ThisProgramIsTheExecutable() {
  struct stat exe;
  if (stat("/proc/self/exe", &exe) != 0) return false;
  const auto here = reinterpret_cast<std::uintptr_t>(&ThisProgramIsTheExecutable);
  FILE* maps = std::fopen("/proc/self/maps", "r");
  if (maps == nullptr) return false;
  bool same = false;
  char line[4096];
  while (std::fgets(line, sizeof(line), maps) != nullptr) {
    unsigned long start = 0, end = 0, inode = 0;
    unsigned major_id = 0, minor_id = 0;
    // start-end perms offset major:minor inode path
    if (std::sscanf(line, "%lx-%lx %*s %*s %x:%x %lu", &start, &end, &major_id, &minor_id,
                    &inode) != 5) {
      continue;
    }
    if (here < start || here >= end) continue;
    same = inode == exe.st_ino && major_id == major(exe.st_dev) && minor_id == minor(exe.st_dev);
    break;
  }
  std::fclose(maps);
  return same;
}

}  // namespace

void RestartWithTransparentHugePages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (std::getenv(kRestarted) != nullptr || getauxval(AT_SECURE) != 0) return;
  if (tunables != nullptr && std::strstr(tunables, kTunable) != nullptr) return;
  if (!ThisProgramIsTheExecutable()) return;
  const std::string value = (tunables != nullptr && *tunables != '\0')
                                ? std::string(tunables) + ":" + kTunable + "=1"
                                : std::string(kTunable) + "=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0 || setenv(kRestarted, "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not restarted: go on with 4 KiB pages (child processes inherit the setting).
}

void KeepFreedMemoryForReuse() {
  constexpr int kLargestMmapThreshold = 32 * 1024 * 1024;
  mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

}  // namespace railvbi::app
