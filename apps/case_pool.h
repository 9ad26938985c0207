#ifndef RAILVBI_APPS_CASE_POOL_H_
#define RAILVBI_APPS_CASE_POOL_H_

#include <functional>
#include <string>
#include <vector>

namespace railvbi::app {

// One program run: its arguments (argv[0] is the program) and where its output goes.
struct ProcessJob {
  std::vector<std::string> argv;
  std::string log_path;  // stdout and stderr, replaced
};

struct ProcessOutcome {
  int exit_code = 0;  // the program's, or 128 + the signal that ended it
  double wall_s = 0.0;
};

// Runs `jobs` as child processes, at most `parallel` at a time, in order; `finished(i, outcome)`
// is called in this process as each one ends (in the order they end). A child that cannot be
// started ends with exit code 127 and a line in its log.
void RunProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                  const std::function<void(size_t, const ProcessOutcome&)>& finished);

}  // namespace railvbi::app

#endif  // RAILVBI_APPS_CASE_POOL_H_
