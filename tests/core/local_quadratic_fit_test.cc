#include "railvbi/core/local_quadratic_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace railvbi {
namespace {

// A quadratic is reproduced exactly everywhere, the ends included, on irregular stamps.
TEST(LocalQuadraticFit, ReproducesAQuadratic) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.6e-3, 1.4e-3);
  Eigen::VectorXd t(800), x(800);
  t(0) = 0.0;
  for (int i = 1; i < 800; ++i) t(i) = t(i - 1) + jitter(rng);
  for (int i = 0; i < 800; ++i) x(i) = -20.0 + 55.0 * t(i) + 0.5 * 0.8 * t(i) * t(i);
  const LocalQuadraticFit fit = FitLocalQuadratics(t, x, 0.3);
  for (int i = 0; i < 800; ++i) {
    ASSERT_NEAR(fit.value(i), x(i), 1e-10) << i;
    ASSERT_NEAR(fit.slope(i), 55.0 + 0.8 * t(i), 1e-8) << i;
    ASSERT_NEAR(fit.curvature(i), 0.8, 1e-6) << i;
  }
}

// An odometer counting 0.1 m steps, read at 1 kHz at 200 km/h while braking at 0.5 m/s^2: the
// central differences of its steps swing by tens of m/s (15 m/s RMS); the fits over 0.5 s hold
// the speed within the header's formula (0.1 / sqrt(12) * sqrt(12 / 500) / 0.5 = 0.009 m/s;
// measured 0.005) and the acceleration to 0.04 m/s^2.
TEST(LocalQuadraticFit, SmoothsACoarseOdometer) {
  const int n = 1500;
  Eigen::VectorXd t(n), x(n);
  for (int i = 0; i < n; ++i) {
    t(i) = 1e-3 * i;
    x(i) = 0.1 * std::floor((55.5 * t(i) - 0.25 * t(i) * t(i)) / 0.1 + 0.37);
  }
  double central = 0.0, smoothed = 0.0, acceleration = 0.0;
  const LocalQuadraticFit fit = FitLocalQuadratics(t, x, 0.5);
  for (int i = 1; i + 1 < n; ++i) {
    const double v = 55.5 - 0.5 * t(i);
    central += std::pow((x(i + 1) - x(i - 1)) / 2e-3 - v, 2);
    smoothed += std::pow(fit.slope(i) - v, 2);
    acceleration += std::pow(fit.curvature(i) + 0.5, 2);
  }
  central = std::sqrt(central / (n - 2));
  smoothed = std::sqrt(smoothed / (n - 2));
  acceleration = std::sqrt(acceleration / (n - 2));
  std::printf("speed RMS error: central differences %.2f m/s, fit %.4f m/s; acceleration %.3f "
              "m/s^2\n", central, smoothed, acceleration);
  EXPECT_GT(central, 10.0);
  EXPECT_LT(smoothed, 0.03);
  EXPECT_LT(acceleration, 0.2);
}

}  // namespace
}  // namespace railvbi
