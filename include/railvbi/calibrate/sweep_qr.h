#ifndef RAILVBI_CALIBRATE_SWEEP_QR_H_
#define RAILVBI_CALIBRATE_SWEEP_QR_H_

#include <Eigen/Core>
#include <Eigen/QR>
#include <memory>
#include <utility>
#include <vector>

#include "railvbi/calibrate/staircase_qr.h"

namespace railvbi {

// The Householder QR of a least-squares problem min |A z - b| given in multiple-shooting form,
// by one backward sweep over its stages: the work and memory grow with the number of stages,
// not with their square.
//
// The form: the rows come in stages s = 0 .. S-1 (time intervals of a crossing). Stage s has a
// local state x_s of size d_s (d_0 = 0: the first stage reads only z), its rows read
// [x_s, z(columns_s)], and the next stage's state follows exactly,
//   x_{s+1} = T_s [x_s; z(columns_s)].
// So A's rows of stage s are rows_s [Psi_s; selection of columns_s] with Psi_s = d x_s / d z,
// which is dense over everything the state remembers; the sweep never forms it. Besides: sparse
// rows on z alone (priors). A row on many columns (a sum over the whole profile) belongs in the
// stages instead, as a running sum carried in their states.
//
// The sweep, from the last stage back: the frontier (the factor of every row of the later
// stages, over x_{s+1} and the columns those rows share with earlier ones) is carried back
// through x_{s+1} = T_s [...] (no inverse needed), stacked with stage s's rows and the sparse
// rows that are due, and factorized; the columns of z that no earlier stage reads are
// eliminated there (their rows of R are final: on them, x_s and the frontier's columns), the
// rest is the next frontier. A column is due for elimination at the first stage that reads it;
// a sparse row is added at the stage where its first column (in the sweep's order) is due. R is
// kept by stages in the sweep's order of elimination; solving with it runs forward through the
// stages, each x_s from the transition.
//
// Row layout: the caller numbers every row (AddStage's row_index, AddRow's); ApplyQTranspose
// takes that layout to [R's coordinates in elimination order (cols()); the rest], and ApplyQ
// back.
class SweepQR {
 public:
  struct Stage {
    int state_size = 0;                   // d_s (0 for the first stage)
    std::vector<Eigen::Index> columns;    // columns_s, distinct
    Eigen::MatrixXd rows;                 // r_s x (d_s + |columns_s|)
    std::vector<Eigen::Index> row_index;  // r_s, the caller's numbers of those rows
    Eigen::MatrixXd transition;           // d_{s+1} x (d_s + |columns_s|); none for the last
    // Optional (SideBySide's parts): blocks of consecutive rows each reading only some of the
    // stage's local columns (indices into [x_s; columns_s], increasing). A block of more rows than
    // it reads is reduced to its triangle by a QR of its own when the stage is added: a wide stage
    // of many parts stacks their triangles, not their rows.
    struct Block {
      Eigen::Index row0 = 0, rows = 0;
      std::vector<Eigen::Index> reads;
    };
    std::vector<Block> blocks;
  };
  // One stage of independent chains on shared columns (several crossings of one track) taken
  // side by side: the state the parts' states one after another, the columns their union (in the
  // order first named), the rows the parts' rows one after another on it, the transition block
  // diagonal. A part may be empty (no state, columns or rows: a chain not begun or ended there).
  static Stage SideBySide(std::vector<Stage> parts);

  explicit SweepQR(Eigen::Index cols) : cols_(cols) {}
  // Not copied (a copy would share the stages: SameStages says so where it is meant).
  SweepQR(const SweepQR&) = delete;
  SweepQR& operator=(const SweepQR&) = delete;
  SweepQR(SweepQR&&) = default;
  SweepQR& operator=(SweepQR&&) = default;
  // A sweep on this one's stages (shared, not copied; no stage may be added to either) without
  // its sparse rows, not factorized: the same data under other priors (AddRow, then Factorize).
  SweepQR SameStages() const;

  // The stages in order (0 first); a stage's rows are kept in their stacked form only (Stack).
  void AddStage(Stage stage);
  // A sparse row on z: (column, value) pairs.
  void AddRow(Eigen::Index row_index, std::vector<std::pair<Eigen::Index, double>> entries);

