// The output-error problem's sensitivity: the states' derivatives in theta, Kaufman's reduced
// Jacobian, and the reduced gradient and information.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "output_error_linearization.h"
#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/core/parallel_for.h"

namespace railvbi {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

bool OutputErrorProblem::AddSensitivity(Linearization* lin) const {
  Linearization& L = *lin;
  if (free_.empty() || L.reduced_jacobian.size() > 0) return true;
  const int n = n_;
  const Eigen::VectorXd zero_q = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd& theta = L.theta;
  // The states' sensitivity to the free parameters at fixed z, S_k = dq_k / dtheta, by the
  // same recurrence driven by dr_k / dtheta at the solution; E = dresidual / dtheta.
  const Eigen::Index p = static_cast<Eigen::Index>(free_.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(rows_, p);
  const Eigen::VectorXd coefficients = L.z.head(num_coefficients_).reverse();
  std::vector<char> evaluated(num_crossings(), 0);
  ParallelFor(num_crossings(), L.threads, [&](int c) {
    Eigen::Index row = measurement_row0_[c];
    const CrossingDynamics& dynamics = *dynamics_[c];
    const double inv_dt2 = 1.0 / (dynamics.dt_s() * dynamics.dt_s());
    const Eigen::Vector2d& w = measurement_info_[c];
    Eigen::VectorXd q[3] = {L.z.segment(QIndex(c, 0), n), L.z.segment(QIndex(c, 1), n), zero_q};
    Eigen::MatrixXd S[3] = {Eigen::MatrixXd::Zero(n, p), Eigen::MatrixXd::Zero(n, p),
                            Eigen::MatrixXd::Zero(n, p)};
    RowMajor J_theta(n, layout_.size());
    SplitRecurrenceStep::Scratch scratch;
    for (size_t k = 0; k < residuals_[c].size(); ++k) {
      const DynamicsResidual& residual = *residuals_[c][k];
      const std::vector<int>& knots = residual.knots();
      std::vector<const double*> parameters = {q[0].data(), q[1].data(), zero_q.data(),
                                               theta.data()};
      for (const int knot : knots) parameters.push_back(&coefficients(knot));
      Eigen::VectorXd r(n);
      if (!residual.Evaluate(parameters.data(), r.data(), nullptr)) return;
      const SplitRecurrenceStep& step = L.steps[c][k];
      q[2].setZero();
      step.SubtractSolved(r, &scratch, q[2]);
      parameters[2] = q[2].data();
      std::vector<double*> jacobians(parameters.size(), nullptr);
      jacobians[3] = J_theta.data();
      if (!residual.Evaluate(parameters.data(), r.data(), jacobians.data())) return;
      Eigen::MatrixXd J_free(n, p);
      for (Eigen::Index j = 0; j < p; ++j) J_free.col(j) = J_theta.col(free_[j]);
      step.Advance(S[0], S[1], 0, p, nullptr, &scratch, S[2]);
      step.SubtractSolved(J_free, &scratch, S[2]);
      if ((k + 1) % substeps_ == 0) {  // step j = k + 1 is a measured sample's
        const double weight = sqrt_weights_[c](static_cast<Eigen::Index>(k + 1) / substeps_ - 1);
        for (int d = 0; d < 2; ++d, ++row)
          E.row(row_position_[row]) =
              weight * w(d) * inv_dt2 * SecondDifference(S, d);
      }
      std::swap(q[0], q[1]);
      std::swap(q[1], q[2]);
      std::swap(S[0], S[1]);
      std::swap(S[1], S[2]);
    }
    evaluated[c] = 1;
  });
  if (std::find(evaluated.begin(), evaluated.end(), 0) != evaluated.end()) return false;
  // Kaufman's Jacobian D = (I - Q1 Q1^T) E, and X = R^-1 Q1^T E.
  if (L.sweep) L.sensitivity = E;
  L.ApplyQTranspose(E);
  L.coupling = L.SolveR(E.topRows(nz_));
  E.topRows(nz_).setZero();
  L.ApplyQ(E);
  L.reduced_jacobian = std::move(E);
  return true;
}

Eigen::VectorXd OutputErrorProblem::GradientAt(const Linearization& L) const {
  Eigen::VectorXd g = L.reduced_jacobian.transpose() * L.residual;
  for (size_t j = 0; j < free_.size(); ++j) {
    const double sigma = options_.prior_sigma(free_[j] % kNumModelParameters);
    g(j) += L.theta(free_[j]) / (sigma * sigma);
  }
  return g;
}

Eigen::MatrixXd OutputErrorProblem::InformationAt(const Linearization& L) const {
  Eigen::MatrixXd H = L.reduced_jacobian.transpose() * L.reduced_jacobian;
  for (size_t j = 0; j < free_.size(); ++j) {
    const double sigma = options_.prior_sigma(free_[j] % kNumModelParameters);
    H(j, j) += 1.0 / (sigma * sigma);
  }
  return H;
}

Eigen::VectorXd OutputErrorProblem::ReducedGradient() const {
  CHECK(at_) << "the gradient before a solve";
  return GradientAt(*at_);
}

}  // namespace railvbi
