// The sweep QR against Eigen's dense Householder QR of the whole matrix written out: random
// problems in multiple-shooting form shaped like the calibrator's (RandomSweepProblem): the same
// least-squares solution and residual, Q orthogonal, Q^T A = [R; 0], and UpperR()^T UpperR() =
// A^T A.

#include "railvbi/calibrate/sweep_qr.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>

#include "random_sweep_problem.h"

namespace railvbi {
namespace {

SweepQR Factorized(const SweepProblem& p) {
  SweepQR qr(p.A.cols());
  for (const SweepQR::Stage& stage : p.stages) qr.AddStage(stage);
  for (const auto& [at, entries] : p.sparse) qr.AddRow(at, entries);
  EXPECT_TRUE(qr.Factorize());
  return qr;
}

// `knots`: how many of z's first columns are knots (by default, RandomSweepProblem's).
void ExpectEqualsTheDenseQR(const SweepProblem& p, Eigen::Index knots = -1) {
  const SweepQR qr = Factorized(p);
  const Eigen::Index nz = p.A.cols(), rows = p.A.rows();
  ASSERT_EQ(qr.rows(), rows);
  const double scale = p.A.norm();

  // The least-squares solution and residual.
  const Eigen::VectorXd expected = p.A.householderQr().solve(p.b);
  Eigen::MatrixXd y = p.b;
  qr.ApplyQTranspose(y);
  const Eigen::VectorXd z = qr.SolveR(y.topRows(nz));
  EXPECT_LT((z - expected).norm(), 1e-10 * expected.norm());
  y.topRows(nz).setZero();
  qr.ApplyQ(y);
  const Eigen::VectorXd residual = p.b - p.A * expected;
  EXPECT_LT((y.col(0) - residual).norm(), 1e-10 * p.b.norm());

  // Q orthogonal.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(rows, 3, [&] { return normal(rng); });
  Eigen::MatrixXd W = X;
  qr.ApplyQTranspose(W);
  EXPECT_NEAR(W.norm(), X.norm(), 1e-12 * X.norm());
  qr.ApplyQ(W);
  EXPECT_LT((W - X).norm(), 1e-12 * X.norm());

  // Q^T A = [R; 0]: below R nothing is left, and R^-1 of R's rows is the identity.
  Eigen::MatrixXd QtA = p.A;
  qr.ApplyQTranspose(QtA);
  EXPECT_LT(QtA.bottomRows(rows - nz).norm(), 1e-12 * scale);
  EXPECT_LT((qr.SolveR(QtA.topRows(nz)) - Eigen::MatrixXd::Identity(nz, nz)).norm(), 1e-9);

  // R in z's order.
  const Eigen::MatrixXd U = qr.UpperR();
  ASSERT_EQ(U.rows(), nz);
  const Eigen::MatrixXd AtA = p.A.transpose() * p.A;
  EXPECT_LT((U.transpose() * U - AtA).norm(), 1e-12 * AtA.norm());
  // |R_jj| in elimination order: a reordering of R's own (the same product of R^T R's pivots).
  const Eigen::VectorXd diagonal = qr.AbsDiagonal();
  EXPECT_NEAR(diagonal.array().log().sum(), U.diagonal().cwiseAbs().array().log().sum(), 1e-9);

  // The variances of every column alone and of weighted triples of neighbouring columns (a
  // roughness-like row ties them at one stage), against (A^T A)^-1 = R_d^-1 R_d^-T from the dense
  // QR (never A^T A itself, whose inverse loses twice the digits).
  const Eigen::MatrixXd R_dense =
      p.A.householderQr().matrixQR().topRows(nz).triangularView<Eigen::Upper>();
  std::vector<SweepQR::Combination> combinations;
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(nz, 0);
  const auto add = [&](SweepQR::Combination e) {
    weights.conservativeResize(nz, weights.cols() + 1);
    weights.col(weights.cols() - 1).setZero();
    for (const auto& [j, w] : e) weights(j, weights.cols() - 1) += w;
    combinations.push_back(std::move(e));
  };
  for (Eigen::Index j = 0; j < nz; ++j) add({{j, 1.0}});
  if (knots < 0) knots = nz - kFirstStarts - 2 * kEntering;
  for (Eigen::Index i = 1; i + 1 < knots; ++i) add({{i - 1, 1.0 / 6}, {i, 4.0 / 6}, {i + 1, -0.3}});
  const Eigen::VectorXd variance = qr.Variances(combinations);
  const Eigen::VectorXd expected_variance =
      R_dense.transpose().triangularView<Eigen::Lower>().solve(weights).colwise().squaredNorm();
  ASSERT_EQ(variance.size(), expected_variance.size());
  for (Eigen::Index c = 0; c < variance.size(); ++c)
    EXPECT_NEAR(variance(c), expected_variance(c), 1e-9 * expected_variance(c))
        << "combination " << c;

  // R^-T: (A^T A)^-1 X = R^-1 R^-T X, and |R^-T x|^2 = x^T (A^T A)^-1 x.
  const Eigen::MatrixXd Y = qr.SolveRTranspose(X.topRows(nz));
  const Eigen::MatrixXd expected_solve = R_dense.triangularView<Eigen::Upper>().solve(
      R_dense.transpose().triangularView<Eigen::Lower>().solve(X.topRows(nz)));
  EXPECT_LT((qr.SolveR(Y) - expected_solve).norm(), 1e-9 * expected_solve.norm());
  const Eigen::VectorXd quadratic = (X.topRows(nz).transpose() * expected_solve).diagonal();
  for (Eigen::Index c = 0; c < quadratic.size(); ++c)
    EXPECT_NEAR(Y.col(c).squaredNorm(), quadratic(c), 1e-9 * quadratic(c));
}

class SweepQRTest : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(SweepQRTest, EqualsTheDenseQROfTheWholeMatrix) {
  const auto [stages, knots] = GetParam();
  ExpectEqualsTheDenseQR(RandomSweepProblem(stages, knots, 11u + stages));
}

// Two independent chains on the same knots (two crossings of one track: their own states and
// start states, the knots shared), the second begun a stage later and ended a stage earlier,
// taken side by side stage by stage, equal the dense QR of their rows stacked: with as few rows
// per stage as a part reads, and with three times as many (each part's block then reduced to its
// triangle before the stage is stacked).
TEST(SweepQR, ChainsSideBySideEqualTheDenseQROfBoth) {
  constexpr int kKnots = 40, kStages = 6;
  for (const int rows_per_stage : {kRowsPerStage, 3 * kRowsPerStage}) {
    SCOPED_TRACE(rows_per_stage);
    const SweepProblem first = RandomSweepProblem(kStages, kKnots, 5u, rows_per_stage),
                       second = RandomSweepProblem(kStages - 2, kKnots, 6u, rows_per_stage);
    const Eigen::Index nz1 = first.A.cols(), starts2 = second.A.cols() - kKnots;
    const Eigen::Index rows1 = first.A.rows(), rows2 = second.A.rows();
    // The second chain's start states after the first's; its rows after the first's.
    const auto column = [&](Eigen::Index j) { return j < kKnots ? j : j + nz1 - kKnots; };
    SweepProblem both;
    both.A = Eigen::MatrixXd::Zero(rows1 + rows2, nz1 + starts2);
    both.A.topLeftCorner(rows1, nz1) = first.A;
    for (Eigen::Index j = 0; j < second.A.cols(); ++j)
      both.A.col(column(j)).tail(rows2) = second.A.col(j);
    both.b.resize(rows1 + rows2);
    both.b << first.b, second.b;
    both.sparse = first.sparse;
    for (auto [row, entries] : second.sparse) {
      for (auto& entry : entries) entry.first = column(entry.first);
      both.sparse.emplace_back(row + rows1, entries);
    }
    for (int s = 0; s < kStages; ++s) {
      SweepQR::Stage part;
      if (s >= 1 && s <= kStages - 2) {
        part = second.stages[s - 1];
        for (Eigen::Index& j : part.columns) j = column(j);
        for (Eigen::Index& row : part.row_index) row += rows1;
      }
      both.stages.push_back(SweepQR::SideBySide({first.stages[s], part}));
    }
    ExpectEqualsTheDenseQR(both, kKnots);
  }
}

// A sweep on the same (shared) stages under other sparse rows (here the priors' rows three times
// as heavy, and one of them dropped) equals the dense QR of the matrix with those rows, and the
// first sweep, factorized before, still solves its own problem.
TEST(SweepQR, SameStagesUnderOtherRows) {
  const SweepProblem p = RandomSweepProblem(9, 40, 5u);
  const SweepQR qr = Factorized(p);
  SweepQR other = qr.SameStages();
  Eigen::MatrixXd A = p.A;
  Eigen::VectorXd b = p.b;
  const Eigen::Index dropped = p.sparse.back().first;
  for (size_t r = 0; r + 1 < p.sparse.size(); ++r) {
    auto [at, entries] = p.sparse[r];
    for (auto& entry : entries) entry.second *= 3.0;
    other.AddRow(at, entries);
    A.row(at) *= 3.0;
  }
  other.AddRow(dropped, {});  // a row of zeros: the row numbers stay a permutation
  A.row(dropped).setZero();
  b(dropped) = 0.0;
  ASSERT_TRUE(other.Factorize());
  ASSERT_EQ(other.rows(), A.rows());
  const Eigen::Index nz = A.cols();
  for (const auto& [sweep, matrix, rhs] :
       {std::tuple<const SweepQR*, const Eigen::MatrixXd*, const Eigen::VectorXd*>{&other, &A, &b},
        {&qr, &p.A, &p.b}}) {
    const Eigen::VectorXd expected = matrix->householderQr().solve(*rhs);
    Eigen::MatrixXd y = *rhs;
    sweep->ApplyQTranspose(y);
    EXPECT_LT((sweep->SolveR(y.topRows(nz)) - expected).norm(), 1e-10 * expected.norm());
  }
}

// A combination of columns no stage reads together: a knot the last stage is first to read and a
// start state only the first stage reads.
TEST(SweepQR, VariancesOfColumnsNeverReadTogetherAreNaN) {
  const SweepProblem p = RandomSweepProblem(6, 40, 5u);
  const SweepQR qr = Factorized(p);
  const Eigen::Index last_stage_knot = p.stages.back().columns.back();
  const Eigen::Index first_start = 40;  // z's first start state: stage 0's
  const Eigen::VectorXd variance =
      qr.Variances({{{last_stage_knot, 1.0}, {first_start, 1.0}}, {{first_start, 1.0}}});
  EXPECT_TRUE(std::isnan(variance(0)));
  EXPECT_GT(variance(1), 0.0);
}

// Stages without rows and a transition to an empty state in the middle of the sweep (the frontier
// then carries no state), the stage before it reading a column of its own: the same solution.
TEST(SweepQR, StagesWithoutRowsAndAnEmptyStateBetween) {
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); }));
  };
  SweepProblem p;
  const Eigen::Index nz = 6;
  Eigen::Index row = 0;
  p.A = Eigen::MatrixXd::Zero(0, nz);
  // A stage without a state of its own: its rows written out are its rows on its columns.
  const auto add_rows = [&](const SweepQR::Stage& stage) {
    std::vector<Eigen::Index> numbers;
    p.A.conservativeResize(p.A.rows() + stage.rows.rows(), nz);
    p.A.bottomRows(stage.rows.rows()).setZero();
    for (Eigen::Index i = 0; i < stage.rows.rows(); ++i) {
      for (size_t k = 0; k < stage.columns.size(); ++k)
        p.A(row, stage.columns[k]) = stage.rows(i, k);
      numbers.push_back(row++);
    }
    return numbers;
  };
  // Stage 0 reads z 0-2 (8 rows) and hands a state of 2 on; stage 1 (no rows) reads z 3 and hands
  // on nothing; stage 2 reads z 3-5 (8 rows).
  SweepQR::Stage s0, s1, s2;
  s0.columns = {0, 1, 2};
  s0.rows = random(8, 3);
  s0.row_index = add_rows(s0);
  s0.transition = random(2, 3);
  s1.state_size = 2;
  s1.columns = {3};
  s1.rows = Eigen::MatrixXd(0, 3);
  s1.transition = Eigen::MatrixXd(0, 3);
  s2.columns = {3, 4, 5};
  s2.rows = random(8, 3);
  s2.row_index = add_rows(s2);
  p.stages = {s0, s1, s2};
  p.b = random(row, 1);
  ExpectEqualsTheDenseQR(p);
}

