// The grouped staircase QR against Eigen's dense Householder QR of the whole matrix: random
// groups (staircases on the shared columns and their own, as crossings on the profile's knots and
// their start states), the same least-squares solution and residual, R^T R = A^T A, Q orthogonal
// and Q^T A = [R; 0].

#include "railvbi/calibrate/grouped_staircase_qr.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <random>

namespace railvbi {
namespace {

struct GroupedMatrix {
  Eigen::MatrixXd whole;                   // in GroupedStaircaseQR's row layout
  std::vector<Eigen::MatrixXd> local;      // each group's rows on its local columns
  std::vector<GroupedStaircaseQR::Group> groups;
};

// `groups` groups of `rows` rows each, on `shared` shared columns and `own` own columns each;
// each group a staircase on its local columns (its first rows dense, like the gauge rows).
GroupedMatrix RandomGroups(int groups, Eigen::Index rows, Eigen::Index shared, Eigen::Index own,
                           unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> jump(0, 3);
  GroupedMatrix m;
  const Eigen::Index cols = shared + groups * own, local_cols = shared + own;
  m.whole = Eigen::MatrixXd::Zero(groups * rows, cols);
  for (int g = 0; g < groups; ++g) {
    GroupedStaircaseQR::Group group;
    group.own_column = shared + g * own;
    group.own_columns = own;
    Eigen::MatrixXd local = Eigen::MatrixXd::Zero(rows, local_cols);
    Eigen::Index first = 0;
    for (Eigen::Index i = 0; i < rows; ++i) {
      // The first rows keep column 0 so that rows >= local columns reach every column.
      if (i >= local_cols / 2 && jump(rng) == 0) first = std::min(local_cols - 1, first + 1);
      group.first_column.push_back(first);
      for (Eigen::Index j = first; j < local_cols; ++j) local(i, j) = normal(rng);
    }
    const Eigen::Index row0 = g * rows;
    m.whole.block(row0, 0, rows, shared) = local.leftCols(shared);
    m.whole.block(row0, group.own_column, rows, own) = local.rightCols(own);
    m.local.push_back(local);
    m.groups.push_back(group);
  }
  return m;
}

class GroupedStaircaseQRTest : public ::testing::TestWithParam<std::tuple<int, int, int, int>> {};

TEST_P(GroupedStaircaseQRTest, EqualsTheDenseQROfTheWholeMatrix) {
  const auto [groups, rows, shared, own] = GetParam();
  const GroupedMatrix m = RandomGroups(groups, rows, shared, own, 7u + groups + rows);
  MatrixPool pool(16);
  GroupedStaircaseQR qr;
  qr.Start(m.whole.cols(), shared, m.groups, &pool);
  for (int g = 0; g < groups; ++g) {
    Eigen::MatrixXd& to_fill = qr.GroupMatrix(g);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const Eigen::Index first = m.groups[g].first_column[i];
      to_fill.row(i).tail(to_fill.cols() - first) = m.local[g].row(i).tail(to_fill.cols() - first);
    }
  }
  qr.Factorize(2);
  ASSERT_EQ(qr.rows(), m.whole.rows());
  ASSERT_EQ(qr.cols(), m.whole.cols());
  const Eigen::Index n = m.whole.cols();

  const Eigen::HouseholderQR<Eigen::MatrixXd> dense(m.whole);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(m.whole.rows(), [&] { return normal(rng); });
  Eigen::MatrixXd y = b;
  qr.ApplyQTranspose(y);
  const Eigen::VectorXd x = qr.RBlock().triangularView<Eigen::Upper>().solve(y.topRows(n));
  const Eigen::VectorXd x_dense = dense.solve(b);
  EXPECT_LT((x - x_dense).norm(), 1e-10 * x_dense.norm());
  // The residual A x - b = -Q [0; (Q^T b)_2].
  y.topRows(n).setZero();
  qr.ApplyQ(y);
  EXPECT_LT((-y - (m.whole * x - b)).norm(), 1e-10 * b.norm());

  const Eigen::MatrixXd R = qr.RBlock().triangularView<Eigen::Upper>();
  const Eigen::MatrixXd AtA = m.whole.transpose() * m.whole;
  EXPECT_LT((R.transpose() * R - AtA).norm(), 1e-11 * AtA.norm());
  Eigen::MatrixXd QtA = m.whole;
  qr.ApplyQTranspose(QtA);
  EXPECT_LT((QtA.topRows(n) - R).norm(), 1e-11 * R.norm());
  EXPECT_LT(QtA.bottomRows(QtA.rows() - n).norm(), 1e-11 * R.norm());
  const Eigen::MatrixXd v = Eigen::MatrixXd::NullaryExpr(m.whole.rows(), 3, [&] { return normal(rng); });
  Eigen::MatrixXd back = v;
  qr.ApplyQTranspose(back);
  EXPECT_NEAR(back.norm(), v.norm(), 1e-11 * v.norm());
  qr.ApplyQ(back);
  EXPECT_LT((back - v).norm(), 1e-12 * v.norm());
  qr.Release(&pool);
  EXPECT_EQ(pool.num_spare(), static_cast<size_t>(groups > 1 ? groups + 1 : 1));
}

INSTANTIATE_TEST_SUITE_P(Shapes, GroupedStaircaseQRTest,
                         ::testing::Values(std::make_tuple(1, 80, 30, 6),    // one group: no stack
                                           std::make_tuple(2, 60, 25, 4),
                                           std::make_tuple(5, 90, 70, 8),    // panels of 64 and more
                                           std::make_tuple(10, 50, 20, 3),
                                           // Wide enough for the trailing columns to be split
                                           // between the two threads.
                                           std::make_tuple(1, 400, 300, 10),
                                           std::make_tuple(3, 300, 200, 8)));

}  // namespace
}  // namespace railvbi
