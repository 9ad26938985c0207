#include "railvbi/estimate/zoh_discretization.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace railvbi {

ContinuousStateSpace MakeStateSpace(const VbiMatrices& s) {
  const int n = static_cast<int>(s.M.rows());
  const Eigen::PartialPivLU<Eigen::MatrixXd> mass(s.M);
  const Eigen::MatrixXd MinvK = mass.solve(s.K);
  const Eigen::MatrixXd MinvC = mass.solve(s.C);
  const Eigen::VectorXd Minvf = mass.solve(s.f);
  const Eigen::MatrixXd MinvF = mass.solve(s.F);
  ContinuousStateSpace out;
  out.A.setZero(2 * n, 2 * n);
  out.A.topRightCorner(n, n).setIdentity();
  out.A.bottomLeftCorner(n, n) = -MinvK;
  out.A.bottomRightCorner(n, n) = -MinvC;
  out.b.setZero(2 * n);
  out.b.tail(n) = Minvf;
  out.E.setZero(2 * n, 2);
  out.E.bottomRows(n) = MinvF;
  // Ca picks the car-body rows (yc, theta) of q'' = M^-1 (f + F R - K q - C q').
  out.H.resize(2, 2 * n);
  out.H.leftCols(n) = -MinvK.topRows(2);
  out.H.rightCols(n) = -MinvC.topRows(2);
  out.g = Minvf.head(2);
  out.D = MinvF.topRows(2);
  return out;
}

Eigen::VectorXd BalancingScales(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.rows() / 2;
  Eigen::VectorXd t = Eigen::VectorXd::Ones(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) t(n + i) = std::max(1.0, std::sqrt(std::abs(A(n + i, i))));
  return t;
}

namespace {

// The balanced Van Loan block T^-1 [[A dt, b dt, E dt], [0, 0, 0]] T, T = diag(t, 1, 1, 1).
Eigen::MatrixXd BalancedVanLoanBlock(const ContinuousStateSpace& model, double dt_s,
                                     const Eigen::VectorXd& t) {
  const Eigen::Index ns = model.A.rows();
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(ns + 3, ns + 3);
  block.topLeftCorner(ns, ns) = t.cwiseInverse().asDiagonal() * (model.A * dt_s) * t.asDiagonal();
  block.block(0, ns, ns, 1) = t.cwiseInverse().asDiagonal() * (model.b * dt_s);
  block.block(0, ns + 1, ns, 2) = t.cwiseInverse().asDiagonal() * (model.E * dt_s);
  return block;
}

}  // namespace

DiscreteStep DiscretizeZoh(const ContinuousStateSpace& model, double dt_s) {
  const Eigen::Index ns = model.A.rows();
  const Eigen::VectorXd t = BalancingScales(model.A);
  const Eigen::MatrixXd exponential = BalancedVanLoanBlock(model, dt_s, t).exp();
  DiscreteStep step;
  step.Phi = t.asDiagonal() * exponential.topLeftCorner(ns, ns) * t.cwiseInverse().asDiagonal();
  step.gamma = t.asDiagonal() * exponential.block(0, ns, ns, 1);
  step.Omega = t.asDiagonal() * exponential.block(0, ns + 1, ns, 2);
  return step;
}

Eigen::VectorXd ZohStep(const ContinuousStateSpace& model, double dt_s, const Eigen::VectorXd& x,
                        const Eigen::Vector2d& R) {
  const Eigen::Index ns = model.A.rows();
  const Eigen::VectorXd t = BalancingScales(model.A);
  Eigen::MatrixXd block = BalancedVanLoanBlock(model, dt_s, t);
  const double norm = block.cwiseAbs().colwise().sum().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(norm / 2.0)));
  block /= steps;
  // The block's last three rows are zero: the series only changes the state's part, and after
  // the first term only the state's columns of the block act.
  const auto state_part = block.topLeftCorner(ns, ns);
  const auto input_part = block.topRightCorner(ns, 3);
  const Eigen::Vector3d inputs(1.0, R(0), R(1));
  Eigen::VectorXd z = t.cwiseInverse().asDiagonal() * x;
  Eigen::VectorXd term(ns), next(ns);
  for (int s = 0; s < steps; ++s) {
    term.noalias() = state_part * z + input_part * inputs;
    z += term;
    // Stop after two terms in a row below the sum's rounding (one alone may be small by
    // cancellation). At norm 2 that is within 30 terms; kMaxTerms is never reached.
    const int kMaxTerms = 60;
    int small_terms = 0;
    for (int j = 2; j <= kMaxTerms && small_terms < 2; ++j) {
      next.noalias() = state_part * term;
      term = next / j;
      z += term;
      small_terms = term.lpNorm<1>() <= 1e-17 * z.lpNorm<1>() ? small_terms + 1 : 0;
    }
  }
  return t.asDiagonal() * z;
}

}  // namespace railvbi
