#include "railvbi/calibrate/split_recurrence_step.h"

#include <Eigen/LU>
#include <algorithm>

namespace railvbi {

SplitRecurrenceStep::SplitRecurrenceStep(std::vector<int> coupled, const RowMajorMatrix blocks[3],
                                         const Eigen::VectorXd diagonals[3])
    : n_(static_cast<int>(diagonals[2].size())), coupled_(std::move(coupled)) {
  std::vector<char> is_coupled(n_, 0);
  for (const int i : coupled_) is_coupled[i] = 1;
  for (int i = 0; i < n_; ++i)
    if (!is_coupled[i]) free_.push_back(i);
  if (!coupled_.empty()) {
    J_next_inverse_ = Eigen::PartialPivLU<Eigen::MatrixXd>(blocks[2]).inverse();
    T_previous_.noalias() = -J_next_inverse_ * blocks[0];
    T_current_.noalias() = -J_next_inverse_ * blocks[1];
  }
  const Eigen::Index m = static_cast<Eigen::Index>(free_.size());
  a_.resize(m);
  b_.resize(m);
  inverse_.resize(m);
  for (Eigen::Index f = 0; f < m; ++f) {
    const int i = free_[f];
    inverse_(f) = 1.0 / diagonals[2](i);
    a_(f) = -diagonals[0](i) * inverse_(f);
    b_(f) = -diagonals[1](i) * inverse_(f);
  }
}

void SplitRecurrenceStep::Advance(const Eigen::Ref<const Eigen::MatrixXd>& previous,
                                  const Eigen::Ref<const Eigen::MatrixXd>& current,
                                  Eigen::Index first, Eigen::Index count,
                                  const std::vector<char>* in_use, Scratch* scratch,
                                  Eigen::Ref<Eigen::MatrixXd> next) const {
  const auto columns = Eigen::seqN(first, count);
  if (!coupled_.empty()) {
    scratch->previous = previous(coupled_, columns);
    scratch->current = current(coupled_, columns);
    scratch->next.noalias() = T_previous_ * scratch->previous;
    scratch->next.noalias() += T_current_ * scratch->current;
    next(coupled_, columns) = scratch->next;
  }
  for (size_t f = 0; f < free_.size(); ++f) {
    const int i = free_[f];
    if (in_use != nullptr && !(*in_use)[i]) continue;
    next.row(i).segment(first, count) =
        a_(f) * previous.row(i).segment(first, count) + b_(f) * current.row(i).segment(first, count);
  }
}

void SplitRecurrenceStep::SubtractSolved(const Eigen::Ref<const Eigen::MatrixXd>& rest,
                                         Scratch* scratch, Eigen::Ref<Eigen::MatrixXd> next) const {
  if (!coupled_.empty()) {
    scratch->previous = rest(coupled_, Eigen::all);
    scratch->next.noalias() = J_next_inverse_ * scratch->previous;
    next(coupled_, Eigen::all) -= scratch->next;
  }
  for (size_t f = 0; f < free_.size(); ++f) next.row(free_[f]) -= inverse_(f) * rest.row(free_[f]);
}

std::optional<std::pair<double, double>> SplitRecurrenceStep::FreeRow(int i) const {
  const auto it = std::lower_bound(free_.begin(), free_.end(), i);
  if (it == free_.end() || *it != i) return std::nullopt;
  const Eigen::Index f = it - free_.begin();
  return std::make_pair(a_(f), b_(f));
}

Eigen::MatrixXd SplitRecurrenceStep::Transitions() const {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n_, 3 * n_);
  auto T_previous = T.leftCols(n_), T_current = T.middleCols(n_, n_),
       J_next_inverse = T.rightCols(n_);
  if (!coupled_.empty()) {
    T_previous(coupled_, coupled_) = T_previous_;
    T_current(coupled_, coupled_) = T_current_;
    J_next_inverse(coupled_, coupled_) = J_next_inverse_;
  }
  for (size_t f = 0; f < free_.size(); ++f) {
    const int i = free_[f];
    T_previous(i, i) = a_(f);
    T_current(i, i) = b_(f);
    J_next_inverse(i, i) = inverse_(f);
  }
  return T;
}

}  // namespace railvbi
