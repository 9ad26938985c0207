// The paper's example-2 studies (its section 4.2) on railvbi's own simulated crossings: the
// paper's figures are printed beside ours, never asserted (docs/paper-reproduction.md has the
// full tables, from scripts/paper-reproduction.sh).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/run_pipeline.h"

namespace railvbi {
namespace {

// The filter's studies: the smoother is not run here (tests/calibrate/ covers it).
Config Example2() {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example2.yaml");
  c.calibration.run_smoother = false;
  return c;
}

std::map<std::string, ProfileMetrics> Score(const Config& config) {
  std::map<std::string, ProfileMetrics> out;
  for (const auto& [method, metrics] : RunPipeline(config).report.metrics) out[method] = metrics;
  return out;
}

// Acceptance 2, on two cells of the paper's Table 2 (example 1, 5% noise; the whole grid is in
// scripts/paper-reproduction.sh). The paper's peak errors there: 2.4% (10 m, 100 km/h) and
// 2.6% (40 m, 250 km/h). The noise passes through the model inversion sample by sample, as
// white noise far above the track's wavelengths: the band-limited error is a fraction of the
// raw one.
TEST(PaperStudies, Table2CellsNoiseIsBroadbandAndTheBandLimitedErrorIsSmall) {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example1.yaml");
  c.calibration.run_smoother = false;
  c.filter.methods = {"vbi"};
  for (const auto& [wavelength, speed] : {std::pair{10.0, 100.0}, std::pair{40.0, 250.0}}) {
    c.track.wavelength_m = wavelength;
    c.run.speed_kmh = speed;
    const ProfileMetrics m = Score(c).at("filter");
    std::printf(
        "%2.0f m, %3.0f km/h: peak %.2f%% raw, %.2f%% band-limited; rms %.3f mm raw, "
        "%.3f mm band-limited\n",
        wavelength, speed, m.peak_error_pct, m.bandlimited.peak_error_pct, m.rms_error_mm,
        m.bandlimited.rms_error_mm);
    EXPECT_LT(m.bandlimited.rms_error_mm, 0.3 * m.rms_error_mm);
    EXPECT_GT(m.rms_error_mm, 0.1);  // the noise does pass: 5% at 1 kHz is not small here
  }
}

// Acceptance 4 (paper 4.2.1: peak errors 0.8 / 2.9 / 7.1 % at 1 / 5 / 10 % noise).
TEST(PaperStudies, ErrorsGrowWithTheNoiseLevel) {
  Config c = Example2();
  c.filter.methods = {"vbi"};
  double previous_max = 0.0, previous_rms = 0.0;
  for (double noise : {0.01, 0.05, 0.10}) {
    c.measurement.noise_level = noise;
    const ProfileMetrics m = Score(c).at("filter");
    std::printf("noise %2.0f%%: peak %.2f%% (bandlimited %.2f%%), max abs %.3f mm, rms %.3f mm\n",
                noise * 100, m.peak_error_pct, m.bandlimited.peak_error_pct, m.max_abs_error_mm,
                m.rms_error_mm);
    EXPECT_GT(m.max_abs_error_mm, previous_max);
    EXPECT_GT(m.rms_error_mm, previous_rms);
    previous_max = m.max_abs_error_mm;
    previous_rms = m.rms_error_mm;
  }
}

// Acceptance 5 (paper 4.2.5: peak errors VBI 4.1%, no VBI 357%, inertial and axle-box 136%).
TEST(PaperStudies, VbiMattersAndTheConventionalMethodsOverEstimateOnTheBridge) {
  Config c = Example2();
  const std::map<std::string, ProfileMetrics> m = Score(c);
  for (const auto& [method, figures] : m) {
    std::printf("%-14s peak %7.2f%%  max abs %.3f mm  rms %.3f mm  (detrended max abs %.3f mm)\n",
                method.c_str(), figures.peak_error_pct, figures.max_abs_error_mm,
                figures.rms_error_mm, figures.detrended.max_abs_error_mm);
  }
  EXPECT_GE(m.at("filter_no_vbi").max_abs_error_mm, 5.0 * m.at("filter").max_abs_error_mm);
  // The baselines see the bridge's deflection under the wheel as irregularity.
  for (const char* method : {"inertial", "axlebox"}) {
    ASSERT_TRUE(m.count(method)) << method;
    EXPECT_GT(m.at(method).max_abs_error_mm, 3.0 * m.at("filter").max_abs_error_mm) << method;
    EXPECT_GT(m.at(method).peak_error_pct, m.at("filter").peak_error_pct) << method;
  }
}

// Acceptance 6 (paper 4.2.3, 25% deviation: max abs 0.48 / 0.40 / 0.42 mm, peak 30.0 / 24.4 /
// 25.5 % for k / mc / E). The filter degrades most for the suspension stiffness.
TEST(PaperStudies, ParameterUncertaintyHurtsMostThroughTheSuspensionStiffness) {
  for (double factor : {0.95, 0.75}) {
    std::map<std::string, double> max_abs;
    for (const char* parameter : {"none", "k", "mc", "E"}) {
      Config c = Example2();
      c.filter.methods = {"vbi"};
      ParameterFactors& f = c.estimator.parameter_factors;
      if (std::string(parameter) == "k") f.k = factor;
      if (std::string(parameter) == "mc") f.mc = factor;
      if (std::string(parameter) == "E") f.E = factor;
      const ProfileMetrics m = Score(c).at("filter");
      max_abs[parameter] = m.max_abs_error_mm;
      std::printf("factor %.2f on %-4s: peak %6.2f%%  max abs %.3f mm  rms %.3f mm\n", factor,
                  parameter, m.peak_error_pct, m.max_abs_error_mm, m.rms_error_mm);
    }
    EXPECT_GT(max_abs["k"], max_abs["mc"]) << factor;
    EXPECT_GT(max_abs["k"], max_abs["E"]) << factor;
    for (const char* parameter : {"k", "mc", "E"}) {
      EXPECT_GT(max_abs[parameter], max_abs["none"]) << parameter << " " << factor;
    }
  }
}

// Acceptance 7 (paper 4.2.2 and 4.2.4): reported; the errors stay of the stationary case's order.
TEST(PaperStudies, NonStationaryRunningAndThePierSpring) {
  Config base = Example2();
  base.filter.methods = {"vbi"};
  const double stationary = Score(base).at("filter").max_abs_error_mm;
  struct Case {
    const char* name;
    double speed_kmh, accel_mps2, spring, spring_factor;
  };
  const double a = 64e3 / 3.6 / 3600.0;  // 64e3 km/h^2
  // The pier spring is the paper's model-uncertainty case: in the truth, not in the estimator
  // (factor 0); with it in both, the error is that of the stationary case.
  for (const Case& k : {Case{"220 km/h steady", 220.0, 0.0, 0.0, 1.0},
                        Case{"190 km/h accelerating", 190.0, a, 0.0, 1.0},
                        Case{"250 km/h decelerating", 250.0, -a, 0.0, 1.0},
                        Case{"pier spring, unmodelled", 250.0, 0.0, 6.6e9, 0.0},
                        Case{"pier spring, modelled", 250.0, 0.0, 6.6e9, 1.0}}) {
    Config c = base;
    c.run.speed_kmh = k.speed_kmh;
    c.run.acceleration_mps2 = k.accel_mps2;
    c.bridge.pier_rotational_spring_Nmprad = k.spring;
    c.estimator.parameter_factors.kbs = k.spring_factor;
    const ProfileMetrics m = Score(c).at("filter");
    std::printf("%-24s peak %6.2f%%  max abs %.3f mm  rms %.3f mm\n", k.name, m.peak_error_pct,
                m.max_abs_error_mm, m.rms_error_mm);
    EXPECT_LT(m.max_abs_error_mm, 3.0 * stationary) << k.name;
  }
}

}  // namespace
}  // namespace railvbi
