#include "railvbi/calibrate/variable_projection.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "railvbi/calibrate/cholmod_least_squares.h"
#include "railvbi/calibrate/separable_problem.h"

namespace railvbi {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The variances of `combinations` of z, marginal over theta (VariableProjectionSummary).
Eigen::VectorXd Variances(const SeparableProblem& separable,
                          const std::vector<LinearCombination>& combinations,
                          const Eigen::MatrixXd& X, const Eigen::MatrixXd& theta_information,
                          CholmodLeastSquares* inner) {
  const int m = static_cast<int>(combinations.size());
  Eigen::VectorXd variance(m);
  if (m == 0) return variance;
  const Eigen::MatrixXd theta_covariance = X.cols() > 0
                                               ? Eigen::MatrixXd(theta_information.ldlt().solve(
                                                     Eigen::MatrixXd::Identity(X.cols(), X.cols())))
                                               : Eigen::MatrixXd();
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < m; ++j) {
    for (const auto& [value, weight] : combinations[j]) {
      const int z = separable.ZIndexOf(value);
      CHECK_GE(z, 0) << "variable projection: a reported combination reads a fixed value";
      entries.emplace_back(z, j, weight);
    }
  }
  SparseMatrix E(separable.num_inner(), m);
  E.setFromTriplets(entries.begin(), entries.end());
  variance = inner->QuadraticForms(E);
  if (X.cols() > 0) {
    const Eigen::MatrixXd EX = SparseMatrix(E.transpose()) * X;  // m x p
    variance += (EX * theta_covariance).cwiseProduct(EX).rowwise().sum();
  }
  return variance;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

struct VariableProjection::Workspace {
  Workspace(ceres::Problem* problem, double* nonlinear_block, VariableProjectionOptions o)
      : options(std::move(o)), separable(problem, nonlinear_block, options.num_threads) {
    inner.set_max_ridge(options.max_ridge);
  }
  VariableProjectionOptions options;
  SeparableProblem separable;
  CholmodLeastSquares inner;
  double setup_time_s = 0.0;
};

bool VariableProjectionOptions::IsValid(std::string* why) const {
  if (max_iterations < 1 || max_inner_iterations < 1 || !(step_tolerance > 0.0) ||
      !(cost_tolerance > 0.0) || !(min_gain_ratio >= 0.0 && min_gain_ratio < 1.0) ||
      !(max_ridge >= 0.0)) {
    *why =
        "variable projection: expected max_iterations and max_inner_iterations >= 1, positive "
        "tolerances, min_gain_ratio in [0, 1) and max_ridge >= 0";
    return false;
  }
  return true;
}

VariableProjection::VariableProjection(ceres::Problem* problem, double* nonlinear_block,
                                       VariableProjectionOptions options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  const auto start = std::chrono::steady_clock::now();
  w_ = std::make_unique<Workspace>(problem, nonlinear_block, std::move(options));
  std::vector<int> reported;
  for (const LinearCombination& combination : w_->options.variance_of) {
    for (const auto& term : combination) {
      reported.push_back(w_->separable.ZIndexOf(term.first));
      CHECK_GE(reported.back(), 0) << "variable projection: a reported combination reads a "
                                      "value that is not an inner unknown";
    }
  }
  w_->inner.OrderLast(reported);
  // The analysis; a failure shows in Solve().
  w_->inner.Analyze(w_->separable.normal());
  w_->setup_time_s = Seconds(start);
}

VariableProjection::~VariableProjection() = default;

VariableProjectionSummary SolveByVariableProjection(ceres::Problem* problem,
                                                    double* nonlinear_block,
                                                    const VariableProjectionOptions& options,
                                                    bool verbose) {
  return VariableProjection(problem, nonlinear_block, options).Solve(verbose);
}

VariableProjectionSummary VariableProjection::Solve(bool verbose) {
  const auto start = std::chrono::steady_clock::now();
  const VariableProjectionOptions& options = w_->options;
  SeparableProblem& separable = w_->separable;
  CholmodLeastSquares& inner = w_->inner;
  const SparseMatrix &J_z_t = separable.jacobian_t(), &normal = separable.normal();
  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  const auto elapsed = [&]() { return w_->setup_time_s + Seconds(start); };

  // z <- argmin over z at the current theta; returns the cost there. Linear in z: one solve.
  // With a robust loss: reweighted least squares until the cost stops falling.
  // Infinite when the inner problem cannot be solved there.
  bool inner_settled = true;  // the last project()'s reweighting stopped falling in time
  const auto project = [&]() {
    // Linear in z: J_z, and so the factorization, stays that of the first linearization, and
    // only the residuals and J_theta are evaluated again at the new z.
    using Derivatives = SeparableProblem::Derivatives;
    const Derivatives again =
        separable.linear_in_z() ? Derivatives::kTheta : Derivatives::kJacobianAndNormal;
    double cost = separable.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal);
    inner_settled = separable.linear_in_z();
    for (int pass = 0; pass < options.max_inner_iterations; ++pass) {
      if (!std::isfinite(cost) || !inner.Factorize(J_z_t, normal))
        return std::numeric_limits<double>::infinity();
      Eigen::MatrixXd step;
      inner.FitResiduals(-r, &step);
      separable.SetZ(separable.GetZ() + step);
      const double previous = cost;
      cost = separable.Linearize(&r, &J_theta, again);
      if (separable.linear_in_z() || previous - cost <= 1e-12 * previous) {
        inner_settled = true;
        break;
      }
    }
    if (!separable.linear_in_z() && !inner.Factorize(J_z_t, normal))  // at the final weights
      return std::numeric_limits<double>::infinity();
    return cost;
  };

