#include "railvbi/calibrate/variable_projection.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

namespace railvbi {
namespace {

// Observation i of a small separable model, linear in z = (u, w) and nonlinear in theta:
// y_i = exp(theta_0) (a_i . u) + theta_1 (b_i . w) + 0.2 (u_0 - w_1).
struct Observation {
  Observation(int i, double y) : i_(i), y_(y) {}
  template <typename T>
  bool operator()(const T* u, const T* w, const T* theta, T* r) const {
    const double a0 = std::cos(0.3 * i_), a1 = std::sin(0.7 * i_);
    const double b0 = 1.0 + 0.1 * i_, b1 = std::cos(1.3 * i_);
    r[0] = exp(theta[0]) * (a0 * u[0] + a1 * u[1]) + theta[1] * (b0 * w[0] + b1 * w[1]) +
           0.2 * (u[0] - w[1]) - y_;
    return true;
  }
  int i_;
  double y_;
};

// A prior on theta, as the calibrator has one.
struct Prior {
  template <typename T>
  bool operator()(const T* theta, T* r) const {
    r[0] = theta[0] / 0.5;
    r[1] = (theta[1] - 1.0) / 0.5;
    return true;
  }
};

struct SmallProblem {
  explicit SmallProblem(double theta0_start) {
    const Eigen::Vector2d u_true(0.7, -1.2), w_true(0.4, 2.0);
    const double t0 = 0.3, t1 = 1.5;
    for (int i = 0; i < 40; ++i) {
      Observation exact(i, 0.0);
      double r;
      const double theta_true[2] = {t0, t1};
      exact(u_true.data(), w_true.data(), theta_true, &r);
      const double noise = 0.01 * std::sin(12.9898 * i + 78.233);  // deterministic "noise"
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<Observation, 1, 2, 2, 2>(new Observation(i, r + noise)),
          nullptr, u.data(), w.data(), theta.data());
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 2, 2>(new Prior), nullptr,
                             theta.data());
    u.setZero();
    w.setZero();
    theta << theta0_start, 1.0;
  }
  Eigen::Vector2d u, w, theta;
  ceres::Problem problem;
};

// Variable projection reaches the joint least-squares minimum Ceres finds, its reduced
// information is the inverse of Ceres' covariance of theta, and the variances it reports for
// combinations of the inner unknowns are Ceres' marginal ones.
TEST(VariableProjection, MatchesCeresOnASmallSeparableProblem) {
  SmallProblem ours(0.0), reference(0.0);
  VariableProjectionOptions options;
  options.variance_of = {{{&ours.u(0), 1.0}}, {{&ours.u(1), 0.5}, {&ours.w(1), 0.5}}};
  const VariableProjectionSummary summary =
      SolveByVariableProjection(&ours.problem, ours.theta.data(), options);
  ASSERT_TRUE(summary.converged()) << summary.message;

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.function_tolerance = 1e-16;
  solver.gradient_tolerance = 1e-16;
  solver.parameter_tolerance = 1e-14;
  solver.max_num_iterations = 200;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver, &reference.problem, &ceres_summary);
  ASSERT_EQ(ceres_summary.termination_type, ceres::CONVERGENCE);
  // Ceres' covariance at our solution (Gauss-Newton, the same linearization).
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(co);
  const double* blocks[3] = {ours.u.data(), ours.w.data(), ours.theta.data()};
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) pairs.emplace_back(blocks[a], blocks[b]);
  }
  ASSERT_TRUE(covariance.Compute(pairs, &ours.problem));
  Eigen::Matrix<double, 6, 6> full;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      Eigen::Matrix<double, 2, 2, Eigen::RowMajor> block;
      covariance.GetCovarianceBlock(blocks[a], blocks[b], block.data());
      full.block<2, 2>(2 * a, 2 * b) = block;
      full.block<2, 2>(2 * b, 2 * a) = block.transpose();
    }
  }
  // The same minimum, to the calibrator's tolerance (a step below 0.01 sigma ends it): every
  // unknown within a few hundredths of its standard deviation, the cost within 0.5 * 0.03^2.
  Eigen::Matrix<double, 6, 1> difference;
  difference << ours.u - reference.u, ours.w - reference.w, ours.theta - reference.theta;
  const Eigen::Matrix<double, 6, 1> sigma = full.diagonal().cwiseSqrt();
  const Eigen::Matrix<double, 6, 1> in_sigmas = difference.cwiseQuotient(sigma);
  std::printf("|ours - ceres| / sigma: max %.4f; cost %.10g vs %.10g\n",
              in_sigmas.cwiseAbs().maxCoeff(), summary.final_cost, ceres_summary.final_cost);
  EXPECT_LT(in_sigmas.cwiseAbs().maxCoeff(), 0.03);
  EXPECT_NEAR(summary.final_cost, ceres_summary.final_cost, 0.5 * 0.03 * 0.03);
  EXPECT_GE(summary.final_cost, ceres_summary.final_cost - 1e-12);

  const Eigen::Matrix2d theta_covariance = summary.reduced_information.inverse();
  const Eigen::Matrix2d ceres_theta = full.bottomRightCorner(2, 2);
  EXPECT_LT((theta_covariance - ceres_theta).norm(), 1e-6 * ceres_theta.norm());
  Eigen::Matrix<double, 2, 6> E = Eigen::Matrix<double, 2, 6>::Zero();
  E(0, 0) = 1.0;            // u_0
  E(1, 1) = E(1, 3) = 0.5;  // (u_1 + w_1) / 2
  const Eigen::Vector2d expected = (E * full * E.transpose()).diagonal();
  ASSERT_EQ(summary.variance.size(), 2);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(summary.variance(j), expected(j), 1e-6 * expected(j));
}

// From a start far off in theta_0 (exp(-6): the model's first term 400 times too small) the
// iteration ends at the same minimum, in more steps.
TEST(VariableProjection, ReachesTheSameMinimumFromAFarStart) {
  SmallProblem near(0.0), far(-6.0);
  const VariableProjectionSummary a =
      SolveByVariableProjection(&near.problem, near.theta.data(), VariableProjectionOptions());
  const VariableProjectionSummary b =
      SolveByVariableProjection(&far.problem, far.theta.data(), VariableProjectionOptions());
  ASSERT_TRUE(a.converged()) << a.message;
  ASSERT_TRUE(b.converged()) << b.message;
  const Eigen::Vector2d sigma = a.reduced_information.inverse().diagonal().cwiseSqrt();
  EXPECT_LT((near.theta - far.theta).cwiseQuotient(sigma).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_NEAR(a.final_cost, b.final_cost, 0.5 * 0.03 * 0.03);
  EXPECT_GT(b.iterations, a.iterations);
}

}  // namespace
}  // namespace railvbi
