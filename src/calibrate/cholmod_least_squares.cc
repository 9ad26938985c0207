#include "railvbi/calibrate/cholmod_least_squares.h"

#include <glog/logging.h>

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace railvbi {

CholmodLeastSquares::CholmodLeastSquares() {
  cholmod_start(&common_);
  common_.supernodal = CHOLMOD_SUPERNODAL;  // also for small problems: TrailingBlock() reads it
}

CholmodLeastSquares::~CholmodLeastSquares() {
  if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
  cholmod_finish(&common_);
}

void CholmodLeastSquares::OrderLast(std::vector<int> trailing) {
  std::sort(trailing.begin(), trailing.end());
  trailing.erase(std::unique(trailing.begin(), trailing.end()), trailing.end());
  trailing_ = std::move(trailing);
}

bool CholmodLeastSquares::Analyze(const SparseMatrix& normal) {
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

bool CholmodLeastSquares::Factorize(const SparseMatrix& J_z_t, const SparseMatrix& normal) {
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
  trailing_block_.resize(0, 0);
  ridge_ = 0.0;
  const auto factorize = [this] {
    cholmod_sparse A = SymmetricView(permuted_);
    const int quiet = common_.print;
    common_.print = 0;  // a failed pivot is an answer here, not a warning to print
    cholmod_factorize(&A, factor_, &common_);
    common_.print = quiet;
    return common_.status == CHOLMOD_OK && factor_->minor == factor_->n;
  };
  if (factorize()) return true;
  // Each column's first entry is its diagonal (rows sorted), 1 after the scaling.
  const int* permuted_outer = permuted_.outerIndexPtr();
  for (double ridge = 1e-14; ridge <= max_ridge_ * (1.0 + 1e-9); ridge *= 100.0) {
    for (int j = 0; j < n; ++j) permuted[permuted_outer[j]] += ridge - ridge_;
    ridge_ = ridge;
    if (factorize()) return true;
  }
  return false;
}

Eigen::MatrixXd CholmodLeastSquares::FitResiduals(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) {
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

Eigen::MatrixXd CholmodLeastSquares::Solve(const Eigen::MatrixXd& Jt_b) {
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

Eigen::VectorXd CholmodLeastSquares::QuadraticForms(const SparseMatrix& E) {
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

cholmod_sparse CholmodLeastSquares::SymmetricView(const SparseMatrix& lower) {
  cholmod_sparse A = Eigen::viewAsCholmod(const_cast<SparseMatrix&>(lower));
  A.stype = -1;
  return A;
}

bool CholmodLeastSquares::ChooseOrdering(const SparseMatrix& normal) {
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

void CholmodLeastSquares::BuildPermutedPattern(const SparseMatrix& normal) {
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

const Eigen::MatrixXd& CholmodLeastSquares::TrailingBlock() {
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

}  // namespace railvbi
