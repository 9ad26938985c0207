#include "railvbi/pipeline/uniform_resampling.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace railvbi {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A train at 50 m/s sampled at the given times; the car body's channels a smooth signal.
Crossing At(const Eigen::VectorXd& t) {
  Crossing c;
  c.t_s = t;
  c.x_front_m = 50.0 * t;
  c.v_mps = Eigen::VectorXd::Constant(t.size(), 50.0);
  c.a_mps2 = Eigen::VectorXd::Zero(t.size());
  c.yc_dd_mps2 = (20.0 * t).array().sin();
  c.theta_dd_radps2 = (15.0 * t).array().cos();
  return c;
}

Eigen::VectorXd Steps(int n, double dt) { return dt * Eigen::VectorXd::LinSpaced(n, 0, n - 1); }

TEST(UniformResampling, EqualStepsWithoutGapsAreLeftAlone) {
  Crossing c = At(Steps(500, 1e-3));
  const Crossing before = c;
  const Resampling r = ResampleOntoEqualSteps(&c);
  EXPECT_FALSE(r.resampled);
  EXPECT_TRUE(r.gaps.empty());
  EXPECT_TRUE(c.missing.empty());
  EXPECT_EQ(r.Note(), "");
  EXPECT_EQ(c.yc_dd_mps2, before.yc_dd_mps2);
}

TEST(UniformResampling, NanRowsAreLostSamplesBridgedLinearly) {
  Crossing c = At(Steps(500, 1e-3));
  const Crossing truth = c;
  for (int k = 200; k < 230; ++k) c.yc_dd_mps2(k) = kNaN;
  c.theta_dd_radps2(400) = kNaN;
  const Resampling r = ResampleOntoEqualSteps(&c);
  EXPECT_FALSE(r.resampled);
  ASSERT_EQ(r.gaps.size(), 2u);
  EXPECT_EQ(r.gaps[0].first_sample, 200);
  EXPECT_EQ(r.gaps[0].num_samples, 30);
  EXPECT_NEAR(r.gaps[0].length_s, 0.030, 1e-12);
  EXPECT_NEAR(r.gaps[0].t_start_s, 0.200, 1e-12);
  EXPECT_EQ(r.gaps[1].num_samples, 1);
  EXPECT_EQ(r.num_missing(), 31);
  EXPECT_EQ(c.num_missing(), 31);
  EXPECT_FALSE(c.observed(215));
  EXPECT_TRUE(c.observed(199) && c.observed(230));
  EXPECT_TRUE(c.yc_dd_mps2.allFinite() && c.theta_dd_radps2.allFinite());
  // The bridge is the straight line between the samples either side.
  EXPECT_NEAR(c.yc_dd_mps2(215), 0.5 * (truth.yc_dd_mps2(199) + truth.yc_dd_mps2(230)), 0.02);
  EXPECT_EQ(c.yc_dd_mps2(100), truth.yc_dd_mps2(100));
  EXPECT_THAT(r.Note(), HasSubstr("31 samples lost in 2 gap(s), the longest 0.03 s"));
}

TEST(UniformResampling, AJumpInJitteredStampsIsAGapOfTheLostSamples) {
  // 1 kHz with +-0.2 ms of clock jitter, and 50 records (0.6 s to 0.65 s) never written.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  std::vector<double> stamps;
  for (int k = 0; k < 1200; ++k)
    if (k < 600 || k >= 650) stamps.push_back(1e-3 * k + (k > 0 ? jitter(rng) : 0.0));
  Crossing c = At(Eigen::Map<Eigen::VectorXd>(stamps.data(), static_cast<Eigen::Index>(stamps.size())));
  const Resampling r = ResampleOntoEqualSteps(&c);
  EXPECT_TRUE(r.resampled);
  EXPECT_NEAR(r.step_s, 1e-3, 2e-5);
  EXPECT_LE(r.worst_step_offset_s, 4e-4);
  ASSERT_EQ(r.gaps.size(), 1u);
  // The 50 lost records, and at most one sample either side whose interval touches the gap.
  EXPECT_GE(r.gaps[0].num_samples, 50);
  EXPECT_LE(r.gaps[0].num_samples, 52);
  EXPECT_NEAR(r.gaps[0].t_start_s, 0.600, 2e-3);
  EXPECT_NEAR(c.t_s(1) - c.t_s(0), r.step_s, 1e-15);
  // Elsewhere the interpolated signal is the signal (its curvature over a step: < 1e-5).
  for (int k = 0; k < c.num_samples(); ++k) {
    if (!c.observed(k)) continue;
    ASSERT_NEAR(c.yc_dd_mps2(k), std::sin(20.0 * c.t_s(k)), 1e-4) << "sample " << k;
    ASSERT_NEAR(c.x_front_m(k), 50.0 * c.t_s(k), 1e-9);
  }
  EXPECT_THAT(r.Note(), HasSubstr("irregular time stamps"));
}

}  // namespace
}  // namespace railvbi
