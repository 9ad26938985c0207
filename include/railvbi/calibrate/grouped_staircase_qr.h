#ifndef RAILVBI_CALIBRATE_GROUPED_STAIRCASE_QR_H_
#define RAILVBI_CALIBRATE_GROUPED_STAIRCASE_QR_H_

#include <Eigen/Core>
#include <vector>

#include "railvbi/calibrate/staircase_qr.h"
#include "railvbi/core/matrix_pool.h"

namespace railvbi {

// The Householder QR of a tall matrix whose rows fall into groups that share the leading
// columns and each own a block of the others: group g's rows are nonzero only on the shared
// columns [0, shared) and its own [own_column_g, own_column_g + own_columns_g). The
// output-error calibrator's inner problem on several crossings has this form: every crossing
// reads the profile's knots, and only its own start states.
//
// Each group is factorized on its own columns (a StaircaseQR, the groups in parallel), and the
// groups' triangles, stacked, once more (a second StaircaseQR, in staircase order). Taken
// together, the rows of all crossings would mix in every reflector and fill every crossing's
// start-state columns in every row; this way each group's work is one crossing's, and only the
// triangles meet. With one group the second stage is skipped.
//
// Row layout: the rows are numbered group after group, each group's in its own (staircase)
// order. Q^T maps that layout to [the stacked stage's rows (the first cols() of them the
// coordinates of R); each group's rows below its triangle].
class GroupedStaircaseQR {
 public:
  struct Group {
    Eigen::Index own_column = 0, own_columns = 0;  // the columns it owns, in the whole matrix
    // Per row, its first nonzero column in the group's local numbering (the shared columns,
    // then its own), nondecreasing; at least as many rows as local columns.
    std::vector<Eigen::Index> first_column;
  };

  // Sets up the groups' matrices (from `pool`, given back by Release) and returns nothing to
  // fill yet: fill GroupMatrix(g) right of each row's first local column, then Factorize.
  void Start(Eigen::Index cols, Eigen::Index shared, std::vector<Group> groups, MatrixPool* pool);
  // Group g's rows x (shared + own_columns_g) matrix, zero where a row may be nonzero.
  Eigen::MatrixXd& GroupMatrix(int g) { return stages_[g].ToFill(); }
  void Factorize(int threads);
  // Gives every matrix back to `pool`; the factorization is then empty.
  void Release(MatrixPool* pool);

  int num_groups() const { return static_cast<int>(groups_.size()); }
  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  // R: the upper triangle of the leading cols x cols block (read it through
  // triangularView<Upper>).
  Eigen::Block<const Eigen::MatrixXd> RBlock() const { return Final().RBlock(); }
  Eigen::VectorXd AbsDiagonal() const { return Final().AbsDiagonal(); }
  // x <- Q^T x and x <- Q x (x has rows() rows, in the row layout above).
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const;
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const;

 private:
  const StaircaseQR& Final() const { return groups_.size() == 1 ? stages_[0] : stacked_; }
  Eigen::Index LocalColumns(int g) const { return shared_ + groups_[g].own_columns; }
  // The stacked stage's row of group g's triangle row r.
  Eigen::Index StackedRow(int g, Eigen::Index r) const { return stacked_row_[g][r]; }

  Eigen::Index rows_ = 0, cols_ = 0, shared_ = 0;
  std::vector<Group> groups_;
  std::vector<Eigen::Index> group_row_;
  std::vector<StaircaseQR> stages_;  // one per group
  StaircaseQR stacked_;
  std::vector<std::vector<Eigen::Index>> stacked_row_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_GROUPED_STAIRCASE_QR_H_
