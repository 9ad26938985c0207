#ifndef RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_
#define RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include "railvbi/calibrate/output_error_problem.h"

namespace railvbi {

// The output-error calibrator's reduced cost as one ceres::CostFunction of one parameter block,
// the whole of theta (OutputErrorProblem::layout(); the fixed entries are held by the block's
// manifold): its residuals are the projected residuals and its Jacobian Kaufman's
// (OutputErrorProblem::PreparedResiduals) at the point LinearizationCallback prepared. The inner
// unknowns are no Ceres parameter blocks: the inner problem is solved exactly at every point.
class ProjectedCostFunction : public ceres::CostFunction {
 public:
  // `problem` must outlive this.
  explicit ProjectedCostFunction(OutputErrorProblem* problem);

  // False where the inner problem cannot be solved (Ceres then shrinks its trust region).
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  OutputErrorProblem* problem_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_
