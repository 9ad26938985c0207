#include "railvbi/estimate/unknown_input_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>

#include "../default_job.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/simulation.h"

namespace railvbi {
namespace {

Config Example1(double wavelength_m, double speed_kmh, double noise_level) {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example1.yaml");
  c.track.wavelength_m = wavelength_m;
  c.run.speed_kmh = speed_kmh;
  c.measurement.noise_level = noise_level;
  return c;
}

UnknownInputFilterOptions OptionsFor(const SimulatedCrossing& sim) {
  UnknownInputFilterOptions o;
  for (int i = 0; i < 2; ++i) {
    o.measurement_covariance(i, i) = std::max(1e-12, sim.noise[i].sigma * sim.noise[i].sigma);
  }
  return o;
}

struct ErrorFigures {
  double max_abs_mm, rms_mm;
};

// R_f's error while both axles are on the bridge (front axle in [Lc, n L]).
ErrorFigures FrontAxleError(const Config& c, const SimulatedCrossing& sim,
                            const FilterEstimate& e) {
  double max_abs = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < sim.measured.num_samples(); ++k) {
    const double x = sim.measured.x_front_m(k);
    if (x < c.vehicle.axle_spacing_m() || x > c.bridge.length_m()) continue;
    const double err = e.R_f_m(k) - sim.truth.R_f_m(k);
    max_abs = std::max(max_abs, std::abs(err));
    sum2 += err * err;
    ++n;
  }
  return {max_abs * 1e3, std::sqrt(sum2 / n) * 1e3};
}

struct Case {
  double wavelength_m, speed_kmh;
};

class NoiseFreeExample1 : public ::testing::TestWithParam<Case> {};

// Acceptance 1: the correctness test of the filter. The truth (10 modes per span, Newmark at
// 1e-4 s) is finer than the filter's model (5 modes, ZOH at 1 kHz).
TEST_P(NoiseFreeExample1, ProjectedFilterRecoversTheFrontProfile) {
  const Config c = Example1(GetParam().wavelength_m, GetParam().speed_kmh, 0.0);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  ASSERT_EQ(c.estimator.modes_per_span, 5);
  const FilterEstimate e =
      RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, OptionsFor(sim));
  const ErrorFigures err = FrontAxleError(c, sim, e);
  std::printf("lambda %g m, %g km/h: max abs %.4f mm, rms %.4f mm\n", GetParam().wavelength_m,
              GetParam().speed_kmh, err.max_abs_mm, err.rms_mm);
  EXPECT_LE(err.max_abs_mm, 0.15);
  EXPECT_LE(err.rms_mm, 0.10);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, NoiseFreeExample1,
                         ::testing::Values(Case{10.0, 100.0}, Case{20.0, 250.0}));

// Acceptance 3 (paper Fig. 7), noise-free: 1, 3, 5 estimator modes per span.
TEST(UnknownInputFilter, ErrorFallsWithTheNumberOfModes) {
  Config c = Example1(10.0, 100.0, 0.0);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  ErrorFigures err[3];
  const int modes[3] = {1, 3, 5};
  for (int i = 0; i < 3; ++i) {
    c.estimator.modes_per_span = modes[i];
    err[i] = FrontAxleError(
        c, sim, RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, OptionsFor(sim)));
    std::printf("m = %d: max abs %.4f mm, rms %.4f mm\n", modes[i], err[i].max_abs_mm,
                err[i].rms_mm);
  }
  EXPECT_GT(err[0].max_abs_mm, 3.0 * err[1].max_abs_mm);
  EXPECT_GT(err[0].rms_mm, 3.0 * err[1].rms_mm);
  EXPECT_GT(err[0].max_abs_mm, 3.0 * err[2].max_abs_mm);
  // From 3 to 5 modes the error does not fall further: at 1 kHz the zero-order hold's error
  // (first order in the step) dominates the truncation of modes 4-5 (docs/filter.md).
  EXPECT_LE(err[2].max_abs_mm, 0.15);
  EXPECT_LE(err[2].rms_mm, 0.10);
}

