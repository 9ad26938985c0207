#include "railvbi/calibrate/dynamics_residual.h"

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <memory>
#include <vector>

#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/model/modal_basis_sine.h"

namespace railvbi {
namespace {

// A short full-fidelity crossing with both axles on the bridge (so every term is live).
struct Fixture {
  Fixture()
      : basis(std::make_shared<ModalBasisSine>(BridgeParams(), 3)),
        model(VehicleParams(), basis, Fidelity::kFull),
        grid(-20.0, 90.0, 0.25) {
    crossing.t_s = Eigen::VectorXd::LinSpaced(20, 0.0, 0.019);
    crossing.v_mps = Eigen::VectorXd::Constant(20, 60.0);
    crossing.a_mps2 = Eigen::VectorXd::Constant(20, -1.5);
    crossing.x_front_m = 40.0 + 60.0 * crossing.t_s.array() - 0.75 * crossing.t_s.array().square();
    crossing.yc_dd_mps2 = crossing.theta_dd_radps2 = Eigen::VectorXd::Zero(20);
    dynamics = std::make_unique<CrossingDynamics>(model, crossing);
  }
  std::shared_ptr<ModalBasisSine> basis;
  VbiModel model;
  ProfileGrid grid;
  Crossing crossing;
  std::unique_ptr<CrossingDynamics> dynamics;
};

// Values for every parameter block of the residual: states of a few mm, theta of a few percent,
// profile coefficients of a few mm.
std::vector<std::vector<double>> Blocks(const DynamicsResidual& r, int n) {
  std::vector<std::vector<double>> blocks;
  for (int b = 0; b < 3; ++b) {
    std::vector<double> q(n);
    for (int i = 0; i < n; ++i) q[i] = 1e-3 * std::sin(1.0 + i + 3.0 * b);
    blocks.push_back(q);
  }
  blocks.push_back({0.05, -0.1, 0.08, 0.02, -0.2, 0.03, 0.01});
  for (size_t i = 0; i < r.knots().size(); ++i) blocks.push_back({2e-3 * std::cos(0.7 * i)});
  return blocks;
}

bool Probe(const ceres::CostFunction& cost, const std::vector<std::vector<double>>& blocks,
           std::string* error_log) {
  std::vector<const double*> pointers;
  for (const auto& b : blocks) pointers.push_back(b.data());
  ceres::NumericDiffOptions numeric;
  ceres::GradientChecker checker(
      &cost, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), numeric);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(pointers.data(), 1e-6, &results);
  *error_log = results.error_log;
  return ok;
}

TEST(DynamicsResidual, AnalyticJacobiansPassTheGradientChecker) {
  const Fixture f;
  const Eigen::VectorXd info = Eigen::VectorXd::LinSpaced(f.model.num_dofs(), 1e-3, 2e-3);
  for (int k : {1, 9, 18}) {
    const DynamicsResidual r(*f.dynamics, k, f.grid, info);
    // Two axles, 4 coefficients each, 6 cm per sample: 8 to 10 coefficients in all.
    EXPECT_GE(r.knots().size(), 8u);
    EXPECT_LE(r.knots().size(), 10u);
    std::string log;
    EXPECT_TRUE(Probe(r, Blocks(r, f.model.num_dofs()), &log)) << log;
  }
}

// The recurrence's pieces for the output-error pass against Evaluate's Jacobians at zero states
// and profile, on three spans with the axles on the first two (the third span's modes free):
// blocks on coupled(), diagonals, the profile's load and the rest, and nothing left out (every
// entry of a Jacobian off the blocks and diagonals is zero).
TEST(DynamicsResidual, RecurrenceEqualsTheJacobiansAtZeroStates) {
  BridgeParams bridge;
  bridge.spans = 3;
  const auto basis = std::make_shared<ModalBasisSine>(bridge, 3);
  const VbiModel model(VehicleParams(), basis, Fidelity::kFull);
  Fixture f;
  const CrossingDynamics dynamics(model, f.crossing);
  const int n = model.num_dofs();
  const Eigen::VectorXd info = Eigen::VectorXd::LinSpaced(n, 1e-3, 2e-3);
  const std::vector<double> theta = {0.05, -0.1, 0.08, 0.02, -0.2, 0.03, 0.01};
  for (int k : {1, 9, 18}) {
    const DynamicsResidual r(dynamics, k, f.grid, info);
    const std::vector<int>& coupled = r.coupled();
    EXPECT_GT(coupled.size(), 2u);
    EXPECT_LT(coupled.size(), static_cast<size_t>(n)) << "the third span's modes are free";
    DynamicsResidual::Recurrence recurrence;
    ASSERT_TRUE(r.EvaluateRecurrence(theta.data(), &recurrence));
    using RowMajor = DynamicsResidual::Recurrence::RowMajor;
    const std::vector<double> zero_q(n, 0.0), zero_c(1, 0.0);
    std::vector<const double*> parameters = {zero_q.data(), zero_q.data(), zero_q.data(),
                                             theta.data()};
    RowMajor J[3] = {RowMajor(n, n), RowMajor(n, n), RowMajor(n, n)};
    Eigen::MatrixXd J_knots(n, r.knots().size());
    std::vector<double*> jacobians = {J[0].data(), J[1].data(), J[2].data(), nullptr};
    for (size_t i = 0; i < r.knots().size(); ++i) {
      parameters.push_back(zero_c.data());
      jacobians.push_back(J_knots.col(i).data());
    }
    Eigen::VectorXd rest(n);
    ASSERT_TRUE(r.Evaluate(parameters.data(), rest.data(), jacobians.data()));
    const double scale = std::max(J[2].cwiseAbs().maxCoeff(), 1e-300);
    for (int b = 0; b < 3; ++b) {
      EXPECT_LE((RowMajor(J[b](coupled, coupled)) - recurrence.blocks[b]).cwiseAbs().maxCoeff(),
                1e-14 * scale);
      EXPECT_LE((J[b].diagonal() - recurrence.diagonals[b]).cwiseAbs().maxCoeff(), 1e-14 * scale);
      RowMajor outside = J[b];
      outside(coupled, coupled).setZero();
      outside.diagonal().setZero();
      EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << "sample " << k << ", block " << b;
    }
    EXPECT_LE((J_knots - recurrence.J_knots).cwiseAbs().maxCoeff(),
              1e-14 * J_knots.cwiseAbs().maxCoeff());
    // The step built from them is the whole state's solved recurrence.
    const SplitRecurrenceStep step(coupled, recurrence.blocks, recurrence.diagonals);
    const Eigen::MatrixXd J_next_inverse = Eigen::MatrixXd(J[2]).inverse();
    Eigen::MatrixXd expected(n, 3 * n);
    expected << -J_next_inverse * J[0], -J_next_inverse * J[1], J_next_inverse;
    EXPECT_LE((step.Transitions() - expected).cwiseAbs().maxCoeff(),
              1e-12 * expected.cwiseAbs().maxCoeff())
        << "sample " << k;
    EXPECT_LE((rest - recurrence.rest).cwiseAbs().maxCoeff(), 1e-14 * rest.cwiseAbs().maxCoeff());
  }
}

// Negative control: the same residual with its theta Jacobian 1% off must fail the check.
class WrongThetaJacobian final : public ceres::CostFunction {
 public:
  explicit WrongThetaJacobian(const DynamicsResidual& inner) : inner_(inner) {
    set_num_residuals(inner.num_residuals());
    *mutable_parameter_block_sizes() = inner.parameter_block_sizes();
  }
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    if (!inner_.Evaluate(p, r, j)) return false;
    if (j != nullptr && j[3] != nullptr) {
      for (int i = 0; i < num_residuals() * kNumModelParameters; ++i) j[3][i] *= 1.01;
    }
    return true;
  }

