#ifndef RAILVBI_CALIBRATE_STAIRCASE_QR_H_
#define RAILVBI_CALIBRATE_STAIRCASE_QR_H_

#include <Eigen/Core>
#include <vector>

namespace railvbi {

// The Householder QR of a tall matrix in staircase form: row i is zero left of column
// first_column[i], and the rows are ordered so that first_column never decreases. A column's
// reflector then only mixes the rows that reach that column (the rows below are zero there and
// stay untouched), so the work follows the staircase's area rather than the full rectangle's.
// The columns are taken in panels (blocked reflectors, Eigen's); each panel spans the rows that
// reach its last column. The output-error calibrator's inner problem has this form once its
// rows run backwards in time and its profile columns backwards in x (docs/calibration.md).
class StaircaseQR {
 public:
  // Factorizes `a` (rows >= cols). first_column: one per row, nondecreasing; a row may be zero
  // to the right of its first column too (only the left side is exploited).
  void Compute(const Eigen::MatrixXd& a, const std::vector<Eigen::Index>& first_column);
  // The same in two steps, without a copy: Start returns the matrix to fill, zero where the
  // factorization reads it (below each panel's rows it is left unset, never read nor touched:
  // fresh memory there costs nothing); fill only entries right of each row's first column,
  // then Factorize.
  // `storage` (moved in, of any size) is reused when it is already rows x cols.
  Eigen::MatrixXd& Start(Eigen::Index cols, const std::vector<Eigen::Index>& first_column,
                         Eigen::MatrixXd storage = {});
  // The matrix Start returned, to fill before Factorize.
  Eigen::MatrixXd& ToFill() { return factors_; }
  // Gives the factor's storage back (for reuse); the factorization is then empty.
  Eigen::MatrixXd ReleaseStorage();
  // On up to `threads` threads (the trailing columns of each panel split among them).
  void Factorize(int threads = 1);

  Eigen::Index rows() const { return factors_.rows(); }
  Eigen::Index cols() const { return factors_.cols(); }
  // R: the upper triangle of the leading cols x cols block (below it: the reflectors, or
  // unset entries; read it through triangularView<Upper>).
  Eigen::Block<const Eigen::MatrixXd> RBlock() const {
    return factors_.topLeftCorner(cols(), cols());
  }
  // |R_jj| for every column: a rank test.
  Eigen::VectorXd AbsDiagonal() const { return RBlock().diagonal().cwiseAbs(); }
  // x <- Q^T x and x <- Q x (x has rows() rows).
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const;
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const;
  // The least-squares solution of a x = b.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;

 private:
  struct Panel {
    Eigen::Index column = 0, width = 0, row_end = 0;  // rows [column, row_end)
    Eigen::VectorXd coefficients;                     // the reflectors' tau, once factorized
  };
  template <typename Dest>
  void ApplyPanel(const Panel& panel, bool transpose, Dest* x) const;

  Eigen::MatrixXd factors_;
  std::vector<Panel> panels_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_STAIRCASE_QR_H_
