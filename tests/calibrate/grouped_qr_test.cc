// The grouped QR against Eigen's dense Householder QR of the whole matrix: random groups, as
// crossings on the profile's knots and their own start states (sweeps, RandomSweepProblem, on
// knot ranges that overlap in part), the same least-squares solution and residual,
// R^T R = A^T A, Q orthogonal and Q^T A = [R; 0].

#include "railvbi/calibrate/grouped_qr.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <memory>
#include <numeric>
#include <random>

#include "random_sweep_problem.h"

namespace railvbi {
namespace {

// The factorization of `whole` (in qr's row layout) against the dense one.
void ExpectEqualsTheDenseQR(const GroupedQR& qr, const Eigen::MatrixXd& whole) {
  ASSERT_EQ(qr.rows(), whole.rows());
  ASSERT_EQ(qr.cols(), whole.cols());
  const Eigen::Index n = whole.cols();

  const Eigen::HouseholderQR<Eigen::MatrixXd> dense(whole);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(whole.rows(), [&] { return normal(rng); });
  Eigen::MatrixXd y = b;
  qr.ApplyQTranspose(y);
  const Eigen::VectorXd x = qr.RBlock().triangularView<Eigen::Upper>().solve(y.topRows(n));
  const Eigen::VectorXd x_dense = dense.solve(b);
  EXPECT_LT((x - x_dense).norm(), 1e-10 * x_dense.norm());
  // The residual A x - b = -Q [0; (Q^T b)_2].
  y.topRows(n).setZero();
  qr.ApplyQ(y);
  EXPECT_LT((-y - (whole * x - b)).norm(), 1e-10 * b.norm());

  const Eigen::MatrixXd R = qr.RBlock().triangularView<Eigen::Upper>();
  const Eigen::MatrixXd AtA = whole.transpose() * whole;
  EXPECT_LT((R.transpose() * R - AtA).norm(), 1e-11 * AtA.norm());
  Eigen::MatrixXd QtA = whole;
  qr.ApplyQTranspose(QtA);
  EXPECT_LT((QtA.topRows(n) - R).norm(), 1e-11 * R.norm());
  EXPECT_LT(QtA.bottomRows(QtA.rows() - n).norm(), 1e-11 * R.norm());
  const Eigen::MatrixXd v =
      Eigen::MatrixXd::NullaryExpr(whole.rows(), 3, [&] { return normal(rng); });
  Eigen::MatrixXd back = v;
  qr.ApplyQTranspose(back);
  EXPECT_NEAR(back.norm(), v.norm(), 1e-11 * v.norm());
  qr.ApplyQ(back);
  EXPECT_LT((back - v).norm(), 1e-12 * v.norm());
}

// Groups factorized by their sweeps: each a random multiple-shooting problem on its knots and its
// own start states, group g's knots `shift` g further along (so the groups share only some of
// them, and the first and last knots are one group's alone); stages of 1 and of several.
TEST(GroupedQR, SweepGroupsEqualTheDenseQROfTheWholeMatrix) {
  for (const int stages : {1, 5}) {
    constexpr int kGroups = 3, kKnots = 30, kShift = 4;
    const int starts = kFirstStarts + 2 * kEntering, total_knots = kKnots + kShift * (kGroups - 1);
    const Eigen::Index cols = total_knots + kGroups * starts;
    std::vector<GroupedQR::Group> groups(kGroups);
    std::vector<std::unique_ptr<SweepQR>> sweeps;
    std::vector<SweepProblem> problems;
    Eigen::Index rows = 0;
    for (int g = 0; g < kGroups; ++g) {
      problems.push_back(RandomSweepProblem(stages, kKnots, 31u + g + stages));
      for (int k = 0; k < kKnots; ++k) groups[g].columns.push_back(kShift * g + k);
      for (int j = 0; j < starts; ++j) groups[g].columns.push_back(total_knots + starts * g + j);
      sweeps.push_back(std::make_unique<SweepQR>(problems[g].A.cols()));
      for (const SweepQR::Stage& stage : problems[g].stages) sweeps[g]->AddStage(stage);
      rows += problems[g].A.rows();
    }
    Eigen::MatrixXd whole = Eigen::MatrixXd::Zero(rows, cols);
    Eigen::Index row0 = 0;
    for (int g = 0; g < kGroups; ++g) {
      const Eigen::MatrixXd& A = problems[g].A;
      for (Eigen::Index j = 0; j < A.cols(); ++j)
        whole.block(row0, groups[g].columns[j], A.rows(), 1) = A.col(j);
      row0 += A.rows();
    }
    MatrixPool pool(4);
    GroupedQR qr;
    qr.Start(cols, groups, std::move(sweeps), &pool);
    // Rows added after the start, as the calibrator adds its priors'.
    for (int g = 0; g < kGroups; ++g)
      for (const auto& [at, entries] : problems[g].sparse) qr.GroupSweep(g).AddRow(at, entries);
    ASSERT_TRUE(qr.Factorize(2));
    ExpectEqualsTheDenseQR(qr, whole);
    qr.Release(&pool);
    EXPECT_EQ(pool.num_spare(), 1u);  // the stacked stage's matrix only
  }
}

}  // namespace
}  // namespace railvbi
