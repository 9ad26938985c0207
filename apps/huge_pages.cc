#include "huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace railvbi::app {

void RestartWithTransparentHugePages(char** argv) {
  constexpr const char* kName = "glibc.malloc.hugetlb";
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, kName) != nullptr) return;
  const std::string value = (tunables != nullptr && *tunables != '\0')
                                ? std::string(tunables) + ":" + kName + "=1"
                                : std::string(kName) + "=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc): go on with 4 KiB pages; child processes inherit the setting.
}

}  // namespace railvbi::app
