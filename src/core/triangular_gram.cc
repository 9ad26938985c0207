#include "railvbi/core/triangular_gram.h"

#include <glog/logging.h>

#include <Eigen/Dense>

namespace railvbi {
namespace {

// The lower triangle of U^T U into that of S.
void LowerGram(const Eigen::Ref<const Eigen::MatrixXd>& U, Eigen::Ref<Eigen::MatrixXd> S) {
  const Eigen::Index n = U.rows();
  // Below this size the halving's bookkeeping outweighs the flops it saves.
  constexpr Eigen::Index kSmall = 96;
  if (n <= kSmall) {
    const Eigen::MatrixXd upper = U.triangularView<Eigen::Upper>();
    S.triangularView<Eigen::Lower>() = upper.transpose() * upper;
    return;
  }
  const Eigen::Index h = n / 2;
  const auto B = U.topRightCorner(h, n - h);
  LowerGram(U.topLeftCorner(h, h), S.topLeftCorner(h, h));
  S.bottomLeftCorner(n - h, h).noalias() =
      B.transpose() * U.topLeftCorner(h, h).triangularView<Eigen::Upper>();
  LowerGram(U.bottomRightCorner(n - h, n - h), S.bottomRightCorner(n - h, n - h));
  S.bottomRightCorner(n - h, n - h).selfadjointView<Eigen::Lower>().rankUpdate(B.transpose());
}

}  // namespace

Eigen::MatrixXd UpperTriangularGram(const Eigen::Ref<const Eigen::MatrixXd>& U) {
  CHECK_EQ(U.rows(), U.cols()) << "UpperTriangularGram: U must be square";
  const Eigen::Index n = U.rows();
  Eigen::MatrixXd S(n, n);
  LowerGram(U, S);
  for (Eigen::Index j = 0; j + 1 < n; ++j)
    S.row(j).tail(n - j - 1) = S.col(j).tail(n - j - 1).transpose();
  return S;
}

}  // namespace railvbi
