#ifndef RAILVBI_CALIBRATE_CHOLMOD_LEAST_SQUARES_H_
#define RAILVBI_CALIBRATE_CHOLMOD_LEAST_SQUARES_H_

#include <cholmod.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace railvbi {

// Least squares in z for fixed theta: CHOLMOD's supernodal Cholesky of J_z^T J_z, Jacobi-scaled.
// The ordering and symbolic factorization are computed once: J_z's structure does not depend
// on theta. The matrix is handed to CHOLMOD already permuted to its elimination order, so that
// each factorization starts at once (CHOLMOD otherwise transposes a permuted lower triangle
// twice per call: half the time of the numeric factorization itself).
class CholmodLeastSquares {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double>;

  CholmodLeastSquares();
  ~CholmodLeastSquares();
  CholmodLeastSquares(const CholmodLeastSquares&) = delete;
  CholmodLeastSquares& operator=(const CholmodLeastSquares&) = delete;

  // The unknowns whose combinations QuadraticForms() will be asked about (the profile's
  // coefficients): ordered last in the elimination (CAMD), so that their block of the factor
  // alone answers (the Schur complement of everything else). Before the first Factorize().
  void OrderLast(std::vector<int> trailing);

  // The ordering and symbolic factorization from the pattern of `normal`, the lower triangle of
  // J_z^T J_z (SeparableProblem::normal()). Once; false when CHOLMOD fails.
  bool Analyze(const SparseMatrix& normal);

  // J_z_t: J_z transposed (column j holds row j of J_z); normal: the lower triangle of
  // J_z^T J_z (SeparableProblem::Linearize). False when CHOLMOD fails (J_z^T J_z not positive
  // definite: the inner unknowns are not determined at this theta; or out of memory): the
  // caller treats the point as unusable.
  bool Factorize(const SparseMatrix& J_z_t, const SparseMatrix& normal);

  // > 0: when J_z^T J_z is numerically not positive definite (its condition number, the square
  // of J_z's, beyond double precision), Factorize retries with delta I added to its
  // Jacobi-scaled form, delta = 1e-14, 1e-12, ... up to this; FitResiduals' refinement on the
  // exact residuals then recovers the directions the ridge damps as far as they are determined.
  void set_max_ridge(double max_ridge) { max_ridge_ = max_ridge; }
  // The ridge of the last factorization (0: none).
  double ridge() const { return ridge_; }

  // The residuals B - J_z X of the least-squares fit X of B's columns by J_z's (factorized
  // last), and X. J_z^T J_z is ill conditioned (long profile waves against the dynamics'
  // stiffness), so the normal equations' solution is refined on the residuals, which are
  // exact, while the correction keeps shrinking.
  Eigen::MatrixXd FitResiduals(const Eigen::MatrixXd& B, Eigen::MatrixXd* X);

  // (J_z^T J_z)^-1 b for the columns b of Jt_b.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& Jt_b);

  // e^T (J_z^T J_z)^-1 e for the columns e of E: with the factor L L^T = P H P^T that is
  // |L^-1 P e|^2, a forward solve only; with e on the unknowns ordered last, a forward solve
  // with the factor's trailing block alone.
  Eigen::VectorXd QuadraticForms(const SparseMatrix& E);

 private:
  // CHOLMOD's view of a symmetric matrix's lower triangle (it only reads it; its views of
  // Eigen's matrices are not const).
  static cholmod_sparse SymmetricView(const SparseMatrix& lower);

  // perm_: AMD's elimination order, or CAMD's with the trailing unknowns last, postordered by
  // CHOLMOD's analysis of the unpermuted matrix.
  bool ChooseOrdering(const SparseMatrix& normal);

  // permuted_: the lower triangle of P H P^T's pattern (rows sorted in each column); slot_: where
  // each entry of H's lower triangle lands in it.
  void BuildPermutedPattern(const SparseMatrix& normal);

  // The factor's trailing m x m block (the Cholesky factor of the trailing unknowns' Schur
  // complement), dense, at the last factorization: read from the supernodes that hold its
  // columns (each a dense column-major block below its row indices).
  const Eigen::MatrixXd& TrailingBlock();

  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;  // of permuted_, in its natural order
  std::vector<int> perm_;             // perm_[k]: the unknown eliminated k-th
  SparseMatrix permuted_;             // the scaled, permuted lower triangle factorized last
  std::vector<int> slot_;             // H's lower-triangle entry k -> permuted_'s
  const SparseMatrix* J_z_t_ = nullptr;
  Eigen::VectorXd scale_;
  std::vector<int> trailing_;  // z indices ordered last
  double max_ridge_ = 0.0;
  double ridge_ = 0.0;
  bool trailing_last_ = false;  // ... and the analysis kept them there
  Eigen::MatrixXd trailing_block_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_CHOLMOD_LEAST_SQUARES_H_
