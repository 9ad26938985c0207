#include "railvbi/calibrate/variable_projection.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "railvbi/calibrate/separable_problem.h"

namespace railvbi {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Least squares in z for fixed theta: CHOLMOD's supernodal Cholesky of J_z^T J_z, Jacobi-scaled.
// The ordering and symbolic factorization are computed once: J_z's structure does not depend
// on theta. The matrix is handed to CHOLMOD already permuted to its elimination order, so that
// each factorization starts at once (CHOLMOD otherwise transposes a permuted lower triangle
// twice per call: half the time of the numeric factorization itself).
class InnerSolver {
 public:
  InnerSolver() {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;  // also for small problems: TrailingBlock() reads it
  }
  ~InnerSolver() {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  InnerSolver(const InnerSolver&) = delete;
  InnerSolver& operator=(const InnerSolver&) = delete;

  // The unknowns whose combinations QuadraticForms() will be asked about (the profile's
  // coefficients): ordered last in the elimination (CAMD), so that their block of the factor
  // alone answers (the Schur complement of everything else). Before the first Factorize().
  void OrderLast(std::vector<int> trailing) {
    std::sort(trailing.begin(), trailing.end());
    trailing.erase(std::unique(trailing.begin(), trailing.end()), trailing.end());
    trailing_ = std::move(trailing);
  }

  // The ordering and symbolic factorization from the pattern of `normal`, the lower triangle of
  // J_z^T J_z (SeparableProblem::normal()). Once; false when CHOLMOD fails.
  bool Analyze(const SparseMatrix& normal) {
    if (factor_ != nullptr) return true;
    if (!ChooseOrdering(normal)) return false;
    BuildPermutedPattern(normal);
    cholmod_sparse A = SymmetricView(permuted_);
    const int nmethods = common_.nmethods, ordering = common_.method[0].ordering;
    const int postorder = common_.postorder;
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_NATURAL;
    common_.postorder = false;  // perm_ is postordered already
    factor_ = cholmod_analyze(&A, &common_);
    common_.nmethods = nmethods;
    common_.method[0].ordering = ordering;
    common_.postorder = postorder;
    if (factor_ == nullptr) return false;
    // Solve(), QuadraticForms() and TrailingBlock() take the factor's own order as perm_'s.
    const int* identity = static_cast<const int*>(factor_->Perm);
    for (size_t k = 0; k < factor_->n; ++k)
      CHECK_EQ(identity[k], static_cast<int>(k)) << "CHOLMOD reordered a natural-order analysis";
    return true;
  }

  // J_z_t: J_z transposed (column j holds row j of J_z); normal: the lower triangle of
  // J_z^T J_z (SeparableProblem::Linearize). False when CHOLMOD fails (J_z^T J_z not positive
  // definite: the inner unknowns are not determined at this theta; or out of memory): the
  // caller treats the point as unusable.
  bool Factorize(const SparseMatrix& J_z_t, const SparseMatrix& normal) {
    J_z_t_ = &J_z_t;
    if (!Analyze(normal)) return false;
    const int n = static_cast<int>(normal.cols());
    const int* outer = normal.outerIndexPtr();
    const int* row = normal.innerIndexPtr();
    const double* value = normal.valuePtr();
    scale_.resize(n);
    for (int j = 0; j < n; ++j) {  // each column's first entry is its diagonal
      DCHECK_EQ(row[outer[j]], j);
      scale_(j) = 1.0 / (std::sqrt(value[outer[j]]) + 1e-300);
    }
    double* permuted = permuted_.valuePtr();
    for (int j = 0; j < n; ++j) {
      for (int k = outer[j]; k < outer[j + 1]; ++k)
        permuted[slot_[k]] = value[k] * scale_(row[k]) * scale_(j);
    }
    cholmod_sparse A = SymmetricView(permuted_);
    cholmod_factorize(&A, factor_, &common_);
    trailing_block_.resize(0, 0);
    return common_.status == CHOLMOD_OK && factor_->minor == factor_->n;
  }

  // The residuals B - J_z X of the least-squares fit X of B's columns by J_z's (factorized
  // last), and X. J_z^T J_z is ill conditioned (long profile waves against the dynamics'
  // stiffness), so the normal equations' solution is refined on the residuals, which are
  // exact, while the correction keeps shrinking.
  Eigen::MatrixXd FitResiduals(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) {
    const SparseMatrix& J_z_t = *J_z_t_;
    Eigen::MatrixXd residual = B;
    X->setZero(J_z_t.rows(), B.cols());
    if (B.cols() == 0) return residual;
    double previous = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < 3; ++pass) {
      const Eigen::MatrixXd correction = Solve(J_z_t * residual);
      *X += correction;
      residual.noalias() -= J_z_t.transpose() * correction;
      const double size = correction.norm();
      if (size <= 1e-14 * X->norm() || size > 0.5 * previous) break;
      previous = size;
    }
    return residual;
  }

