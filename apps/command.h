#ifndef RAILVBI_APPS_COMMAND_H_
#define RAILVBI_APPS_COMMAND_H_

#include <string>
#include <vector>

namespace railvbi {
struct SolverReport;
struct SmoothingCrossing;
}  // namespace railvbi

namespace railvbi::app {

// Exit codes of every command (CONTRACT.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // the computation failed
inline constexpr int kExitBadInput = 2;  // a bad file, config or flag

// Flags that may be given several times; every other flag is a gflags flag.
struct RepeatedFlags {
  std::vector<std::string> set;           // --set key.path=value
  std::vector<std::string> measurements;  // --measurements M
  std::vector<std::string> init;          // --init DIR (one per --measurements)
  std::vector<std::string> estimates;     // --estimates DIR
  std::vector<std::string> merge;         // --merge DIR...
};

struct Command {
  const char* name;
  const char* summary;
  const char* usage;
  std::vector<std::string> flags;  // gflags names this command accepts
  bool takes_set;                  // accepts --set
  bool takes_measurements;         // accepts --measurements (required then)
  int (*run)(const RepeatedFlags& repeated);
  bool takes_estimates = false;  // accepts --estimates
  bool takes_merge = false;      // accepts --merge
};

const Command& ModesCommand();
const Command& SimulateCommand();
const Command& FilterCommand();
const Command& CompareCommand();
const Command& SmoothCommand();
const Command& CalibrateCommand();
const Command& RunCommand();
const Command& ExperimentCommand();

// Prints the solver's report and what was written; returns kExitFailed (saying so) when the
// solver did not converge, kExitOk otherwise.
int FinishSolve(const char* command, const SolverReport& report, const std::string& wrote);

// "1 crossing, 1153 samples" / "3 crossings, 4212 samples": for the progress lines.
std::string CrossingsSummary(const std::vector<SmoothingCrossing>& crossings);

// Prints "[name] what ... 0.12 s" lines to stderr: one per stage of a long command.
class Progress {
 public:
  explicit Progress(std::string command);
  void Stage(const std::string& what);  // ends the previous stage, starts this one
  void Done();                          // ends the last stage
 private:
  std::string command_;
  std::string current_;
  double start_s_ = 0.0;
};

}  // namespace railvbi::app

#endif  // RAILVBI_APPS_COMMAND_H_
