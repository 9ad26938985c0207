#include "railvbi/calibrate/separable_problem.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace railvbi {
namespace {

// r = A1 x1 + A2 x2 + theta-weighted x3 (bilinear in theta and x3), with a fixed pseudo-random
// A per block: every Jacobian entry distinct.
struct MixingResidual {
  explicit MixingResidual(int seed) : seed_(seed) {}
  template <typename T>
  bool operator()(const T* x1, const T* x2, const T* x3, const T* theta, T* r) const {
    for (int i = 0; i < 3; ++i) {
      const double a = 0.3 + 0.1 * ((seed_ * 7 + i * 3) % 11);
      r[i] = a * x1[0] + (a + 0.2) * x2[0] - (a - 0.5) * x2[1] +
             theta[0] * (x3[0] * (1.0 + 0.1 * i) + x3[2] * a) + theta[1] * x3[1];
    }
    return true;
  }
  int seed_;
};

class SeparableProblemTest : public ::testing::Test {
 protected:
  void SetUp() override {
    a_ << 0.5;
    b_ << 1.0, -2.0;
    c_ << 0.1, 0.2, 0.3;
    d_ << 2.0, 3.0;
    e_ << 7.0;
    theta_ << 1.5, -0.5;
    AddBlocks(&problem_, new ceres::HuberLoss(0.5));
  }

  // Blocks in different orders and combinations, one of them constant (e_), the second under
  // `second_loss` (may be null).
  void AddBlocks(ceres::Problem* problem, ceres::LossFunction* second_loss) {
    problem->AddResidualBlock(Mixing(1), nullptr, a_.data(), b_.data(), c_.data(), theta_.data());
    problem->AddResidualBlock(Mixing(2), second_loss, e_.data(), d_.data(), c_.data(),
                              theta_.data());
    problem->AddResidualBlock(Mixing(3), nullptr, a_.data(), d_.data(), c_.data(), theta_.data());
    problem->SetParameterBlockConstant(e_.data());
  }

  static ceres::CostFunction* Mixing(int seed) {
    return new ceres::AutoDiffCostFunction<MixingResidual, 3, 1, 2, 3, 2>(new MixingResidual(seed));
  }

  Eigen::Matrix<double, 1, 1> a_, e_;
  Eigen::Vector2d b_, d_, theta_;
  Eigen::Vector3d c_;
  ceres::Problem problem_;
};

TEST_F(SeparableProblemTest, NormalMatrixIsTheLowerTriangleOfJzTransposeJz) {
  SeparableProblem separable(&problem_, theta_.data());
  ASSERT_EQ(separable.num_inner(), 1 + 2 + 3 + 2);
  ASSERT_EQ(separable.num_theta(), 2);
  EXPECT_FALSE(separable.linear_in_z());

  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  for (int call = 0; call < 2; ++call) {  // the second sums into the same storage again
    separable.Linearize(&r, &J_theta, SeparableProblem::Derivatives::kJacobianAndNormal);
    const SeparableProblem::SparseMatrix& normal = separable.normal();
    const Eigen::MatrixXd dense_J_z_t(separable.jacobian_t());
    const Eigen::MatrixXd expected = dense_J_z_t * dense_J_z_t.transpose();
    const Eigen::MatrixXd lower(normal);
    ASSERT_EQ(lower.rows(), expected.rows());
    EXPECT_TRUE(lower.isApprox(Eigen::MatrixXd(expected.triangularView<Eigen::Lower>()), 1e-14))
        << "call " << call << "\n"
        << lower << "\nexpected\n"
        << expected;
    EXPECT_GT(expected.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().sum(),
              0.0);
    // Each column's first stored entry is its diagonal (what the Jacobi scaling reads).
    for (int j = 0; j < normal.outerSize(); ++j)
      EXPECT_EQ(normal.innerIndexPtr()[normal.outerIndexPtr()[j]], j);
  }
}

TEST_F(SeparableProblemTest, NormalMatrixFollowsTheParameters) {
  SeparableProblem separable(&problem_, theta_.data());
  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  using Derivatives = SeparableProblem::Derivatives;
  separable.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal);
  const Eigen::MatrixXd before(separable.normal());
  const Eigen::VectorXd r_before = r;
  const Eigen::MatrixXd J_theta_before = J_theta;
  separable.SetTheta(Eigen::Vector2d(0.5, 2.0));
  separable.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal);
  const Eigen::MatrixXd dense_J_z_t(separable.jacobian_t());
  const Eigen::MatrixXd expected = dense_J_z_t * dense_J_z_t.transpose();
  EXPECT_TRUE(Eigen::MatrixXd(separable.normal())
                  .isApprox(Eigen::MatrixXd(expected.triangularView<Eigen::Lower>()), 1e-14));
  EXPECT_FALSE(Eigen::MatrixXd(separable.normal()).isApprox(before, 1e-3));  // negative control

  // Without the z derivatives: the same residuals and J_theta, J_z^T and the normal matrix as
  // they were.
  Eigen::VectorXd r_theta;
  Eigen::MatrixXd J_theta_only;
  separable.SetTheta(Eigen::Vector2d(1.5, -0.5));
  separable.Linearize(&r_theta, &J_theta_only, Derivatives::kTheta);
  EXPECT_TRUE(r_theta.isApprox(r_before, 1e-14));
  EXPECT_TRUE(J_theta_only.isApprox(J_theta_before, 1e-14));
  EXPECT_TRUE(Eigen::MatrixXd(separable.jacobian_t()).isApprox(dense_J_z_t, 1e-14));
}

