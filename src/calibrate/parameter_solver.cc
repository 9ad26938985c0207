#include "railvbi/calibrate/parameter_solver.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "railvbi/calibrate/linearization_callback.h"
#include "railvbi/calibrate/projected_cost_function.h"
#include "railvbi/calibrate/std_relative_stop.h"

namespace railvbi {

ceres::Solver::Options CeresOptionsOf(const ParameterSolverOptions& options) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.gradient_tolerance = options.gradient_tolerance;
  o.parameter_tolerance = options.parameter_tolerance;
  o.num_threads = 1;  // one residual block: the inner problem's passes have threads of their own
  o.logging_type = VLOG_IS_ON(1) ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

bool ParameterSolverOptions::IsValid(std::string* why) const {
  if (!CeresOptionsOf(*this).IsValid(why)) return false;
  if (!(std_tolerance >= 0.0)) {
    *why = "std_tolerance = " + std::to_string(std_tolerance) + ", expected >= 0";
    return false;
  }
  return true;
}

ceres::Solver::Summary SolveParameters(OutputErrorProblem* problem,
                                       const ParameterSolverOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  Eigen::VectorXd theta = problem->theta();
  LinearizationCallback prepare(problem, theta.data());
  ceres::Problem::Options problem_options;
  problem_options.evaluation_callback = &prepare;
  // The callback and the cost function are this function's, the manifold the problem's.
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ProjectedCostFunction cost(problem);
  ceres_problem.AddResidualBlock(&cost, nullptr, theta.data());
  std::vector<int> held;
  for (int i = 0; i < problem->layout().size(); ++i) held.push_back(i);
  for (const CalibratedParameter& p : problem->FreeParameters())
    held.erase(std::find(held.begin(), held.end(), problem->layout().Index(p)));
  if (static_cast<int>(held.size()) == problem->layout().size()) {
    ceres_problem.SetParameterBlockConstant(theta.data());
  } else if (!held.empty()) {
    ceres_problem.SetManifold(theta.data(),
                              new ceres::SubsetManifold(problem->layout().size(), held));
  }
  ceres::Solver::Options solver_options = CeresOptionsOf(options);
  StdRelativeStop stop(problem, options.std_tolerance);
  if (options.std_tolerance > 0.0) solver_options.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &ceres_problem, &summary);
  // Ceres leaves theta at its best accepted point, where it evaluated the Jacobian last: the
  // problem's solution (a no-op unless the last point Ceres looked at was a rejected trial).
  if (summary.IsSolutionUsable()) problem->PrepareEvaluation(theta, /*sensitivity=*/true);
  return summary;
}

}  // namespace railvbi
