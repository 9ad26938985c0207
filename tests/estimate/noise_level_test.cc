// The noise level from third differences: exact for white noise, blind to a car body's slow
// signal, robust to spikes, and within 10% of the truth simulator's noise on the default job.

#include "railvbi/estimate/noise_level.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "railvbi/core/constants.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/simulation.h"

namespace railvbi {
namespace {

Eigen::VectorXd WhiteNoise(int n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w(i) = normal(rng);
  return w;
}

// A car body's signal at 1 kHz: components at 1, 3, 8 and 30 Hz, 0.3 m/s^2 RMS in all.
Eigen::VectorXd SlowSignal(int n) {
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) {
    const double t = 1e-3 * i;
    s(i) = 0.3 * std::sin(2 * kPi * 1.0 * t) + 0.2 * std::sin(2 * kPi * 3.0 * t + 1.0) +
           0.1 * std::sin(2 * kPi * 8.0 * t + 2.0) + 0.05 * std::sin(2 * kPi * 30.0 * t);
  }
  return s;
}

TEST(NoiseLevel, WhiteNoiseAloneGivesItsStd) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const double sigma = DifferenceNoiseSigma(WhiteNoise(5000, 0.7, seed));
    EXPECT_NEAR(sigma / 0.7, 1.0, 0.04) << "seed " << seed;  // the MAD's 1.5% sd at n = 5000
  }
}

TEST(NoiseLevel, ASlowSignalIsNotNoise) {
  const Eigen::VectorXd signal = SlowSignal(2000);
  EXPECT_LT(DifferenceNoiseSigma(signal), 1e-3 * 0.3);
  // With noise of 5% of its RMS, the estimate is the noise's own (the signal moves it by less
  // than 1%; the noise's own estimate has a sampling error of a few per cent at n = 2000).
  const Eigen::VectorXd noise = WhiteNoise(2000, 0.3 * 0.05, 4);
  EXPECT_NEAR(DifferenceNoiseSigma(signal + noise) / DifferenceNoiseSigma(noise), 1.0, 0.01);
}

TEST(NoiseLevel, SpikesAndGapsDoNotMoveIt) {
  Eigen::VectorXd noisy = SlowSignal(4000) + WhiteNoise(4000, 0.01, 5);
  for (int i = 17; i < 4000; i += 100) noisy(i) += 0.5;  // 1% of the samples, 50 sigma
  for (int i = 2000; i < 2050; ++i) noisy(i) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(DifferenceNoiseSigma(noisy) / 0.01, 1.0, 0.1);
  EXPECT_TRUE(std::isnan(DifferenceNoiseSigma(WhiteNoise(10, 1.0, 6))));
}

// Issue 10's acceptance on the truth simulator (16 modes, 1e-4 s, full fidelity) at 1%, 2%
// and 5% noise: each channel's estimate within 10% of the std the simulator used.
TEST(NoiseLevel, WithinTenPercentOfTheSimulatedNoise) {
  for (const double level : {0.01, 0.02, 0.05}) {
    Config config = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml", {});
    config.measurement.noise_level = level;
    config.track.seed = 77;
    config.measurement.seed = 78;
    const SimulatedCrossing sim = SimulateFromConfig(config);
    const Eigen::Vector2d estimated = CarBodyNoiseSigma(sim.measured);
    for (int channel = 0; channel < 2; ++channel) {
      const double ratio = estimated(channel) / sim.noise[channel].sigma;
      std::printf("noise %.0f%%, %s: estimated / simulated %.4f\n", 100 * level,
                  sim.noise[channel].channel.c_str(), ratio);
      EXPECT_NEAR(ratio, 1.0, 0.1);
    }
  }
}

}  // namespace
}  // namespace railvbi
