#ifndef RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_
#define RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_

#include <ceres/solver.h>

#include "railvbi/calibrate/output_error_problem.h"
#include "railvbi/calibrate/smoother_options.h"

namespace railvbi {

// Ceres' options for `options` (trust region, Levenberg-Marquardt, dense QR of the p projected
// columns; per-iteration lines to glog's VLOG(1) when --v=1).
ceres::Solver::Options CeresOptionsOf(const ParameterSolverOptions& options);

// Minimizes `problem`'s reduced cost over its free parameters from its theta with Ceres; the
// solution (theta, z) stays in the problem. With no free parameter Ceres holds theta and the
// problem is one linear least-squares solve (termination CONVERGENCE, no iteration). The
// summary is Ceres' own; problem->has_solution() says whether the problem holds a solved point
// (false only when the inner problem could not be solved at the start).
ceres::Solver::Summary SolveParameters(OutputErrorProblem* problem,
                                       const ParameterSolverOptions& options = {});

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PARAMETER_SOLVER_H_
