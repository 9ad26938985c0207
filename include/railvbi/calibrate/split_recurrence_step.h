#ifndef RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_
#define RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

namespace railvbi {

// One step of the output-error recurrence (calibrate/output_error_problem.h),
// r_k = J_previous q_{k-1} + J_current q_k + J_next q_{k+1} + (the rest) = 0, solved for
//   q_{k+1} = T_previous q_{k-1} + T_current q_k - J_next^-1 (the rest),
// and kept in the blocks the step couples. A state is coupled when its row or column of one of
// the three state Jacobians can hold an off-diagonal nonzero, or its row of the profile's load a
// nonzero (DynamicsResidual::coupled(), from the terms' patterns): the car body, and a bridge
// mode while an axle is on its span. Every other state is a free oscillator, its row of the
// solved recurrence reading only itself (q_{k+1,i} = a_i q_{k-1,i} + b_i q_{k,i} -
// rest_i / J_next,ii). So a step costs (coupled)^2 per carried column instead of n^2, and is
// stored in (coupled)^2 numbers: on 8 spans of 4 modes about 100 against n^2 = 1156. Exact: a
// free state's row of the whole state's recurrence is that one.
class SplitRecurrenceStep {
 public:
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // The work matrices of Advance and SubtractSolved (one per thread).
  struct Scratch {
    Eigen::MatrixXd previous, current, next;
  };

  SplitRecurrenceStep() = default;
  // From the three Jacobians' blocks on `coupled` (sorted; any superset of the states coupled by
  // value gives the same recurrence) and their diagonals (n entries: a free state's row reads
  // only its own), as DynamicsResidual::EvaluateRecurrence gives them.
  SplitRecurrenceStep(std::vector<int> coupled, const RowMajorMatrix blocks[3],
                      const Eigen::VectorXd diagonals[3]);

  const std::vector<int>& coupled() const { return coupled_; }
  // For a state the step leaves free, its row of the solved recurrence,
  // q_{k+1,i} = a q_{k-1,i} + b q_{k,i} - rest_i / J_next,ii: (a, b); nothing for a coupled state.
  std::optional<std::pair<double, double>> FreeRow(int i) const;

  // next = T_previous previous + T_current current on the columns [first, first + count): the
  // coupled rows and, of the free ones, those with `in_use` set (nullptr: all). The free rows
  // left out are not written: next keeps what they held (zero, for a row zero in the operands
  // from the start, or whatever an unread row held).
  void Advance(const Eigen::Ref<const Eigen::MatrixXd>& previous,
               const Eigen::Ref<const Eigen::MatrixXd>& current, Eigen::Index first,
               Eigen::Index count, const std::vector<char>* in_use, Scratch* scratch,
               Eigen::Ref<Eigen::MatrixXd> next) const;

  // next -= J_next^-1 rest, column by column (next and rest n x m).
  void SubtractSolved(const Eigen::Ref<const Eigen::MatrixXd>& rest, Scratch* scratch,
                      Eigen::Ref<Eigen::MatrixXd> next) const;

  // The whole transitions [T_previous, T_current, J_next^-1] (n x 3n), for tests.
  Eigen::MatrixXd Transitions() const;

 private:
  int n_ = 0;
  std::vector<int> coupled_, free_;
  Eigen::MatrixXd T_previous_, T_current_, J_next_inverse_;  // coupled x coupled
  Eigen::VectorXd a_, b_, inverse_;                          // per free state
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_