// A column no row reads is left with R_jj = 0 (the caller's rank test sees it); a stage with
// fewer rows than the columns due there cannot be factorized.
TEST(SweepQR, RankDeficienciesShow) {
  SweepQR::Stage stage;
  stage.columns = {0, 1};
  stage.rows = Eigen::MatrixXd::Zero(3, 2);
  stage.rows.topRows(2) = 3.0 * Eigen::Matrix2d::Identity();
  stage.row_index = {0, 1, 2};
  SweepQR unread(3);
  unread.AddStage(stage);
  ASSERT_TRUE(unread.Factorize());
  EXPECT_EQ(unread.AbsDiagonal().minCoeff(), 0.0);
  EXPECT_EQ(unread.AbsDiagonal().maxCoeff(), 3.0);

  stage.rows = Eigen::MatrixXd::Ones(1, 2);
  stage.row_index = {0};
  SweepQR short_of_rows(2);
  short_of_rows.AddStage(stage);
  EXPECT_FALSE(short_of_rows.Factorize());
}

INSTANTIATE_TEST_SUITE_P(Shapes, SweepQRTest,
                         ::testing::Values(std::make_tuple(1, 20), std::make_tuple(2, 24),
                                           std::make_tuple(6, 40), std::make_tuple(12, 60)));

}  // namespace
}  // namespace railvbi
