#ifndef RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_
#define RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <Eigen/Core>

#include "railvbi/calibrate/output_error_problem.h"

namespace railvbi {

// The output-error calibrator's reduced cost as one ceres::CostFunction of the free parameters
// (one parameter block of their values, in FreeParameters() order): each Evaluate solves the
// inner problem (OutputErrorProblem::ProjectedResiduals) and returns the projected residuals
// and Kaufman's Jacobian, so that Ceres' own Levenberg-Marquardt runs the outer loop. Kept to
// measure that loop against OutputErrorProblem::Calibrate (docs/calibration.md, Solvers); Ceres'
// inner iterations do not apply (the inner unknowns are not Ceres parameter blocks: the inner
// problem is solved exactly at every evaluation).
class ProjectedCostFunction : public ceres::CostFunction {
 public:
  // `problem` must outlive this; `theta` is the full theta whose fixed entries are kept.
  ProjectedCostFunction(const OutputErrorProblem* problem, Eigen::VectorXd theta);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  int evaluations() const { return evaluations_; }

 private:
  const OutputErrorProblem* problem_;
  Eigen::VectorXd theta_;
  std::vector<int> free_;  // indices in theta of the free parameters
  mutable int evaluations_ = 0;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PROJECTED_COST_FUNCTION_H_
