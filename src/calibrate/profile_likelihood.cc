#include "railvbi/calibrate/profile_likelihood.h"

#include <glog/logging.h>

#include <cmath>
#include <limits>

namespace railvbi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Root deviances of the 68% and 95% intervals (chi-square with one degree of freedom).
constexpr double kLevel68 = 1.0, kLevel95 = 1.959964;
// A rise below this (or a fall of the root deviance by more) is another minimum, not the
// re-minimization's round-off.
constexpr double kTolerance = 1e-2;

// One side's scan: sign +1 (upper bounds) or -1 (lower bounds).
void ScanSide(const std::function<std::optional<double>(double)>& rise, double std,
              const ProfileScanOptions& options, int sign, double* bound68, double* bound95,
              LikelihoodInterval* out) {
  *bound68 = kNaN;
  *bound95 = kNaN;
  double previous_offset = 0.0, previous_root = 0.0;
  for (int m = 1; m <= options.max_steps; ++m) {
    const double offset = sign * m * options.step_in_std * std;
    const std::optional<double> r = rise(offset);
    ++out->evaluations;
    if (!r) return;  // the bounds beyond are unknown
    if (*r < -kTolerance || std::sqrt(std::max(2.0 * *r, 0.0)) < previous_root - kTolerance) {
      if (!out->another_minimum) out->another_minimum_offset = offset;
      out->another_minimum = true;
    }
    const double root = std::sqrt(std::max(2.0 * *r, 0.0));
    const auto place = [&](double level, double* bound) {
      if (std::isnan(*bound) && root >= level) {
        const double f = (level - previous_root) / (root - previous_root);
        *bound = previous_offset + f * (offset - previous_offset);
      }
    };
    place(kLevel68, bound68);
    place(kLevel95, bound95);
    if (!std::isnan(*bound95)) return;
    previous_offset = offset;
    previous_root = root;
  }
}

}  // namespace

LikelihoodInterval ScanProfileLikelihood(const std::function<std::optional<double>(double)>& rise,
                                         double std, const ProfileScanOptions& options,
                                         int side) {
  CHECK_GT(std, 0.0);
  CHECK_GE(options.max_steps, 1);
  CHECK_GT(options.step_in_std, 0.0);
  LikelihoodInterval out;
  out.lower68 = out.lower95 = out.upper68 = out.upper95 = kNaN;
  if (side >= 0) ScanSide(rise, std, options, +1, &out.upper68, &out.upper95, &out);
  if (side <= 0) ScanSide(rise, std, options, -1, &out.lower68, &out.lower95, &out);
  return out;
}

LikelihoodInterval MergeSides(const LikelihoodInterval& upper, const LikelihoodInterval& lower) {
  LikelihoodInterval out = upper;
  out.lower68 = lower.lower68;
  out.lower95 = lower.lower95;
  out.evaluations += lower.evaluations;
  if (lower.another_minimum && !upper.another_minimum) {
    out.another_minimum = true;
    out.another_minimum_offset = lower.another_minimum_offset;
  }
  return out;
}

}  // namespace railvbi
