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
  const double centre = Median(&d);
  for (double& x : d) x = std::abs(x - centre);
  return kMadToStd * Median(&d) / std::sqrt(kThirdDifferenceGain);
}

Eigen::Vector2d CarBodyNoiseSigma(const Crossing& crossing) {
  return {DifferenceNoiseSigma(crossing.yc_dd_mps2),
          DifferenceNoiseSigma(crossing.theta_dd_radps2)};
}

}  // namespace railvbi