// The covariances stay symmetric positive semi-definite over a noisy crossing, both readings.
TEST(UnknownInputFilter, CovarianceStaysSymmetricPositiveSemiDefinite) {
  const Config c = Example1(10.0, 100.0, 0.05);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  for (Innovation innovation : {Innovation::kProjected, Innovation::kLiteral}) {
    UnknownInputFilterOptions o = OptionsFor(sim);
    o.innovation = innovation;
    o.check_covariance = true;
    const FilterEstimate e = RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, o);
    EXPECT_GE(e.covariance_min_eigenvalue.minCoeff(), -1e-12 * o.initial_covariance);
    EXPECT_EQ(e.covariance_asymmetry.maxCoeff(), 0.0);
  }
}

// Acceptance 8: the literal Eq. 39 feeds the innovation, which holds D R, into the states, and
// the identified irregularity is driven towards zero: its error is about the profile itself.
TEST(UnknownInputFilter, LiteralInnovationDrivesTheIdentifiedProfileTowardsZero) {
  const Config c = Example1(10.0, 100.0, 0.0);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  UnknownInputFilterOptions o = OptionsFor(sim);
  o.innovation = Innovation::kLiteral;
  const FilterEstimate e = RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, o);
  const ErrorFigures err = FrontAxleError(c, sim, e);
  const double truth_rms_mm = 4.0 / std::sqrt(2.0);
  std::printf("literal: rms error %.3f mm (truth rms %.3f mm), identified rms %.3f mm\n",
              err.rms_mm, truth_rms_mm, std::sqrt(e.R_f_m.squaredNorm() / e.R_f_m.size()) * 1e3);
  EXPECT_NEAR(err.rms_mm / truth_rms_mm, 1.0, 0.1);
  EXPECT_LT(std::sqrt(e.R_f_m.squaredNorm() / e.R_f_m.size()) * 1e3, 0.2 * truth_rms_mm);
}

// With D square the projected update is no update: the states are the open-loop prediction,
// whatever Q and the initial covariance.
TEST(UnknownInputFilter, ProjectedEstimatesDoNotDependOnQ) {
  const Config c = Example1(10.0, 100.0, 0.05);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  UnknownInputFilterOptions a = OptionsFor(sim), b = OptionsFor(sim);
  b.process_noise = 1e-4;
  const VbiModel model = MakeEstimatorModel(c, true);
  const FilterEstimate ea = RunUnknownInputFilter(model, sim.measured, a);
  const FilterEstimate eb = RunUnknownInputFilter(model, sim.measured, b);
  EXPECT_LT((ea.R_f_m - eb.R_f_m).cwiseAbs().maxCoeff(), 1e-12);
}

// u = R + tau R' for a known R: RemoveDamperLag gives R back (after its start transient).
TEST(UnknownInputFilter, RemoveDamperLagInvertsTheFirstOrderLag) {
  const double tau = 0.0332, w = 2.0 * 3.14159265358979 * 7.0;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(2001, 0.0, 2.0);
  const Eigen::VectorXd R = 2e-3 * (w * t).array().sin();
  const Eigen::VectorXd u = R.array() + tau * 2e-3 * w * (w * t).array().cos();
  const Eigen::VectorXd back = RemoveDamperLag(t, u, tau);
  const Eigen::Index late = 500;  // 0.5 s = 15 tau: the start error has decayed
  EXPECT_LT((back - R).tail(t.size() - late).cwiseAbs().maxCoeff(), 2e-3 * 5e-3);
  EXPECT_GT((u - R).cwiseAbs().maxCoeff(), 0.5 * 2e-3);  // the lag is not small
}

