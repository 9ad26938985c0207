#include "railvbi/calibrate/split_recurrence_step.h"

#include <Eigen/LU>

namespace railvbi {

void SplitRecurrenceStep::Solve(const RowMajorMatrix& J_previous, const RowMajorMatrix& J_current,
                                const RowMajorMatrix& J_next, const Eigen::MatrixXd& J_knots,
                                Eigen::Ref<Eigen::MatrixXd> T) {
  const Eigen::Index n = J_next.rows();
  is_coupled_.assign(n, 0);
  for (const RowMajorMatrix* J : {&J_previous, &J_current, &J_next}) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (i != j && (*J)(i, j) != 0.0) is_coupled_[i] = is_coupled_[j] = 1;
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if ((J_knots.row(i).array() != 0.0).any()) is_coupled_[i] = 1;
  }
  coupled_.clear();
  free_.clear();
  for (Eigen::Index i = 0; i < n; ++i)
    (is_coupled_[i] ? coupled_ : free_).push_back(static_cast<int>(i));

  T.setZero();
  auto T_previous = T.leftCols(n), T_current = T.middleCols(n, n), J_next_inverse = T.rightCols(n);
  if (!coupled_.empty()) {
    J_next_inverse_ = Eigen::PartialPivLU<Eigen::MatrixXd>(J_next(coupled_, coupled_)).inverse();
    T_previous_.noalias() = -J_next_inverse_ * J_previous(coupled_, coupled_);
    T_current_.noalias() = -J_next_inverse_ * J_current(coupled_, coupled_);
    T_previous(coupled_, coupled_) = T_previous_;
    T_current(coupled_, coupled_) = T_current_;
    J_next_inverse(coupled_, coupled_) = J_next_inverse_;
  }
  a_.resize(static_cast<Eigen::Index>(free_.size()));
  b_.resize(a_.size());
  for (size_t f = 0; f < free_.size(); ++f) {
    const int i = free_[f];
    const double inverse = 1.0 / J_next(i, i);
    a_(f) = T_previous(i, i) = -J_previous(i, i) * inverse;
    b_(f) = T_current(i, i) = -J_current(i, i) * inverse;
    J_next_inverse(i, i) = inverse;
  }
}

void SplitRecurrenceStep::Advance(const Eigen::MatrixXd& previous, const Eigen::MatrixXd& current,
                                  Eigen::Index first, Eigen::Index count,
                                  const std::vector<char>* in_use, Eigen::MatrixXd* next) {
  const auto columns = Eigen::seqN(first, count);
  if (!coupled_.empty()) {
    gathered_previous_ = previous(coupled_, columns);
    gathered_current_ = current(coupled_, columns);
    gathered_next_.noalias() = T_previous_ * gathered_previous_;
    gathered_next_.noalias() += T_current_ * gathered_current_;
    (*next)(coupled_, columns) = gathered_next_;
  }
  for (size_t f = 0; f < free_.size(); ++f) {
    const int i = free_[f];
    if (in_use != nullptr && !(*in_use)[i]) continue;
    next->row(i).segment(first, count) =
        a_(f) * previous.row(i).segment(first, count) + b_(f) * current.row(i).segment(first, count);
  }
}

void SplitRecurrenceStep::SubtractSolved(const Eigen::Ref<const Eigen::VectorXd>& v,
                                         Eigen::Index column, Eigen::MatrixXd* next) const {
  if (coupled_.empty()) return;
  (*next)(coupled_, column) -= J_next_inverse_ * v(coupled_);
}

}  // namespace railvbi
