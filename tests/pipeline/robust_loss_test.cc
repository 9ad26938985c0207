// Issue 4's acceptance 8: the smoother's Huber loss (calibration.huber_scale) on measurements
// with spikes, and the calibrator's.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../default_job.h"
#include "railvbi/evaluate/profile_metrics.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/compare_stage.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/pipeline/smoother_stage.h"

namespace railvbi {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The crossing as `smooth` reads it: the paper's filter run on these measurements starts it.
SmoothingCrossing WithFilter(const Config& config, const Crossing& crossing,
                             const Eigen::Matrix2d& P) {
  Config filter_config = config;
  filter_config.filter.methods = {"vbi"};
  std::vector<std::string> notes;
  return {"", crossing, P, RunFilterMethods(filter_config, crossing, P, &notes).front(), true};
}

double Rms(const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / v.size()); }

// `fraction` of the samples, drawn without replacement by a seeded Mersenne twister (its raw
// outputs, which the standard fixes, so the draw is the same everywhere), each replaced in both
// car-body channels by +-`factor` times that channel's RMS (signs drawn independently).
Crossing WithSpikes(const Crossing& clean, double fraction, double factor, std::uint32_t seed,
                    int* num_spikes) {
  Crossing spiked = clean;
  const int N = clean.num_samples();
  const double rms[2] = {Rms(clean.yc_dd_mps2), Rms(clean.theta_dd_radps2)};
  Eigen::VectorXd* channel[2] = {&spiked.yc_dd_mps2, &spiked.theta_dd_radps2};
  std::vector<int> samples(N);
  for (int k = 0; k < N; ++k) samples[k] = k;
  std::mt19937 rng(seed);
  *num_spikes = static_cast<int>(std::lround(fraction * N));
  for (int i = 0; i < *num_spikes; ++i) {
    std::swap(samples[i], samples[i + static_cast<int>(rng() % (N - i))]);  // partial shuffle
    for (int d = 0; d < 2; ++d)
      (*channel[d])(samples[i]) = (rng() & 1u ? 1.0 : -1.0) * factor * rms[d];
  }
  return spiked;
}

// The default job (example 2 at 250 km/h, full fidelity, 5% noise) simulated, its noise
// covariance, and its measurements with 1% of the samples spiked at 10x RMS (seed 4).
struct SpikedDefaultJob {
  SpikedDefaultJob()
      : config(testing_support::DefaultJobWithTrueParameters()),
        sim(SimulateFromConfig(config)),
        P(Eigen::Vector2d(sim.noise[0].sigma * sim.noise[0].sigma,
                          sim.noise[1].sigma * sim.noise[1].sigma)
              .asDiagonal()),
        spiked(WithSpikes(sim.measured, 0.01, 10.0, /*seed=*/4, &num_spikes)) {}
  Config config;
  SimulatedCrossing sim;
  Eigen::Matrix2d P;
  int num_spikes = 0;
  Crossing spiked;
};

// Acceptance 8 on the default job (example 2 at 250 km/h, full fidelity, 5% noise): 1% of the
// samples replaced by spikes of 10x the channel's RMS (about 200 sigma of the noise) in both
// car-body channels. Without a robust loss the spikes pull the least-squares profile far off;
// with a Huber loss at 3 sigma the detrended RMS profile error stays within 1.5x the clean
// case's. Each spiked run starts from the filter run on the spiked data (what a user would
// have); the smoother must converge every time. Why 3 (calibration.huber_scale, in whitened
// units; Ceres applies it to each sample's pair of residuals): quadratic over nearly all clean
// samples (P(chi^2_2 > 9) = 1.1%), so they keep their full weight, while a spike pulls no more
// than a 3-sigma residual. Measured on this crossing: 1.345 and 2 give the same error as 3 but
// take 8-10 iterations instead of 4; 5 and 10 let the spikes through (1.2x, 1.8x the clean
// error); Huber at 3 on the clean data changes nothing (0.0115 mm); spike seeds 1-3 give
// 1.00-1.16x.
TEST(RobustLoss, HuberKeepsTheProfileErrorWithSpikesWithin1Point5xTheCleanCase) {
  auto start = std::chrono::steady_clock::now();
  const SpikedDefaultJob job;
  const Config& c = job.config;
  const SimulatedCrossing& sim = job.sim;
  ASSERT_EQ(c.calibration.huber_scale, 0.0);
  const SmoothingCrossing clean_input = WithFilter(c, sim.measured, job.P);
  const SmoothingCrossing spiked_input = WithFilter(c, job.spiked, job.P);
  std::printf("%d of %d samples spiked; simulated and filtered in %.2f s\n", job.num_spikes,
              sim.measured.num_samples(), Seconds(start));

  const auto [x0, x1] = EvaluatedRange(c);
  const auto error_mm = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& R) {
    return EvaluateProfile({x, R}, {sim.profile_x_m, sim.profile_R_m}, x0, x1)
        .detrended.rms_error_mm;
  };
  // The smoother as `run` and `smooth` call it, without the profile's standard deviations
  // (not used here, and they cost about as much as the solve).
  const auto smooth = [&](const char* name, const SmoothingCrossing& input, double huber_scale) {
    Config config = c;
    config.calibration.huber_scale = huber_scale;
    config.calibration.profile_std = false;
    const auto t = std::chrono::steady_clock::now();
    const SmootherOutcome outcome = RunSmoother(config, {input});
    const SolverReport& report = outcome.report;
    const double error = error_mm(outcome.x_m, outcome.R_m);
    std::printf(
        "%-20s filter (front axle) %.4f mm, smoother %.4f mm detrended RMS; %s in %d "
        "iterations, %.2f s\n",
        name, error_mm(input.filter.x_front_m, input.filter.R_f_m), error,
        report.termination.c_str(), report.iterations, Seconds(t));
    EXPECT_TRUE(report.converged) << name << ": " << report.message;
    return error;
  };
  const double clean = smooth("clean:", clean_input, 0.0);
  const double no_huber = smooth("spiked, no Huber:", spiked_input, 0.0);
  const double huber = smooth("spiked, Huber at 3:", spiked_input, 3.0);
  std::printf("ratios to the clean case: no Huber %.2f, Huber %.2f (bound 1.5)\n", no_huber / clean,
              huber / clean);
  EXPECT_LE(huber, 1.5 * clean);
  EXPECT_GE(no_huber, 3.0 * clean);  // the spikes do damage: the test can fail
}