  VariableProjectionSummary summary;
  Eigen::VectorXd theta = separable.GetTheta();
  double cost = project();
  summary.initial_cost = cost;
  if (!std::isfinite(cost)) {
    summary.message =
        "the states and profile are not determined at the starting parameters (J_z^T J_z is "
        "not positive definite)";
    summary.final_cost = cost;
    summary.variance =
        Eigen::VectorXd::Constant(static_cast<Eigen::Index>(options.variance_of.size()),
                                  std::numeric_limits<double>::quiet_NaN());
    summary.time_s = elapsed();
    return summary;
  }
  summary.termination = "NO_CONVERGENCE";
  double mu = 1e-10;  // Levenberg-Marquardt damping, relative to diag(D^T D)
  // The reduced cost's Hessian is D^T D plus terms weighted by the residuals, which are not
  // small here (measurement noise): Kaufman's D^T D alone over-estimated the curvature along
  // the mc-E valley 2.4-fold and the steps converged linearly (ratio 0.6). As NL2SOL does, the
  // residual part S is learnt by a symmetric rank-one secant update from the exact gradients.
  Eigen::MatrixXd S, previous_step, X, D;
  Eigen::VectorXd previous_gradient;
  // False after a rejected trial: the factorization (and J_z^T and the normal matrix, with a
  // robust loss) are the trial's, while D, r and J_theta are this theta's, kept from before.
  bool factorization_at_theta = true;
  for (;;) {
    // Kaufman's reduced Jacobian at (z*(theta), theta): J_theta off the range of J_z, with the
    // factorization project() left at this theta (J_z does not depend on z).
    if (factorization_at_theta) D = inner.FitResiduals(J_theta, &X);
    summary.reduced_information = D.transpose() * D;
    if (separable.num_theta() == 0) {  // nothing but the inner solve
      summary.termination = inner_settled ? "CONVERGENCE" : "NO_CONVERGENCE";
      summary.message = inner_settled ? "no free parameters: the inner solve only"
                                      : "no free parameters: the robust loss's reweighting was "
                                        "still lowering the cost after " +
                                            std::to_string(options.max_inner_iterations) +
                                            " passes";
      break;
    }
    const Eigen::VectorXd gradient = D.transpose() * r;
    if (S.size() == 0) S.setZero(gradient.size(), gradient.size());
    if (previous_step.size() > 0) {
      const Eigen::VectorXd s_k = previous_step.col(0);
      const Eigen::VectorXd v =
          gradient - previous_gradient - summary.reduced_information * s_k - S * s_k;
      if (std::abs(v.dot(s_k)) > 1e-8 * v.norm() * s_k.norm()) S += v * v.transpose() / v.dot(s_k);
      previous_step.resize(0, 0);
    }
    if (summary.converged()) break;
    if (summary.iterations >= options.max_iterations) {
      summary.message = "the iteration limit was reached";
      break;
    }
    // Small against the parameters' standard deviations (from D^T D): such a step would
    // change no estimate by more than a fraction of its uncertainty.
    const Eigen::VectorXd sigma = summary.reduced_information.ldlt()
                                      .solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()))
                                      .diagonal()
                                      .cwiseMax(0.0)
                                      .cwiseSqrt();
    const auto is_small = [&](const Eigen::VectorXd& step) {
      return (step.cwiseAbs().array() <= options.step_tolerance * sigma.array() ||
              step.cwiseAbs().array() <= 1e-12)
          .all();
    };
    // The undamped model's step is already that small: converged without evaluating it.
    Eigen::LLT<Eigen::MatrixXd> model(summary.reduced_information + S);
    if (model.info() != Eigen::Success) model.compute(summary.reduced_information);
    if (model.info() == Eigen::Success && is_small(model.solve(gradient))) {
      summary.termination = "CONVERGENCE";
      summary.message = "the next step would move no parameter by more than " +
                        std::to_string(options.step_tolerance) + " of its standard deviation";
      break;  // the information and X are this theta's
    }
    ++summary.iterations;
    Eigen::MatrixXd damped = summary.reduced_information + S;
    damped.diagonal() += mu * summary.reduced_information.diagonal();
    Eigen::LLT<Eigen::MatrixXd> llt(damped);
    if (llt.info() != Eigen::Success) {  // the secant part made it indefinite: drop it
      S.setZero();
      damped = summary.reduced_information;
      damped.diagonal() *= 1.0 + mu;
      llt.compute(damped);
    }
    const Eigen::VectorXd step = -llt.solve(gradient);
    // The model's decrease along the step (its Hessian D^T D + S, undamped), for the gain ratio.
    const double predicted =
        -(gradient.dot(step) + 0.5 * step.dot((summary.reduced_information + S) * step));
    const Eigen::VectorXd z = separable.GetZ(), r_at_theta = r;
    const Eigen::MatrixXd J_theta_at_theta = J_theta;
    separable.SetTheta(separable.ThetaPlus(theta, step));
    const double trial = project();
    factorization_at_theta = true;
    const bool small_step = is_small(step);
    if (verbose) {
      VLOG(1) << "variable projection step " << summary.iterations << ": cost " << trial << " (was "
              << cost << "), |step| " << step.lpNorm<Eigen::Infinity>() << ", damping " << mu
              << ", " << elapsed() << " s";
    }
    const double gain = predicted > 0.0 ? (cost - trial) / predicted : (trial <= cost ? 1.0 : -1.0);
    if (std::isfinite(trial) && gain > options.min_gain_ratio) {
      const bool small_decrease = cost - trial <= options.cost_tolerance * cost;
      if (small_step || small_decrease) summary.termination = "CONVERGENCE";
      theta = separable.GetTheta();
      cost = trial;
      // Nielsen's update: less damping the better the model predicted the decrease.
      mu = std::max(mu * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3)), 1e-12);
      previous_step = step;
      previous_gradient = gradient;
    } else {  // back to the best theta; a vanishing step that does not descend is the minimum
      separable.SetTheta(theta);
      separable.SetZ(z);
      r = r_at_theta;
      J_theta = J_theta_at_theta;
      factorization_at_theta = false;
      // The secant part misled the step or the model is poor this far out: plain Gauss-Newton,
      // damped at least enough to matter.
      S.setZero();
      mu = std::max(10.0 * mu, 1e-4);
      if (small_step) summary.termination = "CONVERGENCE";
    }
    if (summary.converged()) {
      summary.message = small_step ? "the parameters' step fell below the tolerance"
                                   : "the cost's decrease fell below the tolerance";
    }
  }
  // The variances need the factorization at the solution.
  if (!factorization_at_theta && !options.variance_of.empty()) project();
  const auto variance_start = std::chrono::steady_clock::now();
  summary.variance =
      Variances(separable, options.variance_of, X, summary.reduced_information, &inner);
  summary.variance_time_s = Seconds(variance_start);
  summary.final_cost = cost;
  summary.ridge = inner.ridge();
  if (summary.ridge > 0.0) {
    std::ostringstream note;
    note << "; J_z^T J_z numerically singular: factorized with a ridge of " << summary.ridge
         << " (of its Jacobi-scaled diagonal)";
    summary.message += note.str();
  }
  summary.time_s = elapsed();
  return summary;
}

}  // namespace railvbi
