#ifndef RAILVBI_CORE_SIGNAL_CLEANUP_H_
#define RAILVBI_CORE_SIGNAL_CLEANUP_H_

#include <string>

namespace railvbi {

// Files and folders that a stopped process should not leave behind (temporary outputs and the
// folders made for them), recorded when they are made, for a SIGINT/SIGTERM handler (apps).

// Records `path` (a file, or a folder made for one); thread-safe. Beyond a fixed number of
// paths (4096, or 1023 characters each) nothing more is recorded.
void RemoveOnSignal(const std::string& path, bool is_directory);

// Removes the recorded files, then the recorded folders that are empty, newest first. Only
// async-signal-safe calls (unlink, rmdir): callable from a signal handler. A recorded file that
// was renamed into place since is no longer there and is not touched.
void RemoveRecordedOnSignal();

// While a StopSignalHold lives, a stop is deferred: a handler that calls DeferStopSignal first
// returns at once, and the hold's end raises the signal again. For a group of renames that must
// not be cut in two (OutputFolder's commit): a stop lands before all of them or after.
class StopSignalHold {
 public:
  StopSignalHold();
  ~StopSignalHold();  // raises the signal deferred meanwhile, if any
  StopSignalHold(const StopSignalHold&) = delete;
  StopSignalHold& operator=(const StopSignalHold&) = delete;
};

// For a signal handler (async-signal-safe): true when a StopSignalHold lives, in which case
// `signal_number` is recorded for the hold's end and the handler should return.
bool DeferStopSignal(int signal_number);

}  // namespace railvbi

#endif  // RAILVBI_CORE_SIGNAL_CLEANUP_H_