// The calibrator's robust path on the same spiked crossing, from k 0.8, mc 1.2, E 0.85: Huber by
// reweighting every sample at the last solution and calibrating again
// (OutputErrorProblem::ReweightForHuber). With Huber at 3 sigma the parameters land
// within acceptance 4's bounds (k 3%, mc and E 1.5%) and it converges; without it the spikes
// pull them off (the negative control). The strong one also counts the samples it set aside
// (each spike, about 1% of the samples, and a few clean ones beyond 3 sigma) and tests the fit
// on the rest: consistent.
TEST(RobustCalibration, HuberKeepsTheCalibratedParametersOnSpikedMeasurements) {
  const SpikedDefaultJob job;
  Config c = job.config;
  c.estimator.parameter_factors.k = 0.8;
  c.estimator.parameter_factors.mc = 1.2;
  c.estimator.parameter_factors.E = 0.85;
  c.calibration.profile_std = false;
  c.calibration.profile_intervals = false;
  const SmoothingCrossing input = WithFilter(c, job.spiked, job.P);
  const ParameterVector truth = TrueParameterValues(c);
  const auto worst_error = [&](double huber_scale, const char* name) {
    Config config = c;
    config.calibration.huber_scale = huber_scale;
    // The negative control needs only to show the damage: 10 steps (it does not converge).
    if (huber_scale == 0.0) config.calibration.solver.max_iterations = 10;
    const CalibrationOutcome out = RunCalibration(config, {input});
    const SolverReport& report = out.smoother.report;
    const Eigen::Array3d ratio(out.estimate(kSpringK) / truth(kSpringK),
                               out.estimate(kBodyMassMc) / truth(kBodyMassMc),
                               out.estimate(kModulusE) / truth(kModulusE));
    std::printf(
        "%-12s k %.4f, mc %.4f, E %.4f of the truth; %s after %d steps; %d samples "
        "down-weighted; %s\n",
        name, ratio(0), ratio(1), ratio(2), report.termination.c_str(),
        report.iterations, report.downweighted_samples, report.message.c_str());
    if (huber_scale > 0.0) {
      EXPECT_TRUE(report.converged) << report.message;
      EXPECT_NEAR(ratio(0), 1.0, 0.03);
      EXPECT_NEAR(ratio(1), 1.0, 0.015);
      EXPECT_NEAR(ratio(2), 1.0, 0.015);
      EXPECT_GE(report.downweighted_samples, job.num_spikes);
      EXPECT_LE(report.downweighted_samples, 4 * job.num_spikes);
      EXPECT_TRUE(report.model_fit.has_value());
      if (report.model_fit) {
        EXPECT_EQ(report.model_fit->verdict, "consistent") << report.model_fit->reason;
      }
    }
    return (ratio - 1.0).abs().maxCoeff();
  };
  const double huber = worst_error(3.0, "Huber at 3:");
  const double plain = worst_error(0.0, "no Huber:");
  EXPECT_GT(plain, 2.0 * huber);
}

}  // namespace
}  // namespace railvbi
