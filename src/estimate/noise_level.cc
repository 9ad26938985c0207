#include "railvbi/estimate/noise_level.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace railvbi {
namespace {

// The median of `v` (reordered).
double Median(std::vector<double>* v) {
  const size_t mid = v->size() / 2;
  std::nth_element(v->begin(), v->begin() + mid, v->end());
  const double upper = (*v)[mid];
  if (v->size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v->begin(), v->begin() + mid));
}

}  // namespace

double DifferenceNoiseSigma(const Eigen::VectorXd& samples) {
  // Var(d3) = (1 + 9 + 9 + 1) sigma^2 for white noise; 1.4826 makes the MAD a Gaussian std.
  constexpr double kThirdDifferenceGain = 20.0, kMadToStd = 1.482602218505602;
  std::vector<double> d;
  for (Eigen::Index k = 0; k + 3 < samples.size(); ++k) {
    const double value = samples(k + 3) - 3.0 * samples(k + 2) + 3.0 * samples(k + 1) - samples(k);
    if (std::isfinite(value)) d.push_back(value);
  }
  if (d.size() < 20) return std::numeric_limits<double>::quiet_NaN();
  // A robust first scale: the median absolute deviation from the median.
  const double centre = Median(&d);
  std::vector<double> deviation(d.size());
  for (size_t i = 0; i < d.size(); ++i) deviation[i] = std::abs(d[i] - centre);
  const double robust = kMadToStd * Median(&deviation);
  // Then the mean square of the differences within kKeep of it: as efficient as the plain
  // std (the MAD's sampling error is 1.6 times larger), and what is beyond kKeep robust stds
  // (spikes and steps) left out; a Gaussian loses 6e-5 of its mass there.
  constexpr double kKeep = 4.0;
  double sum = 0.0;
  int kept = 0;
  for (const double x : d) {
    if (std::abs(x - centre) > kKeep * robust) continue;
    sum += (x - centre) * (x - centre);
    ++kept;
  }
  return std::sqrt(sum / kept / kThirdDifferenceGain);
}

Eigen::Vector2d CarBodyNoiseSigma(const Crossing& crossing) {
  return {DifferenceNoiseSigma(crossing.yc_dd_mps2),
          DifferenceNoiseSigma(crossing.theta_dd_radps2)};
}

}  // namespace railvbi
