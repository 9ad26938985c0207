#include "railvbi/calibrate/linearization_callback.h"

#include <Eigen/Core>

namespace railvbi {

LinearizationCallback::LinearizationCallback(OutputErrorProblem* problem, const double* theta)
    : problem_(problem), theta_(theta) {}

void LinearizationCallback::PrepareForEvaluation(bool evaluate_jacobians,
                                                 bool /*new_evaluation_point*/) {
  // The problem recognises a point it has solved (Ceres' flag is conservative: Problem::Evaluate,
  // which ceres::Covariance calls, always says new), and a point that cannot be solved is the
  // cost function's to report.
  const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(theta_, problem_->layout().size());
  problem_->PrepareEvaluation(theta, evaluate_jacobians);
}

}  // namespace railvbi
