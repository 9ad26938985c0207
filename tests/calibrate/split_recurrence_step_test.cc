// SplitRecurrenceStep against the whole state's dense algebra: random steps whose Jacobians
// couple a random subset of the states (the others diagonal, as a bridge mode of a span without
// an axle), the transitions and the advanced matrices compared entry by entry.

#include "railvbi/calibrate/split_recurrence_step.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/LU>
#include <random>
#include <vector>

namespace railvbi {
namespace {

using RowMajorMatrix = SplitRecurrenceStep::RowMajorMatrix;

struct RandomStep {
  RowMajorMatrix J[3];
  Eigen::MatrixXd J_knots;
  std::vector<char> coupled;
};

// n states of which those with `coupled` set share dense blocks; a diagonally dominant J_next.
RandomStep MakeStep(int n, int knots, double coupled_share, std::mt19937* rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0), unit(0.0, 1.0);
  RandomStep s;
  s.coupled.resize(n);
  for (int i = 0; i < n; ++i) s.coupled[i] = unit(*rng) < coupled_share;
  for (RowMajorMatrix& J : s.J) {
    J = RowMajorMatrix::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j || (s.coupled[i] && s.coupled[j])) J(i, j) = value(*rng);
      }
    }
  }
  s.J[2].diagonal().array() += 3.0 * n;
  s.J_knots = Eigen::MatrixXd::Zero(n, knots);
  for (int i = 0; i < n; ++i) {
    if (s.coupled[i]) {
      for (int j = 0; j < knots; ++j) s.J_knots(i, j) = value(*rng);
    }
  }
  return s;
}

// The step from dense Jacobians: the states coupled by value (an off-diagonal nonzero, or a
// nonzero load from the profile), their blocks and the diagonals.
SplitRecurrenceStep SplitByValue(const RowMajorMatrix J[3], const Eigen::MatrixXd& J_knots) {
  const int n = static_cast<int>(J[2].rows());
  std::vector<char> is_coupled(n, 0);
  for (int b = 0; b < 3; ++b) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i != j && J[b](i, j) != 0.0) is_coupled[i] = is_coupled[j] = 1;
      }
    }
  }
  for (int i = 0; i < n; ++i) is_coupled[i] |= (J_knots.row(i).array() != 0.0).any();
  std::vector<int> coupled;
  for (int i = 0; i < n; ++i)
    if (is_coupled[i]) coupled.push_back(i);
  RowMajorMatrix blocks[3];
  Eigen::VectorXd diagonals[3];
  for (int b = 0; b < 3; ++b) {
    blocks[b] = J[b](coupled, coupled);
    diagonals[b] = J[b].diagonal();
  }
  return SplitRecurrenceStep(coupled, blocks, diagonals);
}

