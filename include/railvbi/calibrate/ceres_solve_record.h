#ifndef RAILVBI_CALIBRATE_CERES_SOLVE_RECORD_H_
#define RAILVBI_CALIBRATE_CERES_SOLVE_RECORD_H_

#include <ceres/solver.h>

#include <string>
#include <vector>

namespace railvbi {

// What one ceres::Solve did, as solver.json reports it (ceres::Solver::Summary in brief).
struct CeresSolveRecord {
  std::string stage;             // which solve: "coarse", "fine", "fine, reweighting 1", ...
  std::string termination_type;  // Ceres' name: CONVERGENCE, USER_SUCCESS, NO_CONVERGENCE, ...
  bool usable = false;           // Summary::IsSolutionUsable
  bool converged = false;        // CONVERGENCE (Ceres' tolerances) or USER_SUCCESS (StdRelativeStop)
  std::string message;           // Ceres' own words
  struct Iteration {
    int iteration = 0;
    double cost = 0.0, relative_decrease = 0.0, trust_region_radius = 0.0;
    bool step_is_successful = false;
    double time_s = 0.0;  // the iteration's own
  };
  std::vector<Iteration> iterations;  // Ceres' iteration 0 is the start
  int successful_steps = 0, unsuccessful_steps = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  struct Times {
    double total_s = 0.0, minimizer_s = 0.0, residual_evaluation_s = 0.0,
           jacobian_evaluation_s = 0.0;
  } time;
};

CeresSolveRecord RecordOf(const ceres::Solver::Summary& summary, std::string stage);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_CERES_SOLVE_RECORD_H_