  // (J_z^T J_z)^-1 b for the columns b of Jt_b.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& Jt_b) {
    const int n = static_cast<int>(Jt_b.rows());
    Eigen::MatrixXd permuted(n, Jt_b.cols());
    for (int k = 0; k < n; ++k) permuted.row(k) = scale_(perm_[k]) * Jt_b.row(perm_[k]);
    cholmod_dense b = Eigen::viewAsCholmod(permuted);
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
    CHECK(x != nullptr) << "variable projection: CHOLMOD's solve failed (out of memory?)";
    const Eigen::Map<const Eigen::MatrixXd> solution(static_cast<double*>(x->x), x->nrow, x->ncol);
    Eigen::MatrixXd out(n, Jt_b.cols());
    for (int k = 0; k < n; ++k) out.row(perm_[k]) = scale_(perm_[k]) * solution.row(k);
    cholmod_free_dense(&x, &common_);
    return out;
  }

  // e^T (J_z^T J_z)^-1 e for the columns e of E: with the factor L L^T = P H P^T that is
  // |L^-1 P e|^2, a forward solve only; with e on the unknowns ordered last, a forward solve
  // with the factor's trailing block alone.
  Eigen::VectorXd QuadraticForms(const SparseMatrix& E) {
    const int n = static_cast<int>(E.rows()), m = static_cast<int>(trailing_.size());
    if (factor_->is_ll && trailing_last_) {
      std::vector<int> position(n, -1);
      for (int k = n - m; k < n; ++k) position[perm_[k]] = k - (n - m);
      Eigen::MatrixXd permuted = Eigen::MatrixXd::Zero(m, E.cols());
      bool inside = true;
      for (int j = 0; j < E.outerSize(); ++j) {
        for (SparseMatrix::InnerIterator it(E, j); it; ++it) {
          inside &= position[it.row()] >= 0;
          if (position[it.row()] >= 0)
            permuted(position[it.row()], j) = scale_(it.row()) * it.value();
        }
      }
      if (inside) {
        return TrailingBlock()
            .triangularView<Eigen::Lower>()
            .solve(permuted)
            .colwise()
            .squaredNorm()
            .transpose();
      }
    }
    // Otherwise full solves, a batch of columns at a time.
    constexpr int kBatch = 64;
    Eigen::VectorXd forms(E.cols());
    for (Eigen::Index first = 0; first < E.cols(); first += kBatch) {
      const Eigen::Index count = std::min<Eigen::Index>(kBatch, E.cols() - first);
      const Eigen::MatrixXd dense = E.middleCols(first, count);
      forms.segment(first, count) =
          (dense.array() * Solve(dense).array()).colwise().sum().transpose();
    }
    return forms;
  }

 private:
  // CHOLMOD's view of a symmetric matrix's lower triangle (it only reads it; its views of
  // Eigen's matrices are not const).
  static cholmod_sparse SymmetricView(const SparseMatrix& lower) {
    cholmod_sparse A = Eigen::viewAsCholmod(const_cast<SparseMatrix&>(lower));
    A.stype = -1;
    return A;
  }

