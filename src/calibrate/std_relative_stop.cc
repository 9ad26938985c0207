#include "railvbi/calibrate/std_relative_stop.h"

#include <Eigen/Core>
#include <optional>

namespace railvbi {

StdRelativeStop::StdRelativeStop(const OutputErrorProblem* problem, double tolerance)
    : problem_(problem), tolerance_(tolerance) {}

ceres::CallbackReturnType StdRelativeStop::operator()(const ceres::IterationSummary& /*summary*/) {
  if (!problem_->has_solution()) return ceres::SOLVER_CONTINUE;
  const std::optional<Eigen::MatrixXd> covariance = problem_->ParameterCovariance();
  if (!covariance) return ceres::SOLVER_CONTINUE;
  // The Gauss-Newton step -H^-1 g, against each parameter's std sqrt((H^-1)_jj).
  const Eigen::VectorXd step = -*covariance * problem_->ReducedGradient();
  const bool within =
      (step.cwiseAbs().array() <= tolerance_ * covariance->diagonal().cwiseSqrt().array()).all();
  return within ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
}

}  // namespace railvbi
