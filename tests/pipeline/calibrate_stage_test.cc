#include "railvbi/pipeline/calibrate_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "railvbi/evaluate/profile_metrics.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/parameters_files.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/run_pipeline.h"
#include "railvbi/pipeline/simulation.h"

namespace railvbi {
namespace {

Config DefaultJob() {
  return LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml");
}

// A simulated crossing of `config` as `calibrate` reads it (the filter run on it).
struct Simulated {
  SimulatedCrossing sim;
  SmoothingCrossing input;
};
Simulated Simulate(const Config& config) {
  Simulated s;
  s.sim = SimulateFromConfig(config);
  const auto& noise = s.sim.noise;
  // As `run` takes it: the recorded covariance, floored for a noise-free crossing.
  const MeasurementNoise resolved = ResolveMeasurementNoise(
      config,
      Eigen::Matrix2d(
          Eigen::Vector2d(noise[0].sigma * noise[0].sigma, noise[1].sigma * noise[1].sigma)
              .asDiagonal()),
      s.sim.measured, "the simulated crossing");
  const Eigen::Matrix2d& P = resolved.covariance;
  Config filter_config = config;
  filter_config.filter.methods = {"vbi"};
  std::vector<std::string> notes;
  s.input = {"", s.sim.measured, P,
             RunFilterMethods(filter_config, s.sim.measured, P, &notes).front(), true,
             resolved.source};
  return s;
}

// Estimate over truth of parameter p.
double Ratio(const Config& config, const CalibrationOutcome& out, ModelParameter p) {
  return out.estimate(p) / TrueParameterValues(config)(p);
}

double DetrendedMaxAbsErrorMm(const Config& config, const SimulatedCrossing& sim,
                              const CalibrationOutcome& out) {
  const auto [x0, x1] = EvaluatedRange(config);
  return EvaluateProfile({out.smoother.x_m, out.smoother.R_m}, {sim.profile_x_m, sim.profile_R_m},
                         x0, x1)
      .detrended.max_abs_error_mm;
}

// Issue 4's acceptance 4, the paper's uncertainty study (example 2 at 250 km/h, 5% noise, a
// full-fidelity truth): the estimator's k, mc or E at 0.75 of the truth, one at a time, all
// three calibrated: k within 3%, mc and E within 1.5%, the detrended profile max abs error at
// most 0.1 mm (the paper's filter: 0.40-0.48 mm).
class UncertaintyStudy : public ::testing::TestWithParam<const char*> {};

TEST_P(UncertaintyStudy, CalibrationRecoversAParameter25PercentOff) {
  Config c = DefaultJob();
  const std::string off = GetParam();
  if (off == "k") c.estimator.parameter_factors.k = 0.75;
  if (off == "mc") c.estimator.parameter_factors.mc = 0.75;
  if (off == "E") c.estimator.parameter_factors.E = 0.75;
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  const double k = Ratio(c, out, kSpringK), mc = Ratio(c, out, kBodyMassMc),
               E = Ratio(c, out, kModulusE);
  const double max_abs = DetrendedMaxAbsErrorMm(c, s.sim, out);
  std::printf("%s at 0.75 -> k %.4f, mc %.4f, E %.4f of the truth; max abs %.4f mm; %d steps\n",
              off.c_str(), k, mc, E, max_abs, out.smoother.report.iterations);
  EXPECT_NEAR(k, 1.0, 0.03);
  EXPECT_NEAR(mc, 1.0, 0.015);
  EXPECT_NEAR(E, 1.0, 0.015);
  EXPECT_LE(max_abs, 0.1);
}

INSTANTIATE_TEST_SUITE_P(OneAtATime, UncertaintyStudy, ::testing::Values("k", "mc", "E"));

// Acceptance 5: k 0.8, mc 1.2, E 0.85 at once: the same bounds, and each truth inside the
// reported 2 sigma.
TEST(Calibration, RecoversThreeParametersOffAtOnce) {
  Config c = DefaultJob();
  c.estimator.parameter_factors.k = 0.8;
  c.estimator.parameter_factors.mc = 1.2;
  c.estimator.parameter_factors.E = 0.85;
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  ASSERT_TRUE(out.report.has_value());
  const double max_abs = DetrendedMaxAbsErrorMm(c, s.sim, out);
  const double bound[] = {0.03, 0.015, 0.015};
  for (size_t i = 0; i < out.report->calibrated.size(); ++i) {
    const ModelParameter p = out.report->calibrated[i].parameter;
    const double ratio = Ratio(c, out, p);
    // theta's std is the relative std of the estimate.
    const double sigma = out.report->theta_std(static_cast<Eigen::Index>(i));
    std::printf("%s: %.4f of the truth, reported std %.2f%%\n", ModelParameterName(p), ratio,
                100.0 * sigma);
    EXPECT_NEAR(ratio, 1.0, bound[p]) << ModelParameterName(p);
    EXPECT_LE(std::abs(std::log(ratio)), 2.0 * sigma) << ModelParameterName(p);
  }
  std::printf("detrended max abs %.4f mm\n", max_abs);
  EXPECT_LE(max_abs, 0.1);
}

// Acceptance 6: three crossings at 150, 200 and 250 km/h (each with its own noise) in one
// problem sharing the profile and the parameters, from k 0.8, mc 1.2, E 0.85: each parameter
// within 0.3% of the truth.
TEST(Calibration, ThreeCrossingsPinEveryParameterWithinAFewPerMille) {
  Config c = DefaultJob();
  c.estimator.parameter_factors.k = 0.8;
  c.estimator.parameter_factors.mc = 1.2;
  c.estimator.parameter_factors.E = 0.85;
  std::vector<Simulated> runs;
  std::vector<SmoothingCrossing> inputs;
  for (double speed : {150.0, 200.0, 250.0}) {
    Config at = c;
    at.run.speed_kmh = speed;
    at.measurement.seed = static_cast<std::uint64_t>(speed);
    runs.push_back(Simulate(at));
    inputs.push_back(runs.back().input);
  }
  const CalibrationOutcome out = RunCalibration(c, inputs);
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  ASSERT_TRUE(out.report.has_value());
  for (size_t i = 0; i < out.report->calibrated.size(); ++i) {
    const ModelParameter p = out.report->calibrated[i].parameter;
    std::printf("%s: %.5f of the truth, reported std %.3f%%\n", ModelParameterName(p),
                Ratio(c, out, p), 100.0 * out.report->theta_std(static_cast<Eigen::Index>(i)));
    EXPECT_NEAR(Ratio(c, out, p), 1.0, 0.003) << ModelParameterName(p);
  }
  std::printf("%d steps, %.1f s\n", out.smoother.report.iterations,
              out.smoother.report.solve_time_s);
}

// Per-crossing vehicle parameters: two crossings (200 and 250 km/h) of the same bridge, the
// second with the car body 10% heavier (loaded). With calibration.per_crossing: [mc] each
// crossing gets its own mc back (within 1.5%) and k and E stay within 1.5%; with mc shared the
// single value falls between the two.
TEST(Calibration, PerCrossingBodyMassFollowsEachCrossingsLoad) {
  Config c = DefaultJob();
  c.estimator.parameter_factors.mc = 1.2;
  c.estimator.parameter_factors.E = 0.85;
  std::vector<Simulated> runs;
  std::vector<SmoothingCrossing> inputs;
  std::vector<double> true_mc;
  for (const double speed : {200.0, 250.0}) {
    Config at = c;
    at.run.speed_kmh = speed;
    at.measurement.seed = static_cast<std::uint64_t>(speed);
    if (speed > 200.0) at.vehicle.body_mass_kg *= 1.1;
    true_mc.push_back(at.vehicle.body_mass_kg);
    runs.push_back(Simulate(at));
    inputs.push_back(runs.back().input);
  }
  Config per_crossing = c;
  per_crossing.calibration.per_crossing = {"mc"};
  const CalibrationOutcome out = RunCalibration(per_crossing, inputs);
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  ASSERT_TRUE(out.report.has_value());
  std::vector<std::string> names;
  for (const CalibratedParameter& p : out.report->calibrated) names.push_back(p.Name());
  EXPECT_EQ(names, (std::vector<std::string>{"k", "E", "mc[1]", "mc[2]"}));
  ASSERT_EQ(out.crossing_estimate.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double ratio = out.crossing_estimate[i](kBodyMassMc) / true_mc[i];
    std::printf("crossing %d: mc %.4f of its truth (std %.2f%%)\n", i + 1, ratio,
                100.0 * out.report->theta_std(2 + i));
    EXPECT_NEAR(ratio, 1.0, 0.015);
  }
  EXPECT_NEAR(Ratio(c, out, kSpringK), 1.0, 0.015);
  EXPECT_NEAR(Ratio(c, out, kModulusE), 1.0, 0.015);
  std::printf("k %.4f, E %.4f of the truth\n", Ratio(c, out, kSpringK), Ratio(c, out, kModulusE));

  const CalibrationOutcome shared = RunCalibration(c, inputs);
  ASSERT_TRUE(shared.smoother.report.converged) << shared.smoother.report.message;
  const double mc = shared.estimate(kBodyMassMc);
  std::printf("mc shared: %.4f and %.4f of the two truths\n", mc / true_mc[0], mc / true_mc[1]);
  EXPECT_GT(mc, 1.02 * true_mc[0]);
  EXPECT_LT(mc, true_mc[1] / 1.02);
}

// Acceptance 7: with k, mc, E, c, zeta and mb free the report says that E and mb are not
// separately determined (the bridge's frequencies go with E / mb, and the car body hardly
// feels anything else of the bridge's mass).
// Issue 4's acceptance 7, on the set-up it was measured on (8 modes, the bridge's start held only
// to 1e-4 m; the weak calibrator then, retired since): E and mb flagged. Holding the bridge at rest as the train
// enters (issue 9, the default since) gives the data more of E and of mb: the default job's
// calibrator reports them at correlation 0.93, under the 0.95 that flags a pair (MODEL.md's
// Fisher figure is 0.98; issue 9's note).
TEST(Calibration, ReportFlagsEAndMbAsNotSeparatelyDetermined) {
  Config c = DefaultJob();
  c.calibration.modes_per_span = 0;
  c.calibration.roughness_sigma_m = 5e-5;
  c.calibration.initial_bridge_sigma_m = 1e-4;
  c.calibration.parameters = {"k", "mc", "E", "c", "zeta", "mb"};
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  ASSERT_TRUE(out.report.has_value());
  bool flagged = false;
  for (const std::string& w : out.report->warnings) {
    std::printf("warning: %s\n", w.c_str());
    if (w.find("E and mb are not separately determined") != std::string::npos) flagged = true;
  }
  EXPECT_TRUE(flagged);
  // Issue 25: that set-up's roughness prior (5e-5 m, about the track's own second differences)
  // binds, which biases the profile likelihood's parameters: solver.json says so.
  const SolverReport& tight = out.smoother.report;
  std::printf("roughness mean square: %.3g (5e-5 m)\n", tight.roughness_mean_square);
  EXPECT_GT(tight.roughness_mean_square, 0.5);
  EXPECT_THAT(tight.message, ::testing::HasSubstr("the roughness prior binds"));
  EXPECT_THAT(ParameterTable(out, std::nullopt),
              ::testing::HasSubstr("warning: the roughness prior binds"));
  // The default job's calibrator: still strongly correlated, reported, not flagged; its prior
  // (5e-4 m) loose, nothing said of it.
  Config d = DefaultJob();
  d.calibration.parameters = c.calibration.parameters;
  const CalibrationOutcome now = RunCalibration(d, {s.input});
  ASSERT_TRUE(now.report.has_value());
  EXPECT_GT(now.report->correlation(2, 5), 0.85);  // E, mb
  std::printf("roughness mean square: %.3g (5e-4 m)\n", now.smoother.report.roughness_mean_square);
  EXPECT_LT(now.smoother.report.roughness_mean_square, 0.05);
  EXPECT_THAT(now.smoother.report.message, ::testing::Not(::testing::HasSubstr("binds")));
  // With only k, mc and E free (the default) nothing is flagged, by either calibrator.
  c.calibration.parameters = {"k", "mc", "E"};
  EXPECT_EQ(RunCalibration(c, {s.input}).report->verdict, "all determined");
  EXPECT_EQ(RunCalibration(DefaultJob(), {s.input}).report->verdict, "all determined");
}

// Issue 9's acceptance 3: clean data does not break the calibrator. The default job from its
// wrong start (k 0.8, mc 1.15, E 1.2) with no noise (the covariance floored at 1e-12, the
// whitened residuals then model error alone) and with 0.5% noise: converged, each parameter
// within 1% (measured over 10 random starts each: within 0.25%; docs/validation.md).
class CleanData : public ::testing::TestWithParam<double> {};

TEST_P(CleanData, CalibrateConvergesWithinOnePercent) {
  Config c = DefaultJob();
  c.measurement.noise_level = GetParam();
  c.calibration.profile_intervals = false;  // not what this checks
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.converged) << out.smoother.report.message;
  for (const ModelParameter p : {kSpringK, kBodyMassMc, kModulusE}) {
    std::printf("noise %.3f: %s %.5f of the truth\n", GetParam(), ModelParameterName(p),
                Ratio(c, out, p));
    EXPECT_NEAR(Ratio(c, out, p), 1.0, 0.01) << ModelParameterName(p);
  }
}

INSTANTIATE_TEST_SUITE_P(NoiseLevels, CleanData, ::testing::Values(0.0, 0.005));

// Issue 9's acceptance 4: the model-fit test of the output-error calibrator tells a model that
// explains the data (the default job: full fidelity, estimator and truth) from one that cannot
// (the paper's springs-only model on a full-fidelity truth, example 2, the parameters off).
TEST(Calibration, ModelFitIsConsistentOnTheDefaultJob) {
  Config c = DefaultJob();
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.model_fit.has_value());
  const ModelFit& fit = *out.smoother.report.model_fit;
  EXPECT_EQ(fit.verdict, "consistent") << fit.reason;
  for (const ChannelFit& channel : fit.channels) EXPECT_NEAR(channel.reduced_chi_square, 1.0, 0.15);
  // Issue 9's item 3 on the same run: each parameter's profile-likelihood intervals bracket its
  // estimate, nested, one minimum; the default job's cost is near quadratic after the bridge's
  // start prior (docs/calibration.md), so they are near the Gauss-Newton +-1 and 1.96 std.
  ASSERT_TRUE(out.report.has_value());
  ASSERT_EQ(out.report->intervals.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const LikelihoodInterval& in = out.report->intervals[i];
    const double std = out.report->theta_std(static_cast<Eigen::Index>(i));
    SCOPED_TRACE(out.report->calibrated[i].Name());
    std::printf("%s: 68%% [%+.3f, %+.3f] std, 95%% [%+.3f, %+.3f] std (%d evaluations)\n",
                out.report->calibrated[i].Name().c_str(), in.lower68 / std, in.upper68 / std,
                in.lower95 / std, in.upper95 / std, in.evaluations);
    EXPECT_FALSE(in.another_minimum);
    EXPECT_LT(in.lower95, in.lower68);
    EXPECT_LT(in.upper68, in.upper95);
    EXPECT_NEAR(in.lower68 / std, -1.0, 0.25);
    EXPECT_NEAR(in.upper68 / std, 1.0, 0.25);
    EXPECT_NEAR(in.lower95 / std, -1.96, 0.5);
    EXPECT_NEAR(in.upper95 / std, 1.96, 0.5);
  }
  // The reported profile is the spectrum prior's (docs/calibration.md, The reported profile):
  // its level found inside the search, within a decade of the German low level the truth was
  // drawn from (the band-limited truth puts it at about a quarter), and stds of hundredths of a
  // millimetre on the bridge where the roughness prior's are tenths.
  ASSERT_TRUE(out.smoother.report.profile_prior.has_value());
  const SolverReport::ProfilePrior& prior = *out.smoother.report.profile_prior;
  std::printf("reported profile's prior level Av %.3g m^2 rad/m\n", prior.Av_m2radpm);
  EXPECT_FALSE(prior.at_bound);
  EXPECT_GT(prior.Av_m2radpm, 4.032e-8);
  EXPECT_LT(prior.Av_m2radpm, 4.032e-6);
  std::vector<double> on_bridge;
  for (Eigen::Index i = 0; i < out.smoother.x_m.size(); ++i)
    if (out.smoother.x_m(i) >= 16.0 && out.smoother.x_m(i) <= 64.0)
      on_bridge.push_back(out.smoother.R_std_m(i));
  std::nth_element(on_bridge.begin(), on_bridge.begin() + on_bridge.size() / 2, on_bridge.end());
  EXPECT_LT(on_bridge[on_bridge.size() / 2], 1e-4);
  EXPECT_GT(on_bridge[on_bridge.size() / 2], 5e-6);
}

// Issue 24's acceptance: the paper's model (springs only) calibrated on a full-fidelity truth,
// with no key beyond the shipped config's, is refused by the model-fit test (the default
// calibrator; the weak one, the default before, wrote no model fit at all).
TEST(Calibration, ModelFitIsInconsistentForThePaperModelOnAFullTruth) {
  Config c =
      LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example2.yaml",
                 {"run.fidelity=full", "estimator.parameter_factors={k: 1.15, mc: 0.85, E: 1.2}"});
  ASSERT_EQ(c.estimator.fidelity, Fidelity::kPaper);
  const Simulated s = Simulate(c);
  const CalibrationOutcome out = RunCalibration(c, {s.input});
  ASSERT_TRUE(out.smoother.report.model_fit.has_value());
  const ModelFit& fit = *out.smoother.report.model_fit;
  for (const ChannelFit& channel : fit.channels)
    std::printf("%s: reduced chi-square %.3f, Ljung-Box p %.3g\n", channel.channel.c_str(),
                channel.reduced_chi_square, channel.ljung_box_p);
  EXPECT_EQ(fit.verdict, "inconsistent");
  EXPECT_FALSE(fit.reason.empty());
}

}  // namespace
}  // namespace railvbi
