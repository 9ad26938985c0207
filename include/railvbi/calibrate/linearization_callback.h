#ifndef RAILVBI_CALIBRATE_LINEARIZATION_CALLBACK_H_
#define RAILVBI_CALIBRATE_LINEARIZATION_CALLBACK_H_

#include <ceres/evaluation_callback.h>

#include "railvbi/calibrate/output_error_problem.h"

namespace railvbi {

// Ceres' hook before it evaluates a point: solves the output-error problem's inner problem there
// once (OutputErrorProblem::PrepareEvaluation), so that the residuals' evaluation and the
// Jacobian's at the same point share one linearization (the Jacobian's adds the sensitivity
// pass to the solved point instead of solving it again).
class LinearizationCallback : public ceres::EvaluationCallback {
 public:
  // `theta` is the parameter block Ceres evaluates (the problem's layout's size); both must
  // outlive this.
  LinearizationCallback(OutputErrorProblem* problem, const double* theta);

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

 private:
  OutputErrorProblem* problem_;
  const double* theta_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_LINEARIZATION_CALLBACK_H_
