#include "railvbi/estimate/zoh_discretization.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <memory>

#include "railvbi/model/modal_basis_sine.h"

namespace railvbi {
namespace {

// A damped oscillator x'' + 2 z w x' + w^2 x = u + e R in the ContinuousStateSpace form.
ContinuousStateSpace Oscillator(double w, double z, double u, double e) {
  ContinuousStateSpace s;
  s.A.resize(2, 2);
  s.A << 0.0, 1.0, -w * w, -2.0 * z * w;
  s.b = Eigen::Vector2d(0.0, u);
  s.E = Eigen::MatrixXd::Zero(2, 2);
  s.E(1, 0) = e;
  return s;
}

class OscillatorZoh : public ::testing::TestWithParam<double> {};

// e^(A dt) of the underdamped oscillator in closed form, and the ZOH input response
// (I - Phi) x_static with x_static = [u / w^2, 0].
TEST_P(OscillatorZoh, MatchesTheAnalyticDiscretization) {
  const double w = 7.0, z = 0.05, u = 2.0, e = -3.0;
  const double dt = GetParam() / w;
  const DiscreteStep step = DiscretizeZoh(Oscillator(w, z, u, e), dt);
  const double wd = w * std::sqrt(1.0 - z * z);
  const double decay = std::exp(-z * w * dt);
  const double c = std::cos(wd * dt), s = std::sin(wd * dt);
  Eigen::Matrix2d phi;
  phi << decay * (c + z * w / wd * s), decay * s / wd, -decay * w * w / wd * s,
      decay * (c - z * w / wd * s);
  EXPECT_LT((step.Phi - phi).norm(), 1e-12 * phi.norm()) << "w dt = " << GetParam();
  const Eigen::Vector2d gamma =
      (Eigen::Matrix2d::Identity() - phi) * Eigen::Vector2d(u / (w * w), 0.0);
  EXPECT_LT((step.gamma - gamma).norm(), 1e-11 * gamma.norm()) << "w dt = " << GetParam();
  const Eigen::Vector2d omega =
      (Eigen::Matrix2d::Identity() - phi) * Eigen::Vector2d(e / (w * w), 0.0);
  EXPECT_LT((step.Omega.col(0) - omega).norm(), 1e-11 * omega.norm());
  EXPECT_EQ(step.Omega.col(1).norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(OmegaDt, OscillatorZoh, ::testing::Values(0.01, 0.1, 0.5, 1.0, 2.0, 3.0));

// The VBI model frozen at one instant (both axles on the bridge): one ZOH step equals a
// fine-step (RK4) integration of x' = A x + b + E R with the inputs held.
TEST(ZohDiscretization, MatchesAFineStepIntegrationOfTheFrozenVbiModel) {
  const auto basis = std::make_shared<ModalBasisSine>(BridgeParams(), 3);
  for (Fidelity fidelity : {Fidelity::kPaper, Fidelity::kFull}) {
    const VbiModel model(VehicleParams(), basis, fidelity);
    VbiMatrices system;
    model.Assemble({40.0, 60.0, 1.0}, &system);
    const ContinuousStateSpace s = MakeStateSpace(system);
    const double dt = 1e-3;
    const DiscreteStep step = DiscretizeZoh(s, dt);
    Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(s.A.rows(), -1e-3, 2e-3);
    const Eigen::Vector2d R(2e-3, -1e-3);
    const auto rate = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return s.A * x + s.b + s.E * R;
    };
    Eigen::VectorXd x = x0;
    const int substeps = 2000;
    const double h = dt / substeps;
    for (int i = 0; i < substeps; ++i) {
      const Eigen::VectorXd k1 = rate(x), k2 = rate(x + 0.5 * h * k1), k3 = rate(x + 0.5 * h * k2),
                            k4 = rate(x + h * k3);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const Eigen::VectorXd zoh = step.Phi * x0 + step.gamma + step.Omega * R;
    EXPECT_LT((zoh - x).norm(), 1e-9 * x.norm())
        << (fidelity == Fidelity::kFull ? "full" : "paper");
  }
}

// ZohStep (the exponential's action, no Phi) gives Phi x + gamma + Omega R of DiscretizeZoh to
// rounding, from a step where the fastest mode turns by 0.4 rad to one where it turns by 8 (the
// series then split into several steps): 8 modes per span on the paper's spans, both fidelities.
TEST(ZohDiscretization, StepByTheExponentialsActionEqualsTheDiscretizedStep) {
  const auto basis = std::make_shared<ModalBasisSine>(BridgeParams(), 8);
  const double fastest = basis->omega_radps().maxCoeff();
  for (Fidelity fidelity : {Fidelity::kPaper, Fidelity::kFull}) {
    const VbiModel model(VehicleParams(), basis, fidelity);
    VbiMatrices system;
    model.Assemble({40.0, 60.0, 1.0}, &system);
    const ContinuousStateSpace s = MakeStateSpace(system);
    for (double turn : {0.4, 1.5, 8.0}) {
      const double dt = turn / fastest;
      const DiscreteStep step = DiscretizeZoh(s, dt);
      Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(s.A.rows(), -1e-3, 2e-3);
      x.tail(s.A.rows() / 2) *= 50.0;  // velocities
      const Eigen::Vector2d R(2e-3, -1e-3);
      const Eigen::VectorXd expected = step.Phi * x + step.gamma + step.Omega * R;
      const Eigen::VectorXd action = ZohStep(s, dt, x, R);
      EXPECT_LT((action - expected).norm(), 1e-12 * expected.norm()) << "omega dt = " << turn;
    }
  }
}

// y = H x + G f + D R equals the car-body rows of q'' from the equations of motion.
TEST(ZohDiscretization, ObservationIsTheCarBodyAcceleration) {
  const auto basis = std::make_shared<ModalBasisSine>(BridgeParams(), 2);
  const VbiModel model(VehicleParams(), basis, Fidelity::kPaper);
  VbiMatrices system;
  model.Assemble({20.0, 60.0, 0.0}, &system);
  const ContinuousStateSpace s = MakeStateSpace(system);
  const int n = model.num_dofs();
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 1e-3, -2e-3);
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(n, -0.01, 0.03);
  const Eigen::Vector2d R(1e-3, 3e-3);
  const Eigen::VectorXd qdd =
      system.M.lu().solve(system.f + system.F * R - system.K * q - system.C * qd);
  Eigen::VectorXd x(2 * n);
  x << q, qd;
  const Eigen::Vector2d y = s.H * x + s.g + s.D * R;
  EXPECT_LT((y - qdd.head(2)).norm(), 1e-12 * qdd.head(2).norm());
}

}  // namespace
}  // namespace railvbi
