#include "railvbi/calibrate/refined_kinematics.h"

#include <gtest/gtest.h>

namespace railvbi {
namespace {

// A run at constant acceleration, sampled every 10 ms: x = x0 + v0 t + a t^2 / 2.
Crossing ConstantAcceleration(int samples) {
  Crossing c;
  c.t_s.resize(samples);
  c.x_front_m.resize(samples);
  c.v_mps.resize(samples);
  c.a_mps2.resize(samples);
  for (int k = 0; k < samples; ++k) {
    const double t = 0.01 * k;
    c.t_s(k) = t;
    c.x_front_m(k) = -3.0 + 40.0 * t + 0.5 * 2.5 * t * t;
    c.v_mps(k) = 40.0 + 2.5 * t;
    c.a_mps2(k) = 2.5;
  }
  return c;
}

TEST(RefinedKinematics, IsExactForConstantAccelerationAndKeepsTheSamples) {
  const Crossing c = ConstantAcceleration(5);
  const Crossing fine = RefinedKinematics(c, 3);
  ASSERT_EQ(fine.num_samples(), 13);
  for (int j = 0; j < fine.num_samples(); ++j) {
    const double t = 0.01 * j / 3.0;
    EXPECT_NEAR(fine.t_s(j), t, 1e-15);
    EXPECT_NEAR(fine.x_front_m(j), -3.0 + 40.0 * t + 1.25 * t * t, 1e-12) << j;
    EXPECT_NEAR(fine.v_mps(j), 40.0 + 2.5 * t, 1e-11) << j;
    EXPECT_NEAR(fine.a_mps2(j), 2.5, 1e-15);
  }
  for (int k = 0; k < c.num_samples(); ++k) EXPECT_EQ(fine.x_front_m(3 * k), c.x_front_m(k));
}

TEST(RefinedKinematics, OneSubstepIsTheSamples) {
  const Crossing c = ConstantAcceleration(4);
  const Crossing same = RefinedKinematics(c, 1);
  EXPECT_EQ(same.x_front_m, c.x_front_m);
  EXPECT_EQ(same.v_mps, c.v_mps);
}

}  // namespace
}  // namespace railvbi
