#include "railvbi/calibrate/crossing_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../default_job.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/track/make_profile.h"

namespace railvbi {
namespace {

// The truth's state in the estimator's coordinates: the same sine modes, fewer per span
// (both bases order their modes span by span).
Eigen::VectorXd EstimatorState(const Config& c, const CrossingTruth& truth, int k) {
  const int me = c.estimator.modes_per_span, mt = c.run.modes_per_span;
  Eigen::VectorXd q(2 + c.bridge.spans * me);
  q(0) = truth.q(k, 0);
  q(1) = truth.q(k, 1);
  for (int s = 0; s < c.bridge.spans; ++s) {
    for (int i = 0; i < me; ++i) q(2 + s * me + i) = truth.q(k, 2 + s * mt + i);
  }
  return q;
}

class SmootherDiscretization : public ::testing::TestWithParam<const char*> {};

// Issue 4's requirement on the smoother's model: at the true parameters and profile it must
// reproduce the truth simulator's car-body accelerations within 1% RMS. The truth: Newmark at
// 1e-4 s with twice the modes; the model: the recurrence at the 1 kHz samples with the
// estimator's modes, run open loop from the truth's first two states.
TEST_P(SmootherDiscretization, ReproducesTheTruthsCarBodyAccelerationsWithinOnePercent) {
  Config c = testing_support::ShippedWithTrueParameters(GetParam());
  c.measurement.noise_level = 0.0;
  const SimulatedCrossing sim = SimulateFromConfig(c);
  const CrossingDynamics dynamics(MakeEstimatorModel(c, true), sim.measured);
  const VbiTerms::Multipliers ones = VbiTerms::Multipliers::Ones();
  const auto profile = MakeProfile(c.track);
  const std::vector<Eigen::VectorXd> loads = dynamics.Loads(*profile, ones);
  const std::vector<Eigen::VectorXd> q = dynamics.Simulate(
      EstimatorState(c, sim.truth, 0), EstimatorState(c, sim.truth, 1), loads, ones);
  const double dt2 = dynamics.dt_s() * dynamics.dt_s();
  double err[2] = {0, 0}, sig[2] = {0, 0};
  const Eigen::VectorXd* measured[2] = {&sim.measured.yc_dd_mps2, &sim.measured.theta_dd_radps2};
  for (int k = 1; k + 1 < dynamics.num_samples(); ++k) {
    for (int d = 0; d < 2; ++d) {
      const double model = (q[k + 1](d) - 2.0 * q[k](d) + q[k - 1](d)) / dt2;
      err[d] += std::pow(model - (*measured[d])(k), 2);
      sig[d] += std::pow((*measured[d])(k), 2);
    }
    // Residual() is the recurrence Simulate() solves: zero along its solution.
    EXPECT_LT(dynamics.Residual(k, q, loads, ones).norm(), 1e-6 * loads[k].norm() + 1e-9);
  }
  const double yc = std::sqrt(err[0] / sig[0]), theta = std::sqrt(err[1] / sig[1]);
  std::printf("%s: car-body accelerations reproduced within %.3f%% (yc) and %.3f%% (theta) RMS\n",
              GetParam(), 100 * yc, 100 * theta);
  EXPECT_LT(yc, 0.01);
  EXPECT_LT(theta, 0.01);
}

INSTANTIATE_TEST_SUITE_P(ShippedConfigs, SmootherDiscretization,
                         ::testing::Values("default.yaml", "paper/example1.yaml",
                                           "paper/example2.yaml"),
                         [](const auto& param_info) {
                           return std::string(param_info.index == 0   ? "DefaultFull"
                                              : param_info.index == 1 ? "Example1"
                                                                      : "Example2");
                         });

}  // namespace
}  // namespace railvbi
