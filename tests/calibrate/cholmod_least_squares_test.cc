// The variable projection's inner solver (CHOLMOD's supernodal Cholesky of J^T J, Jacobi
// scaled, in its own elimination order) against a dense LLT of the same normal equations.

#include "railvbi/calibrate/cholmod_least_squares.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace railvbi {
namespace {

using SparseMatrix = CholmodLeastSquares::SparseMatrix;

// A banded least-squares design J (rows x n, each row touching 3 neighbouring unknowns, scales
// spread over 1e-3..1e3 so that the Jacobi scaling matters), its transpose and the lower
// triangle of J^T J.
struct Design {
  Design(int n, int rows, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows, n);
    for (int i = 0; i < rows; ++i) {
      const int first = i % (n - 2);
      for (int j = first; j < first + 3; ++j) J(i, j) = uniform(rng);
    }
    for (int j = 0; j < n; ++j) J.col(j) *= std::pow(10.0, 3.0 * uniform(rng));
    dense = J;
    J_t = J.transpose().sparseView();
    const Eigen::MatrixXd H = J.transpose() * J;
    normal = Eigen::MatrixXd(H.triangularView<Eigen::Lower>()).sparseView();
    // Every column's first stored entry must be its diagonal (as SeparableProblem makes it).
    normal.makeCompressed();
  }
  Eigen::MatrixXd dense;
  SparseMatrix J_t, normal;
};

TEST(CholmodLeastSquares, SolveAndFitMatchADenseCholesky) {
  const Design d(40, 120, 7);
  CholmodLeastSquares solver;
  ASSERT_TRUE(solver.Factorize(d.J_t, d.normal));
  const Eigen::MatrixXd H = d.dense.transpose() * d.dense;
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  ASSERT_EQ(llt.info(), Eigen::Success);

  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(40, 3);
  EXPECT_TRUE(solver.Solve(rhs).isApprox(llt.solve(rhs), 1e-8));

  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(120, 2);
  Eigen::MatrixXd X;
  const Eigen::MatrixXd residual = solver.FitResiduals(B, &X);
  const Eigen::MatrixXd X_dense = llt.solve(d.dense.transpose() * B);
  EXPECT_TRUE(X.isApprox(X_dense, 1e-8));
  EXPECT_TRUE(residual.isApprox(B - d.dense * X_dense, 1e-10));
  // The residuals are orthogonal to the design's columns (the least-squares condition).
  EXPECT_LT((d.dense.transpose() * residual).norm(), 1e-8 * (d.dense.norm() * B.norm()));
}

// e^T H^-1 e on the unknowns ordered last (the trailing block's forward solve) and elsewhere
// (full solves) against the dense inverse; the factor follows new values of the same pattern.
TEST(CholmodLeastSquares, QuadraticFormsMatchTheDenseInverseOnBothPaths) {
  Design d(30, 90, 11);
  CholmodLeastSquares solver;
  solver.OrderLast({24, 25, 26, 27, 28, 29});
  for (int refactor = 0; refactor < 2; ++refactor) {
    ASSERT_TRUE(solver.Factorize(d.J_t, d.normal));
    const Eigen::MatrixXd inverse = (d.dense.transpose() * d.dense).inverse();
    Eigen::MatrixXd trailing = Eigen::MatrixXd::Zero(30, 2), anywhere = trailing;
    trailing(25, 0) = 1.0, trailing(27, 0) = -0.5, trailing(29, 1) = 2.0;
    anywhere(3, 0) = 1.0, anywhere(28, 0) = 0.25, anywhere(10, 1) = -1.0;
    for (const Eigen::MatrixXd& E : {trailing, anywhere}) {
      const Eigen::VectorXd forms = solver.QuadraticForms(E.sparseView());
      const Eigen::VectorXd expected = (E.transpose() * inverse * E).diagonal();
      EXPECT_TRUE(forms.isApprox(expected, 1e-7)) << forms.transpose() << " vs "
                                                  << expected.transpose();
    }
    // Same pattern, new values: the analysis is kept, the numbers follow.
    d.dense *= 1.5;
    d.J_t = d.dense.transpose().sparseView();
    const Eigen::MatrixXd H = d.dense.transpose() * d.dense;
    d.normal = Eigen::MatrixXd(H.triangularView<Eigen::Lower>()).sparseView();
  }
}

TEST(CholmodLeastSquares, ReportsASingularDesign) {
  Design d(20, 60, 3);
  d.dense.col(7).setZero();  // an unknown no row determines
  d.J_t = d.dense.transpose().sparseView();
  Eigen::MatrixXd H = d.dense.transpose() * d.dense;
  H(7, 7) = 0.0;
  // Keep the diagonal entry stored (the pattern's first entry of each column), as zero.
  SparseMatrix normal = Eigen::MatrixXd(H.triangularView<Eigen::Lower>()).sparseView(0.0, 0.0);
  normal.coeffRef(7, 7) = 0.0;
  normal.makeCompressed();
  CholmodLeastSquares solver;
  EXPECT_FALSE(solver.Factorize(d.J_t, normal));
}

}  // namespace
}  // namespace railvbi