TEST(SplitRecurrenceStep, EqualsTheWholeStatesTransitionsAndProducts) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (const double share : {0.0, 0.3, 0.7, 1.0}) {
    for (int trial = 0; trial < 5; ++trial) {
      const int n = 3 + trial * 7, knots = 4, columns = 12, first = 3, count = 7;
      const RandomStep s = MakeStep(n, knots, share, &rng);
      const SplitRecurrenceStep split = SplitByValue(s.J, s.J_knots);
      const Eigen::MatrixXd T = split.Transitions();

      const Eigen::MatrixXd J_next_inverse = Eigen::MatrixXd(s.J[2]).inverse();
      Eigen::MatrixXd expected(n, 3 * n);
      expected << -J_next_inverse * s.J[0], -J_next_inverse * s.J[1], J_next_inverse;
      EXPECT_LE((T - expected).cwiseAbs().maxCoeff(), 1e-13) << "share " << share << " n " << n;
      for (const int i : split.coupled()) EXPECT_TRUE(s.coupled[i]) << "state " << i;
      // A free state's row of the transitions, by FreeRow; none for a coupled one.
      for (int i = 0; i < n; ++i) {
        const auto row = split.FreeRow(i);
        const bool free = std::find(split.coupled().begin(), split.coupled().end(), i) ==
                          split.coupled().end();
        ASSERT_EQ(row.has_value(), free) << "state " << i;
        if (free) {
          EXPECT_EQ(row->first, T(i, i)) << "state " << i;
          EXPECT_EQ(row->second, T(i, n + i)) << "state " << i;
        }
      }

      // Operands zero on the rows not in use (as never-coupled states' rows of knots_of are).
      std::vector<char> in_use(n, 1);
      Eigen::MatrixXd previous = Eigen::MatrixXd::NullaryExpr(n, columns, [&] { return value(rng); });
      Eigen::MatrixXd current = Eigen::MatrixXd::NullaryExpr(n, columns, [&] { return value(rng); });
      for (int i = 0; i < n; i += 4) {
        if (s.coupled[i]) continue;
        in_use[i] = 0;
        previous.row(i).setZero();
        current.row(i).setZero();
      }
      SplitRecurrenceStep::Scratch scratch;
      Eigen::MatrixXd next = Eigen::MatrixXd::Zero(n, columns);
      split.Advance(previous, current, first, count, &in_use, &scratch, next);
      const Eigen::VectorXd v = s.J_knots.col(2);
      split.SubtractSolved(v, &scratch, next.col(first + 1));
      // A whole right-hand side (as the sensitivity pass's, nonzero on the free rows too).
      const Eigen::MatrixXd rest = Eigen::MatrixXd::NullaryExpr(n, 3, [&] { return value(rng); });
      split.SubtractSolved(rest, &scratch, next.rightCols(3));
      Eigen::MatrixXd whole = Eigen::MatrixXd::Zero(n, columns);
      whole.middleCols(first, count) = expected.leftCols(n) * previous.middleCols(first, count) +
                                       expected.middleCols(n, n) * current.middleCols(first, count);
      whole.col(first + 1) -= J_next_inverse * v;
      whole.rightCols(3) -= J_next_inverse * rest;
      EXPECT_LE((next - whole).cwiseAbs().maxCoeff(), 1e-12) << "share " << share << " n " << n;
    }
  }
}

// A free row left out of Advance is not written, whatever the operands hold there: the
// output-error pass leaves the rows of a span no axle will reach again as they were (stale),
// and the rows it does compute must not read them.
TEST(SplitRecurrenceStep, AFreeRowLeftOutKeepsWhatItHeld) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const int n = 12, columns = 6;
  const RandomStep s = MakeStep(n, 3, 0.5, &rng);
  const SplitRecurrenceStep split = SplitByValue(s.J, s.J_knots);
  const Eigen::MatrixXd previous = Eigen::MatrixXd::NullaryExpr(n, columns, [&] { return value(rng); });
  const Eigen::MatrixXd current = Eigen::MatrixXd::NullaryExpr(n, columns, [&] { return value(rng); });
  std::vector<char> in_use(n, 1);
  for (int i = 0; i < n; ++i) in_use[i] = s.coupled[i] || i % 2 == 0;
  Eigen::MatrixXd next = Eigen::MatrixXd::Constant(n, columns, 7.0);
  SplitRecurrenceStep::Scratch scratch;
  split.Advance(previous, current, 0, columns, &in_use, &scratch, next);
  Eigen::MatrixXd all = Eigen::MatrixXd::Constant(n, columns, 7.0);
  split.Advance(previous, current, 0, columns, nullptr, &scratch, all);
  int left_out = 0;
  for (int i = 0; i < n; ++i) {
    if (in_use[i]) {
      EXPECT_EQ(next.row(i), all.row(i)) << "row " << i;
    } else {
      ++left_out;
      EXPECT_TRUE((next.row(i).array() == 7.0).all()) << "row " << i << " was written";
    }
  }
  EXPECT_GT(left_out, 0);
}

}  // namespace
}  // namespace railvbi
