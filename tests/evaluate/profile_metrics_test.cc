#include "railvbi/evaluate/profile_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "railvbi/core/constants.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/zero_phase_filter.h"

namespace railvbi {
namespace {

using Profile1d = std::function<double(double)>;

constexpr double kA1 = 3e-3, kLambda1 = 8.0;   // in D1 (3-25 m)
constexpr double kA2 = 5e-3, kLambda2 = 40.0;  // in D2 (25-70 m)
constexpr double kX0 = 0.0, kX1 = 80.0;        // whole periods of both
// The series run 250 m (9 of the D2 band-pass's 28 m time constants) past the range, so that
// the band figures are free of edge effects.
constexpr double kStart = -250.0, kEnd = 330.0;

double Truth(double x) {
  return kA1 * std::sin(2.0 * kPi * x / kLambda1) + kA2 * std::sin(2.0 * kPi * x / kLambda2 + 0.5);
}

// f on a uniform grid from a to b.
ProfileSeries Uniform(const Profile1d& f, double a, double b, double dx) {
  const int n = static_cast<int>(std::lround((b - a) / dx)) + 1;
  ProfileSeries s{Eigen::VectorXd::LinSpaced(n, a, b), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) s.R_m[i] = f(s.x_m[i]);
  return s;
}

// f at irregular, strictly increasing x from a to beyond b (steps 0.007-0.023 m), like a
// filter's per-sample estimate.
ProfileSeries NonUniform(const Profile1d& f, double a, double b) {
  std::vector<double> x;
  for (int k = 0; x.empty() || x.back() < b; ++k) x.push_back(a + 0.015 * k + 0.004 * std::sin(k));
  ProfileSeries s{Eigen::Map<Eigen::VectorXd>(x.data(), x.size()), Eigen::VectorXd(x.size())};
  for (size_t i = 0; i < x.size(); ++i) s.R_m[i] = f(x[i]);
  return s;
}

ProfileSeries TruthSeries() { return Uniform(Truth, kStart, kEnd, 0.01); }

// The estimate on the truth's grid, whose nodes include the common grid's: no interpolation
// error, so the figures are those of the closed forms to rounding.
ProfileMetrics Evaluate(const Profile1d& estimate) {
  return EvaluateProfile(Uniform(estimate, kStart, kEnd, 0.01), TruthSeries(), kX0, kX1);
}

// The D1 and D2 standard deviations of the truth in closed form: each sinusoid keeps its
// amplitude times the band-pass's gain, and the two are orthogonal over whole periods.
double BandStdMm(const ZeroPhaseFilter& band, double a1, double a2) {
  return std::hypot(band.GainAtWavelength(kLambda1) * a1, band.GainAtWavelength(kLambda2) * a2) /
         std::sqrt(2.0) * 1e3;
}
const ZeroPhaseFilter& D1() {
  static const ZeroPhaseFilter f = ZeroPhaseFilter::BandPass(3.0, 25.0, 0.05);
  return f;
}
const ZeroPhaseFilter& D2() {
  static const ZeroPhaseFilter f = ZeroPhaseFilter::BandPass(25.0, 70.0, 0.05);
  return f;
}

void ExpectTruthBands(const ProfileFigures& f) {
  EXPECT_NEAR(f.truth_d1_std_mm, BandStdMm(D1(), kA1, kA2), 1e-4);
  EXPECT_NEAR(f.truth_d2_std_mm, BandStdMm(D2(), kA1, kA2), 1e-4);
}

void ExpectExact(const ProfileFigures& f) {
  EXPECT_NEAR(f.peak_error_pct, 0.0, 1e-6);
  EXPECT_NEAR(f.max_abs_error_mm, 0.0, 1e-8);
  EXPECT_NEAR(f.rms_error_mm, 0.0, 1e-8);
  EXPECT_NEAR(f.correlation, 1.0, 1e-12);
}

// An estimate that is the truth plus a line (the gauge) plus white noise of a known sigma: stds
// equal to that sigma hold it about 68% and 95% of the time, stds of half of it about 38% and
// 68%; no stds, no coverage.
TEST(ProfileMetrics, StdCoverageCountsTheIntervalsThatHoldTheTruth) {
  const int n = 4001;
  ProfileSeries truth{Eigen::VectorXd::LinSpaced(n, 0.0, 100.0), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) truth.R_m(i) = 1e-3 * std::sin(2.0 * kPi * truth.x_m(i) / 17.0);
  const double sigma = 2e-5;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, sigma);
  ProfileSeries estimate = truth;
  for (int i = 0; i < n; ++i) estimate.R_m(i) += 3e-4 + 1e-6 * truth.x_m(i) + normal(rng);
  estimate.R_std_m = Eigen::VectorXd::Constant(n, sigma);
  ProfileSeries overconfident = estimate;
  overconfident.R_std_m *= 0.5;
  const std::vector<ProfileMetrics> m = EvaluateProfiles(
      {{"right", estimate}, {"half", overconfident}, {"none", truth}}, truth, 10.0, 90.0);
  EXPECT_NEAR(m[0].std_coverage68, 0.683, 0.03);
  EXPECT_NEAR(m[0].std_coverage95, 0.950, 0.015);
  EXPECT_NEAR(m[1].std_coverage68, 0.383, 0.03);
  EXPECT_NEAR(m[1].std_coverage95, 0.675, 0.03);
  EXPECT_TRUE(std::isnan(m[2].std_coverage95));
}

TEST(ProfileMetrics, TheSameProfileOnAnIrregularGridHasNoError) {
  const ProfileMetrics m =
      EvaluateProfile(NonUniform(Truth, kStart, kEnd), TruthSeries(), kX0, kX1);
  EXPECT_EQ(m.x0_m, kX0);
  EXPECT_EQ(m.x1_m, kX1);
  EXPECT_NEAR(m.grid_spacing_m, 0.05, 1e-12);
  // Linear interpolation of the estimate's 0.023 m steps: h^2/8 |R''| = 1.3e-4 mm at most.
  EXPECT_LT(m.max_abs_error_mm, 1.5e-4);
  EXPECT_LT(m.rms_error_mm, 1e-4);
  EXPECT_LT(m.peak_error_pct, 1e-2);
  EXPECT_NEAR(m.correlation, 1.0, 1e-8);
  ExpectTruthBands(m);
  EXPECT_NEAR(m.d1_std_mm, m.truth_d1_std_mm, 1e-4);
  EXPECT_NEAR(m.d2_std_mm, m.truth_d2_std_mm, 1e-4);
  // x_p is where |R| peaks: no point of the range is higher (beyond the grid's resolution).
  double highest = 0.0;
  for (double x = kX0; x <= kX1; x += 0.001) highest = std::max(highest, std::abs(Truth(x)));
  // Within 0.025 m of the true peak: |R| is lower by at most 0.025^2 / 2 |R''| = 6e-7 m.
  EXPECT_LE(std::abs(Truth(m.peak_x_m)), highest);
  EXPECT_NEAR(std::abs(Truth(m.peak_x_m)), highest, 6e-7);
  EXPECT_EQ(m.detrended.peak_x_m, m.peak_x_m);
}

TEST(ProfileMetrics, SinusoidsInsideTheBandsHaveStdAmplitudeOverRootTwo) {
  const ProfileSeries short_wave =
      Uniform([](double x) { return 4e-3 * std::sin(2.0 * kPi * x / 8.0); }, kStart, kEnd, 0.01);
  const ProfileMetrics m1 = EvaluateProfile(short_wave, short_wave, kX0, kX1);
  EXPECT_NEAR(m1.truth_d1_std_mm, 4.0 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(m1.d1_std_mm, 4.0 / std::sqrt(2.0), 1e-4);
  EXPECT_LT(m1.truth_d2_std_mm, 0.01);  // D2's gain at 8 m is 0.002
  const ProfileSeries long_wave =
      Uniform([](double x) { return 4e-3 * std::sin(2.0 * kPi * x / 40.0); }, kStart, kEnd, 0.01);
  const ProfileMetrics m2 = EvaluateProfile(long_wave, long_wave, kX0, kX1);
  EXPECT_NEAR(m2.truth_d2_std_mm, 4.0 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m2.truth_d1_std_mm, D1().GainAtWavelength(40.0) * 4.0 / std::sqrt(2.0), 1e-4);
}

TEST(ProfileMetrics, ConstantErrorIsRemovedByDetrending) {
  const double c = 1e-3;
  const ProfileMetrics m = Evaluate([c](double x) { return Truth(x) + c; });
  EXPECT_NEAR(m.peak_error_pct, c / std::abs(Truth(m.peak_x_m)) * 100.0, 1e-6);
  EXPECT_NEAR(m.max_abs_error_mm, 1.0, 1e-9);
  EXPECT_NEAR(m.rms_error_mm, 1.0, 1e-9);
  EXPECT_NEAR(m.correlation, 1.0, 1e-12);
  EXPECT_NEAR(m.d1_std_mm, m.truth_d1_std_mm, 1e-6);  // band-passes remove constants
  EXPECT_NEAR(m.d2_std_mm, m.truth_d2_std_mm, 1e-6);
  ExpectTruthBands(m);
  ExpectExact(m.detrended);
  ExpectExact(m.bandlimited);
}

TEST(ProfileMetrics, LinearErrorDetrendsToZero) {
  const double a = 0.5e-3, b = 0.02e-3;  // 0.5 mm at x = 0, 2.1 mm at x = 80 m
  const ProfileMetrics m = Evaluate([a, b](double x) { return Truth(x) + a + b * x; });
  EXPECT_NEAR(m.max_abs_error_mm, 2.1, 1e-9);
  // sqrt of the mean of (a + b x)^2 over [0, L] = sqrt(a^2 + a b L + b^2 L^2 / 3).
  const double L = kX1 - kX0;
  EXPECT_NEAR(m.rms_error_mm, std::sqrt(a * a + a * b * L + b * b * L * L / 3.0) * 1e3, 1e-6);
  EXPECT_NEAR(m.peak_error_pct, (a + b * m.peak_x_m) / std::abs(Truth(m.peak_x_m)) * 100.0, 1e-6);
  EXPECT_NEAR(m.d1_std_mm, m.truth_d1_std_mm, 1e-4);  // away from the edges, lines vanish
  EXPECT_NEAR(m.d2_std_mm, m.truth_d2_std_mm, 1e-4);
  ExpectExact(m.detrended);
  EXPECT_NEAR(m.detrended.d1_std_mm, m.truth_d1_std_mm, 1e-6);
  ExpectExact(m.bandlimited);
}

TEST(ProfileMetrics, ScaleErrorGivesItsPercentAtThePeak) {
  const ProfileMetrics m = Evaluate([](double x) { return 1.1 * Truth(x); });
  EXPECT_NEAR(m.peak_error_pct, 10.0, 1e-3);
  EXPECT_NEAR(m.max_abs_error_mm, 0.1 * std::abs(Truth(m.peak_x_m)) * 1e3, 1e-4);
  // The truth's RMS over whole periods is sqrt((A1^2 + A2^2) / 2).
  EXPECT_NEAR(m.rms_error_mm, 0.1 * std::sqrt((kA1 * kA1 + kA2 * kA2) / 2.0) * 1e3, 1e-4);
  EXPECT_NEAR(m.correlation, 1.0, 1e-9);
  EXPECT_NEAR(m.d1_std_mm, 1.1 * m.truth_d1_std_mm, 1e-4);
  EXPECT_NEAR(m.d2_std_mm, 1.1 * m.truth_d2_std_mm, 1e-4);
}

// An error in quadrature: R_hat = R + b cos(2 pi x / 8), orthogonal to R over whole periods.
TEST(ProfileMetrics, QuadratureErrorHasAClosedFormCorrelation) {
  const double b = 2e-3;
  const auto error = [b](double x) { return b * std::cos(2.0 * kPi * x / kLambda1); };
  const ProfileMetrics m = Evaluate([&](double x) { return Truth(x) + error(x); });
  const double var_truth = (kA1 * kA1 + kA2 * kA2) / 2.0;
  EXPECT_NEAR(m.correlation, std::sqrt(var_truth / (var_truth + b * b / 2.0)), 1e-6);  // 0.9459
  EXPECT_NEAR(m.rms_error_mm, b / std::sqrt(2.0) * 1e3, 1e-4);
  EXPECT_NEAR(m.max_abs_error_mm, 2.0, 1e-4);
  EXPECT_NEAR(m.peak_error_pct, std::abs(error(m.peak_x_m) / Truth(m.peak_x_m)) * 100.0, 1e-2);
  EXPECT_NEAR(m.d1_std_mm, BandStdMm(D1(), std::hypot(kA1, b), kA2), 1e-4);
  EXPECT_NEAR(m.d2_std_mm, BandStdMm(D2(), std::hypot(kA1, b), kA2), 1e-4);
  ExpectTruthBands(m);
}

// White-noise-like error far below 2 m: raw figures see it, band-limited ones do not.
TEST(ProfileMetrics, ShortWavelengthErrorIsRemovedByTheBandLimit) {
  const double b = 1e-3;
  const ProfileSeries estimate = Uniform(
      [b](double x) { return Truth(x) + b * std::sin(2.0 * kPi * x / 0.4); }, kStart, kEnd, 0.01);
  const ProfileMetrics m = EvaluateProfile(estimate, TruthSeries(), kX0, kX1);
  EXPECT_NEAR(m.rms_error_mm, 1.0 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(m.max_abs_error_mm, 1.0, 1e-6);
  // The low-pass at 2 m keeps G = 1 / (1 + (2 / 0.4)^4) ~ 0.0016 of the error.
  const double gain = ZeroPhaseFilter::LowPass(2.0, 0.05).GainAtWavelength(0.4);
  EXPECT_LT(gain, 0.002);
  EXPECT_NEAR(m.bandlimited.rms_error_mm, gain / std::sqrt(2.0), 0.02 * gain);
  EXPECT_NEAR(m.bandlimited.max_abs_error_mm, gain, 0.02 * gain);
  EXPECT_LT(m.bandlimited.peak_error_pct, 0.05);
  EXPECT_NEAR(m.bandlimited.correlation, 1.0, 1e-5);
  // The truth passes the low-pass almost unchanged (gain 0.996 at 8 m).
  EXPECT_NEAR(m.bandlimited.truth_d1_std_mm, m.truth_d1_std_mm, 0.005 * m.truth_d1_std_mm);
  EXPECT_NEAR(m.bandlimited.d1_std_mm, m.bandlimited.truth_d1_std_mm, 1e-4);
}

TEST(ProfileMetrics, GridSpacingDividesTheRange) {
  const ProfileMetrics m = EvaluateProfile(TruthSeries(), TruthSeries(), 0.0, 80.03);
  EXPECT_NEAR(m.grid_spacing_m, 80.03 / 1601.0, 1e-12);
  ProfileMetricsOptions coarse;
  coarse.grid_spacing_m = 0.2;
  EXPECT_NEAR(EvaluateProfile(TruthSeries(), TruthSeries(), kX0, kX1, coarse).grid_spacing_m, 0.2,
              1e-12);
}

// The truth's figures, raw, detrended and band-limited, must be the same for every estimate
// scored together, however far each extends beyond the range.
void ExpectSameTruth(const ProfileMetrics& a, const ProfileMetrics& b) {
  for (const auto& [fa, fb] : {std::pair<const ProfileFigures*, const ProfileFigures*>(&a, &b),
                               {&a.detrended, &b.detrended},
                               {&a.bandlimited, &b.bandlimited}}) {
    EXPECT_EQ(fa->truth_d1_std_mm, fb->truth_d1_std_mm);
    EXPECT_EQ(fa->truth_d2_std_mm, fb->truth_d2_std_mm);
    EXPECT_EQ(fa->peak_x_m, fb->peak_x_m);
  }
  EXPECT_EQ(a.grid_spacing_m, b.grid_spacing_m);
}

TEST(ProfileMetrics, EstimatesScoredTogetherShareTheTruthsFigures) {
  // Like the default job's filter (its own extent) and smoother (16 m more on the left), both
  // covering the range; the D2 band-pass's edge effects reach some 28 m into the extent.
  const NamedProfile wide{"smoother", Uniform(Truth, kStart, kEnd, 0.01)};
  const NamedProfile narrow{"filter", Uniform(Truth, kX0 - 5.0, kX1 + 5.0, 0.01)};
  const ProfileMetrics wide_alone = EvaluateProfile(wide.profile, TruthSeries(), kX0, kX1);
  const ProfileMetrics narrow_alone = EvaluateProfile(narrow.profile, TruthSeries(), kX0, kX1);
  // Alone, each would come with its own truth D2 (0.36% apart).
  EXPECT_GT(std::abs(wide_alone.truth_d2_std_mm - narrow_alone.truth_d2_std_mm),
            0.003 * wide_alone.truth_d2_std_mm);

  const std::vector<ProfileMetrics> m = EvaluateProfiles({narrow, wide}, TruthSeries(), kX0, kX1);
  ASSERT_EQ(m.size(), 2u);
  ExpectSameTruth(m[0], m[1]);
  // The common grid is the narrow one's, so its figures are those it has alone.
  EXPECT_EQ(m[0].truth_d2_std_mm, narrow_alone.truth_d2_std_mm);
  EXPECT_EQ(m[0].d2_std_mm, narrow_alone.d2_std_mm);
  // Both are the truth, so both have the truth's bands on that grid.
  EXPECT_NEAR(m[1].d2_std_mm, m[1].truth_d2_std_mm, 1e-9);
  EXPECT_NEAR(m[1].d1_std_mm, m[1].truth_d1_std_mm, 1e-9);
  // In the order given, each its own.
  const ProfileSeries offset =
      Uniform([](double x) { return Truth(x) + 1e-3; }, kStart, kEnd, 0.01);
  const std::vector<ProfileMetrics> two =
      EvaluateProfiles({{"offset", offset}, narrow}, TruthSeries(), kX0, kX1);
  EXPECT_NEAR(two[0].rms_error_mm, 1.0, 1e-9);
  EXPECT_NEAR(two[1].rms_error_mm, 0.0, 1e-9);
  EXPECT_TRUE(EvaluateProfiles({}, TruthSeries(), kX0, kX1).empty());
}

TEST(ProfileMetrics, EstimatesScoredTogetherAreNamedInErrors) {
  const NamedProfile late{"smoother", Uniform(Truth, 10.0, kEnd, 0.01)};
  const NamedProfile good{"filter", TruthSeries()};
  try {
    EvaluateProfiles({good, late}, TruthSeries(), kX0, kX1);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the smoother estimate covers x = [10, 330] m"),
              std::string::npos)
        << e.what();
  }
}

std::string ErrorMessage(const ProfileSeries& estimate, const ProfileSeries& truth, double x0,
                         double x1, const ProfileMetricsOptions& options = {}) {
  try {
    EvaluateProfile(estimate, truth, x0, x1, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProfileMetrics, BadInputsAreInputErrorsThatSayWhich) {
  const ProfileSeries truth = Uniform(Truth, -10.0, 100.0, 0.01);
  const ProfileSeries late = Uniform(Truth, 10.0, 100.0, 0.01);
  std::string msg = ErrorMessage(late, truth, 0.0, 80.0);
  EXPECT_NE(msg.find("the estimate covers x = [10, 100] m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 80]"), std::string::npos) << msg;
  msg = ErrorMessage(truth, Uniform(Truth, -10.0, 60.0, 0.01), 0.0, 80.0);
  EXPECT_NE(msg.find("the truth covers x = [-10, 60] m"), std::string::npos) << msg;
  EXPECT_NE(ErrorMessage(truth, truth, 50.0, 50.0).find("x1 > x0"), std::string::npos);
  ProfileSeries unequal = truth;
  unequal.R_m.conservativeResize(10);
  EXPECT_NE(ErrorMessage(unequal, truth, 0.0, 80.0).find("the estimate"), std::string::npos);
  ProfileSeries backwards = truth;
  backwards.x_m[5] = backwards.x_m[4];
  EXPECT_NE(ErrorMessage(truth, backwards, 0.0, 80.0).find("strictly increasing"),
            std::string::npos);
  ProfileMetricsOptions bad;
  bad.shortest_wavelength_m = 0.05;
  EXPECT_NE(ErrorMessage(truth, truth, 0.0, 80.0, bad).find("shortest_wavelength_m"),
            std::string::npos);
  EXPECT_EQ(ErrorMessage(truth, truth, 0.0, 80.0), "");
}

}  // namespace
}  // namespace railvbi
