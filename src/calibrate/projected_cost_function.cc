#include "railvbi/calibrate/projected_cost_function.h"

namespace railvbi {

ProjectedCostFunction::ProjectedCostFunction(const OutputErrorProblem* problem,
                                             Eigen::VectorXd theta)
    : problem_(problem), theta_(std::move(theta)) {
  for (const CalibratedParameter& p : problem->FreeParameters())
    free_.push_back(problem->layout().Index(p));
  set_num_residuals(problem->num_projected_residuals());
  mutable_parameter_block_sizes()->push_back(static_cast<int>(free_.size()));
}

bool ProjectedCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  ++evaluations_;
  Eigen::VectorXd theta = theta_;
  for (size_t j = 0; j < free_.size(); ++j) theta(free_[j]) = parameters[0][j];
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  const bool with_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  if (!problem_->ProjectedResiduals(theta, &r, with_jacobian ? &J : nullptr)) return false;
  Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
  if (with_jacobian) {
    // Ceres' Jacobian blocks are row-major.
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        jacobians[0], J.rows(), J.cols()) = J;
  }
  return true;
}

}  // namespace railvbi
