// A run stopped midway (SIGINT, SIGTERM) leaves its output folder as it was before the run
// (issue 10): `simulate` (19 MB of output at 10 kHz) is stopped at delays spread over its run
// time; after each stop the folder is as before: absent for a fresh run, the earlier complete
// outputs, byte for byte, for a forced rerun, and never a temporary file. A stop that lands
// after the commit (the outputs renamed into place, the process still ending: slow under a
// sanitizer) leaves the complete outputs; never some of them.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../scratch_dir.h"

namespace {

namespace fs = std::filesystem;

// Starts `railvbi simulate` into `out`; stops it with `signal_number` after `delay` (none: lets
// it finish). Returns the wait status.
int RunSimulate(const fs::path& out, bool force, int signal_number,
                std::chrono::duration<double> delay) {
  const std::string config = std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml";
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<const char*> argv = {RAILVBI_BINARY, "simulate", "--config",
                                     config.c_str(), "--set",    "measurement.rate_hz=10000",
                                     "--out",        out.c_str()};
    if (force) argv.push_back("--force");
    argv.push_back(nullptr);
    execv(RAILVBI_BINARY, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  if (signal_number != 0) {
    std::this_thread::sleep_for(delay);
    kill(pid, signal_number);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// Every file under `dir` by its relative name, with its size and a hash of its bytes.
std::map<std::string, std::string> Contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string text = bytes.str();
    out[fs::relative(entry.path(), dir).string()] = std::to_string(text.size()) + " bytes, hash " +
                                                    std::to_string(std::hash<std::string>{}(text));
  }
  return out;
}

TEST(Interrupt, AStoppedRunLeavesTheOutputFolderAsItWas) {
  const fs::path dir = railvbi::testing_support::FreshScratchDir("railvbi_interrupt");
  // The whole run's time, to spread the stops over it.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(RunSimulate(dir / "complete", false, 0, {}), 0);
  const std::chrono::duration<double> whole = std::chrono::steady_clock::now() - start;
  const std::map<std::string, std::string> complete = Contents(dir / "complete");
  ASSERT_EQ(complete.size(), 4u);
  int stopped = 0, stopped_before_commit = 0;
  for (const int signal_number : {SIGINT, SIGTERM}) {
    for (int step = 1; step <= 6; ++step) {
      const auto delay = whole * (0.15 * step);
      SCOPED_TRACE("signal " + std::to_string(signal_number) + " after " +
                   std::to_string(delay.count()) + " s");
      // A fresh folder: absent after a stop, complete after a finished run.
      const fs::path fresh =
          dir / ("fresh-" + std::to_string(signal_number) + "-" + std::to_string(step));
      const int status = RunSimulate(fresh, false, signal_number, delay);
      if (WIFSIGNALED(status)) {
        ++stopped;
        EXPECT_EQ(WTERMSIG(status), signal_number);
        if (fs::exists(fresh)) {
          EXPECT_EQ(Contents(fresh), complete) << "a stopped fresh run left some outputs";
        } else {
          ++stopped_before_commit;
        }
      } else {
        EXPECT_EQ(Contents(fresh), complete);
      }
      // A forced rerun over complete outputs: the same outputs afterwards, whatever the stop.
      fs::copy(dir / "complete", dir / "forced", fs::copy_options::recursive);
      const int forced_status = RunSimulate(dir / "forced", true, signal_number, delay);
      stopped += WIFSIGNALED(forced_status);
      EXPECT_EQ(Contents(dir / "forced"), complete);
      fs::remove_all(dir / "forced");
    }
  }
  std::printf(
      "%d of 24 runs stopped by the signal (the others had finished), %d of the 12 fresh ones "
      "before their commit\n",
      stopped, stopped_before_commit);
  // The stops land inside the runs, and the cleanup runs: the test can fail.
  EXPECT_GE(stopped, 6);
  EXPECT_GE(stopped_before_commit, 4);
  fs::remove_all(dir);
}

}  // namespace
