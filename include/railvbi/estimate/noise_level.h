#ifndef RAILVBI_ESTIMATE_NOISE_LEVEL_H_
#define RAILVBI_ESTIMATE_NOISE_LEVEL_H_

#include <Eigen/Core>

#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The standard deviation of the white noise on a channel sampled far above its signal's band,
// from its third differences: d3_k = y_{k+3} - 3 y_{k+2} + 3 y_{k+1} - y_k of white noise of
// std sigma has std sqrt(20) sigma, while a signal of frequency f loses (2 pi f dt)^3 of its
// amplitude (at 1 kHz a 10 Hz car-body component 2.5e-4, a 35 Hz one 1e-2). The std of d3 is
// taken robustly: its root mean square about the median over the differences within 4 robust
// stds (1.4826 x the median absolute deviation), so spikes and a few steps do not move it and
// the sampling error is the plain std's (3.2% at 1150 samples: d3 is correlated over 3 lags).
// Non-finite samples (gaps) are skipped with the differences that touch them. NaN with fewer
// than 20 usable differences.
double DifferenceNoiseSigma(const Eigen::VectorXd& samples);

// The two car-body channels' noise stds, [yc_dd_mps2, theta_dd_radps2], by DifferenceNoiseSigma.
Eigen::Vector2d CarBodyNoiseSigma(const Crossing& crossing);

}  // namespace railvbi

#endif  // RAILVBI_ESTIMATE_NOISE_LEVEL_H_
