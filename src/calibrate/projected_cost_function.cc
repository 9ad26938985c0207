#include "railvbi/calibrate/projected_cost_function.h"

#include <Eigen/Core>

namespace railvbi {

ProjectedCostFunction::ProjectedCostFunction(OutputErrorProblem* problem) : problem_(problem) {
  set_num_residuals(problem->num_projected_residuals());
  mutable_parameter_block_sizes()->push_back(problem->layout().size());
}

bool ProjectedCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const Eigen::VectorXd theta =
      Eigen::Map<const Eigen::VectorXd>(parameters[0], problem_->layout().size());
  const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  // The evaluation callback prepared the point; Ceres' own evaluations outside the minimizer
  // (the cost of a problem with every parameter held) may come without it.
  if (!problem_->IsPrepared(theta, jacobian) && !problem_->PrepareEvaluation(theta, jacobian))
    return false;
  problem_->PreparedResiduals(residuals, jacobian ? jacobians[0] : nullptr);
  return true;
}

}  // namespace railvbi
