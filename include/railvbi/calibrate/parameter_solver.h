#ifndef RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_
#define RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_

#include <ceres/solver.h>

#include <string>

#include "railvbi/calibrate/output_error_problem.h"

namespace railvbi {

// How Ceres minimizes the output-error calibrator's reduced cost over theta (calibration.* keys
// of the same names; docs/calibration.md, Solver).
struct ParameterSolverOptions {
  int max_iterations = 50;
  // Ceres' own stops: the cost's relative decrease, the gradient's max norm, the step relative
  // to theta. Tight, so that std_tolerance decides: they say nothing of the estimate's precision.
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-10;
  // StdRelativeStop: done when the Gauss-Newton step is within this many stds of every free
  // parameter (0: off).
  double std_tolerance = 1e-3;

  // Ceres' options for these (trust region, Levenberg-Marquardt, dense QR of the p projected
  // columns; per-iteration lines to glog's VLOG(1) when --v=1).
  ceres::Solver::Options CeresOptions() const;
  // Ceres' own Solver::Options::IsValid of CeresOptions(), and std_tolerance >= 0.
  bool IsValid(std::string* why) const;
};

// Minimizes `problem`'s reduced cost over its free parameters from its theta with Ceres; the
// solution (theta, z) stays in the problem. With no free parameter Ceres holds theta and the
// problem is one linear least-squares solve (termination CONVERGENCE, no iteration). The
// summary is Ceres' own; problem->has_solution() says whether the problem holds a solved point
// (false only when the inner problem could not be solved at the start).
ceres::Solver::Summary SolveParameters(OutputErrorProblem* problem,
                                       const ParameterSolverOptions& options = {});

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_