// The thread count only splits the work: 1, 2, 3 and 5 threads (more than blocks) give the
// same residuals, J_theta, J_z^T, normal matrix and cost.
TEST_F(SeparableProblemTest, ThreadCountDoesNotChangeTheLinearization) {
  using Derivatives = SeparableProblem::Derivatives;
  SeparableProblem one(&problem_, theta_.data(), 1);
  ASSERT_EQ(one.num_threads(), 1);
  Eigen::VectorXd r1;
  Eigen::MatrixXd J1;
  const double cost1 = one.Linearize(&r1, &J1, Derivatives::kJacobianAndNormal);
  for (int threads : {2, 3, 5}) {
    SeparableProblem many(&problem_, theta_.data(), threads);
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    for (int call = 0; call < 2; ++call) {  // the shares are cleared between calls
      EXPECT_NEAR(many.Linearize(&r, &J, Derivatives::kJacobianAndNormal), cost1, 1e-14 * cost1);
      EXPECT_TRUE(r.isApprox(r1, 1e-15)) << threads;
      EXPECT_TRUE(J.isApprox(J1, 1e-15)) << threads;
      EXPECT_TRUE(Eigen::MatrixXd(many.normal()).isApprox(Eigen::MatrixXd(one.normal()), 1e-14))
          << threads << " threads, call " << call;
      EXPECT_TRUE(
          Eigen::MatrixXd(many.jacobian_t()).isApprox(Eigen::MatrixXd(one.jacobian_t()), 1e-15));
    }
  }
  EXPECT_GE(SeparableProblem(&problem_, theta_.data()).num_threads(), 1);  // the hardware's
}

// Against Ceres' own evaluation of the same problem (without the robust loss, whose Ceres
// corrector differs from the reweighting here by design): the cost, the residuals and the
// Jacobian, with J_z in the problem's block order and J_theta after it.
TEST_F(SeparableProblemTest, MatchesCeresProblemEvaluate) {
  ceres::Problem problem;
  AddBlocks(&problem, nullptr);
  double* const theta = theta_.data();
  SeparableProblem separable(&problem, theta);
  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  const double cost =
      separable.Linearize(&r, &J_theta, SeparableProblem::Derivatives::kJacobianAndNormal);

  ceres::Problem::EvaluateOptions options;
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* block : blocks) {
    if (block != theta && !problem.IsParameterBlockConstant(block))
      options.parameter_blocks.push_back(block);
  }
  options.parameter_blocks.push_back(theta);
  double ceres_cost = 0.0;
  std::vector<double> ceres_residuals;
  ceres::CRSMatrix crs;
  ASSERT_TRUE(problem.Evaluate(options, &ceres_cost, &ceres_residuals, nullptr, &crs));
  EXPECT_NEAR(cost, ceres_cost, 1e-14 * ceres_cost);
  ASSERT_EQ(r.size(), static_cast<Eigen::Index>(ceres_residuals.size()));
  for (Eigen::Index i = 0; i < r.size(); ++i) EXPECT_NEAR(r(i), ceres_residuals[i], 1e-14);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) jacobian(row, crs.cols[k]) = crs.values[k];
  }
  const int nz = separable.num_inner();
  ASSERT_EQ(crs.num_cols, nz + 2);
  EXPECT_TRUE(Eigen::MatrixXd(separable.jacobian_t()).transpose().isApprox(jacobian.leftCols(nz),
                                                                            1e-14));
  EXPECT_TRUE(J_theta.isApprox(jacobian.rightCols(2), 1e-14));
}

// A residual block that cannot be evaluated (its cost function returns false) makes the whole
// linearization unusable: an infinite cost, which the variable projection takes as a rejected
// step, not a crash.
struct Difference {
  template <typename T>
  bool operator()(const T* x, const T* theta, T* r) const {
    r[0] = x[0] - theta[0];
    return true;
  }
};
struct FailingCost : public ceres::SizedCostFunction<1, 1> {
  bool Evaluate(double const* const*, double*, double**) const override { return false; }
};

TEST(SeparableProblem, AFailedResidualGivesAnInfiniteCost) {
  double x = 1.0, theta = 0.5;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Difference, 1, 1, 1>(new Difference),
                           nullptr, &x, &theta);
  SeparableProblem fine(&problem, &theta, 1);
  Eigen::VectorXd r;
  Eigen::MatrixXd J_theta;
  using Derivatives = SeparableProblem::Derivatives;
  EXPECT_NEAR(fine.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal), 0.125, 1e-15);
  problem.AddResidualBlock(new FailingCost, nullptr, &x);
  for (int threads : {1, 2}) {
    SeparableProblem failing(&problem, &theta, threads);
    EXPECT_TRUE(std::isinf(failing.Linearize(&r, &J_theta, Derivatives::kJacobianAndNormal)));
    EXPECT_TRUE(std::isinf(failing.Linearize(&r, &J_theta, Derivatives::kTheta)));
  }
}

}  // namespace
}  // namespace railvbi
