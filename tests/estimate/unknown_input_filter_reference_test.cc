// The filter against a plain second implementation of the paper's equations (Eqs. 35-50): the
// whole state at every sample, one unbalanced Van Loan exponential per step, the weighted
// identification of Eqs. 49-50 and the covariance always propagated, as railvbi computed them
// before the filter worked on the modes the vehicle touches (ModeWindows) and stepped the state
// by the exponential's action (ZohStep). Both read the same crossings; their outputs must agree
// to rounding, which is what "the discretization's error against the exact one" means here:
// the two compute the same zero-order hold, one faster.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>
#include <unsupported/Eigen/MatrixFunctions>

#include "../default_job.h"
#include "railvbi/estimate/mode_windows.h"
#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/estimate/zoh_discretization.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/simulation.h"

namespace railvbi {
namespace {

FilterEstimate WholeStateFilter(const VbiModel& model, const Crossing& c,
                                const UnknownInputFilterOptions& o) {
  const int N = c.num_samples(), n = model.num_dofs(), ns = 2 * n;
  const Eigen::Matrix2d& Pm = o.measurement_covariance;
  const auto space = [&](int k) {
    VbiMatrices s;
    model.Assemble({c.x_front_m(k), c.v_mps(k), c.a_mps2(k)}, &s);
    return MakeStateSpace(s);
  };
  const auto y = [&](int k) { return Eigen::Vector2d(c.yc_dd_mps2(k), c.theta_dd_radps2(k)); };
  const auto pinv = [](const Eigen::Matrix2d& D) -> Eigen::Matrix2d {
    return (D.transpose() * D).ldlt().solve(D.transpose());
  };
  const auto identify = [&](const ContinuousStateSpace& s, const Eigen::VectorXd& x,
                            const Eigen::MatrixXd& P, const Eigen::Vector2d& yk) {
    const Eigen::Matrix2d W = (s.H * P * s.H.transpose() + Pm).inverse();
    return Eigen::Vector2d((s.D.transpose() * W * s.D).ldlt().solve(s.D.transpose() * W *
                                                                    (yk - s.H * x - s.g)));
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ns);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(ns, ns);
  if (o.start == FilterStart::kStatic) {
    VbiMatrices standing;
    model.Assemble({c.x_front_m(0), 0.0, 0.0}, &standing);
    x.head(n) = standing.K.partialPivLu().solve(standing.f);
    P *= o.initial_covariance;
  }
  FilterEstimate out;
  out.R_f_m.resize(N);
  out.R_r_m.resize(N);
  out.x.resize(N, ns);
  ContinuousStateSpace prev = space(0);
  const auto record = [&](int k, const ContinuousStateSpace& s) {
    const Eigen::Vector2d R = identify(s, x, P, y(k));
    out.R_f_m(k) = R(0);
    out.R_r_m(k) = R(1);
    out.x.row(k) = x.transpose();
  };
  record(0, prev);
  for (int k = 1; k < N; ++k) {
    const double dt = c.t_s(k) - c.t_s(k - 1);
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(ns + 3, ns + 3);
    block.topLeftCorner(ns, ns) = prev.A * dt;
    block.block(0, ns, ns, 1) = prev.b * dt;
    block.block(0, ns + 1, ns, 2) = prev.E * dt;
    const Eigen::MatrixXd e = block.exp();
    const Eigen::MatrixXd C = e.block(0, ns + 1, ns, 2) * pinv(prev.D);
    const Eigen::MatrixXd PhiBar = e.topLeftCorner(ns, ns) - C * prev.H;
    const Eigen::VectorXd xpred = PhiBar * x + e.block(0, ns, ns, 1) - C * prev.g + C * y(k - 1);
    Eigen::MatrixXd Ppred = PhiBar * P * PhiBar.transpose() + C * Pm * C.transpose() +
                            o.process_noise * Eigen::MatrixXd::Identity(ns, ns);
    Ppred = 0.5 * (Ppred + Ppred.transpose());
    const ContinuousStateSpace cur = space(k);
    const Eigen::Matrix2d S = cur.H * Ppred * cur.H.transpose() + Pm;
    Eigen::MatrixXd gain = S.ldlt().solve(cur.H * Ppred).transpose();
    if (o.innovation == Innovation::kProjected)
      gain = gain * (Eigen::Matrix2d::Identity() - cur.D * pinv(cur.D));
    x = xpred + gain * (y(k) - cur.H * xpred - cur.g);
    const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(ns, ns) - gain * cur.H;
    P = IKH * Ppred * IKH.transpose() + gain * Pm * gain.transpose();
    P = 0.5 * (P + P.transpose());
    record(k, cur);
    prev = cur;
  }
  if (model.fidelity() == Fidelity::kFull) {
    const VehicleParams& v = model.vehicle();
    out.R_f_m = RemoveDamperLag(c.t_s, out.R_f_m, v.damper_front_Nspm / v.spring_front_Npm);
    out.R_r_m = RemoveDamperLag(c.t_s, out.R_r_m, v.damper_rear_Nspm / v.spring_rear_Npm);
  }
  return out;
}

struct Variant {
  std::string name;
  int spans, modes_per_span;
  Fidelity fidelity;
  Innovation innovation;
  double pier_spring_Nmprad;  // > 0: global modes (a finite-element basis)
};

class AgainstTheWholeStateFilter : public ::testing::TestWithParam<Variant> {};

// The identified profile within 1e-9 of its own peak and each state within 1e-8 of its own
// (the two sum the same exponential in different orders: rounding, amplified by the zero
// dynamics' double integration over a thousand steps, came to 5e-13..2e-11 in R and up to
// 1.5e-9 in a state; the log prints them). In the literal reading the whole-state filter
// goes on correcting a mode the vehicle has left through its covariance with the car body, a
// change no later R sees: those states are compared only up to the end of their window.
TEST_P(AgainstTheWholeStateFilter, GivesTheSameEstimates) {
  const Variant& v = GetParam();
  Config config = testing_support::DefaultJobWithTrueParameters();
  config.bridge.spans = v.spans;
  config.bridge.pier_rotational_spring_Nmprad = v.pier_spring_Nmprad;
  config.estimator.modes_per_span = v.modes_per_span;
  config.estimator.fidelity = v.fidelity;
  config.run.modes_per_span = v.modes_per_span + 2;
  const SimulatedCrossing sim = SimulateFromConfig(config);
  const VbiModel model = MakeEstimatorModel(config, true);
  UnknownInputFilterOptions o;
  o.innovation = v.innovation;
  for (int i = 0; i < 2; ++i) o.measurement_covariance(i, i) = std::pow(sim.noise[i].sigma, 2);
  const FilterEstimate fast = RunUnknownInputFilter(model, sim.measured, o);
  const FilterEstimate reference = WholeStateFilter(model, sim.measured, o);
  const double R_peak = reference.R_f_m.cwiseAbs().maxCoeff();
  const double R_error = std::max((fast.R_f_m - reference.R_f_m).cwiseAbs().maxCoeff(),
                                  (fast.R_r_m - reference.R_r_m).cwiseAbs().maxCoeff());
  const std::vector<ModeWindow> windows = ModeWindows(model, sim.measured);
  const int n = model.num_dofs();
  double x_error = 0.0;
  for (Eigen::Index j = 0; j < reference.x.cols(); ++j) {
    const int dof = static_cast<int>(j % n);
    Eigen::Index rows = reference.x.rows();
    if (v.innovation == Innovation::kLiteral && dof >= 2) rows = windows[dof - 2].last + 1;
    const double peak = reference.x.col(j).head(rows).cwiseAbs().maxCoeff();
    const double error = (fast.x.col(j) - reference.x.col(j)).head(rows).cwiseAbs().maxCoeff();
    if (peak > 0.0) x_error = std::max(x_error, error / peak);
  }
  std::printf("%s: %d samples, R differs by %.2e of its peak, the states by %.2e\n",
              v.name.c_str(), sim.measured.num_samples(), R_error / R_peak, x_error);
  EXPECT_LT(R_error, 1e-9 * R_peak);
  EXPECT_LT(x_error, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, AgainstTheWholeStateFilter,
    ::testing::Values(
        Variant{"DefaultJob", 2, 8, Fidelity::kPaper, Innovation::kProjected, 0.0},
        Variant{"FiveSpans", 5, 3, Fidelity::kPaper, Innovation::kProjected, 0.0},
        Variant{"FullFidelity", 2, 4, Fidelity::kFull, Innovation::kProjected, 0.0},
        Variant{"Literal", 3, 3, Fidelity::kPaper, Innovation::kLiteral, 0.0},
        Variant{"PierSprings", 3, 3, Fidelity::kPaper, Innovation::kProjected, 5e9}),
    [](const ::testing::TestParamInfo<Variant>& variant) { return variant.param.name; });

}  // namespace
}  // namespace railvbi
