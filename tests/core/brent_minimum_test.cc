// Brent's method: on smooth functions it finds the minimum to its tolerance in fewer
// evaluations than golden sections need for the same guarantee; at an end of the range, on a
// kink and next to an undefined region it still finds it, never leaving the range.

#include "railvbi/core/brent_minimum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace railvbi {
namespace {

// Golden sections shrink the bracket by 0.618 per evaluation after the first two: to put the
// minimum within `tolerance` of the bracket's centre, its width must reach 2 tolerance.
int GoldenSectionEvaluations(double width, double tolerance) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  return 2 + static_cast<int>(std::ceil(std::log(2.0 * tolerance / width) / std::log(ratio)));
}

// The shape of -2 log p(data | e^u) in the level's logarithm: exp(u - c) - (u - c), steep on
// one side and linear on the other, its minimum at c; over 24 wide, as the spectrum prior's
// search.
TEST(BrentMinimum, FindsASmoothMinimumInFewerEvaluationsThanGoldenSections) {
  const double tolerance = 1e-4, lo = -28.0, hi = -4.0;
  for (const double c : {-16.05, -9.3, -24.7}) {
    const ScalarMinimum m =
        MinimizeByBrent([c](double u) { return std::exp(u - c) - (u - c); }, lo, hi, tolerance);
    std::printf("minimum at %.4f: found %.6f in %d evaluations (golden sections %d)\n", c, m.x,
                m.evaluations, GoldenSectionEvaluations(hi - lo, tolerance));
    EXPECT_LE(std::abs(m.x - c), tolerance) << c;
    EXPECT_NEAR(m.value, 1.0, 1e-7) << c;
    EXPECT_LT(m.evaluations, GoldenSectionEvaluations(hi - lo, tolerance)) << c;
  }
  // A parabola is found by its first parabolic step; what follows only confirms the bracket.
  const ScalarMinimum m =
      MinimizeByBrent([](double u) { return (u - 0.3) * (u - 0.3); }, -12.0, 12.0, 1e-6);
  EXPECT_LE(std::abs(m.x - 0.3), 1e-6);
  EXPECT_LT(m.evaluations, 10);
}

// Rising everywhere: the minimum is the range's low end, which is never evaluated itself.
TEST(BrentMinimum, ComesWithinTheToleranceOfAnEnd) {
  const double lo = 2.0, hi = 5.0, tolerance = 1e-5;
  bool inside = true;
  const ScalarMinimum m = MinimizeByBrent(
      [&](double u) {
        inside = inside && u > lo && u < hi;
        return u * u;
      },
      lo, hi, tolerance);
  EXPECT_TRUE(inside);
  EXPECT_GT(m.x, lo);
  EXPECT_LE(m.x - lo, tolerance);
}

// No parabola fits a kink or an undefined side: the golden sections still find the minimum.
TEST(BrentMinimum, FindsAKinkAndAMinimumNextToAnUndefinedRegion) {
  const double tolerance = 1e-4;
  const ScalarMinimum kink =
      MinimizeByBrent([](double u) { return std::abs(u - 1.234); }, -12.0, 12.0, tolerance);
  EXPECT_LE(std::abs(kink.x - 1.234), tolerance);
  const ScalarMinimum edge = MinimizeByBrent(
      [](double u) { return u < 0.5 ? INFINITY : (u - 0.7) * (u - 0.7); }, -12.0, 12.0, tolerance);
  EXPECT_LE(std::abs(edge.x - 0.7), tolerance);
  EXPECT_LT(edge.value, 1e-7);
}

}  // namespace
}  // namespace railvbi