 private:
  const DynamicsResidual& inner_;
};

TEST(DynamicsResidual, GradientCheckerCatchesAWrongJacobian) {
  const Fixture f;
  const Eigen::VectorXd info = Eigen::VectorXd::Ones(f.model.num_dofs());
  const DynamicsResidual r(*f.dynamics, 9, f.grid, info);
  const WrongThetaJacobian wrong(r);
  std::string log;
  EXPECT_FALSE(Probe(wrong, Blocks(r, f.model.num_dofs()), &log));
}

// At theta = 0 and the same states and profile the residual is CrossingDynamics::Residual,
// whitened.
TEST(DynamicsResidual, EqualsTheRecurrenceOfCrossingDynamics) {
  const Fixture f;
  const int n = f.model.num_dofs();
  const Eigen::VectorXd info = Eigen::VectorXd::Constant(n, 0.5);
  const int k = 9;
  const DynamicsResidual r(*f.dynamics, k, f.grid, info);
  std::vector<std::vector<double>> blocks = Blocks(r, n);
  blocks[3].assign(kNumModelParameters, 0.0);
  // The profile the coefficients make, as a Profile, for CrossingDynamics::Loads.
  struct SplineProfile : Profile {
    const ProfileGrid& grid;
    Eigen::VectorXd c;
    SplineProfile(const ProfileGrid& g, Eigen::VectorXd coefficients)
        : grid(g), c(std::move(coefficients)) {}
    ProfileSample At(double x) const override {
      const SplineStencil s = grid.At(x);
      ProfileSample out;
      for (int m = 0; m < 4; ++m) {
        out.R_m += s.w[m] * c(s.first + m);
        out.dR += s.dw[m] * c(s.first + m);
        out.d2R_1pm += s.d2w[m] * c(s.first + m);
      }
      return out;
    }
  };
  Eigen::VectorXd c = Eigen::VectorXd::Zero(f.grid.num_knots());
  for (size_t i = 0; i < r.knots().size(); ++i) c(r.knots()[i]) = blocks[4 + i][0];
  const SplineProfile profile(f.grid, c);
  const VbiTerms::Multipliers ones = VbiTerms::Multipliers::Ones();
  const std::vector<Eigen::VectorXd> loads = f.dynamics->Loads(profile, ones);
  std::vector<Eigen::VectorXd> q(f.dynamics->num_samples(), Eigen::VectorXd::Zero(n));
  for (int b = 0; b < 3; ++b) q[k - 1 + b] = Eigen::Map<const Eigen::VectorXd>(blocks[b].data(), n);
  const Eigen::VectorXd expected = 0.5 * f.dynamics->Residual(k, q, loads, ones);

  std::vector<const double*> pointers;
  for (const auto& b : blocks) pointers.push_back(b.data());
  Eigen::VectorXd residual(n);
  ASSERT_TRUE(r.Evaluate(pointers.data(), residual.data(), nullptr));
  EXPECT_LT((residual - expected).norm(), 1e-12 * expected.norm());
}

