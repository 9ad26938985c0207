// The output-error problem's uncertainty: the parameters' covariance, the profile likelihood's
// re-minimized cost, how much the roughness prior binds, the profile's standard deviations.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "output_error_linearization.h"
#include "railvbi/calibrate/sweep_qr.h"

namespace railvbi {
namespace {

// ProfiledCost stops re-minimizing when a Gauss-Newton step would lower the cost by less than
// this, and subtracts that predicted decrease: the estimate's error is a fraction of it, far
// below the profile likelihood's thresholds (0.5 and 1.92).
constexpr double kProfiledCostTolerance = 2e-2;
// ... or after this many Gauss-Newton steps (from the covariance's prediction of the others).
constexpr int kProfiledCostMaxSteps = 6;

}  // namespace

std::optional<Eigen::MatrixXd> OutputErrorProblem::ParameterCovariance() const {
  if (!at_ || free_.empty()) return std::nullopt;
  const Eigen::MatrixXd H = InformationAt(*at_);
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return std::nullopt;
  return llt.solve(Eigen::MatrixXd::Identity(H.rows(), H.cols()));
}

std::optional<double> OutputErrorProblem::ProfiledCost(int j, double offset) const {
  CHECK(at_) << "ProfiledCost before a solve";
  const auto covariance = ParameterCovariance();
  if (!covariance) return std::nullopt;
  const Eigen::Index p = static_cast<Eigen::Index>(free_.size());
  CHECK(j >= 0 && j < p) << "ProfiledCost: no free parameter " << j;
  // Start the others where the covariance predicts their conditional minimum.
  Eigen::VectorXd theta = theta_;
  for (Eigen::Index i = 0; i < p; ++i)
    theta(free_[i]) += (*covariance)(i, j) / (*covariance)(j, j) * offset;
  std::vector<Eigen::Index> others;
  for (Eigen::Index i = 0; i < p; ++i)
    if (i != j) others.push_back(i);
  double estimate = 0.0;
  for (int iteration = 0; iteration < kProfiledCostMaxSteps; ++iteration) {
    // One thread: the profile scans run concurrently (LikelihoodIntervals).
    const std::unique_ptr<Linearization> L = Linearize(theta, true, 1);
    if (!L) return std::nullopt;
    const Eigen::VectorXd g = GradientAt(*L)(others);
    const Eigen::MatrixXd H = InformationAt(*L)(others, others);
    const Eigen::VectorXd step = H.ldlt().solve(-g);
    const double predicted = -(g.dot(step) + 0.5 * step.dot(H * step));
    estimate = L->cost - std::max(predicted, 0.0);
    if (predicted < kProfiledCostTolerance) break;
    for (size_t i = 0; i < others.size(); ++i) theta(free_[others[i]]) += step(i);
  }
  return estimate;
}

double OutputErrorProblem::RoughnessMeanSquare() const {
  CHECK(at_) << "RoughnessMeanSquare before a solve";
  // The solution's residuals of the roughness rows (PriorRows' first, one per interior knot,
  // right after the measurements' in Linearize's order).
  const Eigen::Index rows = num_coefficients_ - 2;
  if (rows < 1) return 0.0;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double r = at_->residual(row_position_[measurement_rows_ + i]);
    sum += r * r;
  }
  return sum / static_cast<double>(rows);
}

Eigen::MatrixXd OutputErrorProblem::ValuesOfCoefficients() const {
  Eigen::MatrixXd V(num_coefficients_, num_coefficients_);
  for (int j = 0; j < num_coefficients_; ++j)
    V.col(j) = grid_.Values(Eigen::VectorXd::Unit(num_coefficients_, j));
  return V;
}

Eigen::VectorXd OutputErrorProblem::ProfileStdAtKnots() const {
  CHECK(at_) << "ProfileStdAtKnots before a solve";
  // The knot values as combinations of z.
  Eigen::MatrixXd knots_of_z = Eigen::MatrixXd::Zero(nz_, num_coefficients_);
  knots_of_z.topRows(num_coefficients_) = ValuesOfCoefficients().transpose().colwise().reverse();
  // Var = e^T (A^T A)^-1 e + (X^T e)^T C_theta (X^T e); the first term by the sweep's recursion
  // over its stages (linear in the knots), or from (A^T A)^-1 = R^-1 R^-T.
  Eigen::VectorXd variance;
  if (at_->sweep) {
    std::vector<SweepQR::Combination> combinations(num_coefficients_);
    for (int i = 0; i < num_coefficients_; ++i)
      for (Eigen::Index j = 0; j < num_coefficients_; ++j)
        if (knots_of_z(j, i) != 0.0) combinations[i].emplace_back(j, knots_of_z(j, i));
    variance = at_->sweep->Variances(combinations);
  } else {
    const Eigen::MatrixXd G =
        at_->UpperR().transpose().triangularView<Eigen::Lower>().solve(knots_of_z);
    variance = G.colwise().squaredNorm().transpose();
  }
  if (const auto C = ParameterCovariance()) {
    const Eigen::MatrixXd Y = at_->coupling.transpose() * knots_of_z;  // free x knots
    variance += (Y.transpose() * *C * Y).diagonal();
  }
  return variance.cwiseSqrt();
}

}  // namespace railvbi
