#ifndef RAILVBI_CALIBRATE_GROUPED_QR_H_
#define RAILVBI_CALIBRATE_GROUPED_QR_H_

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "railvbi/calibrate/staircase_qr.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/matrix_pool.h"

namespace railvbi {

// The Householder QR of a tall matrix whose rows fall into groups, each nonzero only on some of
// the columns (the groups may share columns). The output-error calibrator's inner problem on
// several crossings has this form: every crossing reads the profile's knots its axles pass, and
// only its own start states.
//
// Each group is factorized on its own columns, the groups in parallel, by a sweep the caller set
// up (SweepQR on the group's columns, its R then turned into their order:
// SweepQR::InColumnOrder). The groups' triangles, stacked, are factorized once more (a
// StaircaseQR, in staircase order). Taken
// together, the rows of all crossings would mix in every reflector and fill every crossing's
// start-state columns in every row; this way each group's work is one crossing's, and only the
// triangles meet. With one group the second stage is skipped.
//
// Row layout: the rows are numbered group after group, each group's as its sweep's rows'
// numbers. Q^T maps that
// layout to [the stacked stage's rows (the first cols() of them the coordinates of R); each
// group's rows below its triangle].
class GroupedQR {
 public:
  struct Group {
    std::vector<Eigen::Index> columns;  // the whole matrix's columns it reads, increasing
  };

  // Group g's sweep has as many columns as it reads, numbered as in `columns`, and its stages;
  // rows may still be added to it (GroupSweep) before Factorize. The stacked stage's matrix comes
  // from `pool` (given back by Release).
  void Start(Eigen::Index cols, std::vector<Group> groups,
             std::vector<std::unique_ptr<SweepQR>> sweeps, MatrixPool* pool);
  SweepQR& GroupSweep(int g) { return *factors_[g].sweep; }
  const SweepQR& GroupSweep(int g) const { return *factors_[g].sweep; }
  // False when a group's sweep fails (SweepQR::Factorize).
  bool Factorize(int threads);
  // Gives every matrix back to `pool`; the factorization is then empty.
  void Release(MatrixPool* pool);

  int num_groups() const { return static_cast<int>(groups_.size()); }
  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  // R: the upper triangle of the leading cols x cols block (read it through
  // triangularView<Upper>).
  Eigen::Block<const Eigen::MatrixXd> RBlock() const;
  Eigen::VectorXd AbsDiagonal() const { return RBlock().diagonal().cwiseAbs(); }
  // x <- Q^T x and x <- Q x (x has rows() rows, in the row layout above).
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const;
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const;

 private:
  // One group's factorization: its sweep, with its R in column order.
  struct Factor {
    std::unique_ptr<SweepQR> sweep;
    SweepQR::Ordered ordered;
    Eigen::Index rows() const { return sweep->rows(); }
    Eigen::Block<const Eigen::MatrixXd> RBlock() const { return ordered.qr.RBlock(); }
    void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const;
    void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const;
  };
  void CheckGroups() const;
  // The stacked stage's rows (each group's triangle rows, sorted by their first column) and
  // its matrix; the groups' row offsets.
  void StartStack(MatrixPool* pool);
  Eigen::Index LocalColumns(int g) const {
    return static_cast<Eigen::Index>(groups_[g].columns.size());
  }

  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<Group> groups_;
  std::vector<Eigen::Index> group_row_;
  std::vector<Factor> factors_;  // one per group
  StaircaseQR stacked_;
  // The stacked stage's row of group g's triangle row r: stacked_row_[g][r].
  std::vector<std::vector<Eigen::Index>> stacked_row_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_GROUPED_QR_H_
