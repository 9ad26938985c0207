#include "railvbi/calibrate/staircase_qr.h"

#include <glog/logging.h>

#include <Eigen/Householder>
#include <Eigen/QR>
#include <algorithm>

#include "railvbi/core/parallel_for.h"

namespace railvbi {
namespace {

// Wide enough for Eigen to apply a panel's reflectors as blocks (it does from 48 on), narrow
// enough that a panel's rows follow the staircase closely.
constexpr Eigen::Index kPanelWidth = 64;

}  // namespace

void StaircaseQR::Compute(const Eigen::MatrixXd& a,
                          const std::vector<Eigen::Index>& first_column) {
  Eigen::MatrixXd& to_fill = Start(a.cols(), first_column);
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    CHECK(a.row(i).head(first_column[i]).isZero(0.0)) << "StaircaseQR: row " << i
                                                       << " nonzero left of its first column";
    to_fill.row(i).tail(a.cols() - first_column[i]) = a.row(i).tail(a.cols() - first_column[i]);
  }
  Factorize();
}

Eigen::MatrixXd& StaircaseQR::Start(Eigen::Index cols,
                                    const std::vector<Eigen::Index>& first_column,
                                    Eigen::MatrixXd storage) {
  const Eigen::Index m = static_cast<Eigen::Index>(first_column.size()), n = cols;
  CHECK_GE(m, n) << "StaircaseQR: fewer rows than columns";
  CHECK(std::is_sorted(first_column.begin(), first_column.end()))
      << "StaircaseQR: rows not in staircase order";
  factors_ = std::move(storage);
  factors_.resize(m, n);  // unset (kept if already m x n): only the envelope is set below
  panels_.clear();
  for (Eigen::Index j0 = 0; j0 < n; j0 += kPanelWidth) {
    Panel panel;
    panel.column = j0;
    panel.width = std::min(kPanelWidth, n - j0);
    const Eigen::Index last = j0 + panel.width - 1;
    // The rows that reach the panel (first <= its last column), and at least down to its
    // diagonal's end so that every column gets its reflector.
    const Eigen::Index reach = std::upper_bound(first_column.begin(), first_column.end(), last) -
                               first_column.begin();
    panel.row_end = std::max(reach, std::min(m, last + 1));
    // Every later panel's rows include these: the panel's columns are read down to row_end.
    factors_.block(0, j0, panel.row_end, panel.width).setZero();
    panels_.push_back(std::move(panel));
  }
  return factors_;
}

Eigen::MatrixXd StaircaseQR::ReleaseStorage() {
  panels_.clear();
  return std::move(factors_);
}

void StaircaseQR::Factorize(int threads) {
  const Eigen::Index n = cols();
  for (Panel& panel : panels_) {
    const Eigen::Index j0 = panel.column, end = j0 + panel.width;
    Eigen::Ref<Eigen::MatrixXd> block = factors_.block(j0, j0, panel.row_end - j0, panel.width);
    Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(block);
    panel.coefficients = qr.hCoeffs();
    // The trailing columns take the panel's reflectors independently: in pieces of at least a
    // panel's width, side by side.
    const Eigen::Index width = n - end;
    const int pieces = static_cast<int>(std::max<Eigen::Index>(
        1, std::min<Eigen::Index>(threads, width / kPanelWidth)));
    ParallelFor(width > 0 ? pieces : 0, pieces, [&](int piece) {
      const Eigen::Index c0 = end + width * piece / pieces, c1 = end + width * (piece + 1) / pieces;
      Eigen::Ref<Eigen::MatrixXd> trailing = factors_.block(j0, c0, panel.row_end - j0, c1 - c0);
      ApplyPanel(panel, /*transpose=*/true, &trailing);
    });
  }
}

template <typename Dest>
void StaircaseQR::ApplyPanel(const Panel& panel, bool transpose, Dest* x) const {
  const auto vectors =
      factors_.block(panel.column, panel.column, panel.row_end - panel.column, panel.width);
  const auto reflectors = Eigen::householderSequence(vectors, panel.coefficients);
  if (transpose) {
    reflectors.transpose().applyThisOnTheLeft(*x);
  } else {
    reflectors.applyThisOnTheLeft(*x);
  }
}

void StaircaseQR::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows()) << "StaircaseQR::ApplyQTranspose: rows";
  for (const Panel& panel : panels_) {
    Eigen::Ref<Eigen::MatrixXd> part = x.middleRows(panel.column, panel.row_end - panel.column);
    ApplyPanel(panel, true, &part);
  }
}

void StaircaseQR::ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows()) << "StaircaseQR::ApplyQ: rows";
  for (auto it = panels_.rbegin(); it != panels_.rend(); ++it) {
    Eigen::Ref<Eigen::MatrixXd> part = x.middleRows(it->column, it->row_end - it->column);
    ApplyPanel(*it, false, &part);
  }
}

Eigen::VectorXd StaircaseQR::Solve(const Eigen::VectorXd& b) const {
  Eigen::MatrixXd y = b;
  ApplyQTranspose(y);
  return RBlock().triangularView<Eigen::Upper>().solve(y.topRows(cols()));
}

}  // namespace railvbi
