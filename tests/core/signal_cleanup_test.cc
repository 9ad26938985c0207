// What a stopped process removes: the recorded files, then the recorded folders that are empty;
// a folder that holds something else (a committed output) stays.

#include "railvbi/core/signal_cleanup.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace railvbi