  // perm_: AMD's elimination order, or CAMD's with the trailing unknowns last, postordered by
  // CHOLMOD's analysis of the unpermuted matrix.
  bool ChooseOrdering(const SparseMatrix& normal) {
    cholmod_sparse A = SymmetricView(normal);
    const int n = static_cast<int>(A.nrow), m = static_cast<int>(trailing_.size());
    cholmod_factor* analysis = nullptr;
    std::vector<int> member(n, 0);
    if (trailing_.empty()) {
      analysis = cholmod_analyze(&A, &common_);
    } else {
      std::vector<int> perm(n);
      for (int t : trailing_) member[t] = 1;
      // cholmod_camd keeps pointers into the workspace that a reallocation would invalidate
      // (CHOLMOD 3.0.14, seen with an unsymmetric A): size it for the worst case first.
      if (!cholmod_allocate_work(A.nrow, std::max<size_t>(4 * A.nrow, A.ncol), 0, &common_) ||
          !cholmod_camd(&A, nullptr, 0, member.data(), perm.data(), &common_)) {
        return false;
      }
      const int nmethods = common_.nmethods, ordering = common_.method[0].ordering;
      common_.nmethods = 1;
      common_.method[0].ordering = CHOLMOD_GIVEN;
      analysis = cholmod_analyze_p(&A, perm.data(), nullptr, 0, &common_);
      common_.nmethods = nmethods;
      common_.method[0].ordering = ordering;
    }
    if (analysis == nullptr) return false;
    const int* final_perm = static_cast<const int*>(analysis->Perm);
    perm_.assign(final_perm, final_perm + n);
    cholmod_free_factor(&analysis, &common_);
    // The postordering keeps a dense trailing block last; checked all the same.
    trailing_last_ = m > 0;
    for (int k = n - m; k < n; ++k) trailing_last_ = trailing_last_ && member[perm_[k]] == 1;
    return true;
  }

  // permuted_: the lower triangle of P H P^T's pattern (rows sorted in each column); slot_: where
  // each entry of H's lower triangle lands in it.
  void BuildPermutedPattern(const SparseMatrix& normal) {
    const int n = static_cast<int>(normal.cols());
    const Eigen::Index nnz = normal.nonZeros();
    std::vector<int> position(n);  // the inverse permutation
    for (int k = 0; k < n; ++k) position[perm_[k]] = k;
    std::vector<int> new_row(nnz), new_column(nnz);
    std::vector<int> row_start(n + 1, 0), column_start(n + 1, 0);
    for (int j = 0; j < n; ++j) {
      for (int k = normal.outerIndexPtr()[j]; k < normal.outerIndexPtr()[j + 1]; ++k) {
        const int a = position[normal.innerIndexPtr()[k]], b = position[j];
        new_row[k] = std::max(a, b);
        new_column[k] = std::min(a, b);
        ++row_start[new_row[k] + 1];
        ++column_start[new_column[k] + 1];
      }
    }
    for (int i = 0; i < n; ++i) {
      row_start[i + 1] += row_start[i];
      column_start[i + 1] += column_start[i];
    }
    std::vector<int> by_row(nnz);  // the entries sorted by their new row
    for (Eigen::Index k = 0; k < nnz; ++k) by_row[row_start[new_row[k]]++] = static_cast<int>(k);
    permuted_.resize(n, n);
    permuted_.resizeNonZeros(nnz);
    std::copy(column_start.begin(), column_start.end(), permuted_.outerIndexPtr());
    slot_.resize(nnz);
    for (int k : by_row) {  // appended row by row: each column's rows come out sorted
      slot_[k] = column_start[new_column[k]]++;
      permuted_.innerIndexPtr()[slot_[k]] = new_row[k];
    }
    std::fill_n(permuted_.valuePtr(), nnz, 0.0);
  }