  // False when a stage has fewer stacked rows than columns due there (A rank deficient; a column
  // no row reads can do it). Other rank deficiencies show as (near) zeros in AbsDiagonal().
  bool Factorize();

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  // The most rows a frontier carried from one stage back to the one before (the factorization's
  // width there): bounded whatever the number of stages when the work is linear in them.
  Eigen::Index LargestFrontier() const;
  // |R_jj| for every column (in elimination order): a rank test.
  Eigen::VectorXd AbsDiagonal() const;
  // x <- Q^T x and x <- Q x (x has rows() rows, in the layout above).
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const;
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const;
  // R^-1 y for y = the first cols() rows of Q^T b: the solution, indexed by z's columns.
  Eigen::MatrixXd SolveR(const Eigen::MatrixXd& y) const;
  // R^-T x for x indexed by z's columns: R's coordinates (elimination order), so that
  // (A^T A)^-1 x = SolveR(SolveRTranspose(x)). Linear in the stages, as SolveR.
  Eigen::MatrixXd SolveRTranspose(const Eigen::MatrixXd& x) const;
  // e^T (A^T A)^-1 e for each combination e of z's columns ((column, weight) pairs), by a
  // recursion forward over the stages, in SolveR's order (a Kalman smoother's covariance
  // recursion, in QR form): a stage's eliminated columns' covariance follows from its rows of R
  // and the covariance of what those read (its state and its frontier's columns), and is carried
  // through its transition to the next stage's. Linear in the stages; R is never written out.
  // A combination's columns must all be read at one stage (eliminated there or in its frontier,
  // as a knot and its neighbours are, tied by a roughness row); NaN for one that is not.
  using Combination = std::vector<std::pair<Eigen::Index, double>>;
  Eigen::VectorXd Variances(const std::vector<Combination>& combinations) const;
  // R turned into z's own column order: R' = Q'^T P R (R written out over z, dense; P sorts its
  // rows into a staircase, nearly triangular: only the columns eliminated out of z's order reach
  // back; Q' that staircase's QR), so R'^T R' = A^T A. For a caller that goes on in z's order:
  // after ApplyQTranspose, Ordered's ApplyQTranspose takes R's coordinates to R''s.
  struct Ordered {
    StaircaseQR qr;                  // RBlock(): R' (its rows' signs arbitrary)
    std::vector<Eigen::Index> rows;  // the staircase's row i is R's row rows[i]
    // On R's coordinates (the first cols() rows of ApplyQTranspose's result) and back.
    void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> coordinates) const;
    void ApplyQ(Eigen::Ref<Eigen::MatrixXd> coordinates) const;
  };
  Ordered InColumnOrder() const;
  // R' of InColumnOrder(), dense, zero below the diagonal.
  Eigen::MatrixXd UpperR() const;

 private:
  struct GlobalRow {
    Eigen::Index row_index;
    std::vector<std::pair<Eigen::Index, double>> entries;
  };
  // A stage's block reduced to its triangle: its rows (the caller's numbers), their QR, and how
  // many rows it keeps (the rest are zero on every column).
  struct ReducedBlock {
    std::vector<Eigen::Index> rows;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr;
    Eigen::Index kept = 0;
  };
  // A stage's rows as every factorization stacks them, formed once when the stage is added (a
  // sweep on the same stages shares them): its blocks of more rows than they read reduced to
  // their triangles, then its other rows as they are, all on the stage's local columns.
  struct StackedRows {
    std::vector<ReducedBlock> reduced;
    Eigen::Index dropped = 0;             // the reduced blocks' rows below their triangles
    Eigen::MatrixXd rows;                 // the triangles, then the other rows
    std::vector<Eigen::Index> row_index;  // the other rows' numbers
  };
  static StackedRows Stack(const Stage& stage);
  // What the sweep did at one stage: the rows it stacked (the frontier's, the stage's stacked
  // rows, the sparse rows'), their QR, how many of its rows became R's (`eliminated`) and the next
  // frontier's, and R's rows for the eliminated columns.
  struct Step {
    Eigen::Index frontier_in = 0;  // the carried frontier's rows, on top
    Eigen::Index height = 0;       // all the rows stacked
    // The caller's rows stacked below the reduced triangles, in order: the stage's other rows,
    // the sparse rows.
    std::vector<Eigen::Index> appended;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr;
    Eigen::Index eliminated = 0, frontier_out = 0;
    int state_size = 0;  // d_s: the stacked matrix's local columns
    // Columns of the stacked matrix: the eliminated ones (global), then d_s local, then the
    // frontier's global ones.
    std::vector<Eigen::Index> eliminated_columns, frontier_columns;
    Eigen::MatrixXd final_rows;  // eliminated x (all the stacked columns)
  };

  // Factorize's pieces: the rows' numbers a permutation and the columns inside z (CHECKs); one
  // stage's step (its stacked matrix and QR), given each column's stage (`due`) and the sparse
  // rows that join there, carrying the sweep's state back to the stage before. False when the
  // stage has fewer rows than the columns it eliminates.
  struct Sweep {
    Eigen::MatrixXd frontier = Eigen::MatrixXd(0, 0);  // over [x_{s+1}; frontier_columns]
    std::vector<Eigen::Index> frontier_columns;
    std::vector<Eigen::Index> slot;  // a global column's place in the stacked matrix
    Eigen::Index next_position = 0;
  };
  void CheckRowsAndColumns() const;
  bool FactorizeStage(int s, const std::vector<int>& due, const std::vector<int>& rows_at,
                      Sweep* sweep);

  Eigen::Index cols_;
  Eigen::Index rows_ = 0;
  std::shared_ptr<std::vector<Stage>> stages_ = std::make_shared<std::vector<Stage>>();
  std::shared_ptr<std::vector<StackedRows>> stacked_ =
      std::make_shared<std::vector<StackedRows>>();  // per stage, shared with stages_
  std::vector<GlobalRow> sparse_rows_;
  std::vector<Step> steps_;              // steps_[s] for stage s
  std::vector<Eigen::Index> position_;   // column of z -> its place in the elimination order
  std::vector<Eigen::Index> column_at_;  // the inverse
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SWEEP_QR_H_
