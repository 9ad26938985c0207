// What a stopped process removes: the recorded files, then the recorded folders that are empty;
// a folder that holds something else (a committed output) stays.

#include "railvbi/core/signal_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>

#include "../scratch_dir.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

TEST(SignalCleanup, RemovesTheRecordedFilesAndTheirEmptyFoldersOnly) {
  const fs::path dir = testing_support::FreshScratchDir("railvbi_signal_cleanup");
  const fs::path made = dir / "out", nested = made / "plots", kept = dir / "kept";
  fs::create_directories(nested);
  fs::create_directories(kept);
  RemoveOnSignal(made.string(), true);
  RemoveOnSignal(nested.string(), true);
  RemoveOnSignal(kept.string(), true);
  std::ofstream(nested / ".profile.svg.tmp") << "partial";
  RemoveOnSignal((nested / ".profile.svg.tmp").string(), false);
  std::ofstream(kept / "metrics.json") << "{}";                // committed: not recorded
  RemoveOnSignal((dir / "renamed-away.tmp").string(), false);  // no longer there
  RemoveRecordedOnSignal();
  EXPECT_FALSE(fs::exists(made));
  EXPECT_TRUE(fs::exists(kept / "metrics.json"));
  fs::remove_all(dir);
}

// A handler in the manner of the program's: deferred while held, counted otherwise.
volatile sig_atomic_t g_handled = 0;
extern "C" void CountUnlessDeferred(int signal_number) {
  if (DeferStopSignal(signal_number)) return;
  g_handled = g_handled + 1;
}

TEST(SignalCleanup, AHeldSignalIsRaisedAgainAtTheHoldsEnd) {
  struct sigaction action {}, previous{};
  action.sa_handler = CountUnlessDeferred;
  sigemptyset(&action.sa_mask);
  ASSERT_EQ(sigaction(SIGUSR1, &action, &previous), 0);
  g_handled = 0;
  raise(SIGUSR1);
  EXPECT_EQ(g_handled, 1);  // no hold: handled at once
  {
    const StopSignalHold hold;
    raise(SIGUSR1);
    EXPECT_EQ(g_handled, 1);  // held
  }
  EXPECT_EQ(g_handled, 2);  // raised again at the hold's end
  { const StopSignalHold hold; }
  EXPECT_EQ(g_handled, 2);  // a hold without a signal raises nothing
  sigaction(SIGUSR1, &previous, nullptr);
}

}  // namespace
}  // namespace railvbi