  // The factor's trailing m x m block (the Cholesky factor of the trailing unknowns' Schur
  // complement), dense, at the last factorization: read from the supernodes that hold its
  // columns (each a dense column-major block below its row indices).
  const Eigen::MatrixXd& TrailingBlock() {
    if (trailing_block_.size() > 0) return trailing_block_;
    CHECK(factor_->is_super && factor_->is_ll);
    const int m = static_cast<int>(trailing_.size()), n = static_cast<int>(factor_->n);
    const int first = n - m;
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    const int* px = static_cast<const int*>(factor_->px);
    const int* rows = static_cast<const int*>(factor_->s);
    const double* x = static_cast<const double*>(factor_->x);
    trailing_block_ = Eigen::MatrixXd::Zero(m, m);
    for (int k = static_cast<int>(factor_->nsuper) - 1; k >= 0 && super[k + 1] > first; --k) {
      const int height = pi[k + 1] - pi[k];
      for (int col = std::max(super[k], first); col < super[k + 1]; ++col) {
        const double* values = x + px[k] + static_cast<size_t>(col - super[k]) * height;
        for (int i = col - super[k]; i < height; ++i)  // on and below the diagonal
          trailing_block_(rows[pi[k] + i] - first, col - first) = values[i];
      }
    }
    return trailing_block_;
  }

  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;  // of permuted_, in its natural order
  std::vector<int> perm_;             // perm_[k]: the unknown eliminated k-th
  SparseMatrix permuted_;             // the scaled, permuted lower triangle factorized last
  std::vector<int> slot_;             // H's lower-triangle entry k -> permuted_'s
  const SparseMatrix* J_z_t_ = nullptr;
  Eigen::VectorXd scale_;
  std::vector<int> trailing_;   // z indices ordered last
  bool trailing_last_ = false;  // ... and the analysis kept them there
  Eigen::MatrixXd trailing_block_;
};

// The variances of `combinations` of z, marginal over theta (VariableProjectionSummary).
Eigen::VectorXd Variances(const SeparableProblem& separable,
                          const std::vector<LinearCombination>& combinations,
                          const Eigen::MatrixXd& X, const Eigen::MatrixXd& theta_information,
                          InnerSolver* inner) {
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
      : options(std::move(o)), separable(problem, nonlinear_block) {}
  VariableProjectionOptions options;
  SeparableProblem separable;
  InnerSolver inner;
  double setup_time_s = 0.0;
};

VariableProjection::VariableProjection(ceres::Problem* problem, double* nonlinear_block,
                                       VariableProjectionOptions options) {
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
  InnerSolver& inner = w_->inner;
  const SparseMatrix &J_z_t = separable.jacobian_t(), &normal = separable.normal();
  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  const auto elapsed = [&]() { return w_->setup_time_s + Seconds(start); };

  // z <- argmin over z at the current theta; returns the cost there. Linear in z: one solve.
  // With a robust loss: reweighted least squares until the cost stops falling.
  // Infinite when the inner problem cannot be solved there.
  const auto project = [&]() {
    // Linear in z: J_z, and so the factorization, stays that of the first linearization, and
    // only the residuals and J_theta are evaluated again at the new z.
    using Derivatives = SeparableProblem::Derivatives;
    const Derivatives again =
        separable.linear_in_z() ? Derivatives::kTheta : Derivatives::kJacobianAndNormal;
    double cost = separable.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal);
    for (int pass = 0; pass < std::max(1, options.max_inner_iterations); ++pass) {
      if (!std::isfinite(cost) || !inner.Factorize(J_z_t, normal))
        return std::numeric_limits<double>::infinity();
      Eigen::MatrixXd step;
      inner.FitResiduals(-r, &step);
      separable.SetZ(separable.GetZ() + step);
      const double previous = cost;
      cost = separable.Linearize(&r, &J_theta, again);
      if (separable.linear_in_z() || previous - cost <= 1e-12 * previous) break;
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
      summary.converged = true;
      summary.message = "no free parameters: the inner solve only";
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
    if (summary.converged) break;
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
      summary.converged = true;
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
    if (trial <= cost) {
      const bool small_decrease = cost - trial <= options.cost_tolerance * cost;
      summary.converged = small_step || small_decrease;
      theta = separable.GetTheta();
      cost = trial;
      mu = std::max(mu / 10.0, 1e-12);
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
      summary.converged = small_step;
    }
    if (summary.converged) {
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
  summary.time_s = elapsed();
  return summary;
}

}  // namespace railvbi