// A truth at full fidelity, seen by a full-fidelity filter (the default job, noise-free): the
// filter identifies R + (c/k) R' and recovers R from it; the wheel-inertia terms that stay
// out of its model cost little. Same bounds as the paper-fidelity correctness test.
TEST(UnknownInputFilter, FullFidelityFilterRecoversTheProfileThroughTheDamperRoute) {
  Config c = testing_support::DefaultJobWithTrueParameters();
  c.measurement.noise_level = 0.0;
  ASSERT_EQ(c.run.fidelity, Fidelity::kFull);
  ASSERT_EQ(c.estimator.fidelity, Fidelity::kFull);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  const ErrorFigures full = FrontAxleError(
      c, sim, RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, OptionsFor(sim)));
  c.estimator.fidelity = Fidelity::kPaper;
  const ErrorFigures paper = FrontAxleError(
      c, sim, RunUnknownInputFilter(MakeEstimatorModel(c, true), sim.measured, OptionsFor(sim)));
  std::printf(
      "full-fidelity truth: filter at full %.4f / %.4f mm, at paper %.4f / %.4f mm "
      "(max abs / rms)\n",
      full.max_abs_mm, full.rms_mm, paper.max_abs_mm, paper.rms_mm);
  EXPECT_LE(full.max_abs_mm, 0.15);
  EXPECT_LE(full.rms_mm, 0.10);
  EXPECT_GT(paper.rms_mm, 10.0 * full.rms_mm);
}


// Lost samples (issue 10): the filter runs through a gap without reading its values, and stays
// near its accuracy past it. A gap of 50 samples (50 ms, 1.4 m) at seven places along the bridge;
// the error over the rest of the bridge against the run without the gap. The filter forgets no
// velocity error, so the bridge's error stays as a drift: holding the last identified input
// through the gap instead gave 18x (at one place).
TEST(UnknownInputFilter, PropagatesThroughLostSamplesWithoutReadingThem) {
  const Config c = Example1(10.0, 100.0, 0.02);
  const SimulatedCrossing sim = SimulateFromConfig(c);
  const VbiModel model = MakeEstimatorModel(c, true);
  const FilterEstimate clean = RunUnknownInputFilter(model, sim.measured, OptionsFor(sim));
  const int lost = 50;
  const auto with_gap = [&](int first, double garbage) {
    Crossing g = sim.measured;
    g.missing.assign(static_cast<size_t>(g.num_samples()), false);
    for (int k = first; k < first + lost; ++k) {
      g.missing[static_cast<size_t>(k)] = true;
      g.yc_dd_mps2(k) = garbage;
      g.theta_dd_radps2(k) = -garbage;
    }
    return RunUnknownInputFilter(model, g, OptionsFor(sim));
  };
  std::vector<double> ratios;
  const double length = c.bridge.length_m(), spacing = c.vehicle.axle_spacing_m();
  for (double at = 0.1; at < 0.8; at += 0.1) {
    int first = 0;
    while (sim.measured.x_front_m(first) < spacing + at * (length - spacing)) ++first;
    const FilterEstimate a = with_gap(first, 1e3), b = with_gap(first, -7.0);
    ASSERT_TRUE(a.R_f_m.allFinite() && a.x.allFinite());
    ASSERT_EQ(a.R_f_m, b.R_f_m) << "a lost sample's value was read";
    ASSERT_EQ(a.x, b.x);
    double clean2 = 0.0, gap2 = 0.0;
    int n = 0;
    for (int k = first + lost; k < sim.measured.num_samples(); ++k) {
      const double x = sim.measured.x_front_m(k);
      if (x > length) break;
      clean2 += std::pow(clean.R_f_m(k) - sim.truth.R_f_m(k), 2);
      gap2 += std::pow(a.R_f_m(k) - sim.truth.R_f_m(k), 2);
      ++n;
    }
    ASSERT_GT(n, 100);
    ratios.push_back(std::sqrt(gap2 / clean2));
    std::printf("gap at %.1f m: RMS error past it %.4f mm, without the gap %.4f mm\n",
                sim.measured.x_front_m(first), 1e3 * std::sqrt(gap2 / n),
                1e3 * std::sqrt(clean2 / n));
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LT(ratios[ratios.size() / 2], 2.0);
  EXPECT_LT(ratios.back(), 4.0);
}

}  // namespace
}  // namespace railvbi
