#include <chrono>
#include <cstdio>

#include "command.h"
#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi::app {
namespace {

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string CrossingsSummary(const std::vector<SmoothingCrossing>& crossings) {
  int samples = 0;
  for (const SmoothingCrossing& c : crossings) samples += c.crossing.num_samples();
  return std::to_string(crossings.size()) +
         (crossings.size() == 1 ? " crossing, " : " crossings, ") + std::to_string(samples) +
         " samples";
}

Progress::Progress(std::string command) : command_(std::move(command)) {}

void Progress::Stage(const std::string& what) {
  Done();
  current_ = what;
  start_s_ = NowSeconds();
}

void Progress::Done() {
  if (current_.empty()) return;
  std::fprintf(stderr, "[%s] %-40s %8.2f s\n", command_.c_str(), current_.c_str(),
               NowSeconds() - start_s_);
  current_.clear();
}

int FinishSolve(const char* command, const SolverReport& r, const std::string& wrote) {
  if (r.linear) {
    std::printf("one linear least-squares solve, the parameters held (cost %.6g), %s, %.2f s + "
                "covariance %.2f s\n",
                r.final_cost, r.linear_solver.c_str(), r.solve_time_s, r.covariance_time_s);
  } else {
    std::printf("%s after %d iterations (cost %.6g -> %.6g), %s, %.2f s + covariance %.2f s\n",
                r.termination.c_str(), r.iterations, r.initial_cost, r.final_cost,
                r.linear_solver.c_str(), r.solve_time_s, r.covariance_time_s);
  }
  std::printf("wrote %s\n", wrote.c_str());
  // CONTRACT.md: exit 1 when the solver did not converge, whether or not Ceres deems the point
  // it stopped at usable (solver.json's "usable" says that).
  if (r.converged && r.usable) return kExitOk;
  std::fprintf(stderr, "railvbi %s: did not converge (%s: %s)\n", command, r.termination.c_str(),
               r.message.c_str());
  return kExitFailed;
}

}  // namespace railvbi::app