// With k and mc per crossing (two crossings), the second crossing's residual reads k and mc
// from its own part of the block and the rest from the shared part: it equals the one-block
// residual at those values, its Jacobian lands in those columns, and it passes the checker.
TEST(DynamicsResidual, APerCrossingLayoutReadsTheCrossingsOwnEntries) {
  const Fixture f;
  const int n = f.model.num_dofs();
  const Eigen::VectorXd info = Eigen::VectorXd::LinSpaced(n, 1e-3, 2e-3);
  const ThetaLayout layout(2, {kSpringK, kBodyMassMc});
  ASSERT_EQ(layout.size(), 3 * kNumModelParameters);
  const DynamicsResidual shared(*f.dynamics, 9, f.grid, info);
  const DynamicsResidual own(*f.dynamics, 9, f.grid, info, layout, 1);

  std::vector<std::vector<double>> one_block = Blocks(shared, n);
  std::vector<std::vector<double>> blocks = one_block;
  std::vector<double> theta(layout.size(), 0.0);
  for (int p = 0; p < kNumModelParameters; ++p) theta[p] = one_block[3][p];
  theta[kSpringK] = 0.3;  // shared values the second crossing must not read
  theta[kBodyMassMc] = -0.4;
  theta[kNumModelParameters + kBodyMassMc] = 0.2;  // the first crossing's own
  theta[2 * kNumModelParameters + kSpringK] = one_block[3][kSpringK];
  theta[2 * kNumModelParameters + kBodyMassMc] = one_block[3][kBodyMassMc];
  blocks[3] = theta;

  std::vector<const double*> pointers, one_pointers;
  for (const auto& b : blocks) pointers.push_back(b.data());
  for (const auto& b : one_block) one_pointers.push_back(b.data());
  Eigen::VectorXd residual(n), expected(n);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor J(n, layout.size()), J_one(n, kNumModelParameters);
  std::vector<double*> jacobians(blocks.size(), nullptr), one_jacobians(blocks.size(), nullptr);
  jacobians[3] = J.data();
  one_jacobians[3] = J_one.data();
  ASSERT_TRUE(own.Evaluate(pointers.data(), residual.data(), jacobians.data()));
  ASSERT_TRUE(shared.Evaluate(one_pointers.data(), expected.data(), one_jacobians.data()));
  EXPECT_LT((residual - expected).norm(), 1e-14 * expected.norm());
  for (int p = 0; p < kNumModelParameters; ++p) {
    const int column = layout.Index(static_cast<ModelParameter>(p), 1);
    EXPECT_EQ(column, p == kSpringK || p == kBodyMassMc ? 2 * kNumModelParameters + p : p);
    EXPECT_LT((J.col(column) - J_one.col(p)).norm(), 1e-14 * (J_one.col(p).norm() + 1e-300));
  }
  EXPECT_EQ(J.col(kSpringK).norm(), 0.0);
  EXPECT_EQ(J.col(kNumModelParameters + kBodyMassMc).norm(), 0.0);
  EXPECT_GT(J.col(2 * kNumModelParameters + kBodyMassMc).norm(), 0.0);
  std::string log;
  EXPECT_TRUE(Probe(own, blocks, &log)) << log;
}

}  // namespace
}  // namespace railvbi
