// railvbi restarts itself once with glibc's transparent huge pages for malloc
// (apps/huge_pages.h): same pid, same arguments, the tunable added to the environment; a user's
// own GLIBC_TUNABLES setting of it is left alone, a restarted process does not restart again,
// and a launcher (the dynamic loader run as a program) is not restarted in its place. The
// program is held while it reads its config from a FIFO, so that its /proc entries can be read
// after the restart, without a race.

#include <fcntl.h>
#include <link.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../scratch_dir.h"
#include "run_railvbi.h"

namespace {

namespace fs = std::filesystem;

// A /proc file of `pid` (NUL-separated entries), whole.
std::string ProcFile(pid_t pid, const char* name) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/" + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

struct HeldRun {
  std::string environment;  // the running program's, after its restart
  std::string command_line;
  int exit_code = -1;
};

// Runs `railvbi simulate --config FIFO --out DIR` with GLIBC_TUNABLES set to `tunables` (unset
// when absent) and RAILVBI_RESTARTED set when `marked`; once the program blocks on opening the
// FIFO, reads its environment and command line, then feeds it a config that is bad input and
// collects its exit code.
HeldRun RunHeldOnAFifo(const std::optional<std::string>& tunables, bool marked = false) {
  const fs::path dir = railvbi::testing_support::FreshScratchDir("huge_pages");
  const fs::path fifo = dir / "config.yaml";
  const fs::path out = dir / "out";
  if (mkfifo(fifo.c_str(), 0600) != 0) {
    ADD_FAILURE() << "mkfifo " << fifo;
    return {};
  }
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    if (tunables) {
      setenv("GLIBC_TUNABLES", tunables->c_str(), 1);
    } else {
      unsetenv("GLIBC_TUNABLES");
    }
    if (marked) {
      setenv("RAILVBI_RESTARTED", "1", 1);
    } else {
      unsetenv("RAILVBI_RESTARTED");
    }
    const std::vector<const char*> argv = {RAILVBI_BINARY, "simulate", "--config", fifo.c_str(),
                                           "--out",        out.c_str(), nullptr};
    execv(RAILVBI_BINARY, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  HeldRun run;
  // The program's read of its config waits for a writer; until then it cannot get further.
  // Its environment changes at the restart, at most once: wait for the FIFO to have a reader.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int writer = -1;
  while (writer < 0 && std::chrono::steady_clock::now() < deadline) {
    writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // fails (ENXIO) until a reader opens
    if (writer < 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(writer, 0) << "railvbi never opened its config";
  if (writer < 0) kill(pid, SIGKILL);
  run.environment = ProcFile(pid, "environ");
  run.command_line = ProcFile(pid, "cmdline");
  if (writer >= 0) {
    const std::string bad = "run: [unclosed\n";
    EXPECT_EQ(::write(writer, bad.data(), bad.size()), static_cast<ssize_t>(bad.size()));
    ::close(writer);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
  return run;
}

// The program interpreter (dynamic loader) named in this executable's PT_INTERP header.
std::string OwnInterpreter() {
  std::string interpreter;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          if (info->dlpi_phdr[i].p_type == PT_INTERP) {
            *static_cast<std::string*>(out) =
                reinterpret_cast<const char*>(info->dlpi_addr + info->dlpi_phdr[i].p_vaddr);
            return 1;
          }
        }
        return 0;  // the main program comes first; go on only if it had none
      },
      &interpreter);
  return interpreter;
}

// Whether the raw environment holds `text`. Not parsed into entries: glibc 2.35-2.38 tokenizes
// GLIBC_TUNABLES in place at start-up (a NUL at each ':'), which /proc shows.
bool Holds(const std::string& environment, const std::string& text) {
  return environment.find(text) != std::string::npos;
}

TEST(HugePages, TheProgramRestartsWithTheTunableAndTheSameArguments) {
  const HeldRun run = RunHeldOnAFifo(std::nullopt);
  EXPECT_TRUE(Holds(run.environment, std::string("\0GLIBC_TUNABLES=glibc.malloc.hugetlb=1\0", 39)));
  // The same arguments after the restart: the program, its command and flags.
  EXPECT_EQ(run.command_line.substr(0, run.command_line.find('\0')), RAILVBI_BINARY);
  EXPECT_NE(run.command_line.find(std::string("\0simulate\0--config\0", 19)), std::string::npos);
  EXPECT_EQ(run.exit_code, 2) << "the bad config read after the restart is bad input";
}

TEST(HugePages, OtherTunablesAreKeptAndTheSettingIsAdded) {
  const HeldRun run = RunHeldOnAFifo(std::string("glibc.malloc.arena_max=2"));
  EXPECT_TRUE(Holds(run.environment, "GLIBC_TUNABLES=glibc.malloc.arena_max=2"));
  EXPECT_TRUE(Holds(run.environment, "glibc.malloc.hugetlb=1"));
  EXPECT_EQ(run.exit_code, 2);
}

TEST(HugePages, AUsersOwnSettingIsLeftAlone) {
  const HeldRun run = RunHeldOnAFifo(std::string("glibc.malloc.hugetlb=0"));
  EXPECT_TRUE(Holds(run.environment, "GLIBC_TUNABLES=glibc.malloc.hugetlb=0"));
  EXPECT_FALSE(Holds(run.environment, "glibc.malloc.hugetlb=1"));
  EXPECT_EQ(run.exit_code, 2);
}

TEST(HugePages, ARestartedProcessDoesNotRestartAgain) {
  // Whatever glibc made of the tunable (a secure process drops it): the marker stops a loop.
  const HeldRun run = RunHeldOnAFifo(std::nullopt, /*marked=*/true);
  EXPECT_FALSE(Holds(run.environment, "glibc.malloc.hugetlb"));
  EXPECT_EQ(run.exit_code, 2);
}

TEST(HugePages, UnderALauncherTheProgramRunsWithoutRestarting) {
  // The dynamic loader run as a program (the one this test runs under, named by its own
  // PT_INTERP): /proc/self/exe is then the loader, and exec'ing it would run the loader on our
  // arguments.
  const std::string loader = OwnInterpreter();
  ASSERT_FALSE(loader.empty()) << "this test binary names no program interpreter";
  const railvbi::testing_support::Result run = railvbi::testing_support::RunShell(
      "env -u GLIBC_TUNABLES -u RAILVBI_RESTARTED " + loader + " " + RAILVBI_BINARY + " help");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("usage: railvbi <command>"), std::string::npos) << run.output;
}

}  // namespace
