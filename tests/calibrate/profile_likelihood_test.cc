#include "railvbi/calibrate/profile_likelihood.h"

#include <gtest/gtest.h>

#include <cmath>

namespace railvbi {
namespace {

// A quadratic cost (sigma 0.3): the profile-likelihood intervals are the Gauss-Newton ones,
// estimate +- 1 and 1.96 sigma, found in two evaluations per side.
TEST(ProfileLikelihood, QuadraticCostGivesTheGaussNewtonIntervals) {
  const double sigma = 0.3;
  const LikelihoodInterval i = ScanProfileLikelihood(
      [&](double d) { return std::optional<double>(0.5 * d * d / (sigma * sigma)); }, sigma);
  EXPECT_NEAR(i.lower68, -sigma, 1e-12);
  EXPECT_NEAR(i.upper68, sigma, 1e-12);
  EXPECT_NEAR(i.lower95, -1.959964 * sigma, 1e-3 * sigma);  // interpolated between 1 and 2 sigma
  EXPECT_NEAR(i.upper95, 1.959964 * sigma, 1e-3 * sigma);
  EXPECT_FALSE(i.another_minimum);
  EXPECT_EQ(i.evaluations, 4);
}

// A skewed cost, the squared residual of exp(d) - 1 over sigma: the intervals are asymmetric,
// ln(1 +- level * sigma), which the Gauss-Newton std (symmetric) cannot say.
TEST(ProfileLikelihood, SkewedCostGivesAsymmetricBounds) {
  const double sigma = 0.2;
  ProfileScanOptions options;
  options.step_in_std = 0.05;
  options.max_steps = 60;
  const LikelihoodInterval i = ScanProfileLikelihood(
      [&](double d) {
        const double r = (std::exp(d) - 1.0) / sigma;
        return std::optional<double>(0.5 * r * r);
      },
      sigma, options);
  EXPECT_NEAR(i.upper68, std::log(1.0 + sigma), 1e-3 * sigma);
  EXPECT_NEAR(i.lower68, std::log(1.0 - sigma), 1e-3 * sigma);
  EXPECT_NEAR(i.upper95, std::log(1.0 + 1.959964 * sigma), 1e-3 * sigma);
  EXPECT_NEAR(i.lower95, std::log(1.0 - 1.959964 * sigma), 2e-3 * sigma);
  EXPECT_LT(i.upper95 + i.lower95, -0.1);  // the lower bound twice as far out as the upper
  EXPECT_FALSE(i.another_minimum);
}

// A second, deeper basin 1.5 sigma above the estimate is reported, with where it was seen.
TEST(ProfileLikelihood, ReportsAnotherMinimum) {
  ProfileScanOptions options;
  options.step_in_std = 0.25;
  const auto rise = [](double d) {
    return std::optional<double>(0.5 * d * d - 2.5 * std::exp(-(d - 1.5) * (d - 1.5) / 0.05));
  };
  const LikelihoodInterval i = ScanProfileLikelihood(rise, 1.0, options);
  EXPECT_TRUE(i.another_minimum);
  EXPECT_NEAR(i.another_minimum_offset, 1.5, 0.26);
  const LikelihoodInterval plain = ScanProfileLikelihood(
      [](double d) { return std::optional<double>(0.5 * d * d); }, 1.0, options);
  EXPECT_FALSE(plain.another_minimum);
}

// Bounds the scan cannot reach (a flat cost, or evaluations that fail) are NaN; the sides can
// be scanned apart and merged.
TEST(ProfileLikelihood, UnreachedBoundsAreNaNAndSidesMerge) {
  const auto flat = [](double) { return std::optional<double>(0.0); };
  const LikelihoodInterval f = ScanProfileLikelihood(flat, 1.0);
  EXPECT_TRUE(std::isnan(f.upper68) && std::isnan(f.lower95));
  EXPECT_EQ(f.evaluations, 12);
  const auto failing = [](double d) {
    return d > 0 ? std::nullopt : std::optional<double>(0.5 * d * d);
  };
  const LikelihoodInterval upper = ScanProfileLikelihood(failing, 1.0, {}, +1);
  const LikelihoodInterval lower = ScanProfileLikelihood(failing, 1.0, {}, -1);
  EXPECT_TRUE(std::isnan(upper.upper68));
  const LikelihoodInterval both = MergeSides(upper, lower);
  EXPECT_TRUE(std::isnan(both.upper95));
  EXPECT_NEAR(both.lower68, -1.0, 1e-12);
  EXPECT_EQ(both.evaluations, 3);
}

}  // namespace
}  // namespace railvbi
