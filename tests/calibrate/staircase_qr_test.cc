// The staircase QR against Eigen's dense Householder QR on random staircase matrices: the same
// least-squares solution, R^T R = A^T A, Q orthogonal and Q^T A = [R; 0].

#include "railvbi/calibrate/staircase_qr.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <random>

namespace railvbi {
namespace {

struct Staircase {
  Eigen::MatrixXd a;
  std::vector<Eigen::Index> first;
};

// Rows whose first nonzero column rises at random (in jumps up to `max_jump`), some rows also
// ending early, a few dense rows on top (like the calibrator's gauge rows).
Staircase RandomStaircase(Eigen::Index rows, Eigen::Index cols, int max_jump, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> jump(0, max_jump);
  Staircase s;
  s.a = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::Index first = 0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    if (i >= 3 && jump(rng) == 0) first = std::min(cols - 1, first + jump(rng));
    s.first.push_back(first);
    const Eigen::Index end = (i % 7 == 0) ? std::min(cols, first + 3) : cols;
    for (Eigen::Index j = first; j < end; ++j) s.a(i, j) = normal(rng);
  }
  return s;
}

class StaircaseQRTest : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(StaircaseQRTest, EqualsTheDenseQR) {
  const auto [rows, cols, max_jump] = GetParam();
  const Staircase s = RandomStaircase(rows, cols, max_jump, 17u + rows + cols);
  // Enough rows must reach the last columns for a full rank: the staircase's top is not empty.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(rows);
  for (Eigen::Index i = 0; i < rows; ++i) b(i) = normal(rng);

  StaircaseQR qr;
  qr.Compute(s.a, s.first);
  const Eigen::HouseholderQR<Eigen::MatrixXd> dense(s.a);
  const Eigen::VectorXd x = qr.Solve(b), x_dense = dense.solve(b);
  EXPECT_LT((x - x_dense).norm(), 1e-10 * x_dense.norm());

  const Eigen::MatrixXd R = qr.RBlock().triangularView<Eigen::Upper>();
  const Eigen::MatrixXd AtA = s.a.transpose() * s.a;
  EXPECT_LT((R.transpose() * R - AtA).norm(), 1e-11 * AtA.norm());
  EXPECT_LT((qr.AbsDiagonal() - dense.matrixQR().diagonal().cwiseAbs()).norm(),
            1e-10 * qr.AbsDiagonal().norm());

  Eigen::MatrixXd QtA = s.a;
  qr.ApplyQTranspose(QtA);
  EXPECT_LT((QtA.topRows(cols) - R).norm(), 1e-11 * R.norm());
  EXPECT_LT(QtA.bottomRows(rows - cols).norm(), 1e-11 * R.norm());

  Eigen::MatrixXd I = Eigen::MatrixXd::Identity(rows, rows);
  qr.ApplyQ(I);  // Q itself
  EXPECT_LT((I.transpose() * I - Eigen::MatrixXd::Identity(rows, rows)).norm(), 1e-12 * rows);
  Eigen::MatrixXd back = I.transpose();
  qr.ApplyQ(back);  // Q Q^T
  EXPECT_LT((back - Eigen::MatrixXd::Identity(rows, rows)).norm(), 1e-12 * rows);
}

// Narrower than a panel, several panels, steps wider than a panel, a square case.
INSTANTIATE_TEST_SUITE_P(Shapes, StaircaseQRTest,
                         ::testing::Values(std::make_tuple(60, 20, 3), std::make_tuple(700, 200, 4),
                                           std::make_tuple(900, 300, 90),
                                           std::make_tuple(150, 150, 1)));

TEST(StaircaseQR, RejectsRowsOutOfStaircaseOrder) {
  StaircaseQR qr;
  EXPECT_DEATH(qr.Compute(Eigen::MatrixXd::Identity(3, 3), {0, 2, 1}), "staircase order");
}

}  // namespace
}  // namespace railvbi
