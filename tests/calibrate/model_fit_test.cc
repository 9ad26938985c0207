// The model-fit test: chi-square tails against tabled values, white noise passes, coloured or
// too large residuals do not.

#include "railvbi/calibrate/model_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace railvbi {
namespace {

using ::testing::HasSubstr;

TEST(ModelFit, ChiSquareSurvivalMatchesTables) {
  // The 5% critical values of chi-square tables, and the closed form for 2 degrees of freedom.
  EXPECT_NEAR(ChiSquareSurvival(3.841, 1), 0.05, 1e-4);
  EXPECT_NEAR(ChiSquareSurvival(18.307, 10), 0.05, 1e-4);
  EXPECT_NEAR(ChiSquareSurvival(31.410, 20), 0.05, 1e-4);
  EXPECT_NEAR(ChiSquareSurvival(124.342, 100), 0.05, 1e-4);
  for (const double x : {0.1, 1.0, 5.0, 40.0})
    EXPECT_NEAR(ChiSquareSurvival(x, 2), std::exp(-x / 2), 1e-12 + 1e-10 * std::exp(-x / 2));
  EXPECT_EQ(ChiSquareSurvival(0.0, 5), 1.0);
}

// Two channels of `n` samples: white unit noise times `scale`, with AR(1) colouring `phi`.
Eigen::MatrixX2d Residuals(int n, double scale, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixX2d r(n, 2);
  for (int d = 0; d < 2; ++d) {
    double previous = 0.0;
    for (int k = 0; k < n; ++k) {
      // Unit variance whatever phi: the innovation scaled by sqrt(1 - phi^2).
      previous = phi * previous + std::sqrt(1.0 - phi * phi) * normal(rng);
      r(k, d) = scale * previous;
    }
  }
  return r;
}

TEST(ModelFit, WhiteUnitNoiseIsConsistent) {
  int consistent = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const ModelFit fit = AssessModelFit({Residuals(1150, 1.0, 0.0, seed)});
    ASSERT_EQ(fit.channels.size(), 2u);
    EXPECT_NEAR(fit.channels[0].reduced_chi_square, 1.0, 0.15);
    consistent += fit.verdict == "consistent";
  }
  EXPECT_EQ(consistent, 20);  // p > 1e-6 fails white noise once in a million
}

TEST(ModelFit, ColouredOrTooLargeResidualsAreInconsistent) {
  const ModelFit coloured = AssessModelFit({Residuals(1150, 1.0, 0.3, 7)});
  EXPECT_EQ(coloured.verdict, "inconsistent");
  EXPECT_THAT(coloured.reason, HasSubstr("not white"));
  const ModelFit large = AssessModelFit({Residuals(1150, 1.5, 0.0, 7)});
  EXPECT_EQ(large.verdict, "inconsistent");
  EXPECT_THAT(large.reason, HasSubstr("reduced chi-square 2.2"));
  // Several crossings add their samples and their Ljung-Box statistics.
  const ModelFit two = AssessModelFit({Residuals(600, 1.0, 0.0, 1), Residuals(700, 1.0, 0.0, 2)});
  EXPECT_EQ(two.channels[0].samples, 1300);
  EXPECT_EQ(two.verdict, "consistent");
}

}  // namespace
}  // namespace railvbi
