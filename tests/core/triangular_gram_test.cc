// U^T U by halves against the product, with NaN below U's diagonal (read, it would spread), at
// sizes on both sides of where the halving stops.

#include "railvbi/core/triangular_gram.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace railvbi {
namespace {

TEST(TriangularGram, EqualsTheProductAndIgnoresTheLowerTriangle) {
  for (const int n : {1, 7, 96, 97, 300, 1001}) {
    const Eigen::MatrixXd U =
        Eigen::MatrixXd(Eigen::MatrixXd::Random(n, n)).triangularView<Eigen::Upper>();
    Eigen::MatrixXd stored = U;
    stored.triangularView<Eigen::StrictlyLower>().setConstant(NAN);
    const Eigen::MatrixXd S = UpperTriangularGram(stored);
    const Eigen::MatrixXd expected = U.transpose() * U;
    EXPECT_LT((S - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << n;
    EXPECT_EQ(S, S.transpose()) << n;
  }
}

}  // namespace
}  // namespace railvbi
