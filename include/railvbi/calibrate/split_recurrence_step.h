#ifndef RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_
#define RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_

#include <Eigen/Core>
#include <vector>

namespace railvbi {

// One step of the output-error forward pass (calibrate/output_error_problem.h), the recurrence
// r_k = J_previous q_{k-1} + J_current q_k + J_next q_{k+1} + J_knots c + ... = 0 solved for
//   q_{k+1} = T_previous q_{k-1} + T_current q_k - J_next^-1 (J_knots c + ...),
// in the blocks the step couples. A state is coupled when its row or column of one of the three
// state Jacobians holds an off-diagonal nonzero, or its row of J_knots a nonzero: the car body,
// and a bridge mode while an axle is on its span. Every other state is a free oscillator, its
// row of the solved recurrence reading only itself (q_{k+1,i} = a_i q_{k-1,i} + b_i q_{k,i}), so
// a step costs (coupled)^2 per carried column instead of n^2: on 8 spans 100 against 1156. The
// split follows the Jacobians' exact zeros: the same transitions, to rounding, as the whole
// state's.
class SplitRecurrenceStep {
 public:
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Splits the step and writes its whole transitions [T_previous, T_current, J_next^-1]
  // (n x 3n, zero where the split says so) into T.
  void Solve(const RowMajorMatrix& J_previous, const RowMajorMatrix& J_current,
             const RowMajorMatrix& J_next, const Eigen::MatrixXd& J_knots,
             Eigen::Ref<Eigen::MatrixXd> T);

  const std::vector<int>& coupled() const { return coupled_; }

  // next = T_previous previous + T_current current on the columns [first, first + count): the
  // coupled rows and, of the free ones, those with `in_use` set (nullptr: all). A free row left
  // out must be zero on those columns in every operand (it stays so).
  void Advance(const Eigen::MatrixXd& previous, const Eigen::MatrixXd& current, Eigen::Index first,
               Eigen::Index count, const std::vector<char>* in_use, Eigen::MatrixXd* next);

  // next.col(column) -= J_next^-1 v, for v a column of J_knots (zero on the free rows, and so
  // is the product).
  void SubtractSolved(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Index column,
                      Eigen::MatrixXd* next) const;

 private:
  std::vector<int> coupled_, free_;
  std::vector<char> is_coupled_;
  Eigen::MatrixXd T_previous_, T_current_, J_next_inverse_;  // coupled x coupled
  Eigen::VectorXd a_, b_;                                    // per free state
  Eigen::MatrixXd gathered_previous_, gathered_current_, gathered_next_;  // scratch
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SPLIT_RECURRENCE_STEP_H_
